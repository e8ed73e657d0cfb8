//! `MoveTo`: servo the tool origin to a point in the base frame.

use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

/// Drives the tool origin to `target_in_base` with the proportional law
/// `ṗ = gain · (target − p)`, its speed capped at `max_speed_m_s` if set (so a path of
/// `MoveTo`s runs at constant speed and turns its corners with whatever acceleration the
/// plant can give), on the three base-frame directions, expressed as three task rows over
/// `vx vy vz` (so it composes with other tasks under `Prioritized`).
/// Done while within `tolerance_m`; keeps servoing after that, so it holds the point.
/// Without a tool-pose sample yet it asks for nothing and keeps running.
#[derive(Clone, Debug)]
pub struct MoveTo {
    /// Goal for the tool origin, base frame, m.
    pub target_in_base: Vector3<f64>,
    /// Proportional gain, 1/s.
    pub gain: f64,
    /// Distance under which the goal counts as met, m.
    pub tolerance_m: f64,
    /// Speed cap, m/s (`None`: none).
    pub max_speed_m_s: Option<f64>,
    /// Servo only base x and y, for a planar stage (needs only `vx vy`). Meant for a tool
    /// whose z axis is parallel to base z (a stage, a hand in a plane, a gripper pointing
    /// down), where base x and y map onto the tool's `vx vy`.
    pub planar: bool,
}

impl Node for MoveTo {
    fn name(&self) -> &'static str {
        "MoveTo"
    }

    fn needs(&self) -> Needs {
        let axes = if self.planar {
            AxisSet::of(&[Axis::Vx, Axis::Vy])
        } else {
            AxisSet::TRANSLATION
        };
        Needs::new(axes, &[SensorKind::ToolPose])
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some(tool) = super::tool(ctx.percepts) else {
            return Status::Running;
        };
        let mut error = self.target_in_base - tool.pose_in_base.translation.vector;
        if self.planar {
            error.z = 0.0;
        }
        let mut velocity = error * self.gain;
        if let Some(cap) = self.max_speed_m_s
            && velocity.norm() > cap
        {
            velocity *= cap / velocity.norm();
        }
        let directions = [Vector3::x(), Vector3::y(), Vector3::z()];
        for axis in &directions[..if self.planar { 2 } else { 3 }] {
            effort.push_row(super::linear_row(&tool, axis), velocity.dot(axis));
        }
        Status::done_if(error.norm() <= self.tolerance_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::Harness;

    #[test]
    fn commands_the_base_frame_error_through_the_tool_rotation() {
        let node = MoveTo {
            target_in_base: Vector3::new(0.1, 0.0, 0.0),
            gain: 2.0,
            tolerance_m: 0.001,
            max_speed_m_s: None,
            planar: false,
        };
        let mut h = Harness::new(node, 10_000_000);
        // Tool yawed by +90°: base +x is tool −y.
        let p = super::super::percepts_at(Vector3::zeros(), std::f64::consts::FRAC_PI_2);
        let step = h.tick(&p);
        assert_eq!(step.status, Status::Running);
        let s = step.effort.solve();
        approx::assert_abs_diff_eq!(s[Axis::Vx.index()], 0.0, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vy.index()], -0.2, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vz.index()], 0.0, epsilon = 1e-12);
    }

    #[test]
    fn the_speed_cap_keeps_the_direction() {
        let node = MoveTo {
            target_in_base: Vector3::new(0.3, 0.4, 0.0),
            gain: 10.0,
            tolerance_m: 0.001,
            max_speed_m_s: Some(0.04),
            planar: false,
        };
        let mut h = Harness::new(node, 10_000_000);
        let s = h
            .tick(&super::super::percepts_at(Vector3::zeros(), 0.0))
            .effort
            .solve();
        approx::assert_abs_diff_eq!(s[Axis::Vx.index()], 0.024, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vy.index()], 0.032, epsilon = 1e-12);
        // Near the goal the proportional law is below the cap and takes over.
        let near = super::super::percepts_at(Vector3::new(0.3, 0.399, 0.0), 0.0);
        let s = h.tick(&near).effort.solve();
        approx::assert_abs_diff_eq!(s[Axis::Vy.index()], 0.01, epsilon = 1e-12);
    }

    #[test]
    fn planar_moves_only_in_x_and_y() {
        let node = MoveTo {
            target_in_base: Vector3::new(0.01, 0.0, 0.5),
            gain: 1.0,
            tolerance_m: 0.001,
            max_speed_m_s: None,
            planar: true,
        };
        assert_eq!(node.needs().axes, AxisSet::of(&[Axis::Vx, Axis::Vy]));
        let mut h = Harness::new(node, 10_000_000);
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0));
        assert_eq!(step.effort.len(), 2);
        approx::assert_abs_diff_eq!(step.effort.solve()[Axis::Vx.index()], 0.01, epsilon = 1e-12);
        // z is not its business: 0.5 m off in z, yet within tolerance in the plane.
        let there = h.tick(&super::super::percepts_at(
            Vector3::new(0.0105, 0.0, 0.0),
            0.0,
        ));
        assert_eq!(there.status, Status::Done);
    }

    #[test]
    fn done_within_tolerance_and_idle_without_pose() {
        let node = MoveTo {
            target_in_base: Vector3::new(0.1, 0.2, 0.3),
            gain: 1.0,
            tolerance_m: 0.001,
            max_speed_m_s: None,
            planar: false,
        };
        let mut h = Harness::new(node, 10_000_000);
        let none = h.tick(&deft_framework::Percepts::default());
        assert_eq!((none.status, none.effort.len()), (Status::Running, 0));
        let near = super::super::percepts_at(Vector3::new(0.1005, 0.2, 0.3), 0.0);
        assert_eq!(h.tick(&near).status, Status::Done);
    }
}
