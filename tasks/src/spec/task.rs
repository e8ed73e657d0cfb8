//! The task file format.

use deft_framework::form::check::non_empty;

use super::NodeSpec;

deft_framework::form! {
    /// A task: what to do, independent of the plant. Usually its root is a `Phases`.
    TaskSpec as "Task" {
        /// The task's name.
        #[check(non_empty)]
        name: String,
        /// The node tree to run.
        root: NodeSpec,
    }
}
