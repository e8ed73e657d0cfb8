//! `StayOnLine`: keep the tool origin on a line through the base frame.

use deft_framework::{AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

/// Constrains the two directions perpendicular to a line (`point_in_base`,
/// `direction_in_base`), leaving motion along the line free: two task rows with
/// `ṗ⊥ = gain · (foot of perpendicular − p)⊥`. Under `Prioritized` above a `MoveTo`, the
/// tool approaches its goal only along the line (e.g. down the jaw-clearance corridor).
/// Done while within `tolerance_m` of the line.
#[derive(Clone, Debug)]
pub struct StayOnLine {
    /// A point of the line, base frame, m.
    pub point_in_base: Vector3<f64>,
    /// Direction of the line, base frame (normalised on use; must be non-zero).
    pub direction_in_base: Vector3<f64>,
    /// Proportional gain, 1/s.
    pub gain: f64,
    /// Distance from the line under which the constraint counts as met, m.
    pub tolerance_m: f64,
}

impl Node for StayOnLine {
    fn name(&self) -> &'static str {
        "StayOnLine"
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::TRANSLATION, &[SensorKind::ToolPose])
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some(tool) = super::tool(ctx.percepts) else {
            return Status::Running;
        };
        let d = self.direction_in_base.normalize();
        let to_point = self.point_in_base - tool.pose_in_base.translation.vector;
        let off_line = to_point - d * d.dot(&to_point);
        // Any orthonormal pair perpendicular to d spans the constrained directions.
        let n1 = d
            .cross(&if d.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            })
            .normalize();
        let n2 = d.cross(&n1);
        for n in [n1, n2] {
            effort.push_row(super::linear_row(&tool, &n), self.gain * off_line.dot(&n));
        }
        Status::done_if(off_line.norm() <= self.tolerance_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use deft_framework::{Axis, Harness};

    #[test]
    fn pulls_back_to_a_vertical_line_and_leaves_z_free() {
        let node = StayOnLine {
            point_in_base: Vector3::new(0.0, 0.0, 0.0),
            direction_in_base: Vector3::z(),
            gain: 1.0,
            tolerance_m: 1e-4,
        };
        let mut h = Harness::new(node, 10_000_000);
        let step = h.tick(&super::super::percepts_at(
            Vector3::new(0.01, -0.02, 0.5),
            0.0,
        ));
        assert_eq!(step.status, Status::Running);
        assert_eq!(step.effort.len(), 2);
        let s = step.effort.solve();
        approx::assert_abs_diff_eq!(s[Axis::Vx.index()], -0.01, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vy.index()], 0.02, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vz.index()], 0.0, epsilon = 1e-12);
        let on = h.tick(&super::super::percepts_at(Vector3::new(0.0, 0.0, 0.2), 0.0));
        assert_eq!(on.status, Status::Done);
    }
}
