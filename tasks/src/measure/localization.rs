//! Localisation errors (Table 3.1, Fig 3.13): each algorithm's estimate against the
//! true contact, along the fingertip's contact surface.

use deft_framework::TraceRow;
use deft_primitives::perception::ics::ics_contact;
use deft_primitives::perception::localize::{DEFAULT_THRESHOLD_FRACTION, PeakShape, all_estimates};

use super::time_s;

/// A contact localisation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "localisation method")]
pub enum Method {
    /// Pressure centroid of the whole array (eq 3.2).
    Centroid,
    /// Centroid of the elements at ≥ 50 % of the maximum.
    Thresholded,
    /// Quadratic peak interpolation.
    Peak,
    /// Intrinsic contact sensing from the fingertip force/torque sensor (eq 3.7).
    Ics,
}

/// Root-mean-square or largest error.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "statistic")]
pub enum Statistic {
    /// Root mean square.
    Rms,
    /// Largest absolute error.
    Peak,
}

/// How errors are gathered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// Ignore the run before this time, s (the initial contact transient, as the
    /// thesis's Table 3.1 does for ICS).
    pub after_s: f64,
    /// Force below which a method gives no estimate, N (its contact threshold).
    pub min_force_n: f64,
}

/// `method`'s estimate of finger 0's contact angle on this row, rad: `None` without a
/// fresh sample, or below the method's contact threshold `min_force_n`, N. ICS needs the
/// surface radius, m (the true contact's: the fingertip's geometry, not a measurement).
pub fn estimate_rad(
    row: &TraceRow,
    method: Method,
    min_force_n: f64,
    surface_radius_m: f64,
) -> Option<f64> {
    let finger = &row.percepts.fingers[0];
    match method {
        Method::Ics => finger
            .tip_wrench
            .filter(|s| s.fresh)
            .and_then(|s| ics_contact(&s.value, surface_radius_m, min_force_n).ok())
            .map(|c| c.theta_rad),
        _ => finger.tactile.filter(|s| s.fresh).and_then(|s| {
            let all = all_estimates(
                &s.value,
                min_force_n,
                DEFAULT_THRESHOLD_FRACTION,
                PeakShape::Auto,
            );
            match method {
                Method::Centroid => all.centroid,
                Method::Thresholded => all.thresholded_centroid,
                _ => all.quadratic_peak,
            }
            .map(|e| e.object_angle_rad)
        }),
    }
}

/// Errors of `method` along the contact surface, m, one per fresh sample in the window
/// where the true contact exists and the method gives an estimate.
pub fn errors_m(rows: &[TraceRow], method: Method, window: Window) -> Vec<f64> {
    let mut out = Vec::new();
    for row in rows.iter().filter(|r| time_s(r) >= window.after_s) {
        let Some(truth) = row.truth.contact_point[0] else {
            continue;
        };
        let radius_m = truth.surface_radius_m;
        if let Some(theta) = estimate_rad(row, method, window.min_force_n, radius_m) {
            out.push((theta - truth.angle_rad) * radius_m);
        }
    }
    out
}

/// The statistic of `method`'s errors, m (NaN without estimates).
pub fn error_m(rows: &[TraceRow], method: Method, statistic: Statistic, window: Window) -> f64 {
    let e = errors_m(rows, method, window);
    if e.is_empty() {
        return f64::NAN;
    }
    match statistic {
        Statistic::Rms => (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt(),
        Statistic::Peak => e.iter().fold(0.0, |m: f64, x| m.max(x.abs())),
    }
}
