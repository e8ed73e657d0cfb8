//! The stereo rig's parameters: where the two cameras stand, what they are, how the
//! tracker samples, and how far the vision system's calibration is from the truth.
//! [`CameraConfig::default`] is the thesis rig (§4.3.1); every value's reason is at
//! its field.

use nalgebra::{Point3, Vector2};
use thiserror::Error;

use deft_framework::SampleRate;

use crate::config_check::{InvalidField, finite, non_negative, positive, rate, reject, within};

/// The tracker's frame period: 30 Hz, the RS-170 frame rate of the XC-77 (§4.3.1 and
/// DESIGN.md: vision 30 Hz; the true NTSC rate, 29.97 Hz, differs by 0.1 %, below
/// anything a run resolves).
pub const FRAME_PERIOD_NS: u64 = 33_333_333;

/// Why a [`CameraConfig`] was rejected.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("stereo cameras: `{field}` = {value} {requirement}")]
pub struct CameraError {
    /// The offending field, as a path from the config (`baseline_m`).
    pub field: &'static str,
    /// Its value as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl From<InvalidField> for CameraError {
    fn from(e: InvalidField) -> Self {
        CameraError {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

/// The stereo rig and its tracker.
///
/// Geometry: the rig's centre stands `distance_m` from `look_at_in_base_m`, in the
/// direction given by `azimuth_rad` (about base z from base +x) and `elevation_rad`
/// (above the horizontal). The two cameras sit `baseline_m` apart on the rig's
/// horizontal right–left line, and each is verged so that its optical axis passes
/// through the look-at point: both images are centred on the workspace. Image x is
/// horizontal and image y points down (no roll).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraConfig {
    /// The point both optical axes pass through, base frame, m. Default (0.35, 0, 0.25):
    /// in front of the Zebra-Zero's base at table-top working height, the middle of
    /// the reach where the §4.3 objects are presented.
    pub look_at_in_base_m: Point3<f64>,
    /// From the look-at point to the rig's centre, m. Default 1.0: the thesis's cameras
    /// see the workspace "from about 1 m"; at that range the 12.5 mm lenses cover
    /// 0.68 m × 0.51 m, and both cameras see a 0.3 m cube around the look-at point
    /// (tested), the whole reach the §4.3 tasks use.
    pub distance_m: f64,
    /// Direction of the rig from the look-at point about base z, from base +x, rad.
    /// Default 0: the rig faces the robot from in front, so the image plane is close to
    /// the base y–z plane (the jaw axis and the vertical of a horizontally approaching
    /// gripper) and the camera axis close to the approach direction, the arrangement of
    /// the §4.3.2 hand-off, where vision controls motion in the view plane and touch
    /// the translation along the camera axis.
    pub azimuth_rad: f64,
    /// Elevation of the rig above the look-at point, rad. Default 30°: cameras on stands
    /// above the table looking down on the work, so that the arm's own links, coming
    /// from behind, do not stand between them and the objects; within ±85° (a vertical
    /// view has no defined image x).
    pub elevation_rad: f64,
    /// Distance between the two optical centres, m. Default 0.3: a vergence of ±8.5° at
    /// 1 m, which keeps the two fields of view overlapping over almost their whole
    /// width while leaving depth about 2Z/b ≈ 6.7× less certain than the in-plane
    /// position (see the tests' measured figures): the weakness of stereo along the
    /// camera axis (§4.3.2: "a singularity in the stereo mapping").
    pub baseline_m: f64,
    /// The lens's focal length, m. Default 12.5 mm (§4.3.1).
    pub lens_focal_length_m: f64,
    /// Size of one CCD cell, horizontal and vertical, m. Default 11 µm × 13 µm: the
    /// Sony XC-77's 2/3-inch interline CCD (768 × 494 effective cells over
    /// 8.4 mm × 6.4 mm). Focal lengths in pixels are lens / cell: 1136 px and 962 px.
    pub cell_size_m: Vector2<f64>,
    /// Image width and height, px. Default 768 × 494, the XC-77's effective cells. We
    /// take the frame grabber to sample one pixel per CCD cell; a grabber that resamples
    /// the line (the FG101's store is not documented in the thesis) would only scale the
    /// horizontal focal length and the noise in pixels together.
    pub image_size_px: [u32; 2],
    /// When the tracker samples and how late its frame arrives. Default: every
    /// [`FRAME_PERIOD_NS`] (30 Hz), 50 ms late: the interlaced frame is read out into
    /// the grabber over one frame time (33 ms) after its exposure, then XVision's SSD
    /// trackers run on the Sun 10 and the result crosses the network to the robot host,
    /// which we put at half a frame more (§4.3.1's four-platform architecture).
    pub rate: SampleRate,
    /// Standard deviation of each tracked pixel coordinate, px, independent per
    /// coordinate, feature, camera and frame. Default 0.2: an SSD tracker that refines
    /// its template's offset by Gauss–Newton (XVision, [Hager 1995b]) settles to a
    /// fraction of a pixel on a textured patch; 0.1–0.3 px is what such trackers report.
    pub pixel_noise_sigma_px: f64,
    /// Quantum the tracked coordinates are rounded to, px (0: none). Default 0: the SSD
    /// step is computed from image gradients, so its offsets are continuous; the pixel
    /// grid shows up in `pixel_noise_sigma_px`, not as a staircase. 1.0 models a tracker
    /// that searches whole-pixel offsets only.
    pub pixel_quantum_px: f64,
    /// Frames a feature must be seen again, after it was hidden or left the image,
    /// before the tracker delivers it. Default 2: an SSD tracker that has lost its
    /// window must search for its template again over a wider region, which on the
    /// period's workstation took a frame or two before the window locked on.
    pub reacquire_frames: u32,
    /// Length of the line of sight next to the feature within which a body does not
    /// hide it, m. Default 5 mm: a tracked feature is a surface patch (an SSD template
    /// of about 11 × 11 px, 10 mm across at 1 m), so the body carrying the patch meets
    /// the line of sight at the patch itself; a body that crosses the line of sight
    /// further than the patch's half-width from it hides it. A feature on the far side
    /// of its own body is still hidden by that body's near side.
    pub occlusion_margin_m: f64,
    /// Standard deviation of the calibration's error in each camera's position, per
    /// base axis, m. Default 1 mm: what a careful hand-eye calibration of the period
    /// (Tsai–Lenz style, a calibration grid seen from the cameras) left.
    pub calibration_position_sigma_m: f64,
    /// Standard deviation of the calibration's error in each camera's orientation, per
    /// camera axis, rad. Default 0.1°: the same calibration's rotation error, which at
    /// 1 m alone moves a triangulated point by about 2 mm in-plane and, through the
    /// vergence, several mm in depth.
    pub calibration_rotation_sigma_rad: f64,
    /// Standard deviation of the calibration's relative error in each camera's focal
    /// length (u and v scaled together: the cell aspect ratio comes from the data
    /// sheet), dimensionless. Default 0.5 %: a focal length fitted from a planar grid
    /// at one range trades off against the camera's distance.
    pub calibration_focal_sigma: f64,
    /// Seed of the calibration error, or `None` to draw it from the run's seed. Default
    /// `None`: every run's seed gives a different rig, so results are held over
    /// calibrations as well as pixel noise; `Some(s)` keeps one rig for every run, as one
    /// laboratory calibration served all of the thesis's trials.
    pub calibration_seed: Option<u64>,
}

impl Default for CameraConfig {
    fn default() -> Self {
        CameraConfig {
            look_at_in_base_m: Point3::new(0.35, 0.0, 0.25),
            distance_m: 1.0,
            azimuth_rad: 0.0,
            elevation_rad: 30f64.to_radians(),
            baseline_m: 0.3,
            lens_focal_length_m: 0.0125,
            cell_size_m: Vector2::new(11e-6, 13e-6),
            image_size_px: [768, 494],
            rate: SampleRate {
                period_ns: FRAME_PERIOD_NS,
                latency_ns: 50_000_000,
            },
            pixel_noise_sigma_px: 0.2,
            pixel_quantum_px: 0.0,
            reacquire_frames: 2,
            occlusion_margin_m: 0.005,
            calibration_position_sigma_m: 0.001,
            calibration_rotation_sigma_rad: 0.1f64.to_radians(),
            calibration_focal_sigma: 0.005,
            calibration_seed: None,
        }
    }
}

/// Largest elevation either way, rad (85°): looking straight down or up leaves the
/// image's horizontal undefined.
pub const MAX_ELEVATION_RAD: f64 = 85.0 * std::f64::consts::PI / 180.0;

impl CameraConfig {
    /// The same rig with perfect cameras: no pixel noise, no quantisation and an exact
    /// calibration (for tests and for separating the effects).
    pub fn ideal() -> Self {
        CameraConfig {
            pixel_noise_sigma_px: 0.0,
            pixel_quantum_px: 0.0,
            calibration_position_sigma_m: 0.0,
            calibration_rotation_sigma_rad: 0.0,
            calibration_focal_sigma: 0.0,
            ..CameraConfig::default()
        }
    }

    /// Focal length in pixels along u and v: lens focal length over cell size.
    pub fn focal_px(&self) -> Vector2<f64> {
        Vector2::new(
            self.lens_focal_length_m / self.cell_size_m.x,
            self.lens_focal_length_m / self.cell_size_m.y,
        )
    }

    /// Image width and height, px.
    pub fn image_size(&self) -> Vector2<f64> {
        Vector2::new(
            f64::from(self.image_size_px[0]),
            f64::from(self.image_size_px[1]),
        )
    }

    /// Accepts the config or names the first field that is out of range.
    pub fn validate(&self) -> Result<(), CameraError> {
        let p = &self.look_at_in_base_m;
        if !p.iter().all(|c| c.is_finite()) {
            reject("look_at_in_base_m", p, "must be finite")?;
        }
        positive("distance_m", self.distance_m)?;
        finite("azimuth_rad", self.azimuth_rad)?;
        within(
            "elevation_rad",
            self.elevation_rad,
            -MAX_ELEVATION_RAD,
            MAX_ELEVATION_RAD,
        )?;
        positive("baseline_m", self.baseline_m)?;
        if self.baseline_m >= 2.0 * self.distance_m {
            // The cameras would stand beside the look-at point or beyond it.
            reject(
                "baseline_m",
                self.baseline_m,
                "must be less than twice distance_m",
            )?;
        }
        positive("lens_focal_length_m", self.lens_focal_length_m)?;
        if !self
            .cell_size_m
            .iter()
            .all(|c| c.is_finite() && *c > 0.0 && *c < 1e-3)
        {
            reject(
                "cell_size_m",
                self.cell_size_m,
                "must be positive and below 1 mm on both axes",
            )?;
        }
        if self.image_size_px.contains(&0) {
            reject("image_size_px", self.image_size_px, "must be at least 1 px")?;
        }
        rate("rate", self.rate)?;
        non_negative("pixel_noise_sigma_px", self.pixel_noise_sigma_px)?;
        non_negative("pixel_quantum_px", self.pixel_quantum_px)?;
        non_negative("occlusion_margin_m", self.occlusion_margin_m)?;
        non_negative(
            "calibration_position_sigma_m",
            self.calibration_position_sigma_m,
        )?;
        // Errors are drawn per axis as a rotation vector: beyond about a radian the
        // "small error" model means nothing.
        within(
            "calibration_rotation_sigma_rad",
            self.calibration_rotation_sigma_rad,
            0.0,
            0.5,
        )?;
        // A relative focal error near 1 could make a drawn focal length negative.
        within(
            "calibration_focal_sigma",
            self.calibration_focal_sigma,
            0.0,
            0.1,
        )?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_valid_and_its_focal_lengths_are_lens_over_cell() {
        let c = CameraConfig::default();
        assert_eq!(c.validate(), Ok(()));
        assert_eq!(CameraConfig::ideal().validate(), Ok(()));
        let f = c.focal_px();
        assert!((f.x - 1136.36).abs() < 0.01, "{f}");
        assert!((f.y - 961.54).abs() < 0.01, "{f}");
    }

    #[test]
    fn bad_fields_are_named() {
        let field = |c: CameraConfig| c.validate().unwrap_err().field;
        let d = CameraConfig::default();
        assert_eq!(
            field(CameraConfig {
                distance_m: 0.0,
                ..d
            }),
            "distance_m"
        );
        assert_eq!(
            field(CameraConfig {
                elevation_rad: 1.6,
                ..d
            }),
            "elevation_rad"
        );
        assert_eq!(
            field(CameraConfig {
                baseline_m: 2.5,
                ..d
            }),
            "baseline_m"
        );
        assert_eq!(
            field(CameraConfig {
                image_size_px: [0, 494],
                ..d
            }),
            "image_size_px"
        );
        assert_eq!(
            field(CameraConfig {
                look_at_in_base_m: Point3::new(f64::NAN, 0.0, 0.0),
                ..d
            }),
            "look_at_in_base_m"
        );
        assert_eq!(
            field(CameraConfig {
                rate: SampleRate {
                    period_ns: 0,
                    latency_ns: 0
                },
                ..d
            }),
            "rate"
        );
        assert_eq!(
            field(CameraConfig {
                calibration_focal_sigma: 0.5,
                ..d
            }),
            "calibration_focal_sigma"
        );
        let message = CameraConfig {
            pixel_noise_sigma_px: -1.0,
            ..d
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(
            message,
            "stereo cameras: `pixel_noise_sigma_px` = -1.0 must not be negative"
        );
    }
}
