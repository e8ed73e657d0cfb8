//! `RollAboutContact`: reorient by rolling the fingertip on the object (§4.4).

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

use super::FingerContact;

deft_framework::form! {
    /// The rolling reorientation §4.4 proposes: turn the tool about x around the
    /// instantaneous contact centroid instead of the tool origin, so the fingertip rolls
    /// on the object instead of sliding or breaking contact. The rate is
    /// gain·(φ − target), at most `max_rate`, with φ from the contact centroid every
    /// tick; the tool's twist is that rotation moved to the tool origin. Done while φ is
    /// within `tolerance` of `target`. On vy, vz and wx.
    RollAboutContactForm as "RollAboutContact" {
        /// Desired object angle φ = α/ρ, rad (0: the contact centred on the sensor).
        target: f64 = 0.0,
        /// Turning rate per radian of angle error, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Fastest turning rate, rad/s.
        #[check(positive)]
        max_rate: f64 = 0.2,
        /// Angle error under which the target counts as reached, rad.
        #[check(positive)]
        tolerance: f64 = 0.01,
        /// Least total force on an array for its centroid to locate the contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

/// Where `contact` is, in the tool frame, m, for a jaw `opening_m`: the fingertip's
/// centre is at y = ±(opening/2 + ρ) (finger 0 on +y) on the tool's y axis (the tool
/// origin lies midway between the contact surfaces at θ = 0), and the contact at angle θ
/// on it, at ρ·(cos θ·x_tip + sin θ·y_tip) from the centre, with the fingertip axes of
/// [`crate::reorient`]: finger 0 at (0, opening/2 + ρ(1 − cos θ), −ρ sin θ), finger 1 at
/// (0, −opening/2 − ρ(1 − cos θ), ρ sin θ). ρ is the taxel surface's radius.
pub fn contact_point_in_tool_m(contact: &FingerContact, opening_m: f64) -> Vector3<f64> {
    let (rho, theta) = (contact.radius_m, contact.angle_rad);
    let side = if contact.finger == 0 { 1.0 } else { -1.0 };
    let y = side * (opening_m / 2.0 + rho * (1.0 - theta.cos()));
    let z = -side * rho * theta.sin();
    Vector3::new(0.0, y, z)
}

/// Rolling reorientation. Each tick it locates the contact (on the finger pressing
/// hardest, if both touch), takes φ = α/ρ, and asks for a rotation rate
/// `ω = clamp(gain·(φ − target), ±max_rate)` about the tool's x axis through the contact
/// point `r` ([`contact_point_in_tool_m`], from the contact's angle and the jaw opening,
/// recomputed every tick since both change as the tip rolls). Moved to the tool origin,
/// that twist is `wx = ω` and `v = −ω × r` = (0, ω·r_z, −ω·r_y): the contact point is
/// then the instantaneous centre, so the fingertip rolls without slipping on a flat
/// face, and rolling through β takes the contact to θ − β on the tip (the object's angle
/// relative to the tool falls by β), which is why ω has the sign of φ − target, as in
/// [`super::SensorSpace`]. The grip is left alone (not commanded): rolling keeps the
/// touching tip on the face by itself.
///
/// Without a located contact or a finite jaw opening it holds still on its axes (zero
/// rows), running. Done while |φ − target| ≤ `tolerance` (a servo: it keeps
/// correcting after).
#[derive(Clone, Debug)]
pub struct RollAboutContact {
    form: RollAboutContactForm,
}

impl RollAboutContact {
    /// The node that runs `form`.
    pub fn new(form: RollAboutContactForm) -> Self {
        RollAboutContact { form }
    }
}

impl<V: Vocabulary> NodeForm<V> for RollAboutContactForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(RollAboutContact::new(self.clone())))
    }
}

