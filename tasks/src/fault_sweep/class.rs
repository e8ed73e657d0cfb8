//! The fault `deft faults` injects for each class at each strength.

use deft_framework::fault::{Fault, FaultAction, Window};
use deft_framework::time::seconds_to_nanos;
use deft_framework::{Axis, Plant, SensorKind};
use nalgebra::Vector3;

pub use crate::spec::FaultClass;

/// How strongly a class is injected: 1 (mild), 2, 3 (severe).
pub const STRENGTHS: [u8; 3] = [1, 2, 3];

/// The fault of `class` at `strength` (1–3) for trial `trial` (0, 1, 2, …) of a run of
/// `duration_s` on `plant`, or `None` when the plant cannot take the class (no sensors,
/// no grip axis, no object dynamics).
///
/// * Which sensor or axis: the plant's sensors (axes) in turn, by trial, so that three
///   trials of a two-sensor plant cover both.
/// * Timed faults (dropout, stuck, NaN, dead axis, stall, disturbance) start a third of
///   the way into the run, when most tasks are past their approach, and last 2 %, 10 %
///   or the rest of the run.
/// * Steady faults (spikes, noise, latency, saturation) act from the start, with sizes
///   1, 3 and 10 times a base per sensor kind ([`base_size`]).
pub fn fault(
    class: FaultClass,
    strength: u8,
    trial: usize,
    duration_s: f64,
    plant: &dyn Plant,
) -> Option<Fault> {
    let spec = plant.spec();
    let sensors: Vec<SensorKind> = spec.sensors.iter().map(|s| s.kind).collect();
    let axes: Vec<Axis> = Axis::ALL
        .into_iter()
        .filter(|a| spec.actuated.contains(*a))
        .collect();
    let sensor = (!sensors.is_empty()).then(|| sensors[trial % sensors.len()]);
    let axis = (!axes.is_empty()).then(|| axes[trial % axes.len()]);
    let level = usize::from(strength.clamp(1, 3)) - 1;
    let factor = [1.0, 3.0, 10.0][level];
    let start_s = duration_s / 3.0;
    let timed = Window {
        from_ns: seconds_to_nanos(start_s).unwrap_or(0),
        until_ns: match level {
            0 => seconds_to_nanos(start_s + 0.02 * duration_s).unwrap_or(u64::MAX),
            1 => seconds_to_nanos(start_s + 0.10 * duration_s).unwrap_or(u64::MAX),
            _ => u64::MAX,
        },
    };
    let steady = Window::ALWAYS;
    let (window, action) = match class {
        FaultClass::Dropout => (timed, FaultAction::Dropout(sensor?)),
        FaultClass::Stuck => (timed, FaultAction::Stuck(sensor?)),
        FaultClass::Spikes => {
            let sensor = sensor?;
            let size = factor * base_size(sensor).spike;
            (
                steady,
                FaultAction::Spikes {
                    sensor,
                    size,
                    probability: 0.02,
                },
            )
        }
        FaultClass::Noise => {
            let sensor = sensor?;
            let sd = factor * base_size(sensor).noise_sd;
            (steady, FaultAction::Noise { sensor, sd })
        }
        FaultClass::Latency => {
            let extra_ns = seconds_to_nanos(factor * 0.01).unwrap_or(0);
            (
                steady,
                FaultAction::Latency {
                    sensor: sensor?,
                    extra_ns,
                },
            )
        }
        FaultClass::NanSamples => {
            let probability = [0.01, 0.1, 1.0][level];
            (
                timed,
                FaultAction::NanSamples {
                    sensor: sensor?,
                    probability,
                },
            )
        }
        FaultClass::DeadAxis => (timed, FaultAction::DeadAxis(axis?)),
        FaultClass::SaturatedAxis => {
            let axis = axis?;
            // A fraction of what the plant is rated for (or of 0.1 m/s, rad/s where
            // it rates no limit): a half, a tenth, a hundredth.
            let rated = spec.max_command[axis.index()];
            let rated = if rated.is_finite() { rated } else { 0.1 };
            let limit = rated * [0.5, 0.1, 0.01][level];
            (steady, FaultAction::SaturatedAxis { axis, limit })
        }
        FaultClass::GripperStall => {
            spec.actuated.contains(Axis::Grip).then_some(())?;
            (timed, FaultAction::DeadAxis(Axis::Grip))
        }
        FaultClass::Disturbance => {
            plant.accepts_disturbance().then_some(())?;
            // Along base y (in every plant's plane), alternating in sign by trial.
            let sign = if trial.is_multiple_of(2) { 1.0 } else { -1.0 };
            let force = Vector3::new(0.0, sign * 0.1 * factor, 0.0);
            (timed, FaultAction::Disturbance(force))
        }
    };
    let fault = Fault { window, action };
    fault.check(plant).ok().map(|()| fault)
}

/// Base sizes of a sensor's spikes and added noise, in its components' unit (see
/// `deft list`, Sensors): about a tenth of a typical reading for a spike, a hundredth
/// for the noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseSize {
    /// Spike size.
    pub spike: f64,
    /// Noise standard deviation.
    pub noise_sd: f64,
}

/// The base sizes for `sensor`.
pub fn base_size(sensor: SensorKind) -> BaseSize {
    let (spike, noise_sd) = match sensor {
        SensorKind::ToolPose => (0.002, 0.0002),
        SensorKind::WristForce => (0.5, 0.05),
        SensorKind::FingerForce => (0.2, 0.02),
        SensorKind::TactileArray => (10e3, 1e3),
        SensorKind::FingertipForceTorque => (0.2, 0.02),
        SensorKind::StressRate => (0.2, 0.02),
        SensorKind::Accelerometer => (2.0, 0.2),
        SensorKind::StereoCamera => (1.0, 0.1),
    };
    BaseSize { spike, noise_sd }
}
