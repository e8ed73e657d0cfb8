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
use crate::measure::meter::MetricMeter;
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
    /// The values of the metrics asked for besides the scenario's (`run_with`'s `also`),
    /// in their order.
    pub also: Vec<f64>,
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
    run_with(scenario, seed, Rows::All, &[], None, &|| false)
}

/// Whether a run keeps its rows in memory. Either way, the outcome, [`Metrics`] and
/// every metric of the scenario's expectations and thesis rows are measured as the run
/// goes ([`MetricMeter`]), so they are the same.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rows {
    /// Every row (the report's figures and the tests read them).
    All,
    /// None: each row goes to the sink (a trace file) and the meters, and the run's
    /// memory does not grow with its length.
    Streamed,
}

/// Runs a loaded scenario, measuring also the metrics `also` (into
/// [`RunReport::also`]), handing every row to `sink` (a trace file) as it is
/// recorded, and asking `stop` before each tick whether to end the run early: then, or
/// if the plant or the task panics, the outcome is [`Outcome::Interrupted`] and the
/// report covers the ticks run until then (the panic's message goes to stderr as
/// usual).
pub fn run_with(
    scenario: &mut LoadedScenario,
    seed: Option<u64>,
    rows: Rows,
    also: &[MetricSpec],
    sink: Option<&mut dyn TraceSink>,
    stop: &dyn Fn() -> bool,
) -> RunReport {
    let seed = seed.unwrap_or(scenario.spec.seed);
    // Checked positive and finite at load; the fallback only guards a huge value.
    let duration_ns = seconds_to_nanos(scenario.spec.duration).unwrap_or(u64::MAX / 4);
    let plant_name = scenario.plant.spec().name;
    let started = Instant::now();
    let limits = scenario.spec.limits.over(scenario.plant.spec().safety);
    let config = RunConfig { duration_ns, seed };
    let ticks = config.max_ticks(scenario.plant.spec().control_period_ns);
    let mut meter = MetricsMeter::default();
    let mut meters = ScenarioMeters::new(&scenario.spec, also, ticks);
    let mut no_sink = NoSink;
    let file: &mut dyn TraceSink = match sink {
        Some(sink) => sink,
        None => &mut no_sink,
    };
    let mut to_file = Tee(&mut meters, file);
    let mut tee = Tee(&mut meter, &mut to_file);
    let (plant, root) = (scenario.plant.as_mut(), scenario.root.as_mut());
    let mut runner = if rows == Rows::All {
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
    let values = meters.values(&metrics);
    report(
        scenario,
        seed,
        plant_name,
        Run {
            outcome,
            trace,
            metrics,
            wall_time_s,
        },
        values,
    )
}

/// What a run produced, before it is judged.
struct Run {
    outcome: Outcome,
    trace: Trace,
    metrics: Metrics,
    wall_time_s: f64,
}

/// Judges a finished run: its expectations and thesis rows; `values` are its metrics'
/// values in [`ScenarioMeters`]' order.
fn report(
    scenario: &LoadedScenario,
    seed: u64,
    plant_name: &'static str,
    run: Run,
    mut values: impl Iterator<Item = f64>,
) -> RunReport {
    let Run {
        outcome,
        trace,
        metrics,
        wall_time_s,
    } = run;
    let expectations = scenario
        .spec
        .expect
        .iter()
        .map(|e| {
            let value = match e {
                Expectation::Metric(_) => values.next().unwrap_or(f64::NAN),
                _ => f64::NAN,
            };
            judge(e, outcome, &metrics, value)
        })
        .collect();
    let thesis_rows = scenario
        .spec
        .reproduces
        .iter()
        .map(|row| {
            let measured = values.next().unwrap_or(f64::NAN);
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
        also: values.collect(),
        stored: scenario.root.stored(),
        wall_time_s,
    }
}

/// The meters of a scenario's metrics, fed every row as the run goes: one per metric
/// expectation, then one per thesis row, then one per metric asked for besides.
struct ScenarioMeters(Vec<MetricMeter>);

impl ScenarioMeters {
    /// Meters for `spec`'s metrics and `also` in a run of at most `ticks` rows.
    fn new(spec: &crate::spec::ScenarioSpec, also: &[MetricSpec], ticks: usize) -> Self {
        let expected = spec.expect.iter().filter_map(|e| match e {
            Expectation::Metric(s) => Some(&s.metric),
            _ => None,
        });
        let rows = spec.reproduces.iter().map(|r| &r.metric);
        ScenarioMeters(
            expected
                .chain(rows)
                .chain(also)
                .map(|m| MetricMeter::new(m, ticks))
                .collect(),
        )
    }

    /// The values, in the meters' order, once the run has ended.
    fn values(mut self, metrics: &Metrics) -> std::vec::IntoIter<f64> {
        self.0.iter_mut().for_each(MetricMeter::finish);
        let values: Vec<f64> = self.0.iter().map(|m| m.value(metrics)).collect();
        values.into_iter()
    }
}

impl TraceSink for ScenarioMeters {
    fn record(&mut self, trace: &Trace, row: &deft_framework::TraceRow) {
        for meter in &mut self.0 {
            meter.record(trace, row);
        }
    }
}

/// Judges one expectation; `value` is its metric's value for a metric expectation.
fn judge(e: &Expectation, outcome: Outcome, m: &Metrics, value: f64) -> ExpectationResult {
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
        Expectation::Metric(s) => band(format!("{:?} in {}", s.metric, s.band), value, "", s.band),
    }
}
