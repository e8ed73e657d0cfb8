//! Running many scenarios at once (see [`crate::parallel`]), with a progress bar.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use crate::evaluate::{RunReport, run};
use crate::load::{Diagnostics, files_under};
use crate::parallel::map_in_order;
use crate::scenario::load_scenario;

/// Every `*.scenario.ron` and `*.test.ron` under `paths` (a file is taken as it is),
/// sorted, or the paths that do not exist.
pub fn collect_scenarios(paths: &[PathBuf]) -> Result<Vec<PathBuf>, Vec<PathBuf>> {
    let mut found = Vec::new();
    let mut missing = Vec::new();
    for p in paths {
        if p.is_dir() {
            files_under(p, &is_runnable, &mut found);
        } else if p.is_file() {
            found.push(p.clone());
        } else {
            missing.push(p.clone());
        }
    }
    if !missing.is_empty() {
        return Err(missing);
    }
    found.sort();
    found.dedup();
    Ok(found)
}

/// Whether `deft test` runs the file: a scenario or a node test.
fn is_runnable(path: &Path) -> bool {
    let name = path.to_string_lossy();
    name.ends_with(".scenario.ron") || name.ends_with(".test.ron")
}

/// Whether the file is a node test (by its name).
pub fn is_node_test(path: &Path) -> bool {
    path.to_string_lossy().ends_with(".test.ron")
}

/// Loads and runs a scenario.
pub fn load_and_run(path: &Path) -> Result<RunReport, Diagnostics> {
    let mut scenario = load_scenario(path)?;
    Ok(run(&mut scenario, None))
}

/// Loads and runs every scenario concurrently; results in the order of `paths`.
pub fn run_all(paths: &[PathBuf]) -> Vec<Result<RunReport, Diagnostics>> {
    let mut progress = Progress::new(paths.len(), "scenarios");
    let results = map_in_order(
        paths.to_vec(),
        |path| load_and_run(&path),
        || progress.advance(),
    );
    progress.finish();
    results
}

/// A progress bar on standard error, only when it is a terminal.
pub struct Progress {
    total: usize,
    what: &'static str,
    done: usize,
    shown: bool,
}

impl Progress {
    /// A bar over `total` jobs of `what` (`"scenarios"`, `"runs"`).
    pub fn new(total: usize, what: &'static str) -> Self {
        let shown = std::io::stderr().is_terminal() && total > 1;
        let p = Progress {
            total,
            what,
            done: 0,
            shown,
        };
        p.draw();
        p
    }

    /// One more job done.
    pub fn advance(&mut self) {
        self.done += 1;
        self.draw();
    }

    fn draw(&self) {
        if !self.shown {
            return;
        }
        const WIDTH: usize = 30;
        let filled = WIDTH * self.done / self.total.max(1);
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r[{}{}] {}/{} {}",
            "#".repeat(filled),
            "-".repeat(WIDTH - filled),
            self.done,
            self.total,
            self.what
        );
        let _ = err.flush();
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if self.shown {
            let _ = write!(std::io::stderr(), "\r{}\r", " ".repeat(60));
        }
    }
}
