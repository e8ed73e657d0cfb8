//! `MakeTwoFingerContact`: bring both fingers to a light contact force (eq 4.3–4.4).

use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

/// Coordinated arm-and-gripper motion that brings both fingers to `force_n` without
/// pushing the object: each finger's closing speed is `cᵢ = gain · (F_des − Fᵢ)`
/// (eq 4.3), and the pair maps to the tool's `vy` and the `grip` rate by eq 4.4 (see
/// [`crate::grasp`] for the signs). A finger already pressing harder than `force_n`
/// backs off while the other closes, so the tool moves with the object instead of
/// shoving it. Done while both forces are within `tolerance_n` of `force_n`.
#[derive(Clone, Debug)]
pub struct MakeTwoFingerContact {
    /// Desired force on each finger, N.
    pub force_n: f64,
    /// Closing speed per newton of force error, m/(s·N).
    pub gain: f64,
    /// Force error under which the contact counts as made, N.
    pub tolerance_n: f64,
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
        let c0 = self.gain * (self.force_n - f0);
        let c1 = self.gain * (self.force_n - f1);
        effort.push_axis(Axis::Vy, (c1 - c0) / 2.0);
        effort.push_axis(Axis::Grip, -(c0 + c1));
        let met = |f: f64| (f - self.force_n).abs() <= self.tolerance_n;
        Status::done_if(met(f0) && met(f1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::Harness;

    fn node() -> MakeTwoFingerContact {
        MakeTwoFingerContact {
            force_n: 0.2,
            gain: 0.01,
            tolerance_n: 0.05,
        }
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
}
