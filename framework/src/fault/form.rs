//! `faults: [...]`: the faults a scenario injects, as files write them. Every fault has
//! a window: it starts `from` seconds into the run and lasts `duration` seconds (to the
//! end of the run when left out).

use super::{Fault, FaultAction, Window};
use crate::axes::Axis;
use crate::form::FormError;
use crate::form::check::{at_most, duration, non_negative, positive};
use crate::percepts::SensorKind;
use crate::time::seconds_to_nanos;

/// `#[check(time_span)]`: a time of at most an hour, s (a field named `duration`
/// hides the check of that name).
fn time_span(name: &'static str, x: &f64) -> Result<(), FormError> {
    duration(name, x)
}

/// `#[check(duration_if_set)]`: an optional time span, if given, of more than 0 s and at
/// most an hour.
fn duration_if_set(name: &'static str, x: &Option<f64>) -> Result<(), FormError> {
    x.as_ref().map_or(Ok(()), |x| {
        positive(name, x)?;
        duration(name, x)
    })
}

/// `#[check(unit_fraction)]`: a number in (0, 1].
fn unit_fraction(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    at_most(1.0)(name, x)
}

/// The longest extra latency a `Latency` fault may add, s: the delayed samples are kept
/// in a buffer sized at the start of the run.
pub const MAX_EXTRA_LATENCY_S: f64 = 10.0;

/// `#[check(extra_latency)]`: more than 0 s, at most [`MAX_EXTRA_LATENCY_S`].
fn extra_latency(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    at_most(MAX_EXTRA_LATENCY_S)(name, x)
}

/// A fault's window in nanoseconds, from its `from` and `duration` (checked at read).
fn window(from: f64, duration: Option<f64>) -> Window {
    let from_ns = seconds_to_nanos(from).unwrap_or(u64::MAX);
    let until_ns = duration
        .and_then(seconds_to_nanos)
        .map_or(u64::MAX, |d| from_ns.saturating_add(d));
    Window { from_ns, until_ns }
}

