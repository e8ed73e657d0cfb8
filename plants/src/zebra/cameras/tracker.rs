//! The feature tracker (XVision SSD tracking, §4.3.1): at each frame, each feature's
//! projection through the true cameras with seeded sub-pixel noise, lost while hidden
//! or out of the image and delivered again only after a reacquisition delay; frames
//! carry the calibrated rig.

use nalgebra::{Point3, Vector2};

use deft_framework::{
    N_CAMERAS, N_FEATURES, Nanos, SampledChannel, SensorKind, SensorSpec, Stamped, StereoRig,
    VisionFrame,
};

use super::config::{CameraConfig, CameraError};
use super::occlusion::hidden;
use super::rig::{calibrated_rig, true_rig};
use crate::noise::{NoiseSource, quantise};
use crate::zebra::interface::Occluders;

/// Noise stream of the tracked pixels.
const PIXEL_STREAM: u64 = 0x5a45_4200;
/// Noise stream of the calibration error.
const CALIBRATION_STREAM: u64 = 0x5a45_4210;

/// What the cameras image at one frame.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    /// Where each feature truly is, base frame, m, indexed by `Feature::index` (`None`:
    /// the scene has no such feature).
    pub points_in_base: [Option<Point3<f64>>; N_FEATURES],
    /// The bodies that can hide them.
    pub occluders: &'a Occluders,
}

/// One camera's tracker of one feature.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Track {
    /// Its template is locked on: each frame that sees the feature delivers it.
    Locked,
    /// Lost; the feature has been seen in this many frames since it was last hidden.
    Searching {
        /// Consecutive frames that have seen the feature.
        seen_frames: u32,
    },
}

/// Two calibrated cameras and their SSD feature tracker.
#[derive(Clone, Debug)]
pub struct StereoTracker {
    config: CameraConfig,
    truth: StereoRig,
    calibrated: StereoRig,
    tracks: [[Track; N_FEATURES]; N_CAMERAS],
    pixel_noise: NoiseSource,
    channel: SampledChannel<VisionFrame>,
}

impl StereoTracker {
    /// The rig `config` describes, reset for seed 0.
    pub fn new(config: &CameraConfig) -> Result<Self, CameraError> {
        config.validate()?;
        let truth = true_rig(config);
        let mut tracker = StereoTracker {
            config: *config,
            truth,
            calibrated: truth,
            tracks: [[Track::Locked; N_FEATURES]; N_CAMERAS],
            pixel_noise: NoiseSource::new(0, PIXEL_STREAM),
            channel: SampledChannel::new(config.rate),
        };
        tracker.reset(0);
        Ok(tracker)
    }

    /// Starts a run with `seed`: forgets every frame, draws the calibration error (from
    /// `calibration_seed` if the config fixes one) and the pixel noise afresh, and locks
    /// every tracker on (the operator initialises the templates on the first image, as
    /// XVision's user does).
    pub fn reset(&mut self, seed: u64) {
        self.channel.reset();
        self.pixel_noise.reseed(seed);
        let calibration_seed = self.config.calibration_seed.unwrap_or(seed);
        let mut noise = NoiseSource::new(calibration_seed, CALIBRATION_STREAM);
        self.calibrated = calibrated_rig(&self.truth, &self.config, &mut noise);
        self.tracks = [[Track::Locked; N_FEATURES]; N_CAMERAS];
    }

    /// Samples if a frame is due, asking `scene` for what it images only then: the
    /// scene is assembled at the frame rate (30 Hz), not on every physics step, as
    /// [`SampledChannel::step`] measures only when a sample is due.
    pub fn step<'s>(&mut self, now_ns: Nanos, scene: impl FnOnce() -> Scene<'s>) {
        let StereoTracker {
            config,
            truth,
            calibrated,
            tracks,
            pixel_noise,
            channel,
        } = self;
        channel.step(now_ns, || {
            let Scene {
                points_in_base,
                occluders,
            } = scene();
            let mut frame = VisionFrame {
                rig: *calibrated,
                pixels_px: [[None; N_FEATURES]; N_CAMERAS],
            };
            for (c, camera) in truth.cameras.iter().enumerate() {
                let eye = Point3::from(camera.camera_in_base.translation.vector);
                for (k, point) in points_in_base.iter().enumerate() {
                    // Drawn for every feature every frame, seen or not, so one feature's
                    // visibility does not shift another's noise.
                    let noise = Vector2::new(
                        pixel_noise.gaussian(config.pixel_noise_sigma_px),
                        pixel_noise.gaussian(config.pixel_noise_sigma_px),
                    );
                    let seen = point.and_then(|p| {
                        let px = camera.project(&p)?;
                        (!hidden(&eye, &p, occluders, config.occlusion_margin_m)).then_some(px)
                    });
                    let delivered = track(&mut tracks[c][k], seen.is_some(), config);
                    frame.pixels_px[c][k] = seen.filter(|_| delivered).map(|px| {
                        let q = config.pixel_quantum_px;
                        Vector2::new(quantise(px.x + noise.x, q), quantise(px.y + noise.y, q))
                    });
                }
            }
            frame
        });
    }

    /// The newest frame that has arrived, marked fresh if it arrived since the previous
    /// read.
    pub fn read(&mut self) -> Option<Stamped<VisionFrame>> {
        self.channel.read()
    }

    /// The sensor as the plant's spec lists it.
    pub fn spec(&self) -> SensorSpec {
        SensorSpec {
            kind: SensorKind::StereoCamera,
            rate: self.config.rate,
        }
    }

    /// The configuration.
    pub fn config(&self) -> &CameraConfig {
        &self.config
    }

    /// The true cameras, which image the scene.
    pub fn true_rig(&self) -> &StereoRig {
        &self.truth
    }

    /// The calibrated cameras the frames carry (this run's calibration error).
    pub fn calibrated_rig(&self) -> &StereoRig {
        &self.calibrated
    }
}

/// Advances one tracker by a frame that does (`seen`) or does not see its feature;
/// returns whether the frame delivers the feature.
fn track(track: &mut Track, seen: bool, config: &CameraConfig) -> bool {
    *track = match (*track, seen) {
        (_, false) => Track::Searching { seen_frames: 0 },
        (Track::Locked, true) => Track::Locked,
        (Track::Searching { seen_frames }, true) if seen_frames >= config.reacquire_frames => {
            Track::Locked
        }
        (Track::Searching { seen_frames }, true) => Track::Searching {
            seen_frames: seen_frames + 1,
        },
    };
    *track == Track::Locked
}
