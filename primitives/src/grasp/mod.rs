//! The tactile grasp primitives of §4.2.2 on the fingers' normal-force channel
//! (`Percepts::fingers[i].contact_force_n`: the sum of a tactile array, or a finger
//! force sensor, whichever the plant has).
//!
//! Sign conventions: finger 0 sits on the tool's +y side, finger 1 on −y; the `grip`
//! axis is the opening rate of the jaws (positive opens). Eq 4.3's finger velocities
//! `vᵢ` are taken as each finger's *closing* speed `cᵢ`, so eq 4.4 becomes
//! `vy = (c₁ − c₀)/2` for the tool and `grip = −(c₀ + c₁)` for the jaws.

mod increase_grasp_force;
mod make_contact;
mod servo_float;
mod two_finger_contact;

pub use increase_grasp_force::{IncreaseGraspForce, IncreaseGraspForceForm};
pub use make_contact::{MakeContact, MakeContactForm};
pub use servo_float::{ServoFloat, ServoFloatForm};
pub(crate) use two_finger_contact::two_finger_rates;
pub use two_finger_contact::{MakeTwoFingerContact, MakeTwoFingerContactForm};

use deft_framework::{N_FINGERS, Percepts};

/// Both fingers' latest normal forces, N, once both have delivered a sample.
pub(crate) fn finger_forces(percepts: &Percepts) -> Option<[f64; N_FINGERS]> {
    let f0 = percepts.fingers[0].contact_force_n?.value;
    let f1 = percepts.fingers[1].contact_force_n?.value;
    Some([f0, f1])
}

#[cfg(test)]
fn percepts_with_forces(f0: f64, f1: f64) -> Percepts {
    use deft_framework::{FingerPercepts, Stamped};
    let finger = |f| FingerPercepts {
        contact_force_n: Some(Stamped {
            value: f,
            sampled_ns: 0,
            fresh: true,
        }),
        ..FingerPercepts::default()
    };
    Percepts {
        fingers: [finger(f0), finger(f1)],
        ..Percepts::default()
    }
}