/// Declares one fault form: its doc, its RON name, its own fields, and how it becomes a
/// [`FaultAction`]; `from` and `duration` are added to every one.
macro_rules! fault_form {
    (
        $(#[doc = $doc:literal])+
        $name:ident as $ron:literal {
            $( $(#[doc = $fdoc:literal])+ $(#[check($chk:expr)])? $field:ident : $ty:ty $(= $default:expr)? ),* $(,)?
        }
        |$this:ident| $action:expr
    ) => {
        crate::form! {
            $(#[doc = $doc])+
            $name as $ron {
                $( $(#[doc = $fdoc])+ $(#[check($chk)])? $field: $ty $(= $default)?, )*
                /// When the fault starts, s into the run.
                #[check(time_span)]
                from: f64 = 0.0,
                /// How long it lasts, s (`None`: to the end of the run).
                #[check(duration_if_set)]
                duration: Option<f64> = None,
            }
        }

        impl $name {
            /// The fault this form describes.
            pub fn fault(&self) -> Fault {
                let $this = self;
                Fault {
                    window: window(self.from, self.duration),
                    action: $action,
                }
            }
        }
    };
}

fault_form! {
    /// A sensor stops updating: the task keeps getting the last sample taken before
    /// the fault, with its old time stamp (so it can see the sample age).
    DropoutForm as "Dropout" {
        /// Which sensor (`deft list`: Sensors).
        sensor: SensorKind,
    }
    |f| FaultAction::Dropout(f.sensor)
}

fault_form! {
    /// A sensor is stuck: it keeps reporting the value it had when the fault began,
    /// with fresh time stamps (nothing in the sample says it is wrong).
    StuckForm as "Stuck" {
        /// Which sensor.
        sensor: SensorKind,
    }
    |f| FaultAction::Stuck(f.sensor)
}

fault_form! {
    /// Spikes: each component of each fresh sample, with probability `probability`,
    /// has `size` added to it or, at random, taken from it (the components and their
    /// units are listed under Sensors: a tactile array's are its 64 taxels).
    SpikesForm as "Spikes" {
        /// Which sensor.
        sensor: SensorKind,
        /// The spike's size, in the component's unit (N, Pa, m, V, m/s²).
        #[check(positive)]
        size: f64,
        /// Chance that a component of a fresh sample carries a spike, in (0, 1].
        #[check(unit_fraction)]
        probability: f64 = 0.05,
    }
    |f| FaultAction::Spikes { sensor: f.sensor, size: f.size, probability: f.probability }
}

fault_form! {
    /// Extra noise: independent zero-mean Gaussian noise of standard deviation `sd`
    /// added to every component of every fresh sample.
    NoiseForm as "Noise" {
        /// Which sensor.
        sensor: SensorKind,
        /// Standard deviation of the added noise, in the component's unit.
        #[check(positive)]
        sd: f64,
    }
    |f| FaultAction::Noise { sensor: f.sensor, sd: f.sd }
}

fault_form! {
    /// Extra latency: the task gets each sample `extra` seconds later than the plant
    /// delivers it (to the control period), with its true sample time.
    LatencyForm as "Latency" {
        /// Which sensor.
        sensor: SensorKind,
        /// The added delay, s (at most 10).
        #[check(extra_latency)]
        extra: f64,
    }
    |f| FaultAction::Latency { sensor: f.sensor, extra_ns: seconds_to_nanos(f.extra).unwrap_or(0) }
}

fault_form! {
    /// Not-a-number samples: each fresh sample, with probability `probability`, has
    /// every component replaced by NaN (a broken cable, a division by zero upstream).
    NanSamplesForm as "NanSamples" {
        /// Which sensor.
        sensor: SensorKind,
        /// Chance that a fresh sample is NaN, in (0, 1].
        #[check(unit_fraction)]
        probability: f64 = 1.0,
    }
    |f| FaultAction::NanSamples { sensor: f.sensor, probability: f.probability }
}

fault_form! {
    /// A dead axis: the plant gets zero on this command axis whatever the task asks.
    DeadAxisForm as "DeadAxis" {
        /// Which axis (`vx` … `grip`).
        axis: Axis,
    }
    |f| FaultAction::DeadAxis(f.axis)
}

fault_form! {
    /// A saturated axis: the command on this axis is clamped to ±`limit` (a weak or
    /// current-limited drive).
    SaturatedAxisForm as "SaturatedAxis" {
        /// Which axis.
        axis: Axis,
        /// The largest command the axis carries out, in the axis's unit (m/s, rad/s).
        #[check(non_negative)]
        limit: f64,
    }
    |f| FaultAction::SaturatedAxis { axis: f.axis, limit: f.limit }
}

fault_form! {
    /// The gripper stalls: its motor stops and the jaws hold their opening, whatever
    /// the grip command.
    GripperStallForm as "GripperStall" {}
    |_f| FaultAction::DeadAxis(Axis::Grip)
}

fault_form! {
    /// A disturbance: a constant force on the manipulated object, at its centre of
    /// mass, in the base frame (a bump, a tug on a cable). Only plants that simulate the
    /// object's dynamics take one.
    DisturbanceForm as "Disturbance" {
        /// The force, base frame, N (a planar plant takes its plane's components).
        force: (f64, f64, f64),
    }
    |f| FaultAction::Disturbance(nalgebra::Vector3::new(f.force.0, f.force.1, f.force.2))
}

crate::form_enum! {
    /// A fault injected into a run (`faults: [Dropout(sensor: FingerForce, from: 1.0)]`).
    FaultSpec as "fault" {
        Dropout(DropoutForm),
        Stuck(StuckForm),
        Spikes(SpikesForm),
        Noise(NoiseForm),
        Latency(LatencyForm),
        NanSamples(NanSamplesForm),
        DeadAxis(DeadAxisForm),
        SaturatedAxis(SaturatedAxisForm),
        GripperStall(GripperStallForm),
        Disturbance(DisturbanceForm),
    }
}

impl FaultSpec {
    /// The fault this spec describes.
    pub fn fault(&self) -> Fault {
        match self {
            FaultSpec::Dropout(f) => f.fault(),
            FaultSpec::Stuck(f) => f.fault(),
            FaultSpec::Spikes(f) => f.fault(),
            FaultSpec::Noise(f) => f.fault(),
            FaultSpec::Latency(f) => f.fault(),
            FaultSpec::NanSamples(f) => f.fault(),
            FaultSpec::DeadAxis(f) => f.fault(),
            FaultSpec::SaturatedAxis(f) => f.fault(),
            FaultSpec::GripperStall(f) => f.fault(),
            FaultSpec::Disturbance(f) => f.fault(),
        }
    }
}
