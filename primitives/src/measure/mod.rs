//! Measuring and storing: nodes that take a value from the percepts (or from values
//! already stored) and store it under a name for later nodes (see
//! [`deft_framework::store`]).

mod line_yaw;
mod sensed;

pub use line_yaw::{LineYaw, LineYawForm};
pub use sensed::{Measurand, Measure, MeasureForm};
