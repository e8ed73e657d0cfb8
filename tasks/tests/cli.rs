//! The `deft` program end to end: exit codes and the error messages bad input gets.

mod common;

use std::path::{Path, PathBuf};

use common::*;

/// The example task with one edit, written to `dir/name`.
fn edited_task(dir: &Path, name: &str, from: &str, to: &str) -> (PathBuf, String) {
    assert!(
        EXAMPLE_TASK.contains(from),
        "the example task contains {from:?}"
    );
    let text = EXAMPLE_TASK.replacen(from, to, 1);
    let path = dir.join(name);
    std::fs::write(&path, &text).unwrap();
    (path, text)
}

/// Bad input: exit 2, the message, the exact location, the offending line shown, a
/// suggestion, and never a panic.
fn assert_bad_input(out: &Output, message: &str, location: &str, help: &str) {
    assert_eq!(
        out.code, 2,
        "exit code 2 for bad input; stderr:\n{}",
        out.stderr
    );
    assert!(
        out.stderr.contains(message),
        "message {message:?} in:\n{}",
        out.stderr
    );
    assert!(
        out.stderr.contains(&format!("--> {location}\n")),
        "location {location} in:\n{}",
        out.stderr
    );
    assert!(
        out.stderr.contains('^'),
        "a caret under the offending line in:\n{}",
        out.stderr
    );
    assert!(
        out.stderr.contains(&format!("= help: {help}")),
        "help {help:?} in:\n{}",
        out.stderr
    );
    assert!(
        !out.stderr.contains("panicked") && !out.stderr.contains("backtrace"),
        "{}",
        out.stderr
    );
}

fn check(path: &Path) -> Output {
    deft(&["check", path.to_str().unwrap(), "--plant", "Integrator"])
}

#[test]
fn syntax_error() {
    let dir = scratch("syntax");
    let (path, text) = edited_task(
        &dir,
        "t.task.ron",
        "name: \"approach\",",
        "name: \"approach\"",
    );
    let out = check(&path);
    // ron points just after the token the comma should follow.
    let after = text.find("name: \"approach\"").unwrap() + "name: \"approach\"".len();
    let location = location_at(&path, &text, after);
    assert_bad_input(
        &out,
        "error: expected comma",
        &location,
        "separate fields and items with `,`",
    );
}

#[test]
fn unknown_node() {
    let dir = scratch("node");
    let (path, text) = edited_task(&dir, "t.task.ron", "MakeContact(", "MakeContcat(");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: unknown node `MakeContcat`",
        &location_of(&path, &text, "MakeContcat"),
        "did you mean `MakeContact`?",
    );
}

#[test]
fn unknown_field() {
    let dir = scratch("field");
    let (path, text) = edited_task(&dir, "t.task.ron", "threshold: 0.05", "threshlod: 0.05");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: unknown field `threshlod` in `MakeContact`",
        &location_of(&path, &text, "threshlod"),
        "did you mean `threshold`?",
    );
}

#[test]
fn orthogonal_overlap() {
    let dir = scratch("overlap");
    let turn = "TurnTo(yaw_deg: 0.0, gain: 4.0, tolerance_deg: 0.2)";
    let (path, text) = edited_task(&dir, "t.task.ron", turn, "MoveTo(target: (0.0, 0.0, 0.1))");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: orthogonal overlap: children 0 and 1 of Orthogonal both command vx vy vz",
        &location_of(&path, &text, "MoveTo(target: (0.0, 0.0, 0.1))"),
        "Orthogonal children must own disjoint axes; to let one act only where the other does not, use Prioritized",
    );
}

#[test]
fn phase_target_that_does_not_exist() {
    let dir = scratch("target");
    let (path, text) = edited_task(&dir, "t.task.ron", "(Done, \"lift\")", "(Done, \"lfit\")");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: there is no phase `lfit` to go to",
        &location_of(&path, &text, "\"lfit\""),
        "did you mean `lift`?",
    );
    // The typo is the one error: no cascade of "unreachable" for the phase it missed.
    assert!(!out.stderr.contains("unreachable"), "{}", out.stderr);
}

#[test]
fn misspelt_end_target() {
    let dir = scratch("succed");
    let (path, text) = edited_task(&dir, "t.task.ron", "(Done, Succeed)", "(Done, Succed)");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: unknown target `Succed`",
        &location_of(&path, &text, "Succed"),
        "did you mean `Succeed`?",
    );
}

