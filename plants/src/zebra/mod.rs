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

pub mod cameras;
pub mod interface;
pub mod world;
