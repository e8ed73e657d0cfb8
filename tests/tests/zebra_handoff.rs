//! The chapter-4 hand-offs end to end (§4.3.2-4.3.3, NUMBERS.md §4: "succeeds; force on
//! the held object ≤ 1 N"), for seeds 1–5: the pen with the sensor-space primitive
//! (Fig 4.9), the floppy disk with vision and touch on separate axes (Fig 4.10), and eq
//! 4.7 with vision over touch. With the physics behind a row removed: without touch
//! (force-float closing blind) the pen's hand-off fails on its squeeze and the disk is
//! taken over turned 4.6° against the jaws (Fig 4.10's angle row fails); without eq 4.6
//! the jaws squeeze the turned disk through offset contacts and turn it in the hand;
//! with touch alone the tool leaves the visual goal that vision on top keeps; a hand in
//! front of the pen hides it from the cameras and the task fails on `Occluded`.

use deft_framework::{EventKind, FailReason, Outcome, TraceRow};
use deft_tasks::evaluate::{RunReport, run};
use nalgebra::Vector3;

const PEN: &str = "zebra/handoff_pen.scenario.ron";
const FLOPPY: &str = "zebra/handoff_floppy.scenario.ron";
const PRIORITISED: &str = "zebra/prioritised_pen.scenario.ron";

/// Runs shipped scenario `file` at `seed` with `edits` (text replacements) applied.
fn run_with(file: &str, seed: u64, edits: &[(&str, &str)]) -> RunReport {
    let mut s = deft_tests::scenario_with(file, edits);
    run(&mut s, Some(seed))
}

/// Runs shipped scenario `file` at `seed` with its task's text edited by `task_edits`
/// (each a text the task must contain): the way a test takes a modality out of a task.
fn run_with_task(file: &str, seed: u64, task_edits: &[(&str, &str)]) -> RunReport {
    run(
        &mut deft_tests::scenario_with_task(file, task_edits),
        Some(seed),
    )
}

fn seconds(row: &TraceRow) -> f64 {
    row.time_ns as f64 * 1e-9
}

/// When the phase `name` was first entered, s.
fn entered(report: &RunReport, name: &str) -> Option<f64> {
    let index = report.trace.phase_names.iter().position(|p| p == name)?;
    report
        .trace
        .rows()
        .iter()
        .find(|r| r.phase == Some(index as u16))
        .map(seconds)
}

/// Peak |net force| the gripper applied to the object, N.
fn peak_object_force(report: &RunReport) -> f64 {
    report
        .trace
        .rows()
        .iter()
        .map(|r| r.truth.force_on_object_n.norm())
        .fold(0.0, f64::max)
}

/// The first time both fingertips have pressed with `force_n` for `dwell_s` (the
/// human's let-go rule), s.
fn held_since(report: &RunReport, force_n: f64, dwell_s: f64) -> Option<f64> {
    let mut since = None;
    for r in report.trace.rows() {
        if r.truth.contact_force_n.iter().all(|f| *f >= force_n) {
            let t0 = *since.get_or_insert(seconds(r));
            if seconds(r) - t0 >= dwell_s {
                return Some(seconds(r));
            }
        } else {
            since = None;
        }
    }
    None
}

/// The lowest the object went below where it was presented, m (a hand that let go
/// before the robot held it would drop it).
fn drop_m(report: &RunReport) -> f64 {
    let rows = report.trace.rows();
    let z0 = rows[0].truth.object_pose_in_base.unwrap().translation.z;
    rows.iter()
        .filter_map(|r| r.truth.object_pose_in_base)
        .map(|p| z0 - p.translation.z)
        .fold(f64::MIN, f64::max)
}

/// Rise of the object over the run, m.
fn lift_m(report: &RunReport) -> f64 {
    let rows = report.trace.rows();
    let z = |r: &TraceRow| r.truth.object_pose_in_base.unwrap().translation.z;
    z(rows.last().unwrap()) - z(&rows[0])
}

