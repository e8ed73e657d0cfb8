//! Frequency response of the lumped fingertip model of §2.3.1 (Fig 2.5, eq 2.2–2.8): how
//! the force sensor, the skin accelerometer and the stress-rate strips respond to a
//! displacement `x_s` of the fingertip skin (Fig 2.6).
//!
//! # The model
//!
//! Positions are measured from rest along the direction an object pushes the skin (into
//! the finger); the force sensor's far side is grounded:
//!
//! ```text
//! m_a ẍ_a = k_a (x_s − x_a) + b_a (ẋ_s − ẋ_a)                              (2.2)
//! m_f ẍ_f = k_f (x_s − x_f) + b_f (ẋ_s − ẋ_f) − k_1 x_f − b_1 ẋ_f          (2.3)
//! f_s     = k_f (x_f − x_s) + b_f (ẋ_f − ẋ_s)                              (2.4)
//! f_1     = k_1 x_f                                                        (2.5)
//! ```
//!
//! The thesis prints eq 2.2–2.3 without the dampers; here they are parameters that
//! default to zero ([`LumpedFingerParams::default`] is the thesis's model exactly) so
//! that a caller can give the resonances a finite height. `f_1` is what the strain
//! gauges see: the flexure's spring force, not its damper force.
//!
//! # The transfer functions
//!
//! With `D_f(s) = m_f s² + (b_1 + b_f) s + k_1 + k_f`:
//!
//! ```text
//! force sensor      f_1 / x_s    = k_1 (k_f + b_f s) / D_f(s)                     (2.6)
//! accelerometer     x_a s² / x_s = s² (k_a + b_a s) / (m_a s² + b_a s + k_a)      (2.7)
//! stress rate       f_s s / x_s  = −s (k_f + b_f s)(m_f s² + b_1 s + k_1) / D_f(s) (2.8)
//! ```
//!
//! Eq 2.8 derived: eq 2.3 gives `x_f/x_s = (k_f + b_f s)/D_f`, and eq 2.4 gives
//! `f_s/x_s = (k_f + b_f s)(x_f/x_s − 1) = −(k_f + b_f s)(m_f s² + b_1 s + k_1)/D_f`.
//! Undamped this is `k_f² s/(m_f s² + k_1 + k_f) − k_f s`, the thesis's printed eq 2.8,
//! term for term and sign for sign: the printed equation is right for the sign
//! convention of eq 2.4, in which `f_s` is negative when the skin is pressed in (it is
//! the force of the finger on the skin, along +x). The two printed terms nearly cancel
//! at high frequency. The factored form shows why the net response is a clean
//! +6 dB/octave: the pole at `√((k_1 + k_f)/m_f)` (808 Hz, the force resonance) sits on
//! a zero at `√(k_1/m_f)` (807 Hz), and between them they change the gain by no more
//! than `k_f/k_1` (0.15 %) away from that narrow band.
//!
//! All gains are magnitudes in SI units: N/m for the force sensor, (m/s²)/m = 1/s² for
//! the accelerometer, (N/s)/m for the stress rate. Fig 2.6 plots them normalised; only
//! slopes, resonances and peaks matter for the comparison.

use std::f64::consts::TAU;

use nalgebra::Complex;
use serde::{Deserialize, Serialize};

/// The 3 dB frequency of the stress-rate sensor's 2-pole low-pass filter, Hz (§2.2.3:
/// the optimum for incipient-slip detection).
pub const STRESS_RATE_FILTER_HZ: f64 = 30.0;

