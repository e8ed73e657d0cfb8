//! The force–displacement loop a probe draws on a held object (§5.3.2, Fig 5.4): the
//! stiffness beyond the friction dead band, the stiffness inside it, and the friction
//! that makes the loop.
//!
//! The experimenter's probe pushes the object one way until its sensor reads +F, back
//! until −F, and back to 0. Each sweep after a reversal first crosses the dead band —
//! the joints stick until the force has changed by twice the friction, and only the
//! fingertips, sensor and linkage give — and then follows the controller's stiffness.
//! The analysis fits that shape to the sweep from +F to −F (the one sweep that crosses
//! the whole loop): two straight segments of force against displacement joined at a
//! breakpoint, chosen by least squares. The steep segment's slope is the dead-band
//! stiffness, the shallow one's the measured stiffness, and the force change at the
//! breakpoint is twice the friction ("half the difference between the two force values
//! at a given position", the thesis's definition, for a loop of parallel sides).
//!
//! Displacement is the object's true position along the probe's axis (the thesis's
//! tracker, averaged over many samples); the force is the probe sensor's reading along
//! that axis.

use deft_framework::TraceRow;
use nalgebra::Vector3;

use super::time_s;

/// Which number of the loop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "loop quantity")]
pub enum LoopQuantity {
    /// The slope beyond the dead band, N/m.
    Stiffness,
    /// The slope inside the dead band, N/m.
    DeadBandStiffness,
    /// Half the loop's width in force, N.
    Friction,
}

deft_framework::form_value!(LoopQuantity => "Stiffness | DeadBandStiffness | Friction");

/// One probe reading: the compact record of a row that [`ProbeRecorder`] keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeReading {
    /// The row's time, s.
    pub time_s: f64,
    /// The probe's force on the object in the base frame, N.
    pub force_n: Vector3<f64>,
    /// The object's true position in the base frame, m (`None`: no object pose).
    pub object_position_m: Option<Vector3<f64>>,
}

/// The probe readings of a run, kept as it goes: the one metric kept per tick, since
/// the loop's axis and its sweep from +F to −F are known only at the end. A reading is
/// 7 numbers (56 bytes) where a trace row is over a kilobyte, and only rows with a probe
/// reading are kept: the §5.3.2 probe experiment lasts seconds. Like the trace's rows,
/// the readings live in a buffer sized at the start for the whole run: recording never
/// allocates, and readings beyond it (a run longer than it was sized for) are dropped.
#[derive(Clone, Debug)]
pub struct ProbeRecorder {
    readings: Vec<ProbeReading>,
}

impl ProbeRecorder {
    /// A recorder with room for `ticks` readings (so that recording allocates nothing
    /// for a run of at most that many ticks).
    pub fn with_capacity(ticks: usize) -> ProbeRecorder {
        ProbeRecorder {
            readings: Vec::with_capacity(ticks),
        }
    }

    /// Takes a row (kept if it has a probe reading).
    pub fn record(&mut self, r: &TraceRow) {
        if let Some(force_n) = r.truth.probe_force_n
            && self.readings.len() < self.readings.capacity()
        {
            self.readings.push(ProbeReading {
                time_s: time_s(r),
                force_n,
                object_position_m: r.truth.object_pose_in_base.map(|p| p.translation.vector),
            });
        }
    }

    /// The loop's quantity from the readings after `after_s`; NaN when the run has no
    /// probe or the probe never swept from +F to −F.
    pub fn probe_loop(&self, quantity: LoopQuantity, after_s: f64) -> f64 {
        fit_loop(&loop_samples(&self.readings, after_s)).map_or(f64::NAN, |fit| match quantity {
            LoopQuantity::Stiffness => fit.stiffness_n_m,
            LoopQuantity::DeadBandStiffness => fit.dead_band_stiffness_n_m,
            LoopQuantity::Friction => fit.friction_n,
        })
    }
}

