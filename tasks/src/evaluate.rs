//! Running a scenario and judging it: outcome, metrics, expectations, thesis rows.

use std::time::Instant;

use deft_framework::form::{NonNegative, Positive};
use deft_framework::store::StoredValue;
use deft_framework::{
    Metrics, MetricsMeter, NoSink, Outcome, RunConfig, Runner, Tee, Trace, TraceSink,
    seconds_to_nanos,
};
use serde::Serialize;

use crate::format::number;
use crate::measure::localization::{self, Window};
use crate::measure::signals::{self, Channel};
use crate::measure::{slip, stiffness, time_s};
use crate::scenario::LoadedScenario;
use crate::spec::{BandSpec, Expectation, MetricSpec};

/// One expectation, judged.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExpectationResult {
    /// The expectation as a person reads it.
    pub expectation: String,
    /// What was measured, as a person reads it.
    pub measured: String,
    /// Whether it held.
    pub pass: bool,
}

/// One row of `deft reproduce`: a thesis value beside deft's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ThesisRow {
    /// Figure or table, as the thesis writes it.
    pub figure: String,
    /// The scenario that measured it.
    pub scenario: String,
    /// The plant it was measured on, as scenario files name it (`Integrator`,
    /// `FingerRig`; `PlanarHand` for the chapter-5 analysis rows).
    pub plant: String,
    /// What is compared.
    pub quantity: String,
    /// The thesis's value.
    pub thesis: String,
    /// deft's value (null in JSON if it could not be measured).
    pub measured: f64,
    /// The band it is held to.
    pub band: String,
    /// Whether the measurement is inside the band.
    pub pass: bool,
    /// Why deft does not reproduce this row yet (null when it does): an open row
    /// does not fail the run.
    pub open: Option<String>,
}

impl ThesisRow {
    /// Whether the row counts against the run: it is out of its band and not open.
    pub fn fails(&self) -> bool {
        !self.pass && self.open.is_none()
    }

    /// `pass`, `FAIL`, or `open` for a row deft does not reproduce yet.
    pub fn result(&self) -> &'static str {
        match (&self.open, self.pass) {
            (Some(_), _) => "open",
            (None, true) => "pass",
            (None, false) => "FAIL",
        }
    }
}

/// Everything a run produced.
pub struct RunReport {
    /// The scenario's name.
    pub scenario: String,
    /// The seed used.
    pub seed: u64,
    /// The plant's name.
    pub plant: &'static str,
    /// How it ended.
    pub outcome: Outcome,
    /// Every tick.
    pub trace: Trace,
    /// What was measured.
    pub metrics: Metrics,
    /// The scenario's expectations, judged.
    pub expectations: Vec<ExpectationResult>,
    /// The thesis rows it reproduces.
    pub thesis_rows: Vec<ThesisRow>,
    /// The task's stored values at the end, by name (`None`: never stored).
    pub stored: Vec<(String, Option<StoredValue>)>,
    /// Wall-clock time of the run, s.
    pub wall_time_s: f64,
}

impl RunReport {
    /// Whether every expectation held (with none, whether the task succeeded) and every
    /// thesis row that is not open landed in its band.
    pub fn passed(&self) -> bool {
        let expected = if self.expectations.is_empty() {
            self.outcome == Outcome::Succeeded
        } else {
            self.expectations.iter().all(|e| e.pass)
        };
        expected && !self.thesis_rows.iter().any(ThesisRow::fails)
    }
}

/// Runs a loaded scenario (with `seed` instead of the file's, if given), keeping every
/// row of its trace in memory (for reports and plots).
pub fn run(scenario: &mut LoadedScenario, seed: Option<u64>) -> RunReport {
    run_with(scenario, seed, Rows::All, None, &|| false)
}

/// Which rows a run keeps in memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rows {
    /// Every row (the report's figures and the tests read them).
    All,
    /// Only if a metric of the scenario needs the trace's rows ([`needs_rows`]): the
    /// outcome, [`Metrics`] and the expectations on them are measured as the run goes,
    /// and the run's memory does not grow with its length.
    AsNeeded,
}

