//! Every metric a scenario can name, measured as the run goes: a [`MetricMeter`] is fed
//! each row the moment the runner records it and keeps only running sums, peaks and
//! first times (the probe loop alone keeps a compact record per probe reading, see
//! [`ProbeRecorder`]), so a scenario's expectations and thesis rows are judged without
//! the trace's rows and a run's memory does not grow with its length.
//!
//! The batch functions of [`super::signals`], [`super::slip`], [`super::localization`]
//! and [`super::stiffness`] feed these meters whole rows: each metric is computed in
//! one place, whether the rows are streamed or kept.

use deft_framework::{EventKind, Metrics, Trace, TraceRow};

use super::angle::{tool_to_faces_angle_deg, tool_to_object_angle_deg};
use super::calibration::CalibrationMeter;
use super::localization::{ErrorMeter, Window};
use super::signals::{self, SignalMeter, Windows};
use super::slip::SlipMeter;
use super::stiffness::{LoopQuantity, ProbeRecorder};
use super::window::{PhaseWindow, in_phase};
use crate::spec::{AngleAtPhaseSpec, MetricSpec, SignalWindowSpec};

/// One metric being measured.
#[derive(Clone, Debug)]
pub enum MetricMeter {
    /// One of [`Metrics`], which the run measures anyway.
    FromMetrics(MetricSpec),
    /// A statistic of a sensor signal.
    Signal(Box<SignalMeter>, signals::Statistic),
    /// The true normal force (largest finger) on the first row an event fired.
    AtEvent {
        /// The event.
        kind: EventKind,
        /// The force, N, once the event fired.
        force_n: Option<f64>,
    },
    /// The incipient-slip lead of the stress-rate strips.
    SlipLead(Box<SlipMeter>),
    /// Peak |output| of some strips.
    StripPeak(Box<SlipMeter>, Vec<usize>),
    /// A localisation error statistic.
    Localization(ErrorMeter, super::localization::Statistic),
    /// A number of the probe's force–displacement loop.
    ProbeLoop {
        /// The run's probe readings.
        readings: ProbeRecorder,
        /// Which number.
        quantity: LoopQuantity,
        /// Readings before this time are not part of the loop, s.
        after_s: f64,
    },
    /// The largest finite value of a quantity in a window of phases, from a time on.
    PeakInWindow {
        /// Which rows are in the window.
        window: PhaseWindow,
        /// The quantity on a row.
        value: fn(&TraceRow) -> f64,
        /// The largest so far (NaN: none yet).
        peak: f64,
    },
    /// A quantity on the last row.
    Last {
        /// The quantity on a row.
        value: fn(&TraceRow) -> f64,
        /// Its value on the last row so far (NaN: none yet).
        last: f64,
    },
    /// |Object yaw| on the first row of a phase, degrees.
    YawAtPhase {
        /// The phase.
        phase: String,
        /// The yaw, once the phase was entered (NaN without an object pose).
        yaw_deg: Option<f64>,
    },
    /// The tool-to-object angle on the first row of a phase, degrees.
    AngleAtPhase {
        /// The phase and the object's face normal.
        spec: AngleAtPhaseSpec,
        /// The angle, once the phase was entered.
        angle_deg: Option<f64>,
    },
    /// The orientation calibration's least-squares fit (§4.3.2).
    Calibration(Box<CalibrationMeter>),
    /// One metric over another.
    Ratio(Box<MetricMeter>, Box<MetricMeter>),
}

