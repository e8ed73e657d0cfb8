//! Expectations a scenario checks after its run, and the thesis rows it reproduces.

use serde::Deserialize;

use crate::check::{Check, Checker, non_empty, non_negative, positive};
use crate::ron_struct;

/// One expectation about a run's outcome or metrics.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum Expectation {
    /// The task succeeded.
    Succeeded,
    /// The task failed (for scenarios that show a failure mode).
    Failed,
    /// The task was still running when the duration ran out.
    TimedOut,
    /// The phase with this name was entered: `PhaseReached("lift")`.
    PhaseReached(String),
    /// The run ended within this many seconds: `FinishedWithin(5.0)`.
    FinishedWithin(f64),
    /// The peak net force the hand applied to the object stayed below this, N.
    PeakObjectForceBelow(f64),
    /// The peak net torque the hand applied to the object stayed below this, N·m.
    PeakObjectTorqueBelow(f64),
    /// The peak grasp force (mean of both fingers) stayed below this, N.
    PeakGraspForceBelow(f64),
    /// See [`FinalGraspForceSpec`].
    FinalGraspForce(FinalGraspForceSpec),
    /// The object rose at least this far, m.
    ObjectLiftedAbove(f64),
    /// See [`MetricBandSpec`].
    Metric(MetricBandSpec),
}

ron_struct! {
    /// The grasp force (mean of both fingers' true normal forces) at the end of the run
    /// is within `tolerance` of `target`.
    FinalGraspForceSpec as "FinalGraspForce" {
        /// Expected force, N.
        #[check(positive)]
        target: f64,
        /// Allowed deviation either way, N.
        #[check(non_negative)]
        tolerance: f64,
    }
}

ron_struct! {
    /// Any metric inside a band: `Metric(metric: PeakObjectForce, band: AtMost(0.8))`.
    MetricBandSpec as "Metric" {
        /// What is measured.
        metric: MetricSpec,
        /// Where it must land.
        band: BandSpec,
    }
}

/// A quantity measured from a run (from the simulation's ground truth).
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum MetricSpec {
    /// Simulated time of the last tick, s.
    EndTime,
    /// When the named phase was first entered, s: `PhaseEntered("grasp")`.
    PhaseEntered(String),
    /// Peak net force the hand applied to the object, N.
    PeakObjectForce,
    /// Peak net torque the hand applied to the object, N·m.
    PeakObjectTorque,
    /// Peak grasp force (mean of both fingers' normal forces), N.
    PeakGraspForce,
    /// Grasp force at the last tick, N.
    FinalGraspForce,
    /// Height the object rose over the run, m.
    ObjectLift,
    /// Object yaw at the last tick, degrees.
    FinalObjectYaw,
    /// The true normal force when the event first fired, N: `TrueForceAtEvent(Contact)`.
    TrueForceAtEvent(EventKindSpec),
    /// Peak true normal contact force, N.
    PeakTrueForce,
    /// Peak |signal| while nothing is touched (after `settle`), in the channel's unit.
    FreeMotionPeak(SignalWindowSpec),
    /// RMS of the signal while nothing is touched: its noise in motion.
    FreeMotionRms(SignalWindowSpec),
    /// RMS of the signal before `until`, with the rig at rest: its own noise.
    RestRms(RestWindowSpec),
    /// Peak |signal| while in contact: `ContactPeak(StressRate)`.
    ContactPeak(ChannelSpec),
    /// Contact peak over free-motion RMS.
    SignalToNoise(SignalWindowSpec),
    /// See [`SaturationSpec`].
    SaturatedFraction(SaturationSpec),
    /// See [`SlipLeadSpec`].
    SlipLead(SlipLeadSpec),
    /// See [`StripPeakSpec`].
    StripPeak(StripPeakSpec),
    /// See [`LocalizationSpec`].
    LocalizationError(LocalizationSpec),
    /// One metric over another: `Ratio(SignalToNoise(...), SignalToNoise(...))`.
    Ratio(Box<MetricSpec>, Box<MetricSpec>),
}