/// The probe's axis in the base frame: the line of the largest probe force, pointing
/// the way the probe first pushed (so the first reversal is at the largest force).
fn probe_axis(readings: &[ProbeReading]) -> Option<Vector3<f64>> {
    let forces = || {
        readings
            .iter()
            .map(|r| r.force_n)
            .filter(|f| f.iter().all(|x| x.is_finite()))
    };
    let peak = forces().max_by(|a, b| a.norm().total_cmp(&b.norm()))?;
    if peak.norm() == 0.0 {
        return None;
    }
    let line = peak.normalize();
    let first = forces().find(|f| f.dot(&line).abs() > 0.2 * peak.norm())?;
    Some(line * first.dot(&line).signum())
}

/// (displacement, force) along the probe's axis for every reading after `after_s` that
/// has an object pose.
fn loop_samples(readings: &[ProbeReading], after_s: f64) -> Vec<(f64, f64)> {
    let Some(axis) = probe_axis(readings) else {
        return Vec::new();
    };
    let mut samples: Vec<(f64, f64)> = readings
        .iter()
        .filter(|r| r.time_s >= after_s)
        .filter_map(|r| Some((r.object_position_m?.dot(&axis), r.force_n.dot(&axis))))
        .filter(|(d, f)| d.is_finite() && f.is_finite())
        .collect();
    if let Some(&(d0, _)) = samples.first() {
        samples.iter_mut().for_each(|s| s.0 -= d0);
    }
    samples
}

/// Least-squares slope and intercept of `f` on `d`, and the sum of squared residuals.
fn line_fit(points: &[(f64, f64)]) -> Option<(f64, f64, f64)> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let (sd, sf) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (md, mf) = (sd / n, sf / n);
    let (sdd, sdf) = points.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - md).powi(2), b + (p.0 - md) * (p.1 - mf))
    });
    if sdd <= 0.0 {
        return None;
    }
    let slope = sdf / sdd;
    let intercept = mf - slope * md;
    let residual = points
        .iter()
        .map(|p| (p.1 - slope * p.0 - intercept).powi(2))
        .sum();
    Some((slope, intercept, residual))
}

/// The sweep from the largest force to the smallest: the loop's full crossing.
fn full_sweep(samples: &[(f64, f64)]) -> &[(f64, f64)] {
    let by_force = |a: &usize, b: &usize| samples[*a].1.total_cmp(&samples[*b].1);
    let (Some(top), Some(bottom)) = (
        (0..samples.len()).max_by(by_force),
        (0..samples.len()).min_by(by_force),
    ) else {
        return &[];
    };
    if top < bottom {
        &samples[top..=bottom]
    } else {
        &[]
    }
}

/// Fewest samples a segment of the two-segment fit may have.
const MIN_SEGMENT: usize = 3;

/// How much steeper than the rest the start of a sweep must be to count as a dead band:
/// below this the two segments are one line bent by noise.
const MIN_DEAD_BAND_RATIO: f64 = 1.5;

/// Least fraction of the sweep's force range each segment must span.
const MIN_SPAN: f64 = 0.05;

/// The loop's numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopFit {
    /// Slope beyond the dead band, N/m.
    pub stiffness_n_m: f64,
    /// Slope inside the dead band, N/m.
    pub dead_band_stiffness_n_m: f64,
    /// Half the loop's width in force, N.
    pub friction_n: f64,
}