/// Parameters of the lumped fingertip model of Fig 2.5(b). Units are in the names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LumpedFingerParams {
    /// Force-sensor flexure stiffness `k_1`, N/m. Thesis: 720,000.
    pub k1_n_per_m: f64,
    /// Foam and rubber-skin stiffness `k_f` between skin and fingertip mass, N/m.
    /// Thesis: 1100.
    pub kf_n_per_m: f64,
    /// Local skin stiffness `k_a` under the accelerometer, N/m. Thesis: 2000.
    pub ka_n_per_m: f64,
    /// Accelerometer mass `m_a`, kg. Thesis: 0.0005.
    pub ma_kg: f64,
    /// Fingertip mass `m_f` (mounting hardware and electronics), kg. Thesis: 0.028.
    pub mf_kg: f64,
    /// Force-sensor flexure damping `b_1`, N·s/m (≥ 0). Default 0, as in eq 2.3.
    pub b1_n_s_per_m: f64,
    /// Foam and skin damping `b_f`, N·s/m (≥ 0). Default 0, as in eq 2.3. It adds a
    /// zero at `k_f/b_f` rad/s to every response; keep it well above the band of
    /// interest (`b_f ≪ k_f/ω`) or the stress rate no longer rises at 6 dB/octave.
    pub bf_n_s_per_m: f64,
    /// Skin damping under the accelerometer `b_a`, N·s/m (≥ 0). Default 0, as in eq 2.2.
    pub ba_n_s_per_m: f64,
}

impl Default for LumpedFingerParams {
    /// The thesis's parameters (§2.3.1), undamped as in eq 2.2–2.3.
    fn default() -> Self {
        LumpedFingerParams {
            k1_n_per_m: 720_000.0,
            kf_n_per_m: 1100.0,
            ka_n_per_m: 2000.0,
            ma_kg: 0.0005,
            mf_kg: 0.028,
            b1_n_s_per_m: 0.0,
            bf_n_s_per_m: 0.0,
            ba_n_s_per_m: 0.0,
        }
    }
}

impl LumpedFingerParams {
    /// These parameters with the dampers set for damping ratios `zeta_force` on the
    /// fingertip-mass mode (all of it in `b_1`, so the skin stays undamped as in eq 2.4)
    /// and `zeta_accelerometer` on the accelerometer mode.
    pub fn with_damping_ratios(self, zeta_force: f64, zeta_accelerometer: f64) -> Self {
        LumpedFingerParams {
            b1_n_s_per_m: 2.0
                * zeta_force
                * ((self.k1_n_per_m + self.kf_n_per_m) * self.mf_kg).sqrt(),
            bf_n_s_per_m: 0.0,
            ba_n_s_per_m: 2.0 * zeta_accelerometer * (self.ka_n_per_m * self.ma_kg).sqrt(),
            ..self
        }
    }
}

/// `s = jω` at `hz`.
fn laplace(hz: f64) -> Complex<f64> {
    Complex::new(0.0, TAU * hz)
}

/// `D_f(s) = m_f s² + (b_1 + b_f) s + k_1 + k_f`, the fingertip mass's characteristic
/// polynomial with the skin held.
fn fingertip_denominator(p: &LumpedFingerParams, s: Complex<f64>) -> Complex<f64> {
    s * s * p.mf_kg + s * (p.b1_n_s_per_m + p.bf_n_s_per_m) + p.k1_n_per_m + p.kf_n_per_m
}

/// Eq 2.6: the force sensor's complex response `f_1/x_s` at `hz`, N/m.
pub fn force_sensor_response(p: &LumpedFingerParams, hz: f64) -> Complex<f64> {
    let s = laplace(hz);
    (s * p.bf_n_s_per_m + p.kf_n_per_m) * p.k1_n_per_m / fingertip_denominator(p, s)
}

/// Eq 2.6: the force sensor's gain `|f_1/x_s|` at `hz`, N/m. Flat (`≈ k_f`) below the
/// force resonance, −12 dB/octave above it.
pub fn force_sensor_gain(p: &LumpedFingerParams, hz: f64) -> f64 {
    force_sensor_response(p, hz).norm()
}

/// Eq 2.7: the skin accelerometer's complex response `x_a s²/x_s` at `hz`, 1/s².
pub fn skin_accelerometer_response(p: &LumpedFingerParams, hz: f64) -> Complex<f64> {
    let s = laplace(hz);
    s * s * (s * p.ba_n_s_per_m + p.ka_n_per_m)
        / (s * s * p.ma_kg + s * p.ba_n_s_per_m + p.ka_n_per_m)
}

