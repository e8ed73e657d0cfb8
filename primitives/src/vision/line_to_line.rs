//! `LineToLine`: the line-to-line visual feedback primitive (§4.2.1).

use deft_framework::form::check::{non_negative, positive, positive_if_set};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{
    AxisSet, Effort, Feature, Nanos, Needs, Node, SensorKind, Status, TickContext,
};

use super::line_task::{self, Constraint};
use super::sight::Sight;

deft_framework::form! {
    /// Bring a line on the tool onto a line of the object (§4.2.1: "the orientation and
    /// positional error between the two lines must be reduced"): in each camera the
    /// image distances of both ends of `line` from the image line of `onto` decay as
    /// ḋ = −gain·d (4 rows, on vx vy vz wx wy wz). Motion along the line and rotation
    /// about it stay free. Holds still while a feature is hidden in either camera or the
    /// frame is older than `max_age`.
    LineToLineForm as "LineToLine" {
        /// Proportional gain, 1/s.
        #[check(non_negative)]
        gain: f64 = 0.8,
        /// The line to move, through these two features (at least one on the robot).
        line: (Feature, Feature) = (Feature::ToolLineStart, Feature::ToolLineEnd),
        /// The line to bring it onto.
        onto: (Feature, Feature) = (Feature::EdgeStart, Feature::EdgeEnd),
        /// Largest distance (triangulated, m) of an end of `line` from the line `onto`
        /// under which the node is done (latched until restarted; it keeps servoing),
        /// or `None`: never done.
        #[check(positive_if_set)]
        tolerance: Option<f64> = None,
        /// Oldest usable vision frame, s (0.15: a 30 Hz tracker has missed two frames).
        #[check(positive)]
        max_age: f64 = 0.15,
    }
}

/// The line-to-line primitive: two point-to-line constraints, each end of `line` onto
/// the line `onto`, in both cameras (4 rows). A 3-D line has four degrees of freedom,
/// and each camera's image line back-projects to a plane, so the four distances vanish
/// exactly when the two lines coincide: position and orientation, except the motion
/// along the line and the rotation about it. The rows lose rank when the object's line
/// lies in an epipolar plane (both image lines then back-project to the same plane: the
/// stereo singularity of §4.3.2), where the solver's damping takes over.
///
/// Holds still (empty effort) while a feature is hidden in either camera, without a
/// tool pose, or while the frame is older than `max_age`; done only with a
/// `tolerance`, latched, still servoing.
#[derive(Clone, Debug)]
pub struct LineToLine {
    form: LineToLineForm,
    max_age_ns: Nanos,
    done: bool,
}

impl LineToLine {
    /// The node that runs `form` (`max_age_ns` its `max_age`).
    pub fn new(form: LineToLineForm, max_age_ns: Nanos) -> Self {
        LineToLine {
            form,
            max_age_ns,
            done: false,
        }
    }

    fn constraints(&self) -> [Constraint; 2] {
        let f = &self.form;
        [(f.line.0, f.onto), (f.line.1, f.onto)]
    }
}

impl<V: Vocabulary> NodeForm<V> for LineToLineForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let node = LineToLine::new(self.clone(), 0);
        let ns = line_task::check(b, &node.constraints(), "line", self.max_age)?;
        Some(Box::new(LineToLine::new(self.clone(), ns)))
    }
}

impl Node for LineToLine {
    fn name(&self) -> &'static str {
        "LineToLine"
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::TRANSLATION.union(AxisSet::ROTATION),
            &[SensorKind::StereoCamera, SensorKind::ToolPose],
        )
    }

    fn start(&mut self, _: &TickContext) {
        self.done = false;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if let Some(sight) = Sight::of(ctx, self.max_age_ns) {
            let worst =
                line_task::push_rows(&sight, &self.constraints(), self.form.gain, true, effort);
            if let (Some(worst), Some(tolerance)) = (worst, self.form.tolerance) {
                self.done |= worst <= tolerance;
            }
        }
        Status::done_if(self.done)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, read};
    use crate::vision::distance_to_line_m;
    use crate::vision::testing::{Scene, close_loop};
    use deft_framework::Harness;
    use deft_framework::form::check::nanos_at;
    use nalgebra::{Point3, Vector3};

    fn node(text: &str) -> LineToLine {
        let form: LineToLineForm = read(text).unwrap();
        let ns = nanos_at("max_age", form.max_age).unwrap();
        LineToLine::new(form, ns)
    }

    /// An edge tilted 15° from vertical, 3 cm from the tool's axis.
    fn edge(scene: &mut Scene) -> (Point3<f64>, Point3<f64>) {
        let tilt = 15f64.to_radians();
        let (c, d) = (
            Point3::new(0.0, 0.03, 0.0),
            Vector3::new(0.0, tilt.sin(), -tilt.cos()),
        );
        let (a, b) = (c - d * 0.05, c + d * 0.05);
        scene.place(Feature::EdgeStart, a);
        scene.place(Feature::EdgeEnd, b);
        (a, b)
    }

    fn worst(scene: &Scene, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
        [Feature::ToolLineStart, Feature::ToolLineEnd]
            .map(|f| distance_to_line_m(&scene.position(f), a, b).unwrap())
            .into_iter()
            .fold(0.0, f64::max)
    }

    #[test]
    fn aligns_the_tool_line_with_the_edge_in_position_and_orientation() {
        let mut scene = Scene::new(Vector3::new(0.02, -0.02, 0.01), 0.3);
        let (a, b) = edge(&mut scene);
        let start = worst(&scene, &a, &b);
        let mut h = Harness::new(node("LineToLine(gain: 2.0, tolerance: 0.0005)"), 10_000_000);
        let steps = close_loop(&mut h, &mut scene, 500);
        let end = worst(&scene, &a, &b);
        assert!(start > 0.03 && end < 1e-4, "{start} → {end}");
        // The tool's approach axis now lies along the edge (up to its direction).
        let axis = scene.tool.rotation * Vector3::z();
        let angle = axis.cross(&(b - a).normalize()).norm().asin().to_degrees();
        assert!(angle < 0.05, "{angle}°");
        assert_eq!(steps[0].effort.len(), 4);
        assert!(steps[0].effort.axes().contains(deft_framework::Axis::Wx));
        assert_eq!(steps.last().unwrap().status, Status::Done);
    }

    #[test]
    fn holds_still_while_a_tool_line_end_is_hidden() {
        let mut scene = Scene::new(Vector3::new(0.02, -0.02, 0.01), 0.3);
        edge(&mut scene);
        scene.hide(Feature::ToolLineEnd, 0);
        let mut h = Harness::new(node("LineToLine()"), 10_000_000);
        let steps = close_loop(&mut h, &mut scene, 10);
        assert!(
            steps
                .iter()
                .all(|s| s.effort.is_empty() && s.status == Status::Running)
        );
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: LineToLineForm = read("LineToLine()").unwrap();
        assert_eq!(form, LineToLineForm::default());
        let mut scene = Scene::new(Vector3::new(0.02, 0.0, 0.0), 0.0);
        edge(&mut scene);
        assert_builds(&form, node("LineToLine()"), &[scene.percepts(0)]);
        assert!(read::<LineToLineForm>("LineToLine(onto: (EdgeStart, Edge))").is_err());
    }
}
