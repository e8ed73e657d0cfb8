//! `MoveTo`: servo the tool origin to a point in the base frame.

use deft_framework::form::check::{non_negative, positive, positive_if_set};
use deft_framework::form::{Builder, NodeForm, Seg, Vocabulary};
use deft_framework::store::{Point, PointForm};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};
use nalgebra::Vector3;

deft_framework::form! {
    /// Servo the tool origin to a point in the base frame (ṗ = gain·(target − p), at most
    /// `speed` if given), on vx vy vz. Done while within `tolerance`; keeps holding the
    /// point after.
    MoveToForm as "MoveTo" {
        /// Goal for the tool origin, base frame, m; or `Stored("name")`, a point another
        /// node stored (read when this node starts, plus an optional `offset`).
        target: PointForm,
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 1.0,
        /// Distance under which the goal counts as met, m.
        #[check(positive)]
        tolerance: f64 = 0.001,
        /// Speed cap, m/s, or `None` for none.
        #[check(positive_if_set)]
        speed: Option<f64> = None,
        /// Servo only base x and y (a planar stage: needs only vx vy).
        planar: bool = false,
    }
}

/// Drives the tool origin to the form's `target` (base frame) with the proportional law
/// `ṗ = gain · (target − p)`, its speed capped at `speed` if set (so a path of
/// `MoveTo`s runs at constant speed and turns its corners with whatever acceleration the
/// plant can give), on the three base-frame directions, expressed as three task rows over
/// `vx vy vz` (so it composes with other tasks under `Prioritized`).
/// Done while within `tolerance`; keeps servoing after that, so it holds the point.
/// Without a tool-pose sample yet it asks for nothing and keeps running.
///
/// `planar` servoes only base x and y, for a planar stage (needs only `vx vy`). It is
/// meant for a tool whose z axis is parallel to base z (a stage, a hand in a plane, a
/// gripper pointing down), where base x and y map onto the tool's `vx vy`.
///
/// A stored target is read when the node starts; with nothing stored it fails rather
/// than move to a made-up point.
#[derive(Clone, Debug)]
pub struct MoveTo {
    form: MoveToForm,
    target: Point,
    target_known: bool,
}

impl MoveTo {
    /// The node that runs `form`, going to `target` (the form's `target` built).
    pub fn new(form: MoveToForm, target: Point) -> Self {
        MoveTo {
            form,
            target_known: matches!(target, Point::Literal(_)),
            target,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for MoveToForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let target = self.target.build(b, &[Seg::Field("target")])?;
        Some(Box::new(MoveTo::new(self.clone(), target)))
    }
}

impl Node for MoveTo {
    fn name(&self) -> &'static str {
        "MoveTo"
    }

    fn needs(&self) -> Needs {
        let axes = if self.form.planar {
            AxisSet::of(&[Axis::Vx, Axis::Vy])
        } else {
            AxisSet::TRANSLATION
        };
        Needs::new(axes, &[SensorKind::ToolPose])
    }

