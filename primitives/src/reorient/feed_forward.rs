//! `Reorient`: the feed-forward reorient primitive (§4.2.2).

use deft_framework::form::check::positive;
use deft_framework::form::{Builder, NodeForm, Vocabulary};
use deft_framework::{Axis, AxisSet, Effort, Needs, Node, SensorKind, Status, TickContext};

deft_framework::form! {
    /// The reorient primitive (§4.2.2, feed-forward): with one finger touching, measure
    /// the object's angle φ = α/ρ from the contact centroid once, then turn the tool
    /// about the fingertips' axis through that angle, open loop, at `rate`, so that the
    /// fingers meet the object square (φ = 0). Done when the turn is complete. On the
    /// wx axis (wz on a planar plant, whose fingertip axes are its plane's normal).
    ReorientForm as "Reorient" {
        /// Turning rate, rad/s.
        #[check(positive)]
        rate: f64 = 0.1,
        /// Least total force on an array for its centroid to measure φ, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

/// Feed-forward reorientation: the first tactile frame that locates a contact (on either
/// finger; the mean if both touch) gives φ, latched for the rest of the turn. The tool
/// then turns about its x axis through +φ (the sign is derived in [`crate::reorient`]):
/// each tick commands `wx = sign(φ)·rate`, cut on the last tick so that the commanded
/// rotation integrates to φ exactly, and the primitive is done when it has (latched
/// until it is started again; then `wx = 0`).
///
/// Open loop on purpose, as the thesis's reorient primitive: the arm's backlash and
/// friction and the centroid's error stay in the result (Fig 4.4's feed-forward bars);
/// the closed-loop alternatives are [`super::SensorSpace`] and
/// [`super::RollAboutContact`].
///
/// The grip is not backed off first. The tool turns about the point midway between the
/// fingertips, and for a flat face touching finger i at angle φ every turn β between 0
/// and φ moves the fingertip's centre away from the face, by (opening/2 + ρ)·(cos(φ − β)
/// − cos φ): the contact breaks by itself ("the sensor temporarily breaks contact",
/// §4.2.2), and the other, open finger also moves away from its face. Backing off would
/// only add a jaw motion, with its backlash, to a turn that needs none.
///
/// Until a contact is located the primitive holds still (`wx = 0`, running).
#[derive(Clone, Debug)]
pub struct Reorient {
    form: ReorientForm,
    /// The command axis it turns about: the fingertips' axis (see
    /// [`super::fingertip_axis`]).
    axis: Axis,
    /// The latched angle to turn through, rad, once measured.
    goal_rad: Option<f64>,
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
            form,
            axis,
            goal_rad: None,
            turned_rad: 0.0,
        }
    }

    /// The latched angle the tool turns through, rad (`None` before a contact).
    pub fn goal_rad(&self) -> Option<f64> {
        self.goal_rad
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
        Needs::new(AxisSet::EMPTY.with(self.axis), &[SensorKind::TactileArray])
    }

    fn start(&mut self, _: &TickContext) {
        self.goal_rad = None;
        self.turned_rad = 0.0;
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if self.goal_rad.is_none() {
            self.goal_rad = super::object_angle_rad(ctx.percepts, self.form.threshold);
        }
        let Some(goal) = self.goal_rad else {
            effort.push_axis(self.axis, 0.0);
            return Status::Running;
        };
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

    fn node(rate: f64) -> Reorient {
        Reorient::new(ReorientForm {
            rate,
            threshold: 0.05,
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
        assert_eq!((form.rate, form.threshold), (0.1, 0.05));
        let script = [
            with_frames([Some(row_frame(5, 0.3)), None]),
            with_frames([None, None]),
        ];
        assert_builds(&form, node(0.1), &script);
    }

    #[test]
    fn a_range_error_names_the_field_at_its_value() {
        let text = "Reorient(rate: -0.1)";
        let (message, at) = read_error::<ReorientForm>(text);
        assert_eq!(message, "`rate` must be greater than 0, got -0.1");
        assert_eq!(at, col(text, "rate"));
    }
}
