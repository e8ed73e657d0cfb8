//! `deft reproduce`.

use std::path::PathBuf;

use super::Exit;
use super::batch::{collect_scenarios, run_all};
use crate::evaluate::ThesisRow;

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

fn matches(row: &ThesisRow, filter: Option<&str>) -> bool {
    filter.is_none_or(|f| {
        let f = f.to_lowercase();
        row.figure.to_lowercase().contains(&f) || row.scenario.to_lowercase().contains(&f)
    })
}

/// The rows as a text table, columns as wide as their contents.
fn table(rows: &[ThesisRow]) -> String {
    let cells: Vec<[String; 7]> = rows
        .iter()
        .map(|r| {
            [
                r.figure.clone(),
                r.scenario.clone(),
                r.quantity.clone(),
                r.thesis.clone(),
                super::number(r.measured),
                r.band.clone(),
                if r.pass { "pass" } else { "FAIL" }.to_owned(),
            ]
        })
        .collect();
    let header = [
        "figure", "scenario", "quantity", "thesis", "deft", "band", "result",
    ]
    .map(str::to_owned);
    let mut widths = header.clone().map(|h| h.chars().count());
    for row in &cells {
        for (w, c) in widths.iter_mut().zip(row) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |row: &[String; 7]| {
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

/// Runs the shipped scenarios that reproduce thesis results and prints their rows.
pub fn reproduce(filter: Option<&str>, json: bool) -> Exit {
    let library = library();
    let scenarios = match collect_scenarios(std::slice::from_ref(&library)) {
        Ok(s) => s,
        Err(_) => {
            errln!(
                "error: the scenario library {} is missing",
                library.display()
            );
            return Exit::BadInput;
        }
    };
    let mut rows = Vec::new();
    let mut bad_input = false;
    for (path, result) in scenarios.iter().zip(run_all(&scenarios)) {
        match result {
            Ok(report) => rows.extend(
                report
                    .thesis_rows
                    .into_iter()
                    .filter(|r| matches(r, filter)),
            ),
            Err(d) => {
                bad_input = true;
                errln!("error in {}:\n{d}", path.display());
            }
        }
    }
    if rows.is_empty() && !bad_input {
        errln!("error: no thesis rows match `{}`", filter.unwrap_or(""));
        return Exit::BadInput;
    }
    if json {
        match serde_json::to_string_pretty(&rows) {
            Ok(text) => outln!("{text}"),
            Err(e) => {
                errln!("error: {e}");
                return Exit::Failed;
            }
        }
    } else {
        outln!("{}", table(&rows));
    }
    if bad_input {
        Exit::BadInput
    } else if rows.iter().all(|r| r.pass) {
        Exit::Ok
    } else {
        Exit::Failed
    }
}
