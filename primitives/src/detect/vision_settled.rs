//! `VisionSettled`: the visual servo has come to rest (the vision → touch hand-over of
//! §4.3.3).

use deft_framework::form::check::{nanos_at, positive, positive_if_set};
use deft_framework::form::{Builder, EventForm, FormError, Vocabulary};
use deft_framework::{
    AxisSet, Detector, EventKind, Feature, Nanos, Needs, SensorKind, Status, TickContext,
    nanos_to_seconds,
};
use nalgebra::Vector3;

/// The kind of event [`VisionSettled`] raises.
pub const VISION_SETTLED: EventKind = EventKind::new("VisionSettled");

/// Most frames one window keeps: frames closer than `window / (MAX_WINDOW_FRAMES − 1)`
/// to the last kept one are skipped, so a fast tracker (or a node test sampling every
/// tick) still fills the window with evenly spread frames, in a fixed buffer.
pub const MAX_WINDOW_FRAMES: usize = 64;

deft_framework::form! {
    /// Fires while the visual velocity of the Setpoint relative to the GraspPoint (the
    /// rate of their triangulated difference, a least-squares slope over the last
    /// `window` of frames) is below `speed` on every base axis: the thesis's hand-over
    /// "once the visual feedback velocities to the robot endpoint dropped below
    /// 0.5 mm/sec in all axes" (§4.3.3). Only once a full window of fresh frames that
    /// see both features exists, and while the newest is no older than `max_age`.
    VisionSettledForm as "VisionSettled" {
        /// Speed under which every axis counts as settled, m/s.
        #[check(positive)]
        speed: f64 = 0.0005,
        /// Frames the velocity is fitted over, s. Longer is quieter (the slope's noise
        /// falls as window^-1.5) and later (it measures the velocity about half a
        /// window ago).
        #[check(positive)]
        window: f64 = 1.0,
        /// With a gain: also require the feedback velocity of a proportional servo of
        /// that gain, gain × the fitted error to the GraspPoint + `offset`, below `speed`
        /// on every axis, so that a servo stuck away from its goal does not count as
        /// settled. `None`: the rate alone.
        #[check(positive_if_set)]
        gain: Option<f64> = None,
        /// The servo's goal offset from the GraspPoint, base frame, m (with `gain`).
        offset: (f64, f64, f64) = (0.0, 0.0, 0.0),
        /// Oldest the newest frame may be, s.
        #[check(positive)]
        max_age: f64 = 0.15,
    }
}

impl<V: Vocabulary> EventForm<V> for VisionSettledForm {
    const KIND: EventKind = VISION_SETTLED;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        super::form::boxed(VisionSettled::new(self.clone()), b)
    }
}

/// The detector of [`VisionSettledForm`].
///
/// Each fresh frame that sees both features in both cameras adds a sample of the
/// triangulated difference `e = Setpoint − GraspPoint` (base frame); a frame that
/// misses either, or a gap longer than `max_age`, starts the run of samples again. The
/// velocity is the least-squares slope of each axis of `e` over the samples of the last
/// `window`; for a proportional servo `ė = −gain·e`, so the slope is the feedback
/// velocity itself, measured from what the cameras see rather than what was commanded.
///
/// Why a fitted slope over a window: the triangulated positions carry the tracker's
/// noise (0.1–0.3 px at 1 m is 0.1–0.3 mm across the image and, through the stereo
/// disparity, several times that in depth: about 0.6 mm for the difference of two
/// points at 0.1 px with a 0.3 m baseline), and differencing two frames 33 ms apart
/// turns 0.2 mm into 6 mm/s, far above 0.5 mm/s. The least-squares slope over `N`
/// frames spread over `W` has a standard deviation of `σ·√(12/(N W²))`: at 30 Hz that is
/// `1.8 σ` per second for `W = 0.5` s but `0.63 σ` for `W = 1` s. Measured on the test
/// rig (30 Hz, 0.3 m baseline at 1 m, an exponential approach at 0.8/s whose true rate
/// falls below 0.5 mm/s at 5.48 s, 20 seeds each): with `W = 0.5` s the first firing
/// came as early as 4.2–4.6 s (true rate up to 0.7–0.9 mm/s) at 0.1–0.3 px; with
/// `W = 1` s no earlier than 5.0–5.2 s (at most 0.75 mm/s), 5.65–5.7 s on average; with
/// 1.5 s no earlier than 5.44 s but 6.0 s on average. The default `W = 1` s is the
/// shortest window whose noise keeps the rule within 1.5× its speed; the cost is
/// latency, about `W/2` (the slope of a decaying error is its rate half a window ago),
/// half a second against the several seconds an approach takes.
#[derive(Clone, Debug)]
pub struct VisionSettled {
    form: VisionSettledForm,
    window_ns: Nanos,
    spacing_ns: Nanos,
    max_age_ns: Nanos,
    /// Sample times, ns, and errors, m, oldest first, `len` of them.
    times_ns: [Nanos; MAX_WINDOW_FRAMES],
    errors_m: [Vector3<f64>; MAX_WINDOW_FRAMES],
    len: usize,
    /// Sample time of the first frame of the current unbroken run.
    run_start_ns: Option<Nanos>,
    /// Sample time of the newest frame looked at.
    last_seen_ns: Option<Nanos>,
}

