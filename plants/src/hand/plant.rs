//! [`PlanarHand`]: the fingers and the world behind the [`Plant`] trait.

use nalgebra::{Isometry2, Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};

use deft_framework::{
    Axis, AxisSet, Command, ContactPoint, GroundTruth, ModeKind, ModeSet, N_FINGERS, Nanos,
    Percepts, Plant, PlantSpec,
};

use super::config::{Fingertips, PlanarHandConfig};
use super::finger::{Hand, HandConfigError};
use super::sensors::HandSensors;
use super::tip::{TipLoad, TipSurface};
use super::world::{World, WorldConfigError};
use crate::sensors::tactile::{TactileError, TactileSensor};

/// Why a planar hand cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum PlanarHandError {
    /// A finger parameter is out of range, or a tip cannot reach its start.
    #[error(transparent)]
    Hand(#[from] HandConfigError),
    /// A world parameter is out of range.
    #[error(transparent)]
    World(#[from] WorldConfigError),
    /// The tactile arrays cannot be built.
    #[error("the tactile arrays: {0}")]
    Tactile(#[from] TactileError),
    /// The step or period is not positive, or the period is not a whole number of
    /// steps.
    #[error("`{field}` {requirement}")]
    Timing {
        /// The field.
        field: &'static str,
        /// What it must be.
        requirement: &'static str,
    },
}

/// The planar two-fingered hand of chapter 5 with its object and surroundings (see the
/// [module docs](super) for the frames).
///
/// Each physics step the world finds the loads on the tips at their true positions and
/// advances the object; then the fingers' servo (at its own 500 Hz) and drives advance
/// under those loads. The task sees the tool frame the joint sensors imply, a normal
/// force per fingertip and, on tactile tips, the arrays; it commands `vx vy wz grip` in
/// velocity mode (the fingertip servo) or object-stiffness mode.
#[derive(Clone, Debug)]
pub struct PlanarHand {
    config: PlanarHandConfig,
    spec: PlantSpec,
    hand: Hand,
    world: World,
    sensors: HandSensors,
    surfaces: [TipSurface; N_FINGERS],
    loads: [TipLoad; N_FINGERS],
    time_ns: Nanos,
    seed: u64,
}

/// Distance, m, in which the drives at their peak force must be able to stop a
/// fingertip: the safety speed limit is the speed that takes this far to stop. 5 mm is
/// about the depth of a fingertip's rubber and the clearance the tasks approach with.
const STOP_DISTANCE_M: f64 = 0.005;

/// The hand's safety defaults, from its drives: no fingertip can push harder than the
/// drive's peak force (3.5 N by default, §5.3.1), so a sensed force above it (on one
/// finger, or both as the squeeze) means something else is pushing; no fingertip can be
/// accelerated harder than that force moves its own mass (3.5 N / 0.03 kg ≈ 117 m/s²);
/// and no faster than the drives can stop within [`STOP_DISTANCE_M`]
/// (`√(2·a·d)` ≈ 1.1 m/s). The hand has no wrist sensor.
fn safety_limits(config: &PlanarHandConfig) -> deft_framework::SafetyLimits {
    let drive = &config.hand.drive;
    let peak_force_n = drive.peak_tip_force_n;
    let acceleration_m_s2 = peak_force_n / drive.tip_mass_kg.max(1e-6);
    deft_framework::SafetyLimits {
        contact_force_n: Some(peak_force_n),
        grip_force_n: Some(peak_force_n),
        tool_speed_m_s: Some((2.0 * acceleration_m_s2 * STOP_DISTANCE_M).sqrt()),
        tool_acceleration_m_s2: Some(acceleration_m_s2),
        wrist_force_n: None,
        wrist_torque_nm: None,
    }
}

/// The hand's command limits: the tool and jaw no faster than the safety speed, and the
/// tool's turn no faster than that speed at a fingertip 25 mm from the tool origin (half
/// the hand's widest grasp).
fn max_command(config: &PlanarHandConfig) -> deft_framework::AxisVector {
    let speed_m_s = safety_limits(config)
        .tool_speed_m_s
        .unwrap_or(f64::INFINITY);
    let mut max = deft_framework::AxisVector::repeat(f64::INFINITY);
    for axis in [Axis::Vx, Axis::Vy, Axis::Grip] {
        max[axis.index()] = speed_m_s;
    }
    max[Axis::Wz.index()] = speed_m_s / 0.025;
    max
}

impl PlanarHand {
    /// The plant built from `config`, reset with seed 0.
    pub fn new(config: PlanarHandConfig) -> Result<Self, PlanarHandError> {
        config.hand.check()?;
        config.world.check()?;
        if config.physics_step_ns == 0 {
            return Err(PlanarHandError::Timing {
                field: "physics_step",
                requirement: "must be greater than 0",
            });
        }
        if config.control_period_ns < config.physics_step_ns {
            return Err(PlanarHandError::Timing {
                field: "control_rate_hz",
                requirement: "must give a control period no shorter than the physics step",
            });
        }
        let surface = config.fingertips.surface();
        let tactile = match &config.fingertips {
            Fingertips::Point(_) => None,
            Fingertips::Tactile { array, .. } => Some([
                TactileSensor::new(array, 1, 0)?,
                TactileSensor::new(array, 2, 0)?,
            ]),
        };
        let sensors = HandSensors::new(
            config.tool_rate,
            config.force_sensor,
            tactile,
            config.contact_length_m,
        );
        let spec = PlantSpec {
            name: "PlanarHand",
            actuated: AxisSet::of(&[Axis::Vx, Axis::Vy, Axis::Wz, Axis::Grip]),
            modes: ModeSet::of(&[ModeKind::Velocity, ModeKind::ObjectStiffness]),
            sensors: sensors.specs(),
            physics_step_ns: config.physics_step_ns,
            control_period_ns: config.control_period_ns,
            up_in_base: nalgebra::Vector3::x(),
            safety: safety_limits(&config),
            max_command: max_command(&config),
        };
        let mut plant = PlanarHand {
            hand: Hand::new(&config.hand, [surface.radius_m; N_FINGERS]),
            world: World::new(&config.world),
            sensors,
            surfaces: [surface; N_FINGERS],
            loads: [TipLoad::default(); N_FINGERS],
            spec,
            config,
            time_ns: 0,
            seed: 0,
        };
        plant.try_reset(0)?;
        Ok(plant)
    }

    fn try_reset(&mut self, seed: u64) -> Result<(), PlanarHandError> {
        self.seed = seed;
        self.time_ns = 0;
        self.hand.reset(self.config.tip_start_m, seed)?;
        self.world.reset(seed);
        self.sensors.reset(seed);
        self.loads = [TipLoad::default(); N_FINGERS];
        let tips = self.hand.measured_tips();
        let contacts = self.loads.map(|l| l.contact);
        self.sensors.step(0, &tips, self.tip_radius_m(), &contacts);
        Ok(())
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &PlanarHandConfig {
        &self.config
    }

    /// The fingers.
    pub fn hand(&self) -> &Hand {
        &self.hand
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The loads the world put on the tips in the last step.
    pub fn loads(&self) -> &[TipLoad; N_FINGERS] {
        &self.loads
    }

    fn tip_radius_m(&self) -> [f64; N_FINGERS] {
        self.surfaces.map(|s| s.radius_m)
    }
}

/// A pose of the hand's plane as a base-frame isometry (z = 0, yaw about z).
fn planar_to_3d(pose: &Isometry2<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(pose.translation.x, pose.translation.y, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), pose.rotation.angle()),
    )
}

fn planar_vector(v: Vector2<f64>) -> Vector3<f64> {
    Vector3::new(v.x, v.y, 0.0)
}

impl Plant for PlanarHand {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: u64) {
        // The start was reachable when the plant was built; it still is.
        let _ = self.try_reset(seed);
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        let radius = self.tip_radius_m();
        while self.time_ns < until_ns {
            let step_ns = self.config.physics_step_ns.min(until_ns - self.time_ns);
            let dt_s = deft_framework::nanos_to_seconds(step_ns);
            let tips = self.hand.tips();
            self.loads = self.world.step(dt_s, &tips, &self.surfaces);
            self.hand.step(self.time_ns, dt_s, command, &self.loads);
            self.time_ns += step_ns;
            let measured = self.hand.measured_tips();
            let contacts = self.loads.map(|l| l.contact);
            self.sensors
                .step(self.time_ns, &measured, radius, &contacts);
        }
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        percepts.time_ns = self.time_ns;
        self.sensors.sense(percepts);
    }

    fn accepts_disturbance(&self) -> bool {
        true
    }

    /// The force's components in the hand's plane (base x and y); z is out of it.
    fn set_disturbance(&mut self, force_in_base_n: Vector3<f64>) {
        let in_plane = force_in_base_n.xy();
        // A non-finite force is checked out at load; guard the physics anyway.
        if in_plane.iter().all(|f| f.is_finite()) {
            self.world.set_disturbance(in_plane);
        }
    }

    fn ground_truth(&self) -> GroundTruth {
        let pose = self.world.object_pose();
        let centre = pose.translation.vector;
        let mut truth = GroundTruth {
            object_pose_in_base: Some(planar_to_3d(&pose)),
            environment_force_n: planar_vector(self.world.slot_force_n()),
            probe_force_n: self.world.probe_force_n().map(planar_vector),
            tracked_object_pose_in_base: self.world.tracked_pose().map(|p| planar_to_3d(&p)),
            ..GroundTruth::default()
        };
        for (i, load) in self.loads.iter().enumerate() {
            let Some(contact) = load.contact else {
                continue;
            };
            let on_object = -load.force_on_tip_n;
            truth.contact_force_n[i] = contact.normal_force_n;
            truth.contact_point[i] = Some(ContactPoint {
                angle_rad: contact.angle_rad,
                surface_radius_m: self.surfaces[i].radius_m,
                axial_m: 0.0,
                tangential_force_n: contact.tangential_force_n,
            });
            truth.force_on_object_n += planar_vector(on_object);
            let arm = contact.point_m - centre;
            truth.torque_on_object_nm.z += arm.perp(&on_object);
        }
        truth
    }

    fn time_ns(&self) -> Nanos {
        self.time_ns
    }
}
