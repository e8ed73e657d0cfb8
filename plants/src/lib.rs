//! deft-plants: simulated robots, worlds and sensor physics for deft.
//!
//! - `config_check`: the range checks and the field-naming error shared by the
//!   plants' and their sensors' config validators (crate-private).
//! - `form_time`: a scenario file's rates and durations as nanoseconds, with errors at
//!   the field (crate-private).
//! - [`hand`]: the planar two-fingered hand of chapter 5 and its world.
//! - [`integrator`]: the tool frame as a velocity integrator with a parallel-jaw grip
//!   and a rigid box, for the framework's tests and first examples.
//! - [`geometry`]: the one place where nalgebra types cross into parry's.
//! - [`noise`]: seeded sensor noise and quantisation shared by every plant.
//! - [`rig`]: one instrumented fingertip on a driven two-axis stage against a plate,
//!   slide, pin or box: the apparatus of the thesis's §2 and §3 sensor experiments.
//! - [`sensors`]: sensor physics (tactile array, fingertip force/torque, stress rate,
//!   skin accelerometer and finger force sensor).
//! - [`zebra`]: the Zebra-Zero arm with its screw gripper, wrist sensor, stereo
//!   cameras and the objects of chapter 4.

#![warn(missing_docs)]

pub(crate) mod config_check;
pub(crate) mod form_time;
pub mod geometry;
pub mod hand;
pub mod integrator;
pub mod noise;
pub mod rig;
pub mod sensors;
pub mod zebra;
