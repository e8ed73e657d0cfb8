//! The planar hand's fingertip 3-axis force/torque sensor (§3.3.2): a U-shaped aluminium
//! structure with three semiconductor strain gauges between the finger linkage and the
//! cylindrical fingertip, decoded by a calibration matrix, F = C·V (eq 3.9).
//!
//! Signal chain, per sample:
//!
//! 1. The wrench the structure carries: the contact wrench at the fingertip centre plus
//!    the fingertip mass's inertial force, −m_tip·a. The structure must accelerate the
//!    tip, and an external force on the tip was what calibration related to V, so an
//!    accelerating tip reads like a contact force −m_tip·a (§3.5: only the fingertip's
//!    own mass matters, since an object's inertia reaches the tip through the contact).
//!    This is what makes ICS spike at the corners of Fig 3.10's square. The sensor is
//!    tared at rest and the five-bar linkage keeps the tip's orientation, so gravity on
//!    the tip cancels; `a` is the tip's kinematic acceleration. With the tip's centre of
//!    mass off the axis the inertial force also has a moment.
//! 2. Strain voltages V = C_true⁻¹·F: the physics the calibration describes.
//! 3. Gauge and amplifier noise on each V (Gaussian, σ in volts) and, optionally, ADC
//!    quantisation.
//! 4. Decoding with the calibration matrix the system believes, C_decode: C_true
//!    perturbed entry by entry by a configurable relative error, the thesis's
//!    "calibration difficulties" (§3.4.3, §3.5). C is not well conditioned, so the
//!    decoding amplifies the gauge noise (part of the model, not a bug).
//!
//! # Units of the printed matrix
//!
//! The thesis prints C without units. We read it as volts → (N, N, N·cm): with the tip's
//! 1.57 cm radius a contact moment in N·cm is at most 1.57 times the force in N, so the
//! three outputs have the same range, as the three rows' similar sizes suggest — in N·mm
//! the moment row would have to be ten times larger, in N·m a hundred times smaller.
//! The volts are then raw bridge outputs of tens of millivolts at a few newtons, which
//! suits semiconductor gauges. [`FingertipForceSensorConfig::calibration_moment_unit_m`]
//! holds that choice (0.01 m) and the model works in SI internally. The matrix's
//! 2-norm condition number as printed is 20.05 (it depends on the units: 654 for N·m).

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;
use thiserror::Error;

use deft_framework::{
    Nanos, PlanarWrench, SampleRate, SampledChannel, SensorKind, SensorSpec, Stamped,
};

use crate::config_check::{InvalidField, non_negative, positive, rate, reject};
use crate::noise::{NoiseSource, quantise};

/// The calibration matrix printed in §3.3.2: strain volts to (f_x N, f_y N, m N·cm).
pub const THESIS_CALIBRATION: [[f64; 3]; 3] = [
    [-126.0, -51.0, 127.0],
    [378.0, -6.0, -72.0],
    [396.0, -128.0, 22.0],
];

