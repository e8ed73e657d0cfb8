//! What a plot's sources give: one value per trace row, NaN where a row has none.

use deft_framework::Trace;

use crate::measure::localization::estimate_rad;
use crate::measure::signals::samples;
use crate::measure::time_s;
use crate::spec::Source;

/// Force below which a plotted localisation gives no estimate, N: the metrics' default
/// contact threshold, so the curve shows what `LocalizationError` rows measure.
const LOCALIZATION_MIN_FORCE_N: f64 = 0.05;

/// The source's value on every row of the trace.
pub fn values(trace: &Trace, source: &Source) -> Vec<f64> {
    let rows = trace.rows();
    match source {
        Source::Time => rows.iter().map(time_s).collect(),
        // Checked against the trace's columns when the scenario was read.
        Source::Column(name) => trace
            .numeric_column(name)
            .unwrap_or_else(|| vec![f64::NAN; rows.len()]),
        Source::Signal(channel) => samples(rows, *channel),
        Source::Localized(method) => rows
            .iter()
            .map(|row| {
                let Some(truth) = row.truth.contact_point[0] else {
                    return f64::NAN;
                };
                let radius_m = truth.surface_radius_m;
                estimate_rad(row, *method, LOCALIZATION_MIN_FORCE_N, radius_m)
                    .map_or(f64::NAN, |theta| theta * radius_m)
            })
            .collect(),
        Source::TrueContact => rows
            .iter()
            .map(|row| {
                row.truth.contact_point[0].map_or(f64::NAN, |c| c.angle_rad * c.surface_radius_m)
            })
            .collect(),
    }
}

/// The default axis label of a source.
pub fn label(source: &Source) -> String {
    match source {
        Source::Time => "time (s)".into(),
        Source::Column(name) => name.clone(),
        Source::Signal(channel) => format!("{channel:?}"),
        Source::Localized(method) => format!("{method:?} estimate (m)"),
        Source::TrueContact => "true contact location (m)".into(),
    }
}

/// `values` scaled, and shifted by the first finite value in `window` when `relative`.
pub fn transformed(values: &[f64], scale: f64, relative: bool, window: &[usize]) -> Vec<f64> {
    let origin = if relative {
        (window.iter())
            .map(|&i| values[i])
            .find(|v| v.is_finite())
            .unwrap_or(0.0)
    } else {
        0.0
    };
    values.iter().map(|v| (v - origin) * scale).collect()
}
