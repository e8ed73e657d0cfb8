//! The shipped reach-and-grasp example on the integrator plant, end to end: the
//! prioritised approach keeps the pads in the clearance corridor, the grasp servo lands
//! on its target (the mechanism of Fig 4.7, on the integrator plant), and one seed gives
//! one trace.

use deft_framework::{Axis, Outcome};
use deft_tasks::evaluate::run;
use nalgebra::{UnitQuaternion, Vector3};

#[test]
fn succeeds_meeting_every_expectation_and_its_thesis_row() {
    let mut s = deft_tests::scenario("reach_and_grasp.scenario.ron");
    let report = run(&mut s, None);
    assert_eq!(report.outcome, Outcome::Succeeded);
    for e in &report.expectations {
        assert!(e.pass, "{} — measured {}", e.expectation, e.measured);
    }
    let row = &report.thesis_rows[0];
    assert_eq!(row.figure, "Fig 4.7");
    // NUMBERS.md: within +0.6 / −0.2 N of the 2.2 N target.
    assert!(
        (2.0..=2.8).contains(&row.measured),
        "final grasp force {}",
        row.measured
    );
    assert!(row.pass);
    // Held by friction: the box rose with the tool.
    assert!(
        report.metrics.object_lift_m > 0.045,
        "lift {}",
        report.metrics.object_lift_m
    );
}

#[test]
fn prioritised_approach_comes_down_the_corridor_without_touching_the_box() {
    let mut s = deft_tests::scenario("reach_and_grasp.scenario.ron");
    let report = run(&mut s, None);
    let trace = &report.trace;
    let approach: Vec<_> = trace
        .rows()
        .iter()
        .filter(|r| trace.phase_name(r) == "approach")
        .collect();
    assert!(approach.len() > 50);
    // StayOnLine (top priority, gain 8) owns the horizontal directions: the commanded
    // horizontal velocity is exactly its law, whatever MoveTo (gain 1.5) wants there;
    // MoveTo acts only in the line's null space, the vertical, with its own law. The
    // plant's speed limit may scale the motion down; the command is what the
    // combinator decides.
    for r in &approach {
        let t = r.time_ns as f64 * 1e-9;
        let p = r.percepts.tool.unwrap().value.position_m();
        let tool_in_base =
            UnitQuaternion::from_euler_angles(0.0, 0.0, r.percepts.tool.unwrap().value.yaw_rad())
                * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        let v = tool_in_base * Vector3::new(r.command[0], r.command[1], r.command[2]);
        assert!(
            (v.xy() + 8.0 * p.xy()).norm() < 1e-9,
            "t={t}: horizontal {:?} at {:?}",
            v.xy(),
            p.xy()
        );
        assert!(
            (v.z - 1.5 * (0.025 - p.z)).abs() < 1e-9,
            "t={t}: vertical {} at z {}",
            v.z,
            p.z
        );
        assert_eq!(r.command[Axis::Grip.index()], 0.0);
        // The pads never touch the box while coming down.
        assert_eq!(r.truth.contact_force_n, [0.0, 0.0], "t={t}");
    }
    // When the approach ends the tool is on the line and at the grasp height.
    let last = approach
        .last()
        .unwrap()
        .percepts
        .tool
        .unwrap()
        .value
        .position_m();
    assert!(
        last.xy().norm() < 5e-4 && (last.z - 0.025).abs() < 1e-3,
        "{last:?}"
    );
}

#[test]
fn one_seed_gives_one_trace() {
    let csv = |seed| {
        let mut s = deft_tests::scenario("reach_and_grasp.scenario.ron");
        let report = run(&mut s, Some(seed));
        let mut out = Vec::new();
        report.trace.write_csv(&mut out).unwrap();
        out
    };
    let a = csv(11);
    assert_eq!(a, csv(11), "same seed, same bytes");
    assert_ne!(a, csv(12), "another seed, other sensor noise");
}
