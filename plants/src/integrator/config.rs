//! The integrator plant's parameters: one plain struct with SI defaults, which the RON
//! layer maps onto and [`IntegratorConfig::validate`] checks.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};
use serde::Serialize;

use deft_framework::{N_AXES, Nanos, SampleRate};

use crate::sensors::tactile::TactileArrayConfig;

/// Everything that defines an integrator plant. Units are in the field names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IntegratorConfig {
    /// Physics integration step, ns (> 0). Default 1 ms: ten steps per control period,
    /// fine enough that the penalty contact (k = 5000 N/m) changes little per step.
    pub physics_step_ns: Nanos,
    /// Control period, ns (> 0). Default 10 ms (100 Hz).
    pub control_period_ns: Nanos,
    /// Pose of the tool frame in the base frame at time 0. Default: pointing down
    /// (tool z = −base z, tool y = −base y, a half turn about base x) with its origin at
    /// (0, 0, 0.025) m, the centre of the default box, so the open jaws straddle the box.
    pub initial_tool_pose_in_base: Isometry3<f64>,
    /// Jaw opening (distance between the pads' inner faces) at time 0, m. Default 0.06.
    pub initial_opening_m: f64,
    /// Smallest jaw opening, m (≥ 0). Default 0.
    pub min_opening_m: f64,
    /// Largest jaw opening, m (≥ `min_opening_m`). Default 0.08.
    pub max_opening_m: f64,
    /// First-order lag time constant of the actual velocity per command axis
    /// (`vx vy vz wx wy wz grip`), s (≥ 0; 0 = the axis follows its command at once).
    /// Default all 0: the pure integrator of thesis §4.2.1.
    pub lag_time_constant_s: [f64; N_AXES],
    /// Limit on the norm of the tool's linear velocity, m/s (> 0). Default 0.25.
    pub max_linear_speed_m_s: f64,
    /// Limit on the norm of the tool's angular velocity, rad/s (> 0). Default 1.
    pub max_angular_speed_rad_s: f64,
    /// Limit on the jaw opening rate, m/s (> 0). Default 0.05.
    pub max_grip_speed_m_s: f64,
    /// Force of the jaw drive, N (> 0): while either pad presses the object this hard,
    /// the jaws do not close further (the drive stalls; opening is always possible).
    /// Default 15, below the safety layer's 20 N contact limit, as a gripper is rated
    /// below what its mounting may see.
    pub max_grip_force_n: f64,
    /// Size of each finger pad, m: extent along tool x, thickness along tool y (outward
    /// from the inner face) and length along tool z. Default (0.02, 0.01, 0.02).
    pub pad_size_m: Vector3<f64>,
    /// Penalty stiffness of pad–box contact, N/m (> 0). Default 5000: the box is rigid, and
    /// this stands in for the compliance of pad and sensor, so 1 N is 0.2 mm of overlap.
    pub contact_stiffness_n_per_m: f64,
    /// Penalty damping of pad–box contact on the overlap rate, N·s/m (≥ 0). Default 0.
    pub contact_damping_n_s_per_m: f64,
    /// Gravitational acceleration, m/s² (≥ 0), along −base z. Default 9.81.
    pub gravity_m_s2: f64,
    /// The box between the jaws, if any. Default: [`BoxConfig::default`].
    pub object: Option<BoxConfig>,
    /// Tactile fingertips in place of the pads: the array each carries (its outer
    /// radius is the cylinder's; the pads' x extent its length). Default `None` (pads).
    pub tactile_tips: Option<TactileArrayConfig>,
    /// The tool-pose sensor (encoders and kinematics).
    pub tool_pose_sensor: ToolPoseSensorConfig,
    /// The per-finger normal-force sensor.
    pub finger_force_sensor: FingerForceSensorConfig,
}

