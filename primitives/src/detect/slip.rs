//! `Slip`: incipient slip at a held contact, from the stress-rate strips (§2.4).

use deft_framework::{
    AxisSet, Detector, EventKind, N_FINGERS, N_STRESS_STRIPS, Nanos, Needs, Status, TickContext,
};

use deft_framework::form::check::{duration, nanos_at, positive, positive_if_set};
use deft_framework::form::{Builder, EventForm, FormError, Seg, Vocabulary};

use super::FingerChoice::{self, Any};
use super::StripChoice::{self, All};
use super::debounce::debounce_samples;
use super::{ContactSignal, ContactTracker, Debounce, DebounceCounter, Fingers, SignalChoice};

/// The kind of event [`Slip`] raises: a finger in contact shows incipient slip.
pub const SLIP: EventKind = EventKind::new("Slip");

deft_framework::form! {
    /// Incipient slip (§2.4): fires while a finger in contact has a watched
    /// stress-rate strip above `threshold` in magnitude, once the contact is `settle`
    /// old. The rule: the contact transient is far larger than slip signals, so the
    /// strips are ignored while it settles (and, with `transient`, again after any
    /// later signal that large); slip shows at the contact's edges while strips out
    /// of contact stay quiet, so `strips` can restrict the test to the edge strips.
    SlipForm as "Slip" {
        /// Which finger: `Any` (either slips), `Both` (both at once), or `Finger(0)` /
        /// `Finger(1)`.
        finger: FingerChoice = Any,
        /// Strip output magnitude that counts as slip, V (default: the noise-based
        /// 15 mV of §2.3.2; the sensor's noise sets how low it can go).
        #[check(positive)]
        threshold: f64 = 0.015,
        /// How the finger's contact is sensed, with its threshold (see Contact
        /// signals), e.g. `FingerForce(threshold: 0.05)`. With `StressRate(...)` a slip
        /// signal past −threshold reads as a release; a force keeps the two apart.
        contact: SignalChoice,
        /// Which strips are watched: `All`, `Edges` (the outermost two, 0 and 3), or
        /// `Only([i, ...])` (strip 0 at the most negative arc).
        strips: StripChoice = All,
        /// How long a contact must have lasted before its strips are watched, s.
        #[check(duration)]
        settle: f64 = 0.1,
        /// Strip output magnitude at or above which a signal is a contact transient
        /// (another contact, a regrasp, a knock), not slip: the settling time starts
        /// again from it, V (None: no such ceiling).
        #[check(positive_if_set)]
        transient: Option<f64> = None,
        /// Consecutive fresh sensor samples the slip signal (and the contact decision)
        /// must hold on before the event. Held samples do not count.
        #[check(debounce_samples)]
        debounce: u64 = 1,
        /// Least time from the first to the latest of those samples, s.
        #[check(duration)]
        hold: f64 = 0.0,
        /// Treat the fingers as in contact when the phase is entered (the settling
        /// time then counts from entry); for a stress-rate `contact` in a phase entered
        /// holding an object.
        assume_contact: bool = false,
    }
}

impl SlipForm {
    /// The detector the form describes, or what is wrong with it (at its field).
    pub fn detector(&self) -> Result<Slip, FormError> {
        if let SignalChoice::WristForce(_) = self.contact {
            return Err(FormError::new(
                "`Slip` needs to know which finger is in contact, and the wrist force is one channel for the whole hand",
            )
            .with_help(
                "use `FingerForce(...)`, `FingertipForce(...)`, `TactileSum(...)` or `StressRate(...)`",
            )
            .at(&[Seg::Field("contact")]));
        }
        Ok(Slip::new(
            self.finger.into(),
            self.threshold,
            (&self.contact).into(),
            Debounce::from_form(self.debounce, self.hold)?,
        )
        .with_strips(self.strips.mask())
        .with_settle_ns(nanos_at("settle", self.settle)?)
        .with_transient_v(self.transient)
        .assuming_contact(self.assume_contact))
    }
}

