//! Stored values in task files: `Measure(into: ...)`, `Stored("name")`, the load-time
//! checks (a name nothing stores, a type mismatch, a read some path reaches before the
//! write), the warning for a value nothing reads, `deft list`, and a run that measures
//! a box's yaw by touch and turns by it.

mod common;

use common::*;

/// A task whose phases measure the tool's yaw and then turn by it; the three errors
/// below are each one edit of it.
const TASK: &str = r#"Task(
    name: "stored",
    root: Phases(
        start: "approach",
        phases: [
            Phase(
                name: "approach",
                run: MoveTo(target: (0.0, 0.0, 0.05), gain: 2.0),
                on: [(Done, "measure"), (After(seconds: 5.0), "give_up")],
            ),
            Phase(
                name: "measure",
                run: Serial([
                    Measure(what: ToolYaw, into: "yaw"),
                    TurnTo(yaw_deg: Stored(name: "yaw", offset: 10.0)),
                ]),
                on: [(Done, "turn")],
            ),
            Phase(
                name: "turn",
                run: TurnTo(yaw_deg: Stored("yaw"), tolerance_deg: 1.0),
                on: [(Done, Succeed)],
            ),
            Phase(
                name: "give_up",
                run: MoveTo(target: (0.0, 0.0, 0.1)),
                on: [(Done, Fail)],
            ),
        ],
    ),
)
"#;

fn check(dir: &std::path::Path, text: &str) -> (std::path::PathBuf, Output) {
    let path = dir.join("t.task.ron");
    std::fs::write(&path, text).unwrap();
    let out = deft(&["check", path.to_str().unwrap(), "--plant", "Integrator"]);
    (path, out)
}

#[test]
fn a_task_that_stores_before_it_reads_checks_clean() {
    let (_, out) = check(&scratch("clean"), TASK);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(!out.stderr.contains("warning"), "{}", out.stderr);
}

#[test]
fn a_read_of_a_name_nothing_stores_is_an_error_at_the_reader() {
    let dir = scratch("unknown");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        TASK,
        "Stored(\"yaw\")",
        "Stored(\"yew\")",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "error: nothing stores `yew`: no node or event of the task has `into: \"yew\"`",
        &location_of(&path, &text, "Stored(\"yew\")"),
    );
    assert!(
        out.stderr.contains("= help: did you mean `yaw`?"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_type_mismatch_is_an_error_at_the_reader_naming_the_writer() {
    let dir = scratch("mismatch");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        TASK,
        "what: ToolYaw",
        "what: GraspForce",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "error: `yaw` is a force (N) but this field takes an angle (rad)",
        &location_of(&path, &text, "Stored(name: \"yaw\""),
    );
    assert!(out.stderr.contains("stored here"), "{}", out.stderr);
}

#[test]
fn a_read_a_path_reaches_before_the_write_is_an_error_naming_the_path() {
    let dir = scratch("early");
    // From `approach`, the timeout now leads straight to `turn`, which reads "yaw".
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        TASK,
        "(After(seconds: 5.0), \"give_up\")",
        "(After(seconds: 5.0), \"turn\")",
    );
    let text = text.replacen("(Done, Fail)", "(Done, \"approach\")", 1);
    let text = text.replacen(
        "(After(seconds: 5.0), \"turn\")",
        "(After(seconds: 5.0), \"turn\"), (After(seconds: 9.0), \"give_up\")",
        1,
    );
    std::fs::write(&path, &text).unwrap();
    let out = deft(&["check", path.to_str().unwrap()]);
    let reader = text.find("Stored(\"yaw\")").unwrap();
    assert_error_at(
        &out,
        "error: `yaw` may be read before it is stored: the phases `approach` → `turn` reach it without storing it",
        &location_at(&path, &text, reader),
    );
    assert!(out.stderr.contains("stored here"), "{}", out.stderr);
}