/// Runs a loaded scenario, handing every row to `sink` (a trace file) as it is
/// recorded, and asking `stop` before each tick whether to end the run early: then, or
/// if the plant or the task panics, the outcome is [`Outcome::Interrupted`] and the
/// report covers the ticks run until then (the panic's message goes to stderr as
/// usual).
pub fn run_with(
    scenario: &mut LoadedScenario,
    seed: Option<u64>,
    rows: Rows,
    sink: Option<&mut dyn TraceSink>,
    stop: &dyn Fn() -> bool,
) -> RunReport {
    let seed = seed.unwrap_or(scenario.spec.seed);
    // Checked positive and finite at load; the fallback only guards a huge value.
    let duration_ns = seconds_to_nanos(scenario.spec.duration).unwrap_or(u64::MAX / 4);
    let plant_name = scenario.plant.spec().name;
    let started = Instant::now();
    let limits = scenario.spec.limits.over(scenario.plant.spec().safety);
    let keep = rows == Rows::All || needs_rows(&scenario.spec);
    let mut meter = MetricsMeter::default();
    let mut no_sink = NoSink;
    let file: &mut dyn TraceSink = match sink {
        Some(sink) => sink,
        None => &mut no_sink,
    };
    let mut tee = Tee(&mut meter, file);
    let config = RunConfig { duration_ns, seed };
    let (plant, root) = (scenario.plant.as_mut(), scenario.root.as_mut());
    let mut runner = if keep {
        Runner::keeping_rows_with_sink(plant, root, config, limits, &mut tee)
    } else {
        Runner::streaming(plant, root, config, limits, &mut tee)
    };
    let ended = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        loop {
            if stop() {
                return runner.interrupt();
            }
            if let Some(outcome) = runner.step() {
                return outcome;
            }
        }
    }));
    let outcome = ended.unwrap_or(Outcome::Interrupted);
    let trace = runner.into_trace();
    let wall_time_s = started.elapsed().as_secs_f64();
    let metrics = meter.finish(&trace);
    report(
        scenario,
        seed,
        plant_name,
        outcome,
        trace,
        metrics,
        wall_time_s,
    )
}

/// Whether a metric of the scenario (in its expectations or thesis rows) is measured
/// from the trace's rows rather than from [`Metrics`].
pub fn needs_rows(spec: &crate::spec::ScenarioSpec) -> bool {
    let from_rows = |m: &MetricSpec| !from_metrics(m);
    spec.expect.iter().any(|e| match e {
        Expectation::Metric(s) => from_rows(&s.metric),
        _ => false,
    }) || spec.reproduces.iter().any(|r| from_rows(&r.metric))
}

/// Whether a metric is one of [`Metrics`] (or a ratio of two), measured as the run goes.
fn from_metrics(m: &MetricSpec) -> bool {
    match m {
        MetricSpec::EndTime
        | MetricSpec::PhaseEntered(_)
        | MetricSpec::PeakObjectForce
        | MetricSpec::PeakObjectTorque
        | MetricSpec::PeakGraspForce
        | MetricSpec::FinalGraspForce
        | MetricSpec::ObjectLift
        | MetricSpec::FinalObjectYaw => true,
        MetricSpec::Ratio(a, b) => from_metrics(a) && from_metrics(b),
        _ => false,
    }
}

/// Judges a finished run: its expectations and thesis rows.
fn report(
    scenario: &LoadedScenario,
    seed: u64,
    plant_name: &'static str,
    outcome: Outcome,
    trace: Trace,
    metrics: Metrics,
    wall_time_s: f64,
) -> RunReport {
    let expectations = scenario
        .spec
        .expect
        .iter()
        .map(|e| judge(e, outcome, &metrics, &trace))
        .collect();
    let thesis_rows = scenario
        .spec
        .reproduces
        .iter()
        .map(|row| {
            let measured = metric(&row.metric, &metrics, &trace);
            ThesisRow {
                figure: row.figure.clone(),
                scenario: scenario.spec.name.clone(),
                plant: plant_name.to_owned(),
                quantity: row.quantity.clone(),
                thesis: row.thesis.clone(),
                measured,
                band: row.band.to_string(),
                pass: row.band.contains(measured),
                open: (!row.open.is_empty()).then(|| row.open.clone()),
            }
        })
        .collect();
    RunReport {
        scenario: scenario.spec.name.clone(),
        seed,
        plant: plant_name,
        outcome,
        trace,
        metrics,
        expectations,
        thesis_rows,
        stored: scenario.root.stored(),
        wall_time_s,
    }
}

