//! The control loop, end to end on a tiny deterministic noisy plant: completion,
//! determinism by seed, timeouts, faults, and the trace's CSV and JSON Lines forms.

mod common;

use common::{MS, MoveTo, NoisyIntegrator, Probe};
use deft_framework::trace::csv_header;
use deft_framework::{
    Axis, AxisSet, ControlMode, EventSet, FailReason, GroundTruth, ModeKind, Node, Outcome, Plant,
    RunConfig, Runner, Status, Trace, TraceRow, nanos_to_seconds,
};

const NOISE_M: f64 = 1e-4;
const TARGET_M: f64 = 0.05;
const GAIN: f64 = 2.0;
const TOLERANCE_M: f64 = 5e-4;
const PERIOD: u64 = NoisyIntegrator::CONTROL_PERIOD_NS;

fn move_to() -> MoveTo {
    MoveTo {
        target_m: TARGET_M,
        gain: GAIN,
        tolerance_m: TOLERANCE_M,
    }
}

fn run_with(root: &mut dyn Node, seed: u64, duration_ns: u64) -> (Outcome, Trace, NoisyIntegrator) {
    let mut plant = NoisyIntegrator::new(NOISE_M);
    let (outcome, trace) = Runner::new(&mut plant, root, RunConfig { duration_ns, seed }).run();
    (outcome, trace, plant)
}

fn run_move(seed: u64) -> (Outcome, Trace, NoisyIntegrator) {
    run_with(&mut move_to(), seed, 10_000 * MS)
}

fn csv(trace: &Trace) -> String {
    let mut out = Vec::new();
    trace.write_csv(&mut out).unwrap();
    String::from_utf8(out).unwrap()
}

fn jsonl(trace: &Trace) -> String {
    let mut out = Vec::new();
    trace.write_jsonl(&mut out).unwrap();
    String::from_utf8(out).unwrap()
}

fn true_x(row: &TraceRow) -> f64 {
    row.truth.object_pose_in_base.unwrap().translation.x
}

#[test]
fn a_task_runs_to_completion_on_the_noisy_plant() {
    let (outcome, trace, plant) = run_move(7);
    assert_eq!(outcome, Outcome::Succeeded);
    let rows = trace.rows();
    // From 50 mm away at 2 /s to within 0.5 mm: about ln(100)/2 ≈ 2.3 s.
    assert!((200..300).contains(&rows.len()), "{} ticks", rows.len());
    let last = rows.last().unwrap();
    assert_eq!(last.status, Status::Done);
    assert!(
        rows[..rows.len() - 1]
            .iter()
            .all(|r| r.status == Status::Running)
    );
    // Done on the sensed position, so the truth is within tolerance plus noise.
    assert!((plant.x() - TARGET_M).abs() < TOLERANCE_M + NOISE_M);
    assert_eq!(plant.x(), true_x(last), "no advance after the end");

    let mut x = 0.0;
    let mut noisy = 0;
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.time_ns, i as u64 * PERIOD);
        assert_eq!(row.phase, None);
        assert_eq!(row.events, EventSet::EMPTY);
        assert_eq!(row.mode, ModeKind::Velocity);
        // The command is the node's P law on what it sensed, on vx only.
        let sensed = row.percepts.tool.unwrap().value.position_m().x;
        approx::assert_abs_diff_eq!(
            row.command[Axis::Vx.index()],
            GAIN * (TARGET_M - sensed),
            epsilon = 1e-15
        );
        assert!(Axis::ALL[1..].iter().all(|a| row.command[a.index()] == 0.0));
        // The plant integrated the previous commands; the sensor adds bounded noise.
        approx::assert_abs_diff_eq!(true_x(row), x, epsilon = 1e-12);
        let noise = sensed - true_x(row);
        assert!(noise.abs() <= NOISE_M, "noise {noise:e}");
        if noise.abs() > NOISE_M / 10.0 {
            noisy += 1;
        }
        x += row.command[Axis::Vx.index()] * nanos_to_seconds(PERIOD);
    }
    assert!(noisy > rows.len() / 2, "the sensor is noisy");
}

