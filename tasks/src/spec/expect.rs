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
    fn check(&self, _: &mut Checker) {}
}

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