#[test]
fn negative_gain() {
    let dir = scratch("negative");
    let (path, text) = edited_task(&dir, "t.task.ron", "gain: 8.0", "gain: -8.0");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: `gain` must not be negative, got -8",
        &location_of(&path, &text, "-8.0"),
        "a negative gain drives away from the goal",
    );
}

#[test]
fn nan() {
    let dir = scratch("nan");
    let (path, text) = edited_task(
        &dir,
        "t.task.ron",
        "tolerance_deg: 0.2",
        "tolerance_deg: NaN",
    );
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: `tolerance_deg` is NaN: every number must be finite",
        &location_of(&path, &text, "NaN"),
        "write a finite number in SI units",
    );
}

#[test]
fn unreachable_phase() {
    let dir = scratch("unreachable");
    let (path, text) = edited_task(&dir, "t.task.ron", "(Done, \"lift\")", "(Done, Succeed)");
    let out = check(&path);
    assert_bad_input(
        &out,
        "error: phase `lift` is unreachable: no transition from `approach` leads to it",
        &location_of(&path, &text, "\"lift\""),
        "add a transition to it, or remove it",
    );
}

#[test]
fn a_sensor_the_plant_lacks() {
    let dir = scratch("sensor");
    let (path, text) = edited_task(
        &dir,
        "t.task.ron",
        "ForceAbove(limit: 8.0)",
        "ForceAbove(limit: 8.0, source: Wrist)",
    );
    let out = check(&path);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains(
            "`ForceAbove` needs a WristForce sensor, which plant `Integrator` does not have"
        ),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains(&location_of(&path, &text, "ForceAbove")),
        "{}",
        out.stderr
    );
}

/// A chapter-4 task (vision, then touch, then force-float) checks clean against the
/// Zebra-Zero; against the integrator, which has no cameras, it is refused at the
/// vision primitive's line and column.
#[test]
fn a_chapter_4_task_checks_against_the_zebra_zero_and_names_what_another_plant_lacks() {
    let dir = scratch("zebra-check");
    let text = "Task(\n    name: \"vision-then-touch\",\n    root: Serial([\n        PointToPoint(gain: 0.8),\n        MakeContact(speed: 0.004, threshold: 0.15),\n        Reorient(rate: 0.1),\n        SensorSpace(force: 0.2),\n        ServoFloat(axes: [vy, vz, wx]),\n    ]),\n)\n";
    let path = dir.join("t.task.ron");
    std::fs::write(&path, text).unwrap();
    let zebra = deft(&["check", path.to_str().unwrap(), "--plant", "ZebraZero"]);
    assert_eq!(zebra.code, 0, "{}", zebra.stderr);
    let out = check(&path);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains(
            "`PointToPoint` needs a StereoCamera sensor, which plant `Integrator` does not have"
        ),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains(&location_of(&path, text, "PointToPoint")),
        "{}",
        out.stderr
    );
}

/// What a task needs that the Zebra-Zero lacks is named at the file's line and column:
/// the planar hand's object-stiffness hold.
#[test]
fn a_task_needing_what_the_zebra_zero_lacks_is_refused_at_its_line_and_column() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("library/hand/hold_block.task.ron");
    let text = std::fs::read_to_string(&path).unwrap();
    let out = deft(&["check", path.to_str().unwrap(), "--plant", "ZebraZero"]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr.contains(
            "`HoldObject` needs the ObjectStiffness mode, which plant `ZebraZero` does not have"
        ),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains(&location_of(&path, &text, "HoldObject(")),
        "{}",
        out.stderr
    );
}

/// A Zebra-Zero start with the object inside a fingertip (the plate's handle turned
/// 10° between jaws too close) is refused at the opening, exit code 2, before any run.
#[test]
fn a_zebra_zero_start_inside_the_object_is_refused_at_the_opening() {
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("library/zebra");
    let dir = scratch("zebra-overlap");
    std::fs::copy(
        shipped.join("plate_none.task.ron"),
        dir.join("plate_none.task.ron"),
    )
    .unwrap();
    let text = std::fs::read_to_string(shipped.join("plate_10_none.scenario.ron"))
        .unwrap()
        .replace("opening: 0.040", "opening: 0.032");
    let path = dir.join("plate.scenario.ron");
    std::fs::write(&path, &text).unwrap();
    for command in ["check", "run"] {
        let out = deft(&[command, path.to_str().unwrap()]);
        assert_eq!(out.code, 2, "{command}: {}", out.stderr);
        assert!(
            out.stderr
                .contains("the object is 2.97 mm inside finger 1's skin: open the jaws wider"),
            "{}",
            out.stderr
        );
        assert!(
            out.stderr.contains(&location_of(&path, &text, "0.032")),
            "{}",
            out.stderr
        );
    }
}

