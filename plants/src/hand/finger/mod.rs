//! The fingers of the planar hand (see [`super`] for the frames): two 2-DOF direct-drive
//! five-bar parallel linkages whose fingertips keep their orientation, with joint
//! friction, amplifier limits, joint sensing, and the 500 Hz servo with its controllers.
//!
//! **The model, one physics step** ([`Hand::step`]):
//! 1. If a servo tick falls due, each finger's joint sensors are sampled (angle with
//!    noise and converter quantisation, velocity from the differentiating amplifier),
//!    the measured tips follow by forward kinematics, the controller of the command's
//!    mode turns them into a force per tip, and `τ = Jᵀ(q_measured)·f` goes through the
//!    amplifiers (saturation at the peak, 12-bit quantisation) to be held until the next
//!    tick.
//! 2. Each finger's joints integrate `M(q)·q̈ = τ_motor + Jᵀ·f_load − friction − …` over
//!    the step, with Coulomb friction solved implicitly for true stick.
//!
//! The physics uses the true joint state, the controllers only the sensed one and the
//! task's grasp model, so a wrong grasp model gives real kinematic errors (§5.4.3).
//!
//! **Parts.**
//! - [`linkage`]: geometry, forward and inverse kinematics, Jacobian; finger 1 mirrors
//!   finger 0 about the hand's centre line.
//! - [`drive`]: the mass model (counterbalanced linkage, no gravity torque), viscous and
//!   Coulomb friction, amplifiers; [`friction`]: the implicit stick–slip step.
//! - [`sensing`]: joint angle and velocity sensors.
//! - [`servo`]: tick scheduling and mode switching; [`tip_stiffness`]: the fingertip
//!   velocity servo and its stiffness law; [`object_stiffness`]: Cartesian object
//!   stiffness control with its grasp matrix.
//! - [`one_finger`]: one finger's parts together; [`hand`]: both fingers and the servo;
//!   [`config`]: the parameters and their check.
//!
//! **Defaults** (the thesis's hand; link lengths and masses, which the thesis does not
//! give, are a plausible desk-sized direct-drive finger): 80 mm links, reflected tip
//! mass ≈ 0.069 kg at home, joint Coulomb friction equivalent to 0.1 N at the tip, peak
//! 3.5 N, resolution 3.5 N / 2048 = 0.0017 N, position noise 0.03 mm peak to peak, a
//! 150 Hz velocity amplifier, servo at 500 Hz, fingertip stiffness 300 N/m with 5 N·s/m.

pub mod config;
pub mod drive;
pub mod friction;
pub mod hand;
pub mod linkage;
pub mod object_stiffness;
pub mod one_finger;
pub mod sensing;
pub mod servo;
pub mod tip_stiffness;

#[cfg(test)]
mod tests;

pub use config::{HandConfig, HandConfigError};
pub use drive::DriveConfig;
pub use hand::Hand;
pub use linkage::LinkageConfig;
pub use sensing::SensingConfig;
pub use servo::ServoConfig;
pub use tip_stiffness::TipStiffnessConfig;
