//! Every metric a scenario can name, measured as the run goes: a [`MetricMeter`] is fed
//! each row the moment the runner records it and keeps only running sums, peaks and
//! first times (the probe loop alone keeps a compact record per probe reading, see
//! [`ProbeRecorder`]), so a scenario's expectations and thesis rows are judged without
//! the trace's rows and a run's memory does not grow with its length.
//!
//! The batch functions of [`super::signals`], [`super::slip`], [`super::localization`]
//! and [`super::stiffness`] feed these meters whole rows: each metric is computed in
//! one place, whether the rows are streamed or kept.

use deft_framework::{EventKind, GroundTruth, Metrics, Trace, TraceRow};

use super::calibration::CalibrationMeter;
use super::localization::{ErrorMeter, Window};
use super::signals::{self, SignalMeter, Windows};
use super::slip::SlipMeter;
use super::stiffness::{LoopQuantity, ProbeRecorder};
use super::time_s;
use crate::spec::{MetricSpec, PeakAfterSpec, SignalWindowSpec};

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

/// The gripper's orientation with respect to the object, degrees (see
/// [`MetricSpec::FinalToolToObjectAngle`]); NaN without a tool or an object pose.
pub(crate) fn tool_to_object_angle_deg(truth: &GroundTruth) -> f64 {
    let (Some(tool), Some(object)) = (truth.tool_pose_in_base, truth.object_pose_in_base) else {
        return f64::NAN;
    };
    // The object's face normal in the tool frame, seen along the tool's x axis: its
    // angle from the jaw axis is the turn from the jaw axis to the normal, so the turn
    // that takes the normal onto the jaw axis is minus it.
    let normal_in_tool = tool.rotation.inverse() * (object.rotation * nalgebra::Vector3::y());
    let angle = -normal_in_tool.z.atan2(normal_in_tool.y).to_degrees();
    // y and −y are the same pair of faces.
    if angle > 90.0 {
        angle - 180.0
    } else if angle < -90.0 {
        angle + 180.0
    } else {
        angle
    }
}

/// Whether row `r` is in the phase `name`.
fn in_phase(phase_names: &[String], r: &TraceRow, name: &str) -> bool {
    r.phase
        .is_some_and(|i| phase_names.get(usize::from(i)).is_some_and(|n| n == name))
}

/// The rows from the window's `from_phase` first being entered (the first row for "")
/// to just before `until_phase` is first entered (the last row for ""), from `after`
/// on. A named phase never entered leaves the window empty at the start, open at the
/// end; an end entered before the start leaves it empty.
#[derive(Clone, Debug)]
pub struct PhaseWindow {
    spec: PeakAfterSpec,
    started: bool,
    ended: bool,
}

impl PhaseWindow {
    /// The window of `spec`, before the run.
    pub fn new(spec: &PeakAfterSpec) -> PhaseWindow {
        PhaseWindow {
            spec: spec.clone(),
            started: spec.from_phase.is_empty(),
            ended: false,
        }
    }

    /// Whether row `r`, the next of the run, is in the window.
    pub fn contains(&mut self, phase_names: &[String], r: &TraceRow) -> bool {
        let w = &self.spec;
        self.ended |= !w.until_phase.is_empty() && in_phase(phase_names, r, &w.until_phase);
        self.started |= !w.from_phase.is_empty() && in_phase(phase_names, r, &w.from_phase);
        self.started && !self.ended && time_s(r) >= w.after
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry3, UnitQuaternion, Vector3};

    fn truth(tool: UnitQuaternion<f64>, object: UnitQuaternion<f64>) -> GroundTruth {
        GroundTruth {
            tool_pose_in_base: Some(Isometry3::from_parts(Vector3::zeros().into(), tool)),
            object_pose_in_base: Some(Isometry3::from_parts(Vector3::x().into(), object)),
            ..GroundTruth::default()
        }
    }

    #[test]
    fn the_tool_to_object_angle_is_the_turn_about_the_tools_x_folded_to_90_degrees() {
        let about_x =
            |deg: f64| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), deg.to_radians());
        let id = UnitQuaternion::identity();
        let angle = |tool, object| tool_to_object_angle_deg(&truth(tool, object));
        assert!(angle(id, id).abs() < 1e-12);
        // The gripper with respect to the object: an object turned +10° about the
        // tool's x leaves the gripper at −10° to it.
        assert!((angle(id, about_x(10.0)) + 10.0).abs() < 1e-9);
        assert!((angle(about_x(-4.0), about_x(6.0)) + 10.0).abs() < 1e-9);
        assert!((angle(about_x(3.0), id) - 3.0).abs() < 1e-9);
        // The opposite face is the same grasp.
        assert!((angle(id, about_x(190.0)) + 10.0).abs() < 1e-9);
        assert!((angle(id, about_x(-175.0)) + 5.0).abs() < 1e-9);
        // Without a tool pose there is no angle.
        let mut r = truth(id, id);
        r.tool_pose_in_base = None;
        assert!(tool_to_object_angle_deg(&r).is_nan());
    }
}
