//! `Reorient`: the feed-forward reorient primitive (§4.2.2).

use deft_framework::form::check::{non_negative, positive};
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The reorient primitive (§4.2.2, feed-forward): with one finger touching, measure
    /// the object's angle φ = α/ρ from the contact centroid once, open the jaws by
    /// `backoff` so the contact breaks, then turn the tool about the fingertips' axis
    /// through that angle, open loop, at `rate`, so that the fingers meet the object
    /// square (φ = 0). Done when the turn is complete. On the wx axis (wz on a planar
    /// plant, whose fingertip axes are its plane's normal).
    ReorientForm as "Reorient" {
        /// Turning rate, rad/s.
        #[check(positive)]
        rate: f64 = 0.1,
        /// Least total force on an array for its centroid to measure φ, N.
        #[check(positive)]
        threshold: f64 = 0.05,
        /// Jaw opening added before the turn, m: each finger moves half of it away from
        /// the object, so the turn starts clear of it. 0 turns in contact.
        #[check(non_negative)]
        backoff: f64 = 0.002,
        /// Jaw opening speed while backing off, m/s.
        #[check(positive)]
        backoff_speed: f64 = 0.004,
    }
}

/// Feed-forward reorientation: the first tactile frame that locates a contact (on either
/// finger; the mean if both touch) gives φ, latched for the rest of the turn. Unless φ
/// is 0 (nothing to turn: done at once), the jaws then open at `backoff_speed` until
/// the opening has grown by `backoff` from where it was when φ was measured, and the
/// tool turns about its x axis through +φ (the sign is derived in [`crate::reorient`]):
/// each tick commands `wx = sign(φ)·rate`, cut on the last tick so that the commanded
/// rotation integrates to φ exactly, and the primitive is done when it has (latched
/// until it is started again; then `wx = 0`).
///
/// Open loop on purpose, as the thesis's reorient primitive: the arm's backlash and
/// friction and the centroid's error stay in the result (Fig 4.4's feed-forward bars);
/// the closed-loop alternatives are [`super::SensorSpace`] and
/// [`super::RollAboutContact`].
///
/// Why the jaws back off first. The thesis turns about the point midway between the
/// fingertips, and for a flat face touching finger i at angle φ an ideal turn β between
/// 0 and φ moves the fingertip's centre away from the face, by (opening/2 + ρ)·(cos(φ −
/// β) − cos φ): "the sensor temporarily breaks contact" (§4.2.2). But that clearance
/// starts at second order in β, and a real arm does not turn about the tool origin at
/// the start of a turn: its joints break away from their friction and take up their
/// backlash one after another, so for a moment the fingertips swing about some other
/// point. On the Zebra-Zero rod grasp (seed 1) turning in contact pressed the touching
/// finger from 0.17 N to 1.03 N within 40 ms of the turn's start, and the skin then
/// stuck and dragged the rod: the largest disturbance of the whole grasp. Opening the
/// jaws by a clearance larger than that swing (default 2 mm: 1 mm each side, against
/// tenths of a millimetre of swing) makes the break in contact the primitive relies on
/// certain, at the cost of the jaw's travel and backlash, which MakeTwoFingerContact
/// takes up after the turn. `backoff: 0` restores the turn in contact.
///
/// Until a contact is located the primitive holds still (`wx = 0`, running); while
/// backing off without a jaw opening reading it holds still too.
#[derive(Clone, Debug)]
pub struct Reorient {
    form: ReorientForm,
    /// The command axis it turns about: the fingertips' axis (see
    /// [`super::fingertip_axis`]).
    axis: Axis,
    /// The latched angle to turn through, rad, once measured.
    goal_rad: Option<f64>,
    /// The jaw opening when φ was measured, m (once read while backing off).
    opening_at_goal_m: Option<f64>,
    /// Whether the jaws have opened by `backoff` (true at once for `backoff: 0`).
    backed_off: bool,
    /// Rotation commanded so far, rad.
    turned_rad: f64,
}

