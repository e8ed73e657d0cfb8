//! `deft check`.

use std::path::Path;

use super::Exit;
use crate::load::{FileKind, sniff};
use crate::plants::{PLANT_NAMES, default_plant};
use crate::scenario::{check_task, load_scenario};
use crate::source::{MAX_SOURCE_BYTES, SourceFile, did_you_mean};
use crate::spec::NodeSpec;

fn count_nodes(n: &NodeSpec) -> usize {
    1 + match n {
        NodeSpec::Phases(p) => p.phases.iter().map(|ph| count_nodes(&ph.run)).sum(),
        other => other
            .children()
            .map_or(0, |c| c.iter().map(count_nodes).sum()),
    }
}

fn describe_root(root: &NodeSpec) -> String {
    let nodes = count_nodes(root);
    match root {
        NodeSpec::Phases(p) => {
            let names: Vec<&str> = p.phases.iter().map(|ph| ph.name.as_str()).collect();
            format!(
                "{nodes} nodes in {} phases ({})",
                names.len(),
                names.join(", ")
            )
        }
        _ => format!("{nodes} nodes"),
    }
}

/// Validates a task or scenario file.
pub fn check(path: &Path, plant_name: Option<&str>) -> Exit {
    let kind = match SourceFile::load(path, MAX_SOURCE_BYTES).and_then(|f| sniff(&f)) {
        Ok(kind) => kind,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    let plant = match plant_name {
        None => None,
        Some(name) => match default_plant(name) {
            Some(p) => Some(p),
            None => {
                let help = did_you_mean(name, PLANT_NAMES)
                    .map_or(String::new(), |h| format!("\n  = help: {h}"));
                errln!("error: unknown plant `{name}`{help}");
                return Exit::BadInput;
            }
        },
    };
    match kind {
        FileKind::Task => match check_task(path, plant.as_deref()) {
            Ok(task) => {
                let against = plant.as_ref().map_or(
                    " (not checked against a plant: use --plant NAME)".to_owned(),
                    |p| format!(", checked against plant {}", p.spec().name),
                );
                outln!(
                    "ok: task `{}` in {}: {}{against}",
                    task.spec.name,
                    path.display(),
                    describe_root(&task.spec.root)
                );
                Exit::Ok
            }
            Err(d) => {
                errln!("{d}");
                Exit::BadInput
            }
        },
        FileKind::Scenario => {
            if plant_name.is_some() {
                errln!("note: --plant is for task files; a scenario names its own plant");
            }
            match load_scenario(path) {
                Ok(s) => {
                    outln!(
                        "ok: scenario `{}` in {}: plant {}, seed {}, duration {} s, {} expectations, {} thesis rows",
                        s.spec.name,
                        path.display(),
                        s.plant.spec().name,
                        s.spec.seed,
                        s.spec.duration,
                        s.spec.expect.len(),
                        s.spec.reproduces.len()
                    );
                    Exit::Ok
                }
                Err(d) => {
                    errln!("{d}");
                    Exit::BadInput
                }
            }
        }
    }
}
