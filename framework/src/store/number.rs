//! A number field that takes a literal or a stored value: [`NumberForm`] as the file
//! writes it, [`Number`] as the node holds it.

use serde::{Deserialize, Deserializer};

use super::cells::StoreReader;
use super::value::ValueType;
use crate::form::{Builder, FormError, FormValue, Seg, Vocabulary, check};

/// A number as a file writes it: `1.5`, or `Stored("name")`, or
/// `Stored(name: "name", offset: 5.0, scale: -1.0)`. The offset is in the field's own
/// unit (degrees for a `_deg` field); the stored value is taken in SI units, times
/// `scale`, plus `offset`.
#[derive(Clone, Debug, PartialEq)]
pub enum NumberForm {
    /// A number, in the field's unit.
    Literal(f64),
    /// A value another node stored under `name`, read when the node starts.
    Stored {
        /// The name it was stored under.
        name: String,
        /// Added after scaling, in the field's unit.
        offset: f64,
        /// Multiplies the stored value.
        scale: f64,
    },
}

impl NumberForm {
    /// The literal, if the field holds one (for checks that only apply to literals).
    pub fn literal(&self) -> Option<f64> {
        match self {
            NumberForm::Literal(x) => Some(*x),
            NumberForm::Stored { .. } => None,
        }
    }

    /// The node's number: a literal times `to_si` (the field's unit in SI: π/180 for
    /// degrees), or a reader of a value of type `ty`, declared to the builder at `at`
    /// (where the field's value is, relative to the form being built).
    pub fn build<V: Vocabulary>(
        &self,
        b: &mut dyn Builder<V>,
        at: &[Seg],
        ty: ValueType,
        to_si: f64,
    ) -> Option<Number> {
        match self {
            NumberForm::Literal(x) => Some(Number::Literal(x * to_si)),
            NumberForm::Stored {
                name,
                offset,
                scale,
            } => {
                if !written_as_stored(b, at, "a number") {
                    return None;
                }
                let reader = b.store_read(at, name, ty)?;
                Some(Number::Stored {
                    reader,
                    offset_si: offset * to_si,
                    scale: *scale,
                    value: f64::NAN,
                })
            }
        }
    }
}

/// Whether the value at `at` is written `Stored(...)`, else an error there. (Read
/// without the type's name, as ron hands a named tuple over, `Stred("x")` would pass as
/// a stored value: the name is checked against the file's text.)
pub(super) fn written_as_stored<V: Vocabulary>(
    b: &mut dyn Builder<V>,
    at: &[Seg],
    what: &str,
) -> bool {
    let word = b.word_at(at);
    if word == "Stored" {
        return true;
    }
    let mut e = FormError::new(format!(
        "`{word}(...)` is not {what}: write {what} or `Stored(\"name\")`"
    ))
    .at(at);
    e.help = b.did_you_mean(&word, &["Stored"]);
    b.error(e);
    false
}

/// The check of a literal; stored values are checked by their writers' types.
pub fn literal_check(
    f: impl Fn(&'static str, &f64) -> Result<(), FormError>,
) -> impl Fn(&'static str, &NumberForm) -> Result<(), FormError> {
    move |name, n| n.literal().map_or(Ok(()), |x| f(name, &x))
}

impl FormValue for NumberForm {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        match self {
            NumberForm::Literal(x) => check::finite(name, x),
            NumberForm::Stored {
                name: stored,
                offset,
                scale,
            } => {
                check::non_empty(name, stored)?;
                check::finite("offset", offset)?;
                check::finite("scale", scale)
            }
        }
    }

    fn syntax() -> String {
        "number | Stored(\"name\") | Stored(name: \"name\", offset: number, scale: number)".into()
    }
}

