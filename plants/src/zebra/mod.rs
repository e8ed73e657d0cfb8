//! The Zebra-Zero arm of thesis chapter 4 (§4.3.1) and its world: a 6-axis arm
//! velocity-controlled in the tool frame through joint servos with friction and
//! backlash, a screw-driven parallel-jaw gripper whose cylindrical fingertips carry the
//! 8×8 tactile arrays, a wrist force/torque sensor, two calibrated cameras with a
//! feature tracker, and the objects of §4.3: an instrumented rod, a right-angle plate,
//! and a pen and a floppy disk held by a human hand.
//!
//! Frames (shared by every part, see [`interface`]):
//!
//! - **base**: the robot base, z up (against gravity).
//! - **tool**: midway between the fingertips' contact surfaces; z the approach axis
//!   (from the wrist towards the fingertips), y the jaw axis (finger 0 on +y, finger 1
//!   on −y), x = y × z, which is the fingertips' cylinder axis. The gripper's plane is
//!   the tool's y–z plane: an object's orientation the touch sensors see (φ = α/ρ,
//!   §4.2.2) is a rotation about tool x.
//! - **fingertip i**: origin on the cylinder axis at the middle of its length; z along
//!   the cylinder axis (tool x), x the outward normal at θ = 0 (pointing at the other
//!   finger), y = z × x the direction of increasing θ. This is the frame of
//!   [`deft_framework::TactileFrame`] and [`deft_framework::ContactPoint`].
//!
//! The parts built so far:
//!
//! - [`arm`]: kinematics, the host's twist resolution, the joint drives.
//! - [`gripper`]: the screw gripper.
//! - [`wrist`]: the wrist force/torque sensor.
//! - [`sensors`]: the tool pose from the encoders and the fingertips' arrays.
//! - [`world`]: the objects of §4.3 and their contact with the fingertips.
//! - [`cameras`]: the calibrated stereo cameras and the feature tracker.
//! - [`ZebraZeroConfig`], [`ZebraZeroPlant`] and its file form [`ZebraZeroForm`].

pub mod arm;
pub mod cameras;
mod config;
mod form;
pub mod gripper;
pub mod interface;
mod plant;
pub mod sensors;
pub mod world;
pub mod wrist;

#[cfg(test)]
mod tests;

pub use config::{
    DEFAULT_CABLE_GAIN_FACTOR, DEFAULT_CABLE_NOISE_SIGMA_V, ForceFloatConfig, ZebraConfigError,
    ZebraZeroConfig, zebra_tactile_array,
};
pub use form::{
    ArmForm, BacklashStartForm, ForceFloatForm, GripperForm, TipsForm, WristForm, ZebraZeroForm,
};
pub use plant::{ARM_JOINTS, ZebraZeroPlant, fingertip_poses};