#[test]
fn children_that_run_together_cannot_read_each_others_values() {
    let dir = scratch("together");
    let text = TASK.replacen("run: Serial([", "run: Orthogonal([", 1);
    let (path, out) = check(&dir, &text);
    assert_error_at(
        &out,
        "error: `yaw` may be read before it is stored: it is read as its node starts, and nothing that is done by then stores it (a node running alongside its writer, or before it)",
        &location_of(&path, &text, "Stored(name: \"yaw\""),
    );
}

#[test]
fn a_value_nothing_reads_is_a_warning_not_an_error() {
    let dir = scratch("unread");
    let text = TASK.replacen(
        "Measure(what: ToolYaw, into: \"yaw\"),",
        "Measure(what: ToolYaw, into: \"yaw\"), Measure(what: Opening, into: \"opening\"),",
        1,
    );
    let (path, out) = check(&dir, &text);
    assert_eq!(
        out.code, 0,
        "a warning does not fail the check: {}",
        out.stderr
    );
    assert!(
        out.stderr
            .contains("warning: `opening` is stored but nothing reads it"),
        "{}",
        out.stderr
    );
    let at = location_of(&path, &text, "\"opening\"");
    assert!(
        out.stderr.contains(&format!("--> {at}\n")),
        "{at} in {}",
        out.stderr
    );
}

#[test]
fn deft_list_documents_into_and_stored() {
    let out = deft(&["list"]);
    assert_eq!(out.code, 0);
    for needle in [
        "Measure",
        "into",
        "LineYaw",
        "Stored(\"name\")",
        "ToolYaw | ToolPosition | ToolPose | Opening | GraspForce",
    ] {
        assert!(out.stdout.contains(needle), "{needle} in deft list");
    }
}

#[test]
fn the_box_yaw_is_measured_by_touch_and_the_jaws_turn_by_it() {
    let out = deft(&["run", "library/touch_yaw_and_grasp.scenario.ron", "--json"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let report: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(report["succeeded"], true);
    let yaw = report["stored"]["box_yaw"]
        .as_str()
        .expect("box_yaw stored");
    let rad: f64 = yaw.split(' ').next().unwrap().parse().unwrap();
    // The box is yawed 8°; two touches 16 mm apart, each stopping within a tick's
    // travel at 5 mm/s, give its face to well under a degree.
    assert!((rad.to_degrees() - 8.0).abs() < 1.0, "measured {yaw}");
    assert!(report["stored"]["touch_a"].is_string() && report["stored"]["touch_b"].is_string());
}

#[test]
fn an_event_with_into_stores_for_the_phase_it_leads_to_only() {
    let task = r#"Task(
    name: "margin",
    root: Phases(
        start: "close",
        phases: [
            Phase(
                name: "close",
                run: MakeContact(speed: 0.01, threshold: 0.05),
                on: [(ForceAbove(limit: 0.5, source: AnyFinger, into: "touch_force"), "hold"), (After(seconds: 3.0), "hold")],
            ),
            Phase(
                name: "hold",
                run: IncreaseGraspForce(force: Stored(name: "touch_force", scale: 2.0)),
                on: [(Done, Succeed)],
            ),
        ],
    ),
)
"#;
    let dir = scratch("event");
    // The timeout reaches `hold` without the event: an error, naming that path.
    let (path, out) = check(&dir, task);
    assert_error_at(
        &out,
        "error: `touch_force` may be read before it is stored: the phases `close` → `hold` reach it without storing it",
        &location_of(&path, task, "Stored(name: \"touch_force\""),
    );
    // Only the event that stores it leads there: clean.
    let task = task.replace(
        ", (After(seconds: 3.0), \"hold\")",
        ", (After(seconds: 3.0), Fail)",
    );
    let (_, out) = check(&dir, &task);
    assert_eq!(out.code, 0, "{}", out.stderr);
}

#[test]
fn a_misspelt_stored_is_an_error_with_a_suggestion() {
    let dir = scratch("misspelt");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        TASK,
        "Stored(\"yaw\")",
        "Stord(\"yaw\")",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "error: `Stord(...)` is not a number: write a number or `Stored(\"name\")`",
        &location_of(&path, &text, "Stord"),
    );
    assert!(
        out.stderr.contains("did you mean `Stored`?"),
        "{}",
        out.stderr
    );
}
