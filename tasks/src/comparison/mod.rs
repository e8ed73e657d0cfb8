//! Thesis rows that combine several runs: `*.comparison.ron` files, each a
//! `Comparison(name:, plant:, runs: [Runs(...)], reproduces: [Thesis(...)])`. A run set
//! is one scenario at each seed of a range; a row's metric is a statistic (`Mean`,
//! `Sd`, `Min`, `Max`, `MeanAbs`) of a run metric over a run set's seeds, or a `Ratio`
//! or `Difference` of two such values: "mean ± sd over five seeded trials" (Fig 4.4),
//! orderings between controllers, "peak force with touch ≤ 0.6 × with force-float"
//! (Fig 4.8).
//!
//! The run metric is any [`MetricSpec`] a scenario's own thesis rows can name, measured
//! by the same meters in the same run ([`run_with`] with [`Rows::Streamed`]): there is
//! one way to measure a metric. Each run set used by a row runs once per seed, on every
//! core, and all rows that read it share those runs; the seed replaces the scenario's
//! own, as `deft reproduce --seeds` does. The rows do not depend on `--seeds` (their
//! seeds are their own), so over a sweep every seed has their one value, as analysis
//! rows do.
//!
//! Why a file kind of its own rather than a field of a scenario: a comparison reads
//! several scenarios (one per controller), and the same scenario may serve several
//! comparisons; a scenario file stays one run.

mod spec;
mod stats;
mod validate;

use std::path::{Path, PathBuf};

pub use spec::{
    ComparisonMetric, ComparisonRowSpec, ComparisonSpec, Leaf, MAX_SEEDS_PER_RUN_SET, OverRunsSpec,
    RunsSpec, Statistic,
};

use crate::evaluate::{Rows, ThesisRow, run_with};
use crate::load::{Diagnostics, files_under, load};
use crate::parallel::map_in_order;
use crate::scenario::load_scenario;
use crate::source::Diagnostic;
use crate::spec::MetricSpec;

/// How a comparison file's name ends.
pub const COMPARISON_SUFFIX: &str = ".comparison.ron";

/// A comparison file, loaded and checked: ready to run.
pub struct Comparison {
    /// The file.
    pub path: PathBuf,
    /// What it says. A caller may drop rows (`spec.reproduces.retain(..)`) before
    /// [`rows`]: only the run sets the remaining rows read are run.
    pub spec: ComparisonSpec,
    /// Each run set's scenario file, resolved against the comparison's folder, in
    /// `spec.runs` order.
    pub scenarios: Vec<PathBuf>,
    /// What the checks warn of (the comparison still runs).
    pub warnings: Vec<Diagnostic>,
}

impl Comparison {
    /// How many runs [`rows`] makes: each seed of each run set a row reads.
    pub fn run_count(&self) -> usize {
        self.needed()
            .iter()
            .zip(&self.spec.runs)
            .filter(|(metrics, _)| !metrics.is_empty())
            .map(|(_, r)| seed_count(r))
            .sum()
    }

    /// For each run set, the distinct metrics the rows read of it (none: not run).
    fn needed(&self) -> Vec<Vec<MetricSpec>> {
        let mut needed: Vec<Vec<MetricSpec>> = vec![Vec::new(); self.spec.runs.len()];
        for row in &self.spec.reproduces {
            for (_, _, over) in row.metric.leaves() {
                if let Some(set) = self.run_set(&over.run)
                    && !needed[set].contains(&over.of)
                {
                    needed[set].push(over.of.clone());
                }
            }
        }
        needed
    }

    /// The index of the run set named `name`.
    fn run_set(&self, name: &str) -> Option<usize> {
        self.spec.runs.iter().position(|r| r.name == name)
    }
}

/// The number of seeds of a run set (checked at load to be at most
/// [`MAX_SEEDS_PER_RUN_SET`]).
fn seed_count(runs: &RunsSpec) -> usize {
    usize::try_from(runs.seeds.1 - runs.seeds.0).map_or(usize::MAX, |n| n.saturating_add(1))
}

/// Loads a comparison file and checks it, with every scenario it names: errors are
/// located at their line and column (a scenario that does not load is pointed at in
/// `scenario:`, its own errors after).
pub fn load_comparison(path: &Path) -> Result<Comparison, Diagnostics> {
    let parsed = load::<ComparisonSpec>(path)?;
    let checked = validate::check(&parsed);
    if !checked.errors.is_empty() {
        return Err(Diagnostics(checked.errors));
    }
    Ok(Comparison {
        path: path.to_owned(),
        spec: parsed.spec,
        scenarios: checked.scenarios,
        warnings: checked.warnings,
    })
}

/// Runs the comparison's run sets and evaluates its rows.
pub fn rows(comparison: &Comparison) -> Vec<ThesisRow> {
    rows_with_progress(comparison, || ())
}

