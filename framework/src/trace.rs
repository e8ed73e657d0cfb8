//! The trace: one row per control tick with time, phase, events, command, a summary of
//! the percepts and the plant's ground truth, for metrics, plots and replay. Written as
//! CSV or JSON Lines.

use std::io::{self, Write};

use nalgebra::Vector3;

use crate::command::{AxisVector, ModeKind};
use crate::event_kind::EventSet;
use crate::node::Status;
use crate::percepts::{N_FINGERS, N_STRESS_STRIPS, Percepts};
use crate::plant::GroundTruth;
use crate::time::{Nanos, nanos_to_seconds};

/// The percepts a trace keeps. Missing channels are NaN (empty in CSV, null in JSON).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerceptSummary {
    /// Sensed tool position in the base frame, m.
    pub tool_position_m: Vector3<f64>,
    /// Sensed tool yaw (rotation about base z), rad.
    pub tool_yaw_rad: f64,
    /// Sensed jaw opening, m.
    pub opening_m: f64,
    /// Magnitude of the sensed wrist force, N.
    pub wrist_force_n: f64,
    /// Sensed normal force per finger, N.
    pub finger_force_n: [f64; N_FINGERS],
    /// Total force of each finger's tactile frame, N.
    pub tactile_force_n: [f64; N_FINGERS],
    /// Each fingertip sensor's `[fx, fy, m]` (N, N, N·m).
    pub tip_wrench: [[f64; 3]; N_FINGERS],
    /// Each finger's stress-rate strips, V.
    pub stress_rate_v: [[f64; N_STRESS_STRIPS]; N_FINGERS],
    /// Each finger's skin accelerometer, m/s².
    pub skin_acceleration_m_s2: [f64; N_FINGERS],
}

impl PerceptSummary {
    /// Summarises a snapshot.
    pub fn of(p: &Percepts) -> Self {
        let tool = p.tool.map(|t| t.value);
        PerceptSummary {
            tool_position_m: tool.map_or(Vector3::repeat(f64::NAN), |t| {
                t.pose_in_base.translation.vector
            }),
            tool_yaw_rad: tool.map_or(f64::NAN, |t| t.pose_in_base.rotation.euler_angles().2),
            opening_m: tool.map_or(f64::NAN, |t| t.opening_m),
            wrist_force_n: p.wrist.map_or(f64::NAN, |w| w.value.force_n.norm()),
            finger_force_n: std::array::from_fn(|i| {
                p.fingers[i].contact_force_n.map_or(f64::NAN, |s| s.value)
            }),
            tactile_force_n: std::array::from_fn(|i| {
                p.fingers[i]
                    .tactile
                    .map_or(f64::NAN, |s| s.value.total_force_n())
            }),
            tip_wrench: std::array::from_fn(|i| {
                p.fingers[i].tip_wrench.map_or([f64::NAN; 3], |s| {
                    [s.value.fx_n, s.value.fy_n, s.value.m_nm]
                })
            }),
            stress_rate_v: std::array::from_fn(|i| {
                p.fingers[i]
                    .stress_rate_v
                    .map_or([f64::NAN; N_STRESS_STRIPS], |s| s.value)
            }),
            skin_acceleration_m_s2: std::array::from_fn(|i| {
                p.fingers[i]
                    .skin_acceleration_m_s2
                    .map_or(f64::NAN, |s| s.value)
            }),
        }
    }
}

/// One control tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceRow {
    /// Tick time.
    pub time_ns: Nanos,
    /// Index of the root phase machine's active phase.
    pub phase: Option<u16>,
    /// Events that fired.
    pub events: EventSet,
    /// What the root node reported.
    pub status: Status,
    /// The command sent to the plant.
    pub command: AxisVector,
    /// Its control mode.
    pub mode: ModeKind,
    /// Everything that was sensed (the CSV and JSON Lines keep a [`PerceptSummary`]).
    pub percepts: Percepts,
    /// What was true.
    pub truth: GroundTruth,
}

/// Every tick of one run. Rows are stored in a buffer sized at start-up for the whole
/// run, so recording never allocates.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// Names of the root's phases, indexed by [`TraceRow::phase`].
    pub phase_names: Vec<String>,
    rows: Vec<TraceRow>,
}

impl Trace {
    /// A trace with room for `ticks` rows.
    pub fn with_capacity(phase_names: Vec<String>, ticks: usize) -> Self {
        Trace {
            phase_names,
            rows: Vec::with_capacity(ticks),
        }
    }

    /// Appends a row (dropped, never reallocating, if the buffer is full).
    pub fn record(&mut self, row: TraceRow) {
        if self.rows.len() < self.rows.capacity() {
            self.rows.push(row);
        }
    }

    /// The rows so far.
    pub fn rows(&self) -> &[TraceRow] {
        &self.rows
    }

    /// The name of a row's phase ("" if none).
    pub fn phase_name(&self, row: &TraceRow) -> &str {
        row.phase
            .and_then(|i| self.phase_names.get(i as usize))
            .map_or("", String::as_str)
    }

