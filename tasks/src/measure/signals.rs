//! Sensor signals in free motion and in contact (Fig 2.8, 2.10, 2.11).

use deft_framework::{EventKind, TraceRow};
use deft_plants::sensors::low_pass::LowPass2;

use super::in_contact;

/// A signal recorded in the trace, finger 0 unless it says otherwise.
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize)]
#[serde(rename = "signal")]
pub enum Channel {
    /// The finger force sensor (`contact_force_n`), N.
    ForceSensor,
    /// The skin accelerometer, m/s².
    Accelerometer,
    /// The skin accelerometer through a 2-pole low pass at this corner, Hz (Fig 2.11b):
    /// `AccelerometerFiltered(30.0)`.
    AccelerometerFiltered(deft_framework::form::Positive),
    /// The largest |output| of the stress-rate strips, V.
    StressRate,
    /// The true normal contact force, N.
    TrueForce,
}

/// One sample of a channel, with what decides which statistics it counts in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Its row's time, s.
    pub time_s: f64,
    /// Whether a finger truly touched something on its row.
    pub in_contact: bool,
    /// The channel's value (NaN where the plant has no such sensor).
    pub value: f64,
}

/// A channel's samples, produced row by row as a run goes: one per row, except that the
/// filtered accelerometer holds the first row's sample until the second row gives the
/// trace's rate, at which the filter runs.
#[derive(Clone, Debug)]
pub struct Sampler {
    channel: Channel,
    filter: Filter,
}

/// The state of the filtered accelerometer's filter.
#[derive(Clone, Debug)]
enum Filter {
    /// Not filtered (every channel but `AccelerometerFiltered`, and a trace whose first
    /// two rows do not give a rate).
    Raw,
    /// Waiting for the second row; the first row's raw sample and time stamp, once seen.
    Waiting(Option<(Sample, u64)>),
    /// Filtering.
    Running(LowPass2),
    /// The corner cannot be filtered at the trace's rate: every sample is NaN.
    Failed,
}

impl Sampler {
    /// A sampler of `channel`.
    pub fn new(channel: Channel) -> Sampler {
        let filter = match channel {
            Channel::AccelerometerFiltered(_) => Filter::Waiting(None),
            _ => Filter::Raw,
        };
        Sampler { channel, filter }
    }

    /// The channel's raw value on this row, NaN where the plant has no such sensor.
    fn raw(&self, r: &TraceRow) -> f64 {
        let finger = &r.percepts.fingers[0];
        match self.channel {
            Channel::ForceSensor => finger.contact_force_n.map_or(f64::NAN, |s| s.value),
            Channel::Accelerometer | Channel::AccelerometerFiltered(_) => {
                finger.skin_acceleration_m_s2.map_or(f64::NAN, |s| s.value)
            }
            Channel::StressRate => finger.stress_rate_v.map_or(f64::NAN, |s| {
                s.value.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
            }),
            Channel::TrueForce => r.truth.contact_force_n[0],
        }
    }

    /// Takes a row, handing `out` the samples it completes (none, one, or two).
    pub fn push(&mut self, r: &TraceRow, out: &mut impl FnMut(Sample)) {
        let raw = Sample {
            time_s: super::time_s(r),
            in_contact: in_contact(r),
            value: self.raw(r),
        };
        if let Filter::Waiting(first) = &mut self.filter {
            let Some((first, first_ns)) = *first else {
                *first = Some((raw, r.time_ns));
                return;
            };
            self.filter = self.start_filter(first_ns, r.time_ns);
            self.filter_into(first, out);
        }
        self.filter_into(raw, out);
    }

    /// The filter at the rate of the first two rows, stamped `first_ns` and
    /// `second_ns`.
    fn start_filter(&self, first_ns: u64, second_ns: u64) -> Filter {
        let Channel::AccelerometerFiltered(deft_framework::form::Positive(corner_hz)) =
            self.channel
        else {
            return Filter::Raw;
        };
        if second_ns <= first_ns {
            return Filter::Raw;
        }
        match LowPass2::new(corner_hz, 1e9 / (second_ns - first_ns) as f64) {
            Ok(filter) => Filter::Running(filter),
            Err(_) => Filter::Failed,
        }
    }

