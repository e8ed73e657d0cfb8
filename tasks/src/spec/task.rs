//! The task file format.

use super::node::NodeSpec;
use crate::check::non_empty;
use crate::ron_struct;

ron_struct! {
    /// A task: what to do, independent of the plant. Usually its root is a `Phases`.
    TaskSpec as "Task" {
        /// The task's name.
        #[check(non_empty)]
        name: String,
        /// The node tree to run.
        root: NodeSpec,
    }
}
