//! `PointToPoint`: the point-to-point visual feedback primitive (§4.2.1, eq 4.1–4.2).

use deft_framework::form::check::{nanos_at, non_negative, positive, positive_if_set};
use deft_framework::form::{Builder, FormError, NodeForm, Vocabulary};
use deft_framework::{
    Axis, AxisSet, AxisVector, Effort, Feature, N_CAMERAS, Nanos, Needs, Node, SensorKind, Status,
    TickContext,
};
use nalgebra::{SVector, Vector3};

use super::image_jacobian::{command_row, project_unclipped, stereo_rows};
use super::sight::Sight;

/// `#[check(servo_axes)]`: when given, at least one axis and never the grip (the image
/// error says nothing about the jaws).
fn servo_axes(name: &'static str, axes: &Option<Vec<Axis>>) -> Result<(), FormError> {
    match axes {
        Some(axes) if axes.is_empty() => Err(FormError::new(format!(
            "`{name}` must name at least one axis (leave it out for all of them)"
        ))),
        Some(axes) if axes.contains(&Axis::Grip) => Err(FormError::new(format!(
            "`{name}` cannot hold `grip`: the image error does not move the jaws"
        ))),
        _ => Ok(()),
    }
}

deft_framework::form! {
    /// Drive the gripper's Setpoint onto the object's GraspPoint (plus `offset`) by
    /// stereo visual servoing (§4.2.1, eq 4.1–4.2): ė = −gain·e on the stereo image
    /// error, on vx vy vz (and wx wy wz with `rotate`). Holds still while either feature
    /// is hidden in either camera or the frame is older than `max_age`. Never done by
    /// itself unless `tolerance` is given: hand over with `VisionSettled`.
    PointToPointForm as "PointToPoint" {
        /// Proportional gain, 1/s: the image error decays as ė = −gain·e, so the tool
        /// approaches at about gain × distance.
        #[check(non_negative)]
        gain: f64 = 0.8,
        /// Displacement of the goal from the GraspPoint, base frame, m (§4.3.1: the
        /// relative position of set-point and grasp location). The goal pixels are the
        /// projections of the triangulated GraspPoint plus this offset.
        offset: (f64, f64, f64) = (0.0, 0.0, 0.0),
        /// Distance (triangulated, m) from the Setpoint to the goal under which the
        /// node is done (latched until restarted; it keeps servoing), or `None`: never
        /// done.
        #[check(positive_if_set)]
        tolerance: Option<f64> = None,
        /// Also use the tool's rotation to move the Setpoint (which matters only when
        /// it is off the tool origin). Off, wx wy wz stay free for another primitive
        /// (§4.2.4's orthogonal combination: vision positions, touch orients).
        rotate: bool = false,
        /// The tool axes the servo moves, or `None`: vx vy vz (and wx wy wz with
        /// `rotate`). With fewer, these axes move as they would in the whole servo
        /// (eq 4.2's s = −gain·J⁺e over every axis it could use, of which only these
        /// components are sent) and the rest stay free for another primitive under
        /// `Orthogonal`: §4.3.2's floppy disk, vision in the camera plane and touch on
        /// the other axes. Rotations need `rotate: true`.
        #[check(servo_axes)]
        axes: Option<Vec<Axis>> = None,
        /// Oldest usable vision frame, s (0.15: a 30 Hz tracker has missed two frames).
        #[check(positive)]
        max_age: f64 = 0.15,
    }
}

