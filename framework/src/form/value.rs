//! [`FormValue`]: the check every value of a file gets while it is read (every number
//! finite), and checked numbers for positional values that have no field to carry a
//! `#[check(...)]`.

use serde::{Deserialize, Deserializer};

use super::check;
use super::error::FormError;

/// A value that can appear in a file form. `check_value` runs right after the value is
/// read, so its error is reported at the value's line and column; the default accepts
/// everything (forms check their own fields as they are read, enums their contents).
/// `syntax` is how `deft list` says the value is written, declared with the type.
pub trait FormValue {
    /// Whether the value is acceptable wherever it appears; `name` is the field it was
    /// read for, for messages.
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        let _ = name;
        Ok(())
    }

    /// How a file writes a value of this type (`number`, `[node, ...]`, `Any | Both |
    /// Finger(i)`); the default is the type's own name, which says little: declare it.
    fn syntax() -> String
    where
        Self: Sized,
    {
        let name = std::any::type_name::<Self>();
        name.rsplit("::").next().unwrap_or(name).to_owned()
    }
}

impl FormValue for f64 {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        check::finite(name, self)
    }

    fn syntax() -> String {
        "number".into()
    }
}

impl<T: FormValue> FormValue for Option<T> {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        self.as_ref().map_or(Ok(()), |v| v.check_value(name))
    }

    fn syntax() -> String {
        format!("{} or None", T::syntax())
    }
}

impl<T: FormValue> FormValue for Box<T> {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        (**self).check_value(name)
    }

    fn syntax() -> String {
        T::syntax()
    }
}

impl<T: FormValue> FormValue for Vec<T> {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        self.iter().try_for_each(|v| v.check_value(name))
    }

    fn syntax() -> String {
        format!("[{}, ...]", T::syntax())
    }
}

/// A tuple's syntax: coordinates (`(x, y, z)`) when every item is a number.
fn tuple_syntax(items: &[String]) -> String {
    const COORDINATES: [&str; 3] = ["x", "y", "z"];
    if items.iter().all(|i| i == "number") && items.len() <= COORDINATES.len() {
        format!("({})", COORDINATES[..items.len()].join(", "))
    } else {
        format!("({})", items.join(", "))
    }
}

impl<A: FormValue, B: FormValue> FormValue for (A, B) {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        self.0.check_value(name)?;
        self.1.check_value(name)
    }

    fn syntax() -> String {
        tuple_syntax(&[A::syntax(), B::syntax()])
    }
}

impl<A: FormValue, B: FormValue, C: FormValue> FormValue for (A, B, C) {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        self.0.check_value(name)?;
        self.1.check_value(name)?;
        self.2.check_value(name)
    }

    fn syntax() -> String {
        tuple_syntax(&[A::syntax(), B::syntax(), C::syntax()])
    }
}

/// Implements [`FormValue`] with no check of its own, for values that need none (whole
/// numbers, text, flags) and for enums whose variants check their own contents:
/// `form_value!(Type => "how a file writes it", ...)`.
#[macro_export]
macro_rules! form_value {
    ($($t:ty => $syntax:expr),* $(,)?) => {
        $( impl $crate::form::FormValue for $t {
            fn syntax() -> String {
                ($syntax).into()
            }
        } )*
    };
}

form_value!(
    bool => "true | false",
    u8 => "whole number",
    u16 => "whole number",
    u32 => "whole number",
    u64 => "whole number",
    usize => "whole number",
    i64 => "whole number",
    String => "\"text\"",
    () => "()",
);

macro_rules! checked_number {
    ($(#[doc = $doc:literal])+ $name:ident, $check:path) => {
        $(#[doc = $doc])+
        #[derive(Clone, Copy, Debug, PartialEq, PartialOrd, serde::Serialize)]
        #[serde(transparent)]
        pub struct $name(pub f64);

        impl $name {
            /// The number.
            pub const fn get(self) -> f64 {
                self.0
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let x = f64::deserialize(d)?;
                check::finite("value", &x)
                    .and_then(|()| $check("value", &x))
                    .map_err(FormError::into_de)?;
                Ok($name(x))
            }
        }

        impl FormValue for $name {
            fn syntax() -> String {
                "number".into()
            }
        }
    };
}

checked_number!(
    /// A finite number > 0, checked as it is read (`FinishedWithin(5.0)`).
    Positive,
    check::positive
);
checked_number!(
    /// A finite number ≥ 0, checked as it is read (`PeakObjectForceBelow(0.8)`).
    NonNegative,
    check::non_negative
);

/// Reads a field's value and checks it before the reader moves past it, so that ron's
/// error span starts at the value (checked after `next_value` returns, the span would
/// start after it). Used by [`form!`](crate::form!).
#[doc(hidden)]
pub struct Checked<T, F> {
    name: &'static str,
    check: F,
    value: std::marker::PhantomData<fn() -> T>,
}

impl<T, F> Checked<T, F>
where
    F: FnOnce(&'static str, &T) -> Result<(), FormError>,
{
    /// Reads the field `name` and checks it with `check` after [`FormValue`]'s check.
    pub fn new(name: &'static str, check: F) -> Self {
        Checked {
            name,
            check,
            value: std::marker::PhantomData,
        }
    }
}

impl<'de, T, F> serde::de::DeserializeSeed<'de> for Checked<T, F>
where
    T: Deserialize<'de> + FormValue,
    F: FnOnce(&'static str, &T) -> Result<(), FormError>,
{
    type Value = T;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
        let value = T::deserialize(d)?;
        value
            .check_value(self.name)
            .and_then(|()| (self.check)(self.name, &value))
            .map_err(FormError::into_de)?;
        Ok(value)
    }
}
