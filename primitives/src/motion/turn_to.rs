//! `TurnTo`: servo the tool's yaw about the base vertical.

use deft_framework::{AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

/// Turns the tool about the base z axis to `yaw_rad` with `ω_z = gain · (yaw − ψ)`
/// (error wrapped to (−π, π], so it turns the short way), as one task row over
/// `wx wy wz`. Done while within `tolerance_rad`.
#[derive(Clone, Debug)]
pub struct TurnTo {
    /// Goal yaw of the tool about base z, rad.
    pub yaw_rad: f64,
    /// Proportional gain, 1/s.
    pub gain: f64,
    /// Yaw error under which the goal counts as met, rad.
    pub tolerance_rad: f64,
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

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some(tool) = super::tool(ctx.percepts) else {
            return Status::Running;
        };
        let yaw = tool.pose_in_base.rotation.euler_angles().2;
        let error = wrap(self.yaw_rad - yaw);
        effort.push_row(super::angular_row(&tool, &Vector3::z()), self.gain * error);
        Status::done_if(error.abs() <= self.tolerance_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::{Axis, Harness};

    #[test]
    fn turns_the_short_way_round() {
        let node = TurnTo {
            yaw_rad: 3.0,
            gain: 1.0,
            tolerance_rad: 0.01,
        };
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
}
