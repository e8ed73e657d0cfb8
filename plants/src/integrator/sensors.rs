//! The integrator plant's sensors: tool pose with opening, and a normal force per finger,
//! each a sampled channel with its own seeded noise.

use nalgebra::Vector3;

use deft_framework::{
    N_FINGERS, Nanos, Percepts, SampledChannel, SensorKind, SensorSpec, TACTILE_COLS, TACTILE_ROWS,
    ToolState,
};

use super::config::{FingerForceSensorConfig, ToolPoseSensorConfig};
use super::tips::TipLocation;
use crate::noise::{NoiseSource, quantise};
use crate::sensors::tactile::{
    ContactShape, TactileArrayConfig, TactileContact, TactileError, TactileSensor, TaxelMap,
};

/// Noise stream numbers, one per channel, fixed so that a channel's noise depends only
/// on the run seed.
const TOOL_POSE_STREAM: u64 = 1;
const FINGER_FORCE_STREAM: u64 = 2;

/// Noise stream of the tactile arrays; finger 1 XORs in 1.
const TACTILE_STREAM: u64 = 0x494e_5410;

/// Unloaded scans the tactile interface averages into each array's zero at the start
/// of a run (the Zebra-Zero's default). Untared, the §3 array's drift since its
/// calibration sums to about 0.2 N at rest on some units, over the 0.15 N a contact is
/// located at, and the primitives would read an angle from the drift alone.
const TARE_SCANS: usize = 16;

/// What the sensors measure at one instant: the true state they sample.
#[derive(Clone, Copy, Debug)]
pub struct Measurand {
    /// The true tool pose and opening.
    pub tool: ToolState,
    /// The true normal force on each pad, N.
    pub contact_force_n: [f64; N_FINGERS],
    /// Where each tactile fingertip is touched (`None`: no contact, or flat pads).
    pub location: [Option<TipLocation>; N_FINGERS],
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
    /// The arrays of tactile fingertips (`None` on flat pads).
    tactile: Option<Box<[TactileSensor; N_FINGERS]>>,
    /// Each array's zero, taken at the start of a run, Pa.
    tare_pa: [TaxelMap; N_FINGERS],
}

impl Sensors {
    /// Channels for the configured sensors, seeded with `seed`; the two arrays if
    /// `tactile` is given (each a calibrated unit of its own, as the planar hand's).
    pub fn new(
        tool: &ToolPoseSensorConfig,
        force: &FingerForceSensorConfig,
        tactile: Option<&TactileArrayConfig>,
        seed: u64,
    ) -> Result<Self, TactileError> {
        let tactile = match tactile {
            Some(array) => Some(Box::new([
                TactileSensor::new(array, 1, 0)?,
                TactileSensor::new(array, 2, 0)?,
            ])),
            None => None,
        };
        let mut sensors = Sensors {
            tool_config: *tool,
            force_config: *force,
            tool: SampledChannel::new(tool.rate),
            force: SampledChannel::new(force.rate),
            tool_noise: NoiseSource::new(seed, TOOL_POSE_STREAM),
            force_noise: NoiseSource::new(seed, FINGER_FORCE_STREAM),
            tactile,
            tare_pa: [[[0.0; TACTILE_COLS]; TACTILE_ROWS]; N_FINGERS],
        };
        sensors.reset(seed);
        Ok(sensors)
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

    /// Forgets every sample and restarts the noise for a run with `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.tool.reset();
        self.force.reset();
        self.tool_noise.reseed(seed);
        self.force_noise.reseed(seed);
        if let Some(arrays) = &mut self.tactile {
            for (i, array) in arrays.iter_mut().enumerate() {
                array.reset(seed ^ (TACTILE_STREAM | i as u64));
                // The interface zeroes each array on unloaded scans, as the
                // Zebra-Zero's does (`plants/src/zebra/sensors.rs`).
                let mut zero = [[0.0; TACTILE_COLS]; TACTILE_ROWS];
                for _ in 0..TARE_SCANS {
                    let scan = array.scan(&[]);
                    let taxels = zero.iter_mut().flatten();
                    for (z, p) in taxels.zip(scan.pressure_pa.iter().flatten()) {
                        *z += p / TARE_SCANS as f64;
                    }
                }
                self.tare_pa[i] = zero;
            }
        }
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
        if let Some(arrays) = &mut self.tactile {
            for (i, array) in arrays.iter_mut().enumerate() {
                let config = *array.config();
                // A flat box face on the cylinder: a line contact. The penalty contact
                // has no tangential model, so no shear.
                let contact = truth.location[i].map(|at| {
                    TactileContact::normal(
                        config.arc_at_angle_m(at.angle_rad),
                        at.axial_m,
                        truth.contact_force_n[i],
                        ContactShape::flat(at.length_m),
                    )
                });
                array.step(now_ns, contact.as_slice());
            }
        }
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
            let tare = &self.tare_pa[finger];
            percept.tactile = self
                .tactile
                .as_mut()
                .and_then(|a| a[finger].read())
                .map(|mut s| {
                    let taxels = s.value.pressure_pa.iter_mut().flatten();
                    for (p, zero) in taxels.zip(tare.iter().flatten()) {
                        *p -= zero;
                    }
                    s
                });
        }
    }
}
