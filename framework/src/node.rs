//! The node life cycle: every primitive and combinator is a [`Node`].

use std::cell::Cell;

use crate::effort::Effort;
use crate::event_kind::EventSet;
use crate::needs::Needs;
use crate::percepts::Percepts;
use crate::store::{SlotId, StoredValue, TickWrites};
use crate::time::Nanos;

/// What a node reports after a tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename = "status")]
pub enum Status {
    /// Still working towards its goal.
    Running,
    /// Its goal is met now. For servo primitives this is re-evaluated every tick: a node
    /// that keeps being ticked after `Done` keeps holding its goal.
    Done,
    /// It cannot reach its goal.
    Failed,
}

impl Status {
    /// `Done` if the goal is met, else `Running`: the status of a servo primitive.
    pub const fn done_if(met: bool) -> Status {
        if met { Status::Done } else { Status::Running }
    }

    /// The name used in traces.
    pub const fn name(self) -> &'static str {
        match self {
            Status::Running => "running",
            Status::Done => "done",
            Status::Failed => "failed",
        }
    }
}

crate::form_value!(Status => "Running | Done | Failed");

/// Per-tick notes that nodes deep in the tree leave for the trace (events that fired,
/// the active phase). Interior mutability keeps the tick signature `&TickContext`.
#[derive(Debug, Default)]
pub struct TickLog {
    events: Cell<EventSet>,
    phase: Cell<Option<u16>>,
    writes: Cell<TickWrites>,
}

impl TickLog {
    /// Forgets the previous tick's notes.
    pub fn clear(&self) {
        self.events.set(EventSet::EMPTY);
        self.phase.set(None);
        self.writes.set(TickWrites::default());
    }

    /// Notes that a value was stored (see [`crate::store`]).
    pub fn note_write(&self, slot: SlotId, value: StoredValue) {
        let mut w = self.writes.get();
        w.push(slot, value);
        self.writes.set(w);
    }

    /// Values stored this tick.
    pub fn writes(&self) -> TickWrites {
        self.writes.get()
    }

    /// Notes that events fired.
    pub fn note_events(&self, events: EventSet) {
        self.events.set(self.events.get().union(events));
    }

    /// Notes the active phase of the root phase machine. The first note of a tick wins:
    /// an outer machine notes before it ticks its node, so a phase machine nested inside
    /// a phase cannot relabel the root's phase.
    pub fn note_phase(&self, index: usize) {
        if self.phase.get().is_none() {
            self.phase.set(Some(index as u16));
        }
    }

    /// Events noted this tick.
    pub fn events(&self) -> EventSet {
        self.events.get()
    }

    /// Phase noted this tick.
    pub fn phase(&self) -> Option<u16> {
        self.phase.get()
    }
}

/// Everything a node may read in one tick.
#[derive(Clone, Copy, Debug)]
pub struct TickContext<'a> {
    /// Simulated time of this control tick.
    pub now_ns: Nanos,
    /// Control period: time until the next tick, ns.
    pub period_ns: Nanos,
    /// The snapshot sensed at `now_ns`.
    pub percepts: &'a Percepts,
    /// Where nodes note events and phases for the trace.
    pub log: &'a TickLog,
}

impl TickContext<'_> {
    /// The control period in seconds (for integrating rates inside primitives).
    pub fn period_s(&self) -> f64 {
        crate::time::nanos_to_seconds(self.period_ns)
    }
}

/// A unit of behaviour in a task: a primitive (leaf) or a combinator.
///
/// The life cycle is `start`, then `tick` once per control period until the node's
/// parent stops ticking it, then `halt`. A node is only ever ticked between a `start`
/// and a `halt`, and may be started again after a halt.
///
/// Nothing in `tick` may allocate: buffers a node needs are made when it is built.
pub trait Node: Send {
    /// The node's kind as written in task files (`Serial`, `MoveTo`, …).
    fn name(&self) -> &'static str;

    /// Axes, sensors and modes this node (with all its children) needs from a plant.
    /// Called before a run to check the task against the plant.
    fn needs(&self) -> Needs;

    /// Called when the node becomes active (entering its phase, or its turn in a
    /// `Serial`), before its first tick. Latch here whatever the node measures
    /// relative to its start (initial pose, phase time); reset internal state. The
    /// default does nothing, for nodes that keep no state between ticks.
    fn start(&mut self, ctx: &TickContext) {
        let _ = ctx;
    }

    /// Called once per control period while active. Reads percepts, appends task rows
    /// (and optionally a mode request) to `effort`, and reports status. Must not remove
    /// rows that were there before the call: siblings share the effort.
    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status;

    /// Called when the node stops being active: its phase was left, its `Serial` moved
    /// on, or the run ended. Release or reset what `start` latched. Always runs before
    /// the next node in the same slot is started. The default does nothing.
    fn halt(&mut self, ctx: &TickContext) {
        let _ = ctx;
    }

    /// Names of the phases if this node is a phase machine (used to label traces).
    fn phase_names(&self) -> Vec<String> {
        Vec::new()
    }

    /// The task's stored values by name, with what each holds now (`None`: not yet
    /// stored), if this node is the root of a task that stores values.
    fn stored(&self) -> Vec<(String, Option<StoredValue>)> {
        Vec::new()
    }
}

impl std::fmt::Debug for dyn Node {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A boxed node is a node (so a built tree can go straight into a [`crate::Harness`]).
impl<N: Node + ?Sized> Node for Box<N> {
    fn name(&self) -> &'static str {
        (**self).name()
    }
    fn needs(&self) -> Needs {
        (**self).needs()
    }
    fn start(&mut self, ctx: &TickContext) {
        (**self).start(ctx);
    }
    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        (**self).tick(ctx, effort)
    }
    fn halt(&mut self, ctx: &TickContext) {
        (**self).halt(ctx);
    }
    fn phase_names(&self) -> Vec<String> {
        (**self).phase_names()
    }
    fn stored(&self) -> Vec<(String, Option<StoredValue>)> {
        (**self).stored()
    }
}
