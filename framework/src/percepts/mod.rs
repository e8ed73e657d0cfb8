//! What a task senses in one control tick: a typed snapshot whose every field carries
//! its sample time. A field is `None` when the plant has no such sensor or it has not
//! delivered a first sample yet.

use nalgebra::{Isometry3, Vector3};
use serde::Serialize;

use crate::sample::Stamped;
use crate::time::Nanos;

pub mod channel;
mod column;
mod sensor_kind;
pub mod trust;
mod vision;

pub use column::Column;
pub use sensor_kind::{SensorKind, SensorSet};
pub use vision::{Feature, N_CAMERAS, N_FEATURES, PinholeCamera, StereoRig, VisionFrame};

/// Number of fingers a gripper in deft has (both plants are two-fingered).
pub const N_FINGERS: usize = 2;

/// The tool frame's measured state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolState {
    /// Pose of the tool frame (midway between the fingertips) in the robot base frame.
    pub pose_in_base: Isometry3<f64>,
    /// Distance between the fingertips' contact surfaces, m.
    pub opening_m: f64,
}

impl ToolState {
    /// Position of the tool origin in the base frame, m.
    pub fn position_m(&self) -> Vector3<f64> {
        self.pose_in_base.translation.vector
    }

    /// Yaw of the tool frame about base z, rad.
    pub fn yaw_rad(&self) -> f64 {
        self.pose_in_base.rotation.euler_angles().2
    }
}

impl Default for ToolState {
    fn default() -> Self {
        ToolState {
            pose_in_base: Isometry3::identity(),
            opening_m: 0.0,
        }
    }
}

/// A force and torque, in a frame the field documents.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Wrench {
    /// Force, N.
    pub force_n: Vector3<f64>,
    /// Torque, N·m.
    pub torque_nm: Vector3<f64>,
}

/// Taxel rows of a tactile array: around the fingertip's circumference.
pub const TACTILE_ROWS: usize = 8;
/// Taxel columns of a tactile array: along the fingertip's cylinder axis.
pub const TACTILE_COLS: usize = 8;
/// PVDF strips of a stress-rate sensor (§2.2.3).
pub const N_STRESS_STRIPS: usize = 4;

/// One calibrated frame of a tactile array on a cylindrical fingertip (§3.2).
///
/// Row `i` runs around the circumference, column `j` along the cylinder axis. Taxel
/// `(i, j)` is centred at arc length `(i − 3.5)·pitch` from the fingertip's θ = 0 line
/// (positive towards +θ) and at `(j − 3.5)·pitch` along the axis, so the array is
/// centred on the contact surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TactileFrame {
    /// Calibrated pressure at each taxel, Pa (gain matrix of eq 3.1 applied).
    pub pressure_pa: [[f64; TACTILE_COLS]; TACTILE_ROWS],
    /// Centre-to-centre taxel spacing along the surface, m.
    pub pitch_m: f64,
    /// Radius of the surface the taxels lie on, m (arc length = radius · angle).
    pub radius_m: f64,
    /// Sensing area of one taxel, m² (pressure × area = force).
    pub taxel_area_m2: f64,
}

impl Default for TactileFrame {
    fn default() -> Self {
        TactileFrame {
            pressure_pa: [[0.0; TACTILE_COLS]; TACTILE_ROWS],
            pitch_m: 0.002,
            radius_m: 0.0127,
            taxel_area_m2: 0.002 * 0.002,
        }
    }
}

impl TactileFrame {
    /// Where taxel `(row, col)` is centred: (arc length from θ = 0, position along the
    /// axis), m.
    pub fn taxel_position_m(&self, row: usize, col: usize) -> (f64, f64) {
        let offset = |k: usize, n: usize| (k as f64 - (n as f64 - 1.0) / 2.0) * self.pitch_m;
        (offset(row, TACTILE_ROWS), offset(col, TACTILE_COLS))
    }

    /// Sum of every taxel's force, N.
    pub fn total_force_n(&self) -> f64 {
        self.pressure_pa.iter().flatten().sum::<f64>() * self.taxel_area_m2
    }
}

/// A planar force and moment measured at a fingertip's centre (§3.3): the frame has its
/// origin on the cylinder axis, x along the outward surface normal at θ = 0, y along
/// increasing θ, and the moment is about the cylinder axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarWrench {
    /// Force along x, N.
    pub fx_n: f64,
    /// Force along y, N.
    pub fy_n: f64,
    /// Moment about the cylinder axis, N·m.
    pub m_nm: f64,
}

