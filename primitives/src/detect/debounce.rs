//! Debouncing over fresh samples: a condition must persist before a detector acts.

use deft_framework::Nanos;
use deft_framework::form::check::nanos_at;
use deft_framework::form::{FormError, Seg};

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

impl Debounce {
    /// The debounce a detector's form writes: `debounce` samples and `hold` seconds, or
    /// the field that does not fit (at it, relative to the form).
    pub fn from_form(samples: u64, hold_s: f64) -> Result<Debounce, FormError> {
        let Ok(samples) = u32::try_from(samples) else {
            return Err(
                FormError::new(format!("`debounce` is too large: {samples}"))
                    .at(&[Seg::Field("debounce")]),
            );
        };
        Ok(Debounce {
            samples,
            hold_ns: nanos_at("hold", hold_s)?,
        })
    }
}

/// `#[check(debounce_samples)]`: at least one sample, and not absurdly many.
pub(super) fn debounce_samples(name: &'static str, n: &u64) -> Result<(), FormError> {
    const MAX: u64 = 100_000;
    if *n == 0 {
        Err(FormError::new(format!("`{name}` must be at least 1"))
            .with_help("1 fires on the first fresh sample past the threshold"))
    } else if *n > MAX {
        Err(FormError::new(format!(
            "`{name}` must be at most {MAX}, got {n}"
        )))
    } else {
        Ok(())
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

    #[test]
    fn from_a_form_in_samples_and_seconds() {
        let d = Debounce::from_form(3, 0.0125).unwrap();
        assert_eq!((d.samples, d.hold_ns), (3, 12_500_000));
        let e = Debounce::from_form(u64::MAX, 0.0).unwrap_err();
        assert_eq!(e.at, [Seg::Field("debounce")]);
        let e = Debounce::from_form(1, 1e300).unwrap_err();
        assert_eq!(e.at, [Seg::Field("hold")]);
        assert_eq!(
            e.message,
            "`hold` is out of range: 1e300 s does not fit the nanosecond clock"
        );
        assert!(debounce_samples("debounce", &0).is_err());
        assert!(debounce_samples("debounce", &100_001).is_err());
        assert!(debounce_samples("debounce", &100_000).is_ok());
    }
}
