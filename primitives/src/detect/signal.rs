//! The signals contact can be sensed by, what one sample of each says, and how a file
//! chooses one.

use deft_framework::form::check::positive;
use deft_framework::form::{FormError, Seg};
use deft_framework::{Percepts, SensorKind, Stamped};

use super::FingerChoice;

/// What one sample of a contact signal says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Evidence {
    /// The signal says "in contact" (a force above its threshold; a stress-rate strip
    /// rising past +threshold).
    Touching,
    /// The signal says "not in contact" (a force at or below its threshold; a
    /// stress-rate strip falling past −threshold with none rising).
    Free,
    /// The signal says nothing about contact (a quiet stress-rate sensor: it has no DC
    /// response, so a steady contact and no contact look alike).
    Unchanged,
}

/// A signal contact is sensed by, with the threshold that counts as contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactSignal {
    /// The sum of the finger's tactile array ([`deft_framework::TactileFrame::total_force_n`])
    /// above `threshold_n`, N. Slow (25–30 Hz frames, §3.2) but sees where it touches.
    TactileSum {
        /// Force that counts as contact, N.
        threshold_n: f64,
    },
    /// Stress rate (§2.3.2): contact is made when any strip rises past +`threshold_v`
    /// and broken when one falls past −`threshold_v` (with none rising) — the loading
    /// and the unloading transient. The sensor has no DC response, so between the two
    /// the contact state is held, and a contact standing when the detector is reset is
    /// not seen (see [`super::ContactTracker::assuming_contact`]).
    StressRate {
        /// Strip output that counts as a transient, V (0.015 V in the thesis, set
        /// above the sensor's noise).
        threshold_v: f64,
    },
    /// The finger's normal-force channel (`contact_force_n`: a finger force sensor or a
    /// tactile sum, whichever the plant has, §4.2.2) above `threshold_n`, N. Signed: a
    /// normal force is compressive, so noise below zero never reads as contact.
    FingerForce {
        /// Force that counts as contact, N.
        threshold_n: f64,
    },
    /// The magnitude of the fingertip force/torque sensor's planar force
    /// `|(fx, fy)|` (normal and tangential, §3.3) above `threshold_n`, N.
    FingertipForce {
        /// Force that counts as contact, N.
        threshold_n: f64,
    },
    /// The magnitude of the wrist force above `threshold_n`, N: one channel for the
    /// whole hand, so it answers for any finger.
    WristForce {
        /// Force that counts as contact, N.
        threshold_n: f64,
    },
}

impl ContactSignal {
    /// The stress-rate contact threshold of §2.3.2, V.
    pub const THESIS_STRESS_RATE_THRESHOLD_V: f64 = 0.015;

    /// The sensor the signal comes from.
    pub fn sensor(&self) -> SensorKind {
        match self {
            ContactSignal::TactileSum { .. } => SensorKind::TactileArray,
            ContactSignal::StressRate { .. } => SensorKind::StressRate,
            ContactSignal::FingerForce { .. } => SensorKind::FingerForce,
            ContactSignal::FingertipForce { .. } => SensorKind::FingertipForceTorque,
            ContactSignal::WristForce { .. } => SensorKind::WristForce,
        }
    }

    /// How many independent channels the signal has: one per finger, or one (wrist).
    pub fn channels(&self) -> usize {
        match self {
            ContactSignal::WristForce { .. } => 1,
            _ => deft_framework::N_FINGERS,
        }
    }

    /// What the latest sample of `channel` (a finger, or 0 for the wrist) says, with
    /// its sample time and freshness; `None` if there is no sample.
    pub fn read(&self, p: &Percepts, channel: usize) -> Option<Stamped<Evidence>> {
        let finger = || p.fingers.get(channel);
        match *self {
            ContactSignal::TactileSum { threshold_n } => {
                let t = finger()?.tactile?;
                Some(above(with_value(t, t.value.total_force_n()), threshold_n))
            }
            ContactSignal::FingerForce { threshold_n } => {
                Some(above(finger()?.contact_force_n?, threshold_n))
            }
            ContactSignal::FingertipForce { threshold_n } => {
                let w = finger()?.tip_wrench?;
                let force_n = w.value.fx_n.hypot(w.value.fy_n);
                Some(above(with_value(w, force_n), threshold_n))
            }
            ContactSignal::WristForce { threshold_n } => {
                let w = p.wrist?;
                Some(above(with_value(w, w.value.force_n.norm()), threshold_n))
            }
            ContactSignal::StressRate { threshold_v } => {
                let s = finger()?.stress_rate_v?;
                let rising = s.value.iter().any(|&v| v > threshold_v);
                let falling = s.value.iter().any(|&v| v < -threshold_v);
                let evidence = match (rising, falling) {
                    (true, _) => Evidence::Touching,
                    (false, true) => Evidence::Free,
                    (false, false) => Evidence::Unchanged,
                };
                Some(with_value(s, evidence))
            }
        }
    }
}