#[test]
fn scenario_errors_name_the_scenario_file() {
    let dir = scratch("scenario");
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    // (edit from, edit to, the part of `to` the error points at, message, help)
    let bad = [
        (
            "plant: Integrator(",
            "plant: Integrater(",
            "Integrater",
            "unknown plant `Integrater`",
            "did you mean `Integrator`?",
        ),
        (
            "duration: 12.0",
            "duration: 0.0",
            "0.0",
            "`duration` must be greater than 0, got 0",
            "",
        ),
        (
            "mass: 0.1",
            "mass: -0.1",
            "-0.1",
            "`mass` must be greater than 0, got -0.1",
            "",
        ),
        (
            "\"reach_and_grasp.task.ron\"",
            "\"nope.task.ron\"",
            "\"nope",
            "task file `nope.task.ron` not found",
            "",
        ),
        (
            "FinishedWithin(8.0)",
            "FinishedWithin(inf)",
            "inf",
            "is inf: every number must be finite",
            "",
        ),
    ];
    for (from, to, value, message, help) in bad {
        let text = EXAMPLE_SCENARIO.replacen(from, to, 1);
        let path = dir.join("s.scenario.ron");
        std::fs::write(&path, &text).unwrap();
        let offset = text.find(to).unwrap() + to.find(value).unwrap();
        for cmd in ["check", "run"] {
            let out = deft(&[cmd, path.to_str().unwrap()]);
            assert_eq!(out.code, 2, "{cmd} {to}: {}", out.stderr);
            assert!(out.stderr.contains(message), "{cmd} {to}: {}", out.stderr);
            let location = location_at(&path, &text, offset);
            assert!(
                out.stderr.contains(&location),
                "{cmd} {to} at {location}: {}",
                out.stderr
            );
            if !help.is_empty() {
                assert!(out.stderr.contains(help), "{}", out.stderr);
            }
            assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
        }
    }
}