/// The value of a metric (NaN if the run did not produce it).
pub fn metric(m: &MetricSpec, metrics: &Metrics, trace: &Trace) -> f64 {
    let rows = trace.rows();
    match m {
        MetricSpec::EndTime => metrics.end_time_s,
        MetricSpec::PhaseEntered(name) => metrics.phase_entered_s(name).unwrap_or(f64::NAN),
        MetricSpec::PeakObjectForce => metrics.peak_object_force_n,
        MetricSpec::PeakObjectTorque => metrics.peak_object_torque_nm,
        MetricSpec::PeakGraspForce => metrics.peak_grasp_force_n,
        MetricSpec::FinalGraspForce => metrics.final_grasp_force_n,
        MetricSpec::ObjectLift => metrics.object_lift_m,
        MetricSpec::FinalObjectYaw => metrics.final_object_yaw_deg,
        MetricSpec::TrueForceAtEvent(e) => signals::true_force_at_event(rows, e.kind()),
        MetricSpec::PeakTrueForce => signals::contact_peak(rows, Channel::TrueForce),
        MetricSpec::FreeMotionPeak(w) => signals::free_motion_peak(rows, w.channel, w.settle),
        MetricSpec::FreeMotionRms(w) => signals::free_motion_rms(rows, w.channel, w.settle),
        MetricSpec::RestRms(w) => signals::rest_rms(rows, w.channel, w.until),
        MetricSpec::ContactPeak(c) => signals::contact_peak(rows, *c),
        MetricSpec::SignalToNoise(w) => signals::signal_to_noise(rows, w.channel, w.settle),
        MetricSpec::SaturatedFraction(s) => {
            signals::saturated_fraction(rows, s.channel, s.level, s.settle)
        }
        MetricSpec::SlipLead(s) => {
            slip::best_lead_s(rows, &trace.phase_names, &s.after_phase, s.threshold)
        }
        MetricSpec::StripPeak(s) => {
            let strips: Vec<usize> = s.strips.iter().map(|&i| usize::from(i)).collect();
            slip::strip_peak_v(rows, &trace.phase_names, &s.after_phase, &strips)
        }
        MetricSpec::LocalizationError(s) => {
            let window = Window {
                after_s: s.after,
                min_force_n: s.min_force,
            };
            localization::error_m(rows, s.method, s.statistic, window)
        }
        MetricSpec::ProbeLoop(s) => stiffness::probe_loop(rows, s.quantity, s.after),
        MetricSpec::PeakEnvironmentForce(w) => peak_after(window(rows, trace, w), w.after, |r| {
            r.truth.environment_force_n.norm()
        }),
        MetricSpec::PeakObjectYaw(w) => peak_after(window(rows, trace, w), w.after, |r| {
            r.truth.object_pose_in_base.map_or(f64::NAN, abs_yaw_deg)
        }),
        MetricSpec::ObjectYawAtPhase(name) => phase_entry(rows, trace, name)
            .and_then(|i| rows[i].truth.object_pose_in_base)
            .map_or(f64::NAN, abs_yaw_deg),
        MetricSpec::Ratio(a, b) => metric(a, metrics, trace) / metric(b, metrics, trace),
    }
}

/// |Yaw| of an object pose about base z, degrees.
fn abs_yaw_deg(pose: nalgebra::Isometry3<f64>) -> f64 {
    pose.rotation.euler_angles().2.to_degrees().abs()
}

