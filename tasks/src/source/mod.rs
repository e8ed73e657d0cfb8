//! Source files and rustc-style error messages for deft's RON task and
//! scenario files.
//!
//! * [`SourceFile`] loads a file (size limit, UTF-8 check);
//! * [`Diagnostic`] is an error naming `file:line:column`, showing the
//!   offending line with a caret, other places with their labels and an
//!   optional help line, rendered by `annotate-snippets` as rustc does;
//! * [`from_ron_error`] turns ron's parse errors into diagnostics,
//!   with "did you mean" suggestions from [`did_you_mean`];
//! * [`SpanTree`] finds where a value starts from its path, for errors found
//!   after deserialisation.
//!
//! ```
//! use deft_tasks::source::{Diagnostic, PathSeg, SourceFile, SpanTree};
//!
//! let file = SourceFile::from_text("x.task.ron", "Pid(\n    gain: -1.0,\n)");
//! let tree = SpanTree::parse(&file.text);
//! let loc = tree.locate_prefix(&[PathSeg::Field("gain")]);
//! let d = Diagnostic::at(&file, loc, "gain must not be negative")
//!     .with_help("use a gain of 0 or more");
//! assert_eq!(
//!     d.to_string(),
//!     "error: gain must not be negative
//!  --> x.task.ron:2:11
//!   |
//! 2 |     gain: -1.0,
//!   |           ^
//!   |
//!   = help: use a gain of 0 or more"
//! );
//! ```

pub mod diagnostic;
pub mod file;
mod lexer;
pub mod location;
mod read;
pub mod ron_error;
pub mod span_tree;
pub mod suggest;

pub use diagnostic::Diagnostic;
pub use file::{MAX_SOURCE_BYTES, SourceFile};
pub use location::Location;
pub use ron_error::{from_ron_error, from_source};
pub use span_tree::{PathSeg, SpanTree, path_to_string};
pub use suggest::{did_you_mean, nearest};
