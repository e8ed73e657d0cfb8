//! What a task senses in one control tick: a typed snapshot whose every field carries
//! its sample time. A field is `None` when the plant has no such sensor or it has not
//! delivered a first sample yet.

use nalgebra::{Isometry3, Vector3};
use serde::Serialize;

use crate::sample::Stamped;
use crate::time::Nanos;

/// Number of fingers a gripper in deft has (both plants are two-fingered).
pub const N_FINGERS: usize = 2;

/// The tool frame's measured state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolState {
    /// Pose of the tool frame (midway between the fingertips) in the robot base frame.
    pub pose_in_base: Isometry3<f64>,
    /// Distance between the fingertips' contact surfaces, m.
    pub opening_m: f64,
}

impl Default for ToolState {
    fn default() -> Self {
        ToolState {
            pose_in_base: Isometry3::identity(),
            opening_m: 0.0,
        }
    }
}

/// A force and torque, in a frame the field documents.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Wrench {
    /// Force, N.
    pub force_n: Vector3<f64>,
    /// Torque, N·m.
    pub torque_nm: Vector3<f64>,
}

/// What one finger senses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FingerPercepts {
    /// Normal contact force on the fingertip, N (coarse sensing: a force sensor or the
    /// sum of a tactile array).
    pub contact_force_n: Option<Stamped<f64>>,
}

/// The typed snapshot of everything sensed at one control tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Percepts {
    /// Control-tick time at which this snapshot was assembled.
    pub time_ns: Nanos,
    /// The tool frame's pose and the jaw opening.
    pub tool: Option<Stamped<ToolState>>,
    /// Wrist force/torque, in the tool frame, acting on the hand from the world.
    pub wrist: Option<Stamped<Wrench>>,
    /// Per finger: index 0 is the finger on the tool's +y side, 1 on the −y side.
    pub fingers: [FingerPercepts; N_FINGERS],
}

impl Percepts {
    /// Largest force magnitude any force-sensing channel reports now, N
    /// (`None` if the plant senses no force at all).
    pub fn largest_force_n(&self) -> Option<f64> {
        let wrist = self.wrist.map(|w| w.value.force_n.norm());
        let fingers = self
            .fingers
            .iter()
            .filter_map(|f| f.contact_force_n.map(|s| s.value.abs()));
        wrist.into_iter().chain(fingers).reduce(f64::max)
    }
}
