//! Which fingers a detector watches, and how a file chooses them.

use deft_framework::N_FINGERS;
use deft_framework::form::FormError;
use deft_framework::form::check::index_below;
use serde::{Deserialize, Deserializer};

/// Which fingers a detector watches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fingers {
    /// Either finger: the event happens when it happens to at least one.
    Any,
    /// Both fingers at once (e.g. contact on both sides of the object).
    Both,
    /// One finger (0: the tool's +y finger, 1: the −y finger).
    Finger(usize),
}

impl Fingers {
    /// Whether `on(channel)` holds for the selection, over `channels` channels. A
    /// signal with one channel for the whole hand (the wrist) answers every selection
    /// with channel 0; a finger that does not exist never holds.
    pub fn holds(self, channels: usize, on: impl Fn(usize) -> bool) -> bool {
        if channels == 1 {
            return on(0);
        }
        let n = channels.min(N_FINGERS);
        match self {
            Fingers::Any => (0..n).any(on),
            Fingers::Both => (0..n).all(on),
            Fingers::Finger(i) => i < n && on(i),
        }
    }
}

/// Which fingers a contact or slip event watches, as a file writes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FingerChoice {
    /// Either finger.
    Any,
    /// Both fingers at once.
    Both,
    /// One finger (0: the +y finger, 1: the −y finger).
    Finger(u8),
}

deft_framework::form_value!(FingerChoice => "Any | Both | Finger(i)");

impl From<FingerChoice> for Fingers {
    fn from(choice: FingerChoice) -> Fingers {
        match choice {
            FingerChoice::Any => Fingers::Any,
            FingerChoice::Both => Fingers::Both,
            FingerChoice::Finger(i) => Fingers::Finger(usize::from(i)),
        }
    }
}

impl<'de> Deserialize<'de> for FingerChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        /// The choice as written, named by its user word (ron's messages name the enum),
        /// with the finger index checked as it is read, so that an error points at it.
        #[derive(Deserialize)]
        #[serde(rename = "finger")]
        enum Written {
            Any,
            Both,
            Finger(FingerIndex),
        }
        Ok(match Written::deserialize(d)? {
            Written::Any => FingerChoice::Any,
            Written::Both => FingerChoice::Both,
            Written::Finger(FingerIndex(i)) => FingerChoice::Finger(i),
        })
    }
}

/// A finger's index, checked to name a finger as it is read.
struct FingerIndex(u8);

impl<'de> Deserialize<'de> for FingerIndex {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let i = u8::deserialize(d)?;
        index_below(N_FINGERS, "finger", "fingers are 0 and 1")("finger", &i)
            .map_err(FormError::into_de)?;
        Ok(FingerIndex(i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_both_and_one() {
        let only_1 = |i: usize| i == 1;
        assert!(Fingers::Any.holds(2, only_1));
        assert!(!Fingers::Both.holds(2, only_1));
        assert!(Fingers::Both.holds(2, |_| true));
        assert!(Fingers::Finger(1).holds(2, only_1));
        assert!(!Fingers::Finger(0).holds(2, only_1));
        assert!(!Fingers::Finger(7).holds(2, |_| true));
        assert!(
            Fingers::Finger(1).holds(1, |i| i == 0),
            "one channel for all"
        );
    }

    #[test]
    fn a_file_names_fingers_0_and_1() {
        use crate::form_testing::{read, read_error};
        assert_eq!(read::<FingerChoice>("Any").unwrap(), FingerChoice::Any);
        assert_eq!(read::<FingerChoice>("Both").unwrap(), FingerChoice::Both);
        let one = read::<FingerChoice>("Finger(1)").unwrap();
        assert_eq!(Fingers::from(one), Fingers::Finger(1));
        let text = "Finger(2)";
        let (message, at) = read_error::<FingerChoice>(text);
        assert_eq!(message, "there is no finger 2: fingers are 0 and 1");
        assert_eq!(at, 8, "at the index");
        let (message, _) = read_error::<FingerChoice>("Either");
        assert!(
            message.contains("enum `finger`"),
            "named by its user word: {message}"
        );
    }
}