#[test]
fn the_same_seed_gives_an_identical_trace_and_another_seed_does_not() {
    let (o1, t1, _) = run_move(42);
    let (o2, t2, _) = run_move(42);
    assert_eq!(o1, o2);
    assert_eq!(t1.rows().len(), t2.rows().len());
    // Every channel of this plant is present, so no NaN makes `==` vacuous.
    for (a, b) in t1.rows().iter().zip(t2.rows()) {
        assert_eq!(a, b);
    }
    assert_eq!(csv(&t1).as_bytes(), csv(&t2).as_bytes());
    assert_eq!(jsonl(&t1).as_bytes(), jsonl(&t2).as_bytes());

    let (o3, t3, _) = run_move(43);
    assert_eq!(o3, Outcome::Succeeded);
    assert_ne!(
        t1.rows()[0].percepts,
        t3.rows()[0].percepts,
        "the first sample's noise depends on the seed"
    );
    assert_ne!(csv(&t1), csv(&t3));
    // Running again after a different seed still reproduces the first run: the plant
    // is fully reset.
    let mut plant = NoisyIntegrator::new(NOISE_M);
    let mut node = move_to();
    let config = |seed| RunConfig {
        duration_ns: 10_000 * MS,
        seed,
    };
    let _ = Runner::new(&mut plant, &mut node, config(43)).run();
    let (_, t4) = Runner::new(&mut plant, &mut node, config(42)).run();
    assert_eq!(csv(&t1), csv(&t4));
}

#[test]
fn a_task_that_never_finishes_times_out_at_the_duration() {
    for duration_ms in [100, 95] {
        let mut node = Probe::new("forever").axis(Axis::Vx, 0.01);
        let (outcome, trace, plant) = run_with(&mut node, 1, duration_ms * MS);
        assert_eq!(outcome, Outcome::TimedOut, "{duration_ms} ms");
        // Ticks at 0, 10, …, 90 ms: the next would be at or past the duration.
        let rows = trace.rows();
        assert_eq!(rows.len(), 10, "{duration_ms} ms");
        assert_eq!(rows.last().unwrap().time_ns, 90 * MS);
        assert!(rows.iter().all(|r| r.status == Status::Running));
        // 0.01 m/s over the nine periods the plant was advanced.
        approx::assert_abs_diff_eq!(plant.x(), 9.0e-4, epsilon = 1e-15);
    }
}

#[test]
fn asking_for_a_mode_the_plant_lacks_fails_the_run_before_commanding_it() {
    let cases = [
        (
            ControlMode::ForceFloat {
                axes: AxisSet::of(&[Axis::Vz]),
            },
            ModeKind::ForceFloat,
        ),
        (
            ControlMode::ObjectStiffness(deft_framework::ObjectStiffness {
                stiffness: nalgebra::Vector3::new(100.0, 100.0, 1.0),
                damping: nalgebra::Vector3::new(1.0, 1.0, 0.01),
                centre_of_compliance_m: nalgebra::Vector2::zeros(),
                grasp_force_n: 1.0,
                object_weight_n: 0.0,
                grasp_model: deft_framework::GraspModel::default(),
            }),
            ModeKind::ObjectStiffness,
        ),
    ];
    for (mode, kind) in cases {
        // Velocity for three ticks, then the unsupported mode.
        let velocity = Probe::new("v").axis(Axis::Vx, 0.01).done_after(3);
        let float = Probe::new("m").axis(Axis::Vx, 0.01).mode(mode);
        let mut root = deft_framework::Serial::new(vec![Box::new(velocity), Box::new(float)]);
        let (outcome, trace, plant) = run_with(&mut root, 1, 1_000 * MS);
        assert_eq!(outcome, Outcome::Failed(FailReason::UnsupportedMode(kind)));
        assert_eq!(
            outcome.to_string(),
            format!("failed: the plant does not support mode {}", kind.name())
        );
        let rows = trace.rows();
        assert_eq!(rows.len(), 4);
        assert_eq!(rows[3].mode, kind);
        assert!(rows[..3].iter().all(|r| r.mode == ModeKind::Velocity));
        // The faulty tick's command was never sent: three periods of motion only.
        approx::assert_abs_diff_eq!(plant.x(), 3.0e-4, epsilon = 1e-15);
    }
    // Velocity asked for explicitly is always fine.
    let mut node = Probe::new("v")
        .axis(Axis::Vx, 0.01)
        .mode(ControlMode::Velocity)
        .done_after(2);
    let (outcome, _, _) = run_with(&mut node, 1, 1_000 * MS);
    assert_eq!(outcome, Outcome::Succeeded);
}

