//! `StayOnLine`: keep the tool origin on a line through the base frame.

use deft_framework::form::check::{non_negative, nonzero_vector, positive};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

deft_framework::form! {
    /// Keep the tool origin on a line (two rows perpendicular to it, on vx vy vz),
    /// leaving motion along the line free. Above a MoveTo in a Prioritized, the tool
    /// reaches its goal only along the line. Done while within `tolerance` of the line.
    StayOnLineForm as "StayOnLine" {
        /// A point of the line, base frame, m.
        point: (f64, f64, f64),
        /// Direction of the line, base frame (any length but zero).
        #[check(nonzero_vector)]
        direction: (f64, f64, f64),
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Distance from the line under which the constraint counts as met, m.
        #[check(positive)]
        tolerance: f64 = 0.001,
    }
}

/// Constrains the two directions perpendicular to a line (the form's `point` and
/// `direction`, base frame; the direction is normalised on use), leaving motion along
/// the line free: two task rows with `ṗ⊥ = gain · (foot of perpendicular − p)⊥`. Under
/// `Prioritized` above a `MoveTo`, the tool approaches its goal only along the line
/// (e.g. down the jaw-clearance corridor). Done while within `tolerance` of the line.
#[derive(Clone, Debug)]
pub struct StayOnLine {
    form: StayOnLineForm,
}

impl StayOnLine {
    /// The node that runs `form`.
    pub fn new(form: StayOnLineForm) -> Self {
        StayOnLine { form }
    }
}

impl<V: Vocabulary> NodeForm<V> for StayOnLineForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(StayOnLine::new(self.clone())))
    }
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
        let f = &self.form;
        let d = super::vec3(f.direction).normalize();
        let to_point = super::vec3(f.point) - tool.pose_in_base.translation.vector;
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
            effort.push_row(super::linear_row(&tool, &n), f.gain * off_line.dot(&n));
        }
        Status::done_if(off_line.norm() <= f.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::{Axis, Harness};

    #[test]
    fn pulls_back_to_a_vertical_line_and_leaves_z_free() {
        let node = StayOnLine::new(StayOnLineForm {
            point: (0.0, 0.0, 0.0),
            direction: (0.0, 0.0, 1.0),
            gain: 1.0,
            tolerance: 1e-4,
        });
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

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: StayOnLineForm =
            read("StayOnLine(point: (0.0, 0.1, 0.0), direction: (0.0, 0.0, 2.0))").unwrap();
        let expected = StayOnLineForm {
            point: (0.0, 0.1, 0.0),
            direction: (0.0, 0.0, 2.0),
            gain: 1.0,
            tolerance: 0.001,
        };
        assert_eq!(form, expected);
        let script = [super::super::percepts_at(Vector3::new(0.01, 0.0, 0.3), 0.2)];
        assert_builds(&form, StayOnLine::new(expected), &script);
    }

    #[test]
    fn a_zero_direction_is_an_error_at_its_value() {
        let text = "StayOnLine(point: (0.0, 0.0, 0.0), direction: (0.0, 0.0, 0.0))";
        let (message, at) = read_error::<StayOnLineForm>(text);
        assert_eq!(message, "`direction` must be a non-zero direction");
        // A compound value is checked once it has been read: ron places the error on
        // its last token, still within the value.
        assert!((col(text, "direction")..text.len()).contains(&at), "{at}");
    }
}