impl Reorient {
    /// The node that runs `form`, turning about tool x (the fingertips' axis in the
    /// tool frame of the Zebra-Zero and the integrator).
    pub fn new(form: ReorientForm) -> Self {
        Self::about(form, Axis::Wx)
    }

    /// The node that runs `form`, turning about `axis` (a rotation axis).
    pub fn about(form: ReorientForm, axis: Axis) -> Self {
        Reorient {
            backed_off: form.backoff == 0.0,
            form,
            axis,
            goal_rad: None,
            opening_at_goal_m: None,
            turned_rad: 0.0,
        }
    }

    /// The latched angle the tool turns through, rad (`None` before a contact).
    pub fn goal_rad(&self) -> Option<f64> {
        self.goal_rad
    }

    /// Whether it backs the jaws off before turning (so it commands the grip too).
    fn backs_off(&self) -> bool {
        self.form.backoff > 0.0
    }

    /// Holds the turn (and the jaws, when it backs off) still.
    fn hold_still(&self, effort: &mut Effort) {
        effort.push_axis(self.axis, 0.0);
        if self.backs_off() {
            effort.push_axis(Axis::Grip, 0.0);
        }
    }
}

impl<V: Vocabulary> NodeForm<V> for ReorientForm {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let axis = super::fingertip_axis(b.plant());
        Some(Box::new(Reorient::about(self.clone(), axis)))
    }
}

