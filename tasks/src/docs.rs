//! Documentation of the RON formats as data, so `deft list` shows every node, event,
//! plant and expectation with its fields, and the text cannot drift from the code: the
//! [`ron_struct!`](crate::ron_struct) macro writes a spec struct, its serde
//! deserialisation, its field checks and its [`ItemDoc`] from one declaration.

/// One field of a RON item.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FieldDoc {
    /// Field name as written in files.
    pub name: &'static str,
    /// Its Rust type, as a hint of the RON syntax (`f64`, `(f64, f64, f64)`, `String`).
    pub ty: &'static str,
    /// Default value as written in the source, or `None` if the field is required.
    pub default: Option<&'static str>,
    /// What it is, with its unit.
    pub doc: &'static str,
}

/// One RON item: a node, event, plant, expectation, …
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ItemDoc {
    /// Name as written in files (`MoveTo`, `ForceAbove`).
    pub name: &'static str,
    /// What it does.
    pub doc: &'static str,
    /// How it is written when it is not a struct of named fields (`Serial([...])`), or
    /// `None` for `Name(field: value, ...)`.
    pub syntax: Option<&'static str>,
    /// Its named fields.
    pub fields: &'static [FieldDoc],
}

/// A spec type documented by [`ron_struct!`](crate::ron_struct).
pub trait Documented {
    /// Its documentation.
    const DOC: ItemDoc;
}

/// Declares a RON struct: the type (with rustdoc from the `///` lines), a
/// `serde::Deserialize` that rejects unknown and duplicate fields and fills defaults,
/// a [`Check`](crate::check::Check) implementation that checks every number is finite
/// plus the per-field `#[check(...)]` constraints, and its [`ItemDoc`].
///
/// ```ignore
/// ron_struct! {
///     /// Moves the tool origin to a point.
///     MoveToSpec as "MoveTo" {
///         /// Goal, base frame, m.
///         target: (f64, f64, f64),
///         /// Proportional gain, 1/s.
///         #[check(positive)]
///         gain: f64 = 1.0,
///     }
/// }
/// ```
#[macro_export]
macro_rules! ron_struct {
    (
        $(#[doc = $doc:literal])+
        $name:ident as $ron_name:literal {
            $(
                $(#[doc = $fdoc:literal])+
                $(#[check($chk:expr)])?
                $field:ident : $ty:ty $(= $default:expr)?
            ),* $(,)?
        }
    ) => {
        $(#[doc = $doc])+
        #[derive(Clone, Debug, PartialEq)]
        pub struct $name {
            $( $(#[doc = $fdoc])+ pub $field: $ty, )*
        }

        impl $crate::docs::Documented for $name {
            const DOC: $crate::docs::ItemDoc = $crate::docs::ItemDoc {
                name: $ron_name,
                doc: concat!($($doc, "\n"),+),
                syntax: None,
                fields: &[$(
                    $crate::docs::FieldDoc {
                        name: stringify!($field),
                        ty: stringify!($ty),
                        default: $crate::ron_struct!(@default_text $($default)?),
                        doc: concat!($($fdoc),+),
                    },
                )*],
            };
        }

        impl $crate::check::Check for $name {
            #[allow(unused_variables)]
            fn check(&self, c: &mut $crate::check::Checker) {
                $(
                    c.field(stringify!($field), |c| {
                        $crate::check::Check::check(&self.$field, c);
                        $( ($chk)(&self.$field, c); )?
                    });
                )*
            }
        }

        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                const FIELDS: &[&str] = &[$(stringify!($field)),*];
                struct Visitor;
                impl<'de> serde::de::Visitor<'de> for Visitor {
                    type Value = $name;
                    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                        write!(f, "{}(...)", $ron_name)
                    }
                    #[allow(unused_mut)]
                    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<$name, A::Error> {
                        $( let mut $field: Option<$ty> = None; )*
                        while let Some($crate::docs::FieldKey(key)) = map.next_key()? {
                            match key.as_str() {
                                $(
                                    stringify!($field) => {
                                        if $field.is_some() {
                                            return Err(serde::de::Error::duplicate_field(stringify!($field)));
                                        }
                                        $field = Some(map.next_value()?);
                                    }
                                )*
                                other => return Err(serde::de::Error::unknown_field(other, FIELDS)),
                            }
                        }
                        Ok($name {
                            $( $field: match $field {
                                Some(v) => v,
                                None => $crate::ron_struct!(@missing $field $($default)?),
                            }, )*
                        })
                    }
                }
                d.deserialize_struct($ron_name, FIELDS, Visitor)
            }
        }
    };
    (@default_text) => { None };
    (@default_text $d:expr) => { Some(stringify!($d)) };
    (@missing $field:ident) => { return Err(serde::de::Error::missing_field(stringify!($field))) };
    (@missing $field:ident $d:expr) => { $d };
}

/// A struct field name, read as an identifier (what ron hands a struct visitor).
#[doc(hidden)]
pub struct FieldKey(pub String);

impl<'de> serde::Deserialize<'de> for FieldKey {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = FieldKey;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a field name")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<FieldKey, E> {
                Ok(FieldKey(s.to_owned()))
            }
        }
        d.deserialize_identifier(V)
    }
}
