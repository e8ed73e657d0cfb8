//! `Done` and `Failed`: the events of the phase's own node reporting its status.

use crate::detector::Detector;
use crate::event_kind::EventKind;
use crate::form::{Builder, Documented, EventForm, FormValue, ItemDoc, Vocabulary};
use crate::node::{Status, TickContext};

/// Fires when the phase's node reports `Done`.
#[derive(Clone, Copy, Debug, Default)]
pub struct NodeDone;

impl Detector for NodeDone {
    fn kind(&self) -> EventKind {
        EventKind::DONE
    }
    fn detect(&mut self, _: &TickContext, node_status: Status) -> bool {
        node_status == Status::Done
    }
}

/// Fires when the phase's node reports `Failed`.
#[derive(Clone, Copy, Debug, Default)]
pub struct NodeFailed;

impl Detector for NodeFailed {
    fn kind(&self) -> EventKind {
        EventKind::FAILED
    }
    fn detect(&mut self, _: &TickContext, node_status: Status) -> bool {
        node_status == Status::Failed
    }
}

/// The file form of [`NodeDone`]: `Done`, written bare.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "Done")]
pub struct DoneForm;

impl Documented for DoneForm {
    const DOC: ItemDoc = ItemDoc::positional("Done", "Done", "The phase's node reported done.");
}

impl FormValue for DoneForm {}

impl<V: Vocabulary> EventForm<V> for DoneForm {
    const KIND: EventKind = EventKind::DONE;
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        // Fires only once the phase's node is done: what that node stores is stored.
        b.flow().implies_done();
        Some(Box::new(NodeDone))
    }
}

/// The file form of [`NodeFailed`]: `Failed`, written bare.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "Failed")]
pub struct FailedForm;

impl Documented for FailedForm {
    const DOC: ItemDoc =
        ItemDoc::positional("Failed", "Failed", "The phase's node reported failed.");
}

impl FormValue for FailedForm {}

impl<V: Vocabulary> EventForm<V> for FailedForm {
    const KIND: EventKind = EventKind::FAILED;
    fn build(&self, _: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        Some(Box::new(NodeFailed))
    }
}