fn check_handoff(file: &str, seed: u64) -> RunReport {
    let report = run_with(file, seed, &[]);
    assert_eq!(report.outcome, Outcome::Succeeded, "{file} seed {seed}");
    let hold = entered(&report, "hold").expect("hold entered");
    let force = peak_object_force(&report);
    // NUMBERS §4: force on the held object ≤ 1 N.
    assert!(
        force <= 1.0,
        "{file} seed {seed}: peak object force {force} N"
    );
    // The hand let go only once the robot held it: the object never fell, both tips
    // pressed 1 N for 0.3 s before the hold began, and the robot then carried it up
    // the 5 cm it lifted (the hand's 200 N/m grip would have held it back).
    let held = held_since(&report, 1.0, 0.3).expect("both tips pressed 1 N for 0.3 s");
    assert!(
        held <= hold,
        "{file} seed {seed}: held at {held} s, hold at {hold} s"
    );
    let dropped = drop_m(&report);
    assert!(dropped < 0.015, "{file} seed {seed}: fell {dropped} m");
    let lift = lift_m(&report);
    assert!(lift > 0.03, "{file} seed {seed}: lifted {lift} m");
    println!(
        "{file} seed {seed}: hold at {hold:.2} s, held (1 N, 0.3 s) at {held:.2} s, peak object force {force:.3} N, lift {lift:.4} m, wall {:.2} s",
        report.wall_time_s
    );
    report
}

#[test]
fn fig_4_9_the_pen_is_taken_from_a_moving_hand_with_under_1_n_on_it() {
    for seed in 1..=5 {
        check_handoff(PEN, seed);
    }
}

#[test]
fn fig_4_10_the_disk_is_taken_from_a_moving_hand_with_under_1_n_on_it() {
    for seed in 1..=5 {
        check_handoff(FLOPPY, seed);
    }
}

#[test]
fn eq_4_7_vision_over_touch_takes_the_pen_with_under_1_n_on_it() {
    for seed in 1..=5 {
        check_handoff(PRIORITISED, seed);
    }
}

/// The turn about the tool's x (the fingertip axis) that takes `tool_ref` (tool frame)
/// onto the object's `direction` (object frame), both projected on the tool's y-z plane
/// (the gripper's plane), when the hold phase is entered (both fingers loaded, the hand
/// still holding: after it lets go the pen is free to pivot between two point contacts,
/// see the report), degrees, folded into ±90°: the gripper's
/// orientation with respect to the object (Fig 4.4's measure, φ = α/ρ of §4.2.2). For
/// the pen, its axis against the approach (its roll about its own axis does not count);
/// for the disk, its face normal against the jaw axis.
fn final_turn_deg(report: &RunReport, direction: Vector3<f64>, tool_ref: Vector3<f64>) -> f64 {
    let hold = entered(report, "hold").expect("hold entered");
    let row = report
        .trace
        .rows()
        .iter()
        .find(|r| seconds(r) >= hold)
        .unwrap();
    let tool = row.truth.tool_pose_in_base.unwrap();
    let object = row.truth.object_pose_in_base.unwrap();
    let d = tool.rotation.inverse() * (object.rotation * direction);
    let (y, z) = (d.y, d.z);
    let (ry, rz) = (tool_ref.y, tool_ref.z);
    // Angle from (ry, rz) to (y, z) in the tool's y-z plane, positive about +x.
    let mut angle = (ry * z - rz * y).atan2(ry * y + rz * z).to_degrees();
    if angle > 90.0 {
        angle -= 180.0;
    } else if angle < -90.0 {
        angle += 180.0;
    }
    angle
}

/// Peak |torque| the fingers put on the object about the tool's x (the fingertip axis:
/// the turn the arrays see as φ) over the rows of `phases`, N·m. A gripper turned off
/// the object's faces squeezes it through contacts whose lines of action are offset,
/// a couple that turns the object in its holder's hand (§4.3.2: "Not compensating for
/// the orientation angle would impose a torque on the object").
fn peak_turning_torque_nm(report: &RunReport, phases: &[&str]) -> f64 {
    let names = &report.trace.phase_names;
    let wanted: Vec<u16> = phases
        .iter()
        .filter_map(|p| names.iter().position(|n| n == p).map(|i| i as u16))
        .collect();
    report
        .trace
        .rows()
        .iter()
        .filter(|r| r.phase.is_some_and(|p| wanted.contains(&p)))
        .filter_map(|r| {
            let x = r.truth.tool_pose_in_base?.rotation * Vector3::x();
            Some(r.truth.torque_on_object_nm.dot(&x).abs())
        })
        .fold(0.0, f64::max)
}

