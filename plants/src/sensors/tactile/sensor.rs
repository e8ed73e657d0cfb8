//! A complete tactile array sensor as a plant owns it per fingertip: mechanics,
//! electronics, calibration, and the sampled channel that delivers its frames.

use deft_framework::{Nanos, SampleRate, SampledChannel, Stamped, TactileFrame};

use super::array::TactileArray;
use super::config::{TactileArrayConfig, TactileConfigError, TaxelMap};
use super::contact::TactileContact;
use super::electronics::{AirChamber, CalibrationError, TactileCalibration, TactileElectronics};
use crate::noise::NoiseSource;

/// Noise stream of the lab in which a unit is calibrated (its seed is the unit id).
const LAB_STREAM: u64 = 0x7AC7_CA1B;

/// Why a tactile sensor could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TactileError {
    /// The configuration is invalid.
    #[error(transparent)]
    Config(#[from] TactileConfigError),
    /// The calibration failed.
    #[error(transparent)]
    Calibration(#[from] CalibrationError),
}

/// One fingertip's tactile array sensor.
///
/// The plant calls [`TactileSensor::step`] after every physics step with the true
/// contacts; the sensor scans when a scan is due (at
/// [`TactileArrayConfig::scan_rate_hz`], the first at time 0), and delivers each frame
/// after [`TactileArrayConfig::latency_s`]. [`TactileSensor::read`] gives the latest
/// delivered frame, calibrated with the gain matrix and baselines from the air-chamber
/// calibration done when the sensor was built. Stepping and reading allocate nothing.
///
/// Two seeds: `unit_id` is the physical unit (its gains and baselines, and the noise of
/// its calibration), fixed across runs; the run seed of [`TactileSensor::reset`] drives
/// the electrical noise in operation, on the channel's own `noise_stream`.
#[derive(Clone, Debug)]
pub struct TactileSensor {
    array: TactileArray,
    electronics: TactileElectronics,
    calibration: TactileCalibration,
    channel: SampledChannel<TactileFrame>,
    noise: NoiseSource,
}

impl TactileSensor {
    /// Builds unit `unit_id` to `config`, calibrates it in the air chamber the config
    /// names, and seeds its noise for a run with seed 0 on `noise_stream`.
    pub fn new(
        config: &TactileArrayConfig,
        unit_id: u64,
        noise_stream: u64,
    ) -> Result<Self, TactileError> {
        Self::with_array(TactileArray::new(config)?, unit_id, noise_stream)
    }

    /// As [`Self::new`], on an already built array (a clone shares its tables).
    pub fn with_array(
        array: TactileArray,
        unit_id: u64,
        noise_stream: u64,
    ) -> Result<Self, TactileError> {
        let config = *array.config();
        let electronics = TactileElectronics::manufacture(&config, unit_id);
        let mut lab = NoiseSource::new(unit_id, LAB_STREAM);
        let calibration = AirChamber::from_config(&config).calibrate(&electronics, &mut lab)?;
        Ok(TactileSensor {
            array,
            electronics,
            calibration,
            channel: SampledChannel::new(config.sample_rate()),
            noise: NoiseSource::new(0, noise_stream),
        })
    }

    /// The sensor's configuration.
    pub fn config(&self) -> &TactileArrayConfig {
        self.array.config()
    }

    /// The mechanics (for noise-free loads and patches).
    pub fn array(&self) -> &TactileArray {
        &self.array
    }

    /// The electronics (the true gains and baselines).
    pub fn electronics(&self) -> &TactileElectronics {
        &self.electronics
    }

    /// The calibration applied to every frame.
    pub fn calibration(&self) -> &TactileCalibration {
        &self.calibration
    }

    /// Replaces the calibration (e.g. with [`TactileCalibration::nominal`] for an
    /// uncalibrated sensor, or with a fresh [`AirChamber::calibrate`]).
    pub fn set_calibration(&mut self, calibration: TactileCalibration) {
        self.calibration = calibration;
    }

    /// The scan period and latency.
    pub fn rate(&self) -> SampleRate {
        self.channel.rate()
    }

    /// Starts a run with `seed`: forgets every frame (the next scan is at time 0) and
    /// restarts the electrical noise. The unit and its calibration are unchanged.
    pub fn reset(&mut self, seed: u64) {
        self.channel.reset();
        self.noise.reseed(seed);
    }

    /// Advances the sensor to `now_ns` under the true `contacts`: scans if a scan is
    /// due, and delivers what the latency allows.
    pub fn step(&mut self, now_ns: Nanos, contacts: &[TactileContact]) {
        let TactileSensor {
            array,
            electronics,
            calibration,
            channel,
            noise,
        } = self;
        channel.step(now_ns, || {
            Self::measure(array, electronics, calibration, noise, contacts)
        });
    }

    /// The latest delivered frame, marked fresh on the first read after its delivery.
    pub fn read(&mut self) -> Option<Stamped<TactileFrame>> {
        self.channel.read()
    }

    /// One scan now, outside the schedule (for tests and tools): the calibrated frame the
    /// sensor would report under `contacts`. Draws noise like a scheduled scan.
    pub fn scan(&mut self, contacts: &[TactileContact]) -> TactileFrame {
        Self::measure(
            &self.array,
            &self.electronics,
            &self.calibration,
            &mut self.noise,
            contacts,
        )
    }

    /// One scan of the raw outputs, V, with the sensing plane under `pressure_pa`.
    pub fn scan_volts(&mut self, pressure_pa: &TaxelMap) -> TaxelMap {
        self.electronics.scan(pressure_pa, &mut self.noise)
    }

    fn measure(
        array: &TactileArray,
        electronics: &TactileElectronics,
        calibration: &TactileCalibration,
        noise: &mut NoiseSource,
        contacts: &[TactileContact],
    ) -> TactileFrame {
        let volts = electronics.scan(&array.load(contacts), noise);
        array.frame(calibration.apply(&volts))
    }
}
