//! `docs/extending.md` cannot rot: every excerpt it shows is still, word for word, in the
//! file it names, and the worked examples (a detector, combinators) run in a scenario.

mod common;

use std::path::Path;

use deft_framework::{Axis, Outcome};
use deft_tasks::evaluate::run;
use deft_tasks::scenario::load_scenario;

const GUIDE: &str = include_str!("../../docs/extending.md");

/// The guide's ```rust blocks: the file each names on its first line, and its text.
fn excerpts() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = GUIDE;
    while let Some(start) = rest.find("```rust\n") {
        let body = &rest[start + "```rust\n".len()..];
        let end = body.find("```").expect("a closed code block");
        let (first, text) = body[..end].split_once('\n').expect("a path line");
        let path = first
            .strip_prefix("// ")
            .expect("`// path` on the first line");
        out.push((path.to_owned(), text.to_owned()));
        rest = &body[end + 3..];
    }
    out
}

#[test]
fn every_excerpt_of_the_guide_is_in_the_file_it_names() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let excerpts = excerpts();
    assert!(excerpts.len() >= 10, "the guide shows its examples");
    for (path, text) in excerpts {
        let file =
            std::fs::read_to_string(root.join(&path)).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            file.contains(&text),
            "docs/extending.md shows an excerpt that is no longer in {path}:\n{text}"
        );
    }
}

#[test]
fn the_worked_examples_run_fallback_timeout_retry_and_force_settled() {
    let dir = common::scratch("worked");
    let path = dir.join("settle.scenario.ron");
    std::fs::write(&path, SETTLE).unwrap();
    let mut scenario = load_scenario(&path).unwrap_or_else(|d| panic!("{d}"));
    let report = run(&mut scenario, None);
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert!(report.passed(), "{:?}", report.expectations);
    // The slow first try closes at 0.5 mm/s until its 0.3 s timeout fails it; the
    // fallback's retry then closes at 10 mm/s.
    let grip_at = |t: f64| {
        let row = report
            .trace
            .rows()
            .iter()
            .find(|r| r.time_ns as f64 * 1e-9 >= t)
            .unwrap();
        row.command[Axis::Grip.index()]
    };
    assert_eq!(grip_at(0.1), -0.0005);
    assert_eq!(grip_at(0.35), -0.01);
}

const SETTLE: &str = r#"Scenario(
    name: "settle-then-succeed",
    plant: Integrator(),
    task: Task(
        name: "grasp-until-settled",
        root: Phases(
            start: "grasp",
            phases: [
                Phase(
                    name: "grasp",
                    run: Serial([
                        Fallback([
                            Timeout(seconds: 0.3, node: MakeContact(speed: 0.0005)),
                            Retry(times: 2, node: MakeContact(speed: 0.01)),
                        ]),
                        MakeTwoFingerContact(force: 0.2, gain: 0.01),
                        IncreaseGraspForce(force: 2.2, gain: 0.004),
                    ]),
                    on: [(ForceSettled(force: 2.2, tolerance: 0.1, hold: 0.2), Succeed)],
                ),
            ],
        ),
    ),
    duration: 10.0,
    expect: [
        Succeeded,
        Metric(metric: TrueForceAtEvent(ForceSettled), band: Between(2.1, 2.3)),
    ],
)
"#;
