//! `ServoFloat`: grasp with the arm in force-float ("sfloat", §4.3.2), the baseline the
//! tactile grasp is compared with.

use deft_framework::form::check::{positive, positive_if_set};
use deft_framework::form::{Builder, FormError, NodeForm, Vocabulary};
use deft_framework::{
    Axis, AxisSet, ControlMode, Effort, ModeKind, Nanos, Needs, Node, SensorKind, Status,
    TickContext,
};

/// `#[check(float_axes)]`: at least one axis to float, and never the grip (the grip is
/// what this primitive closes).
fn float_axes(name: &'static str, axes: &[Axis]) -> Result<(), FormError> {
    if axes.is_empty() {
        Err(
            FormError::new(format!("`{name}` must name at least one axis to float")).with_help(
                "the thesis's sfloat floats the arm in the gripper's plane: [vy, vz, wx]",
            ),
        )
    } else if axes.contains(&Axis::Grip) {
        Err(FormError::new(format!(
            "`{name}` cannot float `grip`: the gripper closes under velocity control"
        )))
    } else {
        Ok(())
    }
}

/// `#[check(fraction)]`: a number in (0, 1].
fn fraction(name: &'static str, x: &f64) -> Result<(), FormError> {
    if *x > 0.0 && *x <= 1.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be in (0, 1], got {x}"
        )))
    }
}

deft_framework::form! {
    /// The force-float grasp ("sfloat", §4.3.2): the arm servoes the wrist wrench to
    /// zero on `axes` (the plant's ForceFloat mode) while the jaws close at `speed`.
    /// Done when the mean finger force reaches `force` (if given and sensed), or when
    /// the jaws stall: over `stall_time` they closed less than `stall_fraction` of what
    /// `speed` asks.
    ServoFloatForm as "ServoFloat" {
        /// The tool axes that float (follow the wrist wrench), e.g. `[vy, vz, wx]`.
        #[check(float_axes)]
        axes: Vec<Axis> = vec![Axis::Vy, Axis::Vz, Axis::Wx],
        /// Closing speed of the jaws, m/s.
        #[check(positive)]
        speed: f64 = 0.004,
        /// Mean finger force that ends the grasp, N; `None`: the grasp ends when the
        /// jaws stall (a gripper without touch sensing, as the thesis's baseline).
        #[check(positive_if_set)]
        force: Option<f64> = None,
        /// Window over which the jaws' closing is measured for a stall, s.
        #[check(positive)]
        stall_time: f64 = 0.2,
        /// The jaws stall when they close less than this fraction of `speed`·`stall_time`
        /// over a window.
        #[check(fraction)]
        stall_fraction: f64 = 0.25,
    }
}

/// Why a [`ServoFloat`] finished.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloatEnding {
    /// The mean finger force reached the form's `force`.
    Force,
    /// The jaws stopped closing.
    Stall,
}

/// The force-float grasp baseline. Every tick it asks for
/// [`ControlMode::ForceFloat`] on its axes (their velocity rows are zero, so the arm
/// moves only as the wrist wrench drives it and no other node can command them) and
/// closes the jaws at `speed`.
///
/// How it ends, and why so: with the arm floating, squeezing the object is an internal
/// force the wrist does not see, so the wrist force is no measure of the grasp (it is
/// what the float drives to zero); the gripper without touch sensing closes until it
/// stalls on the object, which is how the thesis's benchmark reached its grasp force
/// (Fig 4.7 right, "without tactile sensing"). So the grasp is done when the jaws stall
/// — the opening, measured over windows of `stall_time`, shrinks by less than
/// `stall_fraction·speed·stall_time` in one — or, if `force` is given and both fingers
/// sense force, when their mean reaches it. Then the jaws stop (grip 0, the screw holds
/// them) and it stays done (the float request goes on while it is ticked). A task caps
/// the time with `Timeout` if it must.
///
/// It holds still — zero rows on its axes and the grip, no mode request, so the arm is
/// velocity-held rather than floating — while the wrist sensor or the jaw opening is
/// missing or not finite: a float on a wrist sensor that has stopped would drift.
#[derive(Clone, Debug)]
pub struct ServoFloat {
    form: ServoFloatForm,
    axes: AxisSet,
    stall_ns: Nanos,
    /// Start of the current stall window: (time, opening), once the opening is known.
    window: Option<(Nanos, f64)>,
    ended: Option<FloatEnding>,
}

impl ServoFloat {
    /// The node that runs `form`.
    pub fn new(form: ServoFloatForm) -> Self {
        let axes = AxisSet::of(&form.axes);
        // Checked positive as read; a window past the clock's range never completes.
        let stall_ns = deft_framework::seconds_to_nanos(form.stall_time).unwrap_or(Nanos::MAX);
        ServoFloat {
            form,
            axes,
            stall_ns,
            window: None,
            ended: None,
        }
    }