impl MetricMeter {
    /// A meter of `m`; `ticks` is the most rows the run records (room reserved for the
    /// probe loop's readings, so recording allocates nothing).
    pub fn new(m: &MetricSpec, ticks: usize) -> MetricMeter {
        let signal = |channel, windows, statistic| {
            MetricMeter::Signal(Box::new(SignalMeter::new(channel, windows)), statistic)
        };
        use signals::Statistic as S;
        let free_motion = |w: &SignalWindowSpec, statistic| {
            signal(w.channel, Windows::settling(w.settle), statistic)
        };
        match m {
            MetricSpec::EndTime
            | MetricSpec::PhaseEntered(_)
            | MetricSpec::PeakObjectForce
            | MetricSpec::PeakObjectTorque
            | MetricSpec::PeakGraspForce
            | MetricSpec::FinalGraspForce
            | MetricSpec::ObjectLift
            | MetricSpec::FinalObjectYaw => MetricMeter::FromMetrics(m.clone()),
            MetricSpec::TrueForceAtEvent(e) => MetricMeter::AtEvent {
                kind: e.kind(),
                force_n: None,
            },
            MetricSpec::PeakTrueForce => signal(
                signals::Channel::TrueForce,
                Windows::settling(0.0),
                S::ContactPeak,
            ),
            MetricSpec::FreeMotionPeak(w) => free_motion(w, S::FreeMotionPeak),
            MetricSpec::FreeMotionRms(w) => free_motion(w, S::FreeMotionRms),
            MetricSpec::RestRms(w) => signal(
                w.channel,
                Windows {
                    rest_until_s: w.until,
                    ..Windows::settling(0.0)
                },
                S::RestRms,
            ),
            MetricSpec::ContactPeak(c) => signal(*c, Windows::settling(0.0), S::ContactPeak),
            MetricSpec::SignalToNoise(w) => free_motion(w, S::SignalToNoise),
            MetricSpec::SaturatedFraction(s) => signal(
                s.channel,
                Windows {
                    saturation_level: s.level,
                    ..Windows::settling(s.settle)
                },
                S::SaturatedFraction,
            ),
            MetricSpec::SlipLead(s) => {
                MetricMeter::SlipLead(Box::new(SlipMeter::new(&s.after_phase, s.threshold)))
            }
            MetricSpec::StripPeak(s) => MetricMeter::StripPeak(
                Box::new(SlipMeter::new(&s.after_phase, f64::INFINITY)),
                s.strips.iter().map(|&i| usize::from(i)).collect(),
            ),
            MetricSpec::LocalizationError(s) => {
                let window = Window {
                    after_s: s.after,
                    min_force_n: s.min_force,
                };
                MetricMeter::Localization(ErrorMeter::new(s.method, window), s.statistic)
            }
            MetricSpec::ProbeLoop(s) => MetricMeter::ProbeLoop {
                readings: ProbeRecorder::with_capacity(ticks),
                quantity: s.quantity,
                after_s: s.after,
            },
            MetricSpec::PeakEnvironmentForce(w) => MetricMeter::PeakInWindow {
                window: PhaseWindow::new(w),
                value: |r| r.truth.environment_force_n.norm(),
                peak: f64::NAN,
            },
            MetricSpec::PeakObjectYaw(w) => MetricMeter::PeakInWindow {
                window: PhaseWindow::new(w),
                value: |r| r.truth.object_pose_in_base.map_or(f64::NAN, abs_yaw_deg),
                peak: f64::NAN,
            },
            MetricSpec::PeakMountForce(w) => MetricMeter::PeakInWindow {
                window: PhaseWindow::new(w),
                value: |r| r.truth.mount_wrench.map_or(f64::NAN, |m| m.force_n.norm()),
                peak: f64::NAN,
            },
            MetricSpec::PeakMountTorque(w) => MetricMeter::PeakInWindow {
                window: PhaseWindow::new(w),
                value: |r| {
                    r.truth
                        .mount_wrench
                        .map_or(f64::NAN, |m| m.torque_nm.norm())
                },
                peak: f64::NAN,
            },
            MetricSpec::FinalSensedGraspForce => MetricMeter::Last {
                value: sensed_grasp_force_n,
                last: f64::NAN,
            },
            MetricSpec::FinalToolToObjectAngle => MetricMeter::Last {
                value: |r| tool_to_object_angle_deg(&r.truth),
                last: f64::NAN,
            },
            MetricSpec::ToolToObjectAngleAtPhase(spec) => MetricMeter::AngleAtPhase {
                spec: spec.clone(),
                angle_deg: None,
            },
            MetricSpec::AngleCalibration(spec) => {
                MetricMeter::Calibration(Box::new(CalibrationMeter::new(spec)))
            }
            MetricSpec::ObjectYawAtPhase(name) => MetricMeter::YawAtPhase {
                phase: name.clone(),
                yaw_deg: None,
            },
            MetricSpec::Ratio(a, b) => MetricMeter::Ratio(
                Box::new(MetricMeter::new(a, ticks)),
                Box::new(MetricMeter::new(b, ticks)),
            ),
        }
    }

