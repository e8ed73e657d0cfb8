//! The checks of a comparison file after it was read, each located at the value it is
//! about: the plant is one deft has, run-set names are unique, every scenario exists
//! and loads, every `run:` names a run set, and `Sd` has two seeds to work with.

use std::path::{Path, PathBuf};

use deft_framework::form::{FormError, Seg};

use super::spec::{ComparisonSpec, Statistic};
use crate::check::Checker;
use crate::load::Parsed;
use crate::registry::PlantChoice;
use crate::scenario::load_scenario;
use crate::source::{Diagnostic, did_you_mean};

/// What the checks found: each run set's scenario file (resolved), errors (in this
/// file, then those of scenarios that do not load) and warnings.
pub struct Checked {
    /// Each run set's scenario file, in `runs:` order.
    pub scenarios: Vec<PathBuf>,
    /// Errors, in order of discovery.
    pub errors: Vec<Diagnostic>,
    /// Warnings: printed, but the comparison still runs.
    pub warnings: Vec<Diagnostic>,
}

/// Runs every check on a parsed comparison file.
pub fn check(parsed: &Parsed<ComparisonSpec>) -> Checked {
    let spec = &parsed.spec;
    let mut c = parsed.checker();
    let mut scenario_errors = Vec::new();
    check_plant(spec, &mut c);
    let scenarios = check_run_sets(spec, &parsed.file.path, &mut c, &mut scenario_errors);
    check_rows(spec, &mut c);
    let mut errors = std::mem::take(&mut c.errors);
    errors.append(&mut scenario_errors);
    Checked {
        scenarios,
        errors,
        warnings: std::mem::take(&mut c.warnings),
    }
}

/// `plant:` is a plant deft has, so the rows' plant column means something.
fn check_plant(spec: &ComparisonSpec, c: &mut Checker) {
    if !PlantChoice::NAMES.contains(&spec.plant.as_str()) {
        let help = did_you_mean(&spec.plant, PlantChoice::NAMES);
        c.field("plant", |c| {
            c.error(format!("unknown plant `{}`", spec.plant), help)
        });
    }
}

/// Each run set: a name not used before, a scenario file that exists and loads (its
/// own errors follow, in `scenario_errors`), on the comparison's plant (a warning
/// otherwise). Returns each run set's resolved scenario path.
fn check_run_sets(
    spec: &ComparisonSpec,
    path: &Path,
    c: &mut Checker,
    scenario_errors: &mut Vec<Diagnostic>,
) -> Vec<PathBuf> {
    let dir = path.parent().unwrap_or(Path::new("."));
    c.push(Seg::Field("runs"));
    let mut resolved = Vec::with_capacity(spec.runs.len());
    for (i, runs) in spec.runs.iter().enumerate() {
        if let Some(first) = spec.runs[..i].iter().position(|r| r.name == runs.name) {
            c.report(
                FormError::new(format!("a second run set named `{}`", runs.name))
                    .at(&[Seg::Index(i), Seg::Field("name")])
                    .also_at(&[Seg::Index(first), Seg::Field("name")], "first named here")
                    .with_help("give each run set its own name"),
            );
        }
        c.push(Seg::Index(i));
        let scenario = dir.join(&runs.scenario);
        c.field("scenario", |c| {
            if !scenario.is_file() {
                c.error(
                    format!(
                        "scenario file `{}` not found (looked for {})",
                        runs.scenario,
                        scenario.display()
                    ),
                    Some("the path is relative to the comparison file".into()),
                );
                return;
            }
            match load_scenario(&scenario) {
                Ok(loaded) => {
                    let on = loaded.plant.spec().name;
                    if on != spec.plant {
                        c.warn(FormError::new(format!(
                            "`{}` runs on plant {on}, not on this comparison's {}",
                            runs.scenario, spec.plant
                        )));
                    }
                }
                Err(mut d) => {
                    c.error(
                        format!("scenario `{}` does not load", runs.scenario),
                        Some("its own errors follow".into()),
                    );
                    scenario_errors.append(&mut d.0);
                }
            }
        });
        resolved.push(scenario);
        c.pop();
    }
    c.pop();
    resolved
}

/// Every `run:` of every row names a run set, `Sd` reads at least two seeds, and every
/// run set is read by some row (a warning otherwise: it would run for nothing).
fn check_rows(spec: &ComparisonSpec, c: &mut Checker) {
    let names: Vec<&str> = spec.runs.iter().map(|r| r.name.as_str()).collect();
    let mut used = vec![false; spec.runs.len()];
    c.push(Seg::Field("reproduces"));
    for (i, row) in spec.reproduces.iter().enumerate() {
        c.push(Seg::Index(i));
        c.push(Seg::Field("metric"));
        for (at, stat, over) in row.metric.leaves() {
            let Some(set) = names.iter().position(|n| *n == over.run) else {
                let mut e = FormError::new(format!("no run set is named `{}`", over.run)).at(&[
                    at.as_slice(),
                    &[Seg::Field("run")],
                ]
                .concat());
                e.help = did_you_mean(&over.run, &names);
                c.report(e);
                continue;
            };
            used[set] = true;
            let (first, last) = spec.runs[set].seeds;
            if stat == Statistic::Sd && first == last {
                c.report(
                    FormError::new(format!(
                        "a sample standard deviation needs at least two seeds; `{}` has one",
                        over.run
                    ))
                    .at(&at)
                    .with_help("widen the run set's `seeds:`"),
                );
            }
        }
        c.pop();
        c.pop();
    }
    c.pop();
    c.push(Seg::Field("runs"));
    for (i, runs) in spec.runs.iter().enumerate() {
        if !used[i] {
            c.warn(
                FormError::new(format!(
                    "no row reads the run set `{}`: it is not run",
                    runs.name
                ))
                .at(&[Seg::Index(i), Seg::Field("name")]),
            );
        }
    }
    c.pop();
}
