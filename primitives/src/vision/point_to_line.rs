//! `PointToLine`: the point-to-line visual feedback primitive (§4.2.1).

use deft_framework::form::check::{non_negative, positive, positive_if_set};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{
    AxisSet, Effort, Feature, Nanos, Needs, Node, SensorKind, Status, TickContext,
};

use super::line_task::{self, Constraint};
use super::sight::Sight;

deft_framework::form! {
    /// Bring a feature onto the line through two others (§4.2.1: "the shortest distance
    /// from the specified point to the line is minimized"): in each camera the point's
    /// image distance from the line's image decays as ḋ = −gain·d (2 rows), on vx vy vz
    /// (and wx wy wz with `rotate`). Motion along the line stays free. Holds still while
    /// a feature is hidden in either camera or the frame is older than `max_age`.
    PointToLineForm as "PointToLine" {
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 0.8,
        /// The point to bring onto the line.
        point: Feature = Feature::Setpoint,
        /// The line, through these two features. At least one of the three features
        /// must be on the robot.
        line: (Feature, Feature) = (Feature::EdgeStart, Feature::EdgeEnd),
        /// Distance (triangulated, m) from the point to the line under which the node is
        /// done (latched until restarted; it keeps servoing), or `None`: never done.
        #[check(positive_if_set)]
        tolerance: Option<f64> = None,
        /// Also use the tool's rotation (it moves a robot feature off the tool origin).
        /// Off, wx wy wz stay free for another primitive.
        rotate: bool = false,
        /// Oldest usable vision frame, s (0.15: a 30 Hz tracker has missed two frames).
        #[check(positive)]
        max_age: f64 = 0.15,
    }
}

/// The point-to-line primitive. In camera `i` the error is the signed image distance
/// `dᵢ` of the point's pixel from the image line through the line's two pixels; its
/// rate per tool twist is the chain rule through each robot feature's image Jacobian
/// ([`Sight::point_line`]), features on the object taken as still. Two cameras give two
/// rows: the point reaches the 3-D line (the two image lines back-project to two planes
/// that meet in it), and motion along the line is left to lower priorities.
///
/// Holds still (empty effort) while a feature is hidden in either camera, without a
/// tool pose, or while the frame is older than `max_age`; done only with a
/// `tolerance`, latched, still servoing.
#[derive(Clone, Debug)]
pub struct PointToLine {
    form: PointToLineForm,
    max_age_ns: Nanos,
    done: bool,
}

impl PointToLine {
    /// The node that runs `form` (`max_age_ns` its `max_age`).
    pub fn new(form: PointToLineForm, max_age_ns: Nanos) -> Self {
        PointToLine {
            form,
            max_age_ns,
            done: false,
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for PointToLineForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let constraint: Constraint = (self.point, self.line);
        let ns = line_task::check(b, &[constraint], "line", self.max_age)?;
        Some(Box::new(PointToLine::new(self.clone(), ns)))
    }
}

impl Node for PointToLine {
    fn name(&self) -> &'static str {
        "PointToLine"
    }

    fn needs(&self) -> Needs {
        let axes = if self.form.rotate {
            AxisSet::TRANSLATION.union(AxisSet::ROTATION)
        } else {
            AxisSet::TRANSLATION
        };
        Needs::new(axes, &[SensorKind::StereoCamera, SensorKind::ToolPose])
    }

    fn start(&mut self, _: &TickContext) {
        self.done = false;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if let Some(sight) = Sight::of(ctx, self.max_age_ns) {
            let constraint = (self.form.point, self.form.line);
            let f = &self.form;
            let worst = line_task::push_rows(&sight, &[constraint], f.gain, f.rotate, effort);
            if let (Some(worst), Some(tolerance)) = (worst, f.tolerance) {
                self.done |= worst <= tolerance;
            }
        }
        Status::done_if(self.done)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{TestBuilder, assert_builds, read};
    use crate::vision::distance_to_line_m;
    use crate::vision::testing::{Scene, close_loop};
    use deft_framework::Harness;
    use deft_framework::form::check::nanos_at;
    use nalgebra::{Point3, Vector3};

    fn node(text: &str) -> PointToLine {
        let form: PointToLineForm = read(text).unwrap();
        let ns = nanos_at("max_age", form.max_age).unwrap();
        PointToLine::new(form, ns)
    }

    fn edge(scene: &mut Scene) -> (Point3<f64>, Point3<f64>) {
        let (a, b) = (
            Point3::new(0.02, -0.06, 0.01),
            Point3::new(-0.01, 0.06, 0.03),
        );
        scene.place(Feature::EdgeStart, a);
        scene.place(Feature::EdgeEnd, b);
        (a, b)
    }

    #[test]
    fn brings_the_setpoint_onto_the_line_and_leaves_motion_along_it_free() {
        let mut scene = Scene::new(Vector3::new(0.05, 0.01, -0.04), 0.2);
        let (a, b) = edge(&mut scene);
        let along = |s: &Scene| (s.position(Feature::Setpoint) - a).dot(&(b - a).normalize());
        let before = along(&scene);
        let mut h = Harness::new(
            node("PointToLine(gain: 2.0, tolerance: 0.0005)"),
            10_000_000,
        );
        let steps = close_loop(&mut h, &mut scene, 400);
        let d = distance_to_line_m(&scene.position(Feature::Setpoint), &a, &b).unwrap();
        assert!(d < 1e-4, "{d} m from the line");
        assert_eq!(steps[0].effort.len(), 2);
        assert!(
            steps[0]
                .effort
                .axes()
                .difference(AxisSet::TRANSLATION)
                .is_empty()
        );
        // The least-norm motion of two image-distance rows is nearly normal to the line.
        assert!(
            (along(&scene) - before).abs() < 0.01,
            "{} → {}",
            before,
            along(&scene)
        );
        assert_eq!(steps.last().unwrap().status, Status::Done);
    }

    #[test]
    fn holds_still_while_a_feature_is_hidden() {
        let mut scene = Scene::new(Vector3::new(0.05, 0.01, -0.04), 0.0);
        edge(&mut scene);
        scene.hide(Feature::EdgeEnd, 1);
        let mut h = Harness::new(node("PointToLine()"), 10_000_000);
        let steps = close_loop(&mut h, &mut scene, 10);
        assert!(
            steps
                .iter()
                .all(|s| s.effort.is_empty() && s.status == Status::Running)
        );
    }

    #[test]
    fn a_line_the_tool_cannot_move_is_a_build_error() {
        let form: PointToLineForm =
            read("PointToLine(point: GraspPoint, line: (EdgeStart, EdgeEnd))").unwrap();
        let mut b = TestBuilder::default();
        assert!(NodeForm::<crate::form_testing::NoVocabulary>::build(&form, &mut b).is_none());
        assert!(
            b.errors[0].message.contains("all on the object"),
            "{:?}",
            b.errors
        );
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: PointToLineForm = read("PointToLine()").unwrap();
        assert_eq!(form, PointToLineForm::default());
        assert_eq!(
            (form.point, form.line),
            (Feature::Setpoint, (Feature::EdgeStart, Feature::EdgeEnd))
        );
        let mut scene = Scene::new(Vector3::new(0.02, 0.0, 0.0), 0.0);
        edge(&mut scene);
        assert_builds(&form, node("PointToLine()"), &[scene.percepts(0)]);
    }
}