/// The point-to-point primitive. Its error is eq 4.1's
/// `e = [r₁ − t₁; r₂ − t₂]`: the Setpoint's pixel `rᵢ` in camera `i` minus the goal's,
/// `tᵢ = πᵢ(T + offset)` with `T` the GraspPoint triangulated from the same frame. The
/// offset enters through `T` because it is a displacement in space (§4.3.1), which only
/// a 3-D point can carry into both images consistently; with a zero offset `tᵢ` is the
/// GraspPoint's own pixel up to its (epipolar) triangulation residual.
///
/// The task is the stereo image Jacobian of the Setpoint reduced to its three
/// well-conditioned rows ([`super::stereo_rows`]), asking for `−gain` times the error
/// in those rows, so the solver's least-squares answer is eq 4.2's `s = −J⁺ e` scaled
/// by the gain. The GraspPoint is taken as still (its motion is seen frame by frame).
///
/// It holds still (empty effort, `Running`, or `Done` once latched) while either
/// feature is hidden in either camera, without a tool pose, or while the newest frame is
/// older than `max_age`. It is done only with a `tolerance`, latched from the first
/// frame within it until it is started again, still servoing so it holds the point.
#[derive(Clone, Debug)]
pub struct PointToPoint {
    form: PointToPointForm,
    max_age_ns: Nanos,
    /// The axes the servo's solution may use: translation, and rotation with `rotate`.
    allowed: AxisSet,
    /// The axes it moves: `axes`, or all of `allowed`.
    axes: AxisSet,
    done: bool,
}

impl PointToPoint {
    /// The node that runs `form` (`max_age_ns` its `max_age`), or why it cannot: an
    /// `axes` rotation without `rotate`.
    pub fn new(form: PointToPointForm, max_age_ns: Nanos) -> Result<Self, FormError> {
        let allowed = if form.rotate {
            AxisSet::TRANSLATION.union(AxisSet::ROTATION)
        } else {
            AxisSet::TRANSLATION
        };
        let axes = form.axes.as_deref().map_or(allowed, AxisSet::of);
        let refused = axes.difference(allowed);
        if !refused.is_empty() {
            return Err(FormError::new(format!(
                "`axes` names {} but `rotate` is false: the servo moves no rotation",
                refused.names()
            ))
            .with_help("add `rotate: true`, or leave the rotations out of `axes`"));
        }
        Ok(PointToPoint {
            form,
            max_age_ns,
            allowed,
            axes,
            done: false,
        })
    }

    fn status(&self) -> Status {
        Status::done_if(self.done)
    }
}

impl<V: Vocabulary> NodeForm<V> for PointToPointForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        match nanos_at("max_age", self.max_age).and_then(|ns| PointToPoint::new(self.clone(), ns)) {
            Ok(node) => Some(Box::new(node)),
            Err(e) => {
                b.error(e);
                None
            }
        }
    }
}

