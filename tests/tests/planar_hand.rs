//! The planar hand's chapter-5 scenarios end to end (NUMBERS.md §5), for seeds 1–5, and
//! with the physics behind each row removed or reversed: the rows must come out of the
//! joint friction, the first finger's push and the grasp model, not out of the metric.

use deft_tests::{row, run_succeeding};

const MIN: &str = "hand/min_stiffness.scenario.ron";
const ADDED: &str = "hand/min_stiffness_added_friction.scenario.ron";
const NO_TOUCH: &str = "hand/peg_tip_no_touch.scenario.ron";
const TOUCH: &str = "hand/peg_tip_touch.scenario.ron";

#[test]
fn fig_5_4_the_loop_is_the_joints_friction_around_the_commanded_stiffness() {
    for seed in 1..=5 {
        let low = run_succeeding(MIN, seed, &[]);
        let k = row(&low, "stiffness beyond");
        // NUMBERS §5: 240 N/m ± 25 % (200 commanded, in series with the tips' rubber).
        assert!((180.0..=300.0).contains(&k), "seed {seed}: {k}");
        let high = run_succeeding(ADDED, seed, &[]);
        let friction = row(&high, "friction at the object");
        assert!((0.6..=1.0).contains(&friction), "seed {seed}: {friction}");
        // The low-friction loop is narrower (2 × 0.1 N against 2 × 0.4 N of joint
        // friction); its dead band is too short to size at the trace's 100 Hz on every
        // seed (docs/thesis-bands.md, Discrepancies 15), so only the order is held.
        let low_friction = row(&low, "friction at the object");
        assert!(
            low_friction < 0.5 * friction,
            "seed {seed}: {low_friction} vs {friction}"
        );
    }
}

#[test]
fn fig_5_4_without_joint_friction_the_loop_closes() {
    let report = run_succeeding(
        ADDED,
        1,
        &[("joint_friction: 0.4,", "joint_friction: 0.0,")],
    );
    let friction = row(&report, "friction at the object");
    assert!(
        friction < 0.05,
        "a frictionless hand still shows {friction} N"
    );
}

#[test]
fn fig_5_12_13_the_tip_persists_without_touch_and_is_rolled_out_with_it() {
    for seed in 1..=5 {
        let blind = run_succeeding(NO_TOUCH, seed, &[]);
        let tip = row(&blind, "peg tipped");
        let settled = row(&blind, "peg angle once grasped");
        let error = row(&blind, "final orientation error");
        assert!((7.0..=28.0).contains(&tip), "seed {seed}: tip {tip}");
        assert!(
            (3.3..=13.0).contains(&settled),
            "seed {seed}: settled {settled}"
        );
        // The grasp rolls the peg back some of the way, into the friction cones.
        assert!(settled < tip, "seed {seed}: {settled} ≥ {tip}");
        assert!(error >= 4.0, "seed {seed}: error {error}");
        let seeing = run_succeeding(TOUCH, seed, &[]);
        let error = row(&seeing, "final orientation error");
        assert!(error.abs() <= 1.5, "seed {seed}: error with touch {error}");
    }
}

#[test]
fn fig_5_12_a_centred_peg_is_not_tipped() {
    let report = run_succeeding(NO_TOUCH, 1, &[("OnTable(y: -0.009)", "OnTable(y: 0.0)")]);
    let tip = row(&report, "peg tipped");
    assert!(tip < 2.0, "a centred peg tipped {tip}°");
}

#[test]
fn fig_5_13_without_the_touch_model_the_error_is_back() {
    let report = run_succeeding(
        TOUCH,
        1,
        &[(
            "task: \"grasp_lift_rotate_touch.task.ron\"",
            "task: \"grasp_lift_rotate.task.ron\"",
        )],
    );
    let error = row(&report, "final orientation error");
    assert!(error.abs() > 4.0, "blind, the error is only {error}°");
}

#[test]
fn fig_5_16_a_slot_off_by_more_than_chamfer_and_clearance_stops_the_peg() {
    let file = "hand/peg_insertion.scenario.ron";
    let travel = |mouth: &str| {
        let report = run_succeeding(file, 1, &[("mouth: (-0.055, 0.0)", mouth)]);
        row(&report, "peg travel")
    };
    // 0.3 mm off: the 0.5 mm chamfer guides the peg in (eq 5.17 holds).
    assert!(travel("mouth: (-0.055, 0.0003)") <= -0.015);
    // 1 mm off: more than chamfer and clearance, the tip lands on the wall.
    assert!(travel("mouth: (-0.055, 0.001)") > -0.012);
}

#[test]
fn fig_5_18_touch_inserts_a_peg_handed_over_at_6_degrees_and_the_blind_hand_does_not() {
    for seed in 1..=5 {
        let seeing = run_succeeding("hand/handoff_insert_touch.scenario.ron", seed, &[]);
        let travel = row(&seeing, "peg travel");
        assert!(travel <= -0.015, "seed {seed}: with touch {travel}");
        let blind = run_succeeding("hand/handoff_insert_no_touch.scenario.ron", seed, &[]);
        let travel = row(&blind, "peg travel");
        assert!(travel >= -0.012, "seed {seed}: without touch {travel}");
    }
    // Handed over upright, the blind hand inserts too: the failure is the 6° angle.
    let upright = run_succeeding(
        "hand/handoff_insert_no_touch.scenario.ron",
        1,
        &[("pose: (0.0, 0.0, 6.0)", "pose: (0.0, 0.0, 0.0)")],
    );
    assert!(row(&upright, "peg travel") <= -0.015);
}

#[test]
fn fig_5_6_the_lever_from_the_cc_to_the_fingers_is_what_limits_the_stiffness() {
    use deft_tasks::cc_sweep::max_stable_stiffness_n_m;
    let bounds = (500.0, 100_000.0);
    // With the CC between the fingers there is no lever (the servo's own limit, about
    // 39,000 N/m at this damping, is the ceiling of Fig 5.6's curve); 30 mm below them
    // the lever brings the largest steady stiffness down to a sixth of it.
    let between = max_stable_stiffness_n_m(0.0, 10.0, bounds, 1);
    let far = max_stable_stiffness_n_m(0.03, 10.0, bounds, 1);
    assert!(between > 30_000.0, "{between} N/m between the fingers");
    assert!(far < 0.25 * between, "{far} N/m at 30 mm against {between}");
}