    /// Takes a row, just recorded into `trace` (which gives the phase names).
    pub fn record(&mut self, trace: &Trace, r: &TraceRow) {
        match self {
            MetricMeter::FromMetrics(_) => {}
            MetricMeter::Signal(meter, _) => meter.record(r),
            MetricMeter::AtEvent { kind, force_n } => {
                if force_n.is_none() && r.events.contains(*kind) {
                    *force_n = Some(r.truth.contact_force_n.iter().copied().fold(0.0, f64::max));
                }
            }
            MetricMeter::SlipLead(meter) | MetricMeter::StripPeak(meter, _) => {
                meter.record(&trace.phase_names, r)
            }
            MetricMeter::Localization(meter, _) => meter.record(r),
            MetricMeter::ProbeLoop { readings, .. } => readings.record(r),
            MetricMeter::PeakInWindow {
                window,
                value,
                peak,
            } => {
                if window.contains(&trace.phase_names, r) {
                    let v = value(r);
                    if v.is_finite() {
                        *peak = if peak.is_nan() { v } else { peak.max(v) };
                    }
                }
            }
            MetricMeter::Last { value, last } => *last = value(r),
            MetricMeter::AngleAtPhase { spec, angle_deg } => {
                if angle_deg.is_none()
                    && in_phase(&trace.phase_names, r, &spec.phase)
                    && r.truth.contact_force_n.iter().all(|f| *f >= spec.min_force)
                {
                    *angle_deg = Some(tool_to_faces_angle_deg(&r.truth, spec.face_normal));
                }
            }
            MetricMeter::Calibration(meter) => meter.record(&trace.phase_names, r),
            MetricMeter::YawAtPhase { phase, yaw_deg } => {
                if yaw_deg.is_none() && in_phase(&trace.phase_names, r, phase) {
                    *yaw_deg = Some(r.truth.object_pose_in_base.map_or(f64::NAN, abs_yaw_deg));
                }
            }
            MetricMeter::Ratio(a, b) => {
                a.record(trace, r);
                b.record(trace, r);
            }
        }
    }

    /// Ends the run (a filtered signal counts the sample its filter still held).
    pub fn finish(&mut self) {
        match self {
            MetricMeter::Signal(meter, _) => meter.finish(),
            MetricMeter::Ratio(a, b) => {
                a.finish();
                b.finish();
            }
            _ => {}
        }
    }

    /// The metric's value after [`MetricMeter::finish`] (NaN if the run did not produce
    /// it); `metrics` are the run's [`Metrics`].
    pub fn value(&self, metrics: &Metrics) -> f64 {
        match self {
            MetricMeter::FromMetrics(m) => from_metrics(m, metrics),
            MetricMeter::Signal(meter, statistic) => meter.value(*statistic),
            MetricMeter::AtEvent { force_n, .. } => force_n.unwrap_or(f64::NAN),
            MetricMeter::SlipLead(meter) => meter.best_lead_s(),
            MetricMeter::StripPeak(meter, strips) => meter.strip_peak_v(strips),
            MetricMeter::Localization(meter, statistic) => meter.value(*statistic),
            MetricMeter::ProbeLoop {
                readings,
                quantity,
                after_s,
            } => readings.probe_loop(*quantity, *after_s),
            MetricMeter::PeakInWindow { peak, .. } => *peak,
            MetricMeter::Last { last, .. } => *last,
            MetricMeter::AngleAtPhase { angle_deg, .. } => angle_deg.unwrap_or(f64::NAN),
            MetricMeter::Calibration(meter) => meter.residual_sd_deg(),
            MetricMeter::YawAtPhase { yaw_deg, .. } => yaw_deg.unwrap_or(f64::NAN),
            MetricMeter::Ratio(a, b) => a.value(metrics) / b.value(metrics),
        }
    }
}

/// The value of one of [`Metrics`].
fn from_metrics(m: &MetricSpec, metrics: &Metrics) -> f64 {
    match m {
        MetricSpec::EndTime => metrics.end_time_s,
        MetricSpec::PhaseEntered(name) => metrics.phase_entered_s(name).unwrap_or(f64::NAN),
        MetricSpec::PeakObjectForce => metrics.peak_object_force_n,
        MetricSpec::PeakObjectTorque => metrics.peak_object_torque_nm,
        MetricSpec::PeakGraspForce => metrics.peak_grasp_force_n,
        MetricSpec::FinalGraspForce => metrics.final_grasp_force_n,
        MetricSpec::ObjectLift => metrics.object_lift_m,
        MetricSpec::FinalObjectYaw => metrics.final_object_yaw_deg,
        _ => f64::NAN,
    }
}

