//! `TurnTo`: servo the tool's yaw about the base vertical.

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Seg, Vocabulary};
use deft_framework::store::{Number, NumberForm, ValueType};
use deft_framework::{AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

deft_framework::form! {
    /// Turn the tool about the base vertical to a yaw (ω = gain·error, the short way
    /// round), on wx wy wz. Done while within `tolerance_deg`.
    TurnToForm as "TurnTo" {
        /// Goal yaw about base z, degrees; or `Stored("name")`, an angle another node
        /// stored (rad, read when this node starts; an `offset` is in degrees).
        yaw_deg: NumberForm,
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Yaw error under which the goal counts as met, degrees.
        #[check(positive)]
        tolerance_deg: f64 = 0.5,
    }
}

/// Turns the tool about the base z axis to the form's `yaw_deg` with
/// `ω_z = gain · (yaw − ψ)` (error wrapped to (−π, π], so it turns the short way), as
/// one task row over `wx wy wz`. Done while within `tolerance_deg`. The degrees are
/// converted to radians where they are used (`f64::to_radians`, exact enough and the
/// same number every tick). A stored goal is read when the node starts; with nothing
/// stored the node fails rather than turn to a made-up yaw.
#[derive(Clone, Debug)]
pub struct TurnTo {
    form: TurnToForm,
    yaw_rad: Number,
    goal_known: bool,
}

impl TurnTo {
    /// The node that runs `form`, turning to `yaw_rad` (the form's `yaw_deg` built).
    pub fn new(form: TurnToForm, yaw_rad: Number) -> Self {
        TurnTo {
            form,
            goal_known: matches!(yaw_rad, Number::Literal(_)),
            yaw_rad,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for TurnToForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let yaw_rad = self.yaw_deg.build(
            b,
            &[Seg::Field("yaw_deg")],
            ValueType::Angle,
            1f64.to_radians(),
        )?;
        Some(Box::new(TurnTo::new(self.clone(), yaw_rad)))
    }
}

/// `angle` wrapped to (−π, π].
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(std::f64::consts::TAU);
    if a > std::f64::consts::PI {
        a - std::f64::consts::TAU
    } else {
        a
    }
}

impl Node for TurnTo {
    fn name(&self) -> &'static str {
        "TurnTo"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::ROTATION, &[SensorKind::ToolPose])
    }

    fn start(&mut self, _: &TickContext) {
        self.goal_known = self.yaw_rad.start();
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if !self.goal_known {
            return Status::Failed;
        }
        let Some(tool) = super::tool(ctx.percepts) else {
            return Status::Running;
        };
        let yaw = tool.pose_in_base.rotation.euler_angles().2;
        let f = &self.form;
        let error = wrap(self.yaw_rad.get() - yaw);
        effort.push_row(super::angular_row(&tool, &Vector3::z()), f.gain * error);
        Status::done_if(error.abs() <= f.tolerance_deg.to_radians())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::{Axis, Harness};

    #[test]
    fn turns_the_short_way_round() {
        let node = TurnTo::new(
            TurnToForm {
                yaw_deg: NumberForm::Literal(3f64.to_degrees()),
                gain: 1.0,
                tolerance_deg: 0.01f64.to_degrees(),
            },
            Number::Literal(3.0),
        );
        let mut h = Harness::new(node, 10_000_000);
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), -3.0));
        // From −3 to +3 rad the short way is −(2π − 6) rad.
        let s = step.effort.solve();
        approx::assert_abs_diff_eq!(
            s[Axis::Wz.index()],
            6.0 - std::f64::consts::TAU,
            epsilon = 1e-9
        );
        assert_eq!(step.status, Status::Running);
        let there = h.tick(&super::super::percepts_at(Vector3::zeros(), 2.995));
        assert_eq!(there.status, Status::Done);
    }

    #[test]
    fn the_form_is_in_degrees_and_the_node_in_radians() {
        let form: TurnToForm = read("TurnTo(yaw_deg: 90.0)").unwrap();
        let expected = TurnToForm {
            yaw_deg: NumberForm::Literal(90.0),
            gain: 1.0,
            tolerance_deg: 0.5,
        };
        assert_eq!(form, expected);
        let literal = Number::Literal(90f64.to_radians());
        let mut h = Harness::new(TurnTo::new(form.clone(), literal.clone()), 10_000_000);
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0));
        assert_eq!(step.effort.solve()[Axis::Wz.index()], 90f64.to_radians());
        // 0.4° off is within the default 0.5°.
        let near = super::super::percepts_at(Vector3::zeros(), 89.6f64.to_radians());
        assert_eq!(h.tick(&near).status, Status::Done);
        let script = [
            super::super::percepts_at(Vector3::zeros(), -2.0),
            super::super::percepts_at(Vector3::zeros(), 89.6f64.to_radians()),
        ];
        assert_builds(&form, TurnTo::new(expected, literal), &script);
    }

    #[test]
    fn a_stored_goal_is_read_as_the_node_starts() {
        use crate::form_testing::TestBuilder;
        use deft_framework::store::{SlotId, StoredValue};
        let form: TurnToForm =
            read("TurnTo(yaw_deg: Stored(name: \"box_yaw\", offset: 90.0), gain: 2.0)").unwrap();
        let mut b = TestBuilder {
            word: "Stored".into(),
            ..TestBuilder::default()
        };
        let node = NodeForm::build(&form, &mut b).expect("a node");
        let store = b.flow.store().clone();
        store.set(SlotId(0), StoredValue::Angle(0.1));
        let mut h = Harness::new(node, 10_000_000);
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0));
        // 0.1 rad stored, plus the 90° offset, times the gain.
        let goal = 0.1 + 90f64.to_radians();
        approx::assert_abs_diff_eq!(
            step.effort.solve()[Axis::Wz.index()],
            2.0 * goal,
            epsilon = 1e-12
        );
        // Stored again, the value is read at the next start only.
        store.set(SlotId(0), StoredValue::Angle(0.0));
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0));
        approx::assert_abs_diff_eq!(
            step.effort.solve()[Axis::Wz.index()],
            2.0 * goal,
            epsilon = 1e-12
        );
        // Nothing stored: the node fails instead of turning to a made-up yaw.
        store.clear();
        let mut h = Harness::new(NodeForm::build(&form, &mut b).unwrap(), 10_000_000);
        assert_eq!(
            h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0))
                .status,
            Status::Failed
        );
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "TurnTo(yaw_deg: 10.0, gain: -1.0)";
        let (message, at) = read_error::<TurnToForm>(text);
        assert_eq!(
            message,
            "`gain` must not be negative, got -1\n= help: a negative gain drives away from the goal"
        );
        assert_eq!(at, col(text, "gain"));
    }
}