/// The rows from the window's `from_phase` first being entered (the first row for "")
/// to just before `until_phase` is (the last row for ""). A named phase never entered
/// leaves the window empty at the start, open at the end.
fn window<'a>(
    rows: &'a [deft_framework::TraceRow],
    trace: &Trace,
    w: &crate::spec::PeakAfterSpec,
) -> &'a [deft_framework::TraceRow] {
    let start = match w.from_phase.as_str() {
        "" => 0,
        name => phase_entry(rows, trace, name).unwrap_or(rows.len()),
    };
    let end = match w.until_phase.as_str() {
        "" => rows.len(),
        name => phase_entry(rows, trace, name).unwrap_or(rows.len()),
    };
    &rows[start..end.max(start)]
}

/// The first row of phase `name` (`None` if the run never entered it).
fn phase_entry(rows: &[deft_framework::TraceRow], trace: &Trace, name: &str) -> Option<usize> {
    let index = trace.phase_names.iter().position(|n| n == name)?;
    rows.iter()
        .position(|r| r.phase.map(usize::from) == Some(index))
}

/// The largest finite `value` of the rows from `after_s` on (NaN if none).
fn peak_after(
    rows: &[deft_framework::TraceRow],
    after_s: f64,
    value: impl Fn(&deft_framework::TraceRow) -> f64,
) -> f64 {
    rows.iter()
        .filter(|r| time_s(r) >= after_s)
        .map(value)
        .filter(|v| v.is_finite())
        .reduce(f64::max)
        .unwrap_or(f64::NAN)
}

fn judge(e: &Expectation, outcome: Outcome, m: &Metrics, trace: &Trace) -> ExpectationResult {
    let band = |expectation: String, value: f64, unit: &str, band: BandSpec| ExpectationResult {
        expectation,
        measured: format!("{} {unit}", number(value)).trim_end().to_owned(),
        pass: band.contains(value),
    };
    let outcome_is = |want: &str, pass: bool| ExpectationResult {
        expectation: want.to_owned(),
        measured: outcome.to_string(),
        pass,
    };
    match e {
        Expectation::Succeeded => outcome_is("Succeeded", outcome == Outcome::Succeeded),
        Expectation::Failed => outcome_is("Failed", matches!(outcome, Outcome::Failed(_))),
        Expectation::TimedOut => outcome_is("TimedOut", outcome == Outcome::TimedOut),
        Expectation::PhaseReached(name) => {
            let at = m.phase_entered_s(name);
            ExpectationResult {
                expectation: format!("PhaseReached({name:?})"),
                measured: at.map_or("never entered".into(), |t| format!("entered at {t:.3} s")),
                pass: at.is_some(),
            }
        }
        Expectation::FinishedWithin(Positive(s)) => band(
            format!("FinishedWithin({s} s)"),
            m.end_time_s,
            "s",
            BandSpec::AtMost(*s),
        ),
        Expectation::PeakObjectForceBelow(NonNegative(x)) => band(
            format!("PeakObjectForceBelow({x} N)"),
            m.peak_object_force_n,
            "N",
            BandSpec::AtMost(*x),
        ),
        Expectation::PeakObjectTorqueBelow(NonNegative(x)) => band(
            format!("PeakObjectTorqueBelow({x} N·m)"),
            m.peak_object_torque_nm,
            "N·m",
            BandSpec::AtMost(*x),
        ),
        Expectation::PeakGraspForceBelow(NonNegative(x)) => band(
            format!("PeakGraspForceBelow({x} N)"),
            m.peak_grasp_force_n,
            "N",
            BandSpec::AtMost(*x),
        ),
        Expectation::FinalGraspForce(s) => band(
            format!("FinalGraspForce({} ± {} N)", s.target, s.tolerance),
            m.final_grasp_force_n,
            "N",
            BandSpec::Between(s.target - s.tolerance, s.target + s.tolerance),
        ),
        Expectation::ObjectLiftedAbove(NonNegative(x)) => band(
            format!("ObjectLiftedAbove({x} m)"),
            m.object_lift_m,
            "m",
            BandSpec::AtLeast(*x),
        ),
        Expectation::Metric(s) => band(
            format!("{:?} in {}", s.metric, s.band),
            metric(&s.metric, m, trace),
            "",
            s.band,
        ),
    }
}
