//! [`ZebraZeroPlant`]: the arm, the gripper, the fingertips' arrays, the wrist
//! sensor, the world and the stereo cameras behind the [`Plant`] trait.

use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6,
};

use deft_framework::{
    Axis, AxisSet, AxisVector, Command, ContactPoint, ControlMode, Feature, GroundTruth, ModeKind,
    ModeSet, N_FEATURES, N_FINGERS, Nanos, Percepts, Plant, PlantSpec, SafetyLimits, SensorKind,
    SensorSpec,
};

use super::arm::{Arm, ArmKinematics, JointVector, N_JOINTS};
use super::cameras::{Scene, StereoTracker};
use super::config::{ZebraConfigError, ZebraZeroConfig};
use super::gripper::ScrewGripper;
use super::interface::{FingertipPose, Occluder, OccluderShape, Occluders, TipLoad};
use super::sensors::ZebraSensors;
use super::world::ZebraWorld;
use super::wrist::WristSensor;
use crate::noise::quantise;
use crate::sensors::tactile::{TactileArray, TactileSensor};

/// The Zebra-Zero of §4.3.1: a six-joint arm velocity-controlled in the tool frame
/// through joint servos with friction and backlash, a screw-driven parallel-jaw
/// gripper, two cylindrical fingertips with 8×8 tactile arrays on long cables, and a
/// wrist force/torque sensor; the world of §4.3 (its object, touched by the fingertips)
/// and two calibrated cameras whose tracker follows the gripper's and the object's
/// features, hidden by the gripper, the human hand or the object's mount.
///
/// Each control period (the host, 100 Hz) the commanded tool twist — plus, in
/// force-float mode, the admittance of the wrist wrench on the floating axes — is
/// resolved into joint-rate set-points at the encoders' angles. Each physics step the
/// world's loads on the fingertips ([`ZebraZeroPlant::world_loads`]) push back on the
/// joints through the Jacobian transpose and on the screw through the jaws; the
/// drives, the gripper and the sensors advance.
///
/// Besides the world's loads, [applied loads](ZebraZeroPlant::set_applied_loads) (zero
/// unless a test sets them) act on the fingertips.
#[derive(Clone, Debug)]
pub struct ZebraZeroPlant {
    config: ZebraZeroConfig,
    spec: PlantSpec,
    arm: Arm,
    gripper: ScrewGripper,
    sensors: ZebraSensors,
    wrist: WristSensor,
    tips: [FingertipPose; N_FINGERS],
    loads: [TipLoad; N_FINGERS],
    applied_loads: [TipLoad; N_FINGERS],
    time_ns: Nanos,
    next_control_ns: Nanos,
    tool_velocity_in_base_m_s: Vector3<f64>,
    /// The true tool pose and twist (linear, angular; base frame) at `time_ns`, from the
    /// arm's state at the end of the last step: the next step starts from them instead
    /// of running the kinematics again on joints nothing has moved since (the same
    /// numbers, computed once per step instead of twice).
    tool_now: (Isometry3<f64>, Vector3<f64>, Vector3<f64>),
    world: ZebraWorld,
    tracker: StereoTracker,
    occluders: Occluders,
}

/// Where the gripper's tracked features sit on it, tool frame, m: the set-point at the
/// tool origin (§4.3.1: "a setpoint is computed in each camera"), the tool line along
/// the approach axis from 4 cm behind it (just in front of the palm) to the set-point.
const TOOL_LINE_START_IN_TOOL_M: Vector3<f64> = Vector3::new(0.0, 0.0, -0.04);

/// The gripper's palm as an occluder: a block behind the fingertips, tool frame (half
/// extents and centre, m). The fingertips themselves occlude as capsules along their
/// axes.
const PALM_HALF_EXTENTS_M: Vector3<f64> = Vector3::new(0.03, 0.05, 0.02);
/// Centre of the palm block in the tool frame, m: its front face 4.5 cm behind the
/// set-point, so the tool line's points stay in front of it.
const PALM_CENTRE_IN_TOOL_M: Vector3<f64> = Vector3::new(0.0, 0.0, -0.065);