    /// Writes the trace as CSV with a header row.
    pub fn write_csv(&self, mut out: impl Write) -> io::Result<()> {
        writeln!(out, "{}", CSV_HEADER.join(","))?;
        for row in &self.rows {
            let fields = self.fields(row);
            let mut line = String::new();
            for (i, f) in fields.iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                match f {
                    Field::Num(x) if x.is_finite() => line.push_str(&format!("{x}")),
                    Field::Num(_) => {}
                    Field::Text(t) => line.push_str(t),
                }
            }
            writeln!(out, "{line}")?;
        }
        Ok(())
    }

    /// Writes the trace as JSON Lines: one object per tick with the CSV's keys
    /// (`events` as an array of names, missing numbers as null).
    pub fn write_jsonl(&self, mut out: impl Write) -> io::Result<()> {
        for row in &self.rows {
            let mut obj = serde_json::Map::new();
            for (key, f) in CSV_HEADER.iter().zip(self.fields(row)) {
                let value = match f {
                    Field::Num(x) => serde_json::Number::from_f64(x)
                        .map_or(serde_json::Value::Null, serde_json::Value::Number),
                    Field::Text(t) if *key == "events" => serde_json::Value::Array(
                        t.split(' ')
                            .filter(|s| !s.is_empty())
                            .map(|s| s.into())
                            .collect(),
                    ),
                    Field::Text(t) => t.into(),
                };
                obj.insert((*key).to_owned(), value);
            }
            serde_json::to_writer(&mut out, &obj)?;
            writeln!(out)?;
        }
        Ok(())
    }

    fn fields(&self, row: &TraceRow) -> Vec<Field> {
        let p = &PerceptSummary::of(&row.percepts);
        let t = &row.truth;
        let (obj_pos, obj_yaw) = t
            .object_pose_in_base
            .map_or((Vector3::repeat(f64::NAN), f64::NAN), |pose| {
                (pose.translation.vector, pose.rotation.euler_angles().2)
            });
        let events = row
            .events
            .iter()
            .map(|e| e.name())
            .collect::<Vec<_>>()
            .join(" ");
        let mut f = vec![
            Field::Num(nanos_to_seconds(row.time_ns)),
            Field::Text(self.phase_name(row).to_owned()),
            Field::Text(events),
            Field::Text(row.status.name().to_owned()),
        ];
        f.extend(row.command.iter().map(|&x| Field::Num(x)));
        f.push(Field::Text(row.mode.name().to_owned()));
        f.extend(p.tool_position_m.iter().map(|&x| Field::Num(x)));
        f.extend([p.tool_yaw_rad, p.opening_m, p.wrist_force_n].map(Field::Num));
        f.extend(p.finger_force_n.map(Field::Num));
        f.extend(obj_pos.iter().map(|&x| Field::Num(x)));
        f.push(Field::Num(obj_yaw));
        f.extend(t.contact_force_n.map(Field::Num));
        f.extend(t.force_on_object_n.iter().map(|&x| Field::Num(x)));
        f.extend(t.torque_on_object_nm.iter().map(|&x| Field::Num(x)));
        for i in 0..N_FINGERS {
            f.push(Field::Num(p.tactile_force_n[i]));
            f.extend(p.tip_wrench[i].map(Field::Num));
            f.extend(p.stress_rate_v[i].map(Field::Num));
            f.push(Field::Num(p.skin_acceleration_m_s2[i]));
            let contact = t.contact_point[i];
            f.push(Field::Num(
                contact.map_or(f64::NAN, |c| c.angle_rad * c.surface_radius_m),
            ));
            f.push(Field::Num(
                contact.map_or(f64::NAN, |c| c.tangential_force_n),
            ));
        }
        f
    }
}

enum Field {
    Num(f64),
    Text(String),
}

/// Column names of the CSV trace (and keys of the JSON Lines trace), in order. Units:
/// seconds, metres, radians, newtons, newton-metres, volts; `cmd_*` in the tool frame,
/// `true_*` and `object_*` from the simulation's ground truth in the base frame,
/// `finger*_tip_*` in the fingertip frame, `finger*_sr*` the stress-rate strips,
/// `true_finger*_arc` the contact centre's distance along the fingertip surface from θ = 0.
pub const CSV_HEADER: [&str; 54] = [
    "t_s",
    "phase",
    "events",
    "status",
    "cmd_vx",
    "cmd_vy",
    "cmd_vz",
    "cmd_wx",
    "cmd_wy",
    "cmd_wz",
    "cmd_grip",
    "mode",
    "tool_x",
    "tool_y",
    "tool_z",
    "tool_yaw",
    "opening",
    "wrist_force",
    "finger0_force",
    "finger1_force",
    "object_x",
    "object_y",
    "object_z",
    "object_yaw",
    "true_finger0_force",
    "true_finger1_force",
    "object_fx",
    "object_fy",
    "object_fz",
    "object_tx",
    "object_ty",
    "object_tz",
    "finger0_tactile_force",
    "finger0_tip_fx",
    "finger0_tip_fy",
    "finger0_tip_m",
    "finger0_sr1",
    "finger0_sr2",
    "finger0_sr3",
    "finger0_sr4",
    "finger0_accel",
    "true_finger0_arc",
    "true_finger0_shear",
    "finger1_tactile_force",
    "finger1_tip_fx",
    "finger1_tip_fy",
    "finger1_tip_m",
    "finger1_sr1",
    "finger1_sr2",
    "finger1_sr3",
    "finger1_sr4",
    "finger1_accel",
    "true_finger1_arc",
    "true_finger1_shear",
];
