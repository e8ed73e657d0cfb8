//! Fault injection: sensor, actuator and world faults a scenario lists under `faults:`,
//! injected between the task and the plant by [`FaultyPlant`], deterministic from the
//! run's seed.
//!
//! Sensor faults act on the percepts the plant delivers (the channels and components of
//! [`crate::percepts::channel`]); actuator faults on the command before the plant gets
//! it; a disturbance through [`Plant::set_disturbance`]. The ground truth is never
//! touched: metrics and the fault sweep judge what really happened.

mod form;
mod plant;

use nalgebra::Vector3;

pub use form::{
    DeadAxisForm, DisturbanceForm, DropoutForm, FaultSpec, GripperStallForm, LatencyForm,
    MAX_EXTRA_LATENCY_S, NanSamplesForm, NoiseForm, SaturatedAxisForm, SpikesForm, StuckForm,
};
pub use plant::{FaultyPlant, MAX_DELAY_TICKS};

use crate::axes::Axis;
use crate::percepts::SensorKind;
use crate::plant::Plant;
use crate::time::Nanos;

/// When a fault acts: from `from_ns` (inclusive) to `until_ns` (exclusive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    /// Start, ns into the run.
    pub from_ns: Nanos,
    /// End, ns into the run (`Nanos::MAX`: the end of the run).
    pub until_ns: Nanos,
}

impl Window {
    /// The whole run.
    pub const ALWAYS: Window = Window {
        from_ns: 0,
        until_ns: Nanos::MAX,
    };

    /// Whether time `t_ns` lies in the window.
    pub fn contains(&self, t_ns: Nanos) -> bool {
        self.from_ns <= t_ns && t_ns < self.until_ns
    }
}

/// What a fault does while its window is open.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FaultAction {
    /// The sensor's last sample before the window is delivered again, stamps and all.
    Dropout(SensorKind),
    /// The sensor's value freezes at its last one before the window; stamps advance.
    Stuck(SensorKind),
    /// Each component of each fresh sample, with `probability`, gets ±`size`.
    Spikes {
        /// Which sensor.
        sensor: SensorKind,
        /// Spike size, in the component's unit.
        size: f64,
        /// Chance per component and fresh sample.
        probability: f64,
    },
    /// Gaussian noise of standard deviation `sd` on each component of each fresh sample.
    Noise {
        /// Which sensor.
        sensor: SensorKind,
        /// Standard deviation, in the component's unit.
        sd: f64,
    },
    /// Each sample reaches the task `extra_ns` later (to the control period).
    Latency {
        /// Which sensor.
        sensor: SensorKind,
        /// The added delay, ns.
        extra_ns: Nanos,
    },
    /// Each fresh sample, with `probability`, is NaN in every component.
    NanSamples {
        /// Which sensor.
        sensor: SensorKind,
        /// Chance per fresh sample.
        probability: f64,
    },
    /// The axis's command is zero.
    DeadAxis(Axis),
    /// The axis's command is clamped to ±`limit`.
    SaturatedAxis {
        /// Which axis.
        axis: Axis,
        /// The clamp, in the axis's unit.
        limit: f64,
    },
    /// A force on the object's centre of mass, base frame, N.
    Disturbance(Vector3<f64>),
}

/// A fault and its window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fault {
    /// When it acts.
    pub window: Window,
    /// What it does.
    pub action: FaultAction,
}

impl Fault {
    /// The sensor a sensor fault acts on.
    pub fn sensor(&self) -> Option<SensorKind> {
        match self.action {
            FaultAction::Dropout(s) | FaultAction::Stuck(s) => Some(s),
            FaultAction::Spikes { sensor, .. }
            | FaultAction::Noise { sensor, .. }
            | FaultAction::Latency { sensor, .. }
            | FaultAction::NanSamples { sensor, .. } => Some(sensor),
            FaultAction::DeadAxis(_)
            | FaultAction::SaturatedAxis { .. }
            | FaultAction::Disturbance(_) => None,
        }
    }

    /// Why `plant` cannot take this fault (`Ok` when it can): a sensor it lacks, an
    /// axis it does not actuate, a disturbance on a plant without object dynamics.
    ///
    /// # Errors
    /// The reason, for a located error at the fault.
    pub fn check(&self, plant: &dyn Plant) -> Result<(), String> {
        let spec = plant.spec();
        if let Some(sensor) = self.sensor()
            && !spec.sensor_set().contains(sensor)
        {
            return Err(format!(
                "plant `{}` has no {} sensor for this fault to act on",
                spec.name,
                sensor.name()
            ));
        }
        match self.action {
            FaultAction::DeadAxis(axis) | FaultAction::SaturatedAxis { axis, .. }
                if !spec.actuated.contains(axis) =>
            {
                Err(format!(
                    "plant `{}` does not actuate `{}`",
                    spec.name,
                    axis.name()
                ))
            }
            FaultAction::Latency { extra_ns, .. }
                if extra_ns.div_ceil(spec.control_period_ns.max(1)) > MAX_DELAY_TICKS as u64 =>
            {
                Err(format!(
                    "an extra latency of {} s is more than {MAX_DELAY_TICKS} control periods of plant `{}` ({} s each): the delay line holds no more",
                    crate::time::nanos_to_seconds(extra_ns),
                    spec.name,
                    crate::time::nanos_to_seconds(spec.control_period_ns)
                ))
            }
            FaultAction::Disturbance(_) if !plant.accepts_disturbance() => Err(format!(
                "plant `{}` does not simulate the object's dynamics, so it takes no disturbance",
                spec.name
            )),
            _ => Ok(()),
        }
    }
}
