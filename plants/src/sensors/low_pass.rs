//! A discrete two-pole (second-order Butterworth) low-pass filter: the "2 pole low pass
//! filter" of §2.2.3 behind the stress-rate strips (3 dB at 30 Hz), also used for the
//! filtered skin accelerometer (§2.3.2, Fig 2.11) and for smoothing ICS estimates.
//!
//! The analog prototype is `H(s) = ω² / (s² + √2·ω·s + ω²)`. It is discretised with the
//! bilinear transform, pre-warped so that the digital filter's −3 dB point lands exactly
//! on the asked-for corner at any sample rate: with `K = tan(π·f_c/f_s)`,
//!
//! ```text
//!         K²·(1 + 2z⁻¹ + z⁻²)
//! H(z) = ─────────────────────────────────────────────────
//!        (1 + √2K + K²) + 2(K² − 1)z⁻¹ + (1 − √2K + K²)z⁻²
//! ```
//!
//! realised in transposed direct form II (two state words, no allocation). DC gain is 1;
//! above the corner the gain falls at −12 dB/octave; the gain is exactly zero at Nyquist
//! (the bilinear transform maps s = ∞ to z = −1).

use thiserror::Error;

/// Why a filter could not be built for the asked-for frequencies.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum LowPassError {
    /// The corner frequency is not positive and finite.
    #[error("low-pass corner frequency must be positive and finite, got {0} Hz")]
    BadCorner(f64),
    /// The sample rate is not positive and finite.
    #[error("low-pass sample rate must be positive and finite, got {0} Hz")]
    BadSampleRate(f64),
    /// The corner is at or above the Nyquist frequency of the sample rate.
    #[error("low-pass corner {corner_hz} Hz must lie below the Nyquist frequency {nyquist_hz} Hz")]
    AboveNyquist {
        /// The asked-for corner, Hz.
        corner_hz: f64,
        /// Half the sample rate, Hz.
        nyquist_hz: f64,
    },
}

/// A second-order Butterworth low-pass filter for one channel of `f64` samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LowPass2 {
    corner_hz: f64,
    sample_rate_hz: f64,
    b0: f64,
    b1: f64,
    b2: f64,
    a1: f64,
    a2: f64,
    s1: f64,
    s2: f64,
}

impl LowPass2 {
    /// A filter with its −3 dB point at `corner_hz`, fed `sample_rate_hz` samples per
    /// second, starting at rest (zero state).
    pub fn new(corner_hz: f64, sample_rate_hz: f64) -> Result<Self, LowPassError> {
        let mut filter = LowPass2 {
            corner_hz,
            sample_rate_hz,
            b0: 0.0,
            b1: 0.0,
            b2: 0.0,
            a1: 0.0,
            a2: 0.0,
            s1: 0.0,
            s2: 0.0,
        };
        filter.design(corner_hz, sample_rate_hz)?;
        Ok(filter)
    }

    /// The −3 dB frequency, Hz.
    pub fn corner_hz(&self) -> f64 {
        self.corner_hz
    }

    /// The sample rate the coefficients are designed for, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// Re-designs the filter for a new sample rate, keeping its state (for a caller whose
    /// step length changes; cheap enough to call every step, a no-op if unchanged).
    pub fn set_sample_rate(&mut self, sample_rate_hz: f64) -> Result<(), LowPassError> {
        if sample_rate_hz == self.sample_rate_hz {
            return Ok(());
        }
        self.design(self.corner_hz, sample_rate_hz)
    }

    /// Re-designs the filter for a new corner frequency, keeping its state.
    pub fn set_corner(&mut self, corner_hz: f64) -> Result<(), LowPassError> {
        if corner_hz == self.corner_hz {
            return Ok(());
        }
        self.design(corner_hz, self.sample_rate_hz)
    }

