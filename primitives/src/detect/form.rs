//! What the detectors' file forms share: a built detector (or what is wrong with it)
//! handed to the builder.

use deft_framework::Detector;
use deft_framework::form::{Builder, FormError, Vocabulary};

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
