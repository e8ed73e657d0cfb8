//! What a new user runs into, found by trying deft as one, each now bad input with its
//! place: empty combinators, transitions that can never fire, a folder with no scenario,
//! jaws that would start inside the object; and how such errors are shown (both children
//! of an overlap, a huge line cut around the column).

mod common;

use common::*;

#[test]
fn a_combinator_with_no_children_is_an_error_at_the_combinator() {
    let dir = scratch("empty");
    for (name, written) in [("Serial", "Serial([])"), ("Fallback", "Fallback([])")] {
        // The grasp's Serial([a, b, c]) becomes Orthogonal([<empty>, a, b, c]).
        let (path, text) = write_edited(
            &dir,
            "t.task.ron",
            EXAMPLE_TASK,
            "run: Serial([",
            &format!("run: Orthogonal([{written}, "),
        );
        let out = deft(&["check", path.to_str().unwrap()]);
        assert_error_at(
            &out,
            &format!("`{name}` needs at least one child"),
            &location_of(&path, &text, written),
        );
    }
}

#[test]
fn a_transition_shadowed_by_an_earlier_one_on_the_same_event_is_an_error() {
    let dir = scratch("shadow");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EXAMPLE_TASK,
        "on: [(Done, \"grasp\")],",
        "on: [(Done, \"grasp\"), (After(seconds: 1.0), Fail), (Done, Fail)],",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let second = text.find("(Done, Fail)").unwrap() + 1;
    assert_error_at(&out, "can never fire", &location_at(&path, &text, second));
    // The earlier transition is shown too.
    assert!(
        out.stderr.contains("the same event, taken first"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_folder_with_no_scenario_is_bad_input() {
    let dir = scratch("nothing");
    std::fs::write(dir.join("only.task.ron"), EXAMPLE_TASK).unwrap();
    let out = deft(&["test", dir.to_str().unwrap()]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(out.stderr.contains("found no scenario"), "{}", out.stderr);
    assert!(!out.stdout.contains("0 passed, 0 failed"), "{}", out.stdout);
}

#[test]
fn jaws_that_would_start_inside_the_box_are_bad_input_at_the_opening() {
    let dir = scratch("jaws");
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let scenario = EXAMPLE_SCENARIO
        .replacen(
            "tool_position: (0.10, -0.05, 0.12)",
            "tool_position: (0.0, 0.0, 0.025)",
            1,
        )
        .replacen("tool_yaw_deg: 20.0", "tool_yaw_deg: 0.0", 1);
    let (path, text) = write_edited(
        &dir,
        "s.scenario.ron",
        &scenario,
        "opening: 0.06",
        "opening: 0.03",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let at = text.find("opening: 0.03").unwrap() + "opening: ".len();
    assert_error_at(
        &out,
        "the jaws would start inside the box",
        &location_at(&path, &text, at),
    );
    // Wide open, the same start is fine.
    std::fs::write(&path, &scenario).unwrap();
    assert_eq!(deft(&["check", path.to_str().unwrap()]).code, 0);
}

#[test]
fn an_orthogonal_overlap_shows_both_children() {
    let dir = scratch("overlap");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EXAMPLE_TASK,
        "TurnTo(yaw_deg: 0.0, gain: 4.0, tolerance_deg: 0.2)",
        "MoveTo(target: (0.0, 0.0, 0.1))",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let second = text.find("MoveTo(target: (0.0, 0.0, 0.1))").unwrap();
    assert_error_at(
        &out,
        "orthogonal overlap",
        &location_at(&path, &text, second),
    );
    // The earlier child's line is shown, labelled, beside the later one's.
    let first_line = text[..text.find("Prioritized([").unwrap()]
        .matches('\n')
        .count()
        + 1;
    assert!(
        out.stderr.contains(&format!("{first_line} |"))
            && out.stderr.contains("this child commands"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_50_kb_line_is_shown_cut_around_the_column() {
    let dir = scratch("long");
    let padding = " ".repeat(50_000);
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EXAMPLE_TASK,
        "MakeContact(speed: 0.01",
        &format!("MakeContact({padding}speed: -0.01"),
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let at = text.find("-0.01").unwrap();
    assert_error_at(
        &out,
        "`speed` must be greater than 0",
        &location_at(&path, &text, at),
    );
    assert!(
        out.stderr.len() < 2_000,
        "{} bytes of error",
        out.stderr.len()
    );
    assert!(out.stderr.contains("speed: -0.01"), "{}", out.stderr);
}