/// The plant's safety defaults, from its hardware:
///
/// - contact and grip force: 1.2 × the screw's stall force (≈ 26 N by default): the
///   gripper cannot squeeze harder, so a sensed force well above it means the arm is
///   driving the fingertips into something;
/// - wrist force and torque: 40 N and 4 N·m, inside the sensor's ±50 N / ±5 N·m range
///   (beyond it the readings clip and mean nothing);
/// - tool speed: 1.5 × the host's speed limit (a sensed speed beyond it means the
///   pose sensor or the world is wrong);
/// - no acceleration limit: the sensed pose is quantised encoder readings at 100 Hz,
///   whose second difference is dominated by the quantisation, not the motion.
fn safety_limits(config: &ZebraZeroConfig) -> SafetyLimits {
    let grip_n = 1.2 * config.gripper.max_grip_force_n();
    SafetyLimits {
        contact_force_n: Some(grip_n),
        grip_force_n: Some(grip_n),
        tool_speed_m_s: Some(1.5 * config.max_tool_speed_m_s),
        tool_acceleration_m_s2: None,
        wrist_force_n: Some(40.0),
        wrist_torque_nm: Some(4.0),
    }
}

/// The command limits: the host's tool speed and turn limits, and the gripper's
/// opening speed. The host itself scales a faster twist as a whole (linear and angular
/// part each), keeping its direction; the per-axis clamp is the loop's backstop.
fn max_command(config: &ZebraZeroConfig) -> AxisVector {
    let (v, w, g) = (
        config.max_tool_speed_m_s,
        config.max_tool_angular_speed_rad_s,
        config.gripper.max_speed_m_s,
    );
    AxisVector::from_column_slice(&[v, v, v, w, w, w, g])
}

/// `x` shrunk towards 0 by `band` (0 inside it).
fn dead_band(x: f64, band: f64) -> f64 {
    if x > band {
        x - band
    } else if x < -band {
        x + band
    } else {
        0.0
    }
}

/// Scales `v` so its norm is at most `limit`, keeping its direction.
fn limit_norm(v: Vector3<f64>, limit: f64) -> Vector3<f64> {
    let n = v.norm();
    if n > limit && n > 0.0 {
        v * (limit / n)
    } else {
        v
    }
}

/// Each fingertip frame's orientation in the tool frame (see the frames in
/// [`super`]): finger 0 (on +y) has x = −y_tool, y = −z_tool, z = x_tool; finger 1
/// has x = +y_tool, y = +z_tool, z = x_tool.
fn tip_rotation_in_tool(finger: usize) -> UnitQuaternion<f64> {
    let s = if finger == 0 { -1.0 } else { 1.0 };
    let m = Matrix3::from_columns(&[
        Vector3::new(0.0, s, 0.0),
        Vector3::new(0.0, 0.0, s),
        Vector3::new(1.0, 0.0, 0.0),
    ]);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
}

/// The fingertips' true poses and velocities for the tool at `tool` moving with
/// (`v`, `w`) (base frame), the jaws at `opening_m` opening at `opening_rate_m_s`,
/// fingertips of contact radius `radius_m`.
pub fn fingertip_poses(
    tool: &Isometry3<f64>,
    v: &Vector3<f64>,
    w: &Vector3<f64>,
    opening_m: f64,
    opening_rate_m_s: f64,
    radius_m: f64,
) -> [FingertipPose; N_FINGERS] {
    std::array::from_fn(|finger| {
        let side = if finger == 0 { 1.0 } else { -1.0 };
        let offset_in_tool = Vector3::new(0.0, side * (0.5 * opening_m + radius_m), 0.0);
        let tip_in_tool = Isometry3::from_parts(
            Translation3::from(offset_in_tool),
            tip_rotation_in_tool(finger),
        );
        let arm = tool.rotation * offset_in_tool;
        let jaw = tool.rotation * Vector3::new(0.0, side * 0.5 * opening_rate_m_s, 0.0);
        FingertipPose {
            tip_in_base: tool * tip_in_tool,
            linear_velocity_m_s: v + w.cross(&arm) + jaw,
            angular_velocity_rad_s: *w,
        }
    })
}

