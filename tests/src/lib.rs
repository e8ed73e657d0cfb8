//! deft-tests: end-to-end tests that run shipped scenarios and check their outcomes.
//! This library only holds what the tests share.

#![warn(missing_docs)]

use std::path::PathBuf;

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
    let mut text = std::fs::read_to_string(&path).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{file} has no `{from}`");
        text = text.replacen(from, to, 1);
    }
    let dir = path.parent().unwrap().to_string_lossy().into_owned();
    text = text.replace("task: \"", &format!("task: \"{dir}/"));
    // One file per call: tests running at once in one process may edit the same
    // scenario the same way, and one writing the file while another reads it gave the
    // reader an empty file.
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let mut tag = std::collections::hash_map::DefaultHasher::new();
    std::hash::Hash::hash(&(file, edits), &mut tag);
    let out = std::env::temp_dir().join(format!(
        "deft_edited_{}_{call}_{:x}.scenario.ron",
        std::process::id(),
        std::hash::Hasher::finish(&tag)
    ));
    std::fs::write(&out, text).unwrap();
    load_scenario(&out).unwrap_or_else(|d| panic!("{file} loads:\n{d}"))
}

/// Loads a shipped scenario, panicking with its diagnostics if it does not load.
pub fn scenario(file: &str) -> LoadedScenario {
    load_scenario(&library(file)).unwrap_or_else(|d| panic!("{file} loads:\n{d}"))
}
