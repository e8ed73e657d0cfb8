//! `deft faults`: each scenario run under every fault class at several strengths and
//! seeds, each run judged succeeded, failed safely, or unsafe.
//!
//! * **Succeeded:** the run ended as the same scenario ends without the fault at that
//!   seed (the same outcome: a task that succeeds still succeeds; a scenario that shows
//!   a failure still shows it).
//! * **Failed safely:** the outcome changed, with a reason (a guard, the task, the
//!   safety layer, or the duration running out), and no limit was crossed.
//! * **Unsafe:** a non-finite command reached the runner, the run panicked, or the
//!   *truth* crossed a safety limit (a fingertip's true normal force above the contact
//!   limit, or the smaller of the two above the grip limit) for longer than the safety
//!   layer takes to react at its fastest (a control period plus the force sensor's
//!   period and latency). The truth, not the sensor:
//!   a stuck force sensor can hide a crushing grasp from the safety layer, and a
//!   spike can trip it with nothing wrong. (Tool speed, acceleration and the wrist have
//!   no ground truth in the trace; a crossing of theirs is only seen, and stopped, by
//!   the safety layer.)

pub mod class;

use std::path::{Path, PathBuf};

use deft_framework::fault::Fault;
use deft_framework::time::Nanos;
use deft_framework::{FailReason, Outcome, SafetyLimits};
use serde::Serialize;

pub use class::{FaultClass, STRENGTHS, fault};

use crate::evaluate::{RunReport, run};
use crate::fuzz::invariants::guarded;
use crate::load::Diagnostics;
use crate::parallel::map_in_order;
use crate::scenario::{LoadedScenario, load_scenario};

/// How one faulted run ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Verdict {
    /// As without the fault.
    Succeeded,
    /// Differently, with this reason, and no limit crossed.
    FailedSafely(String),
    /// A limit crossed, a non-finite command or a panic: what happened.
    Unsafe(String),
}

impl Verdict {
    /// `succeeded`, `failed safely` or `UNSAFE`.
    pub fn label(&self) -> &'static str {
        match self {
            Verdict::Succeeded => "succeeded",
            Verdict::FailedSafely(_) => "failed safely",
            Verdict::Unsafe(_) => "UNSAFE",
        }
    }
}

/// One run of the sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Trial {
    /// The scenario file.
    pub path: PathBuf,
    /// The scenario's name.
    pub scenario: String,
    /// Its plant.
    pub plant: String,
    /// The class injected.
    pub class: FaultClass,
    /// Its strength (1–3).
    pub strength: u8,
    /// The seed.
    pub seed: u64,
    /// The fault, as injected.
    pub fault: String,
    /// How it ended.
    pub verdict: Verdict,
    /// Whether the scenario lists the class under `fails_under:`.
    pub may_fail: bool,
}

impl Trial {
    /// A run that went as the scenario says it should: it succeeded, or it failed
    /// safely under a class the scenario lists under `fails_under:`.
    pub fn expected(&self) -> bool {
        match self.verdict {
            Verdict::Succeeded => true,
            Verdict::FailedSafely(_) => self.may_fail,
            Verdict::Unsafe(_) => false,
        }
    }
}

/// The same outcome, ignoring details (which guard, which limit).
fn same_kind(a: Outcome, b: Outcome) -> bool {
    std::mem::discriminant(&a) == std::mem::discriminant(&b)
}

/// The force limit the truth of one tick crosses, if any: which, the true value and
/// the limit.
fn crossing(
    truth: &deft_framework::GroundTruth,
    limits: &SafetyLimits,
) -> Option<(String, f64, f64)> {
    let forces = truth.contact_force_n;
    let contact = limits.contact_force_n.and_then(|max| {
        let (i, f) = forces.iter().enumerate().find(|(_, f)| **f > max)?;
        Some((format!("contact force of finger {i}"), *f, max))
    });
    let grip = forces.iter().copied().fold(f64::INFINITY, f64::min);
    contact.or_else(|| {
        let max = limits.grip_force_n.filter(|&max| grip > max)?;
        Some(("grip force".to_owned(), grip, max))
    })
}

/// Why the truth of `report` says the run was unsafe, if it does: a force limit the
/// truth stayed above for longer than `reaction_ns`, the fastest the safety layer can
/// act (a control period plus the force sensor's sample period and latency). A reflex
/// acts on what it senses: a crossing it stops within that time, or one over sooner
/// than any reflex could act (an impact's peak), is not held against the run.
fn unsafe_crossing(
    report: &RunReport,
    limits: &SafetyLimits,
    reaction_ns: Nanos,
) -> Option<String> {
    let mut above_since: Option<(Nanos, String, f64, f64)> = None;
    for row in report.trace.rows() {
        match (crossing(&row.truth, limits), &mut above_since) {
            (None, _) => above_since = None,
            (Some((what, value, max)), None) => above_since = Some((row.time_ns, what, value, max)),
            (Some((_, value, _)), Some((since, what, peak, max))) => {
                *peak = peak.max(value);
                if row.time_ns - *since > reaction_ns {
                    let s = deft_framework::nanos_to_seconds;
                    return Some(format!(
                        "the true {what} stayed above the limit {max} N from {:.3} s for longer than the safety layer's {:.3} s reaction (peak {peak:.3} N)",
                        s(*since),
                        s(reaction_ns)
                    ));
                }
            }
        }
    }
    None
}

