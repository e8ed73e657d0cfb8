//! The wrist force/torque sensor between the flange and the gripper.
//!
//! It reads the wrench "acting on the hand from the world", in the tool frame, about
//! the tool origin (the host transforms the sensor's own frame there, as the Zebra's
//! force modes do), N and N·m. What it sees:
//!
//! - **The gripper's mass in front of it** (§4.2.2: the wrist sensor "is affected by
//!   gear noise due to the gripper mass in front of the sensor"): its weight is tared at
//!   the start pose, so it reappears only as the tool turns; its inertial force `−m·a`
//!   (and that force's moment about the tool origin) shows whenever the arm accelerates.
//! - **Compliance between contact and sensor** (§4.3.3: "the compliance between the
//!   contact point and the force sensor also limit[s] this approach"): the fingertips'
//!   rubber, the jaws and the screw form a spring–damper stage carrying the gripper's
//!   mass, so the sensor reads the spring and damper force of a second-order stage of
//!   natural frequency `ω` and damping ratio `ζ`, `ẍ = ω²(u − x) − 2ζω ẋ`,
//!   reading `x + (2ζ/ω)·ẋ`: a filtered, lagged version of the fingertips' load `u`.
//!   Every component goes through the same stage.
//! - **Noise and quantisation** at its sample rate.

use nalgebra::{Isometry3, Vector3, Vector6};

use deft_framework::{Nanos, SampleRate, SampledChannel, Stamped, Wrench};

use crate::config_check::{InvalidField, non_negative, positive, rate};
use crate::noise::{NoiseSource, quantise};

/// Noise stream of the wrist sensor.
const WRIST_STREAM: u64 = 0x5752_4953;

/// Gravity, m/s².
const GRAVITY_M_S2: f64 = 9.81;

/// The wrist sensor's parameters. Estimates for a small six-axis strain-gauge sensor
/// of ±50 N range (12-bit: 25 mN steps) on a research arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WristConfig {
    /// When it samples and delivers. Default 100 Hz (the host's control rate), no
    /// latency.
    pub rate: SampleRate,
    /// Noise on each force component, N (1σ, ≥ 0). Default 0.08.
    pub force_noise_sigma_n: f64,
    /// Noise on each torque component, N·m (1σ, ≥ 0). Default 0.004.
    pub torque_noise_sigma_nm: f64,
    /// Quantisation of the force readings, N (0: none). Default 0.025.
    pub force_resolution_n: f64,
    /// Quantisation of the torque readings, N·m (0: none). Default 0.00125.
    pub torque_resolution_nm: f64,
    /// Mass of the gripper in front of the sensor, kg (≥ 0). Default 0.6: motor,
    /// screw, jaws and fingertips.
    pub hand_mass_kg: f64,
    /// The gripper's centre of mass in the tool frame, m. Default (0, 0, −0.06):
    /// 4 cm in front of the flange, 6 cm behind the tool origin.
    pub hand_com_in_tool_m: Vector3<f64>,
    /// Natural frequency of the stage between contact and sensor, Hz (> 0). Default 35:
    /// ≈ 3·10⁴ N/m of rubber, jaw and screw carrying 0.6 kg.
    pub stage_frequency_hz: f64,
    /// Damping ratio of that stage (≥ 0). Default 0.2 (rubber).
    pub stage_damping_ratio: f64,
}

impl Default for WristConfig {
    fn default() -> Self {
        WristConfig {
            rate: SampleRate {
                period_ns: 10_000_000,
                latency_ns: 0,
            },
            force_noise_sigma_n: 0.08,
            torque_noise_sigma_nm: 0.004,
            force_resolution_n: 0.025,
            torque_resolution_nm: 0.00125,
            hand_mass_kg: 0.6,
            hand_com_in_tool_m: Vector3::new(0.0, 0.0, -0.06),
            stage_frequency_hz: 35.0,
            stage_damping_ratio: 0.2,
        }
    }
}

impl WristConfig {
    /// Checks every field, naming the first offending one.
    pub fn check(&self) -> Result<(), InvalidField> {
        rate("wrist.rate", self.rate)?;
        non_negative("wrist.force_noise_sigma_n", self.force_noise_sigma_n)?;
        non_negative("wrist.torque_noise_sigma_nm", self.torque_noise_sigma_nm)?;
        non_negative("wrist.force_resolution_n", self.force_resolution_n)?;
        non_negative("wrist.torque_resolution_nm", self.torque_resolution_nm)?;
        non_negative("wrist.hand_mass_kg", self.hand_mass_kg)?;
        for c in self.hand_com_in_tool_m.iter() {
            crate::config_check::finite("wrist.hand_com_in_tool_m", *c)?;
        }
        positive("wrist.stage_frequency_hz", self.stage_frequency_hz)?;
        non_negative("wrist.stage_damping_ratio", self.stage_damping_ratio)
    }
}

/// The wrist sensor: its stage's state, its tare and its sampled channel.
#[derive(Clone, Debug)]
pub struct WristSensor {
    config: WristConfig,
    /// Stage deflection, as the wrench it carries (tool frame, about the tool origin).
    stage: Vector6<f64>,
    /// Its rate of change.
    stage_rate: Vector6<f64>,
    /// The tared reading at the start pose.
    tare: Vector6<f64>,
    channel: SampledChannel<Wrench>,
    noise: NoiseSource,
    /// The latest sample as taken, for the host's own force loop.
    latest: Option<Wrench>,
}

