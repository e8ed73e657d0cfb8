//! `MakeTwoFingerContact`: bring both fingers to a light contact force (eq 4.3–4.4).

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The make-two-finger-contact primitive (eq 4.3–4.4): each finger closes at
    /// gain·(force − Fᵢ), realised by the tool's vy and the grip, so the object is not
    /// pushed. Done while both finger forces are within `tolerance` of `force`.
    MakeTwoFingerContactForm as "MakeTwoFingerContact" {
        /// Desired force on each finger, N.
        #[check(positive)]
        force: f64 = 0.2,
        /// Closing speed per newton of force error, m/(s·N).
        #[check(non_negative)]
        gain: f64 = 0.01,
        /// Force error under which contact counts as made, N.
        #[check(positive)]
        tolerance: f64 = 0.05,
    }
}

/// Coordinated arm-and-gripper motion that brings both fingers to `force` without
/// pushing the object: each finger's closing speed is `cᵢ = gain · (F_des − Fᵢ)`
/// (eq 4.3), and the pair maps to the tool's `vy` and the `grip` rate by eq 4.4 (see
/// [`crate::grasp`] for the signs). A finger already pressing harder than `force`
/// backs off while the other closes, so the tool moves with the object instead of
/// shoving it. Done while both forces are within `tolerance` of `force`.
#[derive(Clone, Debug)]
pub struct MakeTwoFingerContact {
    form: MakeTwoFingerContactForm,
}

impl MakeTwoFingerContact {
    /// The node that runs `form`.
    pub fn new(form: MakeTwoFingerContactForm) -> Self {
        MakeTwoFingerContact { form }
    }
}

impl<V: Vocabulary> NodeForm<V> for MakeTwoFingerContactForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(MakeTwoFingerContact::new(self.clone())))
    }
}

impl Node for MakeTwoFingerContact {
    fn name(&self) -> &'static str {
        "MakeTwoFingerContact"
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::of(&[Axis::Vy, Axis::Grip]),
            &[SensorKind::FingerForce],
        )
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some([f0, f1]) = super::finger_forces(ctx.percepts) else {
            effort.push_axis(Axis::Vy, 0.0);
            effort.push_axis(Axis::Grip, 0.0);
            return Status::Running;
        };
        let form = &self.form;
        let (vy, grip) = two_finger_rates(form.force, form.gain, [f0, f1]);
        effort.push_axis(Axis::Vy, vy);
        effort.push_axis(Axis::Grip, grip);
        let met = |f: f64| (f - form.force).abs() <= form.tolerance;
        Status::done_if(met(f0) && met(f1))
    }
}

/// Eq 4.3–4.4: the tool's `vy` and the `grip` rate, m/s, that close each finger at
/// `cᵢ = gain · (force − Fᵢ)` (see [`crate::grasp`] for the signs). Shared with the
/// sensor-space primitive, which runs the same law beside its rotation.
pub(crate) fn two_finger_rates(force: f64, gain: f64, [f0, f1]: [f64; 2]) -> (f64, f64) {
    let c0 = gain * (force - f0);
    let c1 = gain * (force - f1);
    ((c1 - c0) / 2.0, -(c0 + c1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::Harness;

    fn node() -> MakeTwoFingerContact {
        MakeTwoFingerContact::new(MakeTwoFingerContactForm {
            force: 0.2,
            gain: 0.01,
            tolerance: 0.05,
        })
    }

    #[test]
    fn only_the_free_finger_closes() {
        let mut h = Harness::new(node(), 10_000_000);
        // Finger 0 (+y) already presses 0.2 N; finger 1 (−y) is free and must close,
        // i.e. move +y, while finger 0 holds still on the object.
        let step = h.tick(&super::super::percepts_with_forces(0.2, 0.0));
        let s = step.effort.solve();
        approx::assert_abs_diff_eq!(s[Axis::Vy.index()], 0.001, epsilon = 1e-15);
        approx::assert_abs_diff_eq!(s[Axis::Grip.index()], -0.002, epsilon = 1e-15);
        // Finger 0's velocity along y: vy + grip/2 = 0 — it stays put on the object.
        approx::assert_abs_diff_eq!(
            s[Axis::Vy.index()] + s[Axis::Grip.index()] / 2.0,
            0.0,
            epsilon = 1e-15
        );
        assert_eq!(step.status, Status::Running);
    }

    #[test]
    fn done_when_both_forces_are_near_the_target() {
        let mut h = Harness::new(node(), 10_000_000);
        let step = h.tick(&super::super::percepts_with_forces(0.22, 0.17));
        assert_eq!(step.status, Status::Done);
        let far = h.tick(&super::super::percepts_with_forces(0.22, 0.1));
        assert_eq!(far.status, Status::Running);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: MakeTwoFingerContactForm = read("MakeTwoFingerContact()").unwrap();
        let MakeTwoFingerContact { form: expected } = node();
        assert_eq!(form, expected);
        let script = [
            super::super::percepts_with_forces(0.2, 0.0),
            super::super::percepts_with_forces(0.22, 0.17),
        ];
        assert_builds(&form, node(), &script);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "MakeTwoFingerContact(force: 0.2, gain: -0.5)";
        let (message, at) = read_error::<MakeTwoFingerContactForm>(text);
        assert_eq!(
            message,
            "`gain` must not be negative, got -0.5\n= help: a negative gain drives away from the goal"
        );
        assert_eq!(at, col(text, "gain"));
    }
}