#[test]
fn a_non_finite_row_fails_the_run_with_non_finite_command() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut node = Probe::new("bad").axis(Axis::Vx, bad);
        let (outcome, trace, plant) = run_with(&mut node, 1, 1_000 * MS);
        assert_eq!(
            outcome,
            Outcome::Failed(FailReason::NonFiniteCommand),
            "{bad}"
        );
        let rows = trace.rows();
        assert_eq!(rows.len(), 1);
        // The recorded command is zeroed, not NaN, and the plant never moved.
        assert!(rows[0].command.iter().all(|&v| v == 0.0));
        assert_eq!(plant.x(), 0.0);
        assert_eq!(plant.time_ns(), 0);
    }
    // A NaN in the Jacobian itself poisons every axis of the solve.
    let mut j = deft_framework::AxisVector::zeros();
    j[Axis::Vx.index()] = 1.0;
    j[Axis::Vz.index()] = f64::NAN;
    let mut node = Probe::new("bad").row(j, 0.01);
    let (outcome, _, _) = run_with(&mut node, 1, 1_000 * MS);
    assert_eq!(outcome, Outcome::Failed(FailReason::NonFiniteCommand));
}

#[test]
fn too_many_rows_fail_the_run_with_effort_overflow() {
    let mut node = Probe::new("many");
    for _ in 0..=deft_framework::MAX_TASK_ROWS {
        node = node.axis(Axis::Vx, 0.01);
    }
    let (outcome, trace, _) = run_with(&mut node, 1, 1_000 * MS);
    assert_eq!(outcome, Outcome::Failed(FailReason::EffortOverflow));
    assert_eq!(trace.rows().len(), 1);
}

#[test]
fn a_failing_root_fails_the_run_with_task() {
    let mut node = Probe::new("f").axis(Axis::Vx, 0.01).fail_after(2);
    let (outcome, trace, _) = run_with(&mut node, 1, 1_000 * MS);
    assert_eq!(outcome, Outcome::Failed(FailReason::Task));
    assert_eq!(trace.rows().len(), 3);
    assert_eq!(trace.rows()[2].status, Status::Failed);
}

#[test]
fn the_csv_has_the_header_and_one_line_per_tick() {
    let (_, trace, _) = run_move(3);
    let text = csv(&trace);
    assert!(text.ends_with('\n'));
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], csv_header().join(","));
    assert_eq!(lines.len(), trace.rows().len() + 1);
    let col = |name: &str| csv_header().iter().position(|h| h == name).unwrap();
    for (line, row) in lines[1..].iter().zip(trace.rows()) {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), csv_header().len(), "{line}");
        let num = |name: &str| fields[col(name)].parse::<f64>().unwrap();
        approx::assert_abs_diff_eq!(num("t_s"), nanos_to_seconds(row.time_ns), epsilon = 1e-15);
        assert_eq!(fields[col("phase")], "");
        assert_eq!(fields[col("events")], "");
        assert_eq!(fields[col("status")], row.status.name());
        assert_eq!(fields[col("mode")], "Velocity");
        // Numbers round-trip exactly.
        assert_eq!(num("cmd_vx"), row.command[Axis::Vx.index()]);
        assert_eq!(
            num("tool_x"),
            row.percepts.tool.unwrap().value.position_m().x
        );
        assert_eq!(num("object_x"), true_x(row));
        assert_eq!(num("finger1_force"), 0.0);
    }
    assert_eq!(
        lines.last().unwrap().split(',').nth(col("status")),
        Some("done")
    );
}

