//! Incipient slip (Fig 2.15): how long before gross slip each stress-rate strip spoke.

use deft_framework::TraceRow;

use super::time_s;

/// Displacement of the object from where it was when the window opened, beyond which
/// it counts as sliding (gross slip), m: a tenth of a millimetre, well above the
/// partial-slip creep of a held contact.
pub const GROSS_SLIP_M: f64 = 1e-4;

/// Rows from the first tick of phase `after_phase` on (all rows if it is empty).
fn window<'a>(rows: &'a [TraceRow], phase_names: &[String], after_phase: &str) -> &'a [TraceRow] {
    if after_phase.is_empty() {
        return rows;
    }
    let index = phase_names.iter().position(|p| p == after_phase);
    let start = rows
        .iter()
        .position(|r| r.phase.map(usize::from) == index && index.is_some())
        .unwrap_or(rows.len());
    &rows[start..]
}

/// Time of gross slip in the window: the first row whose object has moved more than
/// [`GROSS_SLIP_M`] from its position at the window's start.
pub fn gross_slip_s(rows: &[TraceRow], phase_names: &[String], after_phase: &str) -> Option<f64> {
    let rows = window(rows, phase_names, after_phase);
    let start = rows.first()?.truth.object_pose_in_base?.translation.vector;
    rows.iter()
        .find(|r| {
            r.truth
                .object_pose_in_base
                .is_some_and(|p| (p.translation.vector - start).norm() > GROSS_SLIP_M)
        })
        .map(time_s)
}

/// Per strip: how long before gross slip it first exceeded `threshold_v` in the window
/// (negative if after; NaN if never, or if there was no gross slip).
pub fn strip_leads_s(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    threshold_v: f64,
) -> [f64; 4] {
    let slip = gross_slip_s(rows, phase_names, after_phase);
    let rows = window(rows, phase_names, after_phase);
    std::array::from_fn(|strip| {
        let first = rows.iter().find(|r| {
            r.percepts.fingers[0]
                .stress_rate_v
                .is_some_and(|s| s.value[strip].abs() > threshold_v)
        });
        match (first, slip) {
            (Some(r), Some(t)) => t - time_s(r),
            _ => f64::NAN,
        }
    })
}

/// The longest lead any strip gave, s (NaN if none spoke before the slip).
pub fn best_lead_s(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    threshold_v: f64,
) -> f64 {
    strip_leads_s(rows, phase_names, after_phase, threshold_v)
        .into_iter()
        .filter(|l| l.is_finite())
        .fold(f64::NAN, f64::max)
}

/// Peak |output| of the given strips in the window, V (the strips out of contact must
/// stay quiet).
pub fn strip_peak_v(
    rows: &[TraceRow],
    phase_names: &[String],
    after_phase: &str,
    strips: &[usize],
) -> f64 {
    window(rows, phase_names, after_phase)
        .iter()
        .filter_map(|r| r.percepts.fingers[0].stress_rate_v)
        .flat_map(|s| {
            strips
                .iter()
                .filter_map(move |&i| s.value.get(i).map(|v| v.abs()))
        })
        .fold(0.0, f64::max)
}
