//! Incipient slip (Fig 2.15): how long before gross slip each stress-rate strip spoke.

use deft_framework::TraceRow;
use nalgebra::Vector3;

use super::time_s;

/// Displacement of the object from where it was when the window opened, beyond which
/// it counts as sliding (gross slip), m: a tenth of a millimetre, well above the
/// partial-slip creep of a held contact.
pub const GROSS_SLIP_M: f64 = 1e-4;

/// The slip window's measurements, taken as the run goes: from the first tick of a
/// phase (or the first tick of the run), the time of gross slip, the time each
/// stress-rate strip first exceeded a threshold, and each strip's peak |output|.
#[derive(Clone, Debug)]
pub struct SlipMeter {
    after_phase: String,
    threshold_v: f64,
    /// Whether the window has opened.
    open: bool,
    /// Where the object was at the window's first row (`None` before it, or if that
    /// row had no object: then there is no gross slip).
    start: Option<Option<Vector3<f64>>>,
    slip_s: Option<f64>,
    first_over_s: [Option<f64>; 4],
    peak_v: [f64; 4],
}

impl SlipMeter {
    /// A meter of the window from phase `after_phase` (from the run's start if empty),
    /// with strips counted as speaking above `threshold_v`.
    pub fn new(after_phase: &str, threshold_v: f64) -> SlipMeter {
        SlipMeter {
            after_phase: after_phase.to_owned(),
            threshold_v,
            open: false,
            start: None,
            slip_s: None,
            first_over_s: [None; 4],
            peak_v: [0.0; 4],
        }
    }

    /// Takes a row; `phase_names` are the trace's.
    pub fn record(&mut self, phase_names: &[String], r: &TraceRow) {
        if !self.open {
            self.open = self.after_phase.is_empty()
                || phase_names
                    .iter()
                    .position(|p| *p == self.after_phase)
                    .is_some_and(|index| r.phase.map(usize::from) == Some(index));
            if !self.open {
                return;
            }
        }
        let t = time_s(r);
        let position = r.truth.object_pose_in_base.map(|p| p.translation.vector);
        let start = *self.start.get_or_insert(position);
        if self.slip_s.is_none()
            && let (Some(start), Some(now)) = (start, position)
            && (now - start).norm() > GROSS_SLIP_M
        {
            self.slip_s = Some(t);
        }
        if let Some(s) = r.percepts.fingers[0].stress_rate_v {
            for (strip, v) in s.value.iter().enumerate().take(4) {
                if self.first_over_s[strip].is_none() && v.abs() > self.threshold_v {
                    self.first_over_s[strip] = Some(t);
                }
                self.peak_v[strip] = self.peak_v[strip].max(v.abs());
            }
        }
    }

    /// Time of gross slip: the first row whose object has moved more than
    /// [`GROSS_SLIP_M`] from its position at the window's start.
    pub fn gross_slip_s(&self) -> Option<f64> {
        self.slip_s
    }

    /// Per strip: how long before gross slip it first exceeded the threshold (negative
    /// if after; NaN if never, or if there was no gross slip).
    pub fn strip_leads_s(&self) -> [f64; 4] {
        self.first_over_s.map(|first| match (first, self.slip_s) {
            (Some(spoke), Some(slipped)) => slipped - spoke,
            _ => f64::NAN,
        })
    }

    /// The longest lead any strip gave, s (NaN if none spoke before the slip).
    pub fn best_lead_s(&self) -> f64 {
        self.strip_leads_s()
            .into_iter()
            .filter(|l| l.is_finite())
            .fold(f64::NAN, f64::max)
    }

    /// Peak |output| of the given strips in the window, V (0 without samples).
    pub fn strip_peak_v(&self, strips: &[usize]) -> f64 {
        strips
            .iter()
            .filter_map(|&i| self.peak_v.get(i).copied())
            .fold(0.0, f64::max)
    }
}

/// The meter fed whole rows.
fn over_rows(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    threshold_v: f64,
) -> SlipMeter {
    let mut meter = SlipMeter::new(after_phase, threshold_v);
    rows.iter().for_each(|r| meter.record(phase_names, r));
    meter
}

/// Time of gross slip in the window from phase `after_phase` ([`SlipMeter::gross_slip_s`]).
pub fn gross_slip_s(rows: &[TraceRow], phase_names: &[String], after_phase: &str) -> Option<f64> {
    over_rows(rows, phase_names, after_phase, f64::INFINITY).gross_slip_s()
}

/// Per strip: how long before gross slip it first exceeded `threshold_v` in the window
/// ([`SlipMeter::strip_leads_s`]).
pub fn strip_leads_s(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    threshold_v: f64,
) -> [f64; 4] {
    over_rows(rows, phase_names, after_phase, threshold_v).strip_leads_s()
}

/// The longest lead any strip gave, s (NaN if none spoke before the slip).
pub fn best_lead_s(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    threshold_v: f64,
) -> f64 {
    over_rows(rows, phase_names, after_phase, threshold_v).best_lead_s()
}

/// Peak |output| of the given strips in the window, V (the strips out of contact must
/// stay quiet).
pub fn strip_peak_v(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    strips: &[usize],
) -> f64 {
    over_rows(rows, phase_names, after_phase, f64::INFINITY).strip_peak_v(strips)
}
