//! The README's task example is a valid task for the integrator plant, so the guide
//! cannot drift from the format.

use deft_tasks::build::build_task;
use deft_tasks::load::parse;
use deft_tasks::registry::PlantChoice;
use deft_tasks::source::SourceFile;
use deft_tasks::spec::TaskSpec;

#[test]
fn readme_task_example_loads_and_checks_against_the_integrator() {
    let readme = include_str!("../../README.md");
    let start = readme.find("```ron\n").expect("a ```ron block") + "```ron\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let file = SourceFile::from_text("README.md", &readme[start..end]);
    let task = parse::<TaskSpec>(file).unwrap_or_else(|d| panic!("{d}"));
    let plant = PlantChoice::default_plant("Integrator").unwrap().unwrap();
    let mut c = task.checker();
    let root = build_task(&task.spec, &mut c, Some(plant.spec()));
    assert!(c.errors.is_empty(), "{:?}", c.errors);
    assert_eq!(root.unwrap().phase_names(), ["approach", "grasp"]);
}
