//! Event kinds as an open vocabulary: a detector anywhere (the framework's own, or one in
//! `primitives`) names its kind with [`EventKind::new`], and traces, metrics and
//! expectations name it by that string. No central list is edited to add one.

use serde::{Serialize, Serializer};

/// The kind of event a detector raises, by the name task files, traces and metrics use
/// (`Done`, `Contact`, `Slip`). Two kinds are the same when their names are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EventKind(&'static str);

impl EventKind {
    /// The phase's node reported `Done`.
    pub const DONE: EventKind = EventKind("Done");
    /// The phase's node reported `Failed`.
    pub const FAILED: EventKind = EventKind("Failed");
    /// A set time has passed since the phase was entered.
    pub const AFTER: EventKind = EventKind("After");
    /// A sensed force exceeded a limit.
    pub const FORCE_ABOVE: EventKind = EventKind("ForceAbove");

    /// A kind named as task files name it.
    pub const fn new(name: &'static str) -> EventKind {
        EventKind(name)
    }

    /// The name used in files and traces.
    pub const fn name(self) -> &'static str {
        self.0
    }
}

impl Serialize for EventKind {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.0)
    }
}

/// The distinct kinds of event that fired in one tick, in the order they first fired.
/// Fixed storage (the tick allocates nothing): a tick in which more than
/// [`EventSet::CAPACITY`] distinct kinds fire keeps the first ones, which only a task
/// watching that many different events at once could notice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct EventSet {
    kinds: [Option<EventKind>; EventSet::CAPACITY],
    len: u8,
}

impl EventSet {
    /// Most distinct kinds one tick records.
    pub const CAPACITY: usize = 16;

    /// No events.
    pub const EMPTY: EventSet = EventSet {
        kinds: [None; EventSet::CAPACITY],
        len: 0,
    };

    /// The set holding one kind.
    pub fn of(kind: EventKind) -> EventSet {
        let mut s = EventSet::EMPTY;
        s.insert(kind);
        s
    }

    /// Adds `kind` (no effect if present, or if the set is full).
    pub fn insert(&mut self, kind: EventKind) {
        if !self.contains(kind) && usize::from(self.len) < Self::CAPACITY {
            self.kinds[usize::from(self.len)] = Some(kind);
            self.len += 1;
        }
    }

    /// Both sets, `self`'s kinds first.
    pub fn union(mut self, other: EventSet) -> EventSet {
        other.iter().for_each(|k| self.insert(k));
        self
    }

    /// Whether `kind` is in the set.
    pub fn contains(&self, kind: EventKind) -> bool {
        self.iter().any(|k| k == kind)
    }

    /// Whether the set is empty.
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The kinds, in the order they fired.
    pub fn iter(&self) -> impl Iterator<Item = EventKind> + '_ {
        self.kinds[..usize::from(self.len)]
            .iter()
            .flatten()
            .copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_distinct_kinds_in_firing_order() {
        let contact = EventKind::new("Contact");
        let mut s = EventSet::of(contact);
        s.insert(EventKind::DONE);
        s.insert(contact);
        assert_eq!(s.iter().collect::<Vec<_>>(), [contact, EventKind::DONE]);
        assert!(s.contains(EventKind::new("Contact")));
        assert!(!s.contains(EventKind::AFTER));
        assert_eq!(s.union(EventSet::of(EventKind::AFTER)).iter().count(), 3);
    }

    #[test]
    fn a_full_set_keeps_its_first_kinds() {
        const NAMES: [&str; 17] = [
            "a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p", "q",
        ];
        let mut s = EventSet::EMPTY;
        NAMES.iter().for_each(|n| s.insert(EventKind::new(n)));
        assert_eq!(s.iter().count(), EventSet::CAPACITY);
        assert!(!s.contains(EventKind::new("q")));
    }
}
