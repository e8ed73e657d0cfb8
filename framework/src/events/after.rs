//! `After`: a set time since the phase was entered (a timeout).

use crate::detector::Detector;
use crate::event_kind::EventKind;
use crate::form::check::{nanos_at, positive};
use crate::form::{Builder, EventForm, Vocabulary};
use crate::node::{Status, TickContext};
use crate::time::Nanos;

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
        EventKind::AFTER
    }
    fn reset(&mut self, ctx: &TickContext) {
        self.entered_ns = ctx.now_ns;
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        ctx.now_ns >= self.entered_ns + self.delay_ns
    }
}

crate::form! {
    /// Fires once `seconds` have passed since the phase was entered (as a guard: since
    /// the task started) — a timeout.
    AfterForm as "After" {
        /// Delay, s.
        #[check(positive)]
        seconds: f64,
    }
}

impl<V: Vocabulary> EventForm<V> for AfterForm {
    const KIND: EventKind = EventKind::AFTER;
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        match nanos_at("seconds", self.seconds) {
            Ok(delay_ns) => Some(Box::new(After::new(delay_ns))),
            Err(e) => {
                b.error(e);
                None
            }
        }
    }
}
