//! `RotateObjectTo`: servo the grasped object's touch-measured yaw to a goal.

use deft_framework::form::check::positive;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Effort, Needs, Node, SensorKind, Status, TickContext};

use super::gains::StiffnessForm;
use super::hold::{push_stiffness, stiffness_needs};
use super::touch::TouchedAngles;

deft_framework::form! {
    /// Rotate the grasped object until the yaw touch measures is `yaw_deg` (the fast
    /// option of §5.4.4: servo the object's angle to the goal, rather than adopt the
    /// angle found): ω = gain·error, at most `max_rate_deg`, on the object-stiffness
    /// set-point. Done while within `tolerance_deg`; holds still until both arrays
    /// have located their contact.
    RotateObjectToForm as "RotateObjectTo" {
        /// Goal yaw of the object in the base frame, degrees.
        yaw_deg: f64 = 0.0,
        /// Proportional gain, 1/s.
        #[check(positive)]
        gain: f64 = 2.0,
        /// Fastest rotation of the set-point, degrees/s.
        #[check(positive)]
        max_rate_deg: f64 = 20.0,
        /// Yaw error under which the goal counts as met, degrees.
        #[check(positive)]
        tolerance_deg: f64 = 0.5,
        /// Gains, centre of compliance, grasp force and grasp model (`model: Touch` so
        /// the controller's view follows the rotation too).
        stiffness: StiffnessForm = StiffnessForm {
            model: super::gains::GraspModelForm::Touch,
            ..StiffnessForm::default()
        },
    }
}

/// Servoes the object's yaw — the tool's yaw plus the mean contact angle the arrays
/// measure (a parallel-sided object is touched at θ = ξ by both fingers) — to the goal.
#[derive(Clone, Debug)]
pub struct RotateObjectTo {
    form: RotateObjectToForm,
    touched: TouchedAngles,
}

impl RotateObjectTo {
    /// The node that runs `form`.
    pub fn new(form: RotateObjectToForm) -> Self {
        RotateObjectTo {
            form,
            touched: TouchedAngles::default(),
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for RotateObjectToForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(RotateObjectTo::new(self.clone())))
    }
}

impl Node for RotateObjectTo {
    fn name(&self) -> &'static str {
        "RotateObjectTo"
    }

    fn needs(&self) -> Needs {
        let touch = Needs::new(
            deft_framework::AxisSet::EMPTY,
            &[SensorKind::TactileArray, SensorKind::ToolPose],
        );
        stiffness_needs(&self.form.stiffness).union(touch)
    }

    fn start(&mut self, _: &TickContext) {
        self.touched.reset();
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.touched.update(ctx.percepts);
        let tool_yaw = ctx.percepts.tool.map(|t| t.value.yaw_rad());
        let Some(yaw) = self
            .touched
            .object_yaw_rad()
            .zip(tool_yaw)
            .map(|(a, b)| a + b)
        else {
            push_stiffness(effort, &self.form.stiffness, &self.touched, [0.0; 3]);
            return Status::Running;
        };
        let error = self.form.yaw_deg.to_radians() - yaw;
        let limit = self.form.max_rate_deg.to_radians();
        let rate = (self.form.gain * error).clamp(-limit, limit);
        push_stiffness(
            effort,
            &self.form.stiffness,
            &self.touched,
            [0.0, 0.0, rate],
        );
        Status::done_if(error.abs() < self.form.tolerance_deg.to_radians())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::read;
    use crate::stiffness::testing::{mode_of, tactile_percepts};
    use deft_framework::{Axis, Harness, Stamped, ToolState};

    fn with_tool(mut p: deft_framework::Percepts) -> deft_framework::Percepts {
        p.tool = Some(Stamped {
            value: ToolState::default(),
            sampled_ns: 0,
            fresh: true,
        });
        p
    }

    #[test]
    fn turns_a_tipped_object_back_towards_the_goal_at_a_bounded_rate() {
        let mut h = Harness::new(
            RotateObjectTo::new(read("RotateObjectTo()").unwrap()),
            2_000_000,
        );
        // Both contacts 4 mm up the arrays: the object is tipped +18° (4 / 12.7 rad).
        let tipped = h.tick(&with_tool(tactile_percepts([0.004, 0.004])));
        let wz = tipped.effort.solve()[Axis::Wz.index()];
        assert_eq!(tipped.status, Status::Running);
        assert!(
            (wz + 20f64.to_radians()).abs() < 1e-12,
            "clamped at the max rate, got {wz}"
        );
        assert_eq!(
            mode_of(&tipped.effort)
                .grasp_model
                .contact_angle_rad
                .map(|a| a > 0.1),
            [true, true]
        );
        // Nearly upright: proportional, and done inside the tolerance.
        let upright = h.tick(&with_tool(tactile_percepts([0.0, 0.0])));
        assert_eq!(upright.status, Status::Done);
        assert!(upright.effort.solve()[Axis::Wz.index()].abs() < 2.0 * 0.5f64.to_radians());
    }

    #[test]
    fn holds_still_until_both_contacts_are_located() {
        let mut h = Harness::new(
            RotateObjectTo::new(read("RotateObjectTo()").unwrap()),
            2_000_000,
        );
        let step = h.tick(&with_tool(deft_framework::Percepts::default()));
        assert_eq!(
            (step.status, step.effort.solve()[Axis::Wz.index()]),
            (Status::Running, 0.0)
        );
    }
}
