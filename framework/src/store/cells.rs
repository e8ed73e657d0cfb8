//! [`Store`]: the fixed-size cells a task's stored values live in while it runs, and the
//! handles a writer and a reader hold ([`StoreWriter`], [`StoreReader`]).
//!
//! Why shared atomic cells, not a field of the tick context: the store is made while the
//! task is built, before any run, and every node that writes or reads gets its handle
//! then, so the runner, the harness and every plant stay as they are and a tick looks a
//! value up by index without hashing or allocating. One run ticks one tree on one
//! thread; the atomics (relaxed) only make the shared cells `Send + Sync`.

use std::sync::Arc;
use std::sync::atomic::{AtomicU8, AtomicU64, Ordering};

use super::value::{PACKED_LEN, StoredValue};
use crate::node::TickContext;

/// Most names one task may store values under (the written-set of a tick is one `u64`).
pub const MAX_STORED: usize = 64;

/// The index of a name in its task's store.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SlotId(pub u8);

/// A set of slots, as bits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SlotSet(pub u64);

impl SlotSet {
    /// No slot.
    pub const EMPTY: SlotSet = SlotSet(0);
    /// Every slot.
    pub const ALL: SlotSet = SlotSet(u64::MAX);

    /// This set with `slot` in it.
    pub const fn with(self, slot: SlotId) -> SlotSet {
        SlotSet(self.0 | 1 << slot.0)
    }

    /// Whether `slot` is in the set.
    pub const fn contains(self, slot: SlotId) -> bool {
        self.0 & (1 << slot.0) != 0
    }

    /// Slots in either set.
    pub const fn union(self, other: SlotSet) -> SlotSet {
        SlotSet(self.0 | other.0)
    }

    /// Slots in both sets.
    pub const fn intersection(self, other: SlotSet) -> SlotSet {
        SlotSet(self.0 & other.0)
    }
}

/// One cell: a type tag (0: nothing written yet) and the packed numbers.
#[derive(Default)]
struct Cell {
    tag: AtomicU8,
    x: [AtomicU64; PACKED_LEN],
}

/// The values of one task, one cell per name, made when the task is built.
pub struct Store {
    cells: [Cell; MAX_STORED],
}

impl Store {
    /// An empty store, shared by the handles of one task.
    pub fn new() -> Arc<Store> {
        Arc::new(Store {
            cells: std::array::from_fn(|_| Cell::default()),
        })
    }

    /// The value in `slot`, if one was written since the last [`clear`](Self::clear).
    pub fn get(&self, slot: SlotId) -> Option<StoredValue> {
        let cell = &self.cells[usize::from(slot.0)];
        let x = std::array::from_fn(|i| f64::from_bits(cell.x[i].load(Ordering::Relaxed)));
        StoredValue::unpack(cell.tag.load(Ordering::Relaxed), &x)
    }

    /// Puts `value` in `slot`.
    pub fn set(&self, slot: SlotId, value: StoredValue) {
        let cell = &self.cells[usize::from(slot.0)];
        let (tag, x) = value.pack();
        for (c, x) in cell.x.iter().zip(x) {
            c.store(x.to_bits(), Ordering::Relaxed);
        }
        cell.tag.store(tag, Ordering::Relaxed);
    }

    /// Forgets every value (a new run starts with none).
    pub fn clear(&self) {
        for cell in &self.cells {
            cell.tag.store(0, Ordering::Relaxed);
        }
    }
}

/// What a writing node holds: where its value goes.
#[derive(Clone)]
pub struct StoreWriter {
    store: Arc<Store>,
    slot: SlotId,
}

impl StoreWriter {
    /// A handle writing `slot` of `store`.
    pub fn new(store: Arc<Store>, slot: SlotId) -> Self {
        StoreWriter { store, slot }
    }

    /// Stores `value` and notes the write for the trace.
    pub fn write(&self, ctx: &TickContext, value: StoredValue) {
        self.store.set(self.slot, value);
        ctx.log.note_write(self.slot, value);
    }
}

impl std::fmt::Debug for StoreWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "StoreWriter({})", self.slot.0)
    }
}

/// What a reading node holds: where its value comes from.
#[derive(Clone)]
pub struct StoreReader {
    store: Arc<Store>,
    slot: SlotId,
}

impl StoreReader {
    /// A handle reading `slot` of `store`.
    pub fn new(store: Arc<Store>, slot: SlotId) -> Self {
        StoreReader { store, slot }
    }

    /// The value now, if one was written in this run.
    pub fn read(&self) -> Option<StoredValue> {
        self.store.get(self.slot)
    }
}

impl std::fmt::Debug for StoreReader {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "StoreReader({})", self.slot.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cleared_store_holds_nothing() {
        let store = Store::new();
        store.set(SlotId(3), StoredValue::Angle(0.2));
        assert_eq!(store.get(SlotId(3)), Some(StoredValue::Angle(0.2)));
        assert_eq!(store.get(SlotId(4)), None);
        store.clear();
        assert_eq!(store.get(SlotId(3)), None);
    }

    #[test]
    fn slot_sets() {
        let s = SlotSet::EMPTY.with(SlotId(0)).with(SlotId(63));
        assert!(s.contains(SlotId(63)) && !s.contains(SlotId(1)));
        assert_eq!(s.intersection(SlotSet::EMPTY.with(SlotId(0))), SlotSet(1));
    }
}
