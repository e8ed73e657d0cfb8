//! `IncreaseGraspForce`: servo the average grip force with the gripper alone (eq 4.5).

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The increase-grasp-force primitive (eq 4.5): the gripper alone servoes the
    /// average finger force to `force`. Done while within `tolerance`; keeps servoing.
    IncreaseGraspForceForm as "IncreaseGraspForce" {
        /// Desired average grasp force, N.
        #[check(positive)]
        force: f64,
        /// Closing speed per newton of force error, m/(s·N).
        #[check(non_negative)]
        gain: f64 = 0.004,
        /// Force error under which the target counts as reached, N.
        #[check(positive)]
        tolerance: f64 = 0.1,
    }
}

/// Once both fingers touch, the grasp force is servoed with the gripper velocity alone,
/// `v_g = K (F_des − F_avg)` (eq 4.5), on the *average* of the two finger forces: using
/// each finger's own error would turn any difference between the sensors into a tool
/// drift (§4.2.2). `v_g` is a closing speed, so the `grip` (opening) rate is `−v_g`.
/// Done while the average is within `tolerance` of `force`; keeps servoing after.
#[derive(Clone, Debug)]
pub struct IncreaseGraspForce {
    form: IncreaseGraspForceForm,
}

impl IncreaseGraspForce {
    /// The node that runs `form`.
    pub fn new(form: IncreaseGraspForceForm) -> Self {
        IncreaseGraspForce { form }
    }
}

impl<V: Vocabulary> NodeForm<V> for IncreaseGraspForceForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(IncreaseGraspForce::new(self.clone())))
    }
}

impl Node for IncreaseGraspForce {
    fn name(&self) -> &'static str {
        "IncreaseGraspForce"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY.with(Axis::Grip), &[SensorKind::FingerForce])
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some([f0, f1]) = super::finger_forces(ctx.percepts) else {
            effort.push_axis(Axis::Grip, 0.0);
            return Status::Running;
        };
        let f = &self.form;
        let average = (f0 + f1) / 2.0;
        effort.push_axis(Axis::Grip, -f.gain * (f.force - average));
        Status::done_if((average - f.force).abs() <= f.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::Harness;

    #[test]
    fn servoes_the_average_not_each_finger() {
        let node = IncreaseGraspForce::new(IncreaseGraspForceForm {
            force: 2.2,
            gain: 0.004,
            tolerance: 0.1,
        });
        let mut h = Harness::new(node, 10_000_000);
        // Unequal sensors, same average as 1.2 N each: same command, and no vy row.
        let a = h.tick(&super::super::percepts_with_forces(0.4, 2.0));
        let b = h.tick(&super::super::percepts_with_forces(1.2, 1.2));
        assert_eq!(a.effort.solve(), b.effort.solve());
        approx::assert_abs_diff_eq!(
            a.effort.solve()[Axis::Grip.index()],
            -0.004,
            epsilon = 1e-15
        );
        assert_eq!(a.effort.axes(), AxisSet::EMPTY.with(Axis::Grip));
        assert_eq!(a.status, Status::Running);
        let done = h.tick(&super::super::percepts_with_forces(2.15, 2.3));
        assert_eq!(done.status, Status::Done);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: IncreaseGraspForceForm = read("IncreaseGraspForce(force: 2.2)").unwrap();
        let expected = IncreaseGraspForceForm {
            force: 2.2,
            gain: 0.004,
            tolerance: 0.1,
        };
        assert_eq!(form, expected);
        let script = [
            super::super::percepts_with_forces(0.4, 2.0),
            super::super::percepts_with_forces(2.15, 2.3),
        ];
        assert_builds(&form, IncreaseGraspForce::new(expected), &script);
    }

    #[test]
    fn force_has_no_default_and_must_be_positive() {
        let e = read::<IncreaseGraspForceForm>("IncreaseGraspForce(gain: 0.01)").unwrap_err();
        assert_eq!(
            e.code.to_string(),
            "Unexpected missing field named `force` in `IncreaseGraspForce`"
        );
        let text = "IncreaseGraspForce(force: -2.0)";
        let (message, at) = read_error::<IncreaseGraspForceForm>(text);
        assert_eq!(message, "`force` must be greater than 0, got -2");
        assert_eq!(at, col(text, "force"));
    }
}
