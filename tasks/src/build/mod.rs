//! Turning a task's nodes into framework nodes: every form builds itself
//! ([`deft_framework::form::NodeForm`]); [`TaskBuilder`] gives each the place of its
//! value in the file (so errors land at their line and column), builds its children,
//! bounds the nesting, and checks what each node needs against the plant.

mod builder;
mod plant_check;

pub use builder::{MAX_NODE_DEPTH, TaskBuilder};

use deft_framework::{Node, PlantSpec};

use crate::check::Checker;
use crate::registry::TaskVocabulary;
use crate::spec::TaskSpec;

/// Builds a task's root node. `plant`, when given, is checked against what every node
/// and detector needs; stored values are checked (names, types, reads before writes),
/// and a task that stores any gets a root that empties its store as each run starts. Errors go to `c`, at the path `c` is at (the task's position in
/// its file); returns `None` if there were any.
pub fn build_task(
    task: &TaskSpec,
    c: &mut Checker,
    plant: Option<&PlantSpec>,
) -> Option<Box<dyn Node>> {
    build_task_counting(task, c, plant).0
}

/// [`build_task`], also saying how many nodes the tree has.
pub fn build_task_counting(
    task: &TaskSpec,
    c: &mut Checker,
    plant: Option<&PlantSpec>,
) -> (Option<Box<dyn Node>>, usize) {
    let before = c.errors.len();
    let (root, nodes) = c.field("root", |c| {
        let mut b = TaskBuilder::new(c, plant);
        let root = deft_framework::form::Builder::<TaskVocabulary>::node(&mut b, &[], &task.root);
        let nodes = b.nodes_built();
        (b.finish(root), nodes)
    });
    (if c.errors.len() > before { None } else { root }, nodes)
}
