//! Detectors that turn percepts into events: contact, break of contact and incipient
//! slip (§2.3–2.4), and from vision the servo's settling ([`VisionSettled`], the
//! hand-over of §4.3.3) and a feature's occlusion ([`Occluded`]), for the phase
//! machine's transitions and guards.
//!
//! Every detector here is a *level* detector, like the framework's `ForceAbove`: it
//! answers "is the event's condition true now?" on every tick, and the phase machine
//! takes the transition on the first tick it is. Each keeps a small per-finger state
//! machine, so it can say "in contact" even for a signal that has no DC response:
//!
//! - [`ContactTracker`] decides, per finger, whether the finger is in contact from one
//!   [`ContactSignal`] (tactile sum, stress rate, finger force, fingertip force, wrist
//!   force), with [`Debounce`] both ways.
//! - [`Contact`] fires while the chosen [`Fingers`] are in contact; [`BreakContact`]
//!   while they are out of contact *after having been in contact* (since the phase was
//!   entered, or assumed at entry); [`Slip`] while a stress-rate strip of a finger that
//!   has been in contact for a settling time signals above the slip threshold.
//!
//! Debouncing counts *fresh* samples only ([`deft_framework::Stamped::fresh`]): a
//! sensor's held sample is one observation, however many control ticks see it, so a
//! 25 Hz tactile frame is not counted five times by a 125 Hz loop.
//!
//! `reset` (phase entry) forgets everything: a detector knows only what it has seen
//! since its phase was entered. Detection allocates nothing.
//!
//! Stress-rate sign convention: a strip's output is positive while the compressive
//! stress over it grows (loading, making contact) and negative while it falls
//! (unloading, releasing), as the PVDF charge amplifier of §2.2.3 reports it.
//!
//! Each detector declares its file form next to it ([`ContactForm`],
//! [`BreakContactForm`], [`SlipForm`], with the choices they share: [`FingerChoice`],
//! [`SignalChoice`] and its signal forms, [`StripChoice`]) and the [`EventKind`] it
//! raises ([`CONTACT`], [`BREAK_CONTACT`], [`SLIP`]). A value's own range is checked
//! while it is read; what needs two fields (the wrist is one channel) when it is built.
//!
//! [`EventKind`]: deft_framework::EventKind

mod break_contact;
mod contact;
mod debounce;
mod fingers;
mod force_settled;
mod form;
mod occluded;
mod signal;
mod slip;
mod strips;
mod tracker;
mod vision_settled;

pub use break_contact::{BREAK_CONTACT, BreakContact, BreakContactForm};
pub use contact::{CONTACT, Contact, ContactForm};
pub use debounce::{Debounce, DebounceCounter};
pub use fingers::{FingerChoice, Fingers};
pub use force_settled::{FORCE_SETTLED, ForceSettled, ForceSettledForm};
pub use occluded::{OCCLUDED, Occluded, OccludedForm};
pub use signal::{
    ContactSignal, Evidence, FingerForceForm, FingertipForceForm, SignalChoice, StressRateForm,
    TactileSumForm, WristForceForm,
};
pub use slip::{SLIP, Slip, SlipForm};
pub use strips::{EDGE_STRIPS, StripChoice};
pub use tracker::ContactTracker;
pub use vision_settled::{MAX_WINDOW_FRAMES, VISION_SETTLED, VisionSettled, VisionSettledForm};

#[cfg(test)]
mod script;
