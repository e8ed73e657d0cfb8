//! The orientation calibration of §4.3.2: "Calibration from contact centroid to object
//! orientation angle was achieved using an instrumented object and an optical tracker
//! ... Four hundred orientation angles from the optical tracker and the centroid data
//! was fitted using a least squares approach with a standard deviation of 0.51 degrees."
//!
//! deft's optical tracker is the ground truth: on every row where a finger's array
//! delivers a fresh frame that locates a contact, the meter pairs the contact pressure
//! centroid's arc α on that array (m, the thresholded centroid the reorient primitives
//! use, [`deft_primitives::reorient`]) with the true angle of the tool to the object
//! (degrees, the angle of [`crate::spec::MetricSpec::FinalToolToObjectAngle`], from the
//! true tool pose, backlash included). It fits `angle = a + b·α` by least squares and
//! reports the residual standard deviation, degrees: what a user of the calibrated
//! sensor would see as the spread of the angle read from the centroid.
//!
//! The pairing is the row's: the frame was scanned one scan period before the row (the
//! array's latency), so a tool turning at ω adds up to ω × latency of lag, as the
//! thesis's tracker, sampled independently of the array, would have. A calibration
//! moves slowly for this reason. Running sums only: nothing is kept per row.

use deft_framework::{N_FINGERS, TraceRow};
use deft_primitives::perception::localize::{DEFAULT_THRESHOLD_FRACTION, PeakShape, all_estimates};

use super::angle::tool_to_object_angle_deg;
use super::window::PhaseWindow;
use crate::spec::AngleCalibrationSpec;

/// The calibration's pairs as running sums, and the window they are taken in.
#[derive(Clone, Debug)]
pub struct CalibrationMeter {
    window: PhaseWindow,
    min_force_n: f64,
    /// Pairs so far.
    n: f64,
    /// Σα, Σθ (θ the true angle, degrees), Σα², Σαθ, Σθ², with α in mm (a scale that
    /// keeps the sums near 1).
    sums: [f64; 5],
}

impl CalibrationMeter {
    /// A meter of `spec`, before the run.
    pub fn new(spec: &AngleCalibrationSpec) -> CalibrationMeter {
        CalibrationMeter {
            window: PhaseWindow::new(&spec.window()),
            min_force_n: spec.min_force,
            n: 0.0,
            sums: [0.0; 5],
        }
    }

    /// Takes a row, the next of the run (`phase_names` are the trace's).
    pub fn record(&mut self, phase_names: &[String], row: &TraceRow) {
        if !self.window.contains(phase_names, row) {
            return;
        }
        let truth_deg = tool_to_object_angle_deg(&row.truth);
        if !truth_deg.is_finite() {
            return;
        }
        for finger in 0..N_FINGERS {
            // Only a finger that truly touches: a noise blob on an unloaded array is no
            // calibration point (the thesis's object was in contact throughout).
            if row.truth.contact_force_n[finger] <= 0.0 {
                continue;
            }
            let Some(arc_mm) = self.centroid_arc_mm(row, finger) else {
                continue;
            };
            self.add(arc_mm, truth_deg);
        }
    }

    /// The thresholded centroid's arc on `finger`'s fresh frame, mm, if it locates a
    /// contact of at least the meter's force.
    fn centroid_arc_mm(&self, row: &TraceRow, finger: usize) -> Option<f64> {
        let frame = row.percepts.fingers[finger].tactile.filter(|s| s.fresh)?;
        let all = all_estimates(
            &frame.value,
            self.min_force_n,
            DEFAULT_THRESHOLD_FRACTION,
            PeakShape::Auto,
        );
        let e = all.thresholded_centroid?;
        let arc_mm = e.object_angle_rad * frame.value.radius_m * 1000.0;
        arc_mm.is_finite().then_some(arc_mm)
    }

    /// Adds one pair: the centroid's arc, mm, and the true angle, degrees.
    pub fn add(&mut self, arc_mm: f64, truth_deg: f64) {
        self.n += 1.0;
        let s = &mut self.sums;
        s[0] += arc_mm;
        s[1] += truth_deg;
        s[2] += arc_mm * arc_mm;
        s[3] += arc_mm * truth_deg;
        s[4] += truth_deg * truth_deg;
    }

    /// How many pairs were fitted.
    pub fn pairs(&self) -> usize {
        self.n as usize
    }

    /// The least-squares line `angle = intercept + slope·α`: (intercept, degrees; slope,
    /// degrees per mm), or `None` with fewer than three pairs or no spread in α.
    pub fn line(&self) -> Option<(f64, f64)> {
        let (n, s) = (self.n, &self.sums);
        if n < 3.0 {
            return None;
        }
        let sxx = s[2] - s[0] * s[0] / n;
        let sxy = s[3] - s[0] * s[1] / n;
        // No spread in α (or a NaN): every pair at one centroid, a line through them
        // is undefined.
        if sxx.is_nan() || sxx <= 1e-12 * n {
            return None;
        }
        let slope = sxy / sxx;
        Some(((s[1] - slope * s[0]) / n, slope))
    }

    /// The residual standard deviation of the fit, degrees (n − 2 degrees of freedom),
    /// NaN without a line.
    pub fn residual_sd_deg(&self) -> f64 {
        let Some((_, slope)) = self.line() else {
            return f64::NAN;
        };
        let (n, s) = (self.n, &self.sums);
        let sxy = s[3] - s[0] * s[1] / n;
        let syy = s[4] - s[1] * s[1] / n;
        // Rounding can leave a perfect fit a hair below zero.
        ((syy - slope * sxy).max(0.0) / (n - 2.0)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meter() -> CalibrationMeter {
        CalibrationMeter::new(&AngleCalibrationSpec::default())
    }

    #[test]
    fn a_line_fits_exactly_and_its_residual_is_the_scatter_about_it() {
        let mut m = meter();
        // φ = α/ρ on a 25.4 mm radius: 2.2557 degrees per mm, with an offset.
        let slope = 180.0 / std::f64::consts::PI / 25.4;
        for i in 0..41 {
            let arc = -4.0 + 0.2 * i as f64;
            m.add(arc, 0.3 + slope * arc);
        }
        let (a, b) = m.line().unwrap();
        assert!(
            (a - 0.3).abs() < 1e-9 && (b - slope).abs() < 1e-9,
            "{a} {b}"
        );
        assert!(m.residual_sd_deg() < 1e-6);
        // ±0.5° alternating about the line: a residual sd of 0.5·√(n/(n−2)).
        let mut m = meter();
        for i in 0..400 {
            let arc = -4.0 + 0.02 * i as f64;
            let wobble = if i % 2 == 0 { 0.5 } else { -0.5 };
            m.add(arc, slope * arc + wobble);
        }
        let expected = 0.5 * (400.0f64 / 398.0).sqrt();
        assert!(
            (m.residual_sd_deg() - expected).abs() < 1e-3,
            "{}",
            m.residual_sd_deg()
        );
        assert_eq!(m.pairs(), 400);
    }

    #[test]
    fn too_few_pairs_or_one_centroid_give_no_fit() {
        let mut m = meter();
        assert!(m.residual_sd_deg().is_nan());
        m.add(1.0, 2.0);
        m.add(2.0, 4.0);
        assert!(m.residual_sd_deg().is_nan());
        let mut m = meter();
        for _ in 0..10 {
            m.add(1.0, 2.0);
        }
        assert!(m.line().is_none() && m.residual_sd_deg().is_nan());
    }
}
