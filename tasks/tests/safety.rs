//! The safety layer end to end: for each limit a task that tries to cross it on a plant
//! that can produce it, stopped with that limit named; a task under every limit runs as
//! it would without the layer; bad limits are located errors (exit 2).
//!
//! The bound checked for the force limits: the safety layer sees the *sensed* force,
//! which lags the true force by at most the sensor's latency plus one sample period, and
//! it looks once per control period. So at the stop the true force may be past the limit
//! by at most what the true force rises in `latency + sample period + control period`,
//! plus the sensor's noise; the tests hold the true force at the stop to the limit plus
//! the largest rise of the true force over that window anywhere in the run, plus 0.05 N
//! of sensor noise. Tool speed and acceleration have no ground-truth column (the truth
//! is the object's), so for them the test checks that the run stops on the first fresh
//! pose sample whose estimate crosses the limit: the one before was under it.

mod common;

use std::path::Path;

use common::*;
use deft_framework::{FailReason, Limit, Outcome, SafetyMonitor, SensorKind};
use deft_tasks::evaluate::{RunReport, run};
use deft_tasks::scenario::load_scenario;

/// A planar-hand grasp of the block the experimenter holds, squeezing to `force` N.
fn hand_grasp(limits: &str, force: f64) -> String {
    format!(
        r#"Scenario(
    name: "squeeze",
    plant: PlanarHand(opening: 0.03, start: InHumanHand, human: Human(), table: None),
    task: Task(
        name: "squeeze",
        root: Serial([
            MakeContact(speed: 0.01, threshold: 0.05),
            MakeTwoFingerContact(force: 0.3, gain: 0.005),
            IncreaseGraspForce(force: {force}, gain: 0.004, tolerance: 0.05),
        ]),
    ),
    duration: 10.0,
    limits: {limits},
)"#
    )
}

/// The integrator's tool moved 0.3 m at a high gain (its own limit caps it at
/// 0.25 m/s).
fn integrator_dash(limits: &str) -> String {
    format!(
        r#"Scenario(
    name: "dash",
    plant: Integrator(opening: 0.06),
    task: Task(name: "dash", root: MoveTo(target: (0.3, 0.0, 0.1), gain: 20.0)),
    duration: 3.0,
    limits: {limits},
)"#
    )
}

fn run_text(test: &str, text: &str) -> (RunReport, deft_framework::PlantSpec) {
    let dir = scratch(test);
    let path = dir.join("s.scenario.ron");
    std::fs::write(&path, text).unwrap();
    let mut s = load_scenario(Path::new(&path)).unwrap_or_else(|d| panic!("{d}"));
    let spec = s.plant.spec().clone();
    (run(&mut s, None), spec)
}

fn stop_of(r: &RunReport) -> deft_framework::SafetyStop {
    match r.outcome {
        Outcome::Failed(FailReason::Safety(stop)) => {
            assert_eq!(r.trace.safety_stop, Some(stop), "the trace keeps the stop");
            let last = r.trace.rows().last().unwrap();
            assert!(last.events.iter().any(|e| e.name() == "SafetyStop"));
            assert_eq!(last.command, deft_framework::AxisVector::zeros());
            stop
        }
        other => panic!("expected a safety stop, got {other}"),
    }
}

/// The true force at the stop against the bound of the module docs; returns how far
/// past the limit the true force got, N.
fn true_force_within_bound(
    r: &RunReport,
    spec: &deft_framework::PlantSpec,
    max: f64,
    force: impl Fn(&deft_framework::TraceRow) -> f64,
) -> f64 {
    let rate = (spec
        .sensors
        .iter()
        .find(|s| s.kind == SensorKind::FingerForce))
    .unwrap()
    .rate;
    let window_ns = rate.latency_ns + rate.period_ns + spec.control_period_ns;
    let ticks = window_ns.div_ceil(spec.control_period_ns) as usize;
    let f: Vec<f64> = r.trace.rows().iter().map(force).collect();
    let rise = (ticks..f.len())
        .map(|k| f[k] - f[k - ticks])
        .fold(0.0, f64::max);
    let past = f.last().unwrap() - max;
    assert!(
        past <= rise + 0.05,
        "true force {} N is {past} N past the limit {max} N; the bound is {rise} + 0.05 N",
        f.last().unwrap()
    );
    past
}

#[test]
fn a_squeeze_past_the_contact_force_limit_stops_before_the_true_force_runs_away() {
    let (r, spec) = run_text("contact", &hand_grasp("Limits(contact_force: 1.5)", 2.5));
    let stop = stop_of(&r);
    assert!(matches!(stop.limit, Limit::ContactForce(_)), "{stop}");
    assert!(stop.value > 1.5 && stop.max == 1.5, "{stop}");
    let past = true_force_within_bound(&r, &spec, 1.5, |row| {
        row.truth.contact_force_n.into_iter().fold(0.0, f64::max)
    });
    println!("contact force: true {past:+.4} N past the limit at the stop");
}

#[test]
fn a_squeeze_past_the_grip_force_limit_stops_with_the_grip_named() {
    let (r, spec) = run_text(
        "grip",
        &hand_grasp("Limits(contact_force: 3.4, grip_force: 1.0)", 2.0),
    );
    let stop = stop_of(&r);
    assert_eq!(stop.limit, Limit::GripForce, "{stop}");
    let past = true_force_within_bound(&r, &spec, 1.0, |row| {
        row.truth
            .contact_force_n
            .into_iter()
            .fold(f64::MAX, f64::min)
    });
    println!("grip force: true {past:+.4} N past the limit at the stop");
}

