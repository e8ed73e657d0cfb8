//! The integrator plant: the tool frame as a velocity integrator, a parallel-jaw grip,
//! and a rigid box between the jaws.
//!
//! This is the robot model under which vision servoing is derived (thesis §4.2.1): the
//! robot is a velocity-controlled device that acts as a pure integrator. It serves the
//! framework's tests and first examples; it does not stand in for the real plants (no
//! joints, no friction or backlash, no arm dynamics).
//!
//! - **Tool** ([`IntegratorConfig::lag_time_constant_s`] and the speed limits): the
//!   commanded tool-frame twist, through an optional first-order lag per axis and then
//!   the speed limits, is the actual twist; it is integrated each physics step as
//!   `p += R·v·dt`, `R ← R·exp(ω·dt)` (body-fixed). The grip axis integrates the jaw
//!   opening within `[min_opening_m, max_opening_m]`.
//! - **Fingers**: two cuboid pads on the tool y axis (the jaw axis; tool z is the
//!   approach axis), finger 0's inner face at y = +opening/2, finger 1's at −opening/2.
//!   The jaws are kinematic: closing on the box is not stopped by it, the squeeze just
//!   grows with the overlap (a stiff penalty contact, `f = k·δ + c·δ̇`).
//! - **Box** ([`BoxConfig`]): quasi-static. It rests where it is on the table until the
//!   jaws hold it (both pads touching and `μ·(f0 + f1) ≥ m·g`), then moves rigidly with
//!   the tool; when the friction capacity drops below its weight it falls straight back
//!   onto the table. The table stops a held box, and does not touch the fingers.
//! - **Tactile fingertips** (optional, [`IntegratorConfig::tactile_tips`], `fingers:
//!   Tactile` in a file): a 15.7 mm cylinder per jaw, axis along tool x, with the 8×8
//!   array of `crate::sensors::tactile` (the planar hand's), in place of the pad; why
//!   cylinders, and their contact, in `tips.rs`.
//! - **Sensors**: `ToolPose` (pose and opening) and `FingerForce` (normal force per
//!   finger, noisy and quantised), each a [`deft_framework::SampledChannel`] with its
//!   own period, latency and seeded noise; with tactile fingertips, `TactileArray`. No
//!   wrist sensor.
//! - **Truth**: box pose, the true normal force per pad, and the net force and torque
//!   (about the box centre) the pads exert on the box: the normal forces plus, while the
//!   box is held off the table, the friction carrying its weight.
//! - **File form** ([`IntegratorForm`], `Integrator(...)` in a scenario): the fields a
//!   scenario sets, mapped onto an [`IntegratorConfig`]; a world whose jaws would start
//!   inside the box is rejected there, at `opening`.

mod config;
mod contact;
mod form;
mod grasp;
mod kinematics;
mod plant;
mod sensors;
mod start;
mod tips;
mod validate;

pub use config::{BoxConfig, FingerForceSensorConfig, IntegratorConfig, ToolPoseSensorConfig};
pub use form::{BoxForm, FingerChoice, IntegratorForm, ObjectForm};
pub use plant::IntegratorPlant;
pub use validate::IntegratorConfigError;
