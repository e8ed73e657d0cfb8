//! `ForceSettled`: the grasp force has settled at a value (the end of a load phase).

use deft_framework::form::check::{duration, nanos_at, non_negative, positive};
use deft_framework::form::{Builder, EventForm, Vocabulary};
use deft_framework::{AxisSet, Detector, EventKind, Nanos, Needs, SensorKind, Status, TickContext};

/// The kind of event [`ForceSettled`] raises.
pub const FORCE_SETTLED: EventKind = EventKind::new("ForceSettled");

deft_framework::form! {
    /// Fires while the grasp force (the mean of both fingers' normal forces) has stayed
    /// within `tolerance` of `force` for at least `hold`: a load phase (§4.2.2) is over
    /// when the force has settled, not when it first passes the target on its overshoot.
    ForceSettledForm as "ForceSettled" {
        /// The grasp force to settle at, N.
        #[check(positive)]
        force: f64,
        /// How far from `force` still counts as settled, N.
        #[check(non_negative)]
        tolerance: f64 = 0.1,
        /// How long the force must stay in the band, s.
        #[check(duration)]
        hold: f64 = 0.2,
    }
}

impl<V: Vocabulary> EventForm<V> for ForceSettledForm {
    const KIND: EventKind = FORCE_SETTLED;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        let detector = nanos_at("hold", self.hold).map(|hold_ns| ForceSettled {
            form: self.clone(),
            hold_ns,
            settled_since_ns: None,
        });
        super::form::boxed(detector, b)
    }
}

/// The detector of [`ForceSettledForm`]. It judges fresh force samples only (a held
/// sample says nothing new) and starts afresh on phase entry.
#[derive(Clone, Debug)]
pub struct ForceSettled {
    form: ForceSettledForm,
    hold_ns: Nanos,
    /// Sample time of the first in-band sample of the current run of them.
    settled_since_ns: Option<Nanos>,
}

impl Detector for ForceSettled {
    fn kind(&self) -> EventKind {
        FORCE_SETTLED
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[SensorKind::FingerForce])
    }

    fn reset(&mut self, _: &TickContext) {
        self.settled_since_ns = None;
    }

    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        let fingers = &ctx.percepts.fingers;
        let (Some(f0), Some(f1)) = (fingers[0].contact_force_n, fingers[1].contact_force_n) else {
            self.settled_since_ns = None;
            return false;
        };
        if f0.fresh || f1.fresh {
            let mean_n = (f0.value + f1.value) / 2.0;
            let sampled_ns = f0.sampled_ns.max(f1.sampled_ns);
            if (mean_n - self.form.force).abs() <= self.form.tolerance {
                self.settled_since_ns.get_or_insert(sampled_ns);
            } else {
                self.settled_since_ns = None;
            }
        }
        self.settled_since_ns
            .is_some_and(|since| ctx.now_ns >= since + self.hold_ns)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{TestBuilder, read};
    use deft_framework::{Percepts, Stamped, run_detector};

    const MS: Nanos = 1_000_000;

    fn detector(text: &str) -> Box<dyn Detector> {
        let form: ForceSettledForm = read(text).unwrap();
        let mut b = TestBuilder::default();
        EventForm::<crate::form_testing::NoVocabulary>::build(&form, &mut b).unwrap()
    }

    /// Both fingers at `force_n`, sampled at 100 Hz (fresh on every 10 ms).
    fn set(p: &mut Percepts, now_ns: Nanos, force_n: f64) {
        let sample = Stamped {
            value: force_n,
            sampled_ns: now_ns - now_ns % (10 * MS),
            fresh: now_ns.is_multiple_of(10 * MS),
        };
        p.fingers
            .iter_mut()
            .for_each(|f| f.contact_force_n = Some(sample));
    }

    #[test]
    fn fires_once_the_force_has_stayed_in_the_band_for_the_hold() {
        let mut d = detector("ForceSettled(force: 2.0, tolerance: 0.1, hold: 0.05)");
        // 1 ms ticks: the force overshoots to 2.5 N until 30 ms, then sits at 2.05 N.
        let fired = run_detector(d.as_mut(), MS, 120, |now, p| {
            set(p, now, if now < 30 * MS { 2.5 } else { 2.05 });
            Status::Running
        });
        let first = fired.iter().position(|&f| f).unwrap();
        assert_eq!(first, 80, "settled from the 30 ms sample, for 50 ms");
        assert!(fired[first..].iter().all(|&f| f));
    }

    #[test]
    fn a_sample_out_of_the_band_starts_the_hold_again() {
        let mut d = detector("ForceSettled(force: 2.0, hold: 0.05)");
        let fired = run_detector(d.as_mut(), MS, 200, |now, p| {
            let out = (40 * MS..50 * MS).contains(&now);
            set(p, now, if out { 1.5 } else { 2.0 });
            Status::Running
        });
        assert_eq!(fired.iter().position(|&f| f), Some(100));
    }

    #[test]
    fn needs_finger_forces_and_is_quiet_without_them() {
        let mut d = detector("ForceSettled(force: 2.0, hold: 0.0)");
        assert!(d.needs().sensors.contains(SensorKind::FingerForce));
        assert_eq!(d.kind(), FORCE_SETTLED);
        let fired = run_detector(d.as_mut(), MS, 5, |_, _| Status::Running);
        assert!(fired.iter().all(|&f| !f));
    }

    #[test]
    fn fields_are_checked_as_they_are_read() {
        let (message, col) =
            crate::form_testing::read_error::<ForceSettledForm>("ForceSettled(force: -1.0)");
        assert_eq!(
            (message.as_str(), col),
            ("`force` must be greater than 0, got -1", 21)
        );
    }
}
