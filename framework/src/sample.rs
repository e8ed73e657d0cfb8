//! Sampled sensor channels: each sensor samples at its own period, delivers each sample
//! after its latency, and holds the last delivered sample between deliveries.

use std::collections::VecDeque;

use serde::Serialize;

use crate::time::Nanos;

/// A sensed value with the simulated time at which it was sampled.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stamped<T> {
    /// The value as the sensor reported it.
    pub value: T,
    /// When the sensor took the sample (not when it was delivered).
    pub sampled_ns: Nanos,
    /// True on the first control tick that sees this sample, false while it is held.
    pub fresh: bool,
}

/// Rate and latency of one sensor channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct SampleRate {
    /// Time between samples, ns (> 0).
    pub period_ns: Nanos,
    /// Time from sampling to delivery, ns.
    pub latency_ns: Nanos,
}

/// One sensor channel's sample-and-hold with latency.
///
/// The plant calls [`SampledChannel::step`] after every physics step with a closure that
/// measures the current state; the channel decides whether a sample is due, queues it for
/// its latency, and delivers it. The queue is sized once at construction, so stepping and
/// reading never allocate.
#[derive(Clone, Debug)]
pub struct SampledChannel<T> {
    rate: SampleRate,
    next_sample_ns: Nanos,
    in_flight: VecDeque<(Nanos, T)>,
    held: Option<(Nanos, T)>,
    fresh: bool,
}

impl<T: Copy> SampledChannel<T> {
    /// A channel that takes its first sample at time 0.
    ///
    /// # Panics
    /// If `rate.period_ns` is zero (plants build their channels from validated specs).
    pub fn new(rate: SampleRate) -> Self {
        assert!(rate.period_ns > 0, "sample period must be positive");
        // Room for the samples in flight, but no more than a few thousand up front: a
        // latency of a million periods (found by the fuzzer) reserved terabytes and
        // aborted; past the cap the queue grows as the samples arrive.
        let capacity = (rate.latency_ns / rate.period_ns).min(4096) as usize + 2;
        SampledChannel {
            rate,
            next_sample_ns: 0,
            in_flight: VecDeque::with_capacity(capacity),
            held: None,
            fresh: false,
        }
    }

    /// The channel's rate.
    pub fn rate(&self) -> SampleRate {
        self.rate
    }

    /// Forgets every sample, so that the first sample is taken at time 0 again.
    pub fn reset(&mut self) {
        self.next_sample_ns = 0;
        self.in_flight.clear();
        self.held = None;
        self.fresh = false;
    }

    /// Advances the channel to `now_ns`: takes a sample if one is due (calling `measure`),
    /// and delivers every queued sample whose latency has passed.
    pub fn step(&mut self, now_ns: Nanos, measure: impl FnOnce() -> T) {
        if now_ns >= self.next_sample_ns {
            // A sample is due; physics steps need not fall on the sample grid, so the
            // sample is stamped with the time it was really taken.
            if self.in_flight.len() == self.in_flight.capacity() {
                self.in_flight.pop_front();
            }
            self.in_flight.push_back((now_ns, measure()));
            while self.next_sample_ns <= now_ns {
                self.next_sample_ns += self.rate.period_ns;
            }
        }
        while let Some(&(sampled_ns, value)) = self.in_flight.front() {
            if sampled_ns + self.rate.latency_ns > now_ns {
                break;
            }
            self.in_flight.pop_front();
            self.held = Some((sampled_ns, value));
            self.fresh = true;
        }
    }

    /// The held sample, marked fresh if it arrived since the previous read.
    pub fn read(&mut self) -> Option<Stamped<T>> {
        let fresh = std::mem::replace(&mut self.fresh, false);
        self.held.map(|(sampled_ns, value)| Stamped {
            value,
            sampled_ns,
            fresh,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_at_rate_delivers_after_latency_and_holds() {
        let mut ch = SampledChannel::new(SampleRate {
            period_ns: 10,
            latency_ns: 15,
        });
        let mut seen = Vec::new();
        for now in 0..=60 {
            ch.step(now, || now as f64);
            if let Some(s) = ch.read() {
                seen.push((now, s.value, s.sampled_ns, s.fresh));
            }
        }
        // First delivery at 15 (sampled at 0), then every 10 ns; held in between.
        assert_eq!(seen[0], (15, 0.0, 0, true));
        assert_eq!(seen[1], (16, 0.0, 0, false));
        let fresh: Vec<_> = seen.iter().filter(|s| s.3).map(|s| (s.0, s.2)).collect();
        assert_eq!(fresh, vec![(15, 0), (25, 10), (35, 20), (45, 30), (55, 40)]);
    }

    #[test]
    fn off_grid_steps_stamp_the_real_sample_time() {
        let mut ch = SampledChannel::new(SampleRate {
            period_ns: 10,
            latency_ns: 0,
        });
        for now in [0, 7, 14, 21, 28] {
            ch.step(now, || now);
        }
        let s = ch.read().unwrap();
        assert_eq!((s.value, s.sampled_ns), (21, 21));
    }
}
