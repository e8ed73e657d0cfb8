//! The contact, break-of-contact and slip events in task files: parsing, `deft list`,
//! located errors, the check against a plant, and a run that transitions on one.

mod common;

use std::path::Path;

use common::*;

use deft_framework::TargetForm;
use deft_primitives::detect::{FingerChoice, SignalChoice, StripChoice};
use deft_tasks::docs::contact_signals;
use deft_tasks::load::{parse, ron_options};
use deft_tasks::source::SourceFile;
use deft_tasks::spec::{EventSpec, NodeSpec, TaskSpec};

fn events() -> Vec<deft_framework::form::ItemDoc> {
    EventSpec::docs()
}

type TransitionSpec = (EventSpec, TargetForm);

/// A task whose transitions and guards use every new event.
const EVENTS_TASK: &str = r#"Task(
    name: "events",
    root: Phases(
        start: "close",
        phases: [
            Phase(
                name: "close",
                run: MakeContact(speed: 0.01, threshold: 0.05),
                on: [
                    (Contact(finger: Any, by: FingerForce(threshold: 0.05), debounce: 2), "hold"),
                ],
            ),
            Phase(
                name: "hold",
                run: IncreaseGraspForce(force: 2.2),
                on: [
                    (Slip(finger: Finger(0), contact: FingerForce(), strips: Edges, settle: 0.05), "close"),
                    (BreakContact(finger: Both, by: FingerForce(threshold: 0.1), hold: 0.02), Fail),
                    (After(seconds: 3.0), Succeed),
                ],
            ),
        ],
        guards: [(Contact(by: WristForce()), Fail)],
    ),
)
"#;

fn check_task(path: &Path, plant: Option<&str>) -> Output {
    let mut args = vec!["check", path.to_str().unwrap()];
    if let Some(p) = plant {
        args.extend(["--plant", p]);
    }
    deft(&args)
}

fn transitions(task: &TaskSpec) -> Vec<TransitionSpec> {
    let NodeSpec::Phases(p) = &task.root else {
        panic!("a phase machine")
    };
    p.phases
        .iter()
        .flat_map(|ph| ph.on.iter().cloned())
        .chain(p.guards.iter().cloned())
        .collect()
}

#[test]
fn the_new_events_parse_with_their_defaults() {
    let task = parse::<TaskSpec>(SourceFile::from_text("events.task.ron", EVENTS_TASK))
        .unwrap_or_else(|e| panic!("{e}"))
        .spec;
    let events: Vec<EventSpec> = transitions(&task).into_iter().map(|t| t.0).collect();
    let EventSpec::Contact(contact) = &events[0] else {
        panic!("{:?}", events[0])
    };
    assert_eq!(contact.finger, FingerChoice::Any);
    assert_eq!(contact.debounce, 2);
    assert_eq!(contact.hold, 0.0);
    assert!(matches!(&contact.by, SignalChoice::FingerForce(s) if s.threshold == 0.05));
    let EventSpec::Slip(slip) = &events[1] else {
        panic!("{:?}", events[1])
    };
    assert_eq!(slip.finger, FingerChoice::Finger(0));
    assert_eq!(slip.threshold, 0.015, "the §2.3.2 noise-based threshold");
    assert_eq!(slip.strips, StripChoice::Edges);
    assert_eq!(
        (slip.settle, slip.transient, slip.debounce),
        (0.05, None, 1)
    );
    assert!(matches!(&slip.contact, SignalChoice::FingerForce(s) if s.threshold == 0.05));
    let EventSpec::BreakContact(brk) = &events[2] else {
        panic!("{:?}", events[2])
    };
    assert_eq!(brk.finger, FingerChoice::Both);
    assert_eq!((brk.hold, brk.assume_contact), (0.02, false));
    let EventSpec::Contact(guard) = &events[4] else {
        panic!("{:?}", events[4])
    };
    assert!(matches!(&guard.by, SignalChoice::WristForce(s) if s.threshold == 0.5));

    let stress = "Contact(by: StressRate())";
    let text = EVENTS_TASK.replacen("Contact(by: WristForce())", stress, 1);
    let task = parse::<TaskSpec>(SourceFile::from_text("t.task.ron", text))
        .unwrap()
        .spec;
    let guard = transitions(&task).pop().unwrap().0;
    assert!(
        matches!(&guard, EventSpec::Contact(c) if matches!(&c.by, SignalChoice::StressRate(s) if s.threshold == 0.015)),
        "{guard:?}"
    );
}

