//! deft-primitives: perception and control primitives. A primitive sees a plant only
//! through [`deft_framework::Percepts`] and asks for motion only through an
//! [`deft_framework::Effort`], so it runs on any plant that provides what it needs.
//!
//! - [`motion`]: kinematic servoing of the tool frame from its sensed pose (the robot
//!   as a velocity-controlled integrator, §4.2.1).
//! - [`grasp`]: the force-feedback grasp primitives of §4.2.2 (eq 4.3–4.5) on the
//!   fingers' normal-force channel, and the force-float grasp baseline of §4.3.2.
//! - [`reorient`]: the tactile orientation primitives of §4.2.2–§4.4 (feed-forward
//!   reorient, the sensor-space primitive of eq 4.6, rolling about the contact).
//! - [`detect`]: contact, break-of-contact and slip detectors (§2.3–2.4).
//! - [`stiffness`]: hold, move, rotate and release a grasped object under Cartesian
//!   object stiffness control (§5.2).
//! - [`vision`]: the visual feedback primitives of §4.2.1 (point-to-point, point-to-line,
//!   line-to-line) on the stereo image Jacobian (eq 4.1–4.2).
//! - [`measure`]: nodes that store what they measure for later nodes (`into:`).
//! - [`analysis`]: the thesis's analysis formulas as functions (§2 transients; §5
//!   fingertip gain, orientation uncertainty, stiffness error, insertion).
//!
//! Every primitive and detector declares its file form (`MoveToForm as "MoveTo"`, …,
//! [`detect::ContactForm`], …) in its own file, with the field names, defaults, checks
//! and docs a task file uses; a node holds its form, so each field is named once.

#![warn(missing_docs)]

pub mod analysis;
pub mod detect;
pub mod grasp;
pub mod measure;
pub mod motion;
pub mod perception;
pub mod reorient;
pub mod stiffness;
pub mod vision;

#[cfg(test)]
mod form_testing;

pub use grasp::{
    IncreaseGraspForce, IncreaseGraspForceForm, MakeContact, MakeContactForm, MakeTwoFingerContact,
    MakeTwoFingerContactForm, ServoFloat, ServoFloatForm,
};
pub use measure::{LineYaw, LineYawForm, Measurand, Measure, MeasureForm};
pub use motion::{MoveTo, MoveToForm, StayOnLine, StayOnLineForm, TurnTo, TurnToForm};
pub use reorient::{
    Reorient, ReorientForm, RollAboutContact, RollAboutContactForm, SensorSpace, SensorSpaceForm,
};
pub use stiffness::{
    HoldObject, HoldObjectForm, MoveObject, MoveObjectForm, Release, ReleaseForm, RotateObjectTo,
    RotateObjectToForm, StiffnessForm,
};
pub use vision::{
    LineToLine, LineToLineForm, PointToLine, PointToLineForm, PointToPoint, PointToPointForm,
};
