//! Node tests as files (`*.test.ron`): the library passes and covers every shipped
//! primitive and detector with four cases, a wrong expectation fails at its place with
//! both values, bad files are located errors, and `deft run --trace` writes the ticks.

mod common;

use std::collections::HashMap;

use common::*;

use deft_tasks::load::load;
use deft_tasks::spec::{EventSpec, NodeSpec, NodeTestSpec};

const NOMINAL: &str = "library/nodes/make_contact.nominal.test.ron";

fn library_tests() -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("library/nodes");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().ends_with(".test.ron"))
        .collect();
    files.sort();
    files
}

#[test]
fn the_library_of_node_tests_passes() {
    let out = deft(&["test", "library/nodes"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let n = library_tests().len();
    assert!(
        out.stdout.ends_with(&format!("{n} passed, 0 failed\n")),
        "{}",
        out.stdout
    );
}

/// The node kinds that are combinators (tested through the Rust harness and through
/// the subtrees node tests build), not primitives.
const COMBINATORS: [&str; 7] = [
    "Serial",
    "Prioritized",
    "Orthogonal",
    "Fallback",
    "Retry",
    "Timeout",
    "Phases",
];

/// `make_two_finger_contact` → `MakeTwoFingerContact`.
fn camel(snake: &str) -> String {
    snake
        .split('_')
        .map(|w| w[..1].to_uppercase() + &w[1..])
        .collect()
}

#[test]
fn every_primitive_and_detector_has_four_node_tests() {
    // A test's file is named for what it tests (`line_yaw.nominal.test.ron`); that kind
    // is its subject, or runs in the subtree under test (LineYaw needs the nodes that
    // store its points).
    let mut count: HashMap<String, usize> = HashMap::new();
    for path in library_tests() {
        let test = load::<NodeTestSpec>(&path).unwrap_or_else(|d| panic!("{d}"));
        let file = path.file_name().unwrap().to_string_lossy().into_owned();
        let kind = camel(file.split('.').next().unwrap());
        let subject = match (&test.spec.node, &test.spec.event) {
            (Some(n), None) => n.name(),
            (None, Some(e)) => e.name(),
            _ => panic!("{file}: one subject"),
        };
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            subject == kind || text.contains(&format!("{kind}(")),
            "{file} is named for {kind}, which it does not run"
        );
        *count.entry(kind).or_default() += 1;
    }
    let primitives = NodeSpec::docs()
        .into_iter()
        .map(|d| d.name)
        .filter(|n| !COMBINATORS.contains(n));
    let events = EventSpec::docs().into_iter().map(|d| d.name);
    for name in primitives.chain(events) {
        let n = count.get(name).copied().unwrap_or(0);
        assert!(n >= 4, "{name}: {n} node tests, want the four cases");
    }
}

#[test]
fn a_wrong_expectation_fails_at_its_place_with_both_values() {
    let dir = scratch("wrong");
    let text =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(NOMINAL))
            .unwrap();
    let (path, text) = write_edited(
        &dir,
        "wrong.test.ron",
        &text,
        "Command(axis: grip, value: -0.01,",
        "Command(axis: grip, value: -0.02,",
    );
    let out = deft(&["test", path.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    let at = location_of(&path, &text, "Command(axis: grip, value: -0.02");
    assert!(
        out.stdout.contains(&format!(
            "{at}: at t = 0.000 s: expected grip = -0.02000 ± 1.000e-9, got grip = -0.01000"
        )),
        "{}",
        out.stdout
    );
    assert!(
        out.stdout.ends_with("0 passed, 1 failed\n"),
        "{}",
        out.stdout
    );
}

fn check_error(test: &str, from: &str, to: &str, message: &str, at: &str) {
    let dir = scratch(test);
    let text =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(NOMINAL))
            .unwrap();
    let (path, text) = write_edited(&dir, "bad.test.ron", &text, from, to);
    let out = deft(&["test", path.to_str().unwrap()]);
    assert_error_at(&out, message, &location_of(&path, &text, at));
}

#[test]
fn an_expectation_on_an_axis_the_node_does_not_drive_is_a_load_error() {
    check_error(
        "axis",
        "Command(axis: grip, value: -0.01,",
        "Command(axis: vx, value: -0.01,",
        "error: the node commands grip, not `vx`: this expectation could never fail",
        "vx, value",
    );
}

#[test]
fn bad_node_test_files_are_located_errors() {
    check_error(
        "channel",
        "FingerForce(finger: 0",
        "FingerFroce(finger: 0",
        "FingerFroce",
        "FingerFroce",
    );
    check_error(
        "finger",
        "FingerForce(finger: 0",
        "FingerForce(finger: 2",
        "error: there is no finger 2: fingers are 0 and 1",
        "2, force",
    );
    check_error(
        "event_expectation",
        "Status(is: Running, when: Window(until: 0.49)),",
        "Fires(when: Window(until: 0.49)),",
        "error: for a node under test, name the event: `Fires(event: \"Contact\", ...)`",
        "Fires(",
    );
    check_error(
        "window",
        "Window(until: 0.49)),\n        Status(is: Running",
        "Window(at: 0.2, until: 0.49)),\n        Status(is: Running",
        "error: a window is one instant (`at`) or a span (`from`, `until`), not both",
        "Window(at: 0.2",
    );
}

#[test]
fn deft_run_writes_the_ticks_of_a_node_test() {
    let dir = scratch("trace");
    let trace = dir.join("ticks.csv");
    let out = deft(&["run", NOMINAL, "--trace", trace.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stdout
            .contains("5 of 5 expectations held over 101 ticks"),
        "{}",
        out.stdout
    );
    let csv = std::fs::read_to_string(&trace).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 101);
    // Before the touch the jaws close; from 0.5 s finger 1 reads 0.2 N and they stop.
    assert_eq!(rows[10][col("cmd_grip")], "-0.01");
    assert_eq!(rows[60][col("status")], "done");
    assert_eq!(rows[60][col("finger1_force")], "0.2");
    assert_eq!(rows[60][col("cmd_grip")], "0");
}

#[test]
fn deft_check_reads_a_node_test() {
    let out = deft(&["check", NOMINAL]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout
            .starts_with("ok: node test `MakeContact closes until a finger touches, then stops`"),
        "{}",
        out.stdout
    );
}

#[test]
fn a_node_test_too_long_to_run_is_a_located_error() {
    check_error(
        "long",
        "duration: 1.0,",
        "duration: 100000.0,",
        "error: 10000000 ticks (100000 s every 0.01 s) is more than a node test runs (500000)",
        "100000.0",
    );
}
