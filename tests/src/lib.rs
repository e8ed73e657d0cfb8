//! deft-tests: end-to-end tests that run shipped scenarios and check their outcomes.
//! This library only holds what the tests share.

#![warn(missing_docs)]

use std::path::PathBuf;

use deft_framework::Outcome;
use deft_tasks::evaluate::{RunReport, run};
use deft_tasks::scenario::{LoadedScenario, load_scenario};

/// Path of a file in the shipped scenario library (`tasks/library`).
pub fn library(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tasks/library")
        .join(file)
}

/// Loads shipped scenario `file` with `edits` (text replacements, each of a text the
/// file must contain) applied: the way a test removes a scenario's physics. The edited
/// copy is written to the temporary directory with its task named by full path.
pub fn scenario_with(file: &str, edits: &[(&str, &str)]) -> LoadedScenario {
    let path = library(file);
    let text = edited(file, std::fs::read_to_string(&path).unwrap(), edits);
    let dir = path.parent().unwrap().to_string_lossy().into_owned();
    let text = text.replace("task: \"", &format!("task: \"{dir}/"));
    load_copy(file, &text)
}

/// Loads shipped scenario `file` with its task file's text edited by `task_edits` (each
/// a text the task must contain, replaced wherever it occurs): the way a test takes a
/// modality out of a task.
/// The edited task is written beside the scenario's edited copy.
pub fn scenario_with_task(file: &str, task_edits: &[(&str, &str)]) -> LoadedScenario {
    let path = library(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let task_name = text
        .split("task: \"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .unwrap_or_else(|| panic!("{file} names no task file"))
        .to_owned();
    let task_path = path.parent().unwrap().join(&task_name);
    // Every occurrence: a task names a modality in each phase that uses it.
    let mut task = std::fs::read_to_string(&task_path).unwrap();
    for (from, to) in task_edits {
        assert!(task.contains(from), "{task_name} has no `{from}`");
        task = task.replace(from, to);
    }
    let task_copy = temp_copy(&task_name, task_edits, "task", &task);
    let text = text.replace(
        &format!("task: \"{task_name}\""),
        &format!("task: \"{}\"", task_copy.display()),
    );
    load_copy(file, &text)
}

/// `text` (of `file`) with each edit applied once; each must find its text.
fn edited(file: &str, mut text: String, edits: &[(&str, &str)]) -> String {
    for (from, to) in edits {
        assert!(text.contains(from), "{file} has no `{from}`");
        text = text.replacen(from, to, 1);
    }
    text
}

/// Writes `text`, an edited copy of scenario `file`, to the temporary directory and
/// loads it.
fn load_copy(file: &str, text: &str) -> LoadedScenario {
    let out = temp_copy(file, text, "scenario", text);
    load_scenario(&out).unwrap_or_else(|d| panic!("{file} loads:\n{d}"))
}

/// Writes `text` to a file of the temporary directory of its own, `….{kind}.ron`, named
/// from `key` (what it was made from) and this call.
fn temp_copy(name: &str, key: impl std::hash::Hash, kind: &str, text: &str) -> PathBuf {
    // One file per call: tests running at once in one process may edit the same file
    // the same way, and one writing the file while another reads it gave the reader
    // an empty file.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let mut tag = std::collections::hash_map::DefaultHasher::new();
    std::hash::Hash::hash(&(name, key), &mut tag);
    let out = std::env::temp_dir().join(format!(
        "deft_edited_{}_{call}_{:x}.{kind}.ron",
        std::process::id(),
        std::hash::Hasher::finish(&tag)
    ));
    std::fs::write(&out, text).unwrap();
    out
}

/// Runs shipped scenario `file` at `seed` with `edits` applied (as [`scenario_with`]);
/// it must succeed.
pub fn run_succeeding(file: &str, seed: u64, edits: &[(&str, &str)]) -> RunReport {
    let report = run(&mut scenario_with(file, edits), Some(seed));
    assert_eq!(report.outcome, Outcome::Succeeded, "{file} seed {seed}");
    report
}

/// The value of `report`'s thesis row whose quantity starts with `quantity`.
pub fn row(report: &RunReport, quantity: &str) -> f64 {
    report
        .thesis_rows
        .iter()
        .find(|r| r.quantity.starts_with(quantity))
        .unwrap_or_else(|| panic!("no row `{quantity}`"))
        .measured
}

/// Loads a shipped scenario, panicking with its diagnostics if it does not load.
pub fn scenario(file: &str) -> LoadedScenario {
    load_scenario(&library(file)).unwrap_or_else(|d| panic!("{file} loads:\n{d}"))
}
