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

/// The channel's samples, one per row (NaN where the plant has no such sensor). The
/// filtered accelerometer is filtered at the trace's own rate.
pub fn samples(rows: &[TraceRow], channel: Channel) -> Vec<f64> {
    let finger = |r: &TraceRow| r.percepts.fingers[0];
    match channel {
        Channel::ForceSensor => rows
            .iter()
            .map(|r| finger(r).contact_force_n.map_or(f64::NAN, |s| s.value))
            .collect(),
        Channel::Accelerometer => rows
            .iter()
            .map(|r| {
                finger(r)
                    .skin_acceleration_m_s2
                    .map_or(f64::NAN, |s| s.value)
            })
            .collect(),
        Channel::StressRate => rows
            .iter()
            .map(|r| {
                finger(r).stress_rate_v.map_or(f64::NAN, |s| {
                    s.value.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
                })
            })
            .collect(),
        Channel::TrueForce => rows.iter().map(|r| r.truth.contact_force_n[0]).collect(),
        Channel::AccelerometerFiltered(deft_framework::form::Positive(corner_hz)) => {
            let raw = samples(rows, Channel::Accelerometer);
            let rate_hz = match rows {
                [a, b, ..] if b.time_ns > a.time_ns => 1e9 / (b.time_ns - a.time_ns) as f64,
                _ => return raw,
            };
            match LowPass2::new(corner_hz, rate_hz) {
                Ok(mut filter) => raw
                    .iter()
                    .map(|&x| {
                        if x.is_finite() {
                            filter.step(x)
                        } else {
                            f64::NAN
                        }
                    })
                    .collect(),
                Err(_) => vec![f64::NAN; raw.len()],
            }
        }
    }
}

fn peak(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(
        f64::NAN,
        |m, v| if v.is_finite() { m.max(v.abs()) } else { m },
    )
}

fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values
        .filter(|v| v.is_finite())
        .fold((0.0, 0usize), |(s, n), v| (s + v * v, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        (sum / n as f64).sqrt()
    }
}

/// Which rows are free motion: not in contact, after the first `settle_s` of the run and
/// at least `settle_s` after any contact ended (a sensor's own response to the contact,
/// such as a filter ringing after release, is not free-motion behaviour).
fn free_rows(rows: &[TraceRow], settle_s: f64) -> Vec<bool> {
    let mut last_contact_s = f64::NEG_INFINITY;
    rows.iter()
        .map(|r| {
            let t = super::time_s(r);
            if in_contact(r) {
                last_contact_s = t;
                return false;
            }
            t >= settle_s && t - last_contact_s >= settle_s
        })
        .collect()
}

/// The channel's samples on the free-motion rows.
fn free_samples(rows: &[TraceRow], channel: Channel, settle_s: f64) -> impl Iterator<Item = f64> {
    samples(rows, channel)
        .into_iter()
        .zip(free_rows(rows, settle_s))
        .filter(|(_, free)| *free)
        .map(|(v, _)| v)
}

/// Peak |signal| in free motion (what the sensor reports with nothing touched).
pub fn free_motion_peak(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    peak(free_samples(rows, channel, settle_s))
}

/// RMS of the signal in free motion: its noise floor.
pub fn free_motion_rms(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    rms(free_samples(rows, channel, settle_s))
}

/// RMS of the signal before `until_s`, while the rig is still at rest: the sensor's own
/// noise, without motion.
pub fn rest_rms(rows: &[TraceRow], channel: Channel, until_s: f64) -> f64 {
    let s = samples(rows, channel);
    rms(rows
        .iter()
        .zip(s)
        .filter(|(r, _)| super::time_s(r) < until_s)
        .map(|(_, v)| v))
}

/// Peak |signal| while in contact.
pub fn contact_peak(rows: &[TraceRow], channel: Channel) -> f64 {
    let s = samples(rows, channel);
    peak(
        rows.iter()
            .zip(&s)
            .filter(|(r, _)| in_contact(r))
            .map(|(_, &v)| v),
    )
}

/// Contact signal over free-motion noise: peak in contact / RMS in free motion (the
/// noise a contact detector must see the contact through).
pub fn signal_to_noise(rows: &[TraceRow], channel: Channel, settle_s: f64) -> f64 {
    contact_peak(rows, channel) / free_motion_rms(rows, channel, settle_s)
}

/// Fraction of free-motion samples at or beyond `level` (an A/D range).
pub fn saturated_fraction(rows: &[TraceRow], channel: Channel, level: f64, settle_s: f64) -> f64 {
    let free: Vec<f64> = free_samples(rows, channel, settle_s)
        .filter(|v| v.is_finite())
        .collect();
    if free.is_empty() {
        return f64::NAN;
    }
    free.iter()
        .filter(|v| v.abs() >= level * (1.0 - 1e-9))
        .count() as f64
        / free.len() as f64
}

/// The true normal force (largest finger) on the first row where `event` fired.
pub fn true_force_at_event(rows: &[TraceRow], event: EventKind) -> f64 {
    rows.iter()
        .find(|r| r.events.contains(event))
        .map_or(f64::NAN, |r| {
            r.truth.contact_force_n.iter().copied().fold(0.0, f64::max)
        })
}
