//! deft-tasks: the RON task and scenario formats, their loading and validation, the
//! one registration list of what a file may name, scenario runs with metrics,
//! expectations and thesis rows, and the `deft` command-line program.

#![warn(missing_docs)]

#[macro_use]
mod vocabulary;

pub mod analysis;
pub mod build;
pub mod cc_sweep;
pub mod check;
pub mod cli;
pub mod comparison;
pub mod diagram;
pub mod docs;
pub mod evaluate;
pub mod fault_sweep;
pub mod format;
pub mod fuzz;
pub mod interrupt;
pub mod load;
pub mod mcap_trace;
pub mod measure;
pub mod node_test;
pub mod parallel;
pub mod registry;
pub mod report;
pub mod scenario;
pub mod source;
pub mod spec;
pub mod study;
pub mod sweep;
pub mod trace_file;
