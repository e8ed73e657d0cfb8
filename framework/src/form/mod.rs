//! File forms: how a node, detector or plant is written in a task or scenario file,
//! declared once, in the file where the code that runs it lives.
//!
//! A form is a plain struct declared with [`form!`](crate::form!): its fields as the
//! file writes them, with defaults, units and range checks, and the doc comments that
//! `deft list` prints. It implements [`NodeForm`], [`EventForm`] or [`PlantForm`] to say
//! what it builds. The `tasks` crate registers each form with one line of its
//! vocabulary list, which makes the enums a file is read into.
//!
//! Why a declarative macro over serde rather than a derive or runtime metadata: a
//! derive needs a proc-macro crate and still needs a second place for the docs that
//! `deft list` prints; runtime metadata (a JSON-schema-like table) drifts from the
//! struct. `macro_rules!` keeps the field, its default, its check and its doc on
//! adjacent lines, generates the strict deserialiser (unknown and duplicate fields are
//! errors, so ron reports them at their position with the expected names), and the
//! doc table as a `const`. Checks run inside deserialisation, so every range error is
//! at the value's line and column without a second pass over the text.

pub mod check;
mod declare;
mod doc;
mod error;
mod value;

mod build;

pub use build::{Builder, EventForm, NodeForm, PlantForm, Vocabulary};
pub use declare::FieldKey;
pub use doc::{Documented, FieldDoc, ItemDoc};
pub use error::{FormError, Seg};
pub use value::{Checked, FormValue, NonNegative, Positive};