impl Node for PointToPoint {
    fn name(&self) -> &'static str {
        "PointToPoint"
    }

    fn needs(&self) -> Needs {
        Needs::new(self.axes, &[SensorKind::StereoCamera, SensorKind::ToolPose])
    }

    fn start(&mut self, _: &TickContext) {
        self.done = false;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let Some(sight) = Sight::of(ctx, self.max_age_ns) else {
            return self.status();
        };
        let (Some(setpoint_px), Some(setpoint), Some(grasp)) = (
            sight.frame.stereo(Feature::Setpoint),
            sight.position(Feature::Setpoint),
            sight.position(Feature::GraspPoint),
        ) else {
            return self.status();
        };
        let (x, y, z) = self.form.offset;
        let goal = grasp + Vector3::new(x, y, z);
        let mut error_px = SVector::<f64, 4>::zeros();
        for i in 0..N_CAMERAS {
            let Some(goal_px) = project_unclipped(&sight.frame.rig.cameras[i], &goal) else {
                return self.status();
            };
            let e = setpoint_px[i] - goal_px;
            error_px[2 * i] = e.x;
            error_px[2 * i + 1] = e.y;
        }
        let Some((mut rows, error)) =
            stereo_rows(&sight.frame.rig, &sight.tool_in_base, &setpoint, &error_px)
        else {
            return self.status();
        };
        if !self.form.rotate {
            rows.fixed_view_mut::<3, 3>(0, 3).fill(0.0);
        }
        let task_velocity = -self.form.gain * error;
        if self.axes == self.allowed {
            for k in 0..3 {
                effort.push_row(command_row(&rows.row(k).into_owned()), task_velocity[k]);
            }
        } else {
            // The whole servo's least-squares, least-norm twist; only the chosen axes'
            // components are sent, each as its own axis row, so a partner primitive
            // under `Orthogonal` owns the rest.
            let Ok(twist) = rows.svd(true, true).solve(&task_velocity, 1e-12) else {
                return self.status();
            };
            for axis in self.axes.iter() {
                let mut row = AxisVector::zeros();
                row[axis.index()] = 1.0;
                effort.push_row(row, twist[axis.index()]);
            }
        }
        if let Some(tolerance) = self.form.tolerance {
            self.done |= (setpoint - goal).norm() <= tolerance;
        }
        self.status()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use crate::vision::testing::{Scene, close_loop};
    use deft_framework::{Axis, Harness};
    use nalgebra::Point3;

    fn node(text: &str) -> PointToPoint {
        let form: PointToPointForm = read(text).unwrap();
        let ns = nanos_at("max_age", form.max_age).unwrap();
        PointToPoint::new(form, ns).unwrap()
    }

    #[test]
    fn drives_the_setpoint_onto_the_grasp_point_on_a_pure_integrator() {
        let mut scene = Scene::new(Vector3::new(0.06, -0.05, 0.04), 0.3);
        scene.place(Feature::GraspPoint, Point3::new(-0.02, 0.03, -0.01));
        let start = scene.distance(Feature::Setpoint, Feature::GraspPoint);
        let mut h = Harness::new(node("PointToPoint(gain: 2.0)"), 10_000_000);
        let steps = close_loop(&mut h, &mut scene, 400);
        let end = scene.distance(Feature::Setpoint, Feature::GraspPoint);
        assert!(start > 0.1 && end < 1e-4, "from {start} m to {end} m");
        // A proportional servo at gain 2: after 1 s the error is about e⁻² of the start
        // (the 30 Hz frames' hold slows it a little).
        let at_1s = scene.distance_history()[100];
        assert!((0.08..0.25).contains(&(at_1s / start)), "{}", at_1s / start);
        assert!(
            steps.iter().all(|s| s.status == Status::Running),
            "never done by itself"
        );
        // It owns translation only.
        assert!(
            steps[0]
                .effort
                .axes()
                .difference(AxisSet::TRANSLATION)
                .is_empty()
        );
    }

    #[test]
    fn an_offset_moves_the_goal_in_space() {
        let mut scene = Scene::new(Vector3::new(0.05, 0.05, 0.0), 0.0);
        scene.place(Feature::GraspPoint, Point3::new(0.0, 0.0, 0.0));
        let mut h = Harness::new(
            node("PointToPoint(gain: 3.0, offset: (0.0, 0.0, 0.02), tolerance: 0.0005)"),
            10_000_000,
        );
        let steps = close_loop(&mut h, &mut scene, 300);
        let setpoint = scene.position(Feature::Setpoint);
        assert!(
            (setpoint - Point3::new(0.0, 0.0, 0.02)).norm() < 2e-4,
            "{setpoint}"
        );
        let first_done = steps.iter().position(|s| s.status == Status::Done).unwrap();
        assert!(
            steps[first_done..].iter().all(|s| s.status == Status::Done),
            "latched"
        );
    }

    #[test]
    fn rotate_uses_the_rotation_axes_for_a_setpoint_off_the_tool_origin() {
        let mut scene = Scene::new(Vector3::new(0.03, 0.0, 0.0), 0.0);
        scene.attach(Feature::Setpoint, Vector3::new(0.0, 0.0, 0.05));
        scene.place(Feature::GraspPoint, Point3::new(0.0, 0.02, -0.06));
        let mut h = Harness::new(node("PointToPoint(gain: 2.0, rotate: true)"), 10_000_000);
        assert!(h.node().needs().axes.contains(Axis::Wz));
        let steps = close_loop(&mut h, &mut scene, 400);
        assert!(
            !steps[0]
                .effort
                .axes()
                .intersection(AxisSet::ROTATION)
                .is_empty()
        );
        assert!(scene.distance(Feature::Setpoint, Feature::GraspPoint) < 1e-4);
    }

    #[test]
    fn axes_restrict_the_servo_to_some_tool_axes_and_leave_the_rest_free() {
        // Unyawed, so the tool axes are the base axes.
        let mut scene = Scene::new(Vector3::new(0.03, 0.02, -0.01), 0.0);
        scene.place(Feature::GraspPoint, Point3::origin());
        let mut h = Harness::new(node("PointToPoint(gain: 2.0, axes: [vx, vz])"), 10_000_000);
        let vx_vz = AxisSet::of(&[Axis::Vx, Axis::Vz]);
        assert_eq!(h.node().needs().axes, vx_vz);
        let steps = close_loop(&mut h, &mut scene, 400);
        assert!(
            steps
                .iter()
                .all(|s| s.effort.axes().difference(vx_vz).is_empty())
        );
        // The error on x and z is servoed out (to a perspective bias of a fraction of a
        // millimetre from the 2 cm left on y); y, which it may not move, is left.
        let setpoint = scene.position(Feature::Setpoint);
        assert!(
            setpoint.x.abs() < 1e-3 && setpoint.z.abs() < 1e-3,
            "{setpoint}"
        );
        assert!((setpoint.y - 0.02).abs() < 1e-6, "{setpoint:?}");
    }

    #[test]
    fn axes_are_checked_where_they_are_written() {
        for (text, expected) in [
            (
                "PointToPoint(axes: [])",
                "`axes` must name at least one axis",
            ),
            (
                "PointToPoint(axes: [vx, grip])",
                "`axes` cannot hold `grip`",
            ),
        ] {
            let (message, at) = read_error::<PointToPointForm>(text);
            assert!(message.starts_with(expected), "{message}");
            // Within the list written (the error may mark its end).
            assert!((col(text, "axes")..=text.len()).contains(&at), "{at}");
        }
        let form: PointToPointForm = read("PointToPoint(axes: [vx, wz])").unwrap();
        let e = PointToPoint::new(form, 1).unwrap_err();
        assert!(
            e.to_string().contains("names wz but `rotate` is false"),
            "{e}"
        );
        let form: PointToPointForm = read("PointToPoint(axes: [vx, wz], rotate: true)").unwrap();
        assert!(PointToPoint::new(form, 1).is_ok());
    }

    #[test]
    fn holds_still_while_a_feature_is_hidden_or_the_frame_is_old() {
        let mut scene = Scene::new(Vector3::new(0.05, 0.0, 0.0), 0.0);
        scene.place(Feature::GraspPoint, Point3::origin());
        let mut h = Harness::new(node("PointToPoint(gain: 1.0)"), 10_000_000);
        let seen = h.tick(&scene.percepts(0));
        assert_eq!(seen.effort.len(), 3);
        scene.hide(Feature::GraspPoint, 1);
        let hidden = h.tick(&scene.percepts(10_000_000));
        assert_eq!((hidden.status, hidden.effort.len()), (Status::Running, 0));
        scene.show(Feature::GraspPoint);
        scene.hide(Feature::Setpoint, 0);
        assert!(h.tick(&scene.percepts(20_000_000)).effort.is_empty());
        scene.show(Feature::Setpoint);
        // A frame 0.2 s old, the default max_age 0.15 s: too old to servo on.
        let mut old = scene.percepts(30_000_000);
        let mut h = Harness::new(node("PointToPoint(gain: 1.0)"), 10_000_000);
        for _ in 0..20 {
            h.tick(&old);
        }
        old.vision.as_mut().unwrap().fresh = false;
        let stale = h.tick(&old);
        assert!(h.now_ns() > 200_000_000 && stale.effort.is_empty());
        // No vision, no tool: nothing.
        let none = h.tick(&deft_framework::Percepts::default());
        assert!(none.effort.is_empty());
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: PointToPointForm = read("PointToPoint()").unwrap();
        assert_eq!(form, PointToPointForm::default());
        assert_eq!((form.gain, form.tolerance, form.rotate), (0.8, None, false));
        let mut scene = Scene::new(Vector3::new(0.02, 0.0, 0.0), 0.0);
        let expected = node("PointToPoint()");
        assert_builds(&form, expected, &[scene.percepts(0)]);
        let text = "PointToPoint(gain: 1.0, tolerance: 0.0)";
        let (message, at) = read_error::<PointToPointForm>(text);
        assert_eq!(message, "`tolerance` must be greater than 0, got 0");
        assert_eq!(at, col(text, "tolerance"));
    }
}
