//! What the detectors' file forms share: seconds as the nanosecond clock counts them,
//! and a built detector (or what is wrong with it) handed to the builder.

use deft_framework::form::{Builder, FormError, Seg, Vocabulary};
use deft_framework::{Detector, Nanos, seconds_to_nanos};

/// The field `name` (seconds) in nanoseconds, or an error at it. The forms check their
/// time spans while reading, so this fails only for a span no check bounded.
pub(super) fn nanos(name: &'static str, seconds: f64) -> Result<Nanos, FormError> {
    seconds_to_nanos(seconds).ok_or_else(|| {
        FormError::new(format!(
            "`{name}` is out of range: {seconds:e} s does not fit the nanosecond clock"
        ))
        .at(&[Seg::Field(name)])
    })
}

/// `built` boxed, or its error reported through `b`.
pub(super) fn boxed<D: Detector + 'static, V: Vocabulary>(
    built: Result<D, FormError>,
    b: &mut dyn Builder<V>,
) -> Option<Box<dyn Detector>> {
    match built {
        Ok(d) => Some(Box::new(d)),
        Err(e) => {
            b.error(e);
            None
        }
    }
}