/// Parameters of one fingertip force/torque sensor. Units are in the field names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FingertipForceSensorConfig {
    /// Mass of everything in front of the strain gauges (fingertip, array, skin), kg
    /// (≥ 0). Default 0.035 (the 35 g fingertip with its tactile array, §3.4.1).
    pub tip_mass_kg: f64,
    /// Outer radius of the cylindrical fingertip, m (> 0). Default 0.0157 (§3.4.1).
    /// Used by [`point_contact_wrench`] through [`FingertipForceSensor::contact_wrench`].
    pub tip_radius_m: f64,
    /// Position of the tip's centre of mass in the sensor frame, m (x along the normal
    /// at θ = 0, y towards +θ). Default (0, 0): on the cylinder axis, so accelerations
    /// produce a force but no moment.
    pub tip_centre_of_mass_m: [f64; 2],
    /// The sensor's true calibration matrix: rows f_x, f_y (N per volt) and m (in units
    /// of `calibration_moment_unit_m` newton-metres per volt); columns the three gauges.
    /// Default [`THESIS_CALIBRATION`]. Must be invertible.
    pub calibration: [[f64; 3]; 3],
    /// The length unit of the moment row of `calibration`, m (> 0). Default 0.01: the
    /// printed matrix gives N·cm (see the module docs).
    pub calibration_moment_unit_m: f64,
    /// Relative error of the matrix the system decodes with: entry (i, j) of C_decode is
    /// C_ij·(1 + e_ij). Default all 0 (a perfect calibration). For scale: with the pin
    /// 3 mm off centre turned through ±20° at 3 N (Fig 3.12d), random errors of σ = 5 %
    /// give a systematic ICS error of about 0.13 mm RMS (offset removed, median over
    /// draws) and σ = 10 % about 0.27 mm; the thesis measured 0.34 mm RMS with noise.
    pub calibration_error_rel: [[f64; 3]; 3],
    /// Standard deviation of the noise on each strain voltage, V (≥ 0). Default 1e-4:
    /// through C that is about 0.019 N on f_x, 0.038 N on f_y and 0.43 N·mm on m, which
    /// puts ICS noise near 0.1 mm along the surface at the 3 N grasps of §3.4 (Table 3.1:
    /// 0.18 mm RMS with the inertial spikes) and 0.5 mm at the 0.5 N ICS threshold.
    pub strain_noise_sigma_v: f64,
    /// Resolution of the strain-voltage ADC, V (≥ 0; 0 = ideal). Default 0.
    pub adc_resolution_v: f64,
    /// Sampling: default every 2 ms (500 Hz, the planar hand's servo rate, §5.4.4),
    /// delivered after 0.5 ms (conversion and decoding within the servo tick).
    pub rate: SampleRate,
}

impl Default for FingertipForceSensorConfig {
    fn default() -> Self {
        FingertipForceSensorConfig {
            tip_mass_kg: 0.035,
            tip_radius_m: 0.0157,
            tip_centre_of_mass_m: [0.0, 0.0],
            calibration: THESIS_CALIBRATION,
            calibration_moment_unit_m: 0.01,
            calibration_error_rel: [[0.0; 3]; 3],
            strain_noise_sigma_v: 1e-4,
            adc_resolution_v: 0.0,
            rate: SampleRate {
                period_ns: 2_000_000,
                latency_ns: 500_000,
            },
        }
    }
}

impl FingertipForceSensorConfig {
    /// This config with a calibration error drawn at random: each entry's relative error
    /// Gaussian with standard deviation `relative_sigma`, from the stream `stream` of
    /// `seed` (a fixed miscalibration for a whole run, as a real sensor has).
    pub fn with_random_calibration_error(
        mut self,
        relative_sigma: f64,
        seed: u64,
        stream: u64,
    ) -> Self {
        let mut noise = NoiseSource::new(seed, stream);
        for e in self.calibration_error_rel.iter_mut().flatten() {
            *e = noise.gaussian(relative_sigma);
        }
        self
    }
}

/// Why a [`FingertipForceSensorConfig`] was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum FingertipForceSensorError {
    /// A parameter is out of range.
    #[error("fingertip force sensor: `{field}` = {value} {requirement}")]
    Invalid {
        /// The offending field.
        field: &'static str,
        /// Its value as given.
        value: String,
        /// What it must be.
        requirement: &'static str,
    },
    /// A calibration matrix cannot be inverted.
    #[error("fingertip force sensor: the {which} calibration matrix is singular (κ = {condition})")]
    SingularCalibration {
        /// `true` or `decoding`.
        which: &'static str,
        /// Its 2-norm condition number.
        condition: f64,
    },
}

/// The 2-norm condition number of a 3×3 matrix, σ_max/σ_min: infinite if the matrix is
/// singular to working precision (σ_min ≤ 10⁻¹⁴·σ_max) or not finite.
pub fn condition_number(m: &[[f64; 3]; 3]) -> f64 {
    let s = matrix(m).singular_values();
    let (max, min) = (s.max(), s.min());
    if max.is_finite() && min > 1e-14 * max {
        max / min
    } else {
        f64::INFINITY
    }
}

