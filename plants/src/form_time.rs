//! A scenario file's rates and durations as the framework's nanoseconds, each failure
//! placed at the field that gave the number: shared by the plants' file forms
//! (crate-private).

use deft_framework::form::{FormError, Seg};
use deft_framework::{Nanos, hertz_to_period, seconds_to_nanos};

/// The period of the rate `hz` written in the field `field`.
pub fn period(hz: f64, field: &'static str) -> Result<Nanos, FormError> {
    hertz_to_period(hz).ok_or_else(|| {
        FormError::new(format!("{field} {hz} Hz gives no usable period")).at(&[Seg::Field(field)])
    })
}

/// The physics step `s` written in the field `field`: a step that rounds to 0 ns would
/// never advance the plant.
pub fn physics_step(s: f64, field: &'static str) -> Result<Nanos, FormError> {
    seconds_to_nanos(s)
        .filter(|&n| n > 0)
        .ok_or_else(|| FormError::new(format!("{field} rounds to 0 ns")).at(&[Seg::Field(field)]))
}
