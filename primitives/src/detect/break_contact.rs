//! `BreakContact`: a finger that was touching let go (§2.3, Fig 2.16's release).

use deft_framework::form::check::duration;
use deft_framework::form::{Builder, EventForm, FormError, Vocabulary};
use deft_framework::{AxisSet, Detector, EventKind, Needs, Status, TickContext};

use super::FingerChoice::{self, Any};
use super::debounce::debounce_samples;
use super::signal::one_wrist_channel;
use super::{ContactSignal, ContactTracker, Debounce, Fingers, SignalChoice};

/// The kind of event [`BreakContact`] raises: a watched finger let go after having
/// been in contact.
pub const BREAK_CONTACT: EventKind = EventKind::new("BreakContact");

deft_framework::form! {
    /// Fires while the watched finger(s) are out of contact after having been in
    /// contact since the phase was entered: by a force, the force falling to the
    /// threshold or below; by stress rate, the unloading transient (a strip falling
    /// past −threshold with none rising) after the loading one. A finger that never
    /// touched has nothing to break.
    BreakContactForm as "BreakContact" {
        /// Which finger: `Any` (either lets go), `Both` (both have let go), or
        /// `Finger(0)` / `Finger(1)`. `Any` with `WristForce`.
        finger: FingerChoice = Any,
        /// How contact is sensed, with its threshold (see Contact signals), as in
        /// `Contact`.
        by: SignalChoice,
        /// Consecutive fresh sensor samples the condition must hold on before the
        /// event (1: the first sample). Held samples do not count.
        #[check(debounce_samples)]
        debounce: u64 = 1,
        /// Least time from the first to the latest of those samples, s.
        #[check(duration)]
        hold: f64 = 0.0,
        /// Treat the fingers as in contact when the phase is entered: for a phase
        /// entered holding an object, whose contact a stress-rate sensor saw in an
        /// earlier phase and cannot see now.
        assume_contact: bool = false,
    }
}

impl BreakContactForm {
    /// The detector the form describes, or what is wrong with it (at its field).
    pub fn detector(&self) -> Result<BreakContact, FormError> {
        one_wrist_channel(self.finger, &self.by)?;
        Ok(BreakContact::new(
            self.finger.into(),
            (&self.by).into(),
            Debounce::from_form(self.debounce, self.hold)?,
        )
        .assuming_contact(self.assume_contact))
    }
}

impl<V: Vocabulary> EventForm<V> for BreakContactForm {
    const KIND: EventKind = BREAK_CONTACT;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        super::form::boxed(self.detector(), b)
    }
}

/// Fires while the watched fingers are out of contact *after having been in contact*
/// since the phase was entered: a finger that never touched has nothing to break.
/// [`Fingers::Any`]: one finger has broken contact; [`Fingers::Both`]: both have
/// (the object is let go); or one chosen finger.
///
/// By force, the break is the (debounced) force falling to the threshold or below. By
/// stress rate, it is the unloading transient: a strip falling past −threshold with
/// none rising, after the loading transient. The stress-rate sensor has no DC response
/// (eq 2.8), so a falling force is the only thing it sees of a release; a level test
/// ("the signal is below the threshold") would be true all the time a contact is held.
///
/// A phase entered while holding an object cannot see, by stress rate, the contact made
/// in an earlier phase: build it [`BreakContact::assuming_contact`] to treat the fingers
/// as in contact from phase entry (by force that also lets a finger already below the
/// threshold at entry fire after the debounce).
#[derive(Clone, Copy, Debug)]
pub struct BreakContact {
    /// The fingers watched.
    pub fingers: Fingers,
    tracker: ContactTracker,
}

impl BreakContact {
    /// Break of contact of `fingers` by `signal`, after `debounce`.
    pub fn new(fingers: Fingers, signal: ContactSignal, debounce: Debounce) -> Self {
        BreakContact {
            fingers,
            tracker: ContactTracker::new(signal, debounce),
        }
    }

    /// Treat the fingers as in contact when the phase is entered.
    pub fn assuming_contact(mut self, yes: bool) -> Self {
        self.tracker = self.tracker.assuming_contact(yes);
        self
    }
}

impl Detector for BreakContact {
    fn kind(&self) -> EventKind {
        BREAK_CONTACT
    }

    fn needs(&self) -> Needs {
        Needs::new(AxisSet::EMPTY, &[self.tracker.signal().sensor()])
    }

    fn reset(&mut self, ctx: &TickContext) {
        self.tracker.reset(ctx.now_ns);
    }

    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        self.tracker.update(ctx.percepts);
        let t = &self.tracker;
        self.fingers.holds(t.channels(), |i| t.broken(i))
    }
}

#[cfg(test)]
mod tests {
    use super::super::script::*;
    use super::*;
    use deft_framework::{N_STRESS_STRIPS, Percepts, SensorKind, run_detector};

    fn force(threshold_n: f64) -> ContactSignal {
        ContactSignal::FingerForce { threshold_n }
    }

