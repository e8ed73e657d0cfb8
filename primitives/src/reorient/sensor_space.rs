//! `SensorSpace`: the sensor-space tactile primitive (§4.2.3, eq 4.3, 4.4 and 4.6).

use deft_framework::form::check::{non_negative, positive, positive_if_set};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

use crate::grasp::{finger_forces, two_finger_rates};

deft_framework::form! {
    /// The sensor-space primitive (§4.2.3): at once, each finger closes at
    /// gain·(force − Fᵢ) through the tool's vy and the grip (eq 4.3–4.4, as
    /// MakeTwoFingerContact), and the tool turns about x at angle_gain·(φ − angle)
    /// from the contact centroid(s) (eq 4.6), so a moving object is followed until both
    /// fingers hold it. Done while both forces are within `tolerance` of `force` (and
    /// φ within `angle_tolerance` of `angle`, if given).
    SensorSpaceForm as "SensorSpace" {
        /// Desired force on each finger, N.
        #[check(positive)]
        force: f64 = 0.2,
        /// Closing speed per newton of force error, m/(s·N).
        #[check(non_negative)]
        gain: f64 = 0.01,
        /// Turning rate per radian of orientation error, 1/s (K_ω of eq 4.6).
        #[check(non_negative)]
        angle_gain: f64 = 1.0,
        /// Desired object angle φ = α/ρ, rad (0: the contact centred on the sensor).
        angle: f64 = 0.0,
        /// Force error under which a finger's contact counts as made, N.
        #[check(positive)]
        tolerance: f64 = 0.05,
        /// Angle error under which the orientation counts as reached, rad; `None`: the
        /// primitive finishes on the forces alone, as the thesis's did.
        #[check(positive_if_set)]
        angle_tolerance: Option<f64> = None,
        /// Least total force on an array for its centroid to measure φ, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

/// The sensor-space primitive: the forces of eq 4.3–4.4 on `vy` and `grip` (the very
/// mapping of [`crate::MakeTwoFingerContact`], shared code), and eq 4.6 on `wx`:
/// `wx = angle_gain · (φ − angle)`, φ the mean angle of the fingers whose arrays locate a
/// contact (sign: [`crate::reorient`]; the two laws act on different axes, so they do not
/// conflict, §4.2.3). With no contact located `wx = 0`; without both finger forces the
/// primitive holds still on all three axes. The rotation is about the tool origin, so a
/// finger in contact slides on the object as the tool turns (§4.4; rolling instead is
/// [`super::RollAboutContact`]).
///
/// Done while both forces are within `tolerance` (the thesis's ending) and, if
/// `angle_tolerance` is given, a contact is located with φ within it of `angle`; it keeps
/// servoing after (a servo primitive: a Serial moves on, a lone node keeps following).
#[derive(Clone, Debug)]
pub struct SensorSpace {
    form: SensorSpaceForm,
}

impl SensorSpace {
    /// The node that runs `form`.
    pub fn new(form: SensorSpaceForm) -> Self {
        SensorSpace { form }
    }
}

impl<V: Vocabulary> NodeForm<V> for SensorSpaceForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(SensorSpace::new(self.clone())))
    }
}

