//! `MakeContact`: close the gripper until a finger touches (§4.2.2).

use deft_framework::form::check::positive;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The make-contact primitive (§4.2.2): close the jaws until either finger's force
    /// exceeds `threshold`, then stop. On the grip axis.
    MakeContactForm as "MakeContact" {
        /// Closing speed of the jaws, m/s.
        #[check(positive)]
        speed: f64 = 0.004,
        /// Finger force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

/// The make-contact primitive: with the hand roughly centred on the object, the jaws
/// close at `speed` until the force on either finger exceeds `threshold`; then
/// the gripper is commanded to stop, and the primitive is done (latched until it is
/// started again). Contact usually comes on one finger first; the other is closed by
/// [`super::MakeTwoFingerContact`].
#[derive(Clone, Debug)]
pub struct MakeContact {
    form: MakeContactForm,
    touched: bool,
}

impl MakeContact {
    /// The node that runs `form`.
    pub fn new(form: MakeContactForm) -> Self {
        MakeContact {
            form,
            touched: false,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for MakeContactForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(MakeContact::new(self.clone())))
    }
}

impl Node for MakeContact {
    fn name(&self) -> &'static str {
        "MakeContact"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY.with(Axis::Grip), &[SensorKind::FingerForce])
    }

    fn start(&mut self, _: &TickContext) {
        self.touched = false;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let forces = super::finger_forces(ctx.percepts);
        let threshold = self.form.threshold;
        self.touched |= forces.is_some_and(|f| f.iter().any(|&fi| fi > threshold));
        // No force data yet: hold still rather than close blind.
        let closing = if self.touched || forces.is_none() {
            0.0
        } else {
            self.form.speed
        };
        effort.push_axis(Axis::Grip, -closing);
        Status::done_if(self.touched)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::Harness;

    #[test]
    fn closes_until_either_finger_exceeds_the_threshold_then_stops() {
        let mut h = Harness::new(
            MakeContact::new(MakeContactForm {
                speed: 0.004,
                threshold: 0.05,
            }),
            10_000_000,
        );
        let free = h.tick(&super::super::percepts_with_forces(0.0, 0.01));
        assert_eq!(free.status, Status::Running);
        assert_eq!(free.effort.solve()[Axis::Grip.index()], -0.004);
        let touch = h.tick(&super::super::percepts_with_forces(0.0, 0.06));
        assert_eq!(touch.status, Status::Done);
        assert_eq!(touch.effort.solve()[Axis::Grip.index()], 0.0);
        // Latched: a dip below threshold does not resume closing.
        let after = h.tick(&super::super::percepts_with_forces(0.0, 0.02));
        assert_eq!(
            (after.status, after.effort.solve()[Axis::Grip.index()]),
            (Status::Done, 0.0)
        );
    }

    #[test]
    fn does_not_close_blind() {
        let mut h = Harness::new(
            MakeContact::new(MakeContactForm {
                speed: 0.004,
                threshold: 0.05,
            }),
            10_000_000,
        );
        let step = h.tick(&deft_framework::Percepts::default());
        assert_eq!(
            (step.status, step.effort.solve()[Axis::Grip.index()]),
            (Status::Running, 0.0)
        );
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: MakeContactForm = read("MakeContact(threshold: 0.1)").unwrap();
        let expected = MakeContactForm {
            speed: 0.004,
            threshold: 0.1,
        };
        assert_eq!(form, expected);
        let script = [
            super::super::percepts_with_forces(0.0, 0.06),
            super::super::percepts_with_forces(0.0, 0.2),
        ];
        assert_builds(&form, MakeContact::new(expected), &script);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "MakeContact(speed: 0.0)";
        let (message, at) = read_error::<MakeContactForm>(text);
        assert_eq!(message, "`speed` must be greater than 0, got 0");
        assert_eq!(at, col(text, "speed"));
    }
}
