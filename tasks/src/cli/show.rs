//! `deft show`: a task's diagram, as a text tree, an SVG or a Graphviz dot file.

use std::path::Path;

use super::Exit;
use crate::diagram::Diagram;
use crate::load::{Diagnostics, FileKind, Parsed, load, sniff};
use crate::scenario::{check_task, load_scenario};
use crate::source::{MAX_SOURCE_BYTES, SourceFile};
use crate::spec::{ScenarioSpec, TaskSource};

/// Draws the task of a task or scenario file: to `svg` and `dot` when given, else as a
/// text tree on standard output.
pub fn show(path: &Path, svg: Option<&Path>, dot: Option<&Path>) -> Exit {
    let diagram = match read(path) {
        Ok(d) => d,
        Err(e) => {
            errln!("{e}");
            return Exit::BadInput;
        }
    };
    if svg.is_none() && dot.is_none() {
        super::output::out(&diagram.text());
        return Exit::Ok;
    }
    let outputs = [
        (svg, Diagram::svg as fn(&Diagram) -> String),
        (dot, Diagram::dot),
    ];
    for (out, render) in outputs {
        let Some(out) = out else { continue };
        if let Err(e) = std::fs::write(out, render(&diagram)) {
            errln!("error: cannot write {}: {e}", out.display());
            return Exit::BadInput;
        }
        outln!("wrote {}", out.display());
    }
    Exit::Ok
}

/// The diagram of the task a file holds, checked as `deft check` checks it (a scenario
/// with its plant), with each outcome named as written.
fn read(path: &Path) -> Result<Diagram, Diagnostics> {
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
