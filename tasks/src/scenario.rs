//! Loading a scenario: its file, its task (a file beside it or inline), its plant, and
//! the checks of the task against that plant.

use std::path::{Path, PathBuf};

use deft_framework::fault::{Fault, FaultSpec, FaultyPlant};
use deft_framework::form::Seg;
use deft_framework::{Node, Plant};

use crate::build::{build_task, build_task_counting};
use crate::check::Checker;
use crate::load::{Diagnostics, Parsed, load, parse};
use crate::source::{Diagnostic, MAX_SOURCE_BYTES, SourceFile};
use crate::spec::{ScenarioSpec, TaskSource, TaskSpec};

/// A scenario ready to run.
pub struct LoadedScenario {
    /// The scenario file.
    pub path: PathBuf,
    /// What it says.
    pub spec: ScenarioSpec,
    /// Its plant, built.
    pub plant: Box<dyn Plant>,
    /// Its task's root node, built and checked against the plant.
    pub root: Box<dyn Node>,
    /// What the checks warn of (the task still runs).
    pub warnings: Vec<Diagnostic>,
}

impl LoadedScenario {
    /// The scenario with `faults` injected into its plant, after those its file lists.
    pub fn with_faults(self, faults: Vec<Fault>) -> LoadedScenario {
        LoadedScenario {
            plant: Box::new(FaultyPlant::new(self.plant, faults)),
            ..self
        }
    }
}

/// Loads a scenario file and everything it refers to.
pub fn load_scenario(path: &Path) -> Result<LoadedScenario, Diagnostics> {
    load_scenario_source(SourceFile::load(path, MAX_SOURCE_BYTES)?)
}

/// Loads a scenario from text already read (a sweep's variant of a scenario file): a
/// task file it names is found relative to `file.path`, as for the file itself.
pub fn load_scenario_source(file: SourceFile) -> Result<LoadedScenario, Diagnostics> {
    let path = file.path.clone();
    let path = path.as_path();
    let parsed: Parsed<ScenarioSpec> = parse(file)?;
    let mut c = parsed.checker();
    let plant = c.field("plant", |c| match parsed.spec.plant.build() {
        Ok(plant) => Some(plant),
        Err(e) => {
            c.report(e);
            None
        }
    });
    let plant = plant.map(|plant| with_faults(plant, &parsed.spec, &mut c));
    check_plot_names(&parsed.spec, &mut c);
    let mut errors = std::mem::take(&mut c.errors);
    let mut warnings = Vec::new();
    let root = match (&parsed.spec.task, &plant) {
        (_, None) => None,
        (TaskSource::Inline(task), Some(plant)) => {
            let root = c.field("task", |c| build_task(task, c, Some(plant.spec())));
            errors.append(&mut c.errors);
            warnings.append(&mut c.warnings);
            root
        }
        (TaskSource::File(file), Some(plant)) => {
            let task_path = path.parent().unwrap_or(Path::new(".")).join(file);
            if !task_path.is_file() {
                c.field("task", |c| {
                    c.error(
                        format!(
                            "task file `{file}` not found (looked for {})",
                            task_path.display()
                        ),
                        Some("the path is relative to the scenario file".into()),
                    )
                });
                errors.append(&mut c.errors);
                return Err(Diagnostics(errors));
            }
            match load::<TaskSpec>(&task_path) {
                Ok(task) => {
                    let mut tc = task.checker();
                    let root = build_task(&task.spec, &mut tc, Some(plant.spec()));
                    errors.append(&mut tc.errors);
                    warnings.append(&mut tc.warnings);
                    root
                }
                Err(mut d) => {
                    errors.append(&mut d.0);
                    None
                }
            }
        }
    };
    drop(c);
    match (plant, root) {
        (Some(plant), Some(root)) if errors.is_empty() => Ok(LoadedScenario {
            path: path.to_owned(),
            spec: parsed.spec,
            plant,
            root,
            warnings,
        }),
        _ => Err(Diagnostics(errors)),
    }
}

/// `plant` with the scenario's faults injected ([`FaultyPlant`]), each checked against
/// it: a fault on a sensor the plant lacks, an axis it does not actuate, or a
/// disturbance it cannot take is a located error at the fault.
fn with_faults(plant: Box<dyn Plant>, spec: &ScenarioSpec, c: &mut Checker) -> Box<dyn Plant> {
    if spec.faults.is_empty() {
        return plant;
    }
    let faults: Vec<Fault> = spec.faults.iter().map(FaultSpec::fault).collect();
    for (i, fault) in faults.iter().enumerate() {
        if let Err(problem) = fault.check(plant.as_ref()) {
            c.push(Seg::Field("faults"));
            c.push(Seg::Index(i));
            c.error(problem, None);
            c.pop();
            c.pop();
        }
    }
    Box::new(FaultyPlant::new(plant, faults))
}

/// Every thesis row's `plot:` names one of the scenario's plots, of the row's figure.
fn check_plot_names(spec: &ScenarioSpec, c: &mut Checker) {
    let names: Vec<&str> = (spec.plots.iter())
        .filter(|p| !p.name.is_empty())
        .map(|p| p.name.as_str())
        .collect();
    for (i, row) in spec.reproduces.iter().enumerate() {
        if row.plot.is_empty() {
            continue;
        }
        let found = spec.plots.iter().find(|p| p.name == row.plot);
        let problem = match found {
            None => format!("the scenario has no plot named `{}`", row.plot),
            Some(p) if p.figure != row.figure => format!(
                "the plot `{}` draws {}, not this row's {}",
                row.plot, p.figure, row.figure
            ),
            Some(_) => continue,
        };
        let help = crate::source::suggest::did_you_mean(&row.plot, &names);
        c.push(Seg::Field("reproduces"));
        c.push(Seg::Index(i));
        c.field("plot", |c| c.error(problem, help));
        c.pop();
        c.pop();
    }
}

/// A task file that passed its checks.
pub struct CheckedTask {
    /// The task.
    pub task: Parsed<TaskSpec>,
    /// How many nodes its tree has.
    pub nodes: usize,
    /// Its root's phase names.
    pub phases: Vec<String>,
    /// What the checks warn of.
    pub warnings: Vec<Diagnostic>,
}

/// Loads a task file and checks it (against a plant when given).
pub fn check_task(path: &Path, plant: Option<&dyn Plant>) -> Result<CheckedTask, Diagnostics> {
    let task: Parsed<TaskSpec> = load(path)?;
    let mut c: Checker = task.checker();
    let (root, nodes) = build_task_counting(&task.spec, &mut c, plant.map(|p| p.spec()));
    let (errors, warnings) = (c.errors, c.warnings);
    match root {
        Some(root) if errors.is_empty() => Ok(CheckedTask {
            phases: root.phase_names(),
            task,
            nodes,
            warnings,
        }),
        _ => Err(Diagnostics(errors)),
    }
}