/// The disk's face normal against the jaw axis.
fn disk_turn_deg(report: &RunReport) -> f64 {
    final_turn_deg(report, Vector3::z(), Vector3::y())
}

/// RMS over the rows of `phases` of the distance between the triangulated set-point and
/// grasp point (the point-to-point task's error as the cameras see it), m.
fn visual_error_rms_m(report: &RunReport, phases: &[&str]) -> f64 {
    let names = &report.trace.phase_names;
    let wanted: Vec<u16> = phases
        .iter()
        .filter_map(|p| names.iter().position(|n| n == p).map(|i| i as u16))
        .collect();
    let (mut sum, mut n) = (0.0, 0usize);
    for r in report.trace.rows() {
        if !r.phase.is_some_and(|p| wanted.contains(&p)) {
            continue;
        }
        let Some(frame) = r.percepts.vision.as_ref().map(|v| &v.value) else {
            continue;
        };
        let (Some(s), Some(g)) = (
            frame.triangulate(deft_framework::Feature::Setpoint),
            frame.triangulate(deft_framework::Feature::GraspPoint),
        ) else {
            continue;
        };
        sum += (s - g).norm_squared();
        n += 1;
    }
    assert!(n > 10, "too few frames in {phases:?}: {n}");
    (sum / n as f64).sqrt()
}

/// Peak |commanded wx| (the turn about the fingertip axis) over the rows of `phases`,
/// rad/s.
fn peak_turn_rate(report: &RunReport, phases: &[&str]) -> f64 {
    let names = &report.trace.phase_names;
    let wanted: Vec<u16> = phases
        .iter()
        .filter_map(|p| names.iter().position(|n| n == p).map(|i| i as u16))
        .collect();
    report
        .trace
        .rows()
        .iter()
        .filter(|r| r.phase.is_some_and(|p| wanted.contains(&p)))
        .map(|r| r.command[deft_framework::Axis::Wx.index()].abs())
        .fold(0.0, f64::max)
}

/// Eq 4.6 removed from every sensor-space primitive of a task.
const NO_ANGLE: (&str, &str) = ("angle_gain: 1.0", "angle_gain: 0.0");

#[test]
fn fig_4_10_without_eq_4_6_the_squeeze_turns_the_disk_in_the_hand() {
    // The hand turns the disk 8° about the vertical (out of the camera plane) while the
    // jaws close. With eq 4.6 the gripper turns to the disk's faces before the squeeze
    // rises; without it the jaws squeeze a turned disk through offset contact lines, a
    // couple that turns the disk back in the holder's compliant hand.
    let (mut with, mut without) = (0.0, 0.0);
    for seed in 1..=5 {
        let w = run_with(FLOPPY, seed, &[]);
        let n = run_with_task(FLOPPY, seed, &[NO_ANGLE]);
        let (a, b) = (
            peak_turning_torque_nm(&w, &["load"]),
            peak_turning_torque_nm(&n, &["load"]),
        );
        println!(
            "seed {seed}: turning torque in the load {a:.4} N·m with eq 4.6, {b:.4} without; angle at hold {:.2}° / {:.2}°",
            disk_turn_deg(&w),
            disk_turn_deg(&n)
        );
        assert!(a < b, "seed {seed}: {a} N·m with, {b} N·m without");
        with += a / 5.0;
        without += b / 5.0;
    }
    assert!(
        with < 0.8 * without,
        "mean {with} N·m with, {without} N·m without"
    );
}