/// What one finger senses. Each channel is `None` when the plant's finger has no such
/// sensor (or it has not delivered a first sample yet).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FingerPercepts {
    /// Normal contact force on the fingertip, N (coarse sensing: a force sensor or the
    /// sum of a tactile array).
    pub contact_force_n: Option<Stamped<f64>>,
    /// The tactile array's latest calibrated frame.
    pub tactile: Option<Stamped<TactileFrame>>,
    /// The fingertip's 3-axis force/torque sensor, decoded with its calibration matrix.
    pub tip_wrench: Option<Stamped<PlanarWrench>>,
    /// Stress-rate strips' filtered outputs, V (strip 0 at the most negative arc).
    pub stress_rate_v: Option<Stamped<[f64; N_STRESS_STRIPS]>>,
    /// Skin accelerometer output, m/s² along the surface normal.
    pub skin_acceleration_m_s2: Option<Stamped<f64>>,
}

impl FingerPercepts {
    /// The finger's trace columns (a channel the finger lacks is NaN): what a trace
    /// records of each channel, declared with the channel.
    pub fn columns(&self, finger: usize, out: &mut dyn FnMut(Column, f64)) {
        let mut col = |name, value| out(Column::finger("", finger, name), value);
        col("force", self.contact_force_n.map_or(f64::NAN, |s| s.value));
        let tactile = self.tactile.map_or(f64::NAN, |s| s.value.total_force_n());
        col("tactile_force", tactile);
        let tip = self.tip_wrench.map_or([f64::NAN; 3], |s| {
            [s.value.fx_n, s.value.fy_n, s.value.m_nm]
        });
        col("tip_fx", tip[0]);
        col("tip_fy", tip[1]);
        col("tip_m", tip[2]);
        let strips = self
            .stress_rate_v
            .map_or([f64::NAN; N_STRESS_STRIPS], |s| s.value);
        for (name, v) in ["sr1", "sr2", "sr3", "sr4"].into_iter().zip(strips) {
            col(name, v);
        }
        col(
            "accel",
            self.skin_acceleration_m_s2.map_or(f64::NAN, |s| s.value),
        );
    }
}

/// The typed snapshot of everything sensed at one control tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Percepts {
    /// Control-tick time at which this snapshot was assembled.
    pub time_ns: Nanos,
    /// The tool frame's pose and the jaw opening.
    pub tool: Option<Stamped<ToolState>>,
    /// Wrist force/torque, in the tool frame, acting on the hand from the world.
    pub wrist: Option<Stamped<Wrench>>,
    /// Per finger: index 0 is the finger on the tool's +y side, 1 on the −y side.
    pub fingers: [FingerPercepts; N_FINGERS],
    /// The stereo tracker's latest frame: each feature's pixel in each camera, with
    /// the calibration.
    pub vision: Option<Stamped<VisionFrame>>,
}

impl Percepts {
    /// Every trace column of the snapshot, in the trace's order (a channel the plant
    /// lacks is NaN). Units: m, rad, N, N·m, V, m/s²; `tip_*` in the fingertip frame.
    pub fn columns(&self, out: &mut dyn FnMut(Column, f64)) {
        let tool = self.tool.map(|t| t.value);
        let position = tool.map_or(Vector3::repeat(f64::NAN), |t| t.position_m());
        for (name, x) in ["tool_x", "tool_y", "tool_z"]
            .into_iter()
            .zip(position.iter())
        {
            out(Column::named(name), *x);
        }
        out(
            Column::named("tool_yaw"),
            tool.map_or(f64::NAN, |t| t.yaw_rad()),
        );
        out(
            Column::named("opening"),
            tool.map_or(f64::NAN, |t| t.opening_m),
        );
        let wrist = self.wrist.map_or(f64::NAN, |w| w.value.force_n.norm());
        out(Column::named("wrist_force"), wrist);
        for (i, finger) in self.fingers.iter().enumerate() {
            finger.columns(i, out);
        }
        let vision = self.vision.map(|s| s.value);
        let triangulated = [
            (
                Feature::Setpoint,
                [
                    "vision_setpoint_x",
                    "vision_setpoint_y",
                    "vision_setpoint_z",
                ],
            ),
            (
                Feature::GraspPoint,
                ["vision_grasp_x", "vision_grasp_y", "vision_grasp_z"],
            ),
        ];
        for (feature, names) in triangulated {
            let p = vision
                .and_then(|v| v.triangulate(feature))
                .map_or(Vector3::repeat(f64::NAN), |p| p.coords);
            for (name, x) in names.into_iter().zip(p.iter()) {
                out(Column::named(name), *x);
            }
        }
    }

    /// Largest force magnitude any force-sensing channel reports now, N
    /// (`None` if the plant senses no force at all).
    pub fn largest_force_n(&self) -> Option<f64> {
        let wrist = self.wrist.map(|w| w.value.force_n.norm());
        let fingers = self
            .fingers
            .iter()
            .filter_map(|f| f.contact_force_n.map(|s| s.value.abs()));
        wrist.into_iter().chain(fingers).reduce(f64::max)
    }
}
