//! Fig 4.4 and the orientation calibration of §4.3.2 end to end on the Zebra-Zero
//! (NUMBERS.md §4), for seeds 1–5: the machinist's plate at 0° and 10°, grasped by the
//! four controllers (no feedback, servo float, tactile feed-forward, tactile feedback),
//! compared by the final angle of the gripper to the handle; and the least-squares fit
//! of the true angle to the contact centroid. Each row is also run with its physics
//! removed: ideal drives (no backlash, no friction) collapse the spread that "friction
//! and backlash of the robot" make, and noiseless arrays shrink the calibration's
//! residual.

use deft_framework::Outcome;
use deft_tasks::evaluate::{Rows, RunReport, run_with};
use deft_tasks::spec::MetricSpec;

const SEEDS: std::ops::RangeInclusive<u64> = 1..=5;
const CONTROLLERS: [&str; 4] = ["none", "float", "feedforward", "feedback"];

/// The drives without backlash or friction, written into the plant.
const IDEAL_DRIVES: (&str, &str) = (
    "plant: ZebraZero(",
    "plant: ZebraZero(arm: Arm(backlash_deg: (0.0, 0.0), friction: (0.0, 0.0), \
     link_friction: (0.0, 0.0)), ",
);

/// Runs shipped scenario `file` at `seed` with `edits`, measuring the final
/// tool-to-object angle; the task must succeed.
fn run_case(file: &str, seed: u64, edits: &[(&str, &str)]) -> (RunReport, f64) {
    let mut s = deft_tests::scenario_with(file, edits);
    let also = [MetricSpec::FinalToolToObjectAngle];
    let report = run_with(&mut s, Some(seed), Rows::Streamed, &also, None, &|| false);
    assert_eq!(report.outcome, Outcome::Succeeded, "{file} seed {seed}");
    let angle = report.also[0];
    (report, angle)
}

