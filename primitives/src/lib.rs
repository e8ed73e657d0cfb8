//! deft-primitives: perception and control primitives. A primitive sees a plant only
//! through [`deft_framework::Percepts`] and asks for motion only through an
//! [`deft_framework::Effort`], so it runs on any plant that provides what it needs.
//!
//! - [`motion`]: kinematic servoing of the tool frame from its sensed pose (the robot
//!   as a velocity-controlled integrator, §4.2.1).
//! - [`grasp`]: the force-feedback grasp primitives of §4.2.2 (eq 4.3–4.5) on the
//!   fingers' normal-force channel.

pub mod analysis;
pub mod detect;
pub mod grasp;
pub mod motion;
pub mod perception;

pub use grasp::{IncreaseGraspForce, MakeContact, MakeTwoFingerContact};
pub use motion::{MoveTo, StayOnLine, TurnTo};
