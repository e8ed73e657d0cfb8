//! `deft report`: one self-contained HTML file (inline SVG and CSS, one optional inline
//! script, nothing fetched) of runs and the thesis figures they reproduce. Per scenario:
//! the phase timeline with its events, the task's diagram (see [`crate::diagram`]), the figure of each thesis row
//! plotted as the scenario file declares it (`plots: [...]`) beside the thesis's value,
//! the band and deft's value, tactile frames at first contact and peak load, and the
//! command against the measured motion. A summary of every row comes first, each row
//! linking to its figure.

pub mod chart;
pub mod figure;
pub mod motion;
pub mod page;
pub mod series;
pub mod tactile;
pub mod timeline;

use std::path::{Path, PathBuf};

pub use crate::diagram::escape;
use crate::diagram::{Diagram, of_file};
use crate::evaluate::{RunReport, run};
use crate::load::Diagnostics;
use crate::parallel::map_in_order;
use crate::scenario::load_scenario;
use crate::spec::{PlotSpec, ScenarioSpec};

/// One scenario, run, with what its report needs from its files.
pub struct ScenarioRun {
    /// The scenario file.
    pub path: PathBuf,
    /// What it says (its plots among it).
    pub spec: ScenarioSpec,
    /// Its task's diagram.
    pub diagram: Diagram,
    /// What the run produced.
    pub report: RunReport,
}

/// The plot that draws `spec`'s `row`-th thesis row, if it declares one: the plot the
/// row names, else the first of its figure.
pub fn plot_for(spec: &ScenarioSpec, row: usize) -> Option<&PlotSpec> {
    let thesis = spec.reproduces.get(row)?;
    let plots = &spec.plots;
    if thesis.plot.is_empty() {
        plots.iter().find(|p| p.figure == thesis.figure)
    } else {
        plots.iter().find(|p| p.name == thesis.plot)
    }
}

/// Loads and runs a scenario, keeping its spec and task for the report.
pub fn load_and_run(path: &Path) -> Result<ScenarioRun, Diagnostics> {
    let mut scenario = load_scenario(path)?;
    let diagram = of_file(path)?;
    let report = run(&mut scenario, None);
    Ok(ScenarioRun {
        path: path.to_owned(),
        spec: scenario.spec,
        diagram,
        report,
    })
}

/// Loads and runs every scenario on every core; results in the order of `paths`.
pub fn run_all(paths: &[PathBuf], advance: impl FnMut()) -> Vec<Result<ScenarioRun, Diagnostics>> {
    map_in_order(paths.to_vec(), |path| load_and_run(&path), advance)
}
