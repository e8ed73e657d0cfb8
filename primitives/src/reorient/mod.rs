//! The tactile orientation primitives of chapter 4 (§4.2.2, §4.2.3, §4.4): feed-forward
//! [`Reorient`], the sensor-space primitive [`SensorSpace`] (eq 4.3, 4.4 and 4.6 at once)
//! and the rolling reorientation [`RollAboutContact`] the discussion of §4.4 proposes.
//! Plant-agnostic: they read the tactile arrays' frames and the jaw opening, and command
//! the tool twist about (and, for rolling, along) the tool axes.
//!
//! # The angle and its sign
//!
//! Every primitive here speaks of one angle, φ = α/ρ (§4.2.2): the contact pressure
//! centroid's arc α on the taxel surface, from the fingertip's θ = 0 line, positive
//! towards +θ, over that surface's radius ρ (the frame's own `radius_m`). It is
//! [`ContactEstimate::object_angle_rad`](crate::perception::localize::ContactEstimate)
//! of the thresholded centroid at 50 % (the thesis's localiser, reused, not redone).
//!
//! The frames are those of `plants/src/zebra/mod.rs`: tool z the approach axis, y the jaw
//! axis (finger 0 on +y), x = y × z the fingertips' cylinder axis; fingertip i has z along
//! tool x, x its outward normal at θ = 0 (pointing at the other finger) and y = z × x,
//! the direction of increasing θ. So
//!
//! - finger 0: x_tip = −y_tool, y_tip = x_tool × (−y_tool) = −z_tool;
//! - finger 1: x_tip = +y_tool, y_tip = x_tool × y_tool = +z_tool.
//!
//! A parallel-sided object turned by φ about +x_tool (relative to the tool) has the face
//! towards finger 0 with outward normal (0, cos φ, sin φ) and the face towards finger 1
//! with (0, −cos φ, −sin φ), tool frame. Fingertip i touches where its own outward normal
//! is opposite the face's: for finger 0, (0, −cos θ, −sin θ) = −(0, cos φ, sin φ), for
//! finger 1, (0, cos θ, sin θ) = (0, cos φ, sin φ): **both fingers see θ = φ**, the
//! object's rotation about +x_tool relative to the tool (the mirror-image fingertip frames
//! make the two agree, as [`crate::stiffness`]'s planar hand does). Turning the tool by β
//! about its +x leaves the object at φ − β relative to it, so:
//!
//! - to reach φ = 0 the tool turns through **+φ** about x (`wx` > 0 for φ > 0). The
//!   thesis's "an angle opposite the measured object orientation" is this turn: its
//!   angles are the gripper's orientation with respect to the object (Fig 4.4), which is
//!   −φ here.
//! - eq 4.6, ω = K_ω(φ_des − φ_act) with φ_act the gripper's angle, reads
//!   `wx = angle_gain · (φ − φ_des)` in φ; dφ/dt = −wx, so φ → φ_des.
//!
//! `tests::both_fingers_see_the_objects_rotation_about_tool_x` checks this derivation.

mod feed_forward;
mod roll_about_contact;
mod sensor_space;

pub use feed_forward::{Reorient, ReorientForm};
pub use roll_about_contact::{RollAboutContact, RollAboutContactForm, contact_point_in_tool_m};
pub use sensor_space::{SensorSpace, SensorSpaceForm};

use deft_framework::{Axis, FingerPercepts, N_FINGERS, Percepts, PlantSpec};

use crate::perception::localize::Localizer;

/// The rotation axis of the command space about which the fingertips' cylinders lie:
/// tool x in the tool frame above (the Zebra-Zero, the integrator), and z on a planar
/// plant, one that turns about z and not about x (the planar hand, whose fingertips'
/// axes are its plane's normal, base z = its tool z). Its fingertip frames are the same
/// mirror pair about that axis (finger 0: x_tip = −y_tool, y_tip = z_tip × x_tip; see
/// `plants/src/hand/mod.rs`), so both fingers see θ = φ and the turn is +φ about it as
/// derived above. With no plant known (a task checked on its own), tool x.
///
/// Chosen from what the plant actuates because [`PlantSpec`] carries no fingertip
/// axis: a planar plant cannot turn about an axis in its plane, so the only rotation it
/// actuates is about its normal, along which its round fingertips must lie for a planar
/// grasp.
pub fn fingertip_axis(plant: Option<&PlantSpec>) -> Axis {
    match plant {
        Some(spec) if !spec.actuated.contains(Axis::Wx) && spec.actuated.contains(Axis::Wz) => {
            Axis::Wz
        }
        _ => Axis::Wx,
    }
}