impl ZebraZeroPlant {
    /// The plant built from a validated `config`, reset with seed 0.
    pub fn new(config: ZebraZeroConfig) -> Result<Self, ZebraConfigError> {
        config.validate()?;
        let array = TactileArray::new(&config.tactile)
            .map_err(crate::sensors::tactile::TactileError::from)?;
        let tactile = [
            TactileSensor::with_array(array.clone(), 1, 0)?,
            TactileSensor::with_array(array, 2, 0)?,
        ];
        let sensors = ZebraSensors::new(
            config.tool_rate(),
            config.encoder_resolution_rad,
            tactile,
            config.tactile_tare_scans,
        );
        let arm = Arm::new(config.arm, &config.start_rad, 0);
        let wrist = WristSensor::new(&config.wrist, &arm.tool_in_base());
        let mut specs = sensors.specs();
        specs.push(SensorSpec {
            kind: SensorKind::WristForce,
            rate: wrist.rate(),
        });
        let spec = PlantSpec {
            name: "ZebraZero",
            actuated: AxisSet::ALL,
            modes: ModeSet::of(&[ModeKind::Velocity, ModeKind::ForceFloat]),
            sensors: Vec::new(),
            physics_step_ns: config.physics_step_ns,
            control_period_ns: config.control_period_ns,
            up_in_base: Vector3::z(),
            safety: safety_limits(&config),
            max_command: max_command(&config),
        };
        let world = ZebraWorld::new(&config.world_config()).map_err(ZebraConfigError::World)?;
        let tracker = StereoTracker::new(&config.cameras).map_err(ZebraConfigError::Cameras)?;
        specs.push(tracker.spec());
        let spec = PlantSpec {
            sensors: specs,
            ..spec
        };
        let mut plant = ZebraZeroPlant {
            world,
            tracker,
            occluders: Occluders::new(),
            gripper: ScrewGripper::at_rest(&config.gripper, config.start_opening_m),
            arm,
            sensors,
            wrist,
            spec,
            tips: [FingertipPose {
                tip_in_base: Isometry3::identity(),
                linear_velocity_m_s: Vector3::zeros(),
                angular_velocity_rad_s: Vector3::zeros(),
            }; N_FINGERS],
            loads: [TipLoad::default(); N_FINGERS],
            applied_loads: [TipLoad::default(); N_FINGERS],
            time_ns: 0,
            next_control_ns: 0,
            tool_velocity_in_base_m_s: Vector3::zeros(),
            // Set from the arm by the reset below.
            tool_now: (Isometry3::identity(), Vector3::zeros(), Vector3::zeros()),
            config,
        };
        plant.reset(0);
        Ok(plant)
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &ZebraZeroConfig {
        &self.config
    }

    /// The arm.
    pub fn arm(&self) -> &Arm {
        &self.arm
    }

    /// The gripper's state.
    pub fn gripper(&self) -> &ScrewGripper {
        &self.gripper
    }

    /// The wrist sensor.
    pub fn wrist(&self) -> &WristSensor {
        &self.wrist
    }

    /// The tactile arrays and the tool-pose channel.
    pub fn sensors(&self) -> &ZebraSensors {
        &self.sensors
    }

    /// The fingertips' true poses at the start of the last physics step.
    pub fn tips(&self) -> &[FingertipPose; N_FINGERS] {
        &self.tips
    }

    /// The loads the world put on the fingertips in the last physics step.
    pub fn loads(&self) -> &[TipLoad; N_FINGERS] {
        &self.loads
    }

    /// Sets constant loads on the fingertips, applied every physics step from now on
    /// (the free-space plant's whole world; zero by default and after
    /// [`Plant::reset`]). For tests and probes of the arm's compliance and the wrist.
    pub fn set_applied_loads(&mut self, loads: [TipLoad; N_FINGERS]) {
        self.applied_loads = loads;
    }

    /// The true tool pose (link angles through the kinematics), base frame.
    pub fn tool_in_base(&self) -> Isometry3<f64> {
        self.arm.tool_in_base()
    }

    /// The true jaw opening, m.
    pub fn opening_m(&self) -> f64 {
        self.gripper.opening_m
    }

    /// The world.
    pub fn world(&self) -> &ZebraWorld {
        &self.world
    }

    /// The cameras' tracker.
    pub fn tracker(&self) -> &StereoTracker {
        &self.tracker
    }

    /// The loads on the fingertips at their true `tips` over this physics step of
    /// `dt_s`: the world's, plus the applied ones. The one place the plant takes them
    /// from.
    fn world_loads(
        &mut self,
        tips: &[FingertipPose; N_FINGERS],
        dt_s: f64,
    ) -> [TipLoad; N_FINGERS] {
        let mut loads = self.world.step(self.time_ns, dt_s, tips);
        for (load, applied) in loads.iter_mut().zip(&self.applied_loads) {
            load.force_on_tip_n += applied.force_on_tip_n;
            load.torque_on_tip_nm += applied.torque_on_tip_nm;
            if load.contact.is_none() {
                load.contact = applied.contact;
            }
        }
        loads
    }

    /// Lets the cameras' tracker take a frame if one is due: the gripper's features
    /// where the true tool puts them, the object's where the world has them, hidden by
    /// the fingertips, the palm and the world's occluders.
    fn track(&mut self) {
        // The scene is assembled only when a frame is due (30 Hz), not on every 0.5 ms
        // physics step: the closure borrows the fields it reads, the tracker its own.
        let ZebraZeroPlant {
            arm,
            world,
            tips,
            config,
            occluders,
            tracker,
            time_ns,
            ..
        } = self;
        tracker.step(*time_ns, || {
            let tool = arm.tool_in_base();
            let object = world.features();
            let mut points: [Option<Point3<f64>>; N_FEATURES] = [None; N_FEATURES];
            let on_tool = |p: Vector3<f64>| Some(tool * Point3::from(p));
            points[Feature::Setpoint.index()] = on_tool(Vector3::zeros());
            points[Feature::ToolLineStart.index()] = on_tool(TOOL_LINE_START_IN_TOOL_M);
            points[Feature::ToolLineEnd.index()] = on_tool(Vector3::zeros());
            points[Feature::GraspPoint.index()] = object.grasp_point;
            if let Some([start, end]) = object.edge {
                points[Feature::EdgeStart.index()] = Some(start);
                points[Feature::EdgeEnd.index()] = Some(end);
            }
            occluders.clear();
            let half_length_m = 0.5 * config.world.fingertip.length_m;
            for tip in tips.iter() {
                occluders.push(Occluder {
                    shape: OccluderShape::Capsule {
                        half_height_m: half_length_m,
                        radius_m: config.tip_radius_m(),
                    },
                    pose_in_base: tip.tip_in_base,
                });
            }
            occluders.push(Occluder {
                shape: OccluderShape::Cuboid {
                    half_extents_m: PALM_HALF_EXTENTS_M,
                },
                pose_in_base: tool * Translation3::from(PALM_CENTRE_IN_TOOL_M),
            });
            world.occluders(occluders);
            Scene {
                points_in_base: points,
                occluders,
            }
        });
    }

    /// The host's control step: the twist it resolves into joint rates.
    fn control(&mut self, command: &Command) {
        let mut twist = Vector6::zeros();
        for i in 0..6 {
            let v = command.velocity[i];
            twist[i] = if v.is_finite() { v } else { 0.0 };
        }
        if let ControlMode::ForceFloat { axes } = command.mode
            && let Some(w) = self.wrist.latest()
        {
            let ff = &self.config.force_float;
            for (i, axis) in Axis::ALL.iter().take(6).enumerate() {
                if !axes.contains(*axis) {
                    continue;
                }
                twist[i] += if i < 3 {
                    ff.linear_gain_m_s_per_n * dead_band(w.force_n[i], ff.force_dead_band_n)
                } else {
                    ff.angular_gain_rad_s_per_nm
                        * dead_band(w.torque_nm[i - 3], ff.torque_dead_band_nm)
                };
            }
        }
        let linear = limit_norm(
            twist.fixed_rows::<3>(0).into_owned(),
            self.config.max_tool_speed_m_s,
        );
        let angular = limit_norm(
            twist.fixed_rows::<3>(3).into_owned(),
            self.config.max_tool_angular_speed_rad_s,
        );
        twist.fixed_rows_mut::<3>(0).copy_from(&linear);
        twist.fixed_rows_mut::<3>(3).copy_from(&angular);
        self.arm.command(&twist);
    }

    /// One physics step of `dt_ns` under `command`.
    fn step(&mut self, command: &Command, dt_ns: Nanos) {
        if self.time_ns >= self.next_control_ns {
            self.control(command);
            while self.next_control_ns <= self.time_ns {
                self.next_control_ns += self.config.control_period_ns;
            }
        }
        let dt_s = deft_framework::nanos_to_seconds(dt_ns);
        let (tool, v, w) = self.tool_now;
        let radius = self.config.tip_radius_m();
        let rate = self.gripper.opening_rate_m_s(&self.config.gripper);
        self.tips = fingertip_poses(&tool, &v, &w, self.gripper.opening_m, rate, radius);
        let tips = self.tips;
        self.loads = self.world_loads(&tips, dt_s);
        // The loads as one wrench at the tool origin, base frame.
        let mut force_n = Vector3::zeros();
        let mut torque_nm = Vector3::zeros();
        let origin = tool.translation.vector;
        for (load, tip) in self.loads.iter().zip(&self.tips) {
            let arm = tip.tip_in_base.translation.vector - origin;
            force_n += load.force_on_tip_n;
            torque_nm += load.torque_on_tip_nm + arm.cross(&load.force_on_tip_n);
        }
        let external = self.arm.joint_torques(&force_n, &torque_nm);
        self.arm.step(&external, dt_s);
        // The jaws' generalised force: half the outward forces along the jaw axis.
        let jaw_axis = tool.rotation * Vector3::y();
        let jaw_force_n = 0.5
            * (self.loads[0].force_on_tip_n.dot(&jaw_axis)
                - self.loads[1].force_on_tip_n.dot(&jaw_axis));
        let grip_rate = command.velocity[Axis::Grip.index()];
        self.gripper
            .step(&self.config.gripper, grip_rate, jaw_force_n, dt_s);
        self.time_ns += dt_ns;
        let tool_now = self.arm.tool_in_base();
        let (v_now, w_now) = self.arm.tool_twist_in_base();
        self.tool_now = (tool_now, v_now, w_now);
        let acceleration = if dt_s > 0.0 {
            (v_now - self.tool_velocity_in_base_m_s) / dt_s
        } else {
            Vector3::zeros()
        };
        self.tool_velocity_in_base_m_s = v_now;
        let to_tool = tool.rotation.inverse();
        let mut contact = Vector6::zeros();
        contact
            .fixed_rows_mut::<3>(0)
            .copy_from(&(to_tool * force_n));
        contact
            .fixed_rows_mut::<3>(3)
            .copy_from(&(to_tool * torque_nm));
        self.wrist
            .step(self.time_ns, dt_s, &contact, &tool_now, &acceleration);
        self.sample();
        self.track();
    }

    /// Takes the true tool pose and twist from the arm's state (after it was moved other
    /// than by a step).
    fn refresh_tool_now(&mut self) {
        let (v, w) = self.arm.tool_twist_in_base();
        self.tool_now = (self.arm.tool_in_base(), v, w);
    }

    /// Lets the tool and tactile channels sample.
    fn sample(&mut self) {
        let contacts = self.loads.map(|l| l.contact);
        let (arm, resolution) = (&self.arm, self.config.encoder_resolution_rad);
        let measured = || {
            let q: JointVector = arm.measured_rad().map(|a| quantise(a, resolution));
            ArmKinematics::tool_in_base(arm.kinematics(), &q)
        };
        self.sensors
            .step(self.time_ns, measured, self.gripper.opening_m, &contacts);
    }
}

impl Plant for ZebraZeroPlant {
    fn spec(&self) -> &PlantSpec {
        &self.spec
    }

