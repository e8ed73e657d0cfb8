//! Expectations a scenario checks after its run, and the thesis rows it reproduces.

use deft_framework::form::check::{non_empty, non_negative, positive};
use deft_framework::form::{FormError, NonNegative, Positive};
use serde::{Deserialize, Deserializer};

use super::EventKindName;
use crate::measure::angle::FaceNormal;
use crate::measure::localization::{Method, Statistic};
use crate::measure::signals::Channel;
use crate::measure::stiffness::LoopQuantity;

/// One expectation about a run's outcome or metrics.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "expectation")]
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
    FinishedWithin(Positive),
    /// The peak net force the hand applied to the object stayed below this, N.
    PeakObjectForceBelow(NonNegative),
    /// The peak net torque the hand applied to the object stayed below this, N·m.
    PeakObjectTorqueBelow(NonNegative),
    /// The peak grasp force (mean of both fingers) stayed below this, N.
    PeakGraspForceBelow(NonNegative),
    /// See [`FinalGraspForceSpec`].
    FinalGraspForce(FinalGraspForceSpec),
    /// The object rose at least this far, m.
    ObjectLiftedAbove(NonNegative),
    /// See [`MetricBandSpec`].
    Metric(MetricBandSpec),
}

deft_framework::form! {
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

deft_framework::form! {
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
#[serde(rename = "metric")]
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
    /// Sensed grasp force at the last tick: the mean of both fingers' sensed contact
    /// forces (each a tactile array's sum), N; NaN on a plant that does not sense them.
    /// What a figure drawn from the arrays shows (Fig 4.7: "the total grasp force
    /// computed by adding all the array elements"), calibration error included.
    FinalSensedGraspForce,
    /// Height the object rose over the run, m.
    ObjectLift,
    /// Object yaw at the last tick, degrees.
    FinalObjectYaw,
    /// The true normal force when the event first fired, N: `TrueForceAtEvent(Contact)`.
    TrueForceAtEvent(EventKindName),
    /// Peak true normal contact force, N.
    PeakTrueForce,
    /// Peak |signal| while nothing is touched (after `settle`), in the channel's unit.
    FreeMotionPeak(SignalWindowSpec),
    /// RMS of the signal while nothing is touched: its noise in motion.
    FreeMotionRms(SignalWindowSpec),
    /// RMS of the signal before `until`, with the rig at rest: its own noise.
    RestRms(RestWindowSpec),
    /// Peak |signal| while in contact: `ContactPeak(StressRate)`.
    ContactPeak(Channel),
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
    /// See [`ProbeLoopSpec`].
    ProbeLoop(ProbeLoopSpec),
    /// Peak magnitude of the force the surroundings (table, slot) put on the object in
    /// the window, N (the insertion force of a peg, Fig 5.16–5.17).
    PeakEnvironmentForce(PeakAfterSpec),
    /// Peak |yaw| of the object in the window, degrees (a peg tipped by the first finger
    /// to touch it, Fig 5.12).
    PeakObjectYaw(PeakAfterSpec),
    /// |Yaw| of the object when the named phase was first entered, degrees (where a
    /// tipped peg settled once grasped, Fig 5.12): `ObjectYawAtPhase("lift")`.
    ObjectYawAtPhase(String),
    /// Peak magnitude of the force the object passes to the force/torque sensor it is
    /// mounted on, in the window, N (the instrumented rod of §4.3.1, Fig 4.8).
    PeakMountForce(PeakAfterSpec),
    /// Peak magnitude of the torque the object passes to its force/torque sensor, about
    /// the sensor's origin, in the window, N·m (Fig 4.8).
    PeakMountTorque(PeakAfterSpec),
    /// The gripper's orientation with respect to the object at the last tick, degrees
    /// (Fig 4.4): the rotation about the tool's x axis (the axis of cylindrical
    /// fingertips) that takes the object's y axis (the normal of the faces grasped) onto
    /// the tool's jaw axis y, folded into ±90° (a face and its opposite are one grasp);
    /// from the true tool pose, NaN on a plant without one.
    FinalToolToObjectAngle,
    /// See [`AngleAtPhaseSpec`].
    ToolToObjectAngleAtPhase(AngleAtPhaseSpec),
    /// See [`AngleCalibrationSpec`].
    AngleCalibration(AngleCalibrationSpec),
    /// One metric over another: `Ratio(SignalToNoise(...), SignalToNoise(...))`.
    Ratio(Box<MetricSpec>, Box<MetricSpec>),
}

deft_framework::form! {
    /// A number of the force–displacement loop a probe draws on a held object (§5.3.2,
    /// Fig 5.4): `Stiffness` beyond the friction dead band and `DeadBandStiffness`
    /// inside it (N/m), or the `Friction` that makes the loop (N, half its width).
    ProbeLoopSpec as "ProbeLoop" {
        /// `Stiffness`, `DeadBandStiffness` or `Friction`.
        quantity: LoopQuantity,
        /// Start of the window, s (after the grasp has settled).
        #[check(non_negative)]
        after: f64 = 0.0,
    }
}

deft_framework::form! {
    /// The orientation calibration of §4.3.2: on every fresh tactile frame of a finger
    /// that truly touches, in the window, the thresholded contact centroid's arc α (mm)
    /// is paired with the true tool-to-object angle (degrees, as
    /// `FinalToolToObjectAngle`); `angle = a + b·α` is fitted by least squares and the
    /// metric is the residual standard deviation, degrees (the thesis: 0.51° over 400
    /// pairs). NaN with fewer than three pairs.
    AngleCalibrationSpec as "AngleCalibration" {
        /// Start of the window, s.
        #[check(non_negative)]
        after: f64 = 0.0,
        /// The phase whose entry starts the window (`""`: the run's start).
        from_phase: String = String::new(),
        /// The phase whose entry ends the window (`""`: the run's end).
        until_phase: String = String::new(),
        /// Least total force on an array for its centroid to count, N.
        #[check(positive)]
        min_force: f64 = 0.05,
    }
}

impl AngleCalibrationSpec {
    /// The rows it takes pairs from, as a peak's window.
    pub fn window(&self) -> PeakAfterSpec {
        PeakAfterSpec {
            after: self.after,
            from_phase: self.from_phase.clone(),
            until_phase: self.until_phase.clone(),
        }
    }
}

deft_framework::form! {
    /// The gripper's orientation with respect to the object, degrees, as
    /// `FinalToolToObjectAngle` (the turn about the tool's x, the fingertips' axis, from
    /// the object's face normal to the jaw axis, folded into ±90°) with the face normal
    /// named, on the first row of the phase `phase` on which both fingertips press at
    /// least `min_force`; NaN if there is none:
    /// `ToolToObjectAngleAtPhase(phase: "load", face_normal: Z, min_force: 1.0)`. The angle as grasped,
    /// while the object's holder may still hold it (Fig 4.10): once the gripper alone
    /// holds a flat object its squeeze turns the object onto the jaws, and the final
    /// angle no longer shows how the grasp was made (§4.2.2: "the orientation of the
    /// object with respect to the gripper cannot be corrected after the object has
    /// been grasped").
    AngleAtPhaseSpec as "ToolToObjectAngleAtPhase" {
        /// The phase it is measured in.
        #[check(non_empty)]
        phase: String,
        /// The object's axis normal to the faces grasped: `Y` (the plate's handle, the
        /// rod) or `Z` (the floppy disk).
        face_normal: FaceNormal = FaceNormal::Y,
        /// The least true normal force both fingertips must press with for a row to
        /// count, N (0: the phase's first row): with the experimenter's let-go force,
        /// the first row on which the robot holds the object as the hand requires.
        #[check(non_negative)]
        min_force: f64 = 0.0,
    }
}

deft_framework::form! {
    /// A window that starts `after` seconds into the run or when the phase
    /// `from_phase` is first entered, whichever is later, and ends when `until_phase` is
    /// first entered (`""`: no phase bounds the window on that side).
    PeakAfterSpec as "PeakAfter" {
        /// Start of the window, s.
        #[check(non_negative)]
        after: f64 = 0.0,
        /// The phase whose entry starts the window (`""`: the run's start).
        from_phase: String = String::new(),
        /// The phase whose entry ends the window (`""`: the run's end).
        until_phase: String = String::new(),
    }
}

deft_framework::form! {
    /// A signal outside contact: `(channel: ForceSensor, settle: 0.05)`.
    SignalWindowSpec as "SignalWindow" {
        /// The signal.
        channel: Channel,
        /// Start-up time left out, s.
        #[check(non_negative)]
        settle: f64 = 0.0,
    }
}

deft_framework::form! {
    /// A signal at rest, before the rig moves.
    RestWindowSpec as "RestWindow" {
        /// The signal.
        channel: Channel,
        /// End of the rest window, s.
        #[check(positive)]
        until: f64 = 0.05,
    }
}

deft_framework::form! {
    /// Fraction of free-motion samples at or beyond an A/D range (Fig 2.10b).
    SaturationSpec as "SaturatedFraction" {
        /// The signal.
        channel: Channel,
        /// The range, in the channel's unit.
        #[check(positive)]
        level: f64,
        /// Start-up time left out, s.
        #[check(non_negative)]
        settle: f64 = 0.0,
    }
}

deft_framework::form! {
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

deft_framework::form! {
    /// Peak |output| of some stress-rate strips from entering `after_phase`, V (strips out
    /// of contact stay quiet).
    StripPeakSpec as "StripPeak" {
        /// The strips, 0 to 3.
        #[check(strips_exist)]
        strips: Vec<u8>,
        /// The phase whose entry starts the window ("" for the whole run).
        after_phase: String = String::new(),
    }
}

deft_framework::form! {
    /// A localisation method's error against the true contact, along the fingertip
    /// surface, m (Table 3.1).
    LocalizationSpec as "LocalizationError" {
        /// `Centroid`, `Thresholded`, `Peak` or `Ics`.
        method: Method,
        /// `Rms` or `Peak`.
        statistic: Statistic = Statistic::Rms,
        /// Time before which errors are left out (initial contact), s.
        #[check(non_negative)]
        after: f64 = 0.0,
        /// Force below which the method gives no estimate, N.
        #[check(positive)]
        min_force: f64 = 0.05,
    }
}

/// Where a measured value must land.
#[derive(Clone, Copy, Debug, PartialEq)]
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

deft_framework::form! {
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
        /// Why deft does not reproduce this row yet ("" when it does). An open row is
        /// still measured and printed, marked `open`, but does not fail the run; a
        /// seed sweep in which it holds says the mark is out of date.
        open: String = String::new(),
        /// The name of the scenario's plot that draws this row ("" : the first plot of
        /// its figure).
        plot: String = String::new(),
    }
}

/// `#[check(strips_exist)]`: every strip index names one of the four strips.
fn strips_exist(_: &'static str, strips: &[u8]) -> Result<(), FormError> {
    match strips
        .iter()
        .find(|&&i| usize::from(i) >= deft_framework::N_STRESS_STRIPS)
    {
        Some(strip) => Err(FormError::new(format!(
            "there is no strip {strip}: strips are 0 to 3"
        ))),
        None => Ok(()),
    }
}

/// How a band is written; [`BandSpec`] checks it is not empty as it is read.
#[derive(Deserialize)]
#[serde(rename = "band")]
enum BandForm {
    Between(f64, f64),
    AtMost(f64),
    AtLeast(f64),
}

impl<'de> Deserialize<'de> for BandSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let band = match BandForm::deserialize(d)? {
            BandForm::Between(lo, hi) => BandSpec::Between(lo, hi),
            BandForm::AtMost(hi) => BandSpec::AtMost(hi),
            BandForm::AtLeast(lo) => BandSpec::AtLeast(lo),
        };
        let (lo, hi) = match band {
            BandSpec::Between(lo, hi) => (lo, hi),
            BandSpec::AtMost(x) | BandSpec::AtLeast(x) => (x, x),
        };
        deft_framework::form::check::finite("band", &lo)
            .and_then(|()| deft_framework::form::check::finite("band", &hi))
            .map_err(FormError::into_de)?;
        if lo > hi {
            return Err(
                FormError::new(format!("empty band: min {lo} is above max {hi}")).into_de(),
            );
        }
        Ok(band)
    }
}

deft_framework::form_value!(
    Expectation => "expectation",
    MetricSpec => "metric",
    BandSpec => "band",
    Channel => "signal",
    Method => "Centroid | Thresholded | Peak | Ics",
    Statistic => "Rms | Peak",
);