/// The text of a numeric value in a flat JSON object.
fn raw_number<'a>(line: &'a str, key: &str) -> &'a str {
    let start = line.find(&format!("\"{key}\":")).unwrap() + key.len() + 3;
    let rest = &line[start..];
    &rest[..rest.find([',', '}']).unwrap()]
}

#[test]
fn the_jsonl_has_one_object_per_tick_with_the_csv_keys() {
    let (_, trace, _) = run_move(3);
    let text = jsonl(&trace);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), trace.rows().len());
    for (line, row) in lines.iter().zip(trace.rows()) {
        let value: serde_json::Value = serde_json::from_str(line).unwrap();
        let obj = value.as_object().expect("an object per line");
        assert_eq!(obj.len(), csv_header().len());
        for key in csv_header() {
            assert!(obj.contains_key(&key), "missing {key}");
        }
        assert_eq!(obj["events"], serde_json::json!([]));
        assert_eq!(obj["status"], row.status.name());
        assert_eq!(obj["phase"], "");
        // serde_json's default float parser may be off by an ulp (it is not built with
        // `float_roundtrip`), so the numbers are checked on the raw text, which must
        // round-trip exactly, and through serde_json to a relative 1e-15.
        for (key, value) in [
            ("cmd_vx", row.command[Axis::Vx.index()]),
            ("tool_x", row.percepts.tool.unwrap().value.position_m().x),
            ("object_x", true_x(row)),
        ] {
            assert_eq!(
                raw_number(line, key).parse::<f64>().unwrap(),
                value,
                "{key}"
            );
            approx::assert_relative_eq!(obj[key].as_f64().unwrap(), value, max_relative = 1e-15);
        }
        let t = obj["t_s"].as_f64().unwrap();
        approx::assert_abs_diff_eq!(t, nanos_to_seconds(row.time_ns), epsilon = 1e-15);
    }
}

#[test]
fn missing_channels_are_empty_in_csv_and_null_in_json_and_events_are_named() {
    let mut trace = Trace::with_capacity(vec!["approach".into(), "grasp".into()], 2);
    trace.stored_names = vec!["grasp_force".into()];
    let mut writes = deft_framework::store::TickWrites::default();
    writes.push(
        deft_framework::store::SlotId(0),
        deft_framework::store::StoredValue::Scalar(2.2),
    );
    let row = TraceRow {
        time_ns: 20 * MS,
        phase: Some(1),
        events: EventSet::of(deft_framework::EventKind::new("Contact"))
            .union(EventSet::of(deft_framework::EventKind::DONE)),
        writes,
        status: Status::Running,
        command: deft_framework::AxisVector::zeros(),
        mode: ModeKind::ForceFloat,
        percepts: deft_framework::Percepts::default(),
        truth: GroundTruth::default(),
    };
    trace.record(row);
    trace.record(row);
    trace.record(row); // beyond capacity: dropped, never reallocated
    assert_eq!(trace.rows().len(), 2);

    let text = csv(&trace);
    let line = text.lines().nth(1).unwrap();
    let fields: Vec<&str> = line.split(',').collect();
    let col = |name: &str| csv_header().iter().position(|h| h == name).unwrap();
    assert_eq!(fields[col("phase")], "grasp");
    assert_eq!(fields[col("events")], "Contact Done");
    assert_eq!(fields[col("stored")], "grasp_force=2.200000");
    assert_eq!(fields[col("mode")], "ForceFloat");
    for name in [
        "tool_x",
        "wrist_force",
        "finger0_force",
        "object_x",
        "object_yaw",
    ] {
        assert_eq!(fields[col(name)], "", "{name}");
    }
    assert_eq!(fields[col("true_finger0_force")], "0");

    let text = jsonl(&trace);
    let obj: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    assert_eq!(obj["events"], serde_json::json!(["Contact", "Done"]));
    assert_eq!(obj["stored"], "grasp_force=2.200000");
    assert_eq!(obj["phase"], "grasp");
    assert!(obj["tool_x"].is_null() && obj["object_yaw"].is_null());
    assert_eq!(obj["true_finger0_force"].as_f64(), Some(0.0));
}

