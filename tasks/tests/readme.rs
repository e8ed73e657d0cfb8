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
    let start = readme.find("```ron\nTask(").expect("a Task block") + "```ron\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let file = SourceFile::from_text("README.md", &readme[start..end]);
    let task = parse::<TaskSpec>(file).unwrap_or_else(|d| panic!("{d}"));
    let plant = PlantChoice::default_plant("Integrator").unwrap().unwrap();
    let mut c = task.checker();
    let root = build_task(&task.spec, &mut c, Some(plant.spec()));
    assert!(c.errors.is_empty(), "{:?}", c.errors);
    assert_eq!(root.unwrap().phase_names(), ["approach", "grasp"]);
}

#[test]
fn readme_node_test_example_loads_and_passes() {
    let readme = include_str!("../../README.md");
    let start = readme.find("```ron\nNodeTest(").expect("a NodeTest block") + "```ron\n".len();
    let end = start + readme[start..].find("```").unwrap();
    let dir = std::env::temp_dir().join(format!("deft-readme-node-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("readme.test.ron");
    std::fs::write(&path, &readme[start..end]).unwrap();
    let mut test = deft_tasks::node_test::load_node_test(&path).unwrap_or_else(|d| panic!("{d}"));
    let records = deft_tasks::node_test::run(&mut test);
    let failures = deft_tasks::node_test::judge(&test.spec.expect, &records, &[]);
    assert_eq!(failures, [], "the README's node test passes");
    assert_eq!(test.spec.expect.len(), 3);
}
