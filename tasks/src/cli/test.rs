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
    let (mut passed, mut failed, mut bad_input) = (0, 0, false);
    for path in &node_tests {
        match load_and_evaluate(path) {
            Err(d) => {
                failed += 1;
                bad_input = true;
                outln!("ERROR {}", path.display());
                errln!("{d}");
            }
            Ok(report) => {
                let ok = report.failures.is_empty();
                if ok {
                    passed += 1;
                } else {
                    failed += 1;
                }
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
            Err(d) => {
                failed += 1;
                bad_input = true;
                outln!("ERROR {}", path.display());
                errln!("{d}");
            }
            Ok(report) => {
                let ok = report.passed();
                if ok {
                    passed += 1;
                } else {
                    failed += 1;
                }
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
    outln!("{passed} passed, {failed} failed");
    if bad_input {
        Exit::BadInput
    } else if failed > 0 {
        Exit::Failed
    } else {
        Exit::Ok
    }
}
