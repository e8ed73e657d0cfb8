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

/// The shortest physics step a file may ask for, ns (10 µs): a step of 1 ns would make
/// a 15 s run take 1.5e10 steps, hanging `deft run` (found by the fuzzer); the plants'
/// finest step in use is 100 µs.
pub const MIN_PHYSICS_STEP_NS: Nanos = 10_000;

/// The physics step `s` written in the field `field`: at least [`MIN_PHYSICS_STEP_NS`]
/// (a step that rounds to 0 ns would never advance the plant at all).
pub fn physics_step(s: f64, field: &'static str) -> Result<Nanos, FormError> {
    let at = [Seg::Field(field)];
    match seconds_to_nanos(s) {
        Some(n) if n >= MIN_PHYSICS_STEP_NS => Ok(n),
        Some(n) if n > 0 => Err(FormError::new(format!(
            "{field} {s} s is shorter than the shortest physics step, 1e-5 s"
        ))
        .with_help("use a physics step of 1e-5 s (10 µs) or more")
        .at(&at)),
        _ => Err(FormError::new(format!("{field} rounds to 0 ns")).at(&at)),
    }
}
