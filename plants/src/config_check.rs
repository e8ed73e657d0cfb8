//! The checks shared by the plants' and their sensors' config validators: one error
//! shape naming the offending field, and the range checks every config repeats. Each config keeps its own
//! public error type and converts an [`InvalidField`] into it with `?`.

use std::fmt::Debug;

use thiserror::Error;

use deft_framework::SampleRate;

/// A config field out of range: the field, its value as given, and what it must be.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("`{field}` = {value} {requirement}")]
pub struct InvalidField {
    /// The offending field, as a path from the config (`object.mass_kg`).
    pub field: &'static str,
    /// Its value as given (its `Debug` form).
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

/// Fails with `field` = `value` and what it must be.
pub fn reject(
    field: &'static str,
    value: impl Debug,
    requirement: &'static str,
) -> Result<(), InvalidField> {
    Err(InvalidField {
        field,
        value: format!("{value:?}"),
        requirement,
    })
}

/// The value must be finite.
pub fn finite(field: &'static str, value: f64) -> Result<(), InvalidField> {
    if value.is_finite() {
        Ok(())
    } else {
        reject(field, value, "must be finite")
    }
}

/// The value must be finite and > 0.
pub fn positive(field: &'static str, value: f64) -> Result<(), InvalidField> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        reject(field, value, "must be positive")
    }
}

/// The value must be finite and ≥ 0.
pub fn non_negative(field: &'static str, value: f64) -> Result<(), InvalidField> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        reject(field, value, "must not be negative")
    }
}

/// The value must be finite and within `[min, max]` (the field's docs say why).
pub fn within(field: &'static str, value: f64, min: f64, max: f64) -> Result<(), InvalidField> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(())
    } else {
        reject(
            field,
            value,
            "is outside its allowed range (see the field's docs)",
        )
    }
}

/// A sample rate must have a positive period.
pub fn rate(field: &'static str, rate: SampleRate) -> Result<(), InvalidField> {
    if rate.period_ns == 0 {
        reject(field, rate, "must have a positive period_ns")
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_field_and_the_requirement() {
        assert_eq!(positive("a", 1.0), Ok(()));
        assert_eq!(non_negative("a", 0.0), Ok(()));
        let message = |r: Result<(), InvalidField>| r.unwrap_err().to_string();
        assert_eq!(message(positive("a", 0.0)), "`a` = 0.0 must be positive");
        assert_eq!(message(positive("a", f64::NAN)), "`a` = NaN must be finite");
        assert_eq!(
            message(non_negative("b", -1.0)),
            "`b` = -1.0 must not be negative"
        );
        assert_eq!(
            message(non_negative("b", f64::INFINITY)),
            "`b` = inf must be finite"
        );
        assert_eq!(
            message(finite("c", f64::NEG_INFINITY)),
            "`c` = -inf must be finite"
        );
        let zero = SampleRate {
            period_ns: 0,
            latency_ns: 0,
        };
        assert_eq!(rate("d", zero).unwrap_err().field, "d");
        assert_eq!(within("e", 0.5, 0.0, 0.5), Ok(()));
        assert_eq!(
            message(within("e", 0.6, 0.0, 0.5)),
            "`e` = 0.6 is outside its allowed range (see the field's docs)"
        );
    }
}