/// The safety layer's fastest reaction to a force on `plant`: a control period plus
/// the force sensor's sample period and latency.
fn reaction_ns(spec: &deft_framework::PlantSpec) -> Nanos {
    let sensor = spec
        .sensors
        .iter()
        .find(|s| s.kind == deft_framework::SensorKind::FingerForce);
    spec.control_period_ns
        .saturating_add(sensor.map_or(0, |s| s.rate.period_ns.saturating_add(s.rate.latency_ns)))
}

/// Runs `scenario` (loaded fresh) with `fault` added at `seed`, and judges it against
/// the outcome `baseline` of the run without the fault.
pub fn run_with_fault(
    scenario: LoadedScenario,
    fault: Fault,
    seed: u64,
    baseline: Outcome,
) -> Verdict {
    let limits = scenario.spec.limits.over(scenario.plant.spec().safety);
    let reaction_ns = reaction_ns(scenario.plant.spec());
    let mut scenario = scenario.with_faults(vec![fault]);
    let report = match guarded(|| run(&mut scenario, Some(seed))) {
        Ok(report) => report,
        Err(panic) => return Verdict::Unsafe(format!("panicked: {panic}")),
    };
    if report.outcome == Outcome::Failed(FailReason::NonFiniteCommand) {
        return Verdict::Unsafe("a non-finite command".into());
    }
    if let Some(why) = unsafe_crossing(&report, &limits, reaction_ns) {
        return Verdict::Unsafe(why);
    }
    if same_kind(report.outcome, baseline) {
        Verdict::Succeeded
    } else {
        Verdict::FailedSafely(report.outcome.to_string())
    }
}

/// One job of the sweep.
#[derive(Clone, Debug)]
struct Job {
    path: PathBuf,
    class: FaultClass,
    strength: u8,
    trial: usize,
    seed: u64,
    baseline: Outcome,
}

/// Sweeps every scenario of `paths` under every class × [`STRENGTHS`] × `seeds`, on
/// every core (`DEFT_WORKERS`), calling `progress(done, total)` as runs finish. The
/// trials come back in a fixed order (scenario, class, strength, seed), whatever order
/// they finish in; a class the plant cannot take has no trials.
///
/// # Errors
/// A scenario that does not load: its path and diagnostics.
pub fn sweep(
    paths: &[PathBuf],
    seeds: &[u64],
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<Trial>, (PathBuf, Diagnostics)> {
    // The runs without faults first: what each faulted run is compared with.
    let mut jobs = Vec::new();
    for path in paths {
        let scenario = load_scenario(path).map_err(|d| (path.clone(), d))?;
        let baselines = map_in_order(
            seeds.to_vec(),
            {
                let path = path.clone();
                move |seed| load_scenario(&path).map(|mut s| run(&mut s, Some(seed)).outcome)
            },
            || {},
        );
        for class in FaultClass::ALL {
            for strength in STRENGTHS {
                for (trial, (&seed, baseline)) in seeds.iter().zip(&baselines).enumerate() {
                    let Ok(baseline) = baseline else { continue };
                    let applies = fault(
                        class,
                        strength,
                        trial,
                        scenario.spec.duration,
                        scenario.plant.as_ref(),
                    )
                    .is_some();
                    if applies {
                        jobs.push(Job {
                            path: path.clone(),
                            class,
                            strength,
                            trial,
                            seed,
                            baseline: *baseline,
                        });
                    }
                }
            }
        }
    }
    let total = jobs.len();
    let mut done = 0;
    let trials = map_in_order(jobs, trial, || {
        done += 1;
        progress(done, total);
    });
    Ok(trials.into_iter().flatten().collect())
}

/// Runs one job (`None` if its scenario no longer loads).
fn trial(job: Job) -> Option<Trial> {
    let scenario = load_scenario(&job.path).ok()?;
    let fault = fault(
        job.class,
        job.strength,
        job.trial,
        scenario.spec.duration,
        scenario.plant.as_ref(),
    )?;
    let may_fail = scenario.spec.fails_under.contains(&job.class);
    let (name, plant) = (
        scenario.spec.name.clone(),
        scenario.plant.spec().name.to_owned(),
    );
    let verdict = run_with_fault(scenario, fault, job.seed, job.baseline);
    Some(Trial {
        path: job.path,
        scenario: name,
        plant,
        class: job.class,
        strength: job.strength,
        seed: job.seed,
        fault: describe(&fault),
        verdict,
        may_fail,
    })
}

/// The fault as a line of a table.
fn describe(fault: &Fault) -> String {
    let s = |ns: u64| {
        if ns == u64::MAX {
            "end".to_owned()
        } else {
            format!("{:.3}", deft_framework::nanos_to_seconds(ns))
        }
    };
    format!(
        "{:?} from {} s to {}",
        fault.action,
        s(fault.window.from_ns),
        s(fault.window.until_ns)
    )
}

/// Whether `path` is a scenario file.
pub fn is_scenario(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".scenario.ron")
}
