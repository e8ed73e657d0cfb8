//! Sensor noise shared by every simulated sensor: seeded Gaussian noise and quantisation.
//!
//! Each noisy channel owns its own [`NoiseSource`], seeded from the run seed and a
//! per-channel stream number, so that adding a sensor to a plant does not change the noise
//! any other sensor sees (runs stay comparable across plant versions).

use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A deterministic source of Gaussian noise for one sensor channel.
#[derive(Clone, Debug)]
pub struct NoiseSource {
    rng: ChaCha8Rng,
    stream: u64,
}

impl NoiseSource {
    /// A source for channel `stream` of a run seeded with `seed`.
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        NoiseSource { rng, stream }
    }

    /// Restarts the source for a new run with `seed`, keeping its stream.
    pub fn reseed(&mut self, seed: u64) {
        *self = NoiseSource::new(seed, self.stream);
    }

    /// A sample of zero-mean Gaussian noise with standard deviation `sigma`.
    ///
    /// Box–Muller on two uniforms: exact, branch-free, and it draws a fixed number of
    /// random words per sample, which keeps the sequence easy to reason about. `sigma = 0`
    /// still draws, so turning noise off on one axis does not shift another's sequence.
    pub fn gaussian(&mut self, sigma: f64) -> f64 {
        // u1 in (0, 1] so that ln(u1) is finite.
        let u1 = 1.0 - self.rng.random_range(0.0..1.0);
        let u2: f64 = self.rng.random_range(0.0..1.0);
        sigma * (-2.0 * f64::ln(u1)).sqrt() * f64::cos(std::f64::consts::TAU * u2)
    }
}

/// `value` rounded to the nearest multiple of `resolution` (unchanged if `resolution` is
/// zero: an ideal converter).
pub fn quantise(value: f64, resolution: f64) -> f64 {
    if resolution > 0.0 {
        (value / resolution).round() * resolution
    } else {
        value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_has_the_asked_for_moments() {
        let mut noise = NoiseSource::new(7, 1);
        let n = 20_000;
        let samples: Vec<f64> = (0..n).map(|_| noise.gaussian(0.5)).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let var = samples.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        // Standard error of the mean is 0.5/sqrt(n) = 0.0035; of the std about 0.0025.
        assert!(mean.abs() < 0.015, "mean {mean}");
        assert!((var.sqrt() - 0.5).abs() < 0.01, "std {}", var.sqrt());
    }

    #[test]
    fn same_seed_and_stream_repeat_other_streams_differ() {
        let draw = |seed, stream| {
            let mut n = NoiseSource::new(seed, stream);
            [n.gaussian(1.0), n.gaussian(1.0), n.gaussian(1.0)]
        };
        assert_eq!(draw(3, 1), draw(3, 1));
        assert_ne!(draw(3, 1), draw(4, 1));
        assert_ne!(draw(3, 1), draw(3, 2));
        let mut n = NoiseSource::new(3, 1);
        n.gaussian(1.0);
        n.reseed(3);
        assert_eq!(
            [n.gaussian(1.0), n.gaussian(1.0), n.gaussian(1.0)],
            draw(3, 1)
        );
    }

    #[test]
    fn quantise_rounds_to_the_resolution() {
        assert!((quantise(0.123_456, 0.001) - 0.123).abs() < 1e-12);
        assert!((quantise(-0.0006, 0.001) + 0.001).abs() < 1e-12);
        assert_eq!(quantise(0.123_456, 0.0), 0.123_456);
    }
}