impl Node for Reorient {
    fn name(&self) -> &'static str {
        "Reorient"
    }

    fn needs(&self) -> Needs {
        if self.backs_off() {
            Needs::new(
                AxisSet::of(&[self.axis, Axis::Grip]),
                &[SensorKind::TactileArray, SensorKind::ToolPose],
            )
        } else {
            Needs::new(AxisSet::EMPTY.with(self.axis), &[SensorKind::TactileArray])
        }
    }

    fn start(&mut self, _: &TickContext) {
        self.goal_rad = None;
        self.opening_at_goal_m = None;
        self.backed_off = self.form.backoff == 0.0;
        self.turned_rad = 0.0;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if self.goal_rad.is_none() {
            self.goal_rad = super::object_angle_rad(ctx.percepts, self.form.threshold);
        }
        let Some(goal) = self.goal_rad else {
            self.hold_still(effort);
            return Status::Running;
        };
        if !self.backed_off && goal != 0.0 {
            let opening_m = ctx
                .percepts
                .tool
                .map(|t| t.value.opening_m)
                .filter(|o| o.is_finite());
            let Some(opening_m) = opening_m else {
                self.hold_still(effort);
                return Status::Running;
            };
            let from_m = *self.opening_at_goal_m.get_or_insert(opening_m);
            if opening_m < from_m + self.form.backoff {
                effort.push_axis(self.axis, 0.0);
                effort.push_axis(Axis::Grip, self.form.backoff_speed);
                return Status::Running;
            }
            self.backed_off = true;
        }
        if self.backs_off() {
            effort.push_axis(Axis::Grip, 0.0);
        }
        let remaining = goal - self.turned_rad;
        let dt = ctx.period_s();
        // `dt` comes from a whole number of nanoseconds: never NaN, zero only for a
        // zero period, which cannot integrate.
        if remaining == 0.0 || dt <= 0.0 {
            effort.push_axis(self.axis, 0.0);
            return Status::done_if(remaining == 0.0);
        }
        // The last tick's rate is cut so that the commanded turn lands on the goal.
        let step = remaining.signum() * (self.form.rate * dt).min(remaining.abs());
        // Done once the step completes it, exactly: this tick's command is that step.
        self.turned_rad = if step == remaining {
            goal
        } else {
            self.turned_rad + step
        };
        effort.push_axis(self.axis, step / dt);
        Status::Running
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::*;
    use super::*;
    use crate::form_testing::{assert_builds, col, read, read_error};
    use deft_framework::{Harness, Percepts};

    /// A node that turns in contact (`backoff: 0`), as the turn's own tests want.
    fn node(rate: f64) -> Reorient {
        Reorient::new(ReorientForm {
            rate,
            threshold: 0.05,
            backoff: 0.0,
            backoff_speed: 0.004,
        })
    }

    /// Runs until done (at most `max` ticks of 10 ms) on `p`; the commanded wx per tick.
    fn run(h: &mut Harness<Reorient>, p: &Percepts, max: usize) -> (Vec<f64>, Status) {
        let mut wx = Vec::new();
        for _ in 0..max {
            let step = h.tick(p);
            wx.push(step.effort.solve()[Axis::Wx.index()]);
            if step.status == Status::Done {
                return (wx, Status::Done);
            }
        }
        (wx, Status::Running)
    }

    #[test]
    fn turns_through_the_measured_angle_and_finishes() {
        // Finger 1 touches 3 mm along +θ: φ = 3 mm / 25.4 mm = 0.118 rad, so the tool
        // turns +0.118 rad about x (the object sits at +φ about tool x).
        let phi = 0.003 / RHO_M;
        let mut h = Harness::new(node(0.1), 10_000_000);
        let p = with_frames([None, Some(row_frame(5, 0.3))]);
        let (wx, status) = run(&mut h, &p, 1000);
        assert_eq!(status, Status::Done);
        assert!(
            wx.iter().all(|&w| (0.0..=0.1 + 1e-12).contains(&w)),
            "{wx:?}"
        );
        approx::assert_abs_diff_eq!(wx[0], 0.1, epsilon = 1e-12);
        let turned: f64 = wx.iter().map(|w| w * 0.01).sum();
        approx::assert_abs_diff_eq!(turned, phi, epsilon = 1e-12);
        // 0.118 rad at 0.1 rad/s: 1.18 s, i.e. 119 ticks of 10 ms turning (the last one
        // cut), then done on the next: the last step's command goes out before it is.
        assert_eq!(wx.len(), 120);
        assert!(wx[118] > 0.0 && wx[118] < 0.1 && wx[119] == 0.0);
        // Latched: done, still, whatever the array shows now.
        let after = h.tick(&with_frames([Some(row_frame(1, 0.3)), None]));
        assert_eq!(after.status, Status::Done);
        assert_eq!(after.effort.solve()[Axis::Wx.index()], 0.0);
    }

    #[test]
    fn a_contact_at_negative_arc_turns_the_other_way() {
        let mut h = Harness::new(node(0.2), 10_000_000);
        // Row 1 is 2.5 pitches = 5 mm towards −θ.
        let p = with_frames([Some(row_frame(1, 0.4)), None]);
        let (wx, status) = run(&mut h, &p, 1000);
        assert_eq!(status, Status::Done);
        let turned: f64 = wx.iter().map(|w| w * 0.01).sum();
        approx::assert_abs_diff_eq!(turned, -0.005 / RHO_M, epsilon = 1e-12);
        assert!(wx.iter().all(|&w| w <= 0.0));
    }

    #[test]
    fn latches_the_angle_it_first_measured() {
        let mut h = Harness::new(node(0.1), 10_000_000);
        h.tick(&with_frames([Some(row_frame(5, 0.3)), None]));
        // The contact breaks as the tool turns, or moves: the goal stays.
        let (wx, status) = run(&mut h, &with_frames([Some(row_frame(2, 0.3)), None]), 1000);
        assert_eq!(status, Status::Done);
        let turned = 0.001 + wx.iter().map(|w| w * 0.01).sum::<f64>();
        approx::assert_abs_diff_eq!(turned, 0.003 / RHO_M, epsilon = 1e-12);
        assert_eq!(h.node().goal_rad(), Some(0.003 / RHO_M));
    }

    #[test]
    fn holds_still_until_a_contact_is_located_and_never_sends_nan() {
        let mut h = Harness::new(node(0.1), 10_000_000);
        let mut light = with_frames([Some(row_frame(5, 0.01)), None]);
        let mut nan = row_frame(5, 0.3);
        nan.pressure_pa[0][0] = f64::NAN;
        let nan = with_frames([Some(nan), None]);
        for p in [Percepts::default(), light, nan] {
            let step = h.tick(&p);
            assert_eq!(step.status, Status::Running);
            assert_eq!(step.effort.solve()[Axis::Wx.index()], 0.0);
        }
        // A square object (the contact centred): nothing to turn, done at once.
        light.fingers[0].tactile =
            with_frames([Some(contact_frame(0.0, 0.3)), None]).fingers[0].tactile;
        let step = h.tick(&light);
        assert_eq!(h.node().goal_rad(), Some(0.0));
        assert_eq!(step.status, Status::Done);
        assert_eq!(step.effort.solve()[Axis::Wx.index()], 0.0);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_node() {
        let form: ReorientForm = read("Reorient()").unwrap();
        assert_eq!(form, ReorientForm::default());
        assert_eq!(
            (form.rate, form.threshold, form.backoff, form.backoff_speed),
            (0.1, 0.05, 0.002, 0.004)
        );
        let script = [
            with_opening(with_frames([Some(row_frame(5, 0.3)), None]), 0.03),
            with_opening(with_frames([None, None]), 0.033),
            with_opening(with_frames([None, None]), 0.033),
        ];
        assert_builds(&form, Reorient::new(form.clone()), &script);
        let in_contact: ReorientForm = read("Reorient(backoff: 0.0)").unwrap();
        assert_builds(&in_contact, node(0.1), &script);
    }

    #[test]
    fn backs_the_jaws_off_before_it_turns() {
        let mut h = Harness::new(Reorient::new(ReorientForm::default()), 10_000_000);
        let touching = with_frames([None, Some(row_frame(5, 0.3))]);
        let at = |opening_m: f64| with_opening(touching, opening_m);
        // φ is measured at 30 mm; the jaws open at 4 mm/s and the turn waits.
        for opening_m in [0.030, 0.031, 0.0319] {
            let s = h.tick(&at(opening_m)).effort.solve();
            assert_eq!((s[Axis::Grip.index()], s[Axis::Wx.index()]), (0.004, 0.0));
        }
        // Without an opening reading it holds everything still.
        let s = h.tick(&touching).effort.solve();
        assert_eq!((s[Axis::Grip.index()], s[Axis::Wx.index()]), (0.0, 0.0));
        // 2 mm open: the jaws stop and the turn starts, whatever the opening does next.
        for opening_m in [0.032, 0.0315] {
            let s = h.tick(&at(opening_m)).effort.solve();
            assert_eq!((s[Axis::Grip.index()], s[Axis::Wx.index()]), (0.0, 0.1));
        }
        assert_eq!(h.node().goal_rad(), Some(0.003 / RHO_M));
    }

    #[test]
    fn a_square_object_needs_no_back_off() {
        let mut h = Harness::new(Reorient::new(ReorientForm::default()), 10_000_000);
        let p = with_opening(with_frames([Some(contact_frame(0.0, 0.3)), None]), 0.03);
        let step = h.tick(&p);
        assert_eq!(step.status, Status::Done);
        assert_eq!(step.effort.solve()[Axis::Grip.index()], 0.0);
    }

    #[test]
    fn it_needs_the_jaw_and_its_opening_only_to_back_off() {
        let backs_off = Reorient::new(ReorientForm::default()).needs();
        assert!(backs_off.axes.contains(Axis::Grip));
        assert!(backs_off.sensors.contains(SensorKind::ToolPose));
        let in_contact = node(0.1).needs();
        assert!(!in_contact.axes.contains(Axis::Grip));
        assert!(!in_contact.sensors.contains(SensorKind::ToolPose));
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "Reorient(rate: -0.1)";
        let (message, at) = read_error::<ReorientForm>(text);
        assert_eq!(message, "`rate` must be greater than 0, got -0.1");
        assert_eq!(at, col(text, "rate"));
    }
}