/// Eq 2.7: the skin accelerometer's gain `|x_a s²/x_s|` at `hz`, 1/s². +12 dB/octave
/// below its resonance, flat (`≈ k_a/m_a`) above.
pub fn skin_accelerometer_gain(p: &LumpedFingerParams, hz: f64) -> f64 {
    skin_accelerometer_response(p, hz).norm()
}

/// Eq 2.8 (derived form, see the module docs): the stress-rate response `f_s s/x_s` at
/// `hz`, (N/s)/m, with `f_s` signed as in eq 2.4.
pub fn stress_rate_response(p: &LumpedFingerParams, hz: f64) -> Complex<f64> {
    let s = laplace(hz);
    let skin = s * p.bf_n_s_per_m + p.kf_n_per_m;
    let grounded = s * s * p.mf_kg + s * p.b1_n_s_per_m + p.k1_n_per_m;
    -(s * skin * grounded) / fingertip_denominator(p, s)
}

/// Eq 2.8 as the thesis prints it, undamped: the two terms
/// `(k_f² s/(m_f s² + k_1 + k_f), −k_f s)` at `hz`. Their sum is
/// [`stress_rate_response`] of the undamped model; the first term is the fingertip
/// mass's resonance (±6 dB/octave either side), the second the skin's own spring.
pub fn stress_rate_printed_terms(p: &LumpedFingerParams, hz: f64) -> (Complex<f64>, Complex<f64>) {
    let s = laplace(hz);
    let kf = p.kf_n_per_m;
    let resonant = s * kf * kf / (s * s * p.mf_kg + p.k1_n_per_m + kf);
    (resonant, -s * kf)
}

/// Eq 2.8: the stress-rate gain `|f_s s/x_s|` at `hz`, (N/s)/m. +6 dB/octave.
pub fn stress_rate_gain(p: &LumpedFingerParams, hz: f64) -> f64 {
    stress_rate_response(p, hz).norm()
}

/// Complex response of a 2-pole Butterworth low-pass filter with its 3 dB point at
/// `cutoff_hz`: `1/(1 − u² + j√2 u)` with `u = hz/cutoff_hz`.
pub fn butterworth2_response(hz: f64, cutoff_hz: f64) -> Complex<f64> {
    let u = hz / cutoff_hz;
    Complex::new(1.0, 0.0) / Complex::new(1.0 - u * u, std::f64::consts::SQRT_2 * u)
}

/// Gain of a 2-pole Butterworth low-pass filter: `1/√(1 + (hz/cutoff_hz)⁴)`.
pub fn butterworth2_gain(hz: f64, cutoff_hz: f64) -> f64 {
    (1.0 + (hz / cutoff_hz).powi(4)).sqrt().recip()
}

/// The stress-rate gain seen through the sensor's 2-pole low-pass at `cutoff_hz`
/// (dotted line of Fig 2.6b), (N/s)/m: rises at +6 dB/octave, peaks near the cutoff,
/// falls at −6 dB/octave.
pub fn filtered_stress_rate_gain(p: &LumpedFingerParams, hz: f64, cutoff_hz: f64) -> f64 {
    stress_rate_gain(p, hz) * butterworth2_gain(hz, cutoff_hz)
}

/// Undamped natural frequency of the accelerometer on the skin, `√(k_a/m_a)/2π`, Hz
/// (318 Hz for the thesis's parameters; "around 300 Hz", §2.2.2).
pub fn accelerometer_resonance_hz(p: &LumpedFingerParams) -> f64 {
    (p.ka_n_per_m / p.ma_kg).sqrt() / TAU
}

/// Undamped natural frequency of the fingertip mass with the skin held,
/// `√((k_1 + k_f)/m_f)/2π`, Hz: the pole of eq 2.6 and 2.8 (808 Hz; "800 Hz", §2.3.1).
pub fn force_resonance_hz(p: &LumpedFingerParams) -> f64 {
    ((p.k1_n_per_m + p.kf_n_per_m) / p.mf_kg).sqrt() / TAU
}

