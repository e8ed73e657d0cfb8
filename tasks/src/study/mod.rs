//! Monte-Carlo sweeps (`deft sweep SWEEP.ron`): one scenario run as many trials, each at
//! a seed and with numbers of its plant, world or task varied, on every core; a table
//! with one row per trial and a summary per group. (The seed sweeps of
//! `deft reproduce --seeds` are [`crate::sweep`].)
//!
//! A trial's seed and values come from its number alone ([`SweepPlan::trial`]), and the
//! table is in trial order, so the results never depend on the number of workers, the
//! order trials finish in, or how the trials are sharded: [`Shard`] `K/N` runs the trials
//! whose number is `K − 1` modulo `N`, and [`merge`] puts the shards' tables back into
//! the table of the whole sweep.

mod plan;
mod spec;
mod summary;
mod table;
mod vary;

use std::str::FromStr;

pub use plan::{MAX_TRIALS, SweepPlan, Trial, load_sweep};
pub use spec::{GridSpec, NormalSpec, SeedsSpec, SweepSpec, UniformSpec, VarySpec};
pub use summary::{GroupSummary, Spread, summarise, text as summary_text};
pub use table::{Table, TrialRow};
pub use vary::{NumberSpot, PathError, find_number, parse_path};

use crate::evaluate::{self, Rows};
use crate::parallel::map_in_order;
use crate::scenario::load_scenario_source;

/// A deterministic slice of a sweep: the `index`-th (from 1) of `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which slice, from 1.
    pub index: u64,
    /// How many slices.
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Whether trial `trial` is in this slice.
    pub fn holds(self, trial: u64) -> bool {
        trial % self.count == self.index - 1
    }
}

impl FromStr for Shard {
    type Err = String;

    fn from_str(text: &str) -> Result<Shard, String> {
        let bad = || format!("`{text}` is not a shard: write K/N, K from 1 to N (`--shard 2/4`)");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (k.trim().parse::<u64>(), n.trim().parse::<u64>());
        match (index, count) {
            (Ok(index), Ok(count)) if index >= 1 && index <= count => Ok(Shard { index, count }),
            _ => Err(bad()),
        }
    }
}

/// The names of the measured columns of a sweep: the run's metrics, its thesis rows,
/// the sweep's `report:` metrics.
fn measured_columns(plan: &SweepPlan, thesis: &[String]) -> Vec<String> {
    let metrics = [
        "end_time_s",
        "peak_object_force_n",
        "peak_object_torque_nm",
        "peak_grasp_force_n",
        "final_grasp_force_n",
        "object_lift_m",
        "final_object_yaw_deg",
    ];
    (metrics.iter().map(|m| (*m).to_owned()))
        .chain(thesis.iter().map(|t| format!("thesis: {t}")))
        .chain(plan.spec.report.iter().map(|m| format!("report: {m:?}")))
        .collect()
}

/// Runs one trial: the scenario with the trial's values written in, at its seed;
/// `None` if `stop` said to stop before or during it.
fn run_trial(
    plan: &SweepPlan,
    trial: &Trial,
    stop: fn() -> bool,
) -> Result<Option<TrialRow>, String> {
    if stop() {
        return Ok(None);
    }
    let mut scenario =
        load_scenario_source(plan.scenario_text(trial)).map_err(|d| d.to_string())?;
    let report = evaluate::run_with(
        &mut scenario,
        Some(trial.seed),
        Rows::Streamed,
        &plan.spec.report,
        None,
        &stop,
    );
    if report.outcome == deft_framework::Outcome::Interrupted && stop() {
        return Ok(None);
    }
    let m = &report.metrics;
    let mut numbers = trial.values.clone();
    numbers.extend([
        m.end_time_s,
        m.peak_object_force_n,
        m.peak_object_torque_nm,
        m.peak_grasp_force_n,
        m.final_grasp_force_n,
        m.object_lift_m,
        m.final_object_yaw_deg,
    ]);
    numbers.extend(report.thesis_rows.iter().map(|r| r.measured));
    numbers.extend(&report.also);
    Ok(Some(TrialRow {
        trial: trial.index,
        seed: trial.seed,
        group: plan.group_label(trial),
        outcome: report.outcome.to_string(),
        passed: report.passed(),
        numbers,
    }))
}

/// The names of the scenario's thesis rows ("figure quantity"), from trial 0's file (a
/// sweep varies numbers, never which rows a scenario has).
fn thesis_names(plan: &SweepPlan) -> Result<Vec<String>, String> {
    let scenario =
        load_scenario_source(plan.scenario_text(&plan.trial(0))).map_err(|d| d.to_string())?;
    Ok((scenario.spec.reproduces.iter())
        .map(|r| format!("{} {}", r.figure, r.quantity))
        .collect())
}

/// Runs the trials of `shard` on every core (`DEFT_WORKERS` of them), calling `done`
/// once per finished trial, and gives their table in trial order. Once `stop` says so
/// (a signal), no trial starts and those running end; the table then holds the trials
/// that finished, fewer than the shard's.
pub fn run(
    plan: &SweepPlan,
    shard: Shard,
    stop: fn() -> bool,
    done: impl FnMut(),
) -> Result<Table, String> {
    let trials: Vec<u64> = (0..plan.trials()).filter(|&t| shard.holds(t)).collect();
    let shared = std::sync::Arc::new(plan.clone());
    let results = map_in_order(
        trials,
        move |index| run_trial(&shared, &shared.trial(index), stop),
        done,
    );
    let mut rows = Vec::with_capacity(results.len());
    for result in results {
        rows.extend(result?);
    }
    let thesis = thesis_names(plan)?;
    Ok(Table {
        varied: plan.spec.vary.iter().map(|v| v.path().to_owned()).collect(),
        measured: measured_columns(plan, &thesis),
        rows,
    })
}

/// Puts shards' tables back into the table of the whole sweep: the same columns, the
/// rows in trial order, each trial once, none missing.
pub fn merge(shards: Vec<Table>) -> Result<Table, String> {
    let mut shards = shards.into_iter();
    let mut merged = shards.next().ok_or("no shard to merge")?;
    for (i, shard) in shards.enumerate() {
        if shard.varied != merged.varied || shard.measured != merged.measured {
            return Err(format!(
                "shard {} has other columns than shard 1: not a shard of the same sweep",
                i + 2
            ));
        }
        merged.rows.extend(shard.rows);
    }
    merged.rows.sort_by_key(|r| r.trial);
    for (expected, row) in merged.rows.iter().enumerate() {
        match row.trial.cmp(&(expected as u64)) {
            std::cmp::Ordering::Equal => {}
            std::cmp::Ordering::Less => {
                return Err(format!("trial {} is in more than one shard", row.trial));
            }
            std::cmp::Ordering::Greater => {
                return Err(format!(
                    "trial {expected} is in no shard: is a shard missing?"
                ));
            }
        }
    }
    Ok(merged)
}
