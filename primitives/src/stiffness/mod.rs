//! The object-stiffness primitives of chapter 5: a grasped object held, moved, rotated
//! and inserted under Salisbury's Cartesian object stiffness control (§5.2, eq 5.1–5.5),
//! then released.
//!
//! A primitive here asks for [`deft_framework::ControlMode::ObjectStiffness`] with the
//! gains, centre of compliance (CC) and grasp force of its [`StiffnessForm`], and moves
//! the controller's desired object pose with the command velocity (`vx vy wz`: the
//! set-point's velocity in the base frame of the hand's plane). Entering the mode, the
//! plant's controller adopts the object pose it estimates as the desired pose (the
//! gentle option of §5.4.4); [`RotateObjectTo`] is the fast option, servoing the
//! touch-measured yaw to a goal.
//!
//! The controller's view of the grasp is the grasp model the primitive sends: assumed
//! (contacts at θ = 0 on both fingertips, all a hand without touch can do) or measured
//! by touch each tactile frame ([`GraspModelForm::Touch`]). The physics always uses the
//! truth, so an assumed model on a tipped object leaves the error of §5.4.3 in place.

mod gains;
mod hold;
mod move_object;
mod release;
mod rotate_to;
mod touch;

pub use gains::{GraspModelForm, StiffnessForm};
pub use hold::{HoldObject, HoldObjectForm};
pub use move_object::{MoveObject, MoveObjectForm};
pub use release::{Release, ReleaseForm};
pub use rotate_to::{RotateObjectTo, RotateObjectToForm};
pub use touch::TouchedAngles;

#[cfg(test)]
mod testing;