    fn filter_into(&mut self, mut s: Sample, out: &mut impl FnMut(Sample)) {
        match &mut self.filter {
            Filter::Running(filter) => {
                s.value = if s.value.is_finite() {
                    filter.step(s.value)
                } else {
                    f64::NAN
                };
            }
            Filter::Failed => s.value = f64::NAN,
            Filter::Raw | Filter::Waiting(_) => {}
        }
        out(s);
    }

    /// Ends the run: hands `out` a sample still held (a one-row trace's, unfiltered).
    pub fn finish(&mut self, out: &mut impl FnMut(Sample)) {
        if let Filter::Waiting(Some((first, _))) = self.filter {
            self.filter = Filter::Raw;
            out(first);
        }
    }
}

/// The channel's samples, one per row (NaN where the plant has no such sensor). The
/// filtered accelerometer is filtered at the trace's own rate.
pub fn samples(rows: &[TraceRow], channel: Channel) -> Vec<f64> {
    let mut sampler = Sampler::new(channel);
    let mut out = Vec::with_capacity(rows.len());
    let mut keep = |s: Sample| out.push(s.value);
    for r in rows {
        sampler.push(r, &mut keep);
    }
    sampler.finish(&mut keep);
    out
}

/// A statistic of a channel's signal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Statistic {
    /// Peak |signal| in free motion.
    FreeMotionPeak,
    /// RMS of the signal in free motion.
    FreeMotionRms,
    /// RMS of the signal before the rest window's end.
    RestRms,
    /// Peak |signal| in contact.
    ContactPeak,
    /// Contact peak over free-motion RMS.
    SignalToNoise,
    /// Fraction of free-motion samples at or beyond the saturation level.
    SaturatedFraction,
}

/// Which samples count as free motion, at rest, and saturated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Windows {
    /// Free motion starts this long after the run's start and after any contact ended,
    /// s (a sensor's own response to the contact, such as a filter ringing after
    /// release, is not free-motion behaviour).
    pub settle_s: f64,
    /// The rig is at rest until this time, s.
    pub rest_until_s: f64,
    /// A free-motion sample at or beyond this |value| is saturated (an A/D range).
    pub saturation_level: f64,
}

impl Windows {
    /// Free motion after `settle_s` (no rest window, no saturation level).
    pub fn settling(settle_s: f64) -> Windows {
        Windows {
            settle_s,
            rest_until_s: f64::NEG_INFINITY,
            saturation_level: f64::INFINITY,
        }
    }
}

/// Running sums of |signal| peaks and squares, in free motion, in contact and at rest,
/// fed one sample at a time: every [`Statistic`] without keeping the samples.
#[derive(Clone, Debug)]
pub struct SignalStats {
    windows: Windows,
    last_contact_s: f64,
    free: Running,
    free_saturated: usize,
    contact: Running,
    rest: Running,
}

/// Peak |x|, sum of squares and count of finite samples.
#[derive(Clone, Copy, Debug)]
struct Running {
    peak: f64,
    sum_sq: f64,
    n: usize,
}

impl Running {
    const EMPTY: Running = Running {
        peak: f64::NAN,
        sum_sq: 0.0,
        n: 0,
    };

    fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.peak = self.peak.max(v.abs());
            self.sum_sq += v * v;
            self.n += 1;
        }
    }

    fn rms(&self) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            (self.sum_sq / self.n as f64).sqrt()
        }
    }
}

impl SignalStats {
    /// Empty sums for these windows.
    pub fn new(windows: Windows) -> SignalStats {
        SignalStats {
            windows,
            last_contact_s: f64::NEG_INFINITY,
            free: Running::EMPTY,
            free_saturated: 0,
            contact: Running::EMPTY,
            rest: Running::EMPTY,
        }
    }

    /// Counts one sample.
    pub fn add(&mut self, s: Sample) {
        let w = self.windows;
        if s.time_s < w.rest_until_s {
            self.rest.add(s.value);
        }
        if s.in_contact {
            self.last_contact_s = s.time_s;
            self.contact.add(s.value);
        } else if s.time_s >= w.settle_s && s.time_s - self.last_contact_s >= w.settle_s {
            self.free.add(s.value);
            if s.value.is_finite() && s.value.abs() >= w.saturation_level * (1.0 - 1e-9) {
                self.free_saturated += 1;
            }
        }
    }

