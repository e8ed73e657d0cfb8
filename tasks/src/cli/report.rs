//! `deft report` (and `deft reproduce --html`): run scenarios and write the HTML report.

use std::path::{Path, PathBuf};

use super::Exit;
use super::batch::{Progress, collect_scenarios, is_node_test};
use crate::analysis::library_rows;
use crate::comparison::load_library;
use crate::evaluate::ThesisRow;
use crate::report::{page, run_all};

/// Runs every scenario under `paths` (node tests are left out: they have no run to
/// show) and writes the report to `out`; the rows of comparison files (run here) and
/// the formula rows of analysis files in the folders given join the summary.
pub fn report(paths: &[PathBuf], out: &Path) -> Exit {
    let scenarios = match collect_scenarios(paths) {
        Ok(found) => found
            .into_iter()
            .filter(|p| !is_node_test(p))
            .collect::<Vec<_>>(),
        Err(missing) => {
            for p in missing {
                errln!("error: `{}` does not exist", p.display());
            }
            return Exit::BadInput;
        }
    };
    let mut bad_input = false;
    let mut comparisons = Vec::new();
    for dir in paths.iter().filter(|p| p.is_dir()) {
        match load_library(dir) {
            Ok(found) => comparisons.extend(found),
            Err((path, d)) => {
                bad_input = true;
                errln!("error in {}:\n{d}", path.display());
            }
        }
    }
    let mut analysis: Vec<ThesisRow> = Vec::new();
    for dir in paths.iter().filter(|p| p.is_dir()) {
        match library_rows(dir) {
            Ok(rows) => analysis.extend(rows),
            Err((path, d)) => {
                bad_input = true;
                errln!("error in {}:\n{d}", path.display());
            }
        }
    }
    if scenarios.is_empty() && analysis.is_empty() && comparisons.is_empty() {
        errln!("error: no scenarios under the paths given");
        return Exit::BadInput;
    }
    let mut progress = Progress::new(scenarios.len(), "scenarios");
    let results = run_all(&scenarios, || progress.advance());
    progress.finish();
    // Comparison rows join the summary before the formula rows, as `deft reproduce`
    // prints them.
    let analysis: Vec<ThesisRow> = super::reproduce::comparison_rows(&comparisons)
        .into_iter()
        .chain(analysis)
        .collect();
    let mut runs = Vec::new();
    for (path, result) in scenarios.iter().zip(results) {
        match result {
            Ok(run) => runs.push(run),
            Err(d) => {
                bad_input = true;
                errln!("error in {}:\n{d}", path.display());
            }
        }
    }
    if let Err(e) = std::fs::write(out, page::html(&runs, &analysis)) {
        errln!("error: cannot write the report to `{}`: {e}", out.display());
        return Exit::BadInput;
    }
    let rows: usize = runs.iter().map(|r| r.report.thesis_rows.len()).sum();
    outln!(
        "report     {} ({} scenarios, {} thesis rows with figures, {} comparison and formula rows)",
        out.display(),
        runs.len(),
        rows,
        analysis.len()
    );
    if bad_input {
        errln!("note: the scenarios above could not be read and are not in the report");
        Exit::BadInput
    } else {
        Exit::Ok
    }
}