impl Default for IntegratorConfig {
    fn default() -> Self {
        IntegratorConfig {
            physics_step_ns: 1_000_000,
            control_period_ns: 10_000_000,
            initial_tool_pose_in_base: Isometry3::from_parts(
                Translation3::new(0.0, 0.0, 0.025),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
            ),
            initial_opening_m: 0.06,
            min_opening_m: 0.0,
            max_opening_m: 0.08,
            lag_time_constant_s: [0.0; N_AXES],
            max_linear_speed_m_s: 0.25,
            max_angular_speed_rad_s: 1.0,
            max_grip_speed_m_s: 0.05,
            max_grip_force_n: 15.0,
            pad_size_m: Vector3::new(0.02, 0.01, 0.02),
            contact_stiffness_n_per_m: 5000.0,
            contact_damping_n_s_per_m: 0.0,
            gravity_m_s2: 9.81,
            object: Some(BoxConfig::default()),
            tactile_tips: None,
            tool_pose_sensor: ToolPoseSensorConfig::default(),
            finger_force_sensor: FingerForceSensorConfig::default(),
        }
    }
}

/// A rigid box resting on the table (the plane z = 0 of the base frame).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BoxConfig {
    /// Edge lengths along the box's own x, y, z, m (> 0). Default (0.04, 0.04, 0.05).
    pub size_m: Vector3<f64>,
    /// Mass, kg (> 0). Default 0.1 (a weight of 0.981 N).
    pub mass_kg: f64,
    /// Coulomb friction coefficient between the pads and the box (≥ 0). Default 0.5, so
    /// holding the default box takes a squeeze of about 1 N per finger.
    pub friction_coefficient: f64,
    /// Position of the box centre on the table, base x and y, m. Default (0, 0).
    pub position_xy_m: Vector2<f64>,
    /// Rotation of the box about base z, rad. Default 0.
    pub yaw_rad: f64,
}

impl Default for BoxConfig {
    fn default() -> Self {
        BoxConfig {
            size_m: Vector3::new(0.04, 0.04, 0.05),
            mass_kg: 0.1,
            friction_coefficient: 0.5,
            position_xy_m: Vector2::zeros(),
            yaw_rad: 0.0,
        }
    }
}

impl BoxConfig {
    /// Pose of the box centre in the base frame when it rests flat on the table.
    pub fn resting_pose_in_base(&self) -> Isometry3<f64> {
        resting_pose(self.position_xy_m, self.yaw_rad, self.size_m.z)
    }
}

/// Pose of a box of height `height_m` resting flat on the table at `xy_m`, rotated `yaw_rad`.
pub(crate) fn resting_pose(xy_m: Vector2<f64>, yaw_rad: f64, height_m: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xy_m.x, xy_m.y, 0.5 * height_m),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_rad),
    )
}

/// The tool-pose sensor: joint encoders through the arm's kinematics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ToolPoseSensorConfig {
    /// Sample period and latency. Default: every 10 ms (the default control period),
    /// no latency.
    pub rate: SampleRate,
    /// Standard deviation of Gaussian noise on each coordinate of the tool position, m
    /// (≥ 0). Default 0. Orientation is reported without noise.
    pub position_noise_sigma_m: f64,
    /// Standard deviation of Gaussian noise on the jaw opening, m (≥ 0). Default 0.
    pub opening_noise_sigma_m: f64,
}

impl Default for ToolPoseSensorConfig {
    fn default() -> Self {
        ToolPoseSensorConfig {
            rate: SampleRate {
                period_ns: 10_000_000,
                latency_ns: 0,
            },
            position_noise_sigma_m: 0.0,
            opening_noise_sigma_m: 0.0,
        }
    }
}

/// The per-finger normal-force sensor (a coarse force reading, as from a load cell or the
/// sum of a tactile array).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FingerForceSensorConfig {
    /// Sample period and latency. Default: 100 Hz, 5 ms latency.
    pub rate: SampleRate,
    /// Standard deviation of Gaussian noise on each reading, N (≥ 0). Default 0.005.
    pub noise_sigma_n: f64,
    /// Quantisation step of the readings, N (≥ 0; 0 = none). Default 0.001.
    pub resolution_n: f64,
}

impl Default for FingerForceSensorConfig {
    fn default() -> Self {
        FingerForceSensorConfig {
            rate: SampleRate {
                period_ns: 10_000_000,
                latency_ns: 5_000_000,
            },
            noise_sigma_n: 0.005,
            resolution_n: 0.001,
        }
    }
}
