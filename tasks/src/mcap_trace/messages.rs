//! deft's own message types, one per signal group of a [`TraceRow`], each built from
//! one row. Numbers are SI; a value the plant did not sense (or has not sensed yet) is
//! `null`, as in the JSON Lines trace.

use serde::Serialize;

use deft_framework::percepts::{N_FINGERS, N_STRESS_STRIPS, TACTILE_COLS, TACTILE_ROWS};
use deft_framework::store::StoredValue;
use deft_framework::trace::{Trace, TraceRow};

use super::foxglove::{Pose, Quaternion, Time, Vector3};

/// The plot-friendly parts of the tool state that the tool pose leaves implicit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ToolStateMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Yaw of the tool frame about base z, rad.
    pub yaw_rad: f64,
    /// Distance between the fingertips' contact surfaces, m.
    pub opening_m: f64,
}

impl ToolStateMessage {
    /// The row's tool state, if the tool was sensed.
    pub fn from_row(row: &TraceRow) -> Option<Self> {
        let tool = row.percepts.tool?.value;
        Some(ToolStateMessage {
            timestamp: Time::from_nanos(row.time_ns),
            yaw_rad: tool.yaw_rad(),
            opening_m: tool.opening_m,
        })
    }
}

/// The command sent to the plant, with its mode and the root node's status.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CommandMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Tool-frame velocity along x, m/s.
    pub vx_m_s: f64,
    /// Tool-frame velocity along y (the jaw axis), m/s.
    pub vy_m_s: f64,
    /// Tool-frame velocity along z (the approach axis), m/s.
    pub vz_m_s: f64,
    /// Angular velocity about tool x, rad/s.
    pub wx_rad_s: f64,
    /// Angular velocity about tool y, rad/s.
    pub wy_rad_s: f64,
    /// Angular velocity about tool z, rad/s.
    pub wz_rad_s: f64,
    /// Opening rate of the gripper, m/s (positive opens).
    pub grip_m_s: f64,
    /// The control mode's name.
    pub mode: &'static str,
    /// What the root node reported (`running`, `done`, `failed`).
    pub status: &'static str,
}

impl CommandMessage {
    /// The row's command.
    pub fn from_row(row: &TraceRow) -> Self {
        let c = row.command;
        CommandMessage {
            timestamp: Time::from_nanos(row.time_ns),
            vx_m_s: c[0],
            vy_m_s: c[1],
            vz_m_s: c[2],
            wx_rad_s: c[3],
            wy_rad_s: c[4],
            wz_rad_s: c[5],
            grip_m_s: c[6],
            mode: row.mode.name(),
            status: row.status.name(),
        }
    }
}

/// A fingertip's planar force/torque reading, fingertip frame (x along the outward
/// normal at θ = 0, y along increasing θ).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TipWrench {
    /// Force along x, N.
    pub fx_n: f64,
    /// Force along y, N.
    pub fy_n: f64,
    /// Moment about the cylinder axis, N·m.
    pub m_nm: f64,
}

/// What one finger's force channels read.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FingerForce {
    /// Normal contact force, N.
    pub contact_force_n: Option<f64>,
    /// Sum of the tactile array's taxel forces, N.
    pub tactile_force_n: Option<f64>,
    /// The fingertip force/torque sensor.
    pub tip_wrench: Option<TipWrench>,
}

/// Every finger's force channels (index 0: the finger on the tool's +y side).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FingerForcesMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Per finger.
    pub fingers: [FingerForce; N_FINGERS],
}

impl FingerForcesMessage {
    /// The row's finger forces.
    pub fn from_row(row: &TraceRow) -> Self {
        FingerForcesMessage {
            timestamp: Time::from_nanos(row.time_ns),
            fingers: row.percepts.fingers.map(|f| FingerForce {
                contact_force_n: f.contact_force_n.map(|s| s.value),
                tactile_force_n: f.tactile.map(|s| s.value.total_force_n()),
                tip_wrench: f.tip_wrench.map(|s| TipWrench {
                    fx_n: s.value.fx_n,
                    fy_n: s.value.fy_n,
                    m_nm: s.value.m_nm,
                }),
            }),
        }
    }
}

/// One finger's latest tactile frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TactileFinger {
    /// Whether the frame arrived on this tick (false: the last one, held).
    pub fresh: bool,
    /// When the array took the frame.
    pub sampled: Time,
    /// Calibrated pressure per taxel, Pa: row `i` around the circumference, column `j`
    /// along the fingertip's axis.
    pub pressure_pa: [[f64; TACTILE_COLS]; TACTILE_ROWS],
    /// Centre-to-centre taxel spacing, m.
    pub pitch_m: f64,
    /// Radius of the surface the taxels lie on, m.
    pub radius_m: f64,
    /// Sensing area of one taxel, m².
    pub taxel_area_m2: f64,
}