impl Node for RollAboutContact {
    fn name(&self) -> &'static str {
        "RollAboutContact"
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::of(&[Axis::Vy, Axis::Vz, Axis::Wx]),
            &[SensorKind::TactileArray, SensorKind::ToolPose],
        )
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let form = &self.form;
        let opening_m = ctx
            .percepts
            .tool
            .map(|t| t.value.opening_m)
            .filter(|o| o.is_finite());
        let contact = super::firmest_contact(ctx.percepts, form.threshold);
        let (Some(opening_m), Some(contact)) = (opening_m, contact) else {
            effort.push_axis(Axis::Vy, 0.0);
            effort.push_axis(Axis::Vz, 0.0);
            effort.push_axis(Axis::Wx, 0.0);
            return Status::Running;
        };
        let error = contact.angle_rad - form.target;
        let omega = (form.gain * error).clamp(-form.max_rate, form.max_rate);
        let r = contact_point_in_tool_m(&contact, opening_m);
        let v = -(Vector3::x() * omega).cross(&r);
        effort.push_axis(Axis::Vy, v.y);
        effort.push_axis(Axis::Vz, v.z);
        effort.push_axis(Axis::Wx, omega);
        Status::done_if(error.abs() <= form.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::*;
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::{Harness, Percepts};
    use nalgebra::Vector2;

    fn node() -> RollAboutContact {
        RollAboutContact::new(RollAboutContactForm::default())
    }

    /// (vy, vz, wx) commanded on `p`, and the status.
    fn twist(h: &mut Harness<RollAboutContact>, p: &Percepts) -> (Vector3<f64>, Status) {
        let step = h.tick(p);
        let s = step.effort.solve();
        (
            Vector3::new(
                s[Axis::Vy.index()],
                s[Axis::Vz.index()],
                s[Axis::Wx.index()],
            ),
            step.status,
        )
    }

    #[test]
    fn the_linear_velocity_is_minus_omega_cross_r() {
        let mut h = Harness::new(node(), 10_000_000);
        for (finger, row) in [(0, 5), (1, 5), (0, 1), (1, 2), (0, 6)] {
            let mut frames = [None, None];
            frames[finger] = Some(row_frame(row, 0.3));
            let p = with_opening(with_frames(frames), 0.012);
            let (t, status) = twist(&mut h, &p);
            assert_eq!(status, Status::Running);
            let theta = (row as f64 - 3.5) * 0.002 / RHO_M;
            let omega = theta.clamp(-0.2, 0.2);
            approx::assert_abs_diff_eq!(t.z, omega, epsilon = 1e-12);
            // r from the geometry: the tip's centre at ±(opening/2 + ρ), the contact at θ
            // on it along the fingertip frame's axes.
            let side = if finger == 0 { 1.0 } else { -1.0 };
            let (x_tip, y_tip) = (Vector3::new(0.0, -side, 0.0), Vector3::new(0.0, 0.0, -side));
            let centre = Vector3::new(0.0, side * (0.006 + RHO_M), 0.0);
            let r = centre + RHO_M * (theta.cos() * x_tip + theta.sin() * y_tip);
            let v = -Vector3::new(omega, 0.0, 0.0).cross(&r);
            approx::assert_abs_diff_eq!(
                Vector2::new(t.x, t.y),
                Vector2::new(v.y, v.z),
                epsilon = 1e-9
            );
        }
    }

    /// The contact point does not move under the commanded twist: a rigid motion with
    /// angular velocity ω x and origin velocity v moves the point r at v + ω x × r = 0.
    #[test]
    fn the_contact_point_is_the_instantaneous_centre() {
        let mut h = Harness::new(node(), 10_000_000);
        let p = with_opening(with_frames([None, Some(row_frame(6, 0.3))]), 0.02);
        let (t, _) = twist(&mut h, &p);
        let contact = super::super::firmest_contact(&p, 0.05).unwrap();
        let r = contact_point_in_tool_m(&contact, 0.02);
        let moved = Vector3::new(0.0, t.x, t.y) + Vector3::new(t.z, 0.0, 0.0).cross(&r);
        approx::assert_abs_diff_eq!(moved.norm(), 0.0, epsilon = 1e-12);
    }

    /// Rolled on a flat face, the contact moves to θ − β on the tip: integrating the
    /// commanded rate drives φ to the target, and the primitive finishes.
    #[test]
    fn rolling_drives_phi_to_the_target_and_finishes() {
        let form = RollAboutContactForm {
            target: 0.02,
            ..RollAboutContactForm::default()
        };
        let mut h = Harness::new(RollAboutContact::new(form), 10_000_000);
        let (phi_object, mut beta) = (0.15, 0.0);
        let mut done = None;
        for tick in 0..2000 {
            let theta: f64 = phi_object - beta;
            let p = with_opening(
                with_frames([Some(contact_frame(RHO_M * theta, 0.3)), None]),
                0.01,
            );
            let (t, status) = twist(&mut h, &p);
            assert!(t.z.abs() <= 0.2 + 1e-12);
            if status == Status::Done {
                done = Some((tick, theta));
                break;
            }
            beta += t.z * 0.01;
        }
        let (tick, theta) = done.expect("done");
        // Measured within `tolerance`; the truth also carries the thresholded
        // centroid's quantisation (at most a quarter pitch, 0.5 mm / 25.4 mm = 0.02 rad).
        assert!((theta - 0.02).abs() <= 0.01 + 0.02, "θ = {theta}");
        assert!(tick > 10, "{tick}");
    }

    #[test]
    fn holds_still_without_a_contact_or_an_opening() {
        let mut h = Harness::new(node(), 10_000_000);
        let touched = with_frames([Some(row_frame(5, 0.3)), None]);
        let nan_opening = with_opening(touched, f64::NAN);
        let untouched = with_opening(Percepts::default(), 0.01);
        for p in [Percepts::default(), touched, nan_opening, untouched] {
            let (t, status) = twist(&mut h, &p);
            assert_eq!((t, status), (Vector3::zeros(), Status::Running));
        }
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: RollAboutContactForm = read("RollAboutContact(max_rate: 0.1)").unwrap();
        let expected = RollAboutContactForm {
            max_rate: 0.1,
            ..RollAboutContactForm::default()
        };
        assert_eq!(form, expected);
        let script = [
            with_opening(with_frames([Some(row_frame(5, 0.3)), None]), 0.01),
            with_opening(with_frames([None, Some(row_frame(2, 0.3))]), 0.01),
        ];
        assert_builds(&form, RollAboutContact::new(expected), &script);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "RollAboutContact(max_rate: 0.0)";
        let (message, at) = read_error::<RollAboutContactForm>(text);
        assert_eq!(message, "`max_rate` must be greater than 0, got 0");
        assert_eq!(at, col(text, "max_rate"));
    }
}
