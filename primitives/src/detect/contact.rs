//! `Contact`: a finger touched something (§2.3).

use deft_framework::form::check::duration;
use deft_framework::form::{Builder, EventForm, FormError, Vocabulary};
use deft_framework::{AxisSet, Detector, EventKind, Needs, Status, TickContext};

use super::FingerChoice::{self, Any};
use super::debounce::debounce_samples;
use super::signal::one_wrist_channel;
use super::{ContactSignal, ContactTracker, Debounce, Fingers, SignalChoice};

/// The kind of event [`Contact`] raises: a watched finger is in contact.
pub const CONTACT: EventKind = EventKind::new("Contact");

deft_framework::form! {
    /// Fires while the watched finger(s) are in contact, sensed `by` one signal (§2.3):
    /// from the sample on which the signal says "touching" (after the debounce) until
    /// it says "free" again. By a force the contact is its force above the threshold;
    /// by stress rate it is made by a strip rising past +threshold (the loading
    /// transient) and held until a falling one, as that sensor has no DC response. The
    /// detector starts afresh on phase entry: a contact already standing is seen on
    /// the first fresh sample by a force, but not by stress rate.
    ContactForm as "Contact" {
        /// Which finger: `Any` (either), `Both` (both at once), or `Finger(0)` (the
        /// +y finger) / `Finger(1)` (the −y finger). `Any` with `WristForce`.
        finger: FingerChoice = Any,
        /// How contact is sensed, with its threshold (see Contact signals):
        /// `StressRate(threshold: V)`, `TactileSum(threshold: N)`,
        /// `FingerForce(threshold: N)`, `FingertipForce(threshold: N)` or
        /// `WristForce(threshold: N)`.
        by: SignalChoice,
        /// Consecutive fresh sensor samples the condition must hold on before the
        /// event (1: the first sample past the threshold; 2 ignores a one-sample spike).
        /// Held samples do not count.
        #[check(debounce_samples)]
        debounce: u64 = 1,
        /// Least time from the first to the latest of those samples, s.
        #[check(duration)]
        hold: f64 = 0.0,
    }
}

impl ContactForm {
    /// The detector the form describes, or what is wrong with it (at its field).
    pub fn detector(&self) -> Result<Contact, FormError> {
        one_wrist_channel(self.finger, &self.by)?;
        Ok(Contact::new(
            self.finger.into(),
            (&self.by).into(),
            Debounce::from_form(self.debounce, self.hold)?,
        ))
    }
}

impl<V: Vocabulary> EventForm<V> for ContactForm {
    const KIND: EventKind = CONTACT;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        super::form::boxed(self.detector(), b)
    }
}

/// Fires while the watched fingers are in contact, as a [`ContactTracker`] of one
/// signal decides it: from the tick the (debounced) signal says "touching" for
/// [`Fingers::Any`] one finger, [`Fingers::Both`] both, or one chosen finger, until it
/// says "free" again.
///
/// By force (tactile sum, finger force, fingertip force, wrist) a contact standing at
/// phase entry is seen on the first fresh sample. By stress rate only the loading
/// transient makes contact, so the detector sees contacts made after its phase was
/// entered (which is what the thesis's contact experiment does: stop on the first
/// 15 mV transient, §2.3.2).
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    /// The fingers watched.
    pub fingers: Fingers,
    tracker: ContactTracker,
}

impl Contact {
    /// Contact of `fingers` by `signal`, after `debounce`.
    pub fn new(fingers: Fingers, signal: ContactSignal, debounce: Debounce) -> Self {
        Contact {
            fingers,
            tracker: ContactTracker::new(signal, debounce),
        }
    }

    /// The contact state behind the event.
    pub fn tracker(&self) -> &ContactTracker {
        &self.tracker
    }
}

impl Detector for Contact {
    fn kind(&self) -> EventKind {
        CONTACT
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
        self.fingers.holds(t.channels(), |i| t.in_contact(i))
    }
}

#[cfg(test)]
mod tests {
    use super::super::script::*;
    use super::*;
    use deft_framework::{N_STRESS_STRIPS, SensorKind, run_detector};

    fn force(threshold_n: f64) -> ContactSignal {
        ContactSignal::FingerForce { threshold_n }
    }

