//! The Zebra ZERO's six-joint arm: geometry and kinematics ([`ArmKinematics`]), the
//! host's resolution of a tool-frame twist into joint rates ([`resolve_twist`]), and
//! each joint's drive train with its servo, friction and backlash ([`JointDrive`]),
//! where each link starts inside its backlash ([`BacklashStart`]); [`Arm`] holds the
//! six together.

mod chain;
mod config;
mod drive;
mod kinematics;
mod resolve;
mod settle;

pub use chain::Arm;
pub use config::{ArmConfig, BacklashStart, DEFAULT_SERVO_BANDWIDTH_HZ, JointConfig, N_JOINTS};
pub use drive::{JointDrive, coulomb_step};
pub use kinematics::{ArmKinematics, JointVector};
pub use resolve::{Resolution, damping_for, resolve_twist};
pub use settle::{BACKLASH_STREAM, link_offsets_in_backlash};