    #[test]
    fn only_after_a_contact() {
        let mut d = BreakContact::new(Fingers::Any, force(0.05), Debounce::NONE);
        let fired = run_detector(&mut d, PERIOD_NS, 20, |t, p| {
            // Free until 5, in contact 5–9, released from 10.
            let f = if (5..10).contains(&tick(t)) { 0.3 } else { 0.0 };
            set_finger_force(p, 0, f, t, true);
            set_finger_force(p, 1, 0.0, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(10), "free at the start is no break");
        assert!(fired[10..].iter().all(|&f| f));
    }

    #[test]
    fn never_touching_never_breaks() {
        let mut d = BreakContact::new(Fingers::Any, force(0.05), Debounce::NONE);
        let fired = run_detector(&mut d, PERIOD_NS, 20, |t, p| {
            set_finger_force(p, 0, 0.04, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), None);
    }

    #[test]
    fn debounce_suppresses_a_one_sample_dropout() {
        let mut d = BreakContact::new(Fingers::Any, force(0.05), Debounce::samples(3));
        let fired = run_detector(&mut d, PERIOD_NS, 20, |t, p| {
            let f = match tick(t) {
                6 => 0.0,
                12.. => 0.0,
                _ => 0.3,
            };
            set_finger_force(p, 0, f, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(14));
    }

    #[test]
    fn any_and_both() {
        // Both touch from 0; finger 0 lets go at 4, finger 1 at 8.
        let script = |t, p: &mut Percepts| {
            set_finger_force(p, 0, if tick(t) < 4 { 0.3 } else { 0.0 }, t, true);
            set_finger_force(p, 1, if tick(t) < 8 { 0.3 } else { 0.0 }, t, true);
            RUNNING
        };
        let cases = [
            (Fingers::Any, Some(4)),
            (Fingers::Finger(0), Some(4)),
            (Fingers::Finger(1), Some(8)),
            (Fingers::Both, Some(8)),
        ];
        for (fingers, expected) in cases {
            let mut d = BreakContact::new(fingers, force(0.05), Debounce::NONE);
            let fired = run_detector(&mut d, PERIOD_NS, 12, script);
            assert_eq!(first(&fired), expected, "{fingers:?}");
        }
    }

    #[test]
    fn stress_rate_breaks_on_the_unloading_transient_after_the_loading_one() {
        let signal = ContactSignal::StressRate { threshold_v: 0.015 };
        let mut d = BreakContact::new(Fingers::Finger(1), signal, Debounce::NONE);
        assert!(d.needs().sensors.contains(SensorKind::StressRate));
        let fired = run_detector(&mut d, PERIOD_NS, 30, |t, p| {
            let mut v = [0.0; N_STRESS_STRIPS];
            match tick(t) {
                // An unloading transient before any contact: nothing to break.
                2 => v[0] = -0.05,
                // Loading, then a quiet hold, then unloading.
                8..=9 => v[1] = 0.08,
                20..=21 => v[1] = -0.06,
                _ => {}
            }
            set_stress_rate(p, 1, v, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(20));
        assert!(
            fired[20..].iter().all(|&f| f),
            "out of contact stays broken"
        );
    }

    #[test]
    fn assuming_contact_sees_the_release_of_a_contact_made_earlier() {
        let signal = ContactSignal::StressRate { threshold_v: 0.015 };
        let script = |t, p: &mut Percepts| {
            let mut v = [0.0; N_STRESS_STRIPS];
            if tick(t) == 5 {
                v[3] = -0.05;
            }
            set_stress_rate(p, 0, v, t, true);
            RUNNING
        };
        let mut plain = BreakContact::new(Fingers::Any, signal, Debounce::NONE);
        assert_eq!(
            first(&run_detector(&mut plain, PERIOD_NS, 10, script)),
            None
        );
        let mut assuming =
            BreakContact::new(Fingers::Any, signal, Debounce::NONE).assuming_contact(true);
        assert_eq!(
            first(&run_detector(&mut assuming, PERIOD_NS, 10, script)),
            Some(5)
        );
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_detector() {
        use crate::form_testing::{NoVocabulary, build_detector, read};
        use deft_framework::form::Documented;
        let form: BreakContactForm = read("BreakContact(by: TactileSum())").unwrap();
        assert_eq!(
            (form.finger, form.debounce, form.hold, form.assume_contact),
            (Any, 1, 0.0, false)
        );
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Any);
        assert!(!d.tracker.assumes_contact());
        let form: BreakContactForm = read(
            "BreakContact(finger: Both, by: StressRate(threshold: 0.02), debounce: 3, \
             assume_contact: true)",
        )
        .unwrap();
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Both);
        assert_eq!(
            d.tracker.signal(),
            ContactSignal::StressRate { threshold_v: 0.02 }
        );
        assert_eq!(d.tracker.debounce(), Debounce::samples(3));
        assert!(d.tracker.assumes_contact());
        let built = build_detector(&form);
        assert_eq!(built.kind(), BREAK_CONTACT);
        let kind = <BreakContactForm as EventForm<NoVocabulary>>::KIND;
        assert_eq!(kind.name(), BreakContactForm::DOC.name);
    }

    #[test]
    fn the_wrist_is_one_channel_so_the_finger_is_any() {
        use crate::form_testing::{build_errors, read};
        use deft_framework::form::Seg;
        let form: BreakContactForm =
            read("BreakContact(finger: Finger(0), by: WristForce(threshold: 1.0))").unwrap();
        let errors = build_errors(&form);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].at, [Seg::Field("finger")]);
        assert!(
            errors[0]
                .message
                .starts_with("the wrist force is one channel")
        );
    }
}