/// The grasp without touch: vision brings the gripper as before, then the jaws close
/// blind in force-float (the wrist sensor servoed to zero on vy and wx, §4.3.2's
/// comparison) until they stall, hold, and the arm lifts; no tactile term is left.
const BLIND: &[(&str, &str)] = &[
    ("MakeContact(speed: 0.008, threshold: 0.15),", ""),
    (
        "SensorSpace(force: 0.5, gain: 0.01, angle_gain: 1.0, tolerance: 0.15, threshold: 0.15)",
        "ServoFloat(axes: [vy, wx], speed: 0.004)",
    ),
    (
        "SensorSpace(force: 2.0, gain: 0.002, angle_gain: 1.0, tolerance: 0.2, threshold: 0.15)",
        "ServoFloat(axes: [vy, wx], speed: 0.0005)",
    ),
    (
        r#"(Contact(finger: Both, by: TactileSum(threshold: 1.6), hold: 0.5), "hold")"#,
        r#"(After(seconds: 0.05), "hold")"#,
    ),
    (
        "IncreaseGraspForce(force: 2.0, gain: 0.002, tolerance: 0.2),",
        "",
    ),
];

fn check_without_touch(file: &str, edits: &[(&str, &str)]) {
    for seed in 1..=5 {
        let touch = run_with(file, seed, &[]);
        let blind = run_with_task(file, seed, edits);
        // The net force barely shows it (the hand's compliant grip lets the object
        // centre itself between closing jaws); the squeeze does: blind, the jaws close
        // until the screw stalls (Fig 4.7 without touch: over 6 N).
        let (a, b) = (peak_object_force(&touch), peak_object_force(&blind));
        let (ga, gb) = (
            touch.metrics.peak_grasp_force_n,
            blind.metrics.peak_grasp_force_n,
        );
        println!(
            "{file} seed {seed}: touch {:?}, net {a:.3} N, grasp {ga:.2} N; without touch {:?}, net {b:.3} N, grasp {gb:.2} N",
            touch.outcome, blind.outcome
        );
        assert!(
            blind.outcome != Outcome::Succeeded || b > 1.0 || gb > 2.0 * ga,
            "{file} seed {seed}: without touch {:?}, net {b} N, grasp {gb} N against {ga} N",
            blind.outcome
        );
    }
}

/// |Yaw| of the disk about the base's vertical (the fingertip axis) when the lift
/// begins, degrees: where the grasp left the disk the hand had turned 8° about it.
fn disk_yaw_at_lift_deg(report: &RunReport) -> f64 {
    let lift = entered(report, "lift").expect("lift entered");
    let row = report
        .trace
        .rows()
        .iter()
        .find(|r| seconds(r) >= lift)
        .unwrap();
    let pose = row.truth.object_pose_in_base.unwrap();
    pose.rotation.euler_angles().2.to_degrees().abs()
}

#[test]
fn fig_4_10_without_touch_the_squeeze_turns_the_disk_onto_the_jaws() {
    // The hand turns the disk 8° about the fingertip axis (out of the camera plane) as
    // the jaws close. With touch, eq 4.6 turns the gripper onto the disk's faces before
    // the squeeze rises; blind, force-float closes the jaws on the turned disk and
    // floats the wrist on what the wrist sensor feels, which the compliant hand's small
    // couple barely moves (Fig 4.4: "the moment generated by the gripper was relatively
    // small"), so the robot takes the disk over still turned against the jaws.
    for seed in 1..=5 {
        let touch = run_with(FLOPPY, seed, &[]);
        let blind = run_with_task(FLOPPY, seed, BLIND);
        let no_angle = run_with_task(FLOPPY, seed, &[NO_ANGLE]);
        let (ya, yb, yn) = (
            disk_yaw_at_lift_deg(&touch),
            disk_yaw_at_lift_deg(&blind),
            disk_yaw_at_lift_deg(&no_angle),
        );
        println!(
            "seed {seed}: disk yaw at the lift {ya:.2}° with touch ({:?}), {yb:.2}° blind ({:?}), {yn:.2}° without eq 4.6",
            touch.outcome, blind.outcome
        );
        // The robot adapts to the hand, not the hand to the robot (§4.3.2): with touch
        // the gripper turned to the disk and the disk is lifted about as the hand had
        // turned it (5.9-6.6° measured); without touch's orientation control (blind, or
        // without eq 4.6) the squeeze turned the disk back onto the jaws once the hand
        // had let go (0.1-1.5° left).
        let yaw_row = |r: &RunReport| {
            r.thesis_rows
                .iter()
                .find(|t| t.quantity.starts_with("disk's turn"))
                .expect("the floppy scenario has the disk's turn row")
                .pass
        };
        assert!(
            yaw_row(&touch) && !yaw_row(&blind) && !yaw_row(&no_angle),
            "seed {seed}: disk yaw at the lift {ya}° touch, {yb}° blind, {yn}° without eq 4.6"
        );
        assert!(
            ya > 4.0 && yb < 0.5 * ya && yn < 0.5 * ya,
            "seed {seed}: disk yaw at the lift {ya}° touch, {yb}° blind, {yn}° without eq 4.6"
        );
    }
}

