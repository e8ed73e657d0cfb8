//! Sensor physics shared by every plant: true contact state in, raw signals out (§2, §3).
//! Perception (signal → location, force, events) lives in deft-primitives, so a
//! primitive works on any plant that provides the signal.

pub mod contact_patch;
pub mod fingertip_ft;
pub mod low_pass;
pub mod lumped_finger;
pub mod stress_rate;
pub mod tactile;