    /// Why it finished, once it has.
    pub fn ending(&self) -> Option<FloatEnding> {
        self.ended
    }

    fn hold(&self, effort: &mut Effort) {
        for axis in self.axes.iter() {
            effort.push_axis(axis, 0.0);
        }
        effort.push_axis(Axis::Grip, 0.0);
    }

    /// Whether the jaws, closing, have stalled by `now_ns` (with the window moved on).
    fn stalled(&mut self, now_ns: Nanos, opening_m: f64) -> bool {
        let Some((since_ns, opening_then)) = self.window else {
            self.window = Some((now_ns, opening_m));
            return false;
        };
        if now_ns.saturating_sub(since_ns) < self.stall_ns {
            return false;
        }
        let expected = self.form.speed * deft_framework::nanos_to_seconds(now_ns - since_ns);
        self.window = Some((now_ns, opening_m));
        opening_then - opening_m < self.form.stall_fraction * expected
    }
}

impl<V: Vocabulary> NodeForm<V> for ServoFloatForm {
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        Some(Box::new(ServoFloat::new(self.clone())))
    }
}

impl Node for ServoFloat {
    fn name(&self) -> &'static str {
        "ServoFloat"
    }

    fn needs(&self) -> Needs {
        const SENSORS: [SensorKind; 3] = [
            SensorKind::WristForce,
            SensorKind::ToolPose,
            SensorKind::FingerForce,
        ];
        // Finger forces only when they can end the grasp.
        let n = if self.form.force.is_some() { 3 } else { 2 };
        Needs::new(self.axes.with(Axis::Grip), &SENSORS[..n]).with_mode(ModeKind::ForceFloat)
    }

    fn start(&mut self, _: &TickContext) {
        self.window = None;
        self.ended = None;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let p = ctx.percepts;
        let wrist_ok = p.wrist.is_some_and(|w| {
            let w = w.value;
            w.force_n
                .iter()
                .chain(w.torque_nm.iter())
                .all(|x| x.is_finite())
        });
        let opening = p.tool.map(|t| t.value.opening_m).filter(|o| o.is_finite());
        let Some(opening_m) = opening.filter(|_| wrist_ok) else {
            self.hold(effort);
            return Status::done_if(self.ended.is_some());
        };
        if self.ended.is_none() {
            let mean_force = super::finger_forces(p)
                .map(|[f0, f1]| 0.5 * (f0 + f1))
                .filter(|f| f.is_finite());
            let pressed = self
                .form
                .force
                .zip(mean_force)
                .is_some_and(|(target, f)| f >= target);
            if pressed {
                self.ended = Some(FloatEnding::Force);
            } else if self.stalled(ctx.now_ns, opening_m) {
                self.ended = Some(FloatEnding::Stall);
            }
        }
        effort.request_mode(ControlMode::ForceFloat { axes: self.axes });
        for axis in self.axes.iter() {
            effort.push_axis(axis, 0.0);
        }
        let closing = if self.ended.is_some() {
            0.0
        } else {
            self.form.speed
        };
        effort.push_axis(Axis::Grip, -closing);
        Status::done_if(self.ended.is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{assert_builds, read, read_error};
    use deft_framework::{Harness, Percepts, Stamped, ToolState, Wrench};

    fn fresh<T>(value: T) -> Option<Stamped<T>> {
        Some(Stamped {
            value,
            sampled_ns: 0,
            fresh: true,
        })
    }

    fn percepts(opening_m: f64) -> Percepts {
        Percepts {
            tool: fresh(ToolState {
                opening_m,
                ..ToolState::default()
            }),
            wrist: fresh(Wrench::default()),
            ..Percepts::default()
        }
    }

    #[test]
    fn asks_for_force_float_on_its_axes_and_closes() {
        let mut h = Harness::new(ServoFloat::new(ServoFloatForm::default()), 10_000_000);
        let step = h.tick(&percepts(0.03));
        let floating = AxisSet::of(&[Axis::Vy, Axis::Vz, Axis::Wx]);
        assert_eq!(
            step.effort.mode(),
            Some(ControlMode::ForceFloat { axes: floating })
        );
        assert_eq!(step.effort.axes(), floating.with(Axis::Grip));
        let s = step.effort.solve();
        assert_eq!(s[Axis::Grip.index()], -0.004);
        assert_eq!(s[Axis::Vy.index()], 0.0);
        assert_eq!(step.status, Status::Running);
        let needs = h.node().needs();
        assert!(needs.modes.contains(ModeKind::ForceFloat));
        assert!(needs.sensors.contains(SensorKind::WristForce));
        assert!(!needs.sensors.contains(SensorKind::FingerForce));
    }

    #[test]
    fn ends_when_the_jaws_stall_on_the_object() {
        let mut h = Harness::new(ServoFloat::new(ServoFloatForm::default()), 10_000_000);
        // The jaws close at the commanded 4 mm/s until they meet a 10 mm object at
        // 0.6 s, then stop (the screw stalls on it).
        let mut opening = 0.0124;
        let mut done_at = None;
        for tick in 0..200 {
            let step = h.tick(&percepts(opening));
            if step.status == Status::Done {
                done_at = Some(tick);
                assert_eq!(step.effort.solve()[Axis::Grip.index()], 0.0);
                break;
            }
            opening = (opening + step.effort.solve()[Axis::Grip.index()] * 0.01).max(0.010);
        }
        // Contact at tick 60; the first window that sees less than a quarter of the
        // expected closing ends at tick 80 (windows start at 0, 20, 40, 60).
        assert_eq!(done_at, Some(80));
        assert_eq!(h.node().ending(), Some(FloatEnding::Stall));
        // Latched.
        let after = h.tick(&percepts(0.02));
        assert_eq!(after.status, Status::Done);
    }

    #[test]
    fn a_free_closing_gripper_does_not_stall() {
        let mut h = Harness::new(ServoFloat::new(ServoFloatForm::default()), 10_000_000);
        let mut opening = 0.05;
        for _ in 0..500 {
            let step = h.tick(&percepts(opening));
            assert_eq!(step.status, Status::Running);
            opening += step.effort.solve()[Axis::Grip.index()] * 0.01;
        }
    }

    #[test]
    fn ends_on_the_finger_force_when_given() {
        let form = ServoFloatForm {
            force: Some(1.0),
            axes: vec![Axis::Vy],
            ..ServoFloatForm::default()
        };
        let node = ServoFloat::new(form);
        assert!(node.needs().sensors.contains(SensorKind::FingerForce));
        let mut h = Harness::new(node, 10_000_000);
        let mut p = percepts(0.03);
        p.fingers[0].contact_force_n = fresh(0.8);
        p.fingers[1].contact_force_n = fresh(0.9);
        assert_eq!(h.tick(&p).status, Status::Running);
        p.tool = fresh(ToolState {
            opening_m: 0.029,
            ..ToolState::default()
        });
        p.fingers[1].contact_force_n = fresh(1.3);
        let step = h.tick(&p);
        assert_eq!(step.status, Status::Done);
        assert_eq!(h.node().ending(), Some(FloatEnding::Force));
        assert_eq!(
            step.effort.mode(),
            Some(ControlMode::ForceFloat {
                axes: AxisSet::of(&[Axis::Vy])
            })
        );
    }

    #[test]
    fn holds_still_and_does_not_float_without_the_wrist_or_the_opening() {
        let mut h = Harness::new(ServoFloat::new(ServoFloatForm::default()), 10_000_000);
        let mut no_wrist = percepts(0.03);
        no_wrist.wrist = None;
        let mut nan_wrist = percepts(0.03);
        nan_wrist.wrist = fresh(Wrench {
            force_n: nalgebra::Vector3::new(f64::NAN, 0.0, 0.0),
            ..Wrench::default()
        });
        let nan_opening = percepts(f64::NAN);
        for p in [Percepts::default(), no_wrist, nan_wrist, nan_opening] {
            let step = h.tick(&p);
            assert_eq!(step.status, Status::Running);
            assert_eq!(step.effort.mode(), None);
            assert!(step.effort.solve().iter().all(|&x| x == 0.0));
        }
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: ServoFloatForm = read("ServoFloat(axes: [vy, wx], speed: 0.002)").unwrap();
        let expected = ServoFloatForm {
            axes: vec![Axis::Vy, Axis::Wx],
            speed: 0.002,
            ..ServoFloatForm::default()
        };
        assert_eq!(form, expected);
        let script = [percepts(0.03), percepts(0.03), percepts(0.029)];
        assert_builds(&form, ServoFloat::new(expected), &script);
    }

    #[test]
    fn the_axes_are_checked_where_they_are_written() {
        let text = "ServoFloat(axes: [vy, grip])";
        let (message, at) = read_error::<ServoFloatForm>(text);
        assert_eq!(
            message,
            "`axes` cannot float `grip`: the gripper closes under velocity control"
        );
        // A list is checked once read: ron places the error at its closing bracket.
        assert_eq!(at, text.find(']').unwrap() + 1);
        let (message, _) = read_error::<ServoFloatForm>("ServoFloat(axes: [])");
        assert!(
            message.starts_with("`axes` must name at least one axis"),
            "{message}"
        );
        let (message, _) = read_error::<ServoFloatForm>("ServoFloat(stall_fraction: 1.5)");
        assert_eq!(message, "`stall_fraction` must be in (0, 1], got 1.5");
    }
}
