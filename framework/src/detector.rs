//! [`Detector`]: what turns percepts into events. Its own module, below both the
//! framework's detectors (`events`) and the forms that build them (`form`), so that
//! neither has to import the other.

use crate::event_kind::EventKind;
use crate::needs::Needs;
use crate::node::{Status, TickContext};

/// Watches percepts (and the phase's node status) and says when its event happens.
///
/// A detector belongs to one transition of one phase (or to the task's guards). It is
/// `reset` when its phase is entered (guards: when the task starts) and asked to
/// `detect` on every tick while its phase is active, before the phase's node is ticked.
pub trait Detector: Send {
    /// The kind of event this detector raises.
    fn kind(&self) -> EventKind;

    /// Sensors this detector reads.
    fn needs(&self) -> Needs {
        Needs::NONE
    }

    /// Called on entering the phase the detector watches. Latch reference values here.
    fn reset(&mut self, ctx: &TickContext) {
        let _ = ctx;
    }

    /// Whether the event is happening now. `node_status` is what the phase's node
    /// reported on the previous tick (`Running` on the first tick of a phase).
    fn detect(&mut self, ctx: &TickContext, node_status: Status) -> bool;
}