    /// The statistic of the samples counted so far (NaN without samples to take it of).
    pub fn value(&self, statistic: Statistic) -> f64 {
        match statistic {
            Statistic::FreeMotionPeak => self.free.peak,
            Statistic::FreeMotionRms => self.free.rms(),
            Statistic::RestRms => self.rest.rms(),
            Statistic::ContactPeak => self.contact.peak,
            Statistic::SignalToNoise => self.contact.peak / self.free.rms(),
            Statistic::SaturatedFraction if self.free.n == 0 => f64::NAN,
            Statistic::SaturatedFraction => self.free_saturated as f64 / self.free.n as f64,
        }
    }
}

/// A channel's statistics measured as the run goes.
#[derive(Clone, Debug)]
pub struct SignalMeter {
    sampler: Sampler,
    stats: SignalStats,
}

impl SignalMeter {
    /// A meter of `channel` in these windows.
    pub fn new(channel: Channel, windows: Windows) -> SignalMeter {
        SignalMeter {
            sampler: Sampler::new(channel),
            stats: SignalStats::new(windows),
        }
    }

    /// Takes a row.
    pub fn record(&mut self, r: &TraceRow) {
        let stats = &mut self.stats;
        self.sampler.push(r, &mut |s| stats.add(s));
    }

    /// Ends the run (counts a sample the filter still held).
    pub fn finish(&mut self) {
        let stats = &mut self.stats;
        self.sampler.finish(&mut |s| stats.add(s));
    }

    /// The statistic of the run so far (after [`SignalMeter::finish`]).
    pub fn value(&self, statistic: Statistic) -> f64 {
        self.stats.value(statistic)
    }
}

/// `statistic` of the channel over whole rows.
fn over_rows(rows: &[TraceRow], channel: Channel, windows: Windows, statistic: Statistic) -> f64 {
    let mut meter = SignalMeter::new(channel, windows);
    rows.iter().for_each(|r| meter.record(r));
    meter.finish();
    meter.value(statistic)
}

/// Peak |signal| in free motion (what the sensor reports with nothing touched).
pub fn free_motion_peak(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    let windows = Windows::settling(settle_s);
    over_rows(rows, channel, windows, Statistic::FreeMotionPeak)
}

/// RMS of the signal in free motion: its noise floor.
pub fn free_motion_rms(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    let windows = Windows::settling(settle_s);
    over_rows(rows, channel, windows, Statistic::FreeMotionRms)
}

/// RMS of the signal before `until_s`, while the rig is still at rest: the sensor's own
/// noise, without motion.
pub fn rest_rms(rows: &[TraceRow], channel: Channel, until_s: f64) -> f64 {
    let windows = Windows {
        rest_until_s: until_s,
        ..Windows::settling(0.0)
    };
    over_rows(rows, channel, windows, Statistic::RestRms)
}

/// Peak |signal| while in contact.
pub fn contact_peak(rows: &[TraceRow], channel: Channel) -> f64 {
    over_rows(
        rows,
        channel,
        Windows::settling(0.0),
        Statistic::ContactPeak,
    )
}

/// Contact signal over free-motion noise: peak in contact / RMS in free motion (the
/// noise a contact detector must see the contact through).
pub fn signal_to_noise(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    let windows = Windows::settling(settle_s);
    over_rows(rows, channel, windows, Statistic::SignalToNoise)
}

/// Fraction of free-motion samples at or beyond `level` (an A/D range).
pub fn saturated_fraction(rows: &[TraceRow], channel: Channel, level: f64, settle_s: f64) -> f64 {
    let windows = Windows {
        saturation_level: level,
        ..Windows::settling(settle_s)
    };
    over_rows(rows, channel, windows, Statistic::SaturatedFraction)
}

/// The true normal force (largest finger) on the first row where `event` fired.
pub fn true_force_at_event(rows: &[TraceRow], event: EventKind) -> f64 {
    rows.iter()
        .find(|r| r.events.contains(event))
        .map_or(f64::NAN, |r| {
            r.truth.contact_force_n.iter().copied().fold(0.0, f64::max)
        })
}
