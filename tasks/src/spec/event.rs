//! Specs of events (detectors) and transition targets.

use serde::Deserialize;

use crate::check::{Check, Checker, at_most, non_negative, positive};
use crate::ron_struct;

// Bare variant names, so that defaults read in `deft list` as they are written in files.
use self::FingerChoice::Any;
use self::StripChoice::All;

/// An event a phase transition or guard waits for.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum EventSpec {
    /// The phase's node reported done.
    Done,
    /// The phase's node reported failed.
    Failed,
    /// See [`AfterSpec`].
    After(AfterSpec),
    /// See [`ForceAboveSpec`].
    ForceAbove(ForceAboveSpec),
    /// See [`ContactSpec`].
    Contact(ContactSpec),
    /// See [`BreakContactSpec`].
    BreakContact(BreakContactSpec),
    /// See [`SlipSpec`].
    Slip(SlipSpec),
}

ron_struct! {
    /// Fires once `seconds` have passed since the phase was entered (as a guard: since
    /// the task started) — a timeout.
    AfterSpec as "After" {
        /// Delay, s.
        #[check(positive)]
        seconds: f64,
    }
}

ron_struct! {
    /// Fires while a sensed force is above `limit` (e.g. a guard against crushing).
    ForceAboveSpec as "ForceAbove" {
        /// The limit, N.
        #[check(positive)]
        limit: f64,
        /// Which force: `Any` (largest of every force channel), `Wrist`, `AnyFinger`,
        /// or `Finger(0)` / `Finger(1)`.
        source: ForceSourceSpec = ForceSourceSpec::Any,
    }
}

/// Which force channel `ForceAbove` watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum ForceSourceSpec {
    /// The largest of every force channel the plant has.
    Any,
    /// The wrist force's magnitude.
    Wrist,
    /// The larger finger normal force.
    AnyFinger,
    /// One finger's normal force (0: the +y finger, 1: the −y finger).
    Finger(u8),
}

impl Check for EventSpec {
    fn check(&self, c: &mut Checker) {
        match self {
            EventSpec::Done | EventSpec::Failed => {}
            EventSpec::After(s) => s.check(c),
            EventSpec::ForceAbove(s) => s.check(c),
            EventSpec::Contact(s) => {
                s.check(c);
                check_one_wrist_channel(&s.finger, &s.by, c);
            }
            EventSpec::BreakContact(s) => {
                s.check(c);
                check_one_wrist_channel(&s.finger, &s.by, c);
            }
            EventSpec::Slip(s) => {
                s.check(c);
                if let SignalChoice::WristForce(_) = s.contact {
                    c.field("contact", |c| {
                        c.error(
                            "`Slip` needs to know which finger is in contact, and the wrist force is one channel for the whole hand",
                            Some("use `FingerForce(...)`, `FingertipForce(...)`, `TactileSum(...)` or `StressRate(...)`".into()),
                        )
                    });
                }
            }
        }
    }
}

impl Check for ForceSourceSpec {
    fn check(&self, c: &mut Checker) {
        if let ForceSourceSpec::Finger(i) = self
            && usize::from(*i) >= deft_framework::N_FINGERS
        {
            c.index(0, |c| {
                c.error(format!("there is no finger {i}: fingers are 0 and 1"), None)
            });
        }
    }
}