/// Fits the loop to (displacement, force) samples in time order: `None` without a sweep
/// from the largest force to the smallest long enough for two segments.
pub fn fit_loop(samples: &[(f64, f64)]) -> Option<LoopFit> {
    let sweep = full_sweep(samples);
    if sweep.len() < 2 * MIN_SEGMENT {
        return None;
    }
    // The breakpoint with the least total squared residual of the two lines, each line
    // spanning a real part of the sweep's force (not a few samples at its end).
    let span = sweep[0].1 - sweep[sweep.len() - 1].1;
    let spans = |k: usize| {
        let at = sweep[k - 1].1;
        sweep[0].1 - at >= MIN_SPAN * span && at - sweep[sweep.len() - 1].1 >= MIN_SPAN * span
    };
    let (k, dead_band, beyond, _) = (MIN_SEGMENT..=sweep.len() - MIN_SEGMENT)
        .filter(|&k| spans(k))
        .filter_map(|k| {
            let (s1, _, r1) = line_fit(&sweep[..k])?;
            let (s2, _, r2) = line_fit(&sweep[k - 1..])?;
            Some((k, s1, s2, r1 + r2))
        })
        .min_by(|a, b| a.3.total_cmp(&b.3))?;
    if dead_band < MIN_DEAD_BAND_RATIO * beyond {
        // No steeper start to the sweep: the loop has no dead band (no friction) and
        // the sweep is one line.
        let (slope, ..) = line_fit(sweep)?;
        return Some(LoopFit {
            stiffness_n_m: slope,
            dead_band_stiffness_n_m: f64::NAN,
            friction_n: 0.0,
        });
    }
    Some(LoopFit {
        stiffness_n_m: beyond,
        dead_band_stiffness_n_m: dead_band,
        friction_n: 0.5 * (sweep[0].1 - sweep[k - 1].1),
    })
}

/// The loop's quantity from the probe readings of whole rows after `after_s`
/// ([`ProbeRecorder::probe_loop`]).
pub fn probe_loop(rows: &[TraceRow], quantity: LoopQuantity, after_s: f64) -> f64 {
    let mut recorder = ProbeRecorder::with_capacity(rows.len());
    rows.iter().for_each(|r| recorder.record(r));
    recorder.probe_loop(quantity, after_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quasi-static loop of a spring `k` behind Coulomb friction `c` in series with a
    /// structure of stiffness `ks`, swept +F → −F → 0 from rest at zero force.
    fn loop_points(k: f64, c: f64, ks: f64, force: f64) -> Vec<(f64, f64)> {
        let mut points = Vec::new();
        let (mut x_joint, mut f) = (0.0f64, 0.0f64);
        let mut push = |f: f64, x_joint: f64| points.push((x_joint + f / ks, f));
        for target in [force, -force, 0.0] {
            let step: f64 = if target > f { 0.001 } else { -0.001 };
            while (target - f).abs() > 1e-9 {
                f += step.clamp(-(f - target).abs(), (f - target).abs());
                // The joint moves only while the spring and friction cannot hold f.
                let spring = -k * x_joint;
                if f + spring > c {
                    x_joint = (f - c) / k;
                } else if f + spring < -c {
                    x_joint = (f + c) / k;
                }
                push(f, x_joint);
            }
        }
        points
    }

    #[test]
    fn the_two_segment_fit_recovers_stiffness_dead_band_and_friction() {
        let points = loop_points(240.0, 0.1, 2430.0, 1.0);
        assert!(full_sweep(&points).len() > 100);
        let fit = fit_loop(&points).unwrap();
        // In series with the structure the slope beyond the band is 1/(1/k + 1/ks).
        let series = 1.0 / (1.0 / 240.0 + 1.0 / 2430.0);
        assert!(
            (fit.stiffness_n_m - series).abs() < 0.01 * series,
            "{fit:?}"
        );
        assert!(
            (fit.dead_band_stiffness_n_m - 2430.0).abs() < 0.01 * 2430.0,
            "{fit:?}"
        );
        assert!((fit.friction_n - 0.1).abs() < 0.005, "{fit:?}");
    }

    #[test]
    fn a_loop_without_friction_is_one_line() {
        let fit = fit_loop(&loop_points(240.0, 0.0, 2430.0, 1.0)).unwrap();
        let series = 1.0 / (1.0 / 240.0 + 1.0 / 2430.0);
        assert!(
            (fit.stiffness_n_m - series).abs() < 0.01 * series,
            "{fit:?}"
        );
        assert_eq!(fit.friction_n, 0.0);
        assert!(fit.dead_band_stiffness_n_m.is_nan());
    }

    #[test]
    fn without_a_probe_the_loop_is_not_a_number() {
        assert!(probe_loop(&[], LoopQuantity::Stiffness, 0.0).is_nan());
    }
}
