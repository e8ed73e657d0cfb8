//! Debouncing over fresh samples: a condition must persist before a detector acts.

use deft_framework::Nanos;

/// How long a condition must persist before a detector acts on it: on `samples`
/// consecutive fresh samples, *and* from the first of them to the latest for at least
/// `hold_ns` of sample time. A fresh sample on which the condition fails starts the
/// count again; held (not fresh) samples neither count nor break the run.
///
/// `samples: 1, hold_ns: 0` acts on the first sample past the threshold (the thesis's
/// contact experiment, §2.3.2); `samples: 2` suppresses a one-sample spike.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Debounce {
    /// Consecutive fresh samples the condition must hold on (0 counts as 1).
    pub samples: u32,
    /// Least sample time from the first of those samples to the latest, ns.
    pub hold_ns: Nanos,
}

impl Debounce {
    /// Act on the first fresh sample.
    pub const NONE: Debounce = Debounce {
        samples: 1,
        hold_ns: 0,
    };

    /// Act after `n` consecutive fresh samples.
    pub const fn samples(n: u32) -> Debounce {
        Debounce {
            samples: n,
            hold_ns: 0,
        }
    }
}

impl Default for Debounce {
    fn default() -> Self {
        Debounce::NONE
    }
}

/// The running count of one condition on one channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DebounceCounter {
    run: u32,
    since_ns: Nanos,
}

impl DebounceCounter {
    /// Forgets the run.
    pub fn clear(&mut self) {
        self.run = 0;
    }

    /// Feeds one fresh sample's verdict, taken at `sampled_ns`; true once the condition
    /// has held for `debounce`.
    pub fn feed(&mut self, debounce: Debounce, holds: bool, sampled_ns: Nanos) -> bool {
        if !holds {
            self.run = 0;
            return false;
        }
        if self.run == 0 {
            self.since_ns = sampled_ns;
        }
        self.run = self.run.saturating_add(1);
        self.run >= debounce.samples.max(1)
            && sampled_ns.saturating_sub(self.since_ns) >= debounce.hold_ns
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn needs_consecutive_samples_and_the_hold_time() {
        let d = Debounce {
            samples: 2,
            hold_ns: 15,
        };
        let mut c = DebounceCounter::default();
        assert!(!c.feed(d, true, 0));
        assert!(!c.feed(d, true, 10), "two samples but only 10 ns");
        assert!(c.feed(d, true, 20));
        assert!(!c.feed(d, false, 30), "a failing sample restarts the count");
        assert!(!c.feed(d, true, 40));
        assert!(!c.feed(d, true, 50));
        assert!(c.feed(d, true, 60));
    }

    #[test]
    fn zero_samples_acts_as_one() {
        let mut c = DebounceCounter::default();
        assert!(c.feed(Debounce::samples(0), true, 0));
    }
}