impl VisionSettled {
    /// The detector of `form`.
    pub fn new(form: VisionSettledForm) -> Result<Self, FormError> {
        let window_ns = nanos_at("window", form.window)?;
        let max_age_ns = nanos_at("max_age", form.max_age)?;
        Ok(VisionSettled {
            window_ns,
            spacing_ns: window_ns / (MAX_WINDOW_FRAMES as Nanos - 1),
            max_age_ns,
            times_ns: [0; MAX_WINDOW_FRAMES],
            errors_m: [Vector3::zeros(); MAX_WINDOW_FRAMES],
            len: 0,
            run_start_ns: None,
            last_seen_ns: None,
            form,
        })
    }

    fn restart(&mut self) {
        self.len = 0;
        self.run_start_ns = None;
    }

    /// Adds a sample, dropping those older than the window (and the oldest if full).
    fn push(&mut self, t_ns: Nanos, e: Vector3<f64>) {
        let newest_kept = self.len.checked_sub(1).map(|i| self.times_ns[i]);
        if newest_kept.is_some_and(|t| t_ns < t + self.spacing_ns) {
            return;
        }
        let keep_from = t_ns.saturating_sub(self.window_ns);
        let drop = (self.times_ns[..self.len].iter())
            .take_while(|&&t| t < keep_from)
            .count()
            .max(usize::from(self.len == MAX_WINDOW_FRAMES));
        self.times_ns.copy_within(drop..self.len, 0);
        self.errors_m.copy_within(drop..self.len, 0);
        self.len -= drop;
        self.times_ns[self.len] = t_ns;
        self.errors_m[self.len] = e;
        self.len += 1;
    }

    /// The least-squares slope (m/s) and the fitted value at the newest sample (m) of
    /// each axis.
    fn fit(&self) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let n = self.len;
        if n < 3 {
            return None;
        }
        let t0 = self.times_ns[n - 1];
        let t = |i: usize| -nanos_to_seconds(t0 - self.times_ns[i]);
        let t_mean = (0..n).map(t).sum::<f64>() / n as f64;
        let e_mean = self.errors_m[..n].iter().sum::<Vector3<f64>>() / n as f64;
        let (mut sxx, mut sxe) = (0.0, Vector3::zeros());
        for i in 0..n {
            let dt = t(i) - t_mean;
            sxx += dt * dt;
            sxe += (self.errors_m[i] - e_mean) * dt;
        }
        (sxx > 0.0).then(|| {
            let slope = sxe / sxx;
            (slope, e_mean + slope * (0.0 - t_mean))
        })
    }
}

