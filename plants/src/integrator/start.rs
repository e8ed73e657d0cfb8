//! Whether the integrator's world at time 0 is possible: jaws that start inside the box
//! would meet it with a penalty force of `k·δ` at the first step (a 5 mm overlap is a
//! 25 N spike at the default stiffness), which no scenario means.

use nalgebra::Vector3;

use deft_framework::N_FINGERS;

use super::config::IntegratorConfig;
use super::contact::Pads;
use super::grasp::BoxState;

/// Overlap below which pads and box count as touching, not overlapping, m: absorbs the
/// rounding of the pose products (its force, 5 µN at the default stiffness, is far below
/// the finger force sensor's resolution).
const TOUCHING_TOLERANCE_M: f64 = 1e-9;

/// How the pads overlap the box at time 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StartOverlap {
    /// The finger whose pad overlaps deepest.
    pub finger: usize,
    /// Its overlap depth, m.
    pub depth_m: f64,
    /// The box's extent along the tool's jaw axis, m: an opening above it clears the box
    /// when the tool is centred on it.
    pub box_across_jaws_m: f64,
}

/// The deepest pad–box overlap of `config`'s world at time 0, if any pad starts inside
/// the box (found with the plant's own contact model, so it rejects exactly what would
/// start in penetration).
pub(crate) fn start_overlap(config: &IntegratorConfig) -> Option<StartOverlap> {
    let object = BoxState::initial(config.object.as_ref()?);
    let tool = &config.initial_tool_pose_in_base;
    let contacts = Pads::of(config).contacts(
        tool,
        config.initial_opening_m,
        object.shape(),
        &object.pose_in_base(),
    );
    let (finger, depth_m) = (0..N_FINGERS)
        .filter_map(|f| contacts[f].map(|c| (f, c.penetration_m)))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    if depth_m <= TOUCHING_TOLERANCE_M {
        return None;
    }
    let jaw_axis = tool.rotation * Vector3::y();
    let box_rotation = object.pose_in_base().rotation;
    let size = config.object.as_ref()?.size_m;
    let box_across_jaws_m = (0..3)
        .map(|i| jaw_axis.dot(&(box_rotation * Vector3::ith(i, 1.0))).abs() * size[i])
        .sum();
    Some(StartOverlap {
        finger,
        depth_m,
        box_across_jaws_m,
    })
}