#[test]
fn a_task_with_the_new_events_checks_and_builds() {
    let dir = scratch("builds");
    // The wrist guard needs a sensor the integrator lacks; without a plant it checks.
    let path = dir.join("events.task.ron");
    std::fs::write(&path, EVENTS_TASK).unwrap();
    let out = check_task(&path, None);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    // With finger-force signals only, it checks against the integrator too.
    let (path, _) = write_edited(
        &dir,
        "finger.task.ron",
        EVENTS_TASK,
        "guards: [(Contact(by: WristForce()), Fail)]",
        "guards: []",
    );
    let out = check_task(&path, Some("Integrator"));
    assert!(
        out.stderr.contains("`Slip` needs a StressRate sensor"),
        "{}",
        out.stderr
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let slip = text.find("(Slip(").unwrap();
    let end = slip + text[slip..].find("\n").unwrap() + 1;
    let text = format!("{}{}", &text[..slip], &text[end..]);
    std::fs::write(&path, &text).unwrap();
    let out = check_task(&path, Some("Integrator"));
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
}

#[test]
fn deft_list_shows_the_events_their_fields_and_the_signals() {
    let out = deft(&["list"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let words = |t: &str| t.split_whitespace().collect::<Vec<_>>().join(" ");
    let listed = words(&out.stdout);
    for item in events().iter().chain(contact_signals().iter()) {
        if item.syntax.is_none() {
            assert!(
                out.stdout.contains(&format!("  {}(...)\n", item.name)),
                "{} listed",
                item.name
            );
        }
        for f in item.fields {
            assert!(
                listed.contains(&words(f.doc)),
                "{}.{} doc",
                item.name,
                f.name
            );
        }
    }
    for event in ["Contact(...)", "BreakContact(...)", "Slip(...)"] {
        assert!(out.stdout.contains(event), "{event} in:\n{}", out.stdout);
    }
    assert!(out.stdout.contains("Contact signals"), "{}", out.stdout);
    assert!(
        out.stdout.contains("threshold: number  [default 0.015]"),
        "{}",
        out.stdout
    );
    assert!(
        out.stdout.contains("debounce: whole number  [default 1]"),
        "{}",
        out.stdout
    );
}

/// The variant names serde knows for an enum, from the error for an unknown one.
fn variants<T: serde::de::DeserializeOwned + std::fmt::Debug>() -> Vec<String> {
    let err = ron_options().from_str::<T>("Zzz").unwrap_err();
    match err.code {
        ron::Error::NoSuchEnumVariant { expected, .. } => {
            expected.iter().map(|s| s.to_string()).collect()
        }
        other => panic!("expected an unknown-variant error, got {other:?}"),
    }
}

#[test]
fn every_contact_signal_is_documented() {
    let documented: Vec<String> = contact_signals()
        .iter()
        .map(|i| i.name.to_owned())
        .collect();
    assert_eq!(variants::<SignalChoice>(), documented);
}

#[test]
fn a_misspelt_event_gets_a_suggestion_at_its_place() {
    let dir = scratch("typo");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EVENTS_TASK,
        "(Contact(finger: Any",
        "(Contcat(finger: Any",
    );
    let out = check_task(&path, None);
    assert_error_at(
        &out,
        "error: unknown event `Contcat`",
        &location_of(&path, &text, "Contcat"),
    );
    assert!(
        out.stderr.contains("= help: did you mean `Contact`?"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_misspelt_signal_gets_a_suggestion_at_its_place() {
    let dir = scratch("signal");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EVENTS_TASK,
        "by: FingerForce(threshold: 0.05)",
        "by: StresRate(threshold: 0.05)",
    );
    let out = check_task(&path, None);
    assert_error_at(
        &out,
        "error: unknown contact signal `StresRate`",
        &location_of(&path, &text, "StresRate"),
    );
    assert!(
        out.stderr.contains("did you mean `StressRate`?"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_negative_threshold_is_rejected_at_its_place() {
    let dir = scratch("negative");
    for (from, to, value) in [
        (
            "by: FingerForce(threshold: 0.05)",
            "by: StressRate(threshold: -0.015)",
            "-0.015",
        ),
        (
            "strips: Edges",
            "strips: Edges, threshold: -0.002",
            "-0.002",
        ),
    ] {
        let (path, text) = write_edited(&dir, "t.task.ron", EVENTS_TASK, from, to);
        let out = check_task(&path, None);
        assert_error_at(
            &out,
            &format!("error: `threshold` must be greater than 0, got {value}"),
            &location_of(&path, &text, value),
        );
    }
}

#[test]
fn bad_fingers_strips_and_counts_are_rejected_at_their_place() {
    let dir = scratch("values");
    // (edit from, edit to, the part of `to` the error points at, message)
    let bad = [
        (
            "finger: Finger(0)",
            "finger: Finger(2)",
            "2",
            "there is no finger 2: fingers are 0 and 1",
        ),
        (
            "strips: Edges",
            "strips: Only([0, 4])",
            "4",
            "there is no strip 4: strips are 0 to 3",
        ),
        (
            "strips: Edges",
            "strips: Only([])",
            "[",
            "`Only` needs at least one strip",
        ),
        (
            "debounce: 2",
            "debounce: 0",
            "0",
            "`debounce` must be at least 1",
        ),
        (
            "hold: 0.02",
            "hold: -0.02",
            "-0.02",
            "`hold` must not be negative, got -0.02",
        ),
        (
            "settle: 0.05",
            "settle: 1e9",
            "1e9",
            "`settle` must be at most 3600",
        ),
        (
            "strips: Edges",
            "strips: Edges, transient: 0.0",
            "0.0",
            "`transient` must be greater than 0, got 0",
        ),
        (
            "Contact(by: WristForce())",
            "Contact(finger: Both, by: WristForce())",
            "Both",
            "the wrist force is one channel for the whole hand",
        ),
        (
            "contact: FingerForce()",
            "contact: WristForce()",
            "WristForce",
            "`Slip` needs to know which finger is in contact",
        ),
        (
            "strips: Edges",
            "strips: Edge",
            "Edge",
            "unknown strip set `Edge`",
        ),
        ("finger: Both", "finger: Bth", "Bth", "unknown finger `Bth`"),
    ];
    for (from, to, at, message) in bad {
        let (path, text) = write_edited(&dir, "t.task.ron", EVENTS_TASK, from, to);
        let offset = text.find(to).unwrap() + to.rfind(at).unwrap();
        let out = check_task(&path, None);
        assert_error_at(&out, message, &location_at(&path, &text, offset));
    }
}

#[test]
fn a_stress_rate_contact_on_the_integrator_names_the_missing_sensor() {
    let dir = scratch("plant");
    let (path, text) = write_edited(
        &dir,
        "t.task.ron",
        EXAMPLE_TASK,
        "on: [(Done, \"grasp\")]",
        "on: [(Contact(by: StressRate(threshold: 0.015)), \"grasp\")]",
    );
    let out = check_task(&path, Some("Integrator"));
    assert_error_at(
        &out,
        "error: `Contact` needs a StressRate sensor, which plant `Integrator` does not have",
        &location_of(&path, &text, "Contact(by: StressRate"),
    );
    // Without a plant the same task is fine.
    assert_eq!(check_task(&path, None).code, 0);
}

/// Seconds at which each phase was entered, from `deft run --json`.
fn phase_times(scenario: &Path) -> Vec<(String, f64)> {
    let out = deft(&["run", scenario.to_str().unwrap(), "--json"]);
    assert!(out.code == 0 || out.code == 1, "{}", out.stderr);
    let summary: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    summary["metrics"]["phases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["phase"].as_str().unwrap().to_owned(),
                p["time_s"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn a_run_transitions_on_contact_of_both_fingers() {
    let dir = scratch("run");
    let scenario = dir.join("s.scenario.ron");
    std::fs::write(&scenario, EXAMPLE_SCENARIO).unwrap();
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let on_done = phase_times(&scenario);
    assert_eq!(on_done[2].0, "lift");

    // Leave `grasp` as soon as both fingers touch, not when the grasp force is reached.
    write_edited(
        &dir,
        "reach_and_grasp.task.ron",
        EXAMPLE_TASK,
        "on: [(Done, \"lift\")]",
        "on: [(Contact(finger: Both, by: FingerForce(threshold: 0.1), debounce: 2), \"lift\")]",
    );
    let on_contact = phase_times(&scenario);
    assert_eq!(on_contact[1], on_done[1], "the approach is unchanged");
    assert_eq!(on_contact[2].0, "lift");
    assert!(
        on_contact[1].1 < on_contact[2].1 && on_contact[2].1 < on_done[2].1,
        "contact of both fingers comes after entering grasp and before the force is reached: {on_contact:?} vs {on_done:?}"
    );
}
