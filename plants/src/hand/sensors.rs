//! The planar hand's sensors: the tool frame from the joint sensors, a normal force
//! per fingertip, and (on tactile fingertips) an 8×8 array per finger.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2};

use deft_framework::{
    N_FINGERS, Nanos, Percepts, SampleRate, SampledChannel, SensorKind, SensorSpec, Stamped,
    ToolState,
};

use super::tip::{TipContact, TipState};
use crate::noise::{NoiseSource, quantise};
use crate::sensors::tactile::{ContactShape, TactileContact, TactileSensor};

/// Noise stream of the fingertip force sensors (the tactile arrays and the joint
/// sensors have their own).
const FORCE_STREAM: u64 = 0x4841_4e00;
/// Noise stream of the tactile arrays; finger 1 XORs in 1.
const TACTILE_STREAM: u64 = 0x4841_4e10;

/// The fingertip force sensors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipForceSensorConfig {
    /// When the sensors sample and deliver.
    pub rate: SampleRate,
    /// Standard deviation of each reading's noise, N.
    pub noise_sigma_n: f64,
    /// Quantisation of the readings, N (0: none).
    pub resolution_n: f64,
}

/// The plant's sensor channels.
#[derive(Clone, Debug)]
pub struct HandSensors {
    tool: SampledChannel<ToolState>,
    force_config: TipForceSensorConfig,
    force: SampledChannel<[f64; N_FINGERS]>,
    force_noise: NoiseSource,
    /// The arrays of tactile fingertips (`None` on point tips).
    tactile: Option<Box<[TactileSensor; N_FINGERS]>>,
    /// How long the object's face is along the fingertip axis, m (the line contact
    /// the arrays see).
    contact_length_m: f64,
}

impl HandSensors {
    /// The channels: the tool at `tool_rate`, the force sensors, and the two arrays if
    /// `tactile` is given (each a calibrated unit of its own).
    pub fn new(
        tool_rate: SampleRate,
        force: TipForceSensorConfig,
        tactile: Option<[TactileSensor; N_FINGERS]>,
        contact_length_m: f64,
    ) -> Self {
        HandSensors {
            tool: SampledChannel::new(tool_rate),
            force_config: force,
            force: SampledChannel::new(force.rate),
            force_noise: NoiseSource::new(0, FORCE_STREAM),
            tactile: tactile.map(Box::new),
            contact_length_m,
        }
    }

    /// The sensors as the plant's spec lists them.
    pub fn specs(&self) -> Vec<SensorSpec> {
        let mut specs = vec![
            SensorSpec {
                kind: SensorKind::ToolPose,
                rate: self.tool.rate(),
            },
            SensorSpec {
                kind: SensorKind::FingerForce,
                rate: self.force.rate(),
            },
        ];
        if let Some(arrays) = &self.tactile {
            specs.push(SensorSpec {
                kind: SensorKind::TactileArray,
                rate: arrays[0].rate(),
            });
        }
        specs
    }

    /// Forgets every sample and reseeds the noise for a run with `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.tool.reset();
        self.force.reset();
        self.force_noise.reseed(seed);
        if let Some(arrays) = &mut self.tactile {
            for (i, array) in arrays.iter_mut().enumerate() {
                array.reset(seed ^ (TACTILE_STREAM | i as u64));
            }
        }
    }

    /// Lets each channel sample if due: the tool frame from the tips the joint sensors
    /// measure, the forces and arrays from the true contacts.
    pub fn step(
        &mut self,
        now_ns: Nanos,
        measured_tips: &[TipState; N_FINGERS],
        tip_radius_m: [f64; N_FINGERS],
        contacts: &[Option<TipContact>; N_FINGERS],
    ) {
        self.tool
            .step(now_ns, || tool_state(measured_tips, tip_radius_m));
        let (config, noise) = (&self.force_config, &mut self.force_noise);
        self.force.step(now_ns, || {
            contacts.map(|c| {
                let f = c.map_or(0.0, |c| c.normal_force_n);
                quantise(
                    f + noise.gaussian(config.noise_sigma_n),
                    config.resolution_n,
                )
            })
        });
        if let Some(arrays) = &mut self.tactile {
            for (i, array) in arrays.iter_mut().enumerate() {
                let config = *array.config();
                let contact = contacts[i].map(|c| {
                    TactileContact::normal(
                        config.arc_at_angle_m(c.angle_rad),
                        0.0,
                        c.normal_force_n,
                        ContactShape::flat(self.contact_length_m),
                    )
                    .with_shear(c.tangential_force_n, 0.0)
                });
                array.step(now_ns, contact.as_slice());
            }
        }
    }

    /// Writes the held samples into `percepts`.
    pub fn sense(&mut self, percepts: &mut Percepts) {
        percepts.tool = self.tool.read();
        percepts.wrist = None;
        let force = self.force.read();
        for (i, finger) in percepts.fingers.iter_mut().enumerate() {
            finger.contact_force_n = force.map(|s| Stamped {
                value: s.value[i],
                sampled_ns: s.sampled_ns,
                fresh: s.fresh,
            });
            finger.tactile = self.tactile.as_mut().and_then(|a| a[i].read());
        }
    }
}

/// The tool frame the joint sensors imply: its origin midway between the tip centres,
/// its orientation the fingertips' fixed one (the base's: a five-bar fingertip never
/// turns), its opening the gap between the two contact surfaces.
pub fn tool_state(tips: &[TipState; N_FINGERS], tip_radius_m: [f64; N_FINGERS]) -> ToolState {
    let mid: Vector2<f64> = 0.5 * (tips[0].centre_m + tips[1].centre_m);
    let gap = (tips[0].centre_m - tips[1].centre_m).norm() - tip_radius_m[0] - tip_radius_m[1];
    ToolState {
        pose_in_base: Isometry3::from_parts(
            Translation3::new(mid.x, mid.y, 0.0),
            UnitQuaternion::identity(),
        ),
        opening_m: gap,
    }
}