/// One finger's located contact: its angle φ = α/ρ and what it was measured with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FingerContact {
    /// Which finger (0 on the tool's +y side).
    pub finger: usize,
    /// φ = α/ρ, rad (see the module docs for the sign).
    pub angle_rad: f64,
    /// The array's total force, N.
    pub force_n: f64,
    /// Radius of the taxel surface, m (ρ).
    pub radius_m: f64,
}

/// The contact on `finger`, if its tactile frame is loaded with at least
/// `min_force_n` and every number of the estimate is finite (a frame that is not is
/// treated as no frame, so no NaN can reach a command).
pub fn finger_contact(
    index: usize,
    finger: &FingerPercepts,
    min_force_n: f64,
) -> Option<FingerContact> {
    let frame = finger.tactile?;
    let radius_m = frame.value.radius_m;
    let estimate = Localizer::default().locate(&frame.value, min_force_n)?;
    let ok = estimate.object_angle_rad.is_finite()
        && estimate.total_force_n.is_finite()
        && radius_m.is_finite()
        && radius_m > 0.0;
    ok.then_some(FingerContact {
        finger: index,
        angle_rad: estimate.object_angle_rad,
        force_n: estimate.total_force_n,
        radius_m,
    })
}

/// Every finger's located contact (`None` where it has none).
pub fn contacts(percepts: &Percepts, min_force_n: f64) -> [Option<FingerContact>; N_FINGERS] {
    std::array::from_fn(|i| finger_contact(i, &percepts.fingers[i], min_force_n))
}

/// The object's angle φ from whichever fingers are in contact: the mean over them (a
/// parallel-sided object is seen at the same θ by both, see the module docs), or `None`
/// with no contact.
pub fn object_angle_rad(percepts: &Percepts, min_force_n: f64) -> Option<f64> {
    let found = contacts(percepts, min_force_n);
    let (sum, n) = found
        .iter()
        .flatten()
        .fold((0.0, 0.0), |(s, n), c| (s + c.angle_rad, n + 1.0));
    (n > 0.0).then(|| sum / n)
}

/// The located contact pressing hardest, if any: the one a single-contact primitive
/// acts on.
pub fn firmest_contact(percepts: &Percepts, min_force_n: f64) -> Option<FingerContact> {
    contacts(percepts, min_force_n)
        .into_iter()
        .flatten()
        .reduce(|a, b| if b.force_n > a.force_n { b } else { a })
}

#[cfg(test)]
pub(crate) mod testing {
    //! Scripted tactile frames for the tests of this module.

    use deft_framework::{Percepts, Stamped, TACTILE_COLS, TACTILE_ROWS, TactileFrame, ToolState};

    /// The Zebra-Zero's fingertip radius, m (2.54 cm, §4.3.1).
    pub const RHO_M: f64 = 0.0254;

    /// A Gaussian pressure spot of `force_n` at arc `arc_m` (σ 1.5 mm, as a node test's
    /// `TactileContact` draws it) on a 2.54 cm-radius array.
    pub fn contact_frame(arc_m: f64, force_n: f64) -> TactileFrame {
        let mut frame = TactileFrame {
            radius_m: RHO_M,
            ..TactileFrame::default()
        };
        let sigma = 0.0015;
        let mut sum = 0.0;
        for i in 0..TACTILE_ROWS {
            for j in 0..TACTILE_COLS {
                let (s, a) = frame.taxel_position_m(i, j);
                let w = (-((s - arc_m).powi(2) + a * a) / (2.0 * sigma * sigma)).exp();
                frame.pressure_pa[i][j] = w;
                sum += w;
            }
        }
        let scale = force_n / (sum * frame.taxel_area_m2);
        for p in frame.pressure_pa.iter_mut().flatten() {
            *p *= scale;
        }
        frame
    }

    /// A frame whose whole load sits on taxel row `row` (its centroid exactly at
    /// `(row − 3.5)·pitch`), `force_n` in all.
    pub fn row_frame(row: usize, force_n: f64) -> TactileFrame {
        let mut frame = TactileFrame {
            radius_m: RHO_M,
            ..TactileFrame::default()
        };
        let per_taxel = force_n / (TACTILE_COLS as f64 * frame.taxel_area_m2);
        frame.pressure_pa[row] = [per_taxel; TACTILE_COLS];
        frame
    }