/// A recorded signal (finger 0).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub enum ChannelSpec {
    /// The finger force sensor, N.
    ForceSensor,
    /// The skin accelerometer, m/s².
    Accelerometer,
    /// The skin accelerometer through a 2-pole low pass at this corner, Hz:
    /// `AccelerometerFiltered(30.0)`.
    AccelerometerFiltered(f64),
    /// The largest |output| of the stress-rate strips, V.
    StressRate,
    /// The true normal contact force, N.
    TrueForce,
}

/// An event, by kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum EventKindSpec {
    /// A node reported done.
    Done,
    /// A contact was detected.
    Contact,
    /// A break of contact was detected.
    BreakContact,
    /// Incipient slip was detected.
    Slip,
    /// A force limit was exceeded.
    ForceAbove,
    /// A timeout fired.
    After,
}

ron_struct! {
    /// A signal outside contact: `(channel: ForceSensor, settle: 0.05)`.
    SignalWindowSpec as "SignalWindow" {
        /// The signal.
        channel: ChannelSpec,
        /// Start-up time left out, s.
        #[check(non_negative)]
        settle: f64 = 0.0,
    }
}

ron_struct! {
    /// A signal at rest, before the rig moves.
    RestWindowSpec as "RestWindow" {
        /// The signal.
        channel: ChannelSpec,
        /// End of the rest window, s.
        #[check(positive)]
        until: f64 = 0.05,
    }
}

ron_struct! {
    /// Fraction of free-motion samples at or beyond an A/D range (Fig 2.10b).
    SaturationSpec as "SaturatedFraction" {
        /// The signal.
        channel: ChannelSpec,
        /// The range, in the channel's unit.
        #[check(positive)]
        level: f64,
        /// Start-up time left out, s.
        #[check(non_negative)]
        settle: f64 = 0.0,
    }
}

ron_struct! {
    /// The longest time by which a stress-rate strip first exceeded `threshold` before
    /// the object slid (moved 0.1 mm), counted from entering `after_phase`, s (Fig 2.15).
    SlipLeadSpec as "SlipLead" {
        /// Strip threshold, V.
        #[check(positive)]
        threshold: f64,
        /// The phase whose entry starts the window ("" for the whole run).
        after_phase: String = String::new(),
    }
}

ron_struct! {
    /// Peak |output| of some stress-rate strips from entering `after_phase`, V (strips out
    /// of contact stay quiet).
    StripPeakSpec as "StripPeak" {
        /// The strips, 0 to 3.
        strips: Vec<u8>,
        /// The phase whose entry starts the window ("" for the whole run).
        after_phase: String = String::new(),
    }
}

ron_struct! {
    /// A localisation method's error against the true contact, along the fingertip
    /// surface, m (Table 3.1).
    LocalizationSpec as "LocalizationError" {
        /// `Centroid`, `Thresholded`, `Peak` or `Ics`.
        method: MethodSpec,
        /// `Rms` or `Peak`.
        statistic: StatisticSpec = StatisticSpec::Rms,
        /// Time before which errors are left out (initial contact), s.
        #[check(non_negative)]
        after: f64 = 0.0,
        /// Force below which the method gives no estimate, N.
        #[check(positive)]
        min_force: f64 = 0.05,
    }
}

/// A localisation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum MethodSpec {
    /// Pressure centroid of the whole array (eq 3.2).
    Centroid,
    /// Centroid of the elements at ≥ 50 % of the maximum.
    Thresholded,
    /// Quadratic peak interpolation.
    Peak,
    /// Intrinsic contact sensing (eq 3.7).
    Ics,
}

/// Root-mean-square or largest error.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum StatisticSpec {
    /// Root mean square.
    Rms,
    /// Largest absolute error.
    Peak,
}

/// Where a measured value must land.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub enum BandSpec {
    /// `Between(min, max)`, inclusive.
    Between(f64, f64),
    /// `AtMost(max)`.
    AtMost(f64),
    /// `AtLeast(min)`.
    AtLeast(f64),
}

impl BandSpec {
    /// Whether `x` is in the band (never for NaN).
    pub fn contains(&self, x: f64) -> bool {
        match *self {
            BandSpec::Between(lo, hi) => lo <= x && x <= hi,
            BandSpec::AtMost(hi) => x <= hi,
            BandSpec::AtLeast(lo) => x >= lo,
        }
    }
}