#[test]
fn the_hands_default_limit_is_its_peak_fingertip_force() {
    let (r, _) = run_text("hand-default", &hand_grasp("Limits()", 1.2));
    assert_eq!(r.outcome, Outcome::Succeeded);
    let dir = scratch("hand-spec");
    let path = dir.join("s.scenario.ron");
    std::fs::write(&path, hand_grasp("Limits()", 1.2)).unwrap();
    let s = load_scenario(&path).unwrap();
    assert_eq!(s.plant.spec().safety.contact_force_n, Some(3.5));
}

/// The tool estimates the monitor makes, replayed over the trace: the speed (or
/// acceleration) it saw at each fresh sample before the stop.
fn replay_stops_at_first_crossing(r: &RunReport, limit: Limit) {
    let stop = r.trace.safety_stop.unwrap();
    let rows = r.trace.rows();
    let limits = deft_framework::SafetyLimits {
        tool_speed_m_s: (limit == Limit::ToolSpeed).then_some(stop.max),
        tool_acceleration_m_s2: (limit == Limit::ToolAcceleration).then_some(stop.max),
        ..Default::default()
    };
    let mut m = SafetyMonitor::new(limits);
    let first = rows.iter().position(|row| m.check(&row.percepts).is_some());
    assert_eq!(first, Some(rows.len() - 1), "stopped on the first crossing");
}

#[test]
fn a_dash_past_the_tool_speed_limit_stops_on_the_first_sample_over_it() {
    let (r, _) = run_text("speed", &integrator_dash("Limits(tool_speed: 0.1)"));
    let stop = stop_of(&r);
    assert_eq!(stop.limit, Limit::ToolSpeed, "{stop}");
    replay_stops_at_first_crossing(&r, Limit::ToolSpeed);
    println!("tool speed: sensed {} m/s at the stop", stop.value);
    // The speed a step can add in one control period is the plant's speed limit, so
    // the sensed speed is at most that past it.
    assert!(stop.value <= 0.25 * 1.01, "{stop}");
}

#[test]
fn a_velocity_step_past_the_acceleration_limit_stops_with_the_acceleration_named() {
    let (r, _) = run_text("accel", &integrator_dash("Limits(tool_acceleration: 2.0)"));
    let stop = stop_of(&r);
    assert_eq!(stop.limit, Limit::ToolAcceleration, "{stop}");
    replay_stops_at_first_crossing(&r, Limit::ToolAcceleration);
    println!("tool acceleration: sensed {} m/s² at the stop", stop.value);
}

#[test]
fn a_task_under_every_limit_runs_as_without_the_layer() {
    // Limits far above anything the grasp reaches, against the plant's defaults: the
    // same trace, tick for tick.
    let generous =
        "Limits(contact_force: 3.4, grip_force: 3.4, tool_speed: 1.0, tool_acceleration: 100.0)";
    let (a, _) = run_text("under-a", &hand_grasp(generous, 1.2));
    let (b, _) = run_text("under-b", &hand_grasp("Limits()", 1.2));
    assert_eq!(a.outcome, Outcome::Succeeded);
    assert_eq!(a.trace.rows(), b.trace.rows());
    assert_eq!(a.trace.safety_stop, None);
}

#[test]
fn a_bad_limit_is_a_located_error() {
    let dir = scratch("bad");
    // The error points at the bad number, or at the unknown field's name.
    for (bad, at, message) in [
        (
            "Limits(grip_force: 0.0)",
            "0.0",
            "`grip_force` must be greater than 0",
        ),
        (
            "Limits(tool_speed: inf)",
            "inf",
            "`tool_speed` is inf: every number must be finite",
        ),
        (
            "Limits(wrist_torque: -1.0)",
            "-1.0",
            "`wrist_torque` must be greater than 0",
        ),
        ("Limits(contact: 1.0)", "contact", "unknown field `contact`"),
    ] {
        let text = hand_grasp(bad, 1.2);
        let path = dir.join("s.scenario.ron");
        std::fs::write(&path, &text).unwrap();
        let out = deft(&["run", path.to_str().unwrap()]);
        let offset = text.find(bad).unwrap() + bad.find(at).unwrap();
        let at = location_at(&path, &text, offset);
        assert_error_at(&out, message, &at);
    }
}

#[test]
fn the_summary_and_json_name_the_limit() {
    let dir = scratch("json");
    let path = dir.join("s.scenario.ron");
    std::fs::write(&path, hand_grasp("Limits(contact_force: 1.5)", 2.5)).unwrap();
    let out = deft(&["run", path.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}", out.stderr);
    assert!(
        out.stdout.contains("safety stop, contact_force (finger"),
        "{}",
        out.stdout
    );
    let out = deft(&["run", "--json", path.to_str().unwrap()]);
    let v: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    assert_eq!(v["safety_stop"]["limit"], "contact_force");
    assert_eq!(v["safety_stop"]["max"], 1.5);
    assert!(v["safety_stop"]["value"].as_f64().unwrap() > 1.5);
}
