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

/// Loads a shipped scenario, panicking with its diagnostics if it does not load.
pub fn scenario(file: &str) -> LoadedScenario {
    load_scenario(&library(file)).unwrap_or_else(|d| panic!("{file} loads:\n{d}"))
}
