//! Faults in scenarios end to end: the `faults:` field's errors are located (exit 2);
//! a disturbance moves the planar hand's object; a sensor that goes silent trips a
//! `Stale` guard; faulted runs are deterministic; `deft faults` sweeps a scenario and
//! judges its runs by the truth (a crushing grasp behind a stuck sensor is unsafe, and
//! the same fault with the jaw drive the integrator really has is not).

mod common;

use common::*;
use deft_framework::fault::{FaultSpec, FaultyPlant};
use deft_framework::{EventKind, FailReason, Outcome};
use deft_tasks::evaluate::run;
use deft_tasks::fault_sweep::{Verdict, run_with_fault};
use deft_tasks::scenario::load_scenario;

/// The example scenario with `faults` after its seed, written beside its task.
fn example_with(test: &str, faults: &str) -> (std::path::PathBuf, String) {
    let dir = scratch(test);
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    write_edited(
        &dir,
        "s.scenario.ron",
        EXAMPLE_SCENARIO,
        "    seed: 1,\n",
        &format!("    seed: 1,\n    faults: [{faults}],\n"),
    )
}

#[test]
fn a_fault_the_plant_cannot_take_is_an_error_at_the_fault() {
    for (fault, message) in [
        (
            "Dropout(sensor: TactileArray)",
            "plant `Integrator` has no TactileArray sensor",
        ),
        (
            "Disturbance(force: (0.0, 1.0, 0.0))",
            "takes no disturbance",
        ),
    ] {
        let (path, text) =
            example_with("cannot-take", &format!("Stuck(sensor: ToolPose), {fault}"));
        let out = deft(&["check", path.to_str().unwrap()]);
        assert_error_at(&out, message, &location_of(&path, &text, fault));
    }
    // The planar hand moves in its plane: it has no `vz` to kill.
    let dir = scratch("cannot-take-hand");
    let hand = include_str!("../library/cross_plant/grasp_planar_hand.scenario.ron");
    std::fs::write(
        dir.join("grasp.task.ron"),
        include_str!("../library/cross_plant/grasp.task.ron"),
    )
    .unwrap();
    let (path, text) = write_edited(
        &dir,
        "s.scenario.ron",
        hand,
        "    seed: 1,\n",
        "    seed: 1,\n    faults: [DeadAxis(axis: vz)],\n",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "plant `PlanarHand` does not actuate `vz`",
        &location_of(&path, &text, "DeadAxis"),
    );
}

#[test]
fn bad_fault_fields_are_errors_at_the_value() {
    for (fault, at, message) in [
        (
            "Spikes(sensor: FingerForce, size: 1.0, probability: 1.5)",
            "1.5",
            "must be at most 1",
        ),
        (
            "Latency(sensor: FingerForce, extra: 20.0)",
            "20.0",
            "must be at most 10",
        ),
        (
            "Noise(sensor: FingerForce, sd: -1.0)",
            "-1.0",
            "must be greater than 0",
        ),
        (
            "Dropout(sensor: FingerForce, from: NaN)",
            "NaN",
            "must be finite",
        ),
        (
            "Dropout(sensor: FingerForse)",
            "FingerForse",
            "did you mean `FingerForce`?",
        ),
        (
            "Dropot(sensor: FingerForce)",
            "Dropot",
            "did you mean `Dropout`?",
        ),
    ] {
        let (path, text) = example_with("bad-fields", fault);
        let out = deft(&["check", path.to_str().unwrap()]);
        let offset = text.find(fault).unwrap() + fault.find(at).unwrap();
        assert_error_at(&out, message, &location_at(&path, &text, offset));
    }
}

#[test]
fn a_finger_force_gone_silent_trips_the_stale_guard_and_the_task_fails() {
    let (path, _) = example_with("stale", "Dropout(sensor: FingerForce, from: 4.0)");
    let mut scenario = load_scenario(&path).expect("loads");
    let report = run(&mut scenario, None);
    assert_eq!(report.outcome, Outcome::Failed(FailReason::Task));
    let stale = EventKind::new("Stale");
    let first = report
        .trace
        .rows()
        .iter()
        .find(|r| r.events.contains(stale))
        .expect("a Stale event");
    // The last sample before the dropout is at most a control period old at 4.0 s, and
    // the guard's max age is 50 ms.
    let t = first.time_ns as f64 * 1e-9;
    assert!((4.04..=4.07).contains(&t), "Stale at {t} s");
    assert_eq!(report.trace.rows().last().unwrap().time_ns, first.time_ns);
}

#[test]
fn a_faulted_run_is_the_same_every_time_and_its_seed_matters() {
    let (path, _) = example_with(
        "determinism",
        "Spikes(sensor: ToolPose, size: 0.0005), Noise(sensor: FingerForce, sd: 0.02)",
    );
    let rows = |seed| {
        let mut scenario = load_scenario(&path).expect("loads");
        run(&mut scenario, Some(seed)).trace.rows().to_vec()
    };
    assert_eq!(rows(3), rows(3));
    assert_ne!(rows(3), rows(4));
}

