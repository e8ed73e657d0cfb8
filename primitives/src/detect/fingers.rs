//! Which fingers a detector watches.

use deft_framework::N_FINGERS;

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
}