    fn design(&mut self, corner_hz: f64, sample_rate_hz: f64) -> Result<(), LowPassError> {
        if !(corner_hz.is_finite() && corner_hz > 0.0) {
            return Err(LowPassError::BadCorner(corner_hz));
        }
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(LowPassError::BadSampleRate(sample_rate_hz));
        }
        let nyquist_hz = 0.5 * sample_rate_hz;
        if corner_hz >= nyquist_hz {
            return Err(LowPassError::AboveNyquist {
                corner_hz,
                nyquist_hz,
            });
        }
        // Pre-warping: the analog corner that the bilinear map sends to `corner_hz`.
        let k = (std::f64::consts::PI * corner_hz / sample_rate_hz).tan();
        let k2 = k * k;
        let sqrt2_k = std::f64::consts::SQRT_2 * k;
        let norm = 1.0 / (1.0 + sqrt2_k + k2);
        self.b0 = k2 * norm;
        self.b1 = 2.0 * self.b0;
        self.b2 = self.b0;
        self.a1 = 2.0 * (k2 - 1.0) * norm;
        self.a2 = (1.0 - sqrt2_k + k2) * norm;
        self.corner_hz = corner_hz;
        self.sample_rate_hz = sample_rate_hz;
        Ok(())
    }

    /// Forgets the past: the filter is at rest (input and output zero).
    pub fn reset(&mut self) {
        self.s1 = 0.0;
        self.s2 = 0.0;
    }

    /// Puts the filter in the steady state for a constant input `value` (its output is
    /// then `value`), so that a signal with an offset starts without a transient.
    pub fn reset_to(&mut self, value: f64) {
        // From y = b0·x + s1 = x and s2 = b2·x − a2·y with x = y = value.
        self.s1 = (1.0 - self.b0) * value;
        self.s2 = (self.b2 - self.a2) * value;
    }

    /// Filters one sample and returns the output.
    pub fn step(&mut self, input: f64) -> f64 {
        let output = self.b0 * input + self.s1;
        self.s1 = self.b1 * input - self.a1 * output + self.s2;
        self.s2 = self.b2 * input - self.a2 * output;
        output
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// Steady-state gain at `freq_hz`, measured by driving the filter with a unit sine
    /// and demodulating the output against sin and cos over whole periods (after the
    /// start-up transient has died out).
    fn measured_gain(corner_hz: f64, sample_rate_hz: f64, freq_hz: f64) -> f64 {
        let mut filter = LowPass2::new(corner_hz, sample_rate_hz).unwrap();
        let dt = 1.0 / sample_rate_hz;
        // The slowest pole decays with time constant 1/(ζ·ω_c) = 1/(0.707·2π·f_c);
        // 40 of them leave a transient below 1e-17.
        let settle = (40.0 / (0.707 * TAU * corner_hz) / dt).ceil() as usize;
        let period = sample_rate_hz / freq_hz;
        let cycles = 50.0;
        let measure = (cycles * period).round() as usize;
        let (mut i_sum, mut q_sum) = (0.0, 0.0);
        for n in 0..settle + measure {
            let phase = TAU * freq_hz * n as f64 * dt;
            let y = filter.step(phase.sin());
            if n >= settle {
                i_sum += y * phase.sin();
                q_sum += y * phase.cos();
            }
        }
        2.0 * (i_sum * i_sum + q_sum * q_sum).sqrt() / measure as f64
    }

    fn db(gain: f64) -> f64 {
        20.0 * gain.log10()
    }

    #[test]
    fn minus_three_db_at_the_corner_at_several_sample_rates() {
        // Pre-warping puts the corner in place even when it is a sizeable fraction of
        // the sample rate (30 Hz at 200 Hz sampling).
        for (corner, rate) in [(30.0, 3000.0), (30.0, 1000.0), (30.0, 200.0), (5.0, 500.0)] {
            let g = db(measured_gain(corner, rate, corner));
            assert!(
                (g + 3.0103).abs() < 0.02,
                "{corner} Hz at {rate} Hz: {g} dB"
            );
        }
    }

    #[test]
    fn falls_twelve_db_per_octave_above_the_corner() {
        let rate = 3000.0;
        let g4 = db(measured_gain(30.0, rate, 120.0));
        let g8 = db(measured_gain(30.0, rate, 240.0));
        let slope = g8 - g4;
        // Analog Butterworth: 10·log10((1 + 8⁴)/(1 + 4⁴)) = 12.02 dB; the bilinear warp
        // adds a little attenuation at 240 Hz of a 3 kHz rate.
        assert!((slope + 12.0).abs() < 0.5, "slope {slope} dB/oct");
        // Four octaves above the corner: −48 dB for the analog prototype, about −50 dB
        // once the bilinear warp compresses 480 Hz towards Nyquist.
        let g16 = db(measured_gain(30.0, rate, 480.0));
        assert!((-51.0..-47.5).contains(&g16), "gain at 480 Hz {g16} dB");
    }

    #[test]
    fn passes_dc_with_unity_gain_and_the_passband_is_flat() {
        let mut filter = LowPass2::new(30.0, 3000.0).unwrap();
        let mut y = 0.0;
        for _ in 0..3000 {
            y = filter.step(2.5);
        }
        assert!((y - 2.5).abs() < 1e-9, "DC output {y}");
        // Maximally flat: 3 Hz (a decade below) is within 0.001 dB of DC.
        let g = db(measured_gain(30.0, 3000.0, 3.0));
        assert!(g.abs() < 1e-3, "gain at 3 Hz {g} dB");
    }

    #[test]
    fn step_response_overshoots_like_a_butterworth() {
        // A second-order Butterworth (ζ = 1/√2) overshoots a step by e^(−π) = 4.3 %.
        let mut filter = LowPass2::new(30.0, 30_000.0).unwrap();
        let peak = (0..30_000).map(|_| filter.step(1.0)).fold(0.0, f64::max);
        assert!((peak - 1.0432).abs() < 0.002, "peak {peak}");
    }

    #[test]
    fn reset_forgets_and_reset_to_starts_in_steady_state() {
        let mut filter = LowPass2::new(30.0, 3000.0).unwrap();
        let fresh = filter;
        for n in 0..100 {
            filter.step(n as f64);
        }
        filter.reset();
        assert_eq!(filter, fresh);
        filter.reset_to(0.7);
        for _ in 0..10 {
            assert!((filter.step(0.7) - 0.7).abs() < 1e-12);
        }
    }

    #[test]
    fn changing_the_sample_rate_keeps_the_corner() {
        let mut filter = LowPass2::new(30.0, 3000.0).unwrap();
        filter.set_sample_rate(1000.0).unwrap();
        assert_eq!(filter, LowPass2::new(30.0, 1000.0).unwrap());
        filter.set_corner(10.0).unwrap();
        assert_eq!(filter, LowPass2::new(10.0, 1000.0).unwrap());
    }

    #[test]
    fn rejects_corners_it_cannot_realise() {
        assert_eq!(
            LowPass2::new(0.0, 1000.0),
            Err(LowPassError::BadCorner(0.0))
        );
        assert!(matches!(
            LowPass2::new(30.0, f64::NAN),
            Err(LowPassError::BadSampleRate(_))
        ));
        assert_eq!(
            LowPass2::new(500.0, 1000.0),
            Err(LowPassError::AboveNyquist {
                corner_hz: 500.0,
                nyquist_hz: 500.0
            })
        );
        let mut filter = LowPass2::new(30.0, 1000.0).unwrap();
        assert!(filter.set_sample_rate(50.0).is_err());
        assert_eq!(filter.sample_rate_hz(), 1000.0);
    }
}
