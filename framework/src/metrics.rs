//! Quantities measured from a run's trace, for expectations and thesis rows.

use serde::Serialize;

use crate::plant::GroundTruth;
use crate::time::nanos_to_seconds;
use crate::trace::{Trace, TraceRow};
use crate::trace_sink::TraceSink;

/// When a phase was entered.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhaseEntry {
    /// The phase's name.
    pub phase: String,
    /// Simulated time of entry, s.
    pub time_s: f64,
}

/// The measured quantities of one run (all from ground truth unless named `sensed`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Metrics {
    /// Simulated time of the last tick, s.
    pub end_time_s: f64,
    /// Phases in the order entered, with entry times.
    pub phases: Vec<PhaseEntry>,
    /// Largest magnitude of the net force the hand applied to the object, N.
    pub peak_object_force_n: f64,
    /// Largest magnitude of the net torque the hand applied to the object, N·m.
    pub peak_object_torque_nm: f64,
    /// Largest mean of the two fingers' true normal forces, N.
    pub peak_grasp_force_n: f64,
    /// Mean of the two fingers' true normal forces at the last tick, N.
    pub final_grasp_force_n: f64,
    /// Height the object rose between the first and last tick, m (0 without object).
    pub object_lift_m: f64,
    /// Object yaw at the last tick, degrees (NaN without object).
    pub final_object_yaw_deg: f64,
}

impl Metrics {
    /// Measures a trace (the same as feeding its rows to a [`MetricsMeter`]).
    pub fn of(trace: &Trace) -> Metrics {
        let mut meter = MetricsMeter::default();
        for row in trace.rows() {
            meter.record(trace, row);
        }
        meter.finish(trace)
    }

    /// Time the phase `name` was first entered, s.
    pub fn phase_entered_s(&self, name: &str) -> Option<f64> {
        self.phases
            .iter()
            .find(|p| p.phase == name)
            .map(|p| p.time_s)
    }
}

/// [`Metrics`] computed as the run goes: fed each row (it is a [`TraceSink`]), it keeps
/// the peaks, the phase entries, the first row's object pose and the last row's values,
/// never the rows, and gives the same numbers as [`Metrics::of`] on the whole trace.
#[derive(Clone, Debug, Default)]
pub struct MetricsMeter {
    metrics: Metrics,
    last_phase: Option<u16>,
    first_object: Option<Option<nalgebra::Isometry3<f64>>>,
    last_truth: Option<GroundTruth>,
}

impl MetricsMeter {
    /// The metrics of the rows recorded so far; `trace` gives the up direction.
    pub fn finish(&self, trace: &Trace) -> Metrics {
        let mut m = Metrics {
            final_object_yaw_deg: f64::NAN,
            ..self.metrics.clone()
        };
        if let (Some(first), Some(t)) = (self.first_object, &self.last_truth) {
            m.final_grasp_force_n =
                t.contact_force_n.iter().sum::<f64>() / t.contact_force_n.len() as f64;
            if let (Some(a), Some(b)) = (first, t.object_pose_in_base) {
                m.object_lift_m =
                    (b.translation.vector - a.translation.vector).dot(&trace.up_in_base);
                m.final_object_yaw_deg = b.rotation.euler_angles().2.to_degrees();
            }
        }
        m
    }
}

impl TraceSink for MetricsMeter {
    fn record(&mut self, trace: &Trace, row: &TraceRow) {
        let m = &mut self.metrics;
        if row.phase != self.last_phase && row.phase.is_some() {
            m.phases.push(PhaseEntry {
                phase: trace.phase_name(row).to_owned(),
                time_s: nanos_to_seconds(row.time_ns),
            });
        }
        self.last_phase = row.phase;
        let t = &row.truth;
        let grasp = t.contact_force_n.iter().sum::<f64>() / t.contact_force_n.len() as f64;
        m.peak_object_force_n = m.peak_object_force_n.max(t.force_on_object_n.norm());
        m.peak_object_torque_nm = m.peak_object_torque_nm.max(t.torque_on_object_nm.norm());
        m.peak_grasp_force_n = m.peak_grasp_force_n.max(grasp);
        m.end_time_s = nanos_to_seconds(row.time_ns);
        self.first_object.get_or_insert(t.object_pose_in_base);
        self.last_truth = Some(*t);
    }
}