#[test]
fn trace_times_are_the_shortest_decimal_of_the_tick_time() {
    let mut node = Probe::new("forever").axis(Axis::Vx, 0.0);
    let (_, trace, _) = run_with(&mut node, 1, 100 * MS);
    let text = csv(&trace);
    let times: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(
        times,
        [
            "0", "0.01", "0.02", "0.03", "0.04", "0.05", "0.06", "0.07", "0.08", "0.09"
        ]
    );
    assert_eq!(nanos_to_seconds(30 * MS), 0.03);
    assert_eq!(nanos_to_seconds(9 * MS), 0.009);
}

/// The trace keeps every column it had when each channel declared its own: the same
/// names (their order now follows the types: command, percepts, then truth).
#[test]
fn the_trace_header_names_every_channel() {
    let mut header = csv_header();
    let mut expected: Vec<String> = [
        "t_s",
        "phase",
        "events",
        "stored",
        "status",
        "cmd_vx",
        "cmd_vy",
        "cmd_vz",
        "cmd_wx",
        "cmd_wy",
        "cmd_wz",
        "cmd_grip",
        "mode",
        "tool_x",
        "tool_y",
        "tool_z",
        "tool_yaw",
        "opening",
        "wrist_force",
        "finger0_force",
        "finger1_force",
        "object_x",
        "object_y",
        "object_z",
        "object_yaw",
        "true_finger0_force",
        "true_finger1_force",
        "object_fx",
        "object_fy",
        "object_fz",
        "object_tx",
        "object_ty",
        "object_tz",
        "finger0_tactile_force",
        "finger0_tip_fx",
        "finger0_tip_fy",
        "finger0_tip_m",
        "finger0_sr1",
        "finger0_sr2",
        "finger0_sr3",
        "finger0_sr4",
        "finger0_accel",
        "true_finger0_arc",
        "true_finger0_shear",
        "finger1_tactile_force",
        "finger1_tip_fx",
        "finger1_tip_fy",
        "finger1_tip_m",
        "finger1_sr1",
        "finger1_sr2",
        "finger1_sr3",
        "finger1_sr4",
        "finger1_accel",
        "true_finger1_arc",
        "true_finger1_shear",
        "env_fx",
        "env_fy",
        "env_fz",
        "probe_fx",
        "probe_fy",
        "probe_fz",
        "tracked_x",
        "tracked_y",
        "tracked_yaw",
        "vision_setpoint_x",
        "vision_setpoint_y",
        "vision_setpoint_z",
        "vision_grasp_x",
        "vision_grasp_y",
        "vision_grasp_z",
        "mount_fx",
        "mount_fy",
        "mount_fz",
        "mount_tx",
        "mount_ty",
        "mount_tz",
        "joints_at_limit",
    ]
    .map(String::from)
    .to_vec();
    assert_eq!(&header[..5], ["t_s", "phase", "events", "stored", "status"]);
    header.sort();
    expected.sort();
    assert_eq!(header, expected);
}