    #[test]
    fn fires_on_the_tick_the_force_crosses_and_not_before() {
        let mut d = Contact::new(Fingers::Any, force(0.05), Debounce::NONE);
        let fired = run_detector(&mut d, PERIOD_NS, 10, |t, p| {
            let f = if tick(t) >= 4 {
                0.06
            } else {
                0.01 * tick(t) as f64
            };
            set_finger_force(p, 0, f, t, true);
            set_finger_force(p, 1, 0.0, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(4));
        assert!(fired[4..].iter().all(|&f| f), "fires while in contact");
    }

    #[test]
    fn below_threshold_never_fires() {
        let mut d = Contact::new(Fingers::Any, force(0.05), Debounce::NONE);
        let fired = run_detector(&mut d, PERIOD_NS, 50, |t, p| {
            set_finger_force(p, 0, 0.05, t, true);
            set_finger_force(p, 1, 0.049, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), None);
    }

    #[test]
    fn debounce_suppresses_a_one_sample_spike() {
        let mut d = Contact::new(Fingers::Any, force(0.05), Debounce::samples(2));
        let fired = run_detector(&mut d, PERIOD_NS, 12, |t, p| {
            let f = match tick(t) {
                3 => 0.5,
                7.. => 0.2,
                _ => 0.0,
            };
            set_finger_force(p, 0, f, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(8), "the spike at 3 is ignored");
    }

    #[test]
    fn debounce_counts_fresh_samples_not_ticks() {
        // A 1-in-3 sample rate: tick 3 brings the first sample above, ticks 4 and 5
        // hold it, tick 6 brings the second.
        let mut d = Contact::new(Fingers::Any, force(0.05), Debounce::samples(2));
        let fired = run_detector(&mut d, PERIOD_NS, 10, |t, p| {
            let n = tick(t);
            let sample = n - n % 3;
            let f = if sample >= 3 { 0.1 } else { 0.0 };
            set_finger_force(p, 0, f, sample * PERIOD_NS, n.is_multiple_of(3));
            RUNNING
        });
        assert_eq!(first(&fired), Some(6));
    }

    #[test]
    fn hold_time_is_measured_in_sample_time() {
        let debounce = Debounce {
            samples: 1,
            hold_ns: 3 * PERIOD_NS,
        };
        let mut d = Contact::new(Fingers::Any, force(0.05), debounce);
        let fired = run_detector(&mut d, PERIOD_NS, 10, |t, p| {
            set_finger_force(p, 0, if tick(t) >= 2 { 0.1 } else { 0.0 }, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(5));
    }

    #[test]
    fn per_finger_any_and_both() {
        // Finger 1 touches at tick 2, finger 0 at tick 5.
        let script = |t, p: &mut _| {
            set_finger_force(p, 0, if tick(t) >= 5 { 0.1 } else { 0.0 }, t, true);
            set_finger_force(p, 1, if tick(t) >= 2 { 0.1 } else { 0.0 }, t, true);
            RUNNING
        };
        let cases = [
            (Fingers::Any, Some(2)),
            (Fingers::Finger(1), Some(2)),
            (Fingers::Finger(0), Some(5)),
            (Fingers::Both, Some(5)),
        ];
        for (fingers, expected) in cases {
            let mut d = Contact::new(fingers, force(0.05), Debounce::NONE);
            let fired = run_detector(&mut d, PERIOD_NS, 8, script);
            assert_eq!(first(&fired), expected, "{fingers:?}");
        }
    }

    #[test]
    fn stress_rate_transient_makes_contact_and_the_quiet_sensor_holds_it() {
        let signal = ContactSignal::StressRate {
            threshold_v: ContactSignal::THESIS_STRESS_RATE_THRESHOLD_V,
        };
        let mut d = Contact::new(Fingers::Finger(0), signal, Debounce::NONE);
        assert!(d.needs().sensors.contains(SensorKind::StressRate));
        let fired = run_detector(&mut d, PERIOD_NS, 20, |t, p| {
            // Noise below 15 mV, then a 100 mV loading transient on strip 2 at 6–8,
            // then quiet: the sensor has no DC response.
            let mut v =
                [0.01 * if tick(t).is_multiple_of(2) { 1.0 } else { -1.0 }; N_STRESS_STRIPS];
            if (6..=8).contains(&tick(t)) {
                v[2] = 0.1;
            }
            set_stress_rate(p, 0, v, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(6));
        assert!(fired[6..].iter().all(|&f| f), "held while quiet");
    }

    #[test]
    fn by_every_force_signal() {
        use deft_framework::{PlanarWrench, Stamped, TactileFrame, Wrench};
        let signals = [
            ContactSignal::TactileSum { threshold_n: 0.05 },
            ContactSignal::FingertipForce { threshold_n: 0.05 },
            ContactSignal::WristForce { threshold_n: 0.05 },
        ];
        for signal in signals {
            let mut d = Contact::new(Fingers::Finger(1), signal, Debounce::NONE);
            let fired = run_detector(&mut d, PERIOD_NS, 6, |t, p| {
                let f = if tick(t) >= 3 { 0.1 } else { 0.0 };
                let stamp = |value| Stamped {
                    value,
                    sampled_ns: t,
                    fresh: true,
                };
                let mut frame = TactileFrame::default();
                frame.pressure_pa[4][4] = f / frame.taxel_area_m2;
                p.fingers[1].tactile = Some(stamp(frame));
                p.fingers[1].tip_wrench = Some(Stamped {
                    value: PlanarWrench {
                        fx_n: 0.0,
                        fy_n: -f,
                        m_nm: 0.0,
                    },
                    sampled_ns: t,
                    fresh: true,
                });
                p.wrist = Some(Stamped {
                    value: Wrench {
                        force_n: nalgebra::Vector3::new(0.0, 0.0, f),
                        ..Wrench::default()
                    },
                    sampled_ns: t,
                    fresh: true,
                });
                RUNNING
            });
            assert_eq!(first(&fired), Some(3), "{signal:?}");
            assert_eq!(d.needs().sensors.iter().next(), Some(signal.sensor()));
        }
    }

    #[test]
    fn reset_forgets_the_contact() {
        let mut d = Contact::new(Fingers::Any, force(0.05), Debounce::NONE);
        let fired = run_detector(&mut d, PERIOD_NS, 3, |t, p| {
            set_finger_force(p, 0, 0.1, t, true);
            RUNNING
        });
        assert!(fired[0]);
        // A stress-rate contact is forgotten on reset: the quiet sensor cannot show it.
        let signal = ContactSignal::StressRate { threshold_v: 0.015 };
        let mut d = Contact::new(Fingers::Any, signal, Debounce::NONE);
        let touch = run_detector(&mut d, PERIOD_NS, 3, |t, p| {
            set_stress_rate(p, 0, [0.1; N_STRESS_STRIPS], t, true);
            RUNNING
        });
        assert!(touch[0]);
        let after = run_detector(&mut d, PERIOD_NS, 3, |t, p| {
            set_stress_rate(p, 0, [0.0; N_STRESS_STRIPS], t, true);
            RUNNING
        });
        assert_eq!(first(&after), None);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_detector() {
        use crate::form_testing::{NoVocabulary, build_detector, read};
        use deft_framework::form::Documented;
        let form: ContactForm = read("Contact(by: FingerForce(threshold: 0.1))").unwrap();
        assert_eq!((form.finger, form.debounce, form.hold), (Any, 1, 0.0));
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Any);
        assert_eq!(d.tracker().signal(), force(0.1));
        assert_eq!(d.tracker().debounce(), Debounce::NONE);
        let form: ContactForm =
            read("Contact(finger: Finger(1), by: StressRate(), debounce: 2, hold: 0.004)").unwrap();
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Finger(1));
        assert_eq!(
            d.tracker().signal(),
            ContactSignal::StressRate { threshold_v: 0.015 }
        );
        let debounce = Debounce {
            samples: 2,
            hold_ns: 4_000_000,
        };
        assert_eq!(d.tracker().debounce(), debounce);
        let built = build_detector(&form);
        assert_eq!(built.kind(), CONTACT);
        assert_eq!(built.needs(), d.needs());
        let kind = <ContactForm as EventForm<NoVocabulary>>::KIND;
        assert_eq!(kind.name(), ContactForm::DOC.name);
    }

    #[test]
    fn range_errors_are_at_their_values() {
        use crate::form_testing::{col, read_error};
        let text = "Contact(by: FingerForce(), debounce: 0)";
        let (message, at) = read_error::<ContactForm>(text);
        assert_eq!(
            message,
            "`debounce` must be at least 1\n= help: 1 fires on the first fresh sample past the threshold"
        );
        assert_eq!(at, col(text, "debounce"));
        let text = "Contact(by: FingerForce(), hold: 4000.0)";
        let (message, at) = read_error::<ContactForm>(text);
        assert_eq!(message, "`hold` must be at most 3600, got 4000");
        assert_eq!(at, col(text, "hold"));
        let text = "Contact(by: FingerForce(), hold: -1.0)";
        assert_eq!(
            read_error::<ContactForm>(text).0,
            "`hold` must not be negative, got -1"
        );
    }

    #[test]
    fn the_wrist_is_one_channel_so_the_finger_is_any() {
        use crate::form_testing::{build_errors, read};
        use deft_framework::form::Seg;
        let ok: ContactForm = read("Contact(by: WristForce())").unwrap();
        assert_eq!(
            ok.detector().unwrap().tracker().signal(),
            ContactSignal::WristForce { threshold_n: 0.5 }
        );
        let form: ContactForm = read("Contact(finger: Both, by: WristForce())").unwrap();
        let errors = build_errors(&form);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].at, [Seg::Field("finger")]);
        assert_eq!(
            errors[0].message,
            "the wrist force is one channel for the whole hand: it cannot tell the fingers apart"
        );
        assert_eq!(
            errors[0].help.as_deref(),
            Some("write `finger: Any` (or leave it out) with `WristForce`")
        );
    }
}
