//! `IncreaseGraspForce`: servo the average grip force with the gripper alone (eq 4.5).

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Seg, Vocabulary};
use deft_framework::store::{Number, NumberForm, Quantity, ValueType, literal_check};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The increase-grasp-force primitive (eq 4.5): the gripper alone servoes the
    /// average finger force to `force`. Done while within `tolerance`; keeps servoing.
    IncreaseGraspForceForm as "IncreaseGraspForce" {
        /// Desired average grasp force, N; or `Stored("name")`, a force another node
        /// stored (e.g. `Stored(name: "slip_force", scale: 1.2)`: a margin above the
        /// force at slip), read when this node starts.
        #[check(literal_check(positive))]
        force: NumberForm,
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
/// Done while the average is within `tolerance` of `force`; keeps servoing after. A
/// stored target that is missing, not finite or not positive when the node starts makes
/// it fail: it never squeezes towards a made-up or negative force.
#[derive(Clone, Debug)]
pub struct IncreaseGraspForce {
    form: IncreaseGraspForceForm,
    force_n: Number,
    target_ok: bool,
}

impl IncreaseGraspForce {
    /// The node that runs `form`, servoing to `force_n` (the form's `force` built).
    pub fn new(form: IncreaseGraspForceForm, force_n: Number) -> Self {
        IncreaseGraspForce {
            form,
            target_ok: matches!(force_n, Number::Literal(_)),
            force_n,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for IncreaseGraspForceForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let force_n = self.force.build(
            b,
            &[Seg::Field("force")],
            ValueType::Scalar(Quantity::Force),
            1.0,
        )?;
        Some(Box::new(IncreaseGraspForce::new(self.clone(), force_n)))
    }
}

impl Node for IncreaseGraspForce {
    fn name(&self) -> &'static str {
        "IncreaseGraspForce"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY.with(Axis::Grip), &[SensorKind::FingerForce])
    }

    fn start(&mut self, _: &TickContext) {
        self.target_ok = self.force_n.start() && self.force_n.get() > 0.0;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if !self.target_ok {
            effort.push_axis(Axis::Grip, 0.0);
            return Status::Failed;
        }
        let Some([f0, f1]) = super::finger_forces(ctx.percepts) else {
            effort.push_axis(Axis::Grip, 0.0);
            return Status::Running;
        };
        let f = &self.form;
        let target = self.force_n.get();
        let average = (f0 + f1) / 2.0;
        effort.push_axis(Axis::Grip, -f.gain * (target - average));
        Status::done_if((average - target).abs() <= f.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::Harness;

    #[test]
    fn servoes_the_average_not_each_finger() {
        let form = IncreaseGraspForceForm {
            force: NumberForm::Literal(2.2),
            gain: 0.004,
            tolerance: 0.1,
        };
        let node = IncreaseGraspForce::new(form, Number::Literal(2.2));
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
            force: NumberForm::Literal(2.2),
            gain: 0.004,
            tolerance: 0.1,
        };
        assert_eq!(form, expected);
        let script = [
            super::super::percepts_with_forces(0.4, 2.0),
            super::super::percepts_with_forces(2.15, 2.3),
        ];
        assert_builds(
            &form,
            IncreaseGraspForce::new(expected, Number::Literal(2.2)),
            &script,
        );
    }

    #[test]
    fn a_stored_target_holds_a_margin_and_a_bad_one_fails() {
        use crate::form_testing::TestBuilder;
        use deft_framework::store::{SlotId, StoredValue};
        let form: IncreaseGraspForceForm =
            read("IncreaseGraspForce(force: Stored(name: \"slip_force\", scale: 1.5))").unwrap();
        let mut b = TestBuilder {
            word: "Stored".into(),
            ..TestBuilder::default()
        };
        let store = b.flow.store().clone();
        let built =
            |b: &mut TestBuilder| Harness::new(NodeForm::build(&form, b).unwrap(), 10_000_000);
        store.set(SlotId(0), StoredValue::Scalar(1.0));
        let mut h = built(&mut b);
        let step = h.tick(&super::super::percepts_with_forces(1.5, 1.5));
        // 1.5 × the 1.0 N stored: the 1.5 N average is on target.
        assert_eq!(step.status, Status::Done);
        // A stored negative force fails the node instead of opening the jaws.
        store.set(SlotId(0), StoredValue::Scalar(-1.0));
        let mut h = built(&mut b);
        let step = h.tick(&super::super::percepts_with_forces(1.5, 1.5));
        assert_eq!(step.status, Status::Failed);
        assert_eq!(step.effort.solve()[Axis::Grip.index()], 0.0);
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
