//! `Contact`: a finger touched something (§2.3).

use deft_framework::{AxisSet, Detector, EventKind, Needs, Status, TickContext};

use super::{ContactSignal, ContactTracker, Debounce, Fingers};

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
        EventKind::Contact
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
}
