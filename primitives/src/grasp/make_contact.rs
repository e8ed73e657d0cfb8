//! `MakeContact`: close the gripper until a finger touches (§4.2.2).

use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

/// The make-contact primitive: with the hand roughly centred on the object, the jaws
/// close at `speed_m_s` until the force on either finger exceeds `threshold_n`; then
/// the gripper is commanded to stop, and the primitive is done (latched until it is
/// started again). Contact usually comes on one finger first; the other is closed by
/// [`super::MakeTwoFingerContact`].
#[derive(Clone, Debug)]
pub struct MakeContact {
    /// Closing speed of the jaws, m/s.
    pub speed_m_s: f64,
    /// Finger force that counts as contact, N.
    pub threshold_n: f64,
    touched: bool,
}

impl MakeContact {
    /// A make-contact primitive.
    pub fn new(speed_m_s: f64, threshold_n: f64) -> Self {
        MakeContact {
            speed_m_s,
            threshold_n,
            touched: false,
        }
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
        self.touched |= forces.is_some_and(|f| f.iter().any(|&fi| fi > self.threshold_n));
        // No force data yet: hold still rather than close blind.
        let closing = if self.touched || forces.is_none() {
            0.0
        } else {
            self.speed_m_s
        };
        effort.push_axis(Axis::Grip, -closing);
        Status::done_if(self.touched)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::Harness;

    #[test]
    fn closes_until_either_finger_exceeds_the_threshold_then_stops() {
        let mut h = Harness::new(MakeContact::new(0.004, 0.05), 10_000_000);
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
        let mut h = Harness::new(MakeContact::new(0.004, 0.05), 10_000_000);
        let step = h.tick(&deft_framework::Percepts::default());
        assert_eq!(
            (step.status, step.effort.solve()[Axis::Grip.index()]),
            (Status::Running, 0.0)
        );
    }
}
