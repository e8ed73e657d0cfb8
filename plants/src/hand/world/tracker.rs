//! The optical tracker (§5.3.1): two LEDs on the object measured with seeded noise at a
//! fixed rate, giving the object's position and angle.

use nalgebra::{Isometry2, Point2, Vector2};

use super::config::TrackerConfig;
use crate::noise::NoiseSource;

/// The tracker's noise stream ("WRLD" "TRK").
const TRACKER_STREAM: u64 = 0x5752_4C44_5452_4B00;

/// The tracker.
#[derive(Clone, Debug)]
pub struct Tracker {
    config: TrackerConfig,
    period_ns: u64,
    noise: NoiseSource,
    next_sample_ns: u64,
    latest: Option<Isometry2<f64>>,
}

impl Tracker {
    /// The tracker of a checked config.
    pub fn new(config: &TrackerConfig) -> Tracker {
        Tracker {
            config: *config,
            period_ns: ((config.period_s * 1e9).round() as u64).max(1),
            noise: NoiseSource::new(0, TRACKER_STREAM),
            next_sample_ns: 0,
            latest: None,
        }
    }

    /// No sample yet, noise reseeded.
    pub fn reset(&mut self, seed: u64) {
        self.noise.reseed(seed);
        self.next_sample_ns = 0;
        self.latest = None;
    }

    /// The latest sample.
    pub fn latest(&self) -> Option<Isometry2<f64>> {
        self.latest
    }

    /// Samples the object at `object_in_base` if a sample is due at `time_ns`.
    pub fn step(&mut self, time_ns: u64, object_in_base: &Isometry2<f64>) {
        if time_ns < self.next_sample_ns {
            return;
        }
        self.next_sample_ns = (time_ns / self.period_ns + 1).saturating_mul(self.period_ns);
        let half = 0.5 * self.config.led_spacing_m;
        let sigma = self.config.noise_peak_to_peak_m / 6.0;
        let mut led = |x: f64| {
            let p = object_in_base * Point2::new(x, 0.0);
            p.coords + Vector2::new(self.noise.gaussian(sigma), self.noise.gaussian(sigma))
        };
        let lower = led(-half);
        let upper = led(half);
        let axis = upper - lower;
        self.latest = Some(Isometry2::new(0.5 * (lower + upper), axis.y.atan2(axis.x)));
    }
}