    /// A fresh sample of `value`.
    pub fn fresh<T>(value: T) -> Option<Stamped<T>> {
        Some(Stamped {
            value,
            sampled_ns: 0,
            fresh: true,
        })
    }

    /// Percepts with the given tactile frames (and finger forces equal to their totals).
    pub fn with_frames(frames: [Option<TactileFrame>; 2]) -> Percepts {
        let mut p = Percepts::default();
        for (finger, frame) in p.fingers.iter_mut().zip(frames) {
            finger.tactile = frame.and_then(fresh);
            finger.contact_force_n = frame.and_then(|f| fresh(f.total_force_n()));
        }
        p
    }

    /// `p` with the jaw opening `opening_m`.
    pub fn with_opening(mut p: Percepts, opening_m: f64) -> Percepts {
        p.tool = fresh(ToolState {
            opening_m,
            ..ToolState::default()
        });
        p
    }
}

#[cfg(test)]
mod tests {
    use super::testing::*;
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    /// The fingertip frames of `plants/src/zebra/mod.rs` in tool coordinates:
    /// (outward normal at θ = 0, direction of increasing θ).
    fn tip_axes(finger: usize) -> (Vector3<f64>, Vector3<f64>) {
        let z_tip = Vector3::x();
        let x_tip = if finger == 0 {
            -Vector3::y()
        } else {
            Vector3::y()
        };
        (x_tip, z_tip.cross(&x_tip))
    }

    #[test]
    fn both_fingers_see_the_objects_rotation_about_tool_x() {
        for phi in [-0.2, -0.05, 0.1, 0.25] {
            let turn = Rotation3::from_axis_angle(&Vector3::x_axis(), phi);
            for finger in 0..2 {
                // The object's face towards this finger, its outward normal.
                let towards = if finger == 0 { 1.0 } else { -1.0 };
                let face_normal = turn * Vector3::new(0.0, towards, 0.0);
                // The fingertip touches where its outward normal opposes the face's.
                let (x_tip, y_tip) = tip_axes(finger);
                let touching = -face_normal;
                let theta = touching.dot(&y_tip).atan2(touching.dot(&x_tip));
                approx::assert_abs_diff_eq!(theta, phi, epsilon = 1e-12);
            }
            // Turning the tool by +φ about its x aligns it: the object's rotation
            // relative to the turned tool is zero.
            let tool_turn = Rotation3::from_axis_angle(&Vector3::x_axis(), phi);
            let relative = tool_turn.inverse() * turn;
            approx::assert_abs_diff_eq!(relative.angle(), 0.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn the_angle_is_the_centroid_arc_over_the_frames_radius() {
        // Row 5's centre is 1.5 pitches = 3 mm along +θ.
        let p = with_frames([Some(row_frame(5, 0.3)), None]);
        let c = firmest_contact(&p, 0.05).unwrap();
        assert_eq!(c.finger, 0);
        approx::assert_abs_diff_eq!(c.angle_rad, 0.003 / RHO_M, epsilon = 1e-12);
        // Both fingers: their mean; the harder one is the firmest.
        let p = with_frames([Some(row_frame(5, 0.3)), Some(row_frame(4, 0.5))]);
        let mean = 0.5 * (0.003 + 0.001) / RHO_M;
        approx::assert_abs_diff_eq!(object_angle_rad(&p, 0.05).unwrap(), mean, epsilon = 1e-12);
        assert_eq!(firmest_contact(&p, 0.05).unwrap().finger, 1);
    }

    #[test]
    fn no_contact_and_non_finite_frames_give_no_angle() {
        assert_eq!(object_angle_rad(&Percepts::default(), 0.05), None);
        let light = with_frames([Some(row_frame(5, 0.01)), None]);
        assert_eq!(object_angle_rad(&light, 0.05), None);
        let mut nan = row_frame(5, 0.3);
        nan.pressure_pa[2][2] = f64::NAN;
        assert_eq!(
            object_angle_rad(&with_frames([Some(nan), None]), 0.05),
            None
        );
        let mut flat = row_frame(5, 0.3);
        flat.radius_m = 0.0;
        assert_eq!(
            object_angle_rad(&with_frames([Some(flat), None]), 0.05),
            None
        );
    }
}
