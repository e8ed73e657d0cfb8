//! `deft test`.

use std::path::PathBuf;

use super::Exit;
use super::batch::{collect_scenarios, is_node_test, run_all};
use super::node_test::{failure_line, load_and_evaluate};

/// Runs every scenario and node test under `paths` and checks their expectations.
pub fn test(paths: &[PathBuf]) -> Exit {
    let found = match collect_scenarios(paths) {
        Ok(s) => s,
        Err(missing) => {
            for m in missing {
                errln!("error: no such file or folder: {}", m.display());
            }
            return Exit::BadInput;
        }
    };
    if found.is_empty() {
        let searched: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        errln!(
            "error: found no scenario (`*.scenario.ron`) or node test (`*.test.ron`) under {}\n  = help: `deft test` runs scenario and node-test files; a task file is run through a scenario that names it",
            searched.join(", ")
        );
        return Exit::BadInput;
    }
    let (node_tests, scenarios): (Vec<PathBuf>, Vec<PathBuf>) =
        found.into_iter().partition(|p| is_node_test(p));
    let mut tally = Tally::default();
    for path in &node_tests {
        match load_and_evaluate(path) {
            Err(d) => tally.bad_input(path, &d),
            Ok(report) => {
                let ok = tally.count(report.failures.is_empty());
                outln!(
                    "{} {} ({}): {} of {} expectations",
                    if ok { "PASS " } else { "FAIL " },
                    report.name,
                    path.display(),
                    report.expectations - report.failures.len(),
                    report.expectations
                );
                for (at, f) in &report.failures {
                    outln!("        {}", failure_line(at, f));
                }
            }
        }
    }
    for (path, result) in scenarios.iter().zip(run_all(&scenarios)) {
        match result {
            Err(d) => tally.bad_input(path, &d),
            Ok(report) => {
                let ok = tally.count(report.passed());
                outln!(
                    "{} {} ({}): {} at {:.3} s",
                    if ok { "PASS " } else { "FAIL " },
                    report.scenario,
                    path.display(),
                    report.outcome,
                    report.metrics.end_time_s
                );
                for e in report.expectations.iter().filter(|e| !e.pass) {
                    outln!(
                        "        expected {}, measured {}",
                        e.expectation,
                        e.measured
                    );
                }
                for r in report.thesis_rows.iter().filter(|r| r.fails()) {
                    outln!(
                        "        {} {}: measured {}, band {}",
                        r.figure,
                        r.quantity,
                        super::number(r.measured),
                        r.band
                    );
                }
            }
        }
    }
    outln!("{} passed, {} failed", tally.passed, tally.failed);
    if tally.bad_input {
        Exit::BadInput
    } else if tally.failed > 0 {
        Exit::Failed
    } else {
        Exit::Ok
    }
}

/// How many files passed and failed, and whether any was bad input.
#[derive(Default)]
struct Tally {
    passed: usize,
    failed: usize,
    bad_input: bool,
}

impl Tally {
    /// Counts a file that ran; returns whether it passed.
    fn count(&mut self, ok: bool) -> bool {
        if ok {
            self.passed += 1;
        } else {
            self.failed += 1;
        }
        ok
    }

    /// Counts a file that could not be loaded, and prints why.
    fn bad_input(&mut self, path: &std::path::Path, d: &crate::load::Diagnostics) {
        self.failed += 1;
        self.bad_input = true;
        outln!("ERROR {}", path.display());
        errln!("{d}");
    }
}