deft_framework::form_enum! {
    /// A signal contact is sensed by, with its threshold, as a file writes it.
    SignalChoice as "contact signal" {
        TactileSum(TactileSumForm),
        StressRate(StressRateForm),
        FingerForce(FingerForceForm),
        FingertipForce(FingertipForceForm),
        WristForce(WristForceForm),
    }
}

deft_framework::form! {
    /// The sum of the finger's tactile array (every taxel's pressure × area) above
    /// `threshold`. Slow: one frame per 33–40 ms (§3.2).
    TactileSumForm as "TactileSum" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

deft_framework::form! {
    /// Stress rate (§2.3.2): contact is made when any strip rises past +`threshold`
    /// (loading) and broken when one falls past −`threshold` with none rising
    /// (unloading); in between the contact is held, as the sensor has no DC response.
    StressRateForm as "StressRate" {
        /// Strip output that counts as a transient, V (0.015 V in the thesis, set
        /// above the sensor's noise).
        #[check(positive)]
        threshold: f64 = 0.015,
    }
}

deft_framework::form! {
    /// The finger's normal force (a finger force sensor or the tactile sum, whichever
    /// the plant has, as `MakeContact` uses) above `threshold`.
    FingerForceForm as "FingerForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

deft_framework::form! {
    /// The magnitude of the fingertip force/torque sensor's planar force, normal and
    /// tangential (§3.3), above `threshold`.
    FingertipForceForm as "FingertipForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.05,
    }
}

deft_framework::form! {
    /// The magnitude of the wrist force above `threshold`: one channel for the whole
    /// hand, so it is written with `finger: Any`.
    WristForceForm as "WristForce" {
        /// Force that counts as contact, N.
        #[check(positive)]
        threshold: f64 = 0.5,
    }
}

impl From<&SignalChoice> for ContactSignal {
    fn from(choice: &SignalChoice) -> ContactSignal {
        match choice {
            SignalChoice::TactileSum(s) => ContactSignal::TactileSum {
                threshold_n: s.threshold,
            },
            SignalChoice::StressRate(s) => ContactSignal::StressRate {
                threshold_v: s.threshold,
            },
            SignalChoice::FingerForce(s) => ContactSignal::FingerForce {
                threshold_n: s.threshold,
            },
            SignalChoice::FingertipForce(s) => ContactSignal::FingertipForce {
                threshold_n: s.threshold,
            },
            SignalChoice::WristForce(s) => ContactSignal::WristForce {
                threshold_n: s.threshold,
            },
        }
    }
}

/// The wrist is one channel: "which finger" means nothing for it. The error is at the
/// form's `finger`.
pub(super) fn one_wrist_channel(finger: FingerChoice, by: &SignalChoice) -> Result<(), FormError> {
    if matches!(by, SignalChoice::WristForce(_)) && finger != FingerChoice::Any {
        return Err(FormError::new(
            "the wrist force is one channel for the whole hand: it cannot tell the fingers apart",
        )
        .with_help("write `finger: Any` (or leave it out) with `WristForce`")
        .at(&[Seg::Field("finger")]));
    }
    Ok(())
}

/// `s`'s stamp with another value.
fn with_value<T, U>(s: Stamped<T>, value: U) -> Stamped<U> {
    Stamped {
        value,
        sampled_ns: s.sampled_ns,
        fresh: s.fresh,
    }
}

/// A level signal as evidence: above the threshold is contact, at or below it is none.
fn above(s: Stamped<f64>, threshold: f64) -> Stamped<Evidence> {
    let evidence = if s.value > threshold {
        Evidence::Touching
    } else {
        Evidence::Free
    };
    with_value(s, evidence)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{col, read, read_error};

    #[test]
    fn every_signal_reads_with_its_default_threshold() {
        let cases = [
            (
                "TactileSum()",
                ContactSignal::TactileSum { threshold_n: 0.05 },
            ),
            (
                "StressRate()",
                ContactSignal::StressRate { threshold_v: 0.015 },
            ),
            (
                "FingerForce()",
                ContactSignal::FingerForce { threshold_n: 0.05 },
            ),
            (
                "FingertipForce()",
                ContactSignal::FingertipForce { threshold_n: 0.05 },
            ),
            (
                "WristForce()",
                ContactSignal::WristForce { threshold_n: 0.5 },
            ),
            (
                "FingerForce(threshold: 0.2)",
                ContactSignal::FingerForce { threshold_n: 0.2 },
            ),
        ];
        for (text, expected) in cases {
            let choice: SignalChoice = read(text).unwrap();
            assert_eq!(ContactSignal::from(&choice), expected, "{text}");
        }
    }

    #[test]
    fn a_threshold_is_positive_at_its_value() {
        let text = "StressRate(threshold: -0.015)";
        let (message, at) = read_error::<SignalChoice>(text);
        assert_eq!(message, "`threshold` must be greater than 0, got -0.015");
        assert_eq!(at, col(text, "threshold"));
    }
}
