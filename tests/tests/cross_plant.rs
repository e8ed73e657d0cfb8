//! Swappable plants: one grasp task file, unchanged, runs on the integrator plant and on
//! the planar hand (tasks/library/cross_plant/); a task that needs what the hand lacks is
//! refused at its line and column before it runs.

use deft_framework::Outcome;
use deft_tasks::build::build_task;
use deft_tasks::evaluate::run;
use deft_tasks::load::load;
use deft_tasks::registry::PlantChoice;
use deft_tasks::spec::TaskSpec;

#[test]
fn one_grasp_task_runs_unchanged_on_two_plants() {
    let mut plants = Vec::new();
    for file in [
        "cross_plant/grasp_integrator.scenario.ron",
        "cross_plant/grasp_planar_hand.scenario.ron",
    ] {
        let text = std::fs::read_to_string(deft_tests::library(file)).unwrap();
        assert!(
            text.contains("task: \"grasp.task.ron\""),
            "{file} runs the shared file"
        );
        let mut s = deft_tests::scenario(file);
        for seed in 1..=5 {
            let report = run(&mut s, Some(seed));
            assert_eq!(report.outcome, Outcome::Succeeded, "{file} seed {seed}");
            let force = report.metrics.final_grasp_force_n;
            assert!((force - 1.2).abs() < 0.15, "{file} seed {seed}: {force} N");
        }
        plants.push(s.plant.spec().name);
    }
    assert_eq!(plants, ["Integrator", "PlanarHand"]);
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
