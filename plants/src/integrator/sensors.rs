//! The integrator plant's sensors: tool pose with opening, and a normal force per finger,
//! each a sampled channel with its own seeded noise.

use nalgebra::Vector3;

use deft_framework::{
    N_FINGERS, Nanos, Percepts, SampledChannel, SensorKind, SensorSpec, ToolState,
};

use super::config::{FingerForceSensorConfig, ToolPoseSensorConfig};
use crate::noise::{NoiseSource, quantise};

/// Noise stream numbers, one per channel, fixed so that a channel's noise depends only
/// on the run seed.
const TOOL_POSE_STREAM: u64 = 1;
const FINGER_FORCE_STREAM: u64 = 2;

/// What the sensors measure at one instant: the true state they sample.
#[derive(Clone, Copy, Debug)]
pub struct Measurand {
    /// The true tool pose and opening.
    pub tool: ToolState,
    /// The true normal force on each pad, N.
    pub contact_force_n: [f64; N_FINGERS],
}

/// The plant's sensor channels and their noise.
#[derive(Clone, Debug)]
pub struct Sensors {
    tool_config: ToolPoseSensorConfig,
    force_config: FingerForceSensorConfig,
    tool: SampledChannel<ToolState>,
    force: SampledChannel<[f64; N_FINGERS]>,
    tool_noise: NoiseSource,
    force_noise: NoiseSource,
}

impl Sensors {
    /// Channels for the configured sensors, seeded with `seed`.
    pub fn new(tool: &ToolPoseSensorConfig, force: &FingerForceSensorConfig, seed: u64) -> Self {
        Sensors {
            tool_config: *tool,
            force_config: *force,
            tool: SampledChannel::new(tool.rate),
            force: SampledChannel::new(force.rate),
            tool_noise: NoiseSource::new(seed, TOOL_POSE_STREAM),
            force_noise: NoiseSource::new(seed, FINGER_FORCE_STREAM),
        }
    }

    /// The sensors as the plant's spec lists them.
    pub fn specs(&self) -> Vec<SensorSpec> {
        vec![
            SensorSpec {
                kind: SensorKind::ToolPose,
                rate: self.tool.rate(),
            },
            SensorSpec {
                kind: SensorKind::FingerForce,
                rate: self.force.rate(),
            },
        ]
    }

    /// Forgets every sample and restarts the noise for a run with `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.tool.reset();
        self.force.reset();
        self.tool_noise.reseed(seed);
        self.force_noise.reseed(seed);
    }

    /// Lets each channel sample `truth` if due and deliver what its latency allows.
    pub fn step(&mut self, now_ns: Nanos, truth: &Measurand) {
        let (tool_config, force_config) = (&self.tool_config, &self.force_config);
        let tool_noise = &mut self.tool_noise;
        self.tool.step(now_ns, || {
            let sigma = tool_config.position_noise_sigma_m;
            let mut reading = truth.tool;
            reading.pose_in_base.translation.vector +=
                Vector3::from_fn(|_, _| tool_noise.gaussian(sigma));
            reading.opening_m += tool_noise.gaussian(tool_config.opening_noise_sigma_m);
            reading
        });
        let force_noise = &mut self.force_noise;
        self.force.step(now_ns, || {
            truth.contact_force_n.map(|f| {
                let noisy = f + force_noise.gaussian(force_config.noise_sigma_n);
                quantise(noisy, force_config.resolution_n)
            })
        });
    }

    /// Writes the held samples into `percepts` (the wrist carries no sensor here).
    pub fn sense(&mut self, percepts: &mut Percepts) {
        percepts.tool = self.tool.read();
        percepts.wrist = None;
        let force = self.force.read();
        for (finger, percept) in percepts.fingers.iter_mut().enumerate() {
            percept.contact_force_n = force.map(|s| deft_framework::Stamped {
                value: s.value[finger],
                sampled_ns: s.sampled_ns,
                fresh: s.fresh,
            });
        }
    }
}