impl std::fmt::Display for BandSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BandSpec::Between(lo, hi) => write!(f, "[{lo}, {hi}]"),
            BandSpec::AtMost(hi) => write!(f, "≤ {hi}"),
            BandSpec::AtLeast(lo) => write!(f, "≥ {lo}"),
        }
    }
}

ron_struct! {
    /// A thesis result this scenario reproduces: one row of `deft reproduce`.
    ThesisRowSpec as "Thesis" {
        /// Figure or table as the thesis writes it (`Fig 4.7`, `Table 3.1`).
        #[check(non_empty)]
        figure: String,
        /// What is compared, with its unit (`final grasp force (N)`).
        #[check(non_empty)]
        quantity: String,
        /// The thesis's value, as the thesis states it (`2.2`, `≈ 0°`, `> 6`).
        #[check(non_empty)]
        thesis: String,
        /// What deft measures for it.
        metric: MetricSpec,
        /// The band the measurement is held to (from NUMBERS.md).
        band: BandSpec,
    }
}

impl Check for Expectation {
    fn check(&self, c: &mut Checker) {
        match self {
            Expectation::FinishedWithin(x) => c.index(0, |c| {
                x.check(c);
                positive(x, c)
            }),
            Expectation::PeakObjectForceBelow(x)
            | Expectation::PeakObjectTorqueBelow(x)
            | Expectation::PeakGraspForceBelow(x)
            | Expectation::ObjectLiftedAbove(x) => c.index(0, |c| {
                x.check(c);
                non_negative(x, c)
            }),
            Expectation::FinalGraspForce(s) => s.check(c),
            Expectation::Metric(s) => s.check(c),
            Expectation::Succeeded
            | Expectation::Failed
            | Expectation::TimedOut
            | Expectation::PhaseReached(_) => {}
        }
    }
}

impl Check for MetricSpec {
    fn check(&self, c: &mut Checker) {
        match self {
            MetricSpec::FreeMotionPeak(s)
            | MetricSpec::FreeMotionRms(s)
            | MetricSpec::SignalToNoise(s) => s.check(c),
            MetricSpec::RestRms(s) => s.check(c),
            MetricSpec::ContactPeak(s) => c.index(0, |c| s.check(c)),
            MetricSpec::SaturatedFraction(s) => s.check(c),
            MetricSpec::SlipLead(s) => s.check(c),
            MetricSpec::StripPeak(s) => {
                s.check(c);
                c.field("strips", |c| {
                    for (i, &strip) in s.strips.iter().enumerate() {
                        if usize::from(strip) >= deft_framework::N_STRESS_STRIPS {
                            c.index(i, |c| {
                                c.error(
                                    format!("there is no strip {strip}: strips are 0 to 3"),
                                    None,
                                )
                            });
                        }
                    }
                });
            }
            MetricSpec::LocalizationError(s) => s.check(c),
            MetricSpec::Ratio(a, b) => {
                c.index(0, |c| a.check(c));
                c.index(1, |c| b.check(c));
            }
            _ => {}
        }
    }
}

impl Check for ChannelSpec {
    fn check(&self, c: &mut Checker) {
        if let ChannelSpec::AccelerometerFiltered(hz) = self {
            c.index(0, |c| {
                hz.check(c);
                positive(hz, c)
            });
        }
    }
}

macro_rules! check_nothing {
    ($($t:ty),*) => { $( impl Check for $t { fn check(&self, _: &mut Checker) {} } )* };
}
check_nothing!(MethodSpec, StatisticSpec, EventKindSpec);

impl Check for BandSpec {
    fn check(&self, c: &mut Checker) {
        match *self {
            BandSpec::Between(lo, hi) => {
                c.index(0, |c| lo.check(c));
                c.index(1, |c| hi.check(c));
                if lo > hi {
                    c.error(format!("empty band: min {lo} is above max {hi}"), None);
                }
            }
            BandSpec::AtMost(x) | BandSpec::AtLeast(x) => c.index(0, |c| x.check(c)),
        }
    }
}