/// Every finger's tactile frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TactileMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Per finger (`null` for a finger without an array).
    pub fingers: [Option<TactileFinger>; N_FINGERS],
}

impl TactileMessage {
    /// The row's tactile frames, if some finger's frame arrived on it: a held frame
    /// repeats the last one (at 25–30 Hz against a 500 Hz control tick), so it is written
    /// once, on arrival, which keeps the file a tenth of the size.
    pub fn from_row(row: &TraceRow) -> Option<Self> {
        let fingers = &row.percepts.fingers;
        if !fingers.iter().any(|f| f.tactile.is_some_and(|s| s.fresh)) {
            return None;
        }
        Some(TactileMessage {
            timestamp: Time::from_nanos(row.time_ns),
            fingers: fingers.map(|f| {
                f.tactile.map(|s| TactileFinger {
                    fresh: s.fresh,
                    sampled: Time::from_nanos(s.sampled_ns),
                    pressure_pa: s.value.pressure_pa,
                    pitch_m: s.value.pitch_m,
                    radius_m: s.value.radius_m,
                    taxel_area_m2: s.value.taxel_area_m2,
                })
            }),
        })
    }
}

/// One finger's dynamic sensors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StressRateFinger {
    /// The stress-rate strips' filtered outputs, V (strip 0 at the most negative arc).
    pub strips_v: Option<[f64; N_STRESS_STRIPS]>,
    /// Skin accelerometer output along the surface normal, m/s².
    pub skin_acceleration_m_s2: Option<f64>,
}

/// Every finger's stress-rate strips and skin accelerometer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StressRateMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Per finger.
    pub fingers: [StressRateFinger; N_FINGERS],
}

impl StressRateMessage {
    /// The row's stress-rate strips and accelerometers.
    pub fn from_row(row: &TraceRow) -> Self {
        StressRateMessage {
            timestamp: Time::from_nanos(row.time_ns),
            fingers: row.percepts.fingers.map(|f| StressRateFinger {
                strips_v: f.stress_rate_v.map(|s| s.value),
                skin_acceleration_m_s2: f.skin_acceleration_m_s2.map(|s| s.value),
            }),
        }
    }
}

/// The wrist force/torque sensor: the wrench on the hand from the world, tool frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WristMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Force, N.
    pub force_n: Option<Vector3>,
    /// Torque, N·m.
    pub torque_nm: Option<Vector3>,
    /// Magnitude of the force, N (the trace's `wrist_force`).
    pub force_magnitude_n: Option<f64>,
}

impl WristMessage {
    /// The row's wrist wrench.
    pub fn from_row(row: &TraceRow) -> Self {
        let wrist = row.percepts.wrist.map(|s| s.value);
        WristMessage {
            timestamp: Time::from_nanos(row.time_ns),
            force_n: wrist.map(|w| w.force_n.into()),
            torque_nm: wrist.map(|w| w.torque_nm.into()),
            force_magnitude_n: wrist.map(|w| w.force_n.norm()),
        }
    }
}

/// The events that fired on one tick.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventsMessage {
    /// Tick time.
    pub timestamp: Time,
    /// Their names, in the order they fired.
    pub events: Vec<&'static str>,
}

impl EventsMessage {
    /// The row's events, if any fired.
    pub fn from_row(row: &TraceRow) -> Option<Self> {
        (!row.events.is_empty()).then(|| EventsMessage {
            timestamp: Time::from_nanos(row.time_ns),
            events: row.events.iter().map(|e| e.name()).collect(),
        })
    }
}

/// The root phase machine's phase, from this tick on.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhaseMessage {
    /// Tick time.
    pub timestamp: Time,
    /// The phase's index in the channel's `phase_names` metadata.
    pub index: Option<u16>,
    /// The phase's name ("" when no phase is active).
    pub name: String,
}

impl PhaseMessage {
    /// `row`'s phase, if it is the first row (`before` is `None`) or its phase differs
    /// from the phase of the row before (`before`).
    pub fn from_row(trace: &Trace, row: &TraceRow, before: Option<Option<u16>>) -> Option<Self> {
        let changed = before.is_none_or(|phase| phase != row.phase);
        changed.then(|| PhaseMessage {
            timestamp: Time::from_nanos(row.time_ns),
            index: row.phase,
            name: trace.phase_name(row).to_owned(),
        })
    }
}

/// One stored value.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StoredEntry {
    /// The value's name in the task.
    pub name: String,
    /// What it is: `scalar`, `angle`, `point` or `pose`.
    pub kind: &'static str,
    /// A scalar (in its quantity's SI unit) or an angle (rad).
    pub number: Option<f64>,
    /// A point's or a pose's position, base frame, m.
    pub position: Option<Vector3>,
    /// A pose's orientation, base frame.
    pub orientation: Option<Quaternion>,
}

