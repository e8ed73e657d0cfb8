//! The safety layer: a robot's reflexes, independent of task and plant.
//!
//! Every control tick, before the task is ticked, the [`SafetyMonitor`] checks what is
//! *sensed* (a real robot cannot see the truth) against the run's [`SafetyLimits`]: each
//! finger's normal force, the wrist force and torque, the tool's speed and acceleration
//! (differenced from the sensed tool pose) and the grip force. Crossing one stops the run
//! at once with a [`SafetyStop`] naming the limit, the sensed value and the limit. A
//! scenario sets the limits (`limits: Limits(...)`, [`LimitsForm`]); whatever it leaves
//! out comes from the plant's defaults ([`crate::PlantSpec::safety`]), chosen from its
//! hardware.

mod form;
mod limits;
mod monitor;

pub use form::LimitsForm;
pub use limits::{Limit, SafetyLimits, SafetyStop};
pub use monitor::SafetyMonitor;
