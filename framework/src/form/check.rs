//! The checks a form's fields name in `#[check(...)]`. Each takes the field's name as
//! the file writes it (for the message) and its value, and runs while the file is read,
//! so ron reports the error at the value's line and column.

use super::error::{FormError, Seg};
use crate::time::{Nanos, seconds_to_nanos};

/// The seconds written in the field `name` on the nanosecond clock, or an error at that
/// field (for a span no check bounded small enough to fit).
pub fn nanos_at(name: &'static str, seconds: f64) -> Result<Nanos, FormError> {
    seconds_to_nanos(seconds).ok_or_else(|| {
        FormError::new(format!(
            "`{name}` is out of range: {seconds:e} s does not fit the nanosecond clock"
        ))
        .at(&[Seg::Field(name)])
    })
}

/// Every number must be finite (applied to every number of every form).
pub fn finite(name: &'static str, x: &f64) -> Result<(), FormError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(
            FormError::new(format!("`{name}` is {x}: every number must be finite"))
                .with_help("write a finite number in SI units"),
        )
    }
}

/// `#[check(positive)]`: the number must be > 0.
pub fn positive(name: &'static str, x: &f64) -> Result<(), FormError> {
    if *x > 0.0 || !x.is_finite() {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be greater than 0, got {x}"
        )))
    }
}

/// `#[check(positive_if_set)]`: an optional number, if given, must be > 0.
pub fn positive_if_set(name: &'static str, x: &Option<f64>) -> Result<(), FormError> {
    x.as_ref().map_or(Ok(()), |x| positive(name, x))
}

/// `#[check(non_negative)]`: the number must be ≥ 0.
pub fn non_negative(name: &'static str, x: &f64) -> Result<(), FormError> {
    if *x >= 0.0 || !x.is_finite() {
        return Ok(());
    }
    let e = FormError::new(format!("`{name}` must not be negative, got {x}"));
    Err(if name.contains("gain") {
        e.with_help("a negative gain drives away from the goal")
    } else {
        e
    })
}

/// `#[check(non_empty)]`: the text must not be empty.
pub fn non_empty(name: &'static str, s: &str) -> Result<(), FormError> {
    if s.trim().is_empty() {
        Err(FormError::new(format!("`{name}` must not be empty")))
    } else {
        Ok(())
    }
}

/// `#[check(positive_pair)]`: both numbers of a pair must be greater than 0.
pub fn positive_pair(name: &'static str, v: &(f64, f64)) -> Result<(), FormError> {
    if v.0 > 0.0 && v.1 > 0.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must have both values greater than 0, got ({}, {})",
            v.0, v.1
        )))
    }
}

/// `#[check(non_negative_pair)]`: neither number of a pair may be negative.
pub fn non_negative_pair(name: &'static str, v: &(f64, f64)) -> Result<(), FormError> {
    if v.0 >= 0.0 && v.1 >= 0.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must have both values at least 0, got ({}, {})",
            v.0, v.1
        )))
    }
}

/// `#[check(non_negative_triple)]`: no component of a triple (gains per axis) may be
/// negative.
pub fn non_negative_triple(name: &'static str, v: &(f64, f64, f64)) -> Result<(), FormError> {
    let (a, b, c) = *v;
    if [a, b, c].iter().all(|x| *x >= 0.0) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must have every component at least 0, got ({a}, {b}, {c})"
        )))
    }
}

/// `#[check(nonzero_vector)]`: a direction must have a length, and one that can be
/// computed: a component of 1e308 overflows the length to infinity, and the normalised
/// direction to zero (found by the fuzzer: a `StayOnLine` sent a NaN command).
pub fn nonzero_vector(name: &'static str, v: &(f64, f64, f64)) -> Result<(), FormError> {
    let norm = (v.0 * v.0 + v.1 * v.1 + v.2 * v.2).sqrt();
    let finite = v.0.is_finite() && v.1.is_finite() && v.2.is_finite();
    if finite && norm == f64::INFINITY {
        Err(FormError::new(format!(
            "`{name}` is too long to normalise: give a direction of ordinary length"
        )))
    } else if norm.is_finite() && norm < 1e-9 {
        Err(FormError::new(format!(
            "`{name}` must be a non-zero direction"
        )))
    } else {
        Ok(())
    }
}

/// `#[check(magnitude_at_most(limit))]`: the number must lie in [−limit, limit].
pub fn magnitude_at_most(limit: f64) -> impl Fn(&'static str, &f64) -> Result<(), FormError> {
    move |name, x| {
        if x.is_finite() && x.abs() > limit {
            Err(FormError::new(format!(
                "`{name}` must lie between -{limit} and {limit}, got {x}"
            )))
        } else {
            Ok(())
        }
    }
}

/// `#[check(at_most(limit))]`: the number must be ≤ `limit`.
pub fn at_most(limit: f64) -> impl Fn(&'static str, &f64) -> Result<(), FormError> {
    move |name, x| {
        if x.is_finite() && *x > limit {
            Err(FormError::new(format!(
                "`{name}` must be at most {limit}, got {x}"
            )))
        } else {
            Ok(())
        }
    }
}

/// `#[check(duration)]`: a time span of at most an hour, s.
pub fn duration(name: &'static str, x: &f64) -> Result<(), FormError> {
    non_negative(name, x)?;
    at_most(3600.0)(name, x)
}

/// `#[check(index_below(2, "finger", "fingers are 0 and 1"))]`: the index must be below
/// `n`; the message names `what` is indexed and `which` indices there are.
pub fn index_below(
    n: usize,
    what: &'static str,
    which: &'static str,
) -> impl Fn(&'static str, &u8) -> Result<(), FormError> {
    move |_, i| {
        if usize::from(*i) < n {
            Ok(())
        } else {
            Err(FormError::new(format!("there is no {what} {i}: {which}")))
        }
    }
}