ron_struct! {
    /// Fires while the watched finger(s) are in contact, sensed `by` one signal (§2.3):
    /// from the sample on which the signal says "touching" (after the debounce) until
    /// it says "free" again. By a force the contact is its force above the threshold;
    /// by stress rate it is made by a strip rising past +threshold (the loading
    /// transient) and held until a falling one, as that sensor has no DC response. The
    /// detector starts afresh on phase entry: a contact already standing is seen on
    /// the first fresh sample by a force, but not by stress rate.
    ContactSpec as "Contact" {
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

ron_struct! {
    /// Fires while the watched finger(s) are out of contact after having been in
    /// contact since the phase was entered: by a force, the force falling to the
    /// threshold or below; by stress rate, the unloading transient (a strip falling
    /// past −threshold with none rising) after the loading one. A finger that never
    /// touched has nothing to break.
    BreakContactSpec as "BreakContact" {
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

ron_struct! {
    /// Incipient slip (§2.4): fires while a finger in contact has a watched
    /// stress-rate strip above `threshold` in magnitude, once the contact is `settle`
    /// old. The rule: the contact transient is far larger than slip signals, so the
    /// strips are ignored while it settles (and, with `transient`, again after any
    /// later signal that large); slip shows at the contact's edges while strips out
    /// of contact stay quiet, so `strips` can restrict the test to the edge strips.
    SlipSpec as "Slip" {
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
        #[check(positive_if_some)]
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

/// Which fingers a contact or slip event watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum FingerChoice {
    /// Either finger.
    Any,
    /// Both fingers at once.
    Both,
    /// One finger (0: the +y finger, 1: the −y finger).
    Finger(u8),
}

/// A signal contact is sensed by, with its threshold.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum SignalChoice {
    /// See [`TactileSumSpec`].
    TactileSum(TactileSumSpec),
    /// See [`StressRateSpec`].
    StressRate(StressRateSpec),
    /// See [`FingerForceSpec`].
    FingerForce(FingerForceSpec),
    /// See [`FingertipForceSpec`].
    FingertipForce(FingertipForceSpec),
    /// See [`WristForceSpec`].
    WristForce(WristForceSpec),
}

ron_struct! {
    /// The sum of the finger's tactile array (every taxel's pressure × area) above
    /// `threshold`. Slow: one frame per 33–40 ms (§3.2).
    TactileSumSpec as "TactileSum" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

ron_struct! {
    /// Stress rate (§2.3.2): contact is made when any strip rises past +`threshold`
    /// (loading) and broken when one falls past −`threshold` with none rising
    /// (unloading); in between the contact is held, as the sensor has no DC response.
    StressRateSpec as "StressRate" {
        /// Strip output that counts as a transient, V (0.015 V in the thesis, set
        /// above the sensor's noise).
        #[check(positive)]
        threshold: f64 = 0.015,
    }
}

ron_struct! {
    /// The finger's normal force (a finger force sensor or the tactile sum, whichever
    /// the plant has, as `MakeContact` uses) above `threshold`.
    FingerForceSpec as "FingerForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

ron_struct! {
    /// The magnitude of the fingertip force/torque sensor's planar force, normal and
    /// tangential (§3.3), above `threshold`.
    FingertipForceSpec as "FingertipForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

ron_struct! {
    /// The magnitude of the wrist force above `threshold`: one channel for the whole
    /// hand, so it is written with `finger: Any`.
    WristForceSpec as "WristForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.5,
    }
}

/// Which stress-rate strips `Slip` watches.
#[derive(Clone, Debug, PartialEq, Eq, Deserialize)]
pub enum StripChoice {
    /// Every strip.
    All,
    /// The outermost two (0 and 3), where the edge of a centred contact lies.
    Edges,
    /// The strips listed (0 to 3, strip 0 at the most negative arc).
    Only(Vec<u8>),
}

/// `#[check(debounce_samples)]`: at least one sample, and not absurdly many.
fn debounce_samples(n: &u64, c: &mut Checker) {
    const MAX: u64 = 100_000;
    if *n == 0 {
        c.error(
            "`debounce` must be at least 1",
            Some("1 fires on the first fresh sample past the threshold".into()),
        );
    } else if *n > MAX {
        c.error(format!("`debounce` must be at most {MAX}, got {n}"), None);
    }
}

/// `#[check(duration)]`: a time span of at most an hour, s.
fn duration(x: &f64, c: &mut Checker) {
    non_negative(x, c);
    at_most(3600.0)(x, c);
}

/// `#[check(positive_if_some)]`.
fn positive_if_some(x: &Option<f64>, c: &mut Checker) {
    if let Some(x) = x {
        positive(x, c);
    }
}

/// The wrist is one channel: "which finger" means nothing for it.
fn check_one_wrist_channel(finger: &FingerChoice, by: &SignalChoice, c: &mut Checker) {
    if matches!(by, SignalChoice::WristForce(_)) && *finger != Any {
        c.field("finger", |c| {
            c.error(
                "the wrist force is one channel for the whole hand: it cannot tell the fingers apart",
                Some("write `finger: Any` (or leave it out) with `WristForce`".into()),
            )
        });
    }
}

impl Check for FingerChoice {
    fn check(&self, c: &mut Checker) {
        if let FingerChoice::Finger(i) = self
            && usize::from(*i) >= deft_framework::N_FINGERS
        {
            c.index(0, |c| {
                c.error(format!("there is no finger {i}: fingers are 0 and 1"), None)
            });
        }
    }
}

impl Check for SignalChoice {
    fn check(&self, c: &mut Checker) {
        match self {
            SignalChoice::TactileSum(s) => s.check(c),
            SignalChoice::StressRate(s) => s.check(c),
            SignalChoice::FingerForce(s) => s.check(c),
            SignalChoice::FingertipForce(s) => s.check(c),
            SignalChoice::WristForce(s) => s.check(c),
        }
    }
}

impl Check for StripChoice {
    fn check(&self, c: &mut Checker) {
        let StripChoice::Only(strips) = self else {
            return;
        };
        let n = deft_framework::N_STRESS_STRIPS;
        c.index(0, |c| {
            if strips.is_empty() {
                c.error(
                    "`Only` needs at least one strip",
                    Some("to watch every strip write `All`".into()),
                );
            }
            for (j, &strip) in strips.iter().enumerate() {
                if usize::from(strip) >= n {
                    c.index(j, |c| {
                        c.error(
                            format!("there is no strip {strip}: strips are 0 to {}", n - 1),
                            None,
                        )
                    });
                }
            }
        });
    }
}

/// Where a transition leads, as written: a phase name in quotes, or a bare identifier
/// (`Succeed` or `Fail`) that is resolved, with its spelling checked, when the task is
/// built (ron hands a bare identifier over without its name).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TargetSpec {
    /// `"name"`: a phase of the same machine.
    Phase(String),
    /// A bare identifier; see [`crate::check::Checker::identifier_here`].
    Identifier,
}

impl<'de> Deserialize<'de> for TargetSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = TargetSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a phase name in quotes, `Succeed` or `Fail`")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<TargetSpec, E> {
                Ok(TargetSpec::Phase(s.to_owned()))
            }
            fn visit_unit<E: serde::de::Error>(self) -> Result<TargetSpec, E> {
                Ok(TargetSpec::Identifier)
            }
        }
        d.deserialize_any(V)
    }
}

impl Check for TargetSpec {
    fn check(&self, _: &mut Checker) {}
}

/// `(event, target)`.
pub type TransitionSpec = (EventSpec, TargetSpec);
