//! `deft check`.

use std::path::Path;

use super::Exit;
use crate::analysis::{ANALYSIS_SUFFIX, load_analysis, rows};
use crate::comparison::{COMPARISON_SUFFIX, load_comparison};
use crate::load::{FileKind, sniff};
use crate::registry::PlantChoice;
use crate::scenario::{check_task, load_scenario};
use crate::source::{MAX_SOURCE_BYTES, SourceFile, did_you_mean};

fn describe(nodes: usize, phases: &[String]) -> String {
    if phases.is_empty() {
        format!("{nodes} nodes")
    } else {
        format!(
            "{nodes} nodes in {} phases ({})",
            phases.len(),
            phases.join(", ")
        )
    }
}

/// Validates a task, scenario, analysis or comparison file.
pub fn check(path: &Path, plant_name: Option<&str>) -> Exit {
    if path.to_string_lossy().ends_with(ANALYSIS_SUFFIX) {
        return check_analysis(path);
    }
    if path.to_string_lossy().ends_with(COMPARISON_SUFFIX) {
        return check_comparison(path);
    }
    let kind = match SourceFile::load(path, MAX_SOURCE_BYTES).and_then(|f| sniff(&f)) {
        Ok(kind) => kind,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    let plant = match plant_name {
        None => None,
        Some(name) => match PlantChoice::default_plant(name) {
            Some(Ok(p)) => Some(p),
            Some(Err(e)) => {
                errln!("error: plant `{name}` cannot be built with its defaults: {e}");
                return Exit::BadInput;
            }
            None => {
                let help = did_you_mean(name, PlantChoice::NAMES)
                    .map_or(String::new(), |h| format!("\n  = help: {h}"));
                errln!("error: unknown plant `{name}`{help}");
                return Exit::BadInput;
            }
        },
    };
    match kind {
        FileKind::Task => match check_task(path, plant.as_deref()) {
            Ok(checked) => {
                let (task, nodes, phases) = (checked.task, checked.nodes, checked.phases);
                for w in &checked.warnings {
                    errln!("{w}");
                }
                let against = plant.as_ref().map_or(
                    " (not checked against a plant: use --plant NAME)".to_owned(),
                    |p| format!(", checked against plant {}", p.spec().name),
                );
                outln!(
                    "ok: task `{}` in {}: {}{against}",
                    task.spec.name,
                    path.display(),
                    describe(nodes, &phases)
                );
                Exit::Ok
            }
            Err(d) => {
                errln!("{d}");
                Exit::BadInput
            }
        },
        FileKind::NodeTest => match crate::node_test::load_node_test(path) {
            Ok(t) => {
                outln!(
                    "ok: node test `{}` in {}: {} channels, {} expectations",
                    t.spec.name,
                    path.display(),
                    t.spec.percepts.len(),
                    t.spec.expect.len()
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
                    for w in &s.warnings {
                        errln!("{w}");
                    }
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

/// Validates an analysis file (`*.analysis.ron`) and says how many of its rows are in band.
fn check_analysis(path: &Path) -> Exit {
    match load_analysis(path) {
        Ok(spec) => {
            let rows = rows(&spec);
            let in_band = rows.iter().filter(|r| r.pass).count();
            outln!(
                "ok: analysis `{}` in {}: {} thesis rows, {in_band} in band",
                spec.name,
                path.display(),
                rows.len()
            );
            Exit::Ok
        }
        Err(d) => {
            errln!("{d}");
            Exit::BadInput
        }
    }
}

/// Validates a comparison file (`*.comparison.ron`) and every scenario it names, without
/// running them (that is `deft reproduce NAME`'s work, and may take long).
fn check_comparison(path: &Path) -> Exit {
    match load_comparison(path) {
        Ok(c) => {
            for w in &c.warnings {
                errln!("{w}");
            }
            outln!(
                "ok: comparison `{}` in {}: {} run sets, {} runs, {} thesis rows (checked, not run)",
                c.spec.name,
                path.display(),
                c.spec.runs.len(),
                c.run_count(),
                c.spec.reproduces.len()
            );
            Exit::Ok
        }
        Err(d) => {
            errln!("{d}");
            Exit::BadInput
        }
    }
}
