//! `deft reproduce`.

use std::path::PathBuf;

use super::Exit;
use super::batch::{Progress, collect_scenarios, is_node_test, run_all};
use crate::analysis::library_rows;
use crate::comparison::{Comparison, load_library, rows_with_progress};
use crate::evaluate::ThesisRow;
use crate::sweep::{RowSpread, SeedRange, sweep};

/// The folder of shipped scenarios: `tasks/library` under the current folder if there
/// is one (a checkout), else the one this program was built from.
pub fn library() -> PathBuf {
    let local = PathBuf::from("tasks/library");
    if local.is_dir() {
        local
    } else {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("library")
    }
}

/// Whether a row of `figure` measured by `scenario` is asked for.
fn matches(figure: &str, scenario: &str, filter: Option<&str>) -> bool {
    filter.is_none_or(|f| {
        let f = f.to_lowercase();
        figure.to_lowercase().contains(&f) || scenario.to_lowercase().contains(&f)
    })
}

/// Rows of cells as a text table under `header`, columns as wide as their contents.
fn table<const N: usize>(header: [&str; N], cells: &[[String; N]]) -> String {
    let header = header.map(str::to_owned);
    let mut widths = header.clone().map(|h| h.chars().count());
    for row in cells {
        for (w, c) in widths.iter_mut().zip(row) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |row: &[String; N]| {
        let padded: Vec<String> = row
            .iter()
            .zip(widths)
            .map(|(c, w)| format!("{c}{}", " ".repeat(w - c.chars().count())))
            .collect();
        padded.join("  ").trim_end().to_owned()
    };
    std::iter::once(line(&header))
        .chain(cells.iter().map(line))
        .collect::<Vec<_>>()
        .join("\n")
}

/// One run's rows: the thesis's value beside deft's.
fn rows_table(rows: &[ThesisRow]) -> String {
    let cells: Vec<[String; 8]> = rows
        .iter()
        .map(|r| {
            [
                r.figure.clone(),
                r.scenario.clone(),
                r.plant.clone(),
                r.quantity.clone(),
                r.thesis.clone(),
                super::number(r.measured),
                r.band.clone(),
                r.result().to_owned(),
            ]
        })
        .collect();
    table(
        [
            "figure", "scenario", "plant", "quantity", "thesis", "deft", "band", "result",
        ],
        &cells,
    )
}

/// A sweep's rows: pass count and spread of deft's value beside the thesis's.
fn spreads_table(rows: &[RowSpread]) -> String {
    let cells: Vec<[String; 11]> = rows
        .iter()
        .map(|r| {
            [
                r.figure.clone(),
                r.scenario.clone(),
                r.plant.clone(),
                r.quantity.clone(),
                r.thesis.clone(),
                r.band.clone(),
                format!("{}/{}", r.passed, r.seeds),
                super::number(r.min),
                super::number(r.median),
                super::number(r.max),
                r.result().to_owned(),
            ]
        })
        .collect();
    table(
        [
            "figure", "scenario", "plant", "quantity", "thesis", "band", "in band", "min",
            "median", "max", "result",
        ],
        &cells,
    )
}

/// Prints `rows` as JSON or as a table; the exit says whether all `pass`.
fn print<T: serde::Serialize>(rows: &[T], json: bool, table: impl Fn(&[T]) -> String) -> bool {
    if !json {
        outln!("{}", table(rows));
        return true;
    }
    match serde_json::to_string_pretty(rows) {
        Ok(text) => {
            outln!("{text}");
            true
        }
        Err(e) => {
            errln!("error: {e}");
            false
        }
    }
}

/// Runs the shipped scenarios that reproduce thesis results and prints their rows:
/// once at each scenario's own seed, or over every seed of `seeds` with each row's
/// pass count and spread.
pub fn reproduce(filter: Option<&str>, json: bool, seeds: Option<SeedRange>) -> Exit {
    let library = library();
    let Ok(scenarios) = collect_scenarios(std::slice::from_ref(&library)) else {
        errln!(
            "error: the scenario library {} is missing",
            library.display()
        );
        return Exit::BadInput;
    };
    let scenarios: Vec<_> = scenarios.into_iter().filter(|p| !is_node_test(p)).collect();
    // Analysis rows (formulas, not runs) come after the scenarios' rows.
    let analysis = match library_rows(&library) {
        Ok(rows) => rows
            .into_iter()
            .filter(|r| matches(&r.figure, &r.scenario, filter))
            .collect(),
        Err((path, d)) => {
            errln!("error in {}:\n{d}", path.display());
            return Exit::BadInput;
        }
    };
    // Comparison files (rows over several runs) load with every scenario they name
    // before anything runs; only the rows the filter keeps are run.
    let comparisons: Vec<Comparison> = match load_library(&library) {
        Ok(found) => found
            .into_iter()
            .map(|mut c| {
                let name = c.spec.name.clone();
                c.spec
                    .reproduces
                    .retain(|r| matches(&r.figure, &name, filter));
                c
            })
            .filter(|c| !c.spec.reproduces.is_empty())
            .collect(),
        Err((path, d)) => {
            errln!("error in {}:\n{d}", path.display());
            return Exit::BadInput;
        }
    };
    let later = Later {
        comparisons,
        analysis,
    };
    match seeds {
        None => reproduce_once(&scenarios, later, filter, json),
        Some(seeds) => reproduce_over(&scenarios, later, filter, json, seeds),
    }
}

/// The rows printed after the scenarios' own, which do not depend on `--seeds`:
/// comparisons (their seeds are their own), then analysis formulas.
struct Later {
    comparisons: Vec<Comparison>,
    analysis: Vec<ThesisRow>,
}

impl Later {
    /// Runs the comparisons and gives their rows, then the analysis rows.
    fn rows(self) -> Vec<ThesisRow> {
        let mut rows = comparison_rows(&self.comparisons);
        rows.extend(self.analysis);
        rows
    }
}

/// Runs every comparison's run sets (with a progress bar) and gives their rows, in
/// file order.
pub(super) fn comparison_rows(comparisons: &[Comparison]) -> Vec<ThesisRow> {
    let total = comparisons.iter().map(Comparison::run_count).sum();
    let mut progress = Progress::new(total, "comparison runs");
    let rows = comparisons
        .iter()
        .flat_map(|c| rows_with_progress(c, || progress.advance()))
        .collect();
    progress.finish();
    rows
}

fn no_match(filter: Option<&str>) -> Exit {
    errln!("error: no thesis rows match `{}`", filter.unwrap_or(""));
    Exit::BadInput
}

fn reproduce_once(scenarios: &[PathBuf], later: Later, filter: Option<&str>, json: bool) -> Exit {
    let mut rows = Vec::new();
    let mut bad_input = false;
    for (path, result) in scenarios.iter().zip(run_all(scenarios)) {
        match result {
            Ok(report) => rows.extend(
                report
                    .thesis_rows
                    .into_iter()
                    .filter(|r| matches(&r.figure, &r.scenario, filter)),
            ),
            Err(d) => {
                bad_input = true;
                errln!("error in {}:\n{d}", path.display());
            }
        }
    }
    rows.extend(later.rows());
    if rows.is_empty() && !bad_input {
        return no_match(filter);
    }
    if !print(&rows, json, rows_table) {
        return Exit::Failed;
    }
    if bad_input {
        Exit::BadInput
    } else if !rows.iter().any(ThesisRow::fails) {
        Exit::Ok
    } else {
        Exit::Failed
    }
}

fn reproduce_over(
    scenarios: &[PathBuf],
    later: Later,
    filter: Option<&str>,
    json: bool,
    seeds: SeedRange,
) -> Exit {
    let mut progress = Progress::new(scenarios.len() * seeds.count() as usize, "runs");
    let swept = sweep(scenarios, seeds, || progress.advance());
    progress.finish();
    let rows: Vec<RowSpread> = match swept {
        Ok(rows) => rows
            .into_iter()
            .filter(|r| matches(&r.figure, &r.scenario, filter))
            .chain(
                later
                    .rows()
                    .into_iter()
                    .map(|r| RowSpread::seed_independent(&r, seeds)),
            )
            .collect(),
        Err((path, d)) => {
            errln!("error in {}:\n{d}", path.display());
            return Exit::BadInput;
        }
    };
    if rows.is_empty() {
        return no_match(filter);
    }
    if !print(&rows, json, spreads_table) {
        return Exit::Failed;
    }
    if !rows.iter().any(RowSpread::fails) {
        Exit::Ok
    } else {
        Exit::Failed
    }
}