impl WristSensor {
    /// A sensor to `config` (checked), tared at `tool_in_base`, seeded with 0.
    pub fn new(config: &WristConfig, tool_in_base: &Isometry3<f64>) -> Self {
        let mut sensor = WristSensor {
            config: *config,
            stage: Vector6::zeros(),
            stage_rate: Vector6::zeros(),
            tare: Vector6::zeros(),
            channel: SampledChannel::new(config.rate),
            noise: NoiseSource::new(0, WRIST_STREAM),
            latest: None,
        };
        sensor.reset(0, tool_in_base);
        sensor
    }

    /// When it samples.
    pub fn rate(&self) -> SampleRate {
        self.channel.rate()
    }

    /// Starts a run with `seed`, the arm at rest at `tool_in_base`: the stage settled
    /// under the hand's weight, which the tare removes.
    pub fn reset(&mut self, seed: u64, tool_in_base: &Isometry3<f64>) {
        self.channel.reset();
        self.noise.reseed(seed);
        self.latest = None;
        let weight = self.input(&Vector6::zeros(), tool_in_base, &Vector3::zeros());
        self.stage = weight;
        self.stage_rate = Vector6::zeros();
        self.tare = weight;
    }

    /// What drives the stage: the contact wrench (tool frame, about the tool origin)
    /// plus the hand's weight and inertial force at its centre of mass.
    fn input(
        &self,
        contact_in_tool: &Vector6<f64>,
        tool_in_base: &Isometry3<f64>,
        acceleration_in_base_m_s2: &Vector3<f64>,
    ) -> Vector6<f64> {
        let m = self.config.hand_mass_kg;
        let body_force_in_base =
            m * (Vector3::new(0.0, 0.0, -GRAVITY_M_S2) - acceleration_in_base_m_s2);
        let force = tool_in_base.rotation.inverse() * body_force_in_base;
        let torque = self.config.hand_com_in_tool_m.cross(&force);
        let mut body = Vector6::zeros();
        body.fixed_rows_mut::<3>(0).copy_from(&force);
        body.fixed_rows_mut::<3>(3).copy_from(&torque);
        contact_in_tool + body
    }

    /// One physics step of `dt_s` ending at `now_ns`: the stage under the contact
    /// wrench `contact_in_tool` (force, torque about the tool origin; tool frame) at
    /// tool pose `tool_in_base` accelerating at `acceleration_in_base_m_s2`; samples if
    /// due.
    pub fn step(
        &mut self,
        now_ns: Nanos,
        dt_s: f64,
        contact_in_tool: &Vector6<f64>,
        tool_in_base: &Isometry3<f64>,
        acceleration_in_base_m_s2: &Vector3<f64>,
    ) {
        let u = self.input(contact_in_tool, tool_in_base, acceleration_in_base_m_s2);
        if u.iter().all(|x| x.is_finite()) {
            let omega = 2.0 * std::f64::consts::PI * self.config.stage_frequency_hz;
            let zeta = self.config.stage_damping_ratio;
            let accel = (u - self.stage) * (omega * omega) - self.stage_rate * (2.0 * zeta * omega);
            self.stage_rate += accel * dt_s;
            self.stage += self.stage_rate * dt_s;
        }
        let reading =
            self.stage + self.stage_rate * (2.0 * zeta_over_omega(&self.config)) - self.tare;
        let (config, noise, latest) = (&self.config, &mut self.noise, &mut self.latest);
        self.channel.step(now_ns, || {
            let f = |i: usize, sigma: f64, step: f64, noise: &mut NoiseSource| {
                quantise(reading[i] + noise.gaussian(sigma), step)
            };
            let force_n = Vector3::new(
                f(
                    0,
                    config.force_noise_sigma_n,
                    config.force_resolution_n,
                    noise,
                ),
                f(
                    1,
                    config.force_noise_sigma_n,
                    config.force_resolution_n,
                    noise,
                ),
                f(
                    2,
                    config.force_noise_sigma_n,
                    config.force_resolution_n,
                    noise,
                ),
            );
            let torque_nm = Vector3::new(
                f(
                    3,
                    config.torque_noise_sigma_nm,
                    config.torque_resolution_nm,
                    noise,
                ),
                f(
                    4,
                    config.torque_noise_sigma_nm,
                    config.torque_resolution_nm,
                    noise,
                ),
                f(
                    5,
                    config.torque_noise_sigma_nm,
                    config.torque_resolution_nm,
                    noise,
                ),
            );
            let sample = Wrench { force_n, torque_nm };
            *latest = Some(sample);
            sample
        });
    }

    /// The noise-free reading now (stage force minus tare), for tests.
    pub fn true_reading(&self) -> Vector6<f64> {
        self.stage + self.stage_rate * (2.0 * zeta_over_omega(&self.config)) - self.tare
    }

    /// The latest sample as taken (before the channel's latency): what the host's
    /// force-float loop, which reads the sensor directly, works from.
    pub fn latest(&self) -> Option<Wrench> {
        self.latest
    }

    /// The latest delivered sample.
    pub fn read(&mut self) -> Option<Stamped<Wrench>> {
        self.channel.read()
    }
}

/// `ζ / ω` of the stage, s.
fn zeta_over_omega(config: &WristConfig) -> f64 {
    config.stage_damping_ratio / (2.0 * std::f64::consts::PI * config.stage_frequency_hz)
}
