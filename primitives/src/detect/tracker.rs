//! Per-finger contact state from one contact signal, debounced both ways.

use deft_framework::{N_FINGERS, Nanos, Percepts};

use super::debounce::{Debounce, DebounceCounter};
use super::signal::{ContactSignal, Evidence};

#[derive(Clone, Copy, Debug, Default)]
struct Channel {
    in_contact: bool,
    was_in_contact: bool,
    /// Sample time of the sample that decided the current state (or the reset time).
    since_ns: Nanos,
    counter: DebounceCounter,
}

/// Whether each finger is in contact, by one [`ContactSignal`].
///
/// The state of a channel flips only on evidence for the other state that persists
/// for the [`Debounce`]: out of contact, `Touching` samples; in contact, `Free` samples
/// (`Unchanged` stress-rate samples break either run). Only fresh samples are looked at.
/// After [`ContactTracker::reset`] every channel is out of contact and has never been
/// in contact, unless the tracker was built [`ContactTracker::assuming_contact`].
#[derive(Clone, Copy, Debug)]
pub struct ContactTracker {
    signal: ContactSignal,
    debounce: Debounce,
    assume_contact: bool,
    channels: [Channel; N_FINGERS],
}

impl ContactTracker {
    /// A tracker of `signal`, flipping after `debounce`.
    pub fn new(signal: ContactSignal, debounce: Debounce) -> Self {
        ContactTracker {
            signal,
            debounce,
            assume_contact: false,
            channels: [Channel::default(); N_FINGERS],
        }
    }

    /// After a reset, treat every finger as in contact (since the reset time) until
    /// its signal says otherwise: for a phase entered while holding an object, whose
    /// contact a stress-rate sensor saw in an earlier phase and cannot see now.
    pub fn assuming_contact(mut self, yes: bool) -> Self {
        self.assume_contact = yes;
        self.channels = [self.fresh_channel(0); N_FINGERS];
        self
    }

    fn fresh_channel(&self, now_ns: Nanos) -> Channel {
        Channel {
            in_contact: self.assume_contact,
            was_in_contact: self.assume_contact,
            since_ns: now_ns,
            counter: DebounceCounter::default(),
        }
    }

    /// The signal tracked.
    pub fn signal(&self) -> ContactSignal {
        self.signal
    }

    /// How long evidence must persist before a channel flips.
    pub fn debounce(&self) -> Debounce {
        self.debounce
    }

    /// Whether every channel starts in contact after a reset.
    pub fn assumes_contact(&self) -> bool {
        self.assume_contact
    }

    /// Forgets every channel's state (phase entry at `now_ns`).
    pub fn reset(&mut self, now_ns: Nanos) {
        self.channels = [self.fresh_channel(now_ns); N_FINGERS];
    }

    /// Looks at the latest samples; call once per tick.
    pub fn update(&mut self, p: &Percepts) {
        let n = self.signal.channels();
        for (i, ch) in self.channels.iter_mut().enumerate().take(n) {
            let Some(sample) = self.signal.read(p, i).filter(|s| s.fresh) else {
                continue;
            };
            let wanted = if ch.in_contact {
                Evidence::Free
            } else {
                Evidence::Touching
            };
            if ch
                .counter
                .feed(self.debounce, sample.value == wanted, sample.sampled_ns)
            {
                ch.in_contact = !ch.in_contact;
                ch.was_in_contact |= ch.in_contact;
                ch.since_ns = sample.sampled_ns;
                ch.counter.clear();
            }
        }
    }

    /// Channels of the signal (fingers, or 1 for the wrist).
    pub fn channels(&self) -> usize {
        self.signal.channels()
    }

    /// Whether `channel` is in contact now.
    pub fn in_contact(&self, channel: usize) -> bool {
        self.channels.get(channel).is_some_and(|c| c.in_contact)
    }

    /// Whether `channel` is out of contact after having been in contact since the
    /// reset.
    pub fn broken(&self, channel: usize) -> bool {
        self.channels
            .get(channel)
            .is_some_and(|c| c.was_in_contact && !c.in_contact)
    }

    /// Since when (sample time) `channel` has been in contact, if it is.
    pub fn contact_since_ns(&self, channel: usize) -> Option<Nanos> {
        self.channels
            .get(channel)
            .filter(|c| c.in_contact)
            .map(|c| c.since_ns)
    }
}