#[test]
fn files_that_are_not_deft_files() {
    let dir = scratch("notdeft");
    let huge = dir.join("huge.task.ron");
    std::fs::write(&huge, "Task(".to_owned() + &" ".repeat(2 << 20) + ")").unwrap();
    let out = deft(&["check", huge.to_str().unwrap()]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr.contains(huge.to_str().unwrap()),
        "{}",
        out.stderr
    );
    let other = dir.join("other.ron");
    std::fs::write(&other, "Tsak(name: \"x\")").unwrap();
    let out = deft(&["check", other.to_str().unwrap()]);
    assert_eq!(out.code, 2);
    assert!(
        out.stderr
            .contains("expected `Task(...)`, `Scenario(...)` or `NodeTest(...)`, found `Tsak`"),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr.contains("did you mean `Task`?"),
        "{}",
        out.stderr
    );
    let out = deft(&["check", dir.join("missing.task.ron").to_str().unwrap()]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    let out = deft(&[
        "run",
        "library/reach_and_grasp.scenario.ron",
        "--trace",
        "t.txt",
    ]);
    assert_eq!(out.code, 2);
    assert!(out.stderr.contains("*.csv or *.jsonl"), "{}", out.stderr);
    let out = deft(&["frobnicate"]);
    assert_eq!(out.code, 2);
}

#[test]
fn run_prints_a_summary_and_writes_traces() {
    let dir = scratch("run");
    let csv = dir.join("t.csv");
    let out = deft(&[
        "run",
        "library/reach_and_grasp.scenario.ron",
        "--trace",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    for part in [
        "outcome    succeeded",
        "phases     approach 0.000 s → grasp",
        "→ lift",
        "ok   Succeeded",
        "Fig 4.7",
    ] {
        assert!(out.stdout.contains(part), "{part:?} in:\n{}", out.stdout);
    }
    let ticks = std::fs::read_to_string(&csv).unwrap().lines().count() - 1;
    assert!(
        out.stdout.contains(&format!("({ticks} rows)")),
        "{}",
        out.stdout
    );

    let jsonl = dir.join("t.jsonl");
    let out = deft(&[
        "run",
        "library/reach_and_grasp.scenario.ron",
        "--json",
        "--seed",
        "7",
        "--trace",
        jsonl.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let summary: serde_json::Value = serde_json::from_str(&out.stdout).expect("--json prints JSON");
    assert_eq!(summary["seed"], 7);
    assert_eq!(summary["succeeded"], true);
    assert_eq!(summary["passed"], true);
    let phases: Vec<&str> = summary["metrics"]["phases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["phase"].as_str().unwrap())
        .collect();
    assert_eq!(phases, ["approach", "grasp", "lift"]);
    let lines = std::fs::read_to_string(&jsonl).unwrap();
    for line in lines.lines() {
        let row: serde_json::Value = serde_json::from_str(line).unwrap();
        assert!(row["t_s"].is_number());
    }
    assert_eq!(
        lines.lines().count() as u64,
        summary["ticks"].as_u64().unwrap()
    );
}

#[test]
fn test_runs_the_library_and_ends_with_the_count() {
    let out = deft(&["test", "library"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let last = out.stdout.lines().last().unwrap();
    let passed: usize = last
        .strip_suffix(" passed, 0 failed")
        .expect(last)
        .parse()
        .unwrap();
    assert!(passed >= 1);
}

#[test]
fn test_fails_with_exit_1_when_an_expectation_is_unmet() {
    let dir = scratch("unmet");
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let text = EXAMPLE_SCENARIO.replacen("FinishedWithin(8.0)", "FinishedWithin(1.0)", 1);
    std::fs::write(dir.join("s.scenario.ron"), text).unwrap();
    let out = deft(&["test", dir.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(
        out.stdout
            .contains("expected FinishedWithin(1 s), measured"),
        "{}",
        out.stdout
    );
    assert_eq!(out.stdout.lines().last(), Some("0 passed, 1 failed"));
}

/// Text with its white space folded, to compare across line wrapping.
fn words(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn list_shows_every_node_and_field() {
    let out = deft(&["list"]);
    assert_eq!(out.code, 0);
    for node in deft_tasks::registry::NodeSpec::docs() {
        assert!(out.stdout.contains(node.name), "{} listed", node.name);
        for f in node.fields {
            assert!(
                out.stdout.contains(&format!("      {}: ", f.name)),
                "{}.{} listed",
                node.name,
                f.name
            );
            assert!(
                words(&out.stdout).contains(&words(f.doc)),
                "{}.{} doc shown",
                node.name,
                f.name
            );
        }
    }
    assert!(
        out.stdout.contains("gain: number  [default 1.0]"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("ForceAbove(...)") && out.stdout.contains("Integrator(...)"));
}

#[test]
fn reproduce_json_has_exactly_the_documented_keys() {
    let out = deft(&["reproduce", "--json"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let rows: Vec<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_str(&out.stdout).unwrap();
    assert!(!rows.is_empty());
    for row in &rows {
        let mut keys: Vec<&str> = row.keys().map(String::as_str).collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "band", "figure", "measured", "open", "pass", "plant", "quantity", "scenario",
                "thesis"
            ]
        );
        // A row out of its band must say why deft does not reproduce it yet.
        assert!(row["pass"] == true || row["open"].is_string(), "{row:?}");
    }
    let filtered = deft(&["reproduce", "Fig 4.7"]);
    assert_eq!(filtered.code, 0);
    assert!(filtered.stdout.contains("Fig 4.7"));
    let none = deft(&["reproduce", "Fig 99"]);
    assert_eq!(none.code, 2);
}

#[test]
fn reproduce_over_seeds_gives_each_row_its_pass_count_and_spread() {
    // The integrator's reach-and-grasp row, by its scenario's name.
    let out = deft(&["reproduce", "reach-and-grasp", "--seeds", "3..5", "--json"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let rows: Vec<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(rows.len(), 1, "{rows:?}");
    let row = &rows[0];
    assert_eq!(row["seeds"], 3);
    assert_eq!(row["passed"], 3);
    assert_eq!(row["failed_seeds"], serde_json::json!([]));
    let (min, median, max) = (
        row["min"].as_f64().unwrap(),
        row["median"].as_f64().unwrap(),
        row["max"].as_f64().unwrap(),
    );
    assert!(min <= median && median <= max, "{row:?}");
    // Each seed's value is the one `deft run --seed` reports for it.
    let mut at_seeds: Vec<f64> = (3..=5)
        .map(|seed| {
            let run = deft(&[
                "run",
                "library/reach_and_grasp.scenario.ron",
                "--json",
                "--seed",
                &seed.to_string(),
            ]);
            let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
            summary["thesis"][0]["measured"].as_f64().unwrap()
        })
        .collect();
    at_seeds.sort_by(f64::total_cmp);
    assert_eq!([min, median, max], [at_seeds[0], at_seeds[1], at_seeds[2]]);

    let table = deft(&["reproduce", "Fig 4.7", "--seeds", "1..2"]);
    assert_eq!(table.code, 0, "{}", table.stderr);
    assert!(table.stdout.contains("2/2"), "{}", table.stdout);
    for bad in ["5..1", "x", "0..1000000"] {
        let out = deft(&["reproduce", "--seeds", bad]);
        assert_eq!(out.code, 2, "{bad}: {}", out.stderr);
        assert!(out.stderr.contains("--seeds"), "{}", out.stderr);
    }
}

#[test]
fn an_open_thesis_row_is_measured_and_marked_but_fails_nothing() {
    let dir = scratch("open-row");
    let library = Path::new(env!("CARGO_MANIFEST_DIR")).join("library");
    std::fs::copy(
        library.join("reach_and_grasp.task.ron"),
        dir.join("reach_and_grasp.task.ron"),
    )
    .unwrap();
    let original = std::fs::read_to_string(library.join("reach_and_grasp.scenario.ron")).unwrap();
    let out_of_band = "band: Between(3.0, 4.0),";
    let (failing, _) = write_edited(
        &dir,
        "failing.scenario.ron",
        &original,
        "band: Between(2.0, 2.8),",
        out_of_band,
    );
    let (open, _) = write_edited(
        &dir,
        "open.scenario.ron",
        &original,
        "band: Between(2.0, 2.8),",
        &format!("{out_of_band} open: \"the integrator has no motor inertia\","),
    );
    let failed = deft(&["run", failing.to_str().unwrap()]);
    assert_eq!(failed.code, 1, "{}", failed.stdout);
    assert!(failed.stdout.contains("— FAIL"), "{}", failed.stdout);
    let marked = deft(&["run", open.to_str().unwrap()]);
    assert_eq!(marked.code, 0, "{}{}", marked.stdout, marked.stderr);
    assert!(marked.stdout.contains("— open"), "{}", marked.stdout);
    assert!(
        marked
            .stdout
            .contains("open: the integrator has no motor inertia"),
        "{}",
        marked.stdout
    );
    let json = deft(&["run", open.to_str().unwrap(), "--json"]);
    let summary: serde_json::Value = serde_json::from_str(&json.stdout).unwrap();
    assert_eq!(summary["thesis"][0]["pass"], false);
    assert_eq!(
        summary["thesis"][0]["open"],
        "the integrator has no motor inertia"
    );
    assert_eq!(summary["passed"], true);
}

#[test]
fn finger_rig_fields_are_checked_where_they_are_written() {
    let dir = scratch("rig");
    let library = Path::new(env!("CARGO_MANIFEST_DIR")).join("library/sensing");
    std::fs::copy(library.join("hold.task.ron"), dir.join("hold.task.ron")).unwrap();
    let original = std::fs::read_to_string(library.join("pin_rotation.scenario.ron")).unwrap();
    for (from, to, message) in [
        (
            "contact_angle_deg: -10.89",
            "contact_angle_deg: -120.0",
            "`contact_angle_deg` must lie between -80 and 80, got -120",
        ),
        (
            "fingertip: TactileTip",
            "fingertip: TactileTop",
            "unknown fingertip `TactileTop`",
        ),
        (
            "grasp_force: 3.0",
            "grasp_force: -3.0",
            "`grasp_force` must not be negative, got -3",
        ),
        (
            "method: Centroid, after",
            "method: Centriod, after",
            "unknown localisation method `Centriod`",
        ),
    ] {
        assert!(original.contains(from), "{from}");
        let text = original.replacen(from, to, 1);
        let path = dir.join("s.scenario.ron");
        std::fs::write(&path, &text).unwrap();
        let out = deft(&["check", path.to_str().unwrap()]);
        assert_eq!(out.code, 2, "{to}: {}", out.stderr);
        assert!(out.stderr.contains(message), "{to}: {}", out.stderr);
        let value = to.split_once(": ").unwrap().1;
        let offset = text.find(to).unwrap() + to.find(value).unwrap();
        assert!(
            out.stderr.contains(&location_at(&path, &text, offset)),
            "{to}: {}",
            out.stderr
        );
    }
}