    fn start(&mut self, _: &TickContext) {
        self.target_known = self.target.start();
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if !self.target_known {
            return Status::Failed;
        }
        let Some(tool) = super::tool(ctx.percepts) else {
            return Status::Running;
        };
        let f = &self.form;
        let mut error = self.target.get() - tool.pose_in_base.translation.vector;
        if f.planar {
            error.z = 0.0;
        }
        let mut velocity = error * f.gain;
        if let Some(cap) = f.speed
            && velocity.norm() > cap
        {
            velocity *= cap / velocity.norm();
        }
        let directions = [Vector3::x(), Vector3::y(), Vector3::z()];
        for axis in &directions[..if f.planar { 2 } else { 3 }] {
            effort.push_row(super::linear_row(&tool, axis), velocity.dot(axis));
        }
        Status::done_if(error.norm() <= f.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::Harness;

    /// The node of a form whose target is a literal.
    fn literal(form: MoveToForm) -> MoveTo {
        let PointForm::Literal(p) = form.target else {
            panic!("a literal target")
        };
        MoveTo::new(form, Point::Literal(super::super::vec3(p)))
    }

    #[test]
    fn commands_the_base_frame_error_through_the_tool_rotation() {
        let node = literal(MoveToForm {
            target: PointForm::Literal((0.1, 0.0, 0.0)),
            gain: 2.0,
            tolerance: 0.001,
            speed: None,
            planar: false,
        });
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
        let node = literal(MoveToForm {
            target: PointForm::Literal((0.3, 0.4, 0.0)),
            gain: 10.0,
            tolerance: 0.001,
            speed: Some(0.04),
            planar: false,
        });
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
        let node = literal(MoveToForm {
            target: PointForm::Literal((0.01, 0.0, 0.5)),
            gain: 1.0,
            tolerance: 0.001,
            speed: None,
            planar: true,
        });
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
        let node = literal(MoveToForm {
            target: PointForm::Literal((0.1, 0.2, 0.3)),
            gain: 1.0,
            tolerance: 0.001,
            speed: None,
            planar: false,
        });
        let mut h = Harness::new(node, 10_000_000);
        let none = h.tick(&deft_framework::Percepts::default());
        assert_eq!((none.status, none.effort.len()), (Status::Running, 0));
        let near = super::super::percepts_at(Vector3::new(0.1005, 0.2, 0.3), 0.0);
        assert_eq!(h.tick(&near).status, Status::Done);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: MoveToForm = read("MoveTo(target: (0.1, 0.2, 0.0))").unwrap();
        let expected = MoveToForm {
            target: PointForm::Literal((0.1, 0.2, 0.0)),
            gain: 1.0,
            tolerance: 0.001,
            speed: None,
            planar: false,
        };
        assert_eq!(form, expected);
        let capped: MoveToForm =
            read("MoveTo(target: (0.1, 0.2, 0.0), speed: 0.02, planar: true)").unwrap();
        assert_eq!((capped.speed, capped.planar), (Some(0.02), true));
        let script = [
            super::super::percepts_at(Vector3::zeros(), 0.3),
            super::super::percepts_at(Vector3::new(0.1, 0.1995, 0.0), 0.0),
        ];
        assert_builds(&form, literal(expected), &script);
        assert_builds(&capped, literal(capped.clone()), &script);
    }

    #[test]
    fn a_stored_target_is_read_as_the_node_starts_plus_its_offset() {
        use crate::form_testing::TestBuilder;
        use deft_framework::store::{SlotId, StoredValue};
        let form: MoveToForm =
            read("MoveTo(target: Stored(name: \"touch\", offset: (0.0, 0.0, 0.01)))").unwrap();
        let mut b = TestBuilder {
            word: "Stored".into(),
            ..TestBuilder::default()
        };
        let node = NodeForm::build(&form, &mut b).expect("a node");
        let store = b.flow.store().clone();
        store.set(SlotId(0), StoredValue::Point(Vector3::new(0.1, 0.0, 0.0)));
        let mut h = Harness::new(node, 10_000_000);
        let s = h
            .tick(&super::super::percepts_at(Vector3::zeros(), 0.0))
            .effort
            .solve();
        // Gain 1: the velocity is the error to (0.1, 0, 0.01).
        approx::assert_abs_diff_eq!(s[Axis::Vx.index()], 0.1, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(s[Axis::Vz.index()].abs(), 0.01, epsilon = 1e-12);
        store.clear();
        let mut h = Harness::new(NodeForm::build(&form, &mut b).unwrap(), 10_000_000);
        let step = h.tick(&super::super::percepts_at(Vector3::zeros(), 0.0));
        assert_eq!(step.status, Status::Failed);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "MoveTo(target: (0.1, 0.0, 0.0), tolerance: 0.0)";
        let (message, at) = read_error::<MoveToForm>(text);
        assert_eq!(message, "`tolerance` must be greater than 0, got 0");
        assert_eq!(at, col(text, "tolerance"));
        let text = "MoveTo(target: (0.1, 0.0, 0.0), speed: -1.0)";
        let (message, at) = read_error::<MoveToForm>(text);
        assert_eq!(message, "`speed` must be greater than 0, got -1");
        assert_eq!(at, col(text, "speed"));
    }
}
