//! The detectors that need no sensor physics, each with its file form: `Done` and
//! `Failed` ([`NodeDone`], [`NodeFailed`]), `After` and `ForceAbove`. Primitives add the
//! sensing detectors (contact, slip, …) through the same [`Detector`] trait, each naming
//! its own [`EventKind`].

mod after;
mod force_above;
mod node_status;
mod stale;

pub use crate::detector::Detector;
pub use crate::event_kind::{EventKind, EventSet};
pub use after::{After, AfterForm};
pub use force_above::{ForceAbove, ForceAboveForm, ForceSource, ForceSourceForm};
pub use node_status::{DoneForm, FailedForm, NodeDone, NodeFailed};
pub use stale::{Stale, StaleForm};
