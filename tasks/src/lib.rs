//! deft-tasks: the RON task and scenario formats, their loading and validation, the
//! registry that turns specs into framework nodes and plants, scenario runs with
//! metrics, expectations and thesis rows, and the `deft` command-line program.

pub mod build;
pub mod check;
pub mod cli;
pub mod docs;
pub mod evaluate;
pub mod load;
pub mod measure;
pub mod plants;
pub mod registry;
pub mod scenario;
pub mod source;
pub mod spec;