#[test]
fn fig_4_9_without_touch_the_hand_off_fails_or_pushes_the_pen_harder() {
    check_without_touch(PEN, BLIND);
}

#[test]
fn eq_4_7_vision_on_top_keeps_its_error_while_touch_turns_and_closes() {
    // With touch alone during the grasp (the sensor-space pen) vision no longer acts and
    // touch's jaw centring moves the tool off the visual goal; with vision on top the
    // point-to-point error stays where vision holds it, while touch still turns the
    // gripper about the fingertip axis and closes the jaws (eq 4.6 and the grip act in
    // the image Jacobian's null space; without eq 4.6 nothing turns it).
    let phases = ["grasp", "load"];
    let (mut prio, mut touch_only) = (0.0, 0.0);
    for seed in 1..=5 {
        let p = run_with(PRIORITISED, seed, &[]);
        let t = run_with(PEN, seed, &[]);
        let e_p = visual_error_rms_m(&p, &phases);
        let e_t = visual_error_rms_m(&t, &phases);
        let turn = peak_turn_rate(&p, &phases);
        let no_turn = peak_turn_rate(&run_with_task(PRIORITISED, seed, &[NO_ANGLE]), &phases);
        println!(
            "seed {seed}: visual error RMS {:.2} mm prioritised, {:.2} mm touch alone; peak wx {turn:.3} rad/s, {no_turn:.3} without eq 4.6",
            e_p * 1e3,
            e_t * 1e3
        );
        assert!(
            turn > 0.02 && no_turn == 0.0,
            "seed {seed}: {turn} {no_turn}"
        );
        prio += e_p / 5.0;
        touch_only += e_t / 5.0;
    }
    // Over the grasp and load the image error with vision on top is what its own servo
    // leaves (2.7-3.9 mm measured, the tracker's noise and the moving pen); with touch
    // alone the tool drifts with the jaw centring (3.4-7.5 mm).
    assert!(prio < 0.8 * touch_only, "{prio} m vs {touch_only} m");
}

#[test]
fn a_hand_in_front_of_the_pen_hides_it_and_the_task_fails_on_occlusion() {
    // The pen presented level, its holder's hand on its axis between the pen's middle
    // and the cameras: the grasp point is hidden in both cameras, point-to-point
    // servoing holds still, the Occluded event fires and the task fails at once rather
    // than reach blind.
    let report = run_with(
        PEN,
        1,
        &[(
            "rotation_deg: (0.0, 15.0, 0.0),\n            hold: (0.055, 0.0, -0.02),",
            "rotation_deg: (0.0, 0.0, 0.0),",
        )],
    );
    assert!(
        matches!(report.outcome, Outcome::Failed(FailReason::Task)),
        "{:?}",
        report.outcome
    );
    let occluded = EventKind::new("Occluded");
    let fired = report
        .trace
        .rows()
        .iter()
        .find(|r| r.events.contains(occluded))
        .map(seconds)
        .expect("Occluded fired");
    assert!(fired <= 1.1, "fired at {fired} s");
    assert!(
        entered(&report, "grasp").is_none(),
        "never reached the grasp"
    );
    assert_eq!(peak_object_force(&report), 0.0, "never touched the pen");
}
