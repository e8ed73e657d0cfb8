//! The command against the measured motion: each commanded axis of the tool frame
//! beside the velocity the tool's sensed pose shows on that axis (its pose differenced
//! between ticks and turned into the tool frame), and the grip rate beside the change
//! of the sensed opening.

use deft_framework::{Axis, Trace};
use nalgebra::Vector3;

use super::chart::{Chart, Curve};
use crate::measure::time_s;

/// Which chart an axis goes on, by unit.
const LINEAR: [Axis; 4] = [Axis::Vx, Axis::Vy, Axis::Vz, Axis::Grip];
const ANGULAR: [Axis; 3] = [Axis::Wx, Axis::Wy, Axis::Wz];

/// The charts of every axis the task commanded (linear in m/s, angular in rad/s), or
/// none when the run commanded nothing or sensed no tool pose.
pub fn charts(trace: &Trace) -> Vec<Chart> {
    let measured = measured_twists(trace);
    if measured.is_empty() {
        return Vec::new();
    }
    [
        (&LINEAR[..], "velocity (m/s)"),
        (&ANGULAR[..], "angular velocity (rad/s)"),
    ]
    .into_iter()
    .filter_map(|(axes, unit)| chart(trace, &measured, axes, unit))
    .collect()
}

fn chart(trace: &Trace, measured: &[[f64; 7]], axes: &[Axis], unit: &str) -> Option<Chart> {
    let rows = trace.rows();
    let mut curves = Vec::new();
    for &axis in axes {
        let i = axis as usize;
        if rows.iter().all(|r| r.command[i] == 0.0) {
            continue;
        }
        let name = axis.name();
        curves.push(Curve {
            label: format!("command {name}"),
            points: rows.iter().map(|r| (time_s(r), r.command[i])).collect(),
            right: false,
        });
        let what = if axis == Axis::Grip {
            "measured d(opening)/dt".to_owned()
        } else {
            format!("measured {name}")
        };
        curves.push(Curve {
            label: what,
            points: (rows.iter().zip(measured))
                .map(|(r, m)| (time_s(r), m[i]))
                .collect(),
            right: false,
        });
    }
    (!curves.is_empty()).then(|| Chart {
        title: "command and measured motion (tool frame)".into(),
        x_label: "time (s)".into(),
        y_label: unit.into(),
        y_right_label: String::new(),
        curves,
        marks: Vec::new(),
        points: false,
    })
}

/// The sensed tool motion on each command axis, per row (NaN without two fresh poses):
/// the backward difference of the sensed pose, in the tool frame of the later one.
fn measured_twists(trace: &Trace) -> Vec<[f64; 7]> {
    let rows = trace.rows();
    if rows.iter().all(|r| r.percepts.tool.is_none()) {
        return Vec::new();
    }
    let mut out = vec![[f64::NAN; 7]; rows.len()];
    for i in 1..rows.len() {
        let (Some(a), Some(b)) = (rows[i - 1].percepts.tool, rows[i].percepts.tool) else {
            continue;
        };
        let dt = time_s(&rows[i]) - time_s(&rows[i - 1]);
        if dt <= 0.0 {
            continue;
        }
        let (pa, pb) = (a.value.pose_in_base, b.value.pose_in_base);
        let v_in_tool =
            pb.rotation.inverse() * ((pb.translation.vector - pa.translation.vector) / dt);
        let w_in_tool: Vector3<f64> = (pa.rotation.inverse() * pb.rotation).scaled_axis() / dt;
        let grip = (b.value.opening_m - a.value.opening_m) / dt;
        out[i] = [
            v_in_tool.x,
            v_in_tool.y,
            v_in_tool.z,
            w_in_tool.x,
            w_in_tool.y,
            w_in_tool.z,
            grip,
        ];
    }
    out
}
