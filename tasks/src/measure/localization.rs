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

/// `method`'s errors along the contact surface, gathered as the run goes: one per fresh
/// sample in the window where the true contact exists and the method gives an estimate.
#[derive(Clone, Copy, Debug)]
pub struct ErrorMeter {
    method: Method,
    window: Window,
    sum_sq_m2: f64,
    peak_m: f64,
    n: usize,
}

impl ErrorMeter {
    /// A meter of `method`'s errors in `window`.
    pub fn new(method: Method, window: Window) -> ErrorMeter {
        ErrorMeter {
            method,
            window,
            sum_sq_m2: 0.0,
            peak_m: 0.0,
            n: 0,
        }
    }

    /// Takes a row.
    pub fn record(&mut self, row: &TraceRow) {
        if time_s(row) < self.window.after_s {
            return;
        }
        let Some(truth) = row.truth.contact_point[0] else {
            return;
        };
        let radius_m = truth.surface_radius_m;
        if let Some(theta) = estimate_rad(row, self.method, self.window.min_force_n, radius_m) {
            let error_m = (theta - truth.angle_rad) * radius_m;
            self.sum_sq_m2 += error_m * error_m;
            self.peak_m = self.peak_m.max(error_m.abs());
            self.n += 1;
        }
    }

    /// The statistic of the errors so far, m (NaN without estimates).
    pub fn value(&self, statistic: Statistic) -> f64 {
        if self.n == 0 {
            return f64::NAN;
        }
        match statistic {
            Statistic::Rms => (self.sum_sq_m2 / self.n as f64).sqrt(),
            Statistic::Peak => self.peak_m,
        }
    }
}

/// The statistic of `method`'s errors over whole rows, m (NaN without estimates).
pub fn error_m(rows: &[TraceRow], method: Method, statistic: Statistic, window: Window) -> f64 {
    let mut meter = ErrorMeter::new(method, window);
    rows.iter().for_each(|r| meter.record(r));
    meter.value(statistic)
}