/// Mean and sample standard deviation.
fn mean_sd(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// The final angles of one case over seeds 1–5, degrees.
fn angles(angle_deg: u32, controller: &str, edits: &[(&str, &str)]) -> Vec<f64> {
    let file = format!("zebra/plate_{angle_deg}_{controller}.scenario.ron");
    SEEDS
        .map(|seed| {
            let (report, angle) = run_case(&file, seed, edits);
            eprintln!(
                "{file} seed {seed}: {angle:.3}° ({:.2} s simulated, {:.2} s wall)",
                report.metrics.end_time_s, report.wall_time_s
            );
            angle
        })
        .collect()
}

/// A case (plate angle, degrees; controller) with its mean and sd over seeds, degrees.
type CaseStats = ((u32, &'static str), (f64, f64));

/// Mean and sd of every case over seeds 1–5, with `edits` applied to every scenario.
fn all_cases(edits: &[(&str, &str)]) -> Vec<CaseStats> {
    let mut out = Vec::new();
    for deg in [0, 10] {
        for c in CONTROLLERS {
            let a = angles(deg, c, edits);
            let (mean, sd) = mean_sd(&a);
            eprintln!("{deg}° {c}: mean {mean:.3}° sd {sd:.3}° over {a:.3?}");
            out.push(((deg, c), (mean, sd)));
        }
    }
    out
}

/// The mean and sd of case (`deg`, `c`).
fn stat(cases: &[CaseStats], deg: u32, c: &str) -> (f64, f64) {
    cases.iter().find(|(k, _)| *k == (deg, c)).unwrap().1
}

// The metric reads the gripper's turn with respect to the handle: the 10° presentation
// reads about +10° uncorrected.
#[test]
fn fig_4_4_the_four_controllers_at_0_and_10_degrees() {
    let cases = all_cases(&[]);
    let mean = |deg, c| stat(&cases, deg, c).0;
    // At 0° every controller ends near parallel (NUMBERS §4: "≈ 0°").
    for c in CONTROLLERS {
        assert!(mean(0, c).abs() < 2.5, "0° {c}: {}", mean(0, c));
    }
    // At 10°: no feedback is not corrected, and the off-centre handle adds to it.
    assert!(mean(10, "none") >= 10.0, "none: {}", mean(10, "none"));
    // Servo float does not correct it: within 2.5° of the 10° presented.
    assert!(
        (mean(10, "float") - 10.0).abs() <= 2.5,
        "float: {}",
        mean(10, "float")
    );
    // Both tactile controllers bring it within 2.5° (NUMBERS: "tactile < 2.5°"), and
    // feedback ends closest to 0.
    for c in ["feedforward", "feedback"] {
        assert!(mean(10, c).abs() < 2.5, "10° {c}: {}", mean(10, c));
    }
    assert!(mean(10, "feedback").abs() <= mean(10, "feedforward").abs());
    assert!(mean(10, "feedforward").abs() < mean(10, "float").abs());
    assert!(mean(10, "float").abs() <= mean(10, "none").abs() + 0.5);
}

/// Every link centred in its backlash on every seed (the plant's start before it was
/// seeded), written into the plant.
const CENTRED: (&str, &str) = (
    "plant: ZebraZero(",
    "plant: ZebraZero(arm: Arm(backlash_start: Centred), ",
);

/// The no-feedback task cut to its approach: the tool stops 35 mm back from the
/// handle's centre, before anything touches it.
const APPROACH_ONLY: (&str, &str) = (
    "task: \"plate_none.task.ron\",",
    "task: Task(name: \"plate-approach\", root: MoveTo(target: (0.455, -0.003, 0.0475), \
     gain: 2.0, speed: 0.02, tolerance: 0.0005)),",
);

/// The task cut to nothing: done at the first tick, the tool where the run starts it.
const START_ONLY: (&str, &str) = (
    "task: \"plate_none.task.ron\",",
    "task: Task(name: \"plate-start\", root: MoveTo(target: (0.44, 0.0, 0.0475), \
     gain: 2.0, speed: 0.02, tolerance: 0.01)),",
);

/// Where each gear starts in its backlash is the run's seed's: at time 0 the true tool
/// is turned about the fingertip axis off the encoders' pose by the base's and the
/// wrist yaw joint's draws (uniform over ±0.15° and ±0.3°), differently on each seed,
/// where a centred arm starts alike on every seed. With the plate at 0° the approach
/// touches nothing and turns the yaw joints too little to take their dead zones up, so
/// the spread is still there when the tool stops in front of the handle; then the
/// grasp's loads push the links against the same flanks whatever the start, and the
/// final spread of the uncorrected grasp is a fraction of it. This is why seeding the
/// start does not widen Fig 4.4's spread (docs/thesis-bands.md, Discrepancies 22). (At
/// 10° the handle's free end overlaps finger 1 by about 2 mm at time 0, a 4.5 N push
/// that takes the dead zones up at once.)
#[test]
fn fig_4_4_the_seeded_backlash_start_survives_the_approach_and_the_grasp_takes_it_up() {
    let sd_of = |edits: &[(&str, &str)]| mean_sd(&angles(0, "none", edits)).1;
    let seeded_start = sd_of(&[START_ONLY]);
    let centred_start = sd_of(&[START_ONLY, CENTRED]);
    let seeded_approach = sd_of(&[APPROACH_ONLY]);
    let centred_approach = sd_of(&[APPROACH_ONLY, CENTRED]);
    let seeded_grasp = sd_of(&[]);
    eprintln!(
        "sd at the start {seeded_start:.4}° seeded, {centred_start:.4}° centred; after the \
         approach {seeded_approach:.4}° seeded, {centred_approach:.4}° centred; grasped \
         {seeded_grasp:.4}° seeded"
    );
    // sd of the sum of the two uniform draws: √(0.3² + 0.6²)/√12 = 0.19°.
    assert!(
        (0.05..0.4).contains(&seeded_start),
        "seeded start: {seeded_start}"
    );
    assert!(centred_start < 1e-6, "centred start: {centred_start}");
    // In front of the handle the centred arm's spread is much smaller than the seeded.
    assert!(
        seeded_approach > 0.05 && centred_approach < 0.1 * seeded_approach,
        "after the approach: {seeded_approach} seeded, {centred_approach} centred"
    );
    assert!(
        seeded_grasp < 0.5 * seeded_approach,
        "grasped {seeded_grasp} against {seeded_approach} before touching"
    );
}

/// The arm's backlash and friction in the result: with ideal drives the uncorrected
/// grasps at 10° end nearer the 10° presented (the off-centre handle's push turns the
/// tool through the wrist's backlash), and the 0° grasps nearer 0. (The spread over
/// seeds is barely the arm's: its friction is the same on every seed, and the grasp's
/// loads take up the dead zones whatever the seeded start left, so the spread comes
/// mostly from the arrays' noise through the controllers; see the test above.)
#[test]
fn fig_4_4_ideal_drives_take_the_backlash_out_of_the_uncorrected_grasps() {
    let real = all_cases(&[]);
    let ideal = all_cases(&[IDEAL_DRIVES]);
    for c in ["none", "float"] {
        let (r, i) = (stat(&real, 10, c).0, stat(&ideal, 10, c).0);
        // The excess beyond the presented 10°.
        let (excess_real, excess_ideal) = (r.abs() - 10.0, i.abs() - 10.0);
        assert!(
            excess_real > excess_ideal + 0.15,
            "10° {c}: excess {excess_real:.3}° with backlash, {excess_ideal:.3}° ideal"
        );
    }
    for c in ["none", "float"] {
        let (r, i) = (stat(&real, 0, c).0, stat(&ideal, 0, c).0);
        assert!(i.abs() < r.abs(), "0° {c}: {r:.3}° real, {i:.3}° ideal");
    }
}

const CALIBRATION: &str = "zebra/plate_calibration.scenario.ron";

/// The calibration's residual standard deviation, degrees.
fn calibration(seed: u64, edits: &[(&str, &str)]) -> f64 {
    let mut s = deft_tests::scenario_with(CALIBRATION, edits);
    let report = run_with(&mut s, Some(seed), Rows::Streamed, &[], None, &|| false);
    assert_eq!(
        report.outcome,
        Outcome::Succeeded,
        "calibration seed {seed}"
    );
    let sd = report.thesis_rows[0].measured;
    eprintln!(
        "calibration seed {seed} {edits:?}: {sd:.3}° ({:.2} s wall)",
        report.wall_time_s
    );
    sd
}

#[test]
fn orientation_calibration_fits_within_a_degree_for_seeds_1_to_5() {
    for seed in SEEDS {
        let sd = calibration(seed, &[]);
        // NUMBERS §4: "< 1°"; the floor is the 2 mm pitch's quantisation of the
        // thresholded centroid (see the test below).
        assert!((0.1..1.0).contains(&sd), "seed {seed}: {sd}");
    }
}

/// Noise on the arrays widens the fit's scatter; without it the scatter does not
/// vanish: the thresholded centroid of a line contact moves in steps on the 2 mm pitch,
/// and at the real noise level the noise dithers those steps (so the noiseless array
/// is no better than the real one). Both ends are the sensor's physics.
#[test]
fn orientation_calibration_grows_with_tactile_noise_and_keeps_its_quantisation_floor() {
    let noisy = (
        "plant: ZebraZero(",
        "plant: ZebraZero(tips: Tips(noise: 0.02), ",
    );
    let quiet = (
        "plant: ZebraZero(",
        "plant: ZebraZero(tips: Tips(noise: 0.0), ",
    );
    for seed in [1, 2] {
        let real = calibration(seed, &[]);
        let four_times = calibration(seed, &[noisy]);
        assert!(
            four_times > 1.0 && four_times > real + 0.3,
            "seed {seed}: {four_times} vs {real}"
        );
        let none = calibration(seed, &[quiet]);
        assert!(none >= 0.3, "seed {seed}: noiseless {none}");
    }
}
