//! The error the chapter-5 analysis functions return for inputs they cannot evaluate.

use std::fmt;

/// An input an analysis function cannot evaluate: not a finite number, out of its
/// physical range, or a degenerate geometry. Carries the input's name (as the function
/// names its parameter, with its unit) and why it was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisInputError {
    /// The parameter, as the function names it (`tip_radius_m`).
    pub input: &'static str,
    /// What is wrong with it, as a person reads it.
    pub reason: String,
}

impl AnalysisInputError {
    /// An error about `input`.
    pub fn new(input: &'static str, reason: impl Into<String>) -> Self {
        AnalysisInputError {
            input,
            reason: reason.into(),
        }
    }
}

impl fmt::Display for AnalysisInputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}` {}", self.input, self.reason)
    }
}

impl std::error::Error for AnalysisInputError {}

/// `Ok` if `value` is finite.
pub(crate) fn finite(input: &'static str, value: f64) -> Result<f64, AnalysisInputError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AnalysisInputError::new(
            input,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// `Ok` if `value` is finite and ≥ 0.
pub(crate) fn non_negative(input: &'static str, value: f64) -> Result<f64, AnalysisInputError> {
    match finite(input, value)? {
        v if v >= 0.0 => Ok(v),
        v => Err(AnalysisInputError::new(
            input,
            format!("must not be negative, got {v}"),
        )),
    }
}

/// `Ok` if `value` is finite and > 0.
pub(crate) fn positive(input: &'static str, value: f64) -> Result<f64, AnalysisInputError> {
    match finite(input, value)? {
        v if v > 0.0 => Ok(v),
        v => Err(AnalysisInputError::new(
            input,
            format!("must be greater than 0, got {v}"),
        )),
    }
}
