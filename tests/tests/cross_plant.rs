//! Swappable plants: one tactile grasp task file (MakeContact → Reorient →
//! MakeTwoFingerContact → IncreaseGraspForce, tasks/library/cross_plant/), unchanged,
//! runs on the Zebra-Zero, on the integrator plant with tactile fingertips and on the
//! planar hand with tactile fingertips; on the Zebra-Zero a handle presented turned is
//! grasped square, and not without Reorient's turn; a task that needs what the hand
//! lacks is refused at its line and column before it runs.

use deft_framework::{Axis, Outcome, Trace};
use deft_tasks::build::build_task;
use deft_tasks::evaluate::run;
use deft_tasks::load::load;
use deft_tasks::registry::PlantChoice;
use deft_tasks::scenario::{LoadedScenario, load_scenario};
use deft_tasks::spec::TaskSpec;

/// The three scenarios of the shared task, with the plant each names and the tolerance
/// its `FinalGraspForce` expectation holds the true grasp force to (about the task's
/// 1.2 N).
const SCENARIOS: [(&str, &str, f64); 3] = [
    (
        "cross_plant/grasp_zebra_zero.scenario.ron",
        "ZebraZero",
        0.3,
    ),
    (
        "cross_plant/grasp_integrator.scenario.ron",
        "Integrator",
        0.15,
    ),
    (
        "cross_plant/grasp_planar_hand.scenario.ron",
        "PlanarHand",
        0.15,
    ),
];

/// The turn Reorient commanded over the run, rad: the integral of the command about
/// `axis`.
fn commanded_turn_rad(trace: &Trace, axis: Axis) -> f64 {
    let rows = trace.rows();
    rows.windows(2)
        .map(|w| w[0].command[axis.index()] * (w[1].time_ns - w[0].time_ns) as f64 * 1e-9)
        .sum()
}

/// The true angle of the contact on each fingertip at the last tick, degrees: for a
/// flat face, the angle between the face and the jaw's fingertips (0: square).
fn final_contact_angles_deg(trace: &Trace) -> [f64; 2] {
    let last = trace.rows().last().unwrap();
    last.truth.contact_point.map(|c| {
        c.expect("both fingers touch at the end")
            .angle_rad
            .to_degrees()
    })
}

#[test]
fn one_tactile_grasp_task_runs_unchanged_on_three_plants() {
    let task = std::fs::read_to_string(deft_tests::library("cross_plant/grasp.task.ron")).unwrap();
    for primitive in [
        "MakeContact(",
        "Reorient(",
        "MakeTwoFingerContact(",
        "IncreaseGraspForce(",
    ] {
        assert!(task.contains(primitive), "the task runs {primitive}");
    }
    for (file, plant, tolerance) in SCENARIOS {
        let text = std::fs::read_to_string(deft_tests::library(file)).unwrap();
        assert!(
            text.contains("task: \"grasp.task.ron\""),
            "{file} runs the shared file"
        );
        assert!(text.contains(&format!("tolerance: {tolerance})")), "{file}");
        let mut s = deft_tests::scenario(file);
        assert_eq!(s.plant.spec().name, plant);
        for seed in 1..=5 {
            let report = run(&mut s, Some(seed));
            assert_eq!(report.outcome, Outcome::Succeeded, "{file} seed {seed}");
            let force = report.metrics.final_grasp_force_n;
            assert!(
                (force - 1.2).abs() < tolerance,
                "{file} seed {seed}: {force} N"
            );
            // Reorient ran, and turned the tool about the fingertips' axis: x on the
            // arm and the integrator, z on the planar hand.
            let about = if plant == "PlanarHand" {
                Axis::Wz
            } else {
                Axis::Wx
            };
            let turn_deg = commanded_turn_rad(&report.trace, about).to_degrees();
            let limit_deg = match plant {
                // The handle is turned 5°: the first contact shows most of it.
                "ZebraZero" => {
                    assert!(
                        turn_deg.abs() > 2.5,
                        "{file} seed {seed}: turned {turn_deg}°"
                    );
                    7.0
                }
                // A square box on tared arrays: a near no-op.
                "Integrator" => 0.5,
                // A square block: the hand's arrays are not tared, and their drift
                // (about 0.07 N at rest) biases the first light contact's centroid by up
                // to ~0.6 mm at the 13.3 mm sensor radius.
                _ => 2.5,
            };
            assert!(
                turn_deg.abs() < limit_deg,
                "{file} seed {seed}: turned {turn_deg}°"
            );
        }
    }
}