impl Detector for VisionSettled {
    fn kind(&self) -> EventKind {
        VISION_SETTLED
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[SensorKind::StereoCamera])
    }

    fn reset(&mut self, _: &TickContext) {
        self.restart();
        self.last_seen_ns = None;
    }

    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        let Some(vision) = ctx.percepts.vision else {
            self.restart();
            return false;
        };
        let new = self.last_seen_ns.is_none_or(|t| vision.sampled_ns > t);
        if new {
            let gap = self.last_seen_ns.map(|t| vision.sampled_ns - t);
            self.last_seen_ns = Some(vision.sampled_ns);
            if gap.is_some_and(|g| g > self.max_age_ns) {
                self.restart();
            }
            let frame = &vision.value;
            let e = frame.finite().then(|| {
                Some(
                    frame.triangulate(Feature::Setpoint)?
                        - frame.triangulate(Feature::GraspPoint)?,
                )
            });
            match e.flatten() {
                Some(e) => {
                    self.run_start_ns.get_or_insert(vision.sampled_ns);
                    self.push(vision.sampled_ns, e);
                }
                None => self.restart(),
            }
        }
        if ctx.now_ns.saturating_sub(vision.sampled_ns) > self.max_age_ns {
            return false;
        }
        let full = self
            .run_start_ns
            .is_some_and(|start| vision.sampled_ns >= start + self.window_ns);
        let Some((slope, fitted)) = self.fit().filter(|_| full) else {
            return false;
        };
        let speed = self.form.speed;
        let still = slope.iter().all(|v| v.abs() < speed);
        let at_goal = self.form.gain.is_none_or(|gain| {
            let (x, y, z) = self.form.offset;
            (fitted - Vector3::new(x, y, z))
                .iter()
                .all(|e| (gain * e).abs() < speed)
        });
        still && at_goal
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{build_detector, read};
    use crate::vision::testing::Scene;
    use deft_framework::run_detector;
    use nalgebra::Point3;

    const PERIOD_NS: Nanos = 10_000_000;

    fn detector(text: &str) -> Box<dyn Detector> {
        build_detector(&read::<VisionSettledForm>(text).unwrap())
    }

    /// Seconds of the first firing of `d` on a tool that approaches the GraspPoint (at
    /// the origin) as `e(t) = e0·exp(−rate·t)`, tracked at 30 Hz with `noise_px`.
    fn first_fire(
        d: &mut dyn Detector,
        rate: f64,
        noise_px: f64,
        seed: u64,
        seconds: f64,
    ) -> Option<f64> {
        let mut scene = Scene::new(Vector3::zeros(), 0.0);
        scene.noise_px = noise_px;
        scene.seed(seed);
        scene.place(Feature::GraspPoint, Point3::origin());
        let e0 = Vector3::new(0.05, -0.03, 0.02);
        let ticks = (seconds / 0.01) as usize;
        let fired = run_detector(d, PERIOD_NS, ticks, |now, p| {
            let t = nanos_to_seconds(now);
            scene.tool.translation.vector = e0 * (-rate * t).exp();
            *p = scene.percepts(now);
            Status::Running
        });
        fired.iter().position(|&f| f).map(|i| i as f64 * 0.01)
    }

    /// When the true feedback velocity `rate·e(t)` falls below 0.5 mm/s on every axis.
    fn settles_at(rate: f64) -> f64 {
        (rate * 0.05 / 0.0005f64).ln() / rate
    }

    #[test]
    fn fires_on_a_decaying_error_once_its_rate_is_below_the_speed() {
        let settled = settles_at(0.8);
        let mut d = detector("VisionSettled()");
        let first = first_fire(d.as_mut(), 0.8, 0.0, 1, 10.0).unwrap();
        // Not before the true rate is below 0.5 mm/s; late by about half the window.
        assert!(
            (settled..settled + 1.0 / 2.0 + 0.15).contains(&first),
            "{first} s, settled at {settled} s"
        );
    }

    #[test]
    fn noise_neither_fires_it_much_early_nor_keeps_it_from_firing() {
        let settled = settles_at(0.8);
        for seed in 1..=10 {
            let mut d = detector("VisionSettled()");
            let first = first_fire(d.as_mut(), 0.8, 0.2, seed, 12.0).unwrap();
            // At its first firing the true rate is below 0.8 mm/s (0.6 s early at most)
            // and it fires within a window of the true crossing.
            assert!(
                (settled - 0.6..settled + 1.0).contains(&first),
                "seed {seed}: {first} s, settled at {settled} s"
            );
        }
    }

    /// The first firing on a still scene, the Setpoint `off` from the GraspPoint.
    fn still(text: &str, off: Vector3<f64>, noise_px: f64, seed: u64) -> Option<f64> {
        let mut scene = Scene::new(off, 0.0);
        scene.noise_px = noise_px;
        scene.seed(seed);
        scene.place(Feature::GraspPoint, Point3::origin());
        let mut d = detector(text);
        let fired = run_detector(d.as_mut(), PERIOD_NS, 300, |now, p| {
            *p = scene.percepts(now);
            Status::Running
        });
        fired.iter().position(|&f| f).map(|i| i as f64 * 0.01)
    }

    #[test]
    fn a_noisy_still_error_fires_only_once_a_full_window_is_seen() {
        for seed in 1..=10 {
            let first = still("VisionSettled()", Vector3::zeros(), 0.2, seed).unwrap();
            assert!((1.0..1.6).contains(&first), "seed {seed}: {first} s");
        }
    }

    #[test]
    fn with_a_gain_a_servo_stuck_away_from_its_goal_is_not_settled() {
        let off = Vector3::new(0.0, 0.05, 0.0);
        assert!(
            still("VisionSettled()", off, 0.0, 1).is_some(),
            "still, so the rate is 0"
        );
        assert_eq!(still("VisionSettled(gain: 0.8)", off, 0.0, 1), None);
        let at = "VisionSettled(gain: 0.8, offset: (0.0, 0.05, 0.0))";
        assert!(still(at, off, 0.0, 1).is_some(), "at its offset goal");
    }

    #[test]
    fn a_frame_missing_a_feature_or_silent_vision_starts_the_window_again() {
        let mut scene = Scene::new(Vector3::zeros(), 0.0);
        scene.place(Feature::GraspPoint, Point3::origin());
        let mut d = detector("VisionSettled()");
        let fired = run_detector(d.as_mut(), PERIOD_NS, 450, |now, p| {
            let t = nanos_to_seconds(now);
            if (0.6..0.65).contains(&t) {
                scene.hide(Feature::GraspPoint, 1);
            } else {
                scene.show(Feature::GraspPoint);
            }
            // Vision silent from 2.5 s to 3.0 s.
            if !(2.5..3.0).contains(&t) {
                *p = scene.percepts(now);
            } else if let Some(v) = p.vision.as_mut() {
                v.fresh = false;
            }
            Status::Running
        });
        let first = fired.iter().position(|&f| f).unwrap();
        assert!(
            (165..175).contains(&first),
            "a window after the hidden frame: {first}"
        );
        let quiet_from = fired.iter().skip(first).position(|&f| !f).unwrap() + first;
        assert!(
            (265..=266).contains(&quiet_from),
            "stale after 0.15 s: {quiet_from}"
        );
        let again = fired.iter().skip(quiet_from).position(|&f| f).unwrap() + quiet_from;
        assert!(
            (399..=402).contains(&again),
            "a window after vision is back: {again}"
        );
    }

    #[test]
    fn quiet_without_vision_and_checked_as_read() {
        let mut d = detector("VisionSettled(speed: 0.001, window: 0.3)");
        assert!(d.needs().sensors.contains(SensorKind::StereoCamera));
        assert_eq!(d.kind(), VISION_SETTLED);
        let fired = run_detector(d.as_mut(), PERIOD_NS, 100, |_, _| Status::Running);
        assert!(fired.iter().all(|&f| !f));
        let form: VisionSettledForm = read("VisionSettled()").unwrap();
        assert_eq!((form.speed, form.window, form.gain), (0.0005, 1.0, None));
        let (message, col) =
            crate::form_testing::read_error::<VisionSettledForm>("VisionSettled(window: 0.0)");
        assert_eq!(
            (message.as_str(), col),
            ("`window` must be greater than 0, got 0", 23)
        );
    }
}
