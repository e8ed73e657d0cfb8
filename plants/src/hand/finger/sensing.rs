//! One finger's joint sensors, as §2.3.2 describes them: a contactless magneto-resistive
//! potentiometer per joint read by an A/D converter, and a differentiating amplifier
//! that makes the joint velocity from the position signal.
//!
//! - **Angle**: the true angle plus Gaussian noise (whose fingertip equivalent at home is
//!   the thesis's 0.03 mm peak to peak, taken as ±3σ), quantised to the converter's step.
//! - **Velocity**: the amplifier is `s·ω_c/(s + ω_c)` on the analog angle: the true joint
//!   velocity through a first-order low-pass of corner `ω_c`, updated every physics step
//!   (exact discretisation for a velocity held over the step), sampled with its own
//!   Gaussian noise and quantised by its converter. The default corner, 150 Hz, is below
//!   the 250 Hz Nyquist rate of the 500 Hz servo, so the sampled velocity does not alias,
//!   and above the hand's closed-loop bandwidth; its lag is part of what limits the
//!   servo's damping gain.
//!
//! Sampling draws the same number of noise words every time (two per joint), from a
//! stream of its own per finger, so runs repeat bit for bit.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector2;
use serde::Serialize;

use super::linkage::Linkage;
use crate::noise::{NoiseSource, quantise};

/// Noise streams of the joint sensors: finger `i` uses `JOINT_SENSOR_STREAM + i`
/// (distinct from every other sensor's stream).
pub const JOINT_SENSOR_STREAM: u64 = 0x4841_4e44_4a4f_0000; // "HANDJO"

/// The joint sensors' parameters (both fingers alike).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SensingConfig {
    /// Peak-to-peak fingertip position noise at home, m (≥ 0), taken as 6σ and referred
    /// to each joint through its Jacobian column. Default 0.03e-3 (§5.4).
    pub tip_noise_peak_to_peak_m: f64,
    /// Step of the angle converter, rad (≥ 0; 0 = ideal). Default π/2/65536 (a 16-bit
    /// converter across the potentiometer's 90° electrical range): 1.9 µm at the tip.
    pub angle_resolution_rad: f64,
    /// Corner of the differentiating amplifier's low-pass, Hz (> 0). Default 150.
    pub velocity_corner_hz: f64,
    /// Standard deviation of the velocity noise as a fingertip speed at home, m/s (≥ 0).
    /// Default 1e-4 (0.1 mm/s).
    pub tip_velocity_noise_sigma_m_s: f64,
    /// Step of the velocity converter, rad/s (≥ 0; 0 = ideal). Default 20/65536 (16 bits
    /// across ±10 rad/s): 24 µm/s at the tip.
    pub velocity_resolution_rad_s: f64,
}

impl Default for SensingConfig {
    fn default() -> Self {
        SensingConfig {
            tip_noise_peak_to_peak_m: 0.03e-3,
            angle_resolution_rad: PI / 2.0 / 65536.0,
            velocity_corner_hz: 150.0,
            tip_velocity_noise_sigma_m_s: 1e-4,
            velocity_resolution_rad_s: 20.0 / 65536.0,
        }
    }
}

/// A sample of the joint sensors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointReading {
    /// Measured joint angles, rad.
    pub q_rad: Vector2<f64>,
    /// Measured joint velocities, rad/s.
    pub qd_rad_s: Vector2<f64>,
}

/// One finger's joint sensors.
#[derive(Clone, Debug)]
pub struct JointSensors {
    angle_sigma_rad: Vector2<f64>,
    velocity_sigma_rad_s: Vector2<f64>,
    angle_resolution_rad: f64,
    velocity_resolution_rad_s: f64,
    corner_rad_s: f64,
    /// The amplifier's output (the low-passed true velocity), rad/s.
    filtered_rad_s: Vector2<f64>,
    /// The step the filter gain was last computed for, s, and that gain (the physics step
    /// rarely changes, and `exp` is a good part of a step's cost).
    alpha_for_dt: (f64, f64),
    noise: NoiseSource,
}

impl JointSensors {
    /// The sensors of finger `finger` on `linkage`, home at `home_rad`.
    pub fn new(
        config: &SensingConfig,
        linkage: &Linkage,
        home_rad: Vector2<f64>,
        finger: usize,
    ) -> Self {
        let j = linkage.jacobian_in_finger(home_rad);
        // Tip motion per unit joint motion of each joint alone.
        let lever = Vector2::new(j.column(0).norm(), j.column(1).norm());
        let per_joint = |tip: f64| lever.map(|l| if l > 0.0 { tip / l } else { 0.0 });
        JointSensors {
            angle_sigma_rad: per_joint(config.tip_noise_peak_to_peak_m / 6.0),
            velocity_sigma_rad_s: per_joint(config.tip_velocity_noise_sigma_m_s),
            angle_resolution_rad: config.angle_resolution_rad,
            velocity_resolution_rad_s: config.velocity_resolution_rad_s,
            corner_rad_s: TAU * config.velocity_corner_hz,
            filtered_rad_s: Vector2::zeros(),
            alpha_for_dt: (0.0, 0.0),
            noise: NoiseSource::new(0, JOINT_SENSOR_STREAM + finger as u64),
        }
    }

    /// Restarts the noise with `seed` and the amplifier at rest.
    pub fn reset(&mut self, seed: u64) {
        self.noise.reseed(seed);
        self.filtered_rad_s = Vector2::zeros();
    }

    /// Advances the differentiating amplifier by `dt_s` with the joints at `qd_rad_s`.
    pub fn track(&mut self, qd_rad_s: Vector2<f64>, dt_s: f64) {
        if !(dt_s > 0.0 && qd_rad_s.iter().all(|v| v.is_finite())) {
            return;
        }
        if self.alpha_for_dt.0 != dt_s {
            self.alpha_for_dt = (dt_s, -f64::exp_m1(-self.corner_rad_s * dt_s));
        }
        let alpha = self.alpha_for_dt.1;
        self.filtered_rad_s += (qd_rad_s - self.filtered_rad_s) * alpha;
    }

    /// A sample with the joints at `q_rad` (truth).
    pub fn sample(&mut self, q_rad: Vector2<f64>) -> JointReading {
        let mut reading = JointReading::default();
        for i in 0..2 {
            let angle = q_rad[i] + self.noise.gaussian(self.angle_sigma_rad[i]);
            let rate = self.filtered_rad_s[i] + self.noise.gaussian(self.velocity_sigma_rad_s[i]);
            reading.q_rad[i] = quantise(angle, self.angle_resolution_rad);
            reading.qd_rad_s[i] = quantise(rate, self.velocity_resolution_rad_s);
        }
        reading
    }
}
