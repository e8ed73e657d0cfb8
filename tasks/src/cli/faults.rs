//! `deft faults`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use super::Exit;
use super::batch::{Progress, collect_scenarios};
use crate::fault_sweep::{FaultClass, Trial, Verdict, is_scenario, sweep};
use crate::sweep::SeedRange;

/// Runs every scenario under `paths` under every fault class at three strengths and
/// each seed of `seeds`, and prints one line per scenario and class: how many runs
/// succeeded, failed safely, or were unsafe. Exit 1 if any was unsafe, or failed under
/// a class its scenario does not list under `fails_under:`.
pub fn faults(paths: &[PathBuf], seeds: SeedRange, json: bool) -> Exit {
    let scenarios: Vec<PathBuf> = match collect_scenarios(paths) {
        Ok(found) => found.into_iter().filter(|p| is_scenario(p)).collect(),
        Err(missing) => {
            for m in missing {
                errln!("error: no such file or folder: {}", m.display());
            }
            return Exit::BadInput;
        }
    };
    if scenarios.is_empty() {
        errln!("error: found no scenario (`*.scenario.ron`) under the paths given");
        return Exit::BadInput;
    }
    let seeds: Vec<u64> = seeds.seeds().collect();
    let mut bar: Option<Progress> = None;
    let trials = match sweep(&scenarios, &seeds, |done, total| {
        bar.get_or_insert_with(|| Progress::new(total, "faulted runs"))
            .advance();
        let _ = done;
    }) {
        Ok(trials) => trials,
        Err((path, d)) => {
            errln!("{d}");
            errln!("error: {} does not load", path.display());
            return Exit::BadInput;
        }
    };
    if let Some(bar) = &bar {
        bar.finish();
    }
    if json {
        match serde_json::to_string_pretty(&trials) {
            Ok(text) => outln!("{text}"),
            Err(e) => {
                errln!("error: {e}");
                return Exit::Failed;
            }
        }
    } else {
        print_table(&trials);
    }
    let bad = trials.iter().any(|t| !t.expected());
    if bad { Exit::Failed } else { Exit::Ok }
}

/// Counts per verdict.
#[derive(Default)]
struct Counts {
    succeeded: usize,
    failed_safely: usize,
    unsafe_: usize,
    unexpected: usize,
    may_fail: bool,
}

fn print_table(trials: &[Trial]) {
    let mut rows: BTreeMap<(String, FaultClass), (String, String, Counts)> = BTreeMap::new();
    for t in trials {
        let key = (t.path.display().to_string(), t.class);
        let row = rows
            .entry(key)
            .or_insert_with(|| (t.scenario.clone(), t.plant.clone(), Counts::default()));
        let c = &mut row.2;
        c.may_fail = t.may_fail;
        match &t.verdict {
            Verdict::Succeeded => c.succeeded += 1,
            Verdict::FailedSafely(_) => c.failed_safely += 1,
            Verdict::Unsafe(_) => c.unsafe_ += 1,
        }
        c.unexpected += usize::from(!t.expected());
    }
    outln!(
        "{:<34} {:<11} {:<14} {:>4} {:>9} {:>13} {:>6}  note",
        "scenario",
        "plant",
        "class",
        "runs",
        "succeeded",
        "failed safely",
        "unsafe"
    );
    let mut total = Counts::default();
    for ((_, class), (scenario, plant, c)) in &rows {
        let runs = c.succeeded + c.failed_safely + c.unsafe_;
        let note = match (c.unexpected, c.may_fail) {
            (0, true) => "fails_under lists it",
            (0, false) => "",
            (_, _) => "UNEXPECTED",
        };
        outln!(
            "{:<34} {:<11} {:<14} {:>4} {:>9} {:>13} {:>6}  {note}",
            scenario,
            plant,
            class.name(),
            runs,
            c.succeeded,
            c.failed_safely,
            c.unsafe_
        );
        total.succeeded += c.succeeded;
        total.failed_safely += c.failed_safely;
        total.unsafe_ += c.unsafe_;
        total.unexpected += c.unexpected;
    }
    outln!(
        "{} faulted runs: {} succeeded, {} failed safely, {} unsafe; {} unexpected",
        trials.len(),
        total.succeeded,
        total.failed_safely,
        total.unsafe_,
        total.unexpected
    );
    for t in trials.iter().filter(|t| !t.expected()) {
        let why = match &t.verdict {
            Verdict::FailedSafely(why) | Verdict::Unsafe(why) => why.as_str(),
            Verdict::Succeeded => "",
        };
        outln!(
            "  {} {} ({}), strength {}, seed {}: {}: {why}",
            t.verdict.label(),
            t.scenario,
            t.class.name(),
            t.strength,
            t.seed,
            t.fault
        );
    }
}
