//! Specs of events (detectors) and transition targets.

use serde::Deserialize;

use crate::check::{Check, Checker, positive};
use crate::ron_struct;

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