/// The wrench at the fingertip centre of a point contact at angle `theta_rad` on a tip of
/// radius `radius_m`, with the force `force_n` = (f_x, f_y) the object applies on the tip
/// in the sensor frame: m = x·f_y − y·f_x (eq 3.4) at (x, y) = r(cos θ, sin θ).
pub fn point_contact_wrench(radius_m: f64, theta_rad: f64, force_n: (f64, f64)) -> PlanarWrench {
    let (x, y) = (radius_m * theta_rad.cos(), radius_m * theta_rad.sin());
    PlanarWrench {
        fx_n: force_n.0,
        fy_n: force_n.1,
        m_nm: x * force_n.1 - y * force_n.0,
    }
}

fn matrix(m: &[[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| m[i][j])
}

/// Condition number (in the matrix's own units) above which a calibration counts as
/// singular.
const MAX_CONDITION: f64 = 1e12;

/// Noise stream of a fingertip sensor whose owner gave no other (plants with several
/// sensors give each its own, see [`FingertipForceSensor::new`]).
pub const DEFAULT_NOISE_STREAM: u64 = 0x4654_0000; // "FT"

/// A fingertip force/torque sensor: true wrench and tip acceleration in, a sampled,
/// noisy, decoded [`PlanarWrench`] out. Nothing allocates after construction.
#[derive(Clone, Debug)]
pub struct FingertipForceSensor {
    config: FingertipForceSensorConfig,
    /// V = strain_from_wrench · F (SI wrench).
    strain_from_wrench: Matrix3<f64>,
    /// F (SI) = wrench_from_strain · V, with the calibration error.
    wrench_from_strain: Matrix3<f64>,
    channel: SampledChannel<PlanarWrench>,
    noise: NoiseSource,
}

impl FingertipForceSensor {
    /// A sensor built from `config`, drawing its noise from stream `noise_stream` of the
    /// run seed (give each finger's sensor its own stream, so that adding a sensor does
    /// not change another's noise). Seeded with 0 until [`Self::reset`].
    pub fn new(
        config: FingertipForceSensorConfig,
        noise_stream: u64,
    ) -> Result<Self, FingertipForceSensorError> {
        validate(&config)?;
        let decode: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                config.calibration[i][j] * (1.0 + config.calibration_error_rel[i][j])
            })
        });
        for (which, m) in [("true", &config.calibration), ("decoding", &decode)] {
            let condition = condition_number(m);
            if condition.is_nan() || condition >= MAX_CONDITION {
                return Err(FingertipForceSensorError::SingularCalibration { which, condition });
            }
        }
        // The moment row in N·m per volt.
        let si = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, config.calibration_moment_unit_m));
        let c_decode = si * matrix(&decode);
        let strain_from_wrench = (si * matrix(&config.calibration)).try_inverse().ok_or(
            FingertipForceSensorError::SingularCalibration {
                which: "true",
                condition: f64::INFINITY,
            },
        )?;
        Ok(FingertipForceSensor {
            config,
            strain_from_wrench,
            wrench_from_strain: c_decode,
            channel: SampledChannel::new(config.rate),
            noise: NoiseSource::new(0, noise_stream),
        })
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &FingertipForceSensorConfig {
        &self.config
    }

    /// The sensor as a plant's spec lists it.
    pub fn spec(&self) -> SensorSpec {
        SensorSpec {
            kind: SensorKind::FingertipForceTorque,
            rate: self.channel.rate(),
        }
    }

    /// Forgets every sample and restarts the noise for a run with `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.channel.reset();
        self.noise.reseed(seed);
    }

    /// The wrench at the tip centre of a point contact at `theta_rad` with the force
    /// `force_n` on the tip ([`point_contact_wrench`] at this sensor's tip radius).
    pub fn contact_wrench(&self, theta_rad: f64, force_n: (f64, f64)) -> PlanarWrench {
        point_contact_wrench(self.config.tip_radius_m, theta_rad, force_n)
    }

    /// The wrench the structure carries, as the sensor (ideally) reads it: the contact
    /// wrench `true_wrench` at the tip centre plus the tip's inertial force −m_tip·a (and
    /// its moment if the centre of mass is off the axis), for the tip's acceleration
    /// `tip_acceleration_m_s2` in the sensor frame, m/s².
    pub fn carried_wrench(
        &self,
        true_wrench: PlanarWrench,
        tip_acceleration_m_s2: (f64, f64),
    ) -> PlanarWrench {
        carried(&self.config, true_wrench, tip_acceleration_m_s2)
    }

    /// The noise-free strain voltages for a carried wrench, V (V = C_true⁻¹·F).
    pub fn strain_v(&self, carried: PlanarWrench) -> [f64; 3] {
        let v = self.strain_from_wrench * Vector3::new(carried.fx_n, carried.fy_n, carried.m_nm);
        [v.x, v.y, v.z]
    }

    /// The wrench decoded from strain voltages with the decoding matrix (eq 3.9).
    pub fn decode(&self, strain_v: [f64; 3]) -> PlanarWrench {
        wrench_of(&(self.wrench_from_strain * Vector3::from(strain_v)))
    }

    /// Lets the sensor sample if a sample is due at `now_ns` and deliver what its
    /// latency allows. `true_wrench` is the contact wrench at the tip centre (the object's
    /// force on the tip, zero without contact) and `tip_acceleration_m_s2` the tip's
    /// kinematic acceleration in the sensor frame. Call after every physics step.
    pub fn step(
        &mut self,
        now_ns: Nanos,
        true_wrench: PlanarWrench,
        tip_acceleration_m_s2: (f64, f64),
    ) {
        let (config, noise) = (&self.config, &mut self.noise);
        let (strain_from_wrench, wrench_from_strain) =
            (&self.strain_from_wrench, &self.wrench_from_strain);
        self.channel.step(now_ns, || {
            let w = carried(config, true_wrench, tip_acceleration_m_s2);
            let clean = strain_from_wrench * Vector3::new(w.fx_n, w.fy_n, w.m_nm);
            let v = clean.map(|v| {
                quantise(
                    v + noise.gaussian(config.strain_noise_sigma_v),
                    config.adc_resolution_v,
                )
            });
            wrench_of(&(wrench_from_strain * v))
        });
    }

    /// The latest delivered reading, marked fresh if it arrived since the previous read.
    pub fn read(&mut self) -> Option<Stamped<PlanarWrench>> {
        self.channel.read()
    }
}