impl<V: Vocabulary> EventForm<V> for SlipForm {
    const KIND: EventKind = SLIP;

    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Detector>> {
        super::form::boxed(self.detector(), b)
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct FingerSlip {
    counter: DebounceCounter,
    last_transient_ns: Option<Nanos>,
    slipping: bool,
}

/// Fires while a finger in contact shows incipient slip: one of the watched stress-rate
/// strips above `threshold_v` in magnitude, once the contact has settled.
///
/// The discrimination rule, from §2.4:
/// - **In contact only.** Whether the finger is in contact comes from a separate
///   [`ContactTracker`] (by force, or by stress rate); a finger out of contact cannot
///   slip, and its strips' signals are ignored.
/// - **After the contact transient.** Making contact drives the strips far harder
///   (≈ 100 mV, §2.3.2) than slip does, so the strips are not looked at until the
///   contact is `settle_ns` old. With `transient_v` set, any strip reaching it later is
///   taken for another contact transient (the second finger arriving, a regrasp, a
///   knock), not slip, and the settling time starts again from it.
/// - **Where the contact slips.** Incipient slip shows at the edges of the contact,
///   while strips out of contact stay quiet (Fig 2.15); `strips` restricts the test to
///   some strips (e.g. [`EDGE_STRIPS`](super::EDGE_STRIPS)) so that vibration elsewhere is not taken for
///   slip.
/// - Slip vibrations are bipolar, so the test is on |V|; the condition must hold for the
///   debounce (which the contact decision uses too).
///
/// With stress rate as the contact signal, a slip signal past −(contact threshold) reads
/// as a release; a force signal for contact keeps the two apart.
#[derive(Clone, Copy, Debug)]
pub struct Slip {
    /// The fingers watched (`Any`: either slips; `Both`: both at once).
    pub fingers: Fingers,
    /// Strip output magnitude that counts as slip, V.
    pub threshold_v: f64,
    /// Which strips are watched.
    pub strips: [bool; N_STRESS_STRIPS],
    /// How long a contact must have lasted before its strips are watched, ns.
    pub settle_ns: Nanos,
    /// Strip output magnitude at or above which a signal is a contact transient, not
    /// slip, V (`None`: no such ceiling).
    pub transient_v: Option<f64>,
    debounce: Debounce,
    contact: ContactTracker,
    state: [FingerSlip; N_FINGERS],
}

impl Slip {
    /// Default settling time after contact, ns: 0.1 s, longer than the 30 Hz-filtered
    /// strips' loading transient.
    pub const DEFAULT_SETTLE_NS: Nanos = 100_000_000;

    /// Slip of `fingers` above `threshold_v` on every strip, in contact by `contact`,
    /// settling for [`Slip::DEFAULT_SETTLE_NS`], after `debounce`.
    pub fn new(
        fingers: Fingers,
        threshold_v: f64,
        contact: ContactSignal,
        debounce: Debounce,
    ) -> Self {
        Slip {
            fingers,
            threshold_v,
            strips: [true; N_STRESS_STRIPS],
            settle_ns: Self::DEFAULT_SETTLE_NS,
            transient_v: None,
            debounce,
            contact: ContactTracker::new(contact, debounce),
            state: [FingerSlip::default(); N_FINGERS],
        }
    }

    /// Watch only the strips marked true.
    pub fn with_strips(mut self, strips: [bool; N_STRESS_STRIPS]) -> Self {
        self.strips = strips;
        self
    }

    /// Set the settling time after contact, ns.
    pub fn with_settle_ns(mut self, settle_ns: Nanos) -> Self {
        self.settle_ns = settle_ns;
        self
    }

    /// Set the contact-transient ceiling, V.
    pub fn with_transient_v(mut self, transient_v: Option<f64>) -> Self {
        self.transient_v = transient_v;
        self
    }

    /// Treat the fingers as in contact from phase entry (see
    /// [`ContactTracker::assuming_contact`]); the settling time then counts from entry.
    pub fn assuming_contact(mut self, yes: bool) -> Self {
        self.contact = self.contact.assuming_contact(yes);
        self
    }

    fn update_finger(&mut self, i: usize, ctx: &TickContext) {
        let s = &mut self.state[i];
        let Some(contact_ns) = self.contact.contact_since_ns(i) else {
            s.slipping = false;
            s.counter.clear();
            return;
        };
        let Some(sample) = ctx.percepts.fingers[i].stress_rate_v.filter(|v| v.fresh) else {
            return;
        };
        let t = sample.sampled_ns;
        let is_transient = self
            .transient_v
            .is_some_and(|cap| sample.value.iter().any(|v| v.abs() >= cap));
        if is_transient {
            s.last_transient_ns = Some(t);
        }
        let quiet_from = contact_ns.max(s.last_transient_ns.unwrap_or(0));
        let settled = t >= quiet_from.saturating_add(self.settle_ns);
        let signal = sample
            .value
            .iter()
            .zip(self.strips)
            .any(|(v, watched)| watched && v.abs() > self.threshold_v);
        s.slipping = s.counter.feed(self.debounce, settled && signal, t);
    }
}

impl Detector for Slip {
    fn kind(&self) -> EventKind {
        SLIP
    }

    fn needs(&self) -> Needs {
        Needs::new(
            AxisSet::EMPTY,
            &[
                deft_framework::SensorKind::StressRate,
                self.contact.signal().sensor(),
            ],
        )
    }

    fn reset(&mut self, ctx: &TickContext) {
        self.contact.reset(ctx.now_ns);
        self.state = [FingerSlip::default(); N_FINGERS];
    }

    fn detect(&mut self, ctx: &TickContext, _: Status) -> bool {
        self.contact.update(ctx.percepts);
        for i in 0..N_FINGERS {
            self.update_finger(i, ctx);
        }
        let state = &self.state;
        self.fingers.holds(N_FINGERS, |i| state[i].slipping)
    }
}

#[cfg(test)]
mod tests {
    use super::super::EDGE_STRIPS;
    use super::super::script::*;
    use super::*;
    use deft_framework::{Percepts, SensorKind, run_detector};

    const FORCE: ContactSignal = ContactSignal::FingerForce { threshold_n: 0.05 };
    /// 50 ms at the 2 ms script period.
    const SETTLE_TICKS: u64 = 25;

    /// Finger 0 grasps from tick 5: a large contact transient on every strip over ticks
    /// 5–15, then `slip` (tick, strip, volts) signals.
    fn grasp_then(
        slip: &'static [(u64, usize, f64)],
    ) -> impl FnMut(Nanos, &mut Percepts) -> Status {
        move |t, p| {
            let n = tick(t);
            set_finger_force(p, 0, if n >= 5 { 1.0 } else { 0.0 }, t, true);
            let mut v = [0.002; N_STRESS_STRIPS];
            if (5..=15).contains(&n) {
                v = [0.06, 0.1, 0.1, 0.06];
            }
            for &(at, strip, volts) in slip {
                if at == n {
                    v[strip] = volts;
                }
            }
            set_stress_rate(p, 0, v, t, true);
            RUNNING
        }
    }

    fn slip(strips: [bool; N_STRESS_STRIPS]) -> Slip {
        Slip::new(Fingers::Any, 0.01, FORCE, Debounce::NONE)
            .with_strips(strips)
            .with_settle_ns(SETTLE_TICKS * PERIOD_NS)
    }

    #[test]
    fn ignores_the_contact_transient_and_fires_on_a_later_edge_strip_signal() {
        // A centre strip stirs at 40, an edge strip at 50.
        let events = &[(40, 1, 0.02), (50, 3, -0.02)];
        let mut edges = slip(EDGE_STRIPS);
        let fired = run_detector(&mut edges, PERIOD_NS, 60, grasp_then(events));
        assert_eq!(first(&fired), Some(50));
        assert!(!fired[51], "fires while the strip signals, not after");
        let mut all = slip([true; N_STRESS_STRIPS]);
        let fired = run_detector(&mut all, PERIOD_NS, 60, grasp_then(events));
        assert_eq!(first(&fired), Some(40), "every strip watched");
    }

    #[test]
    fn settles_for_the_settling_time_after_contact() {
        // Strip 0 signals on each tick 20..40; contact at 5 + 25 ticks settles at 30.
        static EVENTS: [(u64, usize, f64); 20] = {
            let mut e = [(0, 0, 0.0); 20];
            let mut i = 0;
            while i < 20 {
                e[i] = (20 + i as u64, 0, 0.03);
                i += 1;
            }
            e
        };
        let mut d = slip(EDGE_STRIPS);
        let fired = run_detector(&mut d, PERIOD_NS, 45, grasp_then(&EVENTS));
        assert_eq!(first(&fired), Some(5 + SETTLE_TICKS as usize));
    }

    #[test]
    fn below_threshold_or_out_of_contact_never_fires() {
        let mut d = slip([true; N_STRESS_STRIPS]);
        let fired = run_detector(&mut d, PERIOD_NS, 80, grasp_then(&[(50, 0, 0.009)]));
        assert_eq!(first(&fired), None);
        // Strips stirring with no contact: not slip.
        let mut d = slip([true; N_STRESS_STRIPS]);
        let fired = run_detector(&mut d, PERIOD_NS, 80, |t, p| {
            set_finger_force(p, 0, 0.0, t, true);
            set_stress_rate(p, 0, [0.05; N_STRESS_STRIPS], t, true);
            RUNNING
        });
        assert_eq!(first(&fired), None);
    }

    #[test]
    fn debounce_suppresses_a_one_sample_spike() {
        let mut d = Slip::new(Fingers::Any, 0.01, FORCE, Debounce::samples(2))
            .with_settle_ns(SETTLE_TICKS * PERIOD_NS);
        let events = &[(40, 0, 0.03), (50, 0, 0.03), (51, 0, -0.03)];
        let fired = run_detector(&mut d, PERIOD_NS, 60, grasp_then(events));
        assert_eq!(first(&fired), Some(51));
    }

    #[test]
    fn a_later_transient_restarts_the_settling_time() {
        let mut d = slip([true; N_STRESS_STRIPS]).with_transient_v(Some(0.05));
        // A knock at 40 (0.08 V ≥ 0.05): not slip, and the strips settle again until 65.
        let events = &[(40, 2, 0.08), (50, 0, 0.03), (70, 0, 0.03)];
        let fired = run_detector(&mut d, PERIOD_NS, 80, grasp_then(events));
        assert_eq!(first(&fired), Some(70));
    }

    #[test]
    fn per_finger() {
        let mut d = Slip::new(Fingers::Finger(1), 0.01, FORCE, Debounce::NONE)
            .with_settle_ns(SETTLE_TICKS * PERIOD_NS);
        let fired = run_detector(&mut d, PERIOD_NS, 60, grasp_then(&[(50, 0, 0.03)]));
        assert_eq!(first(&fired), None, "finger 0 slipped, finger 1 is watched");
    }

    #[test]
    fn in_contact_by_stress_rate() {
        let contact = ContactSignal::StressRate { threshold_v: 0.015 };
        let mut d = Slip::new(Fingers::Any, 0.005, contact, Debounce::NONE)
            .with_settle_ns(SETTLE_TICKS * PERIOD_NS);
        let needs = d.needs().sensors;
        assert!(needs.contains(SensorKind::StressRate));
        assert!(!needs.contains(SensorKind::FingerForce));
        // Loading transient at 5–8 makes contact; a small vibration at 50 is slip.
        let fired = run_detector(&mut d, PERIOD_NS, 60, |t, p| {
            let mut v = [0.0; N_STRESS_STRIPS];
            match tick(t) {
                5..=8 => v = [0.1; N_STRESS_STRIPS],
                50 => v[3] = -0.008,
                _ => {}
            }
            set_stress_rate(p, 0, v, t, true);
            RUNNING
        });
        assert_eq!(first(&fired), Some(50));
    }

    #[test]
    fn needs_stress_rate_and_the_contact_sensor() {
        let d = slip(EDGE_STRIPS);
        let needs: Vec<_> = d.needs().sensors.iter().collect();
        assert_eq!(needs, [SensorKind::FingerForce, SensorKind::StressRate]);
    }

    #[test]
    fn the_form_fills_its_defaults_and_builds_the_detector() {
        use crate::form_testing::{NoVocabulary, build_detector, read};
        use deft_framework::form::Documented;
        let form: SlipForm = read("Slip(contact: FingerForce())").unwrap();
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Any);
        assert_eq!(d.threshold_v, 0.015);
        assert_eq!(d.strips, [true; N_STRESS_STRIPS]);
        assert_eq!(d.settle_ns, Slip::DEFAULT_SETTLE_NS);
        assert_eq!(d.transient_v, None);
        assert_eq!(d.debounce, Debounce::NONE);
        assert_eq!(d.contact.signal(), FORCE);
        assert!(!d.contact.assumes_contact());
        let form: SlipForm = read(
            "Slip(finger: Finger(1), threshold: 0.01, contact: StressRate(), strips: Edges, \
             settle: 0.05, transient: 0.05, debounce: 2, hold: 0.002, assume_contact: true)",
        )
        .unwrap();
        let d = form.detector().unwrap();
        assert_eq!(d.fingers, Fingers::Finger(1));
        assert_eq!(d.threshold_v, 0.01);
        assert_eq!(d.strips, EDGE_STRIPS);
        assert_eq!(d.settle_ns, 50_000_000);
        assert_eq!(d.transient_v, Some(0.05));
        let debounce = Debounce {
            samples: 2,
            hold_ns: 2_000_000,
        };
        assert_eq!((d.debounce, d.contact.debounce()), (debounce, debounce));
        assert!(d.contact.assumes_contact());
        let built = build_detector(&form);
        assert_eq!(built.kind(), SLIP);
        assert_eq!(built.needs(), d.needs());
        let kind = <SlipForm as EventForm<NoVocabulary>>::KIND;
        assert_eq!(kind.name(), SlipForm::DOC.name);
    }

    #[test]
    fn range_errors_are_at_their_values() {
        use crate::form_testing::{col, read_error};
        let text = "Slip(contact: FingerForce(), settle: 7200.0)";
        let (message, at) = read_error::<SlipForm>(text);
        assert_eq!(message, "`settle` must be at most 3600, got 7200");
        assert_eq!(at, col(text, "settle"));
        let text = "Slip(contact: FingerForce(), transient: 0.0)";
        let (message, at) = read_error::<SlipForm>(text);
        assert_eq!(message, "`transient` must be greater than 0, got 0");
        assert_eq!(at, col(text, "transient"));
        let text = "Slip(contact: FingerForce(), strips: Only([1, 9]))";
        let (message, at) = read_error::<SlipForm>(text);
        assert_eq!(message, "there is no strip 9: strips are 0 to 3");
        assert_eq!(at, col(text, "strips") + "Only([1, ".len());
    }

    #[test]
    fn the_contact_is_not_the_wrist() {
        use crate::form_testing::{build_errors, read};
        let form: SlipForm = read("Slip(contact: WristForce())").unwrap();
        let errors = build_errors(&form);
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].at, [Seg::Field("contact")]);
        assert_eq!(
            errors[0].message,
            "`Slip` needs to know which finger is in contact, and the wrist force is one channel for the whole hand"
        );
        assert_eq!(
            errors[0].help.as_deref(),
            Some(
                "use `FingerForce(...)`, `FingertipForce(...)`, `TactileSum(...)` or `StressRate(...)`"
            )
        );
    }
}
