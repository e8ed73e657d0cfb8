//! Task diagrams, drawn as Groot2 and py_trees draw behaviour trees: the node tree top
//! down, each box with its node's kind and the parameters the file wrote, and each phase
//! machine as its phases in a row with an arrow per transition, labelled with its event.
//!
//! [`svg`] gives a self-contained SVG (for a report to embed inline), [`dot`] the same
//! graph in Graphviz dot, and [`Diagram`] the model both draw, with its text tree
//! ([`Diagram::text`]). A node's kind and parameters come from its form's derived
//! `Debug` ([`value`]), so a node added to the registry is drawn with no code here.
//!
//! ```
//! use deft_tasks::diagram;
//! use deft_tasks::load::{parse, Parsed};
//! use deft_tasks::source::SourceFile;
//! use deft_tasks::spec::TaskSpec;
//!
//! let file = SourceFile::from_text(
//!     "t.task.ron",
//!     r#"Task(name: "reach", root: Serial([MoveTo(target: (0.1, 0.0, 0.2)), MakeContact()]))"#,
//! );
//! let task: Parsed<TaskSpec> = parse(file).unwrap();
//! let svg = diagram::svg(&task.spec);
//! assert!(svg.starts_with("<svg") && svg.contains("target: (0.1, 0, 0.2)"));
//! assert_eq!(diagram::Diagram::of(&task.spec).node_count(), 3);
//! ```

mod dot;
mod layout;
mod model;
mod params;
mod svg;
mod text;
pub mod value;

pub use model::{Diagram, Machine, Node, Phase, Role, Target, Transition, UNKNOWN_OUTCOME};
pub use svg::escape;

use std::path::Path;

use crate::load::{Diagnostics, FileKind, Parsed, load, sniff};
use crate::scenario::{check_task, load_scenario};
use crate::source::{MAX_SOURCE_BYTES, SourceFile};
use crate::spec::{ScenarioSpec, TaskSource, TaskSpec};

/// The diagram of the task a file holds, checked as `deft check` checks it (a scenario
/// with its plant), with each outcome named as written.
pub fn of_file(path: &Path) -> Result<Diagram, Diagnostics> {
    let file = SourceFile::load(path, MAX_SOURCE_BYTES)?;
    match sniff(&file)? {
        FileKind::Task => {
            let task = check_task(path, None)?.task;
            Ok(Diagram::read(&task.spec, &task.checker()))
        }
        FileKind::Scenario => {
            load_scenario(path)?;
            let scenario: Parsed<ScenarioSpec> = load(path)?;
            match &scenario.spec.task {
                TaskSource::Inline(task) => {
                    let mut text = scenario.checker();
                    text.push(deft_framework::form::Seg::Field("task"));
                    Ok(Diagram::read(task, &text))
                }
                TaskSource::File(file) => {
                    let task_path = path.parent().unwrap_or(Path::new(".")).join(file);
                    let task = check_task(&task_path, None)?.task;
                    Ok(Diagram::read(&task.spec, &task.checker()))
                }
            }
        }
        FileKind::NodeTest => Err(crate::source::Diagnostic::at_offset(
            &file,
            0,
            "`deft show` draws a task or a scenario's task; this is a node test",
        )
        .into()),
    }
}

/// `task` as a self-contained SVG document (see [`Diagram::svg`]).
pub fn svg(task: &TaskSpec) -> String {
    Diagram::of(task).svg()
}

/// `task` as a Graphviz dot graph (see [`Diagram::dot`]).
pub fn dot(task: &TaskSpec) -> String {
    Diagram::of(task).dot()
}

impl Diagram {
    /// The diagram as a self-contained SVG document: explicit size and view box,
    /// `font-family="sans-serif"`, one `<g class="node …">` per tree node, one
    /// `<g class="phase">` per phase, one `<g class="outcome">` per outcome and one
    /// `<g class="transition">` per transition.
    pub fn svg(&self) -> String {
        svg::svg(self)
    }

    /// The diagram as a Graphviz `digraph`: nodes `nodeN`, `phaseN` and `outcomeN`,
    /// an edge per parent and child and per phase and its node, a labelled edge per
    /// transition, each phase machine a cluster.
    pub fn dot(&self) -> String {
        dot::dot(self)
    }

    /// The diagram as an indented text tree.
    pub fn text(&self) -> String {
        text::text(self)
    }
}