impl<'de> Deserialize<'de> for NumberForm {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = NumberForm;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or `Stored(\"name\")`")
            }
            fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<NumberForm, E> {
                Ok(NumberForm::Literal(x))
            }
            fn visit_i64<E: serde::de::Error>(self, x: i64) -> Result<NumberForm, E> {
                Ok(NumberForm::Literal(x as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, x: u64) -> Result<NumberForm, E> {
                Ok(NumberForm::Literal(x as f64))
            }
            fn visit_newtype_struct<D2: Deserializer<'de>>(
                self,
                d: D2,
            ) -> Result<NumberForm, D2::Error> {
                d.deserialize_any(V)
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<NumberForm, E> {
                Err(E::custom(format!(
                    "a number field cannot hold the text \"{s}\": write `Stored(\"{s}\")` to read a stored value"
                )))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<NumberForm, A::Error> {
                let name: String = seq.next_element()?.ok_or_else(|| {
                    serde::de::Error::custom("`Stored(...)` needs the name in quotes")
                })?;
                if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    return Err(serde::de::Error::custom(
                        "write `Stored(\"name\")`, or name the fields: `Stored(name: \"name\", offset: 0.0, scale: 1.0)`",
                    ));
                }
                Ok(NumberForm::Stored {
                    name,
                    offset: 0.0,
                    scale: 1.0,
                })
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<NumberForm, A::Error> {
                let (mut name, mut offset, mut scale) = (None, 0.0, 1.0);
                while let Some(crate::form::FieldKey(key)) = map.next_key()? {
                    match key.as_str() {
                        "name" => name = Some(map.next_value::<String>()?),
                        "offset" => offset = map.next_value()?,
                        "scale" => scale = map.next_value()?,
                        other => {
                            return Err(serde::de::Error::unknown_field(
                                other,
                                &["name", "offset", "scale"],
                            ));
                        }
                    }
                }
                let name = name.ok_or_else(|| serde::de::Error::missing_field("name"))?;
                Ok(NumberForm::Stored {
                    name,
                    offset,
                    scale,
                })
            }
        }
        d.deserialize_any(V)
    }
}

/// A node's number: a literal, or a stored value read when the node starts. Always SI.
#[derive(Clone, Debug)]
pub enum Number {
    /// A fixed number, SI.
    Literal(f64),
    /// `scale · stored + offset_si`, read at [`start`](Self::start).
    Stored {
        /// Where the value comes from.
        reader: StoreReader,
        /// Added after scaling, SI.
        offset_si: f64,
        /// Multiplies the stored value.
        scale: f64,
        /// The value read at the last start (NaN before, or when nothing was stored).
        value: f64,
    },
}

impl Number {
    /// Reads the stored value, if the number is one; false if nothing is stored under
    /// its name yet (the load-time check makes that impossible in a checked task; a node
    /// that sees it fails rather than run on a made-up number).
    pub fn start(&mut self) -> bool {
        match self {
            Number::Literal(_) => true,
            Number::Stored {
                reader,
                offset_si,
                scale,
                value,
            } => {
                *value = reader
                    .read()
                    .and_then(|v| v.number())
                    .map_or(f64::NAN, |x| *scale * x + *offset_si);
                value.is_finite()
            }
        }
    }

    /// The number, SI (a stored one as read at the last start).
    pub fn get(&self) -> f64 {
        match self {
            Number::Literal(x) => *x,
            Number::Stored { value, .. } => *value,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<NumberForm, ron::error::SpannedError> {
        ron::Options::default().from_str(text)
    }

    #[test]
    fn a_number_field_reads_literals_and_stored_values() {
        assert_eq!(read("1.5").unwrap(), NumberForm::Literal(1.5));
        assert_eq!(read("-2").unwrap(), NumberForm::Literal(-2.0));
        let stored = |offset, scale| NumberForm::Stored {
            name: "peg_angle".into(),
            offset,
            scale,
        };
        assert_eq!(read("Stored(\"peg_angle\")").unwrap(), stored(0.0, 1.0));
        assert_eq!(
            read("Stored(name: \"peg_angle\", offset: 5.0, scale: -1.0)").unwrap(),
            stored(5.0, -1.0)
        );
        assert!(read("Stored(\"a\", \"b\")").is_err());
        assert!(read("Stored(nme: \"a\")").is_err());
        assert!(read("\"peg_angle\"").is_err());
    }
}