/// The mean of both fingers' sensed contact forces on a row, N (NaN if either is
/// missing).
fn sensed_grasp_force_n(r: &TraceRow) -> f64 {
    let [f0, f1] = r
        .percepts
        .fingers
        .map(|f| f.contact_force_n.map(|s| s.value));
    match (f0, f1) {
        (Some(f0), Some(f1)) => 0.5 * (f0 + f1),
        _ => f64::NAN,
    }
}

/// |Yaw| of an object pose about base z, degrees.
fn abs_yaw_deg(pose: nalgebra::Isometry3<f64>) -> f64 {
    pose.rotation.euler_angles().2.to_degrees().abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::angle::FaceNormal;
    use deft_framework::{AxisVector, EventSet, GroundTruth, ModeKind, Percepts, Status};
    use nalgebra::{Isometry3, UnitQuaternion, Vector3};

    /// A row in phase `phase` with the object turned `object_deg` about the tool's x
    /// (the tool at identity).
    fn row(time_ms: u64, phase: Option<u16>, object_deg: f64) -> TraceRow {
        let turn = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), object_deg.to_radians());
        TraceRow {
            time_ns: time_ms * 1_000_000,
            phase,
            events: EventSet::default(),
            writes: Default::default(),
            status: Status::Running,
            command: AxisVector::zeros(),
            mode: ModeKind::Velocity,
            percepts: Percepts::default(),
            truth: GroundTruth {
                tool_pose_in_base: Some(Isometry3::identity()),
                object_pose_in_base: Some(Isometry3::from_parts(Vector3::x().into(), turn)),
                ..GroundTruth::default()
            },
        }
    }

    #[test]
    fn the_angle_at_a_phase_is_the_tool_to_object_angle_on_its_first_row() {
        let names = vec!["load".to_owned(), "hold".to_owned(), "lift".to_owned()];
        let trace = Trace::with_capacity(names, 0);
        let at = |phase: &str| {
            MetricSpec::ToolToObjectAngleAtPhase(AngleAtPhaseSpec {
                phase: phase.into(),
                face_normal: FaceNormal::Y,
                min_force: 0.0,
            })
        };
        let spec = at("hold");
        let mut meter = MetricMeter::new(&spec, 0);
        let metrics = Metrics::default();
        // Before the phase: nothing yet.
        meter.record(&trace, &row(0, Some(0), 8.0));
        assert!(meter.value(&metrics).is_nan());
        // Its first row counts (the object turned +6° about the tool's x leaves the
        // gripper at −6° to it); later rows, in the phase or after, do not.
        meter.record(&trace, &row(10, Some(1), 6.0));
        meter.record(&trace, &row(20, Some(1), 1.0));
        meter.record(&trace, &row(30, Some(2), 0.0));
        meter.record(&trace, &row(40, Some(1), 3.0));
        meter.finish();
        assert!((meter.value(&metrics) + 6.0).abs() < 1e-9);
        // A phase never entered gives NaN, as does a first row without an object pose.
        let never = MetricMeter::new(&at("x"), 0);
        assert!(never.value(&metrics).is_nan());
        let mut blind = MetricMeter::new(&spec, 0);
        let mut r = row(10, Some(1), 6.0);
        r.truth.object_pose_in_base = None;
        blind.record(&trace, &r);
        blind.record(&trace, &row(20, Some(1), 6.0));
        assert!(blind.value(&metrics).is_nan());
        // With a least force, the first row of the phase on which both tips press it.
        let mut held = MetricMeter::new(
            &MetricSpec::ToolToObjectAngleAtPhase(AngleAtPhaseSpec {
                phase: "hold".into(),
                face_normal: FaceNormal::Y,
                min_force: 1.0,
            }),
            0,
        );
        for (t, f0, deg) in [(10, 1.5, 5.0), (20, 1.0, 2.0), (30, 2.0, 1.0)] {
            let mut r = row(t, Some(1), deg);
            r.truth.contact_force_n = [f0, 1.2];
            held.record(&trace, &r);
        }
        assert!((held.value(&metrics) + 5.0).abs() < 1e-9);
        let mut light = held.clone();
        light = match light {
            MetricMeter::AngleAtPhase { spec, .. } => MetricMeter::AngleAtPhase {
                spec,
                angle_deg: None,
            },
            other => other,
        };
        for (t, f0, deg) in [(10, 0.5, 5.0), (20, 1.0, 2.0)] {
            let mut r = row(t, Some(1), deg);
            r.truth.contact_force_n = [f0, 1.2];
            light.record(&trace, &r);
        }
        assert!((light.value(&metrics) + 2.0).abs() < 1e-9);
    }
}