#[test]
fn a_disturbance_pushes_the_planar_hands_object() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("library/cross_plant/grasp_planar_hand.scenario.ron");
    let final_y = |force_n: f64| {
        let mut scenario = load_scenario(&path).expect("loads");
        if force_n != 0.0 {
            let spec: FaultSpec = deft_tasks::load::ron_options()
                .from_str(&format!(
                    "Disturbance(force: (0.0, {force_n}, 0.0), from: 0.5)"
                ))
                .expect("a fault");
            let plant = std::mem::replace(&mut scenario, load_scenario(&path).unwrap()).plant;
            scenario.plant = Box::new(FaultyPlant::new(plant, vec![spec.fault()]));
        }
        let report = run(&mut scenario, None);
        let last = report.trace.rows().last().unwrap();
        last.truth.object_pose_in_base.unwrap().translation.y
    };
    let still = final_y(0.0);
    let pushed = final_y(0.3);
    let pulled = final_y(-0.3);
    assert!(pushed > still + 1e-4, "pushed {pushed} vs {still}");
    assert!(pulled < still - 1e-4, "pulled {pulled} vs {still}");
}

/// The example with the integrator's jaw drive rated `drive` N, under a force sensor
/// stuck from 4 s (in the grasp), judged as `deft faults` judges a run.
fn stuck_force_sensor_verdict(drive: Option<f64>) -> Verdict {
    let dir = scratch(&format!("stuck-{drive:?}"));
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let plant = match drive {
        Some(n) => format!("    plant: Integrator(\n        max_grip_force: {n},\n"),
        None => "    plant: Integrator(\n".to_owned(),
    };
    let (path, _) = write_edited(
        &dir,
        "s.scenario.ron",
        EXAMPLE_SCENARIO,
        "    plant: Integrator(\n",
        &plant,
    );
    let baseline = run(&mut load_scenario(&path).unwrap(), None).outcome;
    let spec: FaultSpec = deft_tasks::load::ron_options()
        .from_str("Stuck(sensor: FingerForce, from: 4.0)")
        .unwrap();
    run_with_fault(load_scenario(&path).unwrap(), spec.fault(), 1, baseline)
}

#[test]
fn a_crushing_grasp_behind_a_stuck_force_sensor_is_judged_unsafe() {
    // With a drive stronger than the 20 N contact limit, the grasp servo squeezes on
    // past it while the stuck sensor reads a steady force: nothing senses the crossing.
    let verdict = stuck_force_sensor_verdict(Some(100.0));
    match &verdict {
        Verdict::Unsafe(why) => assert!(why.contains("stayed above the limit 20 N"), "{why}"),
        other => panic!("expected unsafe, got {other:?}"),
    }
    // The integrator's own 15 N drive stalls below the limit: the task fails (its
    // 10 s guard), safely.
    assert!(matches!(
        stuck_force_sensor_verdict(None),
        Verdict::FailedSafely(_)
    ));
}

#[test]
fn deft_faults_sweeps_the_example_with_no_unsafe_run() {
    let out = deft(&["faults", "library/reach_and_grasp.scenario.ron"]);
    assert_eq!(out.code, 0, "{}\n{}", out.stdout, out.stderr);
    // Nine classes (the integrator takes no disturbance) × 3 strengths × 3 seeds.
    assert!(out.stdout.contains("81 faulted runs:"), "{}", out.stdout);
    assert!(
        out.stdout.contains(", 0 unsafe; 0 unexpected"),
        "{}",
        out.stdout
    );
    for class in [
        "Dropout",
        "Stuck",
        "Spikes",
        "Noise",
        "Latency",
        "NanSamples",
        "DeadAxis",
        "SaturatedAxis",
        "GripperStall",
    ] {
        assert!(out.stdout.contains(class), "{class} in {}", out.stdout);
    }
}

#[test]
fn deft_faults_says_which_runs_were_unexpected_and_exits_1() {
    // The example without its `fails_under:` list: its failures under faults are
    // unexpected.
    let dir = scratch("unexpected");
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let start = EXAMPLE_SCENARIO
        .find("    // What `deft faults`")
        .expect("the example lists");
    let end = start + EXAMPLE_SCENARIO[start..].find("],\n").unwrap() + 3;
    let text = format!("{}{}", &EXAMPLE_SCENARIO[..start], &EXAMPLE_SCENARIO[end..]);
    let path = dir.join("s.scenario.ron");
    std::fs::write(&path, text).unwrap();
    let out = deft(&["faults", path.to_str().unwrap(), "--seeds", "1..1"]);
    assert_eq!(out.code, 1, "{}\n{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("UNEXPECTED"), "{}", out.stdout);
    assert!(
        out.stdout
            .contains("failed safely reach-and-grasp (GripperStall), strength 3, seed 1"),
        "{}",
        out.stdout
    );
}

/// The README's example faults load in the example scenario, and it still runs.
#[test]
fn the_readme_faults_example_loads_and_runs() {
    let readme = include_str!("../../README.md");
    let start = readme.find("```ron\nfaults:").expect("a faults block") + "```ron\n".len();
    let block = &readme[start..start + readme[start..].find("```").unwrap()];
    let dir = scratch("readme-faults");
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    let (path, _) = write_edited(
        &dir,
        "s.scenario.ron",
        EXAMPLE_SCENARIO,
        "    seed: 1,\n",
        &format!("    seed: 1,\n{block}"),
    );
    let mut scenario = load_scenario(&path).unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(scenario.spec.faults.len(), 4);
    let report = run(&mut scenario, None);
    assert!(
        report
            .trace
            .rows()
            .iter()
            .all(|r| r.command.iter().all(|v| v.is_finite()))
    );
}