/// [`rows`], calling `done` once per finished run (a progress bar; there are
/// [`Comparison::run_count`] of them).
pub fn rows_with_progress(comparison: &Comparison, done: impl FnMut()) -> Vec<ThesisRow> {
    let values = measure(comparison, done);
    let spec = &comparison.spec;
    spec.reproduces
        .iter()
        .map(|row| {
            let measured = evaluate(&row.metric, comparison, &values);
            ThesisRow {
                figure: row.figure.clone(),
                scenario: spec.name.clone(),
                plant: spec.plant.clone(),
                quantity: row.quantity.clone(),
                thesis: row.thesis.clone(),
                measured,
                band: row.band.to_string(),
                pass: row.band.contains(measured),
                open: (!row.open.is_empty()).then(|| row.open.clone()),
            }
        })
        .collect()
}

/// What the runs measured: for each run set, each metric it was asked for with its
/// value at each seed, in seed order.
struct Measured(Vec<Vec<(MetricSpec, Vec<f64>)>>);

/// Runs every seed of every run set a row reads, all on every core, measuring the
/// metrics the rows read of it.
fn measure(comparison: &Comparison, done: impl FnMut()) -> Measured {
    let needed = comparison.needed();
    let jobs: Vec<(usize, PathBuf, u64, Vec<MetricSpec>)> = (comparison.spec.runs.iter())
        .zip(&comparison.scenarios)
        .zip(&needed)
        .enumerate()
        .filter(|(_, (_, metrics))| !metrics.is_empty())
        .flat_map(|(set, ((runs, path), metrics))| {
            (runs.seeds.0..=runs.seeds.1)
                .map(move |seed| (set, path.clone(), seed, metrics.clone()))
        })
        .collect();
    let sets: Vec<usize> = jobs.iter().map(|j| j.0).collect();
    let results = map_in_order(
        jobs,
        |(_, path, seed, metrics)| run_once(&path, seed, &metrics),
        done,
    );
    let mut measured: Vec<Vec<(MetricSpec, Vec<f64>)>> = needed
        .into_iter()
        .map(|metrics| metrics.into_iter().map(|m| (m, Vec::new())).collect())
        .collect();
    for (set, values) in sets.into_iter().zip(results) {
        for ((_, per_seed), v) in measured[set].iter_mut().zip(values) {
            per_seed.push(v);
        }
    }
    Measured(measured)
}

/// One run of `path` at `seed`: the values of `metrics`. A scenario that no longer
/// loads (edited since the comparison was checked) gives NaN, so its rows fail.
fn run_once(path: &Path, seed: u64, metrics: &[MetricSpec]) -> Vec<f64> {
    match load_scenario(path) {
        Ok(mut scenario) => {
            run_with(
                &mut scenario,
                Some(seed),
                Rows::Streamed,
                metrics,
                None,
                &|| false,
            )
            .also
        }
        Err(_) => vec![f64::NAN; metrics.len()],
    }
}

/// A comparison metric's value from what the runs measured.
fn evaluate(metric: &ComparisonMetric, comparison: &Comparison, values: &Measured) -> f64 {
    if let Some((stat, over)) = metric.statistic() {
        let per_seed = comparison
            .run_set(&over.run)
            .and_then(|set| values.0[set].iter().find(|(m, _)| *m == over.of))
            .map_or(&[][..], |(_, v)| v.as_slice());
        return stats::statistic(stat, per_seed);
    }
    match metric {
        ComparisonMetric::Ratio(a, b) => stats::ratio(
            evaluate(a, comparison, values),
            evaluate(b, comparison, values),
        ),
        ComparisonMetric::Difference(a, b) => stats::difference(
            evaluate(a, comparison, values),
            evaluate(b, comparison, values),
        ),
        _ => f64::NAN,
    }
}

/// Every `*.comparison.ron` under `dir`, sorted.
pub fn comparison_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    files_under(
        dir,
        &|p| p.to_string_lossy().ends_with(COMPARISON_SUFFIX),
        &mut found,
    );
    found.sort();
    found
}

/// Every comparison under `dir`, loaded, or the first file that does not load with its
/// diagnostics (nothing has run then).
pub fn load_library(dir: &Path) -> Result<Vec<Comparison>, (PathBuf, Diagnostics)> {
    comparison_files(dir)
        .into_iter()
        .map(|path| load_comparison(&path).map_err(|d| (path, d)))
        .collect()
}

/// Every comparison row of the files under `dir`, in file order, or the first file
/// that does not load with its diagnostics (then nothing is run).
pub fn library_rows(dir: &Path) -> Result<Vec<ThesisRow>, (PathBuf, Diagnostics)> {
    Ok(load_library(dir)?.iter().flat_map(rows).collect())
}
