//! `SampledChannel`: sample-and-hold with latency, at a rate that does not divide the
//! physics step (30 Hz against 1 ms).

use deft_framework::{Nanos, SampleRate, SampledChannel, Stamped, hertz_to_period};

const MS: Nanos = 1_000_000;

fn rate_30hz(latency_ns: Nanos) -> SampleRate {
    let period_ns = hertz_to_period(30.0).unwrap();
    assert_eq!(period_ns, 33_333_333);
    SampleRate {
        period_ns,
        latency_ns,
    }
}

/// Steps a channel measuring the time itself every 1 ms up to `until`, reading after
/// every `read_every` steps; returns (read time, reading).
fn drive(rate: SampleRate, until: Nanos, read_every: u64) -> Vec<(Nanos, Option<Stamped<Nanos>>)> {
    let mut ch = SampledChannel::new(rate);
    let mut out = Vec::new();
    let mut now = 0;
    while now <= until {
        ch.step(now, || now);
        if (now / MS).is_multiple_of(read_every) {
            out.push((now, ch.read()));
        }
        now += MS;
    }
    out
}

/// When sample k is really taken: the first 1 ms step at or after k·period.
fn sample_time(k: u64, period_ns: Nanos) -> Nanos {
    (k * period_ns).div_ceil(MS) * MS
}

#[test]
fn thirty_hertz_with_10_ms_latency_stepped_at_1_ms() {
    let rate = rate_30hz(10 * MS);
    let reads = drive(rate, 1_000 * MS, 1);
    // Nothing has arrived before the first sample's latency has passed.
    for (now, r) in &reads[..10] {
        assert_eq!(*r, None, "at {now}");
    }
    // The first samples are taken on the millisecond grid at the first step at or past
    // k·period, with no drift: 0, 34, 67, 100 ms, …, 1000 ms for k = 30.
    assert_eq!(
        (0..4)
            .map(|k| sample_time(k, rate.period_ns) / MS)
            .collect::<Vec<_>>(),
        [0, 34, 67, 100]
    );
    assert_eq!(sample_time(30, rate.period_ns), 1_000 * MS);

    let mut fresh = Vec::new();
    for (now, r) in &reads[10..] {
        let r = r.expect("a sample is held");
        // The held sample is the latest whose latency has passed.
        let k = (0..)
            .take_while(|&k| sample_time(k, rate.period_ns) + rate.latency_ns <= *now)
            .last()
            .unwrap();
        let sampled = sample_time(k, rate.period_ns);
        assert_eq!(r.sampled_ns, sampled, "at {now}");
        assert_eq!(r.value, sampled, "the value measured when sampled");
        assert!(sampled >= k * rate.period_ns && sampled < k * rate.period_ns + MS);
        assert!(sampled.is_multiple_of(MS));
        // Fresh exactly on the step it arrives, held (not fresh) after.
        assert_eq!(r.fresh, *now == sampled + rate.latency_ns, "at {now}");
        if r.fresh {
            fresh.push(r.sampled_ns);
        }
    }
    // Samples 0..=29 arrive by 1 s (sample 29 at 967 + 10 ms), each fresh exactly once.
    let expected: Vec<Nanos> = (0..30).map(|k| sample_time(k, rate.period_ns)).collect();
    assert_eq!(fresh, expected);
}

#[test]
fn a_reader_slower_than_the_steps_sees_each_sample_fresh_once() {
    // A 10 ms control tick reading a 30 Hz channel: each sample is fresh on the first
    // read after it arrives and held on the others.
    let rate = rate_30hz(10 * MS);
    let reads = drive(rate, 2_000 * MS, 10);
    let mut last_sampled = None;
    let mut fresh = 0;
    for (now, r) in reads.iter().skip(1) {
        let r = r.unwrap();
        let new = Some(r.sampled_ns) != last_sampled;
        assert_eq!(r.fresh, new, "at {now}");
        // Delivered at most one read period ago.
        if new {
            assert!(*now - (r.sampled_ns + rate.latency_ns) < 10 * MS);
            fresh += 1;
        }
        last_sampled = Some(r.sampled_ns);
    }
    assert_eq!(fresh, 60, "60 samples arrive in (0, 2 s]");
}

#[test]
fn two_reads_in_one_tick_see_one_fresh() {
    let mut ch = SampledChannel::new(rate_30hz(0));
    ch.step(0, || 1.5);
    let a = ch.read().unwrap();
    let b = ch.read().unwrap();
    assert!(a.fresh && !b.fresh);
    assert_eq!((a.value, a.sampled_ns), (b.value, b.sampled_ns));
}

#[test]
fn latency_longer_than_the_period_loses_no_sample() {
    // 75 ms of latency keeps up to three 30 Hz samples in flight.
    let rate = rate_30hz(75 * MS);
    let reads = drive(rate, 1_000 * MS, 1);
    let fresh: Vec<(Nanos, Nanos)> = reads
        .iter()
        .filter_map(|(now, r)| r.filter(|r| r.fresh).map(|r| (*now, r.sampled_ns)))
        .collect();
    let expected: Vec<(Nanos, Nanos)> = (0..)
        .map(|k| sample_time(k, rate.period_ns))
        .take_while(|s| s + rate.latency_ns <= 1_000 * MS)
        .map(|s| (s + rate.latency_ns, s))
        .collect();
    assert_eq!(expected.len(), 28);
    assert_eq!(fresh, expected);
}

#[test]
fn reset_forgets_everything_and_samples_at_zero_again() {
    let mut ch = SampledChannel::new(rate_30hz(10 * MS));
    for now in (0..=100).map(|i| i * MS) {
        ch.step(now, || now);
    }
    assert!(ch.read().is_some());
    ch.reset();
    assert_eq!(ch.read(), None);
    ch.step(0, || 7);
    assert_eq!(ch.read(), None, "not delivered before its latency");
    for now in (1..=10).map(|i| i * MS) {
        ch.step(now, || now);
    }
    assert_eq!(
        ch.read(),
        Some(Stamped {
            value: 7,
            sampled_ns: 0,
            fresh: true
        })
    );
}
