//! `HoldObject`: hold the grasped object where it is under object stiffness.

use deft_framework::form::check::non_negative;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{
    Axis, AxisSet, ControlMode, Effort, ModeKind, Needs, Node, SensorKind, Status, TickContext,
};

use super::gains::StiffnessForm;
use super::touch::TouchedAngles;

deft_framework::form! {
    /// Hold the grasped object under Cartesian object stiffness (§5.2): the desired
    /// pose stays where the controller found the object, so a push on it meets the
    /// stiffness. Done after `duration` (0: holds until its phase ends).
    HoldObjectForm as "HoldObject" {
        /// Gains, centre of compliance, grasp force and grasp model.
        stiffness: StiffnessForm = StiffnessForm::default(),
        /// How long to hold, s (0: until preempted).
        #[check(non_negative)]
        duration: f64 = 0.0,
    }
}

/// Holds the object: object-stiffness mode with a still set-point (zero velocity on
/// `vx vy wz`). Done after the form's `duration` when it is not 0.
#[derive(Clone, Debug)]
pub struct HoldObject {
    form: HoldObjectForm,
    touched: TouchedAngles,
    started_ns: deft_framework::Nanos,
}

impl HoldObject {
    /// The node that runs `form`.
    pub fn new(form: HoldObjectForm) -> Self {
        HoldObject {
            form,
            touched: TouchedAngles::default(),
            started_ns: 0,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for HoldObjectForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(HoldObject::new(self.clone())))
    }
}

/// The axes an object-stiffness primitive moves the set-point on.
pub(super) fn planar_axes() -> AxisSet {
    AxisSet::of(&[Axis::Vx, Axis::Vy, Axis::Wz])
}

/// What an object-stiffness primitive with `stiffness` needs of a plant.
pub(super) fn stiffness_needs(stiffness: &StiffnessForm) -> Needs {
    let sensors: &[SensorKind] = if stiffness.uses_touch() {
        &[SensorKind::TactileArray]
    } else {
        &[]
    };
    Needs::new(planar_axes(), sensors).with_mode(ModeKind::ObjectStiffness)
}

/// Asks for object stiffness with set-point velocity `v` (x, y m/s; θ rad/s).
pub(super) fn push_stiffness(
    effort: &mut Effort,
    stiffness: &StiffnessForm,
    touched: &TouchedAngles,
    v: [f64; 3],
) {
    effort.request_mode(ControlMode::ObjectStiffness(stiffness.mode(touched)));
    effort.push_axis(Axis::Vx, v[0]);
    effort.push_axis(Axis::Vy, v[1]);
    effort.push_axis(Axis::Wz, v[2]);
}

impl Node for HoldObject {
    fn name(&self) -> &'static str {
        "HoldObject"
    }

    fn needs(&self) -> Needs {
        stiffness_needs(&self.form.stiffness)
    }

    fn start(&mut self, ctx: &TickContext) {
        self.touched.reset();
        self.started_ns = ctx.now_ns;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.touched.update(ctx.percepts);
        push_stiffness(effort, &self.form.stiffness, &self.touched, [0.0; 3]);
        let held_s = deft_framework::nanos_to_seconds(ctx.now_ns - self.started_ns);
        Status::done_if(self.form.duration > 0.0 && held_s >= self.form.duration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{col, read, read_error};
    use crate::stiffness::testing::{mode_of, tactile_percepts};
    use deft_framework::Harness;

    #[test]
    fn holds_still_in_object_stiffness_with_the_form_gains_then_is_done() {
        let form: HoldObjectForm = read(
            "HoldObject(stiffness: Stiffness(stiffness: (500.0, 200.0, 0.5), grasp_force: 1.5), duration: 0.05)",
        )
        .unwrap();
        let mut h = Harness::new(HoldObject::new(form), 10_000_000);
        let first = h.tick(&deft_framework::Percepts::default());
        assert_eq!(first.status, Status::Running);
        assert_eq!(first.effort.solve(), deft_framework::AxisVector::zeros());
        let mode = mode_of(&first.effort);
        assert_eq!(mode.stiffness, nalgebra::Vector3::new(500.0, 200.0, 0.5));
        assert_eq!(mode.grasp_force_n, 1.5);
        assert_eq!(mode.grasp_model.contact_angle_rad, [0.0, 0.0]);
        let statuses: Vec<_> = (0..6)
            .map(|_| h.tick(&deft_framework::Percepts::default()).status)
            .collect();
        assert_eq!(
            statuses.iter().filter(|s| **s == Status::Done).count(),
            2,
            "{statuses:?}"
        );
    }

    #[test]
    fn the_touch_model_sends_the_measured_contact_angles() {
        let form: HoldObjectForm = read("HoldObject(stiffness: Stiffness(model: Touch))").unwrap();
        let mut h = Harness::new(HoldObject::new(form), 10_000_000);
        let step = h.tick(&tactile_percepts([0.004, 0.004]));
        let angles = mode_of(&step.effort).grasp_model.contact_angle_rad;
        for a in angles {
            // 4 mm of arc on the 12.7 mm taxel surface, to the localiser's accuracy.
            assert!((a - 0.004 / 0.0127).abs() < 0.03, "{angles:?}");
        }
        assert!(
            HoldObject::new(read("HoldObject(stiffness: Stiffness(model: Touch))").unwrap())
                .needs()
                .sensors
                .contains(SensorKind::TactileArray)
        );
    }

    #[test]
    fn negative_gains_are_refused_at_the_field() {
        let text = "HoldObject(stiffness: Stiffness(stiffness: (1.0, -2.0, 0.0)))";
        let (message, at) = read_error::<HoldObjectForm>(text);
        assert!(
            message.contains("`stiffness` must have every component at least 0"),
            "{message}"
        );
        // Located on the inner field's value (ron reports a tuple's check where it ends).
        let value = col(text, "Stiffness(stiffness");
        assert!(
            (value..=value + "(1.0, -2.0, 0.0)".len()).contains(&at),
            "{at}"
        );
    }
}