    fn reset(&mut self, seed: u64) {
        self.time_ns = 0;
        self.next_control_ns = 0;
        self.arm.reset(&self.config.start_rad, seed);
        self.refresh_tool_now();
        self.gripper = ScrewGripper::at_rest(&self.config.gripper, self.config.start_opening_m);
        self.loads = [TipLoad::default(); N_FINGERS];
        self.applied_loads = [TipLoad::default(); N_FINGERS];
        self.tool_velocity_in_base_m_s = Vector3::zeros();
        let tool = self.arm.tool_in_base();
        let radius = self.config.tip_radius_m();
        let zero = Vector3::zeros();
        self.tips = fingertip_poses(&tool, &zero, &zero, self.gripper.opening_m, 0.0, radius);
        self.wrist.reset(seed, &tool);
        self.sensors.reset(seed);
        self.world.reset(seed);
        self.tracker.reset(seed);
        // Sample at time 0, so the first control tick already sees every sensor.
        self.wrist
            .step(0, 0.0, &Vector6::zeros(), &tool, &Vector3::zeros());
        self.sample();
        self.track();
    }

    fn advance(&mut self, command: &Command, until_ns: Nanos) {
        while self.time_ns < until_ns {
            // The last step is cut short so that time lands exactly on `until_ns`.
            let dt_ns = self.config.physics_step_ns.min(until_ns - self.time_ns);
            self.step(command, dt_ns);
        }
    }