#[test]
fn the_arm_grasps_a_turned_handle_square_and_not_without_reorient() {
    let file = "cross_plant/grasp_zebra_zero.scenario.ron";
    for seed in 1..=5 {
        // With Reorient: the fingertips end square to the handle's faces.
        let mut s = deft_tests::scenario(file);
        let report = run(&mut s, Some(seed));
        assert_eq!(report.outcome, Outcome::Succeeded, "seed {seed}");
        let with = final_contact_angles_deg(&report.trace);
        // Without its feed-forward turn (the same task, Reorient left out): they end
        // touching at the handle's 5°.
        let mut s = without_reorient(file);
        let report = run(&mut s, Some(seed));
        assert_eq!(report.outcome, Outcome::Succeeded, "seed {seed}");
        let without = final_contact_angles_deg(&report.trace);
        // The thesis's feed-forward bars end 0-2° off a 10° plate (Fig 4.4;
        // NUMBERS.md holds tactile to < 2.5°).
        for finger in 0..2 {
            assert!(with[finger].abs() < 2.5, "seed {seed}: with {with:?}");
            assert!(
                (without[finger].abs() - 5.0).abs() < 1.0,
                "seed {seed}: without {without:?}"
            );
        }
    }
}

/// Shipped scenario `file` running the shared task with its Reorient line removed (and
/// nothing else changed), written to the temporary directory.
fn without_reorient(file: &str) -> LoadedScenario {
    let task_path = deft_tests::library("cross_plant/grasp.task.ron");
    let task = std::fs::read_to_string(&task_path).unwrap();
    let kept: Vec<&str> = task
        .lines()
        .filter(|l| !l.trim_start().starts_with("Reorient("))
        .collect();
    assert_eq!(kept.len() + 1, task.lines().count(), "one Reorient line");
    let dir = std::env::temp_dir();
    let tag = std::process::id();
    let edited_task = dir.join(format!("deft_no_reorient_{tag}.task.ron"));
    std::fs::write(&edited_task, kept.join("\n")).unwrap();
    let scenario = std::fs::read_to_string(deft_tests::library(file)).unwrap();
    let from = "task: \"grasp.task.ron\"";
    assert!(scenario.contains(from));
    let to = format!("task: {:?}", edited_task.to_string_lossy());
    let edited = dir.join(format!("deft_no_reorient_{tag}.scenario.ron"));
    std::fs::write(&edited, scenario.replace(from, &to)).unwrap();
    load_scenario(&edited).unwrap_or_else(|d| panic!("{file} without Reorient loads:\n{d}"))
}

#[test]
fn reorient_is_refused_where_there_is_no_tactile_array() {
    // The integrator's flat pads carry no array: the shared task is refused there at
    // Reorient, before it runs.
    let task = load::<TaskSpec>(&deft_tests::library("cross_plant/grasp.task.ron")).unwrap();
    let plant = PlantChoice::default_plant("Integrator").unwrap().unwrap();
    let mut c = task.checker();
    build_task(&task.spec, &mut c, Some(plant.spec()));
    let messages: Vec<String> = c.errors.iter().map(|e| e.to_string()).collect();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("`Reorient` needs") && m.contains("TactileArray")),
        "{messages:?}"
    );
}

#[test]
fn a_task_that_needs_vz_is_refused_by_the_planar_hand_at_its_nodes() {
    let task = load::<TaskSpec>(&deft_tests::library("reach_and_grasp.task.ron")).unwrap();
    let plant = PlanarHandPlant::default();
    let mut c = task.checker();
    build_task(&task.spec, &mut c, Some(plant.0.spec()));
    let messages: Vec<String> = c.errors.iter().map(|e| e.to_string()).collect();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("`MoveTo` needs the axes vz")),
        "{messages:?}"
    );
}

/// The planar hand with every field at its default, by name, as `deft check --plant`.
struct PlanarHandPlant(Box<dyn deft_framework::Plant>);

impl Default for PlanarHandPlant {
    fn default() -> Self {
        PlanarHandPlant(PlantChoice::default_plant("PlanarHand").unwrap().unwrap())
    }
}