impl Node for SensorSpace {
    fn name(&self) -> &'static str {
        "SensorSpace"
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::of(&[Axis::Vy, Axis::Wx, Axis::Grip]),
            &[SensorKind::FingerForce, SensorKind::TactileArray],
        )
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let form = &self.form;
        let forces = finger_forces(ctx.percepts).filter(|f| f.iter().all(|x| x.is_finite()));
        let phi = super::object_angle_rad(ctx.percepts, form.threshold);
        let rates = forces.map(|forces| {
            let (vy, grip) = two_finger_rates(form.force, form.gain, forces);
            let wx = phi.map_or(0.0, |phi| form.angle_gain * (phi - form.angle));
            (forces, vy, wx, grip)
        });
        // Finite fields can still multiply past f64's range (a gain of 1e300): such a
        // command is held, never sent.
        let rates = rates.filter(|&(_, vy, wx, grip)| (vy + wx + grip).is_finite());
        let Some((forces, vy, wx, grip)) = rates else {
            effort.push_axis(Axis::Vy, 0.0);
            effort.push_axis(Axis::Wx, 0.0);
            effort.push_axis(Axis::Grip, 0.0);
            return Status::Running;
        };
        effort.push_axis(Axis::Vy, vy);
        effort.push_axis(Axis::Wx, wx);
        effort.push_axis(Axis::Grip, grip);
        let forces_met = forces
            .iter()
            .all(|f| (f - form.force).abs() <= form.tolerance);
        let angle_met = form
            .angle_tolerance
            .is_none_or(|tol| phi.is_some_and(|phi| (phi - form.angle).abs() <= tol));
        Status::done_if(forces_met && angle_met)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::*;
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::{Harness, Percepts};

    fn node() -> SensorSpace {
        SensorSpace::new(SensorSpaceForm::default())
    }

    fn solve(h: &mut Harness<SensorSpace>, p: &Percepts) -> ([f64; 3], Status) {
        let step = h.tick(p);
        let s = step.effort.solve();
        (
            [
                s[Axis::Vy.index()],
                s[Axis::Wx.index()],
                s[Axis::Grip.index()],
            ],
            step.status,
        )
    }

    #[test]
    fn the_forces_map_as_make_two_finger_contact_and_the_angle_turns_wx() {
        let mut h = Harness::new(node(), 10_000_000);
        // Finger 0 touches at 0.2 N, 3 mm along +θ; finger 1 is free.
        let mut p = with_frames([Some(row_frame(5, 0.2)), None]);
        p.fingers[1].contact_force_n = fresh(0.0);
        let ([vy, wx, grip], status) = solve(&mut h, &p);
        approx::assert_abs_diff_eq!(vy, 0.001, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(grip, -0.002, epsilon = 1e-12);
        // wx = K_ω·(φ − 0) = 1.0 × 0.003/0.0254 rad/s, positive: turning +x reduces φ.
        approx::assert_abs_diff_eq!(wx, 0.003 / RHO_M, epsilon = 1e-12);
        assert_eq!(status, Status::Running);
        // The contact on the other side of centre turns the other way, as fast.
        let mut q = with_frames([Some(row_frame(2, 0.2)), None]);
        q.fingers[1].contact_force_n = fresh(0.0);
        let ([_, wx, _], _) = solve(&mut h, &q);
        approx::assert_abs_diff_eq!(wx, -0.003 / RHO_M, epsilon = 1e-12);
    }

    /// A spring model of a plate of half-thickness 5 mm at y = 2 mm, turned 0.1 rad
    /// about tool x, between fingers whose jaws start open 30 mm: each finger's force
    /// is k·(penetration) and its array shows the contact at θ = φ_object − β_tool. The
    /// primitive's commands are integrated as a velocity-controlled arm would.
    #[test]
    fn reaches_both_forces_on_a_spring_and_turns_phi_to_zero() {
        let k_n_m: f64 = 200.0;
        let (plate_y, half_w): (f64, f64) = (0.002, 0.005);
        let phi_object = 0.1;
        let (mut tool_y, mut opening, mut beta): (f64, f64, f64) = (0.0, 0.03, 0.0);
        let dt = 0.01;
        let mut h = Harness::new(node(), 10_000_000);
        let mut done_at = None;
        for tick in 0..3000 {
            let f0 = k_n_m * ((plate_y + half_w) - (tool_y + opening / 2.0)).max(0.0);
            let f1 = k_n_m * ((tool_y - opening / 2.0) - (plate_y - half_w)).max(0.0);
            let theta = phi_object - beta;
            let frame = |f: f64| (f > 0.0).then(|| contact_frame(RHO_M * theta, f));
            let p = with_frames([frame(f0), frame(f1)]);
            let mut p = p;
            p.fingers[0].contact_force_n = fresh(f0);
            p.fingers[1].contact_force_n = fresh(f1);
            let ([vy, wx, grip], status) = solve(&mut h, &p);
            assert!(vy.is_finite() && wx.is_finite() && grip.is_finite());
            if status == Status::Done && done_at.is_none() {
                done_at = Some((tick, f0, f1, theta));
            }
            tool_y += vy * dt;
            opening += grip * dt;
            beta += wx * dt;
        }
        let (tick, f0, f1, _) = done_at.expect("done");
        assert!(
            (f0 - 0.2).abs() <= 0.05 && (f1 - 0.2).abs() <= 0.05,
            "{f0} {f1}"
        );
        assert!(tick < 1000, "done after {tick} ticks");
        // Servoed on: both forces settle at the target, φ at zero.
        let f0 = k_n_m * ((plate_y + half_w) - (tool_y + opening / 2.0));
        let f1 = k_n_m * ((tool_y - opening / 2.0) - (plate_y - half_w));
        approx::assert_abs_diff_eq!(f0, 0.2, epsilon = 1e-3);
        approx::assert_abs_diff_eq!(f1, 0.2, epsilon = 1e-3);
        approx::assert_abs_diff_eq!(phi_object - beta, 0.0, epsilon = 1e-3);
    }

    #[test]
    fn an_angle_tolerance_holds_the_ending_until_the_angle_is_reached() {
        let form = SensorSpaceForm {
            angle_tolerance: Some(0.02),
            ..SensorSpaceForm::default()
        };
        let mut h = Harness::new(SensorSpace::new(form), 10_000_000);
        let off = with_frames([Some(row_frame(5, 0.2)), Some(row_frame(5, 0.2))]);
        assert_eq!(solve(&mut h, &off).1, Status::Running);
        let square = with_frames([Some(contact_frame(0.0, 0.2)), Some(contact_frame(0.0, 0.2))]);
        assert_eq!(solve(&mut h, &square).1, Status::Done);
        // Without a tolerance, the forces alone end it.
        let mut h = Harness::new(node(), 10_000_000);
        assert_eq!(solve(&mut h, &off).1, Status::Done);
    }

    #[test]
    fn holds_still_without_forces_and_never_sends_nan() {
        let mut h = Harness::new(node(), 10_000_000);
        let mut nan = with_frames([Some(row_frame(5, 0.2)), Some(row_frame(5, 0.2))]);
        nan.fingers[1].contact_force_n = fresh(f64::NAN);
        let only_tactile_0 = {
            let mut p = with_frames([Some(row_frame(5, 0.2)), None]);
            p.fingers[1].contact_force_n = None;
            p
        };
        for p in [Percepts::default(), nan, only_tactile_0] {
            let (s, status) = solve(&mut h, &p);
            assert_eq!((s, status), ([0.0; 3], Status::Running));
        }
        // Gains that overflow the command: held, not sent.
        let huge = SensorSpaceForm {
            angle_gain: 1e300,
            angle: -1e300,
            ..SensorSpaceForm::default()
        };
        let mut huge = Harness::new(SensorSpace::new(huge), 10_000_000);
        let p = with_frames([Some(row_frame(5, 0.2)), Some(row_frame(5, 0.2))]);
        assert_eq!(solve(&mut huge, &p), ([0.0; 3], Status::Running));
        // Forces but no located contact: the forces servo, wx holds.
        let mut p = Percepts::default();
        p.fingers[0].contact_force_n = fresh(0.0);
        p.fingers[1].contact_force_n = fresh(0.0);
        let ([_, wx, grip], _) = solve(&mut h, &p);
        assert_eq!(wx, 0.0);
        approx::assert_abs_diff_eq!(grip, -0.004, epsilon = 1e-12);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: SensorSpaceForm = read("SensorSpace(angle_gain: 2.0)").unwrap();
        let expected = SensorSpaceForm {
            angle_gain: 2.0,
            ..SensorSpaceForm::default()
        };
        assert_eq!(form, expected);
        let script = [
            with_frames([Some(row_frame(5, 0.2)), None]),
            with_frames([Some(row_frame(5, 0.2)), Some(row_frame(3, 0.1))]),
        ];
        assert_builds(&form, SensorSpace::new(expected), &script);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "SensorSpace(angle_gain: -1.0)";
        let (message, at) = read_error::<SensorSpaceForm>(text);
        assert_eq!(
            message,
            "`angle_gain` must not be negative, got -1\n= help: a negative gain drives away from the goal"
        );
        assert_eq!(at, col(text, "angle_gain"));
        let text = "SensorSpace(angle_tolerance: 0.0)";
        let (message, _) = read_error::<SensorSpaceForm>(text);
        assert_eq!(message, "`angle_tolerance` must be greater than 0, got 0");
    }
}
