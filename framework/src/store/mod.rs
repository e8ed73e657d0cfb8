//! Values one node measures and a later node uses: a task's stored values.
//!
//! A node that measures something stores it under a name (`Measure(what: ToolYaw,
//! into: "box_yaw")`, or `into:` on a detector); a number field of a node can take
//! `Stored("box_yaw")` instead of a literal, read when the node starts. Every value is
//! typed ([`ValueType`]: a scalar with its unit kind, an angle, a point, a pose). The
//! names are resolved to fixed cells of a [`Store`] while the task is built, and
//! [`FlowRecorder`] checks before the task runs that every read names something
//! stored, with the type it was stored as, and that no path reaches a read before a
//! write.

mod cells;
mod flow;
mod number;
mod point;
mod scope;
mod value;

pub use cells::{MAX_STORED, SlotId, SlotSet, Store, StoreReader, StoreWriter};
pub use flow::{Edge, FlowRecorder, FlowReport, PhaseEdges, PhaseFlow, Sequencing};
pub use number::{Number, NumberForm, literal_check};
pub use point::{Point, PointForm};
pub use scope::StoreScope;
pub use value::{Quantity, StoredValue, ValueType};

/// Most values one tick can note for the trace (more are stored, just not all traced).
pub const MAX_WRITES_PER_TICK: usize = 4;

/// The values written in one tick, for the trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickWrites {
    len: u8,
    items: [(SlotId, StoredValue); MAX_WRITES_PER_TICK],
}

impl Default for TickWrites {
    fn default() -> Self {
        TickWrites {
            len: 0,
            items: [(SlotId(0), StoredValue::Scalar(0.0)); MAX_WRITES_PER_TICK],
        }
    }
}

impl TickWrites {
    /// Notes a write (beyond [`MAX_WRITES_PER_TICK`] the rest are not traced).
    pub fn push(&mut self, slot: SlotId, value: StoredValue) {
        if let Some(item) = self.items.get_mut(usize::from(self.len)) {
            *item = (slot, value);
            self.len += 1;
        }
    }

    /// The writes noted, in order.
    pub fn iter(&self) -> impl Iterator<Item = &(SlotId, StoredValue)> {
        self.items[..usize::from(self.len)].iter()
    }

    /// Whether nothing was written.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}