impl StoredEntry {
    fn new(name: &str, value: StoredValue) -> Self {
        let (kind, orientation) = match value {
            StoredValue::Scalar(_) => ("scalar", None),
            StoredValue::Angle(_) => ("angle", None),
            StoredValue::Point(_) => ("point", None),
            StoredValue::Pose(pose) => ("pose", Some(pose.rotation.into())),
        };
        StoredEntry {
            name: name.to_owned(),
            kind,
            number: value.number(),
            position: value.point().map(Vector3::from),
            orientation,
        }
    }
}

/// The values the task stored on one tick.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StoredMessage {
    /// Tick time.
    pub timestamp: Time,
    /// The values, in the order they were written.
    pub values: Vec<StoredEntry>,
}

impl StoredMessage {
    /// The row's stored values, if any were written.
    pub fn from_row(trace: &Trace, row: &TraceRow) -> Option<Self> {
        (!row.writes.is_empty()).then(|| StoredMessage {
            timestamp: Time::from_nanos(row.time_ns),
            values: (row.writes.iter())
                .map(|(slot, value)| {
                    let name = trace.stored_names.get(usize::from(slot.0));
                    StoredEntry::new(name.map_or("?", String::as_str), *value)
                })
                .collect(),
        })
    }
}

/// Where the object truly touches one fingertip.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrueContact {
    /// Angle θ of the contact centre from the fingertip's θ = 0 line, rad.
    pub angle_rad: f64,
    /// Its distance along the contact surface from θ = 0, m (the trace's `arc`).
    pub arc_m: f64,
    /// Radius of the fingertip's contact surface, m.
    pub surface_radius_m: f64,
    /// Position along the fingertip axis, m.
    pub axial_m: f64,
    /// Shear force along increasing θ, N.
    pub tangential_force_n: f64,
}

/// One finger's true contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrueFinger {
    /// True normal contact force, N.
    pub force_n: f64,
    /// Where the object touches it (`null` out of contact or when not modelled).
    pub contact: Option<TrueContact>,
}

/// The simulation's truth on one tick (never seen by the task).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroundTruthMessage {
    /// Tick time.
    pub timestamp: Time,
    /// The object's true pose, base frame.
    pub object_pose: Option<Pose>,
    /// Its yaw about base z, rad.
    pub object_yaw_rad: Option<f64>,
    /// Net force the hand applies to the object, base frame, N.
    pub force_on_object_n: Vector3,
    /// Net torque the hand applies to the object about its origin, base frame, N·m.
    pub torque_on_object_nm: Vector3,
    /// Per finger.
    pub fingers: [TrueFinger; N_FINGERS],
    /// Net force the surroundings (table, slot, frame) apply to the object, base frame, N.
    pub environment_force_n: Vector3,
    /// What a probe's force sensor reads, base frame, N.
    pub probe_force_n: Option<Vector3>,
    /// The object's pose as the external tracker measures it, base frame.
    pub tracked_object_pose: Option<Pose>,
    /// The tracked pose's yaw about base z, rad.
    pub tracked_object_yaw_rad: Option<f64>,
}

impl GroundTruthMessage {
    /// The row's truth.
    pub fn from_row(row: &TraceRow) -> Self {
        let truth = &row.truth;
        let yaw = |pose: nalgebra::Isometry3<f64>| pose.rotation.euler_angles().2;
        let fingers = std::array::from_fn(|i| TrueFinger {
            force_n: truth.contact_force_n[i],
            contact: truth.contact_point[i].map(|c| TrueContact {
                angle_rad: c.angle_rad,
                arc_m: c.angle_rad * c.surface_radius_m,
                surface_radius_m: c.surface_radius_m,
                axial_m: c.axial_m,
                tangential_force_n: c.tangential_force_n,
            }),
        });
        GroundTruthMessage {
            timestamp: Time::from_nanos(row.time_ns),
            object_pose: truth.object_pose_in_base.map(Pose::from),
            object_yaw_rad: truth.object_pose_in_base.map(yaw),
            force_on_object_n: truth.force_on_object_n.into(),
            torque_on_object_nm: truth.torque_on_object_nm.into(),
            fingers,
            environment_force_n: truth.environment_force_n.into(),
            probe_force_n: truth.probe_force_n.map(Vector3::from),
            tracked_object_pose: truth.tracked_object_pose_in_base.map(Pose::from),
            tracked_object_yaw_rad: truth.tracked_object_pose_in_base.map(yaw),
        }
    }
}
