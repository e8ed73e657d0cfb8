//! `IncreaseGraspForce`: servo the average grip force with the gripper alone (eq 4.5).

use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

/// Once both fingers touch, the grasp force is servoed with the gripper velocity alone,
/// `v_g = K (F_des − F_avg)` (eq 4.5), on the *average* of the two finger forces: using
/// each finger's own error would turn any difference between the sensors into a tool
/// drift (§4.2.2). `v_g` is a closing speed, so the `grip` (opening) rate is `−v_g`.
/// Done while the average is within `tolerance_n` of `force_n`; keeps servoing after.
#[derive(Clone, Debug)]
pub struct IncreaseGraspForce {
    /// Desired average grasp force, N.
    pub force_n: f64,
    /// Closing speed per newton of force error, m/(s·N).
    pub gain: f64,
    /// Force error under which the target counts as reached, N.
    pub tolerance_n: f64,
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
        let average = (f0 + f1) / 2.0;
        effort.push_axis(Axis::Grip, -self.gain * (self.force_n - average));
        Status::done_if((average - self.force_n).abs() <= self.tolerance_n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::Harness;

    #[test]
    fn servoes_the_average_not_each_finger() {
        let node = IncreaseGraspForce {
            force_n: 2.2,
            gain: 0.004,
            tolerance_n: 0.1,
        };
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
}
