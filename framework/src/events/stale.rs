//! `Stale`: a sensor the task relies on has gone silent or bad.

use crate::axes::AxisSet;
use crate::detector::Detector;
use crate::event_kind::EventKind;
use crate::form::check::{nanos_at, positive};
use crate::form::{Builder, EventForm, Vocabulary};
use crate::needs::Needs;
use crate::node::{Status, TickContext};
use crate::percepts::SensorKind;
use crate::percepts::channel;
use crate::time::Nanos;

/// Fires while `sensor`'s newest usable sample is older than `max_age_ns`: its sample
/// is that old, or the task has none (the control loop withholds a sample that is not
/// finite or has stopped updating, see [`crate::percepts::trust`]) and the run is
/// older than `max_age_ns`.
#[derive(Clone, Copy, Debug)]
pub struct Stale {
    /// The sensor watched.
    pub sensor: SensorKind,
    /// The oldest a sample may be, ns.
    pub max_age_ns: Nanos,
}

impl Stale {
    /// The event kind.
    pub const KIND: EventKind = EventKind::new("Stale");
}

impl Detector for Stale {
    fn kind(&self) -> EventKind {
        Self::KIND
    }
    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[self.sensor])
    }
    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        let state = channel::state(self.sensor, ctx.percepts);
        let sampled_ns = state.oldest_sampled_ns.unwrap_or(0);
        !state.finite || ctx.now_ns.saturating_sub(sampled_ns) > self.max_age_ns
    }
}

crate::form! {
    /// Fires while `sensor`'s newest usable sample is older than `max_age`: it has
    /// stopped updating, or its samples are not finite (the control loop withholds
    /// those from the task, so a primitive holds rather than act on them). Used as a
    /// guard, `(Stale(sensor: TactileArray, max_age: 0.2), Fail)` ends the task with
    /// that reason.
    StaleForm as "Stale" {
        /// Which sensor (`deft list`: Sensors).
        sensor: SensorKind,
        /// The oldest a sample may be, s.
        #[check(positive)]
        max_age: f64,
    }
}

impl<V: Vocabulary> EventForm<V> for StaleForm {
    const KIND: EventKind = Stale::KIND;
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        match nanos_at("max_age", self.max_age) {
            Ok(max_age_ns) => Some(Box::new(Stale {
                sensor: self.sensor,
                max_age_ns,
            })),
            Err(e) => {
                b.error(e);
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sample::Stamped;

    /// Ticks every 10 ms; the finger force is sampled until 50 ms, then stops (and is
    /// NaN at 100 ms, where the loop would withhold it).
    #[test]
    fn fires_once_the_sample_is_older_than_max_age_or_not_finite() {
        let mut d = Stale {
            sensor: SensorKind::FingerForce,
            max_age_ns: 25_000_000,
        };
        let fired = crate::harness::run_detector(&mut d, 10_000_000, 12, |t, p| {
            let sampled_ns = t.min(50_000_000);
            let value = if t == 100_000_000 { f64::NAN } else { 1.0 };
            for finger in &mut p.fingers {
                finger.contact_force_n = Some(Stamped {
                    value,
                    sampled_ns,
                    fresh: t == sampled_ns,
                });
            }
            Status::Running
        });
        // Ages 0..50 ms are fresh; 60, 70 ms are within 25 ms; from 80 ms stale.
        let expected: Vec<bool> = (0..12).map(|i| i >= 8).collect();
        assert_eq!(fired, expected);
    }

    #[test]
    fn a_channel_never_delivered_is_stale_once_the_run_is_older_than_max_age() {
        let mut d = Stale {
            sensor: SensorKind::WristForce,
            max_age_ns: 15_000_000,
        };
        let fired = crate::harness::run_detector(&mut d, 10_000_000, 4, |_, _| Status::Running);
        assert_eq!(fired, [false, false, true, true]);
    }
}
