//! Events and the detectors that raise them. The framework owns the vocabulary of event
//! kinds and the detectors that need no sensor physics (`Done`, `Failed`, `After`,
//! `ForceAbove`); primitives add the sensing detectors (contact, slip, vision settled)
//! through the same [`Detector`] trait.

use serde::Serialize;

use crate::needs::{Needs, SensorKind};
use crate::node::{Status, TickContext};
use crate::percepts::N_FINGERS;
use crate::time::Nanos;

/// The kinds of event a detector can raise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum EventKind {
    /// The phase's node reported `Done`.
    Done,
    /// The phase's node reported `Failed`.
    Failed,
    /// A set time has passed since the phase was entered.
    After,
    /// A sensed force exceeded a limit.
    ForceAbove,
    /// A finger made contact.
    Contact,
    /// A finger broke contact.
    BreakContact,
    /// Incipient slip at a contact.
    Slip,
    /// The held object left its support (remote break of contact).
    LiftOff,
    /// The held object touched down (remote make of contact).
    TouchDown,
    /// Vision-tracked motion has settled.
    VisionSettled,
    /// A tracked feature is occluded.
    Occluded,
    /// A commanded force was reached.
    ForceReached,
}

impl EventKind {
    /// Every event kind, in bit order.
    pub const ALL: [EventKind; 12] = [
        EventKind::Done,
        EventKind::Failed,
        EventKind::After,
        EventKind::ForceAbove,
        EventKind::Contact,
        EventKind::BreakContact,
        EventKind::Slip,
        EventKind::LiftOff,
        EventKind::TouchDown,
        EventKind::VisionSettled,
        EventKind::Occluded,
        EventKind::ForceReached,
    ];

    /// The name used in files and traces.
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Done => "Done",
            EventKind::Failed => "Failed",
            EventKind::After => "After",
            EventKind::ForceAbove => "ForceAbove",
            EventKind::Contact => "Contact",
            EventKind::BreakContact => "BreakContact",
            EventKind::Slip => "Slip",
            EventKind::LiftOff => "LiftOff",
            EventKind::TouchDown => "TouchDown",
            EventKind::VisionSettled => "VisionSettled",
            EventKind::Occluded => "Occluded",
            EventKind::ForceReached => "ForceReached",
        }
    }
}

/// A set of event kinds (what fired in one tick), as a bit mask.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct EventMask(u32);

impl EventMask {
    /// No events.
    pub const EMPTY: EventMask = EventMask(0);

    /// The mask holding one kind.
    pub const fn of(kind: EventKind) -> EventMask {
        EventMask(1 << kind as u32)
    }

    /// Union of two masks.
    pub const fn union(self, other: EventMask) -> EventMask {
        EventMask(self.0 | other.0)
    }

    /// Whether `kind` is in the mask.
    pub const fn contains(self, kind: EventKind) -> bool {
        self.0 & (1 << kind as u32) != 0
    }

    /// Whether the mask is empty.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The kinds in the mask.
    pub fn iter(self) -> impl Iterator<Item = EventKind> {
        EventKind::ALL
            .into_iter()
            .filter(move |&k| self.contains(k))
    }
}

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

/// Fires when the phase's node reports `Done`.
#[derive(Clone, Copy, Debug, Default)]
pub struct NodeDone;

impl Detector for NodeDone {
    fn kind(&self) -> EventKind {
        EventKind::Done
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
        EventKind::Failed
    }
    fn detect(&mut self, _: &TickContext, node_status: Status) -> bool {
        node_status == Status::Failed
    }
}

/// Fires once `delay_ns` has passed since the phase was entered (for guards: since the
/// task started).
#[derive(Clone, Copy, Debug)]
pub struct After {
    delay_ns: Nanos,
    entered_ns: Nanos,
}

impl After {
    /// Fires `delay_ns` after its phase is entered.
    pub fn new(delay_ns: Nanos) -> Self {
        After {
            delay_ns,
            entered_ns: 0,
        }
    }
}

impl Detector for After {
    fn kind(&self) -> EventKind {
        EventKind::After
    }
    fn reset(&mut self, ctx: &TickContext) {
        self.entered_ns = ctx.now_ns;
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        ctx.now_ns >= self.entered_ns + self.delay_ns
    }
}

/// Which force channel [`ForceAbove`] watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceSource {
    /// The largest of every force channel the plant has.
    Any,
    /// The magnitude of the wrist force.
    Wrist,
    /// The larger of the fingers' normal forces.
    AnyFinger,
    /// One finger's normal force.
    Finger(usize),
}

/// Fires while a sensed force is above a limit.
#[derive(Clone, Copy, Debug)]
pub struct ForceAbove {
    /// The limit, N.
    pub limit_n: f64,
    /// The channel watched.
    pub source: ForceSource,
}

impl ForceAbove {
    fn force_n(&self, ctx: &TickContext) -> Option<f64> {
        let p = ctx.percepts;
        let finger = |i: usize| p.fingers[i].contact_force_n.map(|s| s.value.abs());
        match self.source {
            ForceSource::Any => p.largest_force_n(),
            ForceSource::Wrist => p.wrist.map(|w| w.value.force_n.norm()),
            ForceSource::AnyFinger => (0..N_FINGERS).filter_map(finger).reduce(f64::max),
            ForceSource::Finger(i) if i < N_FINGERS => finger(i),
            ForceSource::Finger(_) => None,
        }
    }
}

impl Detector for ForceAbove {
    fn kind(&self) -> EventKind {
        EventKind::ForceAbove
    }
    fn needs(&self) -> Needs {
        let sensors: &[SensorKind] = match self.source {
            ForceSource::Any => &[],
            ForceSource::Wrist => &[SensorKind::WristForce],
            ForceSource::AnyFinger | ForceSource::Finger(_) => &[SensorKind::FingerForce],
        };
        Needs::new(crate::AxisSet::EMPTY, sensors)
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        self.force_n(ctx).is_some_and(|f| f > self.limit_n)
    }
}