/// The zero of eq 2.8, `√(k_1/m_f)/2π`, Hz (807 Hz): also the fingertip mass's natural
/// frequency when the skin is free (out of contact).
pub fn stress_rate_antiresonance_hz(p: &LumpedFingerParams) -> f64 {
    (p.k1_n_per_m / p.mf_kg).sqrt() / TAU
}

/// Slope of a gain curve over the octave from `hz` to `2·hz`, dB/octave, measured from
/// the gain itself: `20 log₁₀(|gain(2 hz)| / |gain(hz)|)`.
pub fn slope_db_per_octave(gain: impl Fn(f64) -> f64, hz: f64) -> f64 {
    20.0 * (gain(2.0 * hz).abs() / gain(hz).abs()).log10()
}

/// Frequency of the largest value of `gain` between `lo_hz` and `hi_hz` (0 < lo < hi),
/// Hz: a logarithmic scan of 2000 points per decade, refined by golden-section search
/// around the best point. Finds the global maximum of any curve whose peaks are wider
/// than 0.12 % of their frequency (which rules out an undamped resonance: give the
/// model some damping first).
pub fn peak_frequency_hz(gain: impl Fn(f64) -> f64, lo_hz: f64, hi_hz: f64) -> f64 {
    let (lo, hi) = (lo_hz.ln(), hi_hz.ln());
    let n = ((hi - lo) / std::f64::consts::LN_10 * 2000.0)
        .ceil()
        .max(2.0) as usize;
    let at = |i: usize| lo + (hi - lo) * i as f64 / n as f64;
    let g = |ln_hz: f64| gain(ln_hz.exp());
    let best = (0..=n)
        .map(|i| (i, g(at(i))))
        .fold((0, f64::NEG_INFINITY), |b, c| if c.1 > b.1 { c } else { b })
        .0;
    let (mut a, mut b) = (at(best.saturating_sub(1)), at((best + 1).min(n)));
    let inv_phi = (5.0_f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let c = b - inv_phi * (b - a);
        let d = a + inv_phi * (b - a);
        if g(c) >= g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    (0.5 * (a + b)).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thesis() -> LumpedFingerParams {
        LumpedFingerParams::default()
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn defaults_are_the_thesis_parameters_undamped() {
        let p = thesis();
        assert_eq!(
            (p.k1_n_per_m, p.kf_n_per_m, p.ka_n_per_m, p.ma_kg, p.mf_kg),
            (720_000.0, 1100.0, 2000.0, 0.0005, 0.028)
        );
        assert_eq!(
            (p.b1_n_s_per_m, p.bf_n_s_per_m, p.ba_n_s_per_m),
            (0.0, 0.0, 0.0)
        );
    }

    #[test]
    fn resonance_formulas_give_the_thesis_frequencies() {
        let p = thesis();
        // sqrt(2000/0.0005) = 2000 rad/s; sqrt(721100/0.028) = 5074.8 rad/s.
        assert!(close(accelerometer_resonance_hz(&p), 2000.0 / TAU, 1e-12));
        assert!((accelerometer_resonance_hz(&p) - 318.31).abs() < 0.01);
        assert!((force_resonance_hz(&p) - 807.68).abs() < 0.01);
        assert!((stress_rate_antiresonance_hz(&p) - 807.06).abs() < 0.01);
    }

    /// NUMBERS.md §2: the resonances, found as the peaks of the gain curves (with a
    /// little damping so the peaks are finite), lie within ±2 % of the formulas.
    #[test]
    fn gain_peaks_lie_at_the_resonance_formulas() {
        let p = thesis().with_damping_ratios(0.01, 0.01);
        let force_peak = peak_frequency_hz(|f| force_sensor_gain(&p, f), 100.0, 5000.0);
        let acc_peak = peak_frequency_hz(|f| skin_accelerometer_gain(&p, f), 100.0, 5000.0);
        // The stress rate keeps rising at +6 dB/octave, so its resonance shows as a bump
        // on that trend (k_f ω): the pole at 808 Hz, 0.6 Hz above the zero at 807 Hz.
        // Resolving two features that close takes damping light enough to keep them apart.
        let r = thesis().with_damping_ratios(0.0005, 0.0);
        let trend = |f: f64| stress_rate_gain(&r, f) / (r.kf_n_per_m * TAU * f);
        let rate_peak = peak_frequency_hz(trend, 100.0, 5000.0);
        let rate_dip = peak_frequency_hz(|f| 1.0 / trend(f), 100.0, 5000.0);
        println!("stress-rate bump on its trend: dip {rate_dip:.2} Hz, peak {rate_peak:.2} Hz");
        assert!(
            close(rate_dip, stress_rate_antiresonance_hz(&r), 0.02),
            "{rate_dip}"
        );
        assert!(rate_dip < rate_peak);
        println!(
            "peaks: force {force_peak:.2} Hz, accelerometer {acc_peak:.2} Hz, stress rate {rate_peak:.2} Hz"
        );
        assert!(
            close(force_peak, force_resonance_hz(&p), 0.02),
            "{force_peak}"
        );
        assert!(
            close(acc_peak, accelerometer_resonance_hz(&p), 0.02),
            "{acc_peak}"
        );
        assert!(
            close(rate_peak, force_resonance_hz(&p), 0.02),
            "{rate_peak}"
        );
        // Undamped, the thesis's own model is singular there.
        let q = thesis();
        assert!(force_sensor_gain(&q, force_resonance_hz(&q) * 1.0001) > 1e3 * q.kf_n_per_m);
    }

    /// NUMBERS.md §2 / Fig 2.6: slopes measured over an octave of each gain curve.
    #[test]
    fn slopes_match_fig_2_6() {
        let p = thesis();
        let force_above = slope_db_per_octave(|f| force_sensor_gain(&p, f), 5000.0);
        let force_below = slope_db_per_octave(|f| force_sensor_gain(&p, f), 10.0);
        let acc_below = slope_db_per_octave(|f| skin_accelerometer_gain(&p, f), 10.0);
        let acc_above = slope_db_per_octave(|f| skin_accelerometer_gain(&p, f), 5000.0);
        let rate_low = slope_db_per_octave(|f| stress_rate_gain(&p, f), 10.0);
        let rate_mid = slope_db_per_octave(|f| stress_rate_gain(&p, f), 100.0);
        let rate_high = slope_db_per_octave(|f| stress_rate_gain(&p, f), 5000.0);
        println!(
            "slopes dB/oct: force {force_below:.2} below, {force_above:.2} above; \
             accelerometer {acc_below:.2} below, {acc_above:.2} above; \
             stress rate {rate_low:.2} / {rate_mid:.2} / {rate_high:.2} at 10 / 100 / 5000 Hz"
        );
        assert!((force_above + 12.0).abs() < 1.0);
        assert!(force_below.abs() < 1.0);
        assert!((acc_below - 12.0).abs() < 1.0);
        assert!(acc_above.abs() < 1.0);
        for slope in [rate_low, rate_mid, rate_high] {
            assert!((slope - 6.0).abs() < 1.0, "{slope}");
        }
        // The printed first term of eq 2.8 rises and falls at ±6 dB/octave about 808 Hz.
        let first = |f| stress_rate_printed_terms(&p, f).0.norm();
        assert!((slope_db_per_octave(first, 10.0) - 6.0).abs() < 1.0);
        assert!((slope_db_per_octave(first, 5000.0) + 6.0).abs() < 1.0);
    }

    /// Eq 2.8 derived from eq 2.3–2.4 agrees with the printed form, and both agree with
    /// solving eq 2.3 for `x_f` and substituting into eq 2.4 numerically.
    #[test]
    fn stress_rate_derivation_matches_the_printed_equation() {
        let p = thesis();
        for hz in [1.0, 30.0, 300.0, 806.0, 809.0, 3000.0] {
            let derived = stress_rate_response(&p, hz);
            let (a, b) = stress_rate_printed_terms(&p, hz);
            assert!(
                (derived - (a + b)).norm() <= 1e-9 * derived.norm(),
                "{hz} Hz"
            );
            let s = laplace(hz);
            let xf = p.kf_n_per_m / (s * s * p.mf_kg + p.kf_n_per_m + p.k1_n_per_m);
            let fs_rate = (xf - 1.0) * p.kf_n_per_m * s;
            assert!(
                (derived - fs_rate).norm() <= 1e-9 * derived.norm(),
                "{hz} Hz"
            );
        }
        // Pressed in, f_s is negative at DC (the finger pushes back along +x) ...
        let p_low = stress_rate_response(&p, 1e-3) / laplace(1e-3);
        assert!(p_low.re < 0.0 && close(-p_low.re, p.kf_n_per_m * p.k1_n_per_m / 721_100.0, 1e-6));
        // ... and the second term dominates: the first is k_f/(k_1 + k_f) of it at DC.
        let (a, b) = stress_rate_printed_terms(&p, 1.0);
        assert!(close(a.norm() / b.norm(), 1100.0 / 721_100.0, 1e-5));
    }

    #[test]
    fn dc_and_high_frequency_limits() {
        let p = thesis();
        // Force sensor at DC: k_1 and k_f in series.
        assert!(close(
            force_sensor_gain(&p, 1e-3),
            720_000.0 * 1100.0 / 721_100.0,
            1e-9
        ));
        // Accelerometer well above resonance: k_a/m_a.
        assert!(close(skin_accelerometer_gain(&p, 1e5), 4e6, 1e-3));
        // Stress rate well above 808 Hz: k_f ω.
        assert!(close(stress_rate_gain(&p, 1e4), 1100.0 * TAU * 1e4, 1e-2));
    }

    #[test]
    fn butterworth_is_3_db_down_at_cutoff() {
        assert!(close(
            butterworth2_gain(30.0, 30.0),
            std::f64::consts::FRAC_1_SQRT_2,
            1e-12
        ));
        for hz in [1.0, 30.0, 300.0] {
            assert!(close(
                butterworth2_response(hz, 30.0).norm(),
                butterworth2_gain(hz, 30.0),
                1e-12
            ));
        }
        assert!((slope_db_per_octave(|f| butterworth2_gain(f, 30.0), 3000.0) + 12.0).abs() < 0.1);
    }

    /// Fig 2.6(b), dotted: through the 2-pole 30 Hz low-pass the stress-rate gain has a
    /// maximum. For a pure differentiator times the Butterworth, `u²/(1 + u⁴)` peaks at
    /// exactly `u = 1`; the finger's mechanics differ from a differentiator by parts in
    /// `(30/808)² ≈ 0.14 %` at 30 Hz, so the peak must land within 2 % of 30 Hz (the
    /// slack is for the peak search, not the physics).
    #[test]
    fn filtered_stress_rate_peaks_at_the_filter_cutoff() {
        let p = thesis();
        let gain = |f| filtered_stress_rate_gain(&p, f, STRESS_RATE_FILTER_HZ);
        let peak = peak_frequency_hz(gain, 1.0, 5000.0);
        println!("filtered stress-rate peak at {peak:.3} Hz");
        assert!(close(peak, STRESS_RATE_FILTER_HZ, 0.02), "{peak}");
        // A real maximum: the curve falls on both sides.
        assert!(gain(peak) > gain(peak / 2.0) && gain(peak) > gain(peak * 2.0));
        assert!((slope_db_per_octave(gain, 3.0) - 6.0).abs() < 1.0);
        assert!((slope_db_per_octave(gain, 300.0) + 6.0).abs() < 1.0);
    }

    #[test]
    fn damping_keeps_the_slopes_when_small() {
        let p = thesis().with_damping_ratios(0.02, 0.05);
        assert!((slope_db_per_octave(|f| force_sensor_gain(&p, f), 5000.0) + 12.0).abs() < 1.0);
        assert!((slope_db_per_octave(|f| skin_accelerometer_gain(&p, f), 10.0) - 12.0).abs() < 1.0);
        assert!((slope_db_per_octave(|f| stress_rate_gain(&p, f), 100.0) - 6.0).abs() < 1.0);
    }
}