/// The wrench the structure carries: contact plus the tip's inertial force −m·a, whose
/// moment about the axis is c × (−m·a) for the centre of mass at c.
fn carried(
    config: &FingertipForceSensorConfig,
    contact: PlanarWrench,
    tip_acceleration_m_s2: (f64, f64),
) -> PlanarWrench {
    let m = config.tip_mass_kg;
    let (ix, iy) = (-m * tip_acceleration_m_s2.0, -m * tip_acceleration_m_s2.1);
    let [cx, cy] = config.tip_centre_of_mass_m;
    PlanarWrench {
        fx_n: contact.fx_n + ix,
        fy_n: contact.fy_n + iy,
        m_nm: contact.m_nm + cx * iy - cy * ix,
    }
}

fn wrench_of(f: &Vector3<f64>) -> PlanarWrench {
    PlanarWrench {
        fx_n: f.x,
        fy_n: f.y,
        m_nm: f.z,
    }
}

impl From<InvalidField> for FingertipForceSensorError {
    fn from(e: InvalidField) -> Self {
        FingertipForceSensorError::Invalid {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

fn validate(c: &FingertipForceSensorConfig) -> Result<(), FingertipForceSensorError> {
    Ok(check_fields(c)?)
}

fn check_fields(c: &FingertipForceSensorConfig) -> Result<(), InvalidField> {
    non_negative("tip_mass_kg", c.tip_mass_kg)?;
    positive("tip_radius_m", c.tip_radius_m)?;
    positive("calibration_moment_unit_m", c.calibration_moment_unit_m)?;
    non_negative("strain_noise_sigma_v", c.strain_noise_sigma_v)?;
    non_negative("adc_resolution_v", c.adc_resolution_v)?;
    if !c.tip_centre_of_mass_m.iter().all(|v| v.is_finite()) {
        reject(
            "tip_centre_of_mass_m",
            c.tip_centre_of_mass_m,
            "must be finite",
        )?;
    }
    if !c.calibration.iter().flatten().all(|v| v.is_finite()) {
        reject("calibration", c.calibration, "must be finite")?;
    }
    if !c
        .calibration_error_rel
        .iter()
        .flatten()
        .all(|v| v.is_finite() && *v > -1.0)
    {
        reject(
            "calibration_error_rel",
            c.calibration_error_rel,
            "must be finite and above −1",
        )?;
    }
    rate("rate", c.rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: Nanos = 1_000_000;

    fn ideal() -> FingertipForceSensorConfig {
        FingertipForceSensorConfig {
            strain_noise_sigma_v: 0.0,
            ..FingertipForceSensorConfig::default()
        }
    }

    fn sensor(config: FingertipForceSensorConfig) -> FingertipForceSensor {
        FingertipForceSensor::new(config, DEFAULT_NOISE_STREAM).unwrap()
    }

    /// ICS (eq 3.7 in deft's sign conventions; deft-primitives has the real one, which
    /// plants may not depend on): arc length of the contact from θ = 0, m.
    fn ics_arc_m(w: &PlanarWrench, r: f64) -> f64 {
        let f = w.fx_n.hypot(w.fy_n);
        r * (f64::atan2(-w.fy_n, -w.fx_n) + (w.m_nm / (f * r)).asin())
    }

    fn close(a: PlanarWrench, b: PlanarWrench, tol: f64) -> bool {
        (a.fx_n - b.fx_n).abs() < tol
            && (a.fy_n - b.fy_n).abs() < tol
            && (a.m_nm - b.m_nm).abs() < tol
    }

    #[test]
    fn defaults_are_the_thesis_sensor() {
        let c = FingertipForceSensorConfig::default();
        assert_eq!((c.tip_mass_kg, c.tip_radius_m), (0.035, 0.0157));
        assert_eq!(c.calibration, THESIS_CALIBRATION);
        let s = sensor(c);
        assert_eq!(s.spec().kind, SensorKind::FingertipForceTorque);
        assert_eq!(s.spec().rate.period_ns, 2 * MS);
    }

    #[test]
    fn the_printed_calibration_is_poorly_conditioned() {
        // σ = 571.2, 171.3, 28.48 (volts → N, N, N·cm): κ = 20.05.
        let k = condition_number(&THESIS_CALIBRATION);
        assert!((k - 20.052).abs() < 0.001, "{k}");
        // The figure depends on the moment's unit: in N·m it is 654.
        let mut si = THESIS_CALIBRATION;
        si[2] = si[2].map(|v| v * 0.01);
        assert!((condition_number(&si) - 653.94).abs() < 0.01);
        assert_eq!(
            condition_number(&[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]]),
            f64::INFINITY
        );

        // Through the decoding a relative error in V becomes κ times that in F at worst:
        // strain along the weakest right singular vector, error along the strongest.
        let s = sensor(ideal());
        let svd = matrix(&THESIS_CALIBRATION).svd(true, true);
        let v_t = svd.v_t.unwrap();
        let (strong, weak) = (v_t.row(0).transpose(), v_t.row(2).transpose());
        let (smax, smin) = (svd.singular_values.max(), svd.singular_values.min());
        let as_array = |v: Vector3<f64>| [v.x, v.y, v.z];
        let unit = |w: PlanarWrench| Vector3::new(w.fx_n, w.fy_n, w.m_nm / 0.01);
        let eps = 1e-3;
        let f = unit(s.decode(as_array(weak)));
        let df = unit(s.decode(as_array(weak + strong * eps))) - f;
        let gain = (df.norm() / f.norm()) / eps;
        assert!((gain - smax / smin).abs() < 1e-6 * gain, "{gain}");
    }

    #[test]
    fn a_still_noise_free_sensor_reads_the_contact_wrench_at_its_rate() {
        let mut s = sensor(ideal());
        let w = s.contact_wrench(0.19, (-2.9, 0.55));
        assert!(
            (w.m_nm - (0.0157 * 0.19f64.cos() * 0.55 + 0.0157 * 0.19f64.sin() * 2.9)).abs() < 1e-15
        );
        assert!((s.decode(s.strain_v(w)).m_nm - w.m_nm).abs() < 1e-15);
        let mut fresh = Vec::new();
        for step in 0..=10 {
            let now = step * MS / 2;
            s.step(now, w, (0.0, 0.0));
            if let Some(r) = s.read() {
                assert!(close(r.value, w, 1e-12), "{:?}", r.value);
                if r.fresh {
                    fresh.push((now, r.sampled_ns));
                }
            }
        }
        // Sampled every 2 ms, delivered 0.5 ms later.
        assert_eq!(
            fresh,
            vec![(MS / 2, 0), (5 * MS / 2, 2 * MS), (9 * MS / 2, 4 * MS)]
        );
        s.reset(1);
        assert_eq!(s.read(), None);
    }

    #[test]
    fn an_accelerating_tip_reads_like_a_contact_force_minus_m_a() {
        let s = sensor(ideal());
        let free = s.decode(s.strain_v(s.carried_wrench(PlanarWrench::default(), (1.3, -0.8))));
        assert!(
            close(
                free,
                PlanarWrench {
                    fx_n: -0.0455,
                    fy_n: 0.028,
                    m_nm: 0.0
                },
                1e-12
            ),
            "{free:?}"
        );
        // Centre of mass 5 mm out along x: tangential acceleration adds a moment.
        let offset = sensor(FingertipForceSensorConfig {
            tip_centre_of_mass_m: [0.005, 0.0],
            ..ideal()
        });
        let w = offset.carried_wrench(PlanarWrench::default(), (0.0, 2.0));
        assert!((w.m_nm - 0.005 * (-0.035 * 2.0)).abs() < 1e-15);
    }

    #[test]
    fn inertial_force_shifts_ics_by_the_expected_amount() {
        // Pin centred (θ = 0, no shear) and pin 3 mm off centre with 19 % shear (Fig
        // 3.10), grasped with 3 N, at a corner of the 2 cm square: 1.3 m/s² along the
        // surface. The tip's −m·a adds to the tangential force, turning the force's line
        // of action: θ shifts by atan(m·a / f_n) at θ = 0, 0.24 mm along the surface.
        let r = 0.0157;
        for (theta, shear) in [(0.0, 0.0), (0.19, 0.19)] {
            let (n, t) = (3.0, 3.0 * shear);
            // Force into the tip: −n along the normal, t along +θ.
            let (c, s_) = (f64::cos(theta), f64::sin(theta));
            let force = (-n * c - t * s_, -n * s_ + t * c);
            let mut s = sensor(ideal());
            let w = s.contact_wrench(theta, force);
            let a_tangential = 1.3;
            let a = (-a_tangential * s_, a_tangential * c);
            s.step(0, w, a);
            s.step(MS, w, a);
            let read = s.read().unwrap().value;
            let shift = ics_arc_m(&read, r) - ics_arc_m(&w, r);
            assert!((ics_arc_m(&w, r) - r * theta).abs() < 1e-12);
            // The line of action of (f − m·a) through the unchanged moment.
            let sensed = PlanarWrench {
                fx_n: w.fx_n - 0.035 * a.0,
                fy_n: w.fy_n - 0.035 * a.1,
                m_nm: w.m_nm,
            };
            assert!(close(read, sensed, 1e-12));
            let approx = r * 0.035 * a_tangential / n;
            assert!((approx - 0.2381e-3).abs() < 1e-7);
            // Shear changes the asin term's lever too; within 25 % of r·m·a/f_n.
            assert!(
                shift > 0.0 && (shift - approx).abs() < 0.25 * approx,
                "θ {theta}: shift {} mm vs {} mm",
                shift * 1e3,
                approx * 1e3
            );
            if theta == 0.0 {
                assert!((shift - r * f64::atan2(0.035 * a_tangential, n)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn gauge_noise_is_amplified_by_the_decoding() {
        let config = FingertipForceSensorConfig::default();
        let mut s = sensor(config);
        s.reset(7);
        let w = s.contact_wrench(0.0, (-3.0, 0.0));
        let n = 20_000u64;
        let mut sum = [0.0; 3];
        let mut sq = [0.0; 3];
        let mut arc_sq = 0.0;
        for k in 0..n {
            let now = k * 2 * MS;
            s.step(now, w, (0.0, 0.0));
            s.step(now + MS, w, (0.0, 0.0));
            let r = s.read().unwrap();
            assert!(r.fresh);
            let e = [
                r.value.fx_n - w.fx_n,
                r.value.fy_n - w.fy_n,
                r.value.m_nm - w.m_nm,
            ];
            for i in 0..3 {
                sum[i] += e[i];
                sq[i] += e[i] * e[i];
            }
            arc_sq += ics_arc_m(&r.value, 0.0157).powi(2);
        }
        // Each decoded component's σ is σ_V times the norm of its row of C (SI).
        let units = [1.0, 1.0, 0.01];
        for i in 0..3 {
            let row = THESIS_CALIBRATION[i]
                .iter()
                .map(|c| c * c)
                .sum::<f64>()
                .sqrt()
                * units[i];
            let expected = config.strain_noise_sigma_v * row;
            let sd = (sq[i] / n as f64 - (sum[i] / n as f64).powi(2)).sqrt();
            assert!(
                (sd / expected - 1.0).abs() < 0.03,
                "component {i}: {sd} vs {expected}"
            );
        }
        // 186, 385 and 434 times σ_V: 0.019 N, 0.038 N, 0.43 N·mm; ICS noise near
        // 0.09 mm at 3 N.
        let arc_rms_mm = (arc_sq / n as f64).sqrt() * 1e3;
        assert!((arc_rms_mm - 0.089).abs() < 0.005, "{arc_rms_mm}");
    }

    #[test]
    fn calibration_error_biases_the_decoded_wrench() {
        let config = FingertipForceSensorConfig {
            calibration_error_rel: [[0.0, 0.0, 0.0], [0.0, 0.0, 0.1], [0.0, 0.0, 0.0]],
            ..ideal()
        };
        let s = sensor(config);
        let w = s.contact_wrench(0.0, (-3.0, 0.0));
        let v = s.strain_v(w);
        let read = s.decode(v);
        // f_y picks up 10 % of gauge 3's contribution.
        let expected_fy = w.fy_n + 0.1 * THESIS_CALIBRATION[1][2] * v[2];
        assert!((read.fy_n - expected_fy).abs() < 1e-12 && (read.fx_n - w.fx_n).abs() < 1e-12);
        assert!((read.fy_n - w.fy_n).abs() > 1e-3);
        // A drawn error is fixed by its seed.
        let a = ideal().with_random_calibration_error(0.05, 3, 9);
        let b = ideal().with_random_calibration_error(0.05, 3, 9);
        let c = ideal().with_random_calibration_error(0.05, 4, 9);
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert!(
            a.calibration_error_rel
                .iter()
                .flatten()
                .all(|e| e.abs() < 0.3)
        );
    }

    #[test]
    fn same_seed_same_readings() {
        let run = |seed| {
            let mut s = sensor(FingertipForceSensorConfig::default());
            s.reset(seed);
            let w = s.contact_wrench(0.1, (-2.0, 0.3));
            (0..20)
                .filter_map(|k| {
                    s.step(k * MS, w, (0.1, 0.0));
                    s.read().filter(|r| r.fresh).map(|r| r.value)
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5), run(6));
    }

    #[test]
    fn bad_configs_are_rejected() {
        let bad = [
            FingertipForceSensorConfig {
                tip_mass_kg: -0.01,
                ..ideal()
            },
            FingertipForceSensorConfig {
                tip_radius_m: 0.0,
                ..ideal()
            },
            FingertipForceSensorConfig {
                strain_noise_sigma_v: f64::NAN,
                ..ideal()
            },
            FingertipForceSensorConfig {
                calibration_error_rel: [[-1.0, 0.0, 0.0], [0.0; 3], [0.0; 3]],
                ..ideal()
            },
            FingertipForceSensorConfig {
                rate: SampleRate {
                    period_ns: 0,
                    latency_ns: 0,
                },
                ..ideal()
            },
        ];
        for c in bad {
            assert!(matches!(
                FingertipForceSensor::new(c, 1),
                Err(FingertipForceSensorError::Invalid { .. })
            ));
        }
        let singular = FingertipForceSensorConfig {
            calibration: [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
            ..ideal()
        };
        let err = FingertipForceSensor::new(singular, 1).unwrap_err();
        assert!(matches!(
            err,
            FingertipForceSensorError::SingularCalibration { which: "true", .. }
        ));
        assert!(err.to_string().contains("singular"));
    }
}
