//! [`TouchedAngles`]: each contact's angle on its fingertip, from the tactile arrays.

use deft_framework::{N_FINGERS, Percepts};

use crate::perception::localize::Localizer;

/// Least force on an array for its frame to locate a contact, N: below it the frame is
/// noise (the arrays detect about 0.1 g; a grasp presses with tenths of a newton).
const MIN_ARRAY_FORCE_N: f64 = 0.05;

/// Each finger's latest measured contact angle φ = α/ρ (§4.2.2, the thresholded
/// centroid at 50 %), rad. A finger whose array has shown no contact yet keeps θ = 0,
/// the assumption without touch; an angle, once measured, is kept through frames that
/// show none (a contact lost for a frame has not moved).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TouchedAngles {
    angle_rad: [f64; N_FINGERS],
    measured: [bool; N_FINGERS],
}

impl TouchedAngles {
    /// Forgets every measurement.
    pub fn reset(&mut self) {
        *self = TouchedAngles::default();
    }

    /// Reads the fingers' latest tactile frames.
    pub fn update(&mut self, percepts: &Percepts) {
        for (i, finger) in percepts.fingers.iter().enumerate() {
            let located = Localizer::default().locate_finger(finger, MIN_ARRAY_FORCE_N);
            if let Some(estimate) = located.filter(|e| e.value.object_angle_rad.is_finite()) {
                self.angle_rad[i] = estimate.value.object_angle_rad;
                self.measured[i] = true;
            }
        }
    }

    /// The angles, rad (0 for a finger not yet measured).
    pub fn angles_rad(&self) -> [f64; N_FINGERS] {
        self.angle_rad
    }

    /// The object's yaw relative to the fingertips' frames, rad: the mean of the two
    /// angles (a parallel-sided object is touched at θ = ξ by both fingers), once both
    /// are measured.
    pub fn object_yaw_rad(&self) -> Option<f64> {
        (self.measured[0] && self.measured[1])
            .then(|| 0.5 * (self.angle_rad[0] + self.angle_rad[1]))
    }
}