    fn sense(&mut self, percepts: &mut Percepts) {
        percepts.time_ns = self.time_ns;
        self.sensors.sense(percepts);
        percepts.wrist = self.wrist.read();
        percepts.vision = self.tracker.read();
    }

    fn ground_truth(&self) -> GroundTruth {
        let mut truth = GroundTruth {
            joints_at_limit: self.arm.setpoint().joints_at_limit,
            tool_pose_in_base: Some(self.tool_in_base()),
            ..GroundTruth::default()
        };
        let radius = self.config.tip_radius_m();
        for (i, load) in self.loads.iter().enumerate() {
            truth.force_on_object_n -= load.force_on_tip_n;
            let Some(contact) = load.contact else {
                continue;
            };
            truth.contact_force_n[i] = contact.normal_force_n;
            truth.contact_point[i] = Some(ContactPoint {
                angle_rad: contact.angle_rad,
                surface_radius_m: radius,
                axial_m: contact.axial_m,
                tangential_force_n: contact.shear_arc_n,
            });
        }
        // With an object, the world's account is the truth (it also knows the object's
        // pose, the torque on it and its mount); the loads above cover the applied
        // loads of a plant in free space.
        if self.world.config().object.is_some() {
            self.world.truth(&mut truth);
        }
        truth
    }

    fn time_ns(&self) -> Nanos {
        self.time_ns
    }
}

/// The number of joints, re-exported for the plant's users.
pub const ARM_JOINTS: usize = N_JOINTS;
