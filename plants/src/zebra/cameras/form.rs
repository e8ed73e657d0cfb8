//! The stereo rig as a scenario file writes it: [`CamerasForm`] (`Cameras(...)`, the
//! value of `ZebraZero(cameras: ...)`), mapped onto a [`CameraConfig`].

use nalgebra::{Point3, Vector2};

use deft_framework::SampleRate;
use deft_framework::form::check::{
    at_most, duration, magnitude_at_most, nanos_at, non_negative, positive, positive_pair,
};
use deft_framework::form::{FormError, Seg};

use super::config::{CameraConfig, CameraError};
use crate::form_time::period;

deft_framework::form! {
    /// The Zebra-Zero's two calibrated cameras and their feature tracker (§4.3.1): two
    /// Sony XC-77 CCDs with 12.5 mm lenses about 1 m from the workspace, both verged on
    /// `look_at`, tracking each feature by SSD at 30 Hz with sub-pixel noise and a
    /// latency. A feature is lost while a body hides it or it leaves the image, and is
    /// delivered again `reacquire_frames` frames after it reappears. Frames carry the
    /// calibrated cameras, which differ from the true ones by a seeded calibration
    /// error.
    CamerasForm as "Cameras" {
        /// The point both optical axes pass through, base frame, m (the middle of the
        /// arm's working reach at table-top height).
        look_at: (f64, f64, f64) = (0.35, 0.0, 0.25),
        /// From `look_at` to the middle between the cameras, m (the thesis: about 1 m).
        #[check(positive)]
        distance: f64 = 1.0,
        /// Direction of the cameras from `look_at` about base z, from base +x, degrees
        /// (0: facing the robot from in front, the image plane near the base y–z plane).
        azimuth_deg: f64 = 0.0,
        /// Height of the cameras' direction above the horizontal, degrees (looking down
        /// on the work), at most ±85.
        #[check(magnitude_at_most(85.0))]
        elevation_deg: f64 = 30.0,
        /// Distance between the optical centres, m, less than twice `distance`.
        #[check(positive)]
        baseline: f64 = 0.3,
        /// Focal length of the lenses, m (the thesis: 12.5 mm).
        #[check(positive)]
        focal_length: f64 = 0.0125,
        /// Size of a CCD cell, horizontal and vertical, m (XC-77: 11 µm × 13 µm), each
        /// below 1 mm.
        #[check(cell_size_check)]
        cell_size: (f64, f64) = (11e-6, 13e-6),
        /// Image width and height, px (XC-77: 768 × 494 effective cells).
        #[check(image_size_check)]
        image_size: (u32, u32) = (768, 494),
        /// Frame rate of the tracker, Hz.
        #[check(positive)]
        rate_hz: f64 = 30.0,
        /// From a frame's exposure to its delivery, s (read-out, SSD tracking, network).
        #[check(duration)]
        latency: f64 = 0.05,
        /// Standard deviation of each tracked pixel coordinate, px (SSD: sub-pixel).
        #[check(non_negative)]
        pixel_noise: f64 = 0.2,
        /// Quantum the tracked coordinates are rounded to, px (0: none; 1: a tracker
        /// that searches whole-pixel offsets only).
        #[check(non_negative)]
        pixel_quantum: f64 = 0.0,
        /// Frames a lost feature must be seen again before it is delivered (the SSD
        /// tracker re-finding its template).
        reacquire_frames: u32 = 2,
        /// Length of the line of sight next to a feature within which a body does not
        /// hide it (the feature's own surface patch), m.
        #[check(non_negative)]
        occlusion_margin: f64 = 0.005,
        /// Standard deviation of the calibration's camera position error per axis, m.
        #[check(non_negative)]
        calibration_position_error: f64 = 0.001,
        /// Standard deviation of the calibration's camera orientation error per axis,
        /// degrees, at most 28.
        #[check(rotation_error)]
        calibration_rotation_error_deg: f64 = 0.1,
        /// Standard deviation of the calibration's relative focal length error, at
        /// most 0.1.
        #[check(focal_error)]
        calibration_focal_error: f64 = 0.005,
        /// Seed of the calibration error, or `None` to draw it from the run's seed
        /// (`Some(n)`: one rig for every run, as one laboratory calibration).
        calibration_seed: Option<u64> = None,
    }
}

/// `#[check(cell_size_check)]`: both sides positive and below 1 mm.
fn cell_size_check(name: &'static str, v: &(f64, f64)) -> Result<(), FormError> {
    positive_pair(name, v)?;
    if v.0 < 1e-3 && v.1 < 1e-3 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` is a CCD cell's size in metres, below 1 mm: got ({}, {})",
            v.0, v.1
        ))
        .with_help("the XC-77's cells are (11e-6, 13e-6)"))
    }
}

/// `#[check(image_size_check)]`: at least one pixel each way.
fn image_size_check(name: &'static str, v: &(u32, u32)) -> Result<(), FormError> {
    if v.0 > 0 && v.1 > 0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be at least 1 px each way, got ({}, {})",
            v.0, v.1
        )))
    }
}

/// `#[check(rotation_error)]`: a small angle, 0 to 28° (0.5 rad).
fn rotation_error(name: &'static str, x: &f64) -> Result<(), FormError> {
    non_negative(name, x)?;
    at_most(28.0)(name, x)
}

/// `#[check(focal_error)]`: a small fraction, 0 to 0.1.
fn focal_error(name: &'static str, x: &f64) -> Result<(), FormError> {
    non_negative(name, x)?;
    at_most(0.1)(name, x)
}

impl CamerasForm {
    /// The rig's configuration; a field the file does not set keeps its documented
    /// default. Errors are placed at the field that gave the value.
    pub fn config(&self) -> Result<CameraConfig, FormError> {
        let (x, y, z) = self.look_at;
        let config = CameraConfig {
            look_at_in_base_m: Point3::new(x, y, z),
            distance_m: self.distance,
            azimuth_rad: self.azimuth_deg.to_radians(),
            elevation_rad: self.elevation_deg.to_radians(),
            baseline_m: self.baseline,
            lens_focal_length_m: self.focal_length,
            cell_size_m: Vector2::new(self.cell_size.0, self.cell_size.1),
            image_size_px: [self.image_size.0, self.image_size.1],
            rate: SampleRate {
                period_ns: period(self.rate_hz, "rate_hz")?,
                latency_ns: nanos_at("latency", self.latency)?,
            },
            pixel_noise_sigma_px: self.pixel_noise,
            pixel_quantum_px: self.pixel_quantum,
            reacquire_frames: self.reacquire_frames,
            occlusion_margin_m: self.occlusion_margin,
            calibration_position_sigma_m: self.calibration_position_error,
            calibration_rotation_sigma_rad: self.calibration_rotation_error_deg.to_radians(),
            calibration_focal_sigma: self.calibration_focal_error,
            calibration_seed: self.calibration_seed,
        };
        config.validate().map_err(located)?;
        Ok(config)
    }
}

/// A config error placed at the file's field that gave the value.
fn located(e: CameraError) -> FormError {
    let field = match e.field {
        "look_at_in_base_m" => "look_at",
        "distance_m" => "distance",
        "azimuth_rad" => "azimuth_deg",
        "elevation_rad" => "elevation_deg",
        "baseline_m" => "baseline",
        "lens_focal_length_m" => "focal_length",
        "cell_size_m" => "cell_size",
        "image_size_px" => "image_size",
        "rate" => "rate_hz",
        "pixel_noise_sigma_px" => "pixel_noise",
        "pixel_quantum_px" => "pixel_quantum",
        "occlusion_margin_m" => "occlusion_margin",
        "calibration_position_sigma_m" => "calibration_position_error",
        "calibration_rotation_sigma_rad" => "calibration_rotation_error_deg",
        "calibration_focal_sigma" => "calibration_focal_error",
        other => other,
    };
    let message = if field == "baseline" {
        format!(
            "`baseline` {} m must be less than twice `distance`",
            e.value
        )
    } else {
        format!("`{field}` = {} {}", e.value, e.requirement)
    };
    FormError::new(message).at(&[Seg::Field(field)])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<CamerasForm, ron::error::SpannedError> {
        ron::Options::default().from_str(text)
    }

    #[test]
    fn the_default_form_is_the_default_rig() {
        let form = read("Cameras()").unwrap();
        assert_eq!(form, CamerasForm::default());
        assert_eq!(form.config().unwrap(), CameraConfig::default());
    }

    #[test]
    fn fields_map_with_their_units() {
        let form = read(
            "Cameras(look_at: (0.4, 0.1, 0.2), azimuth_deg: 90.0, elevation_deg: 20.0, \
             baseline: 0.25, rate_hz: 15.0, latency: 0.1, reacquire_frames: 0, \
             calibration_rotation_error_deg: 0.2, calibration_seed: Some(7))",
        )
        .unwrap();
        let c = form.config().unwrap();
        assert_eq!(c.look_at_in_base_m, Point3::new(0.4, 0.1, 0.2));
        assert!((c.azimuth_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((c.elevation_rad - 20f64.to_radians()).abs() < 1e-15);
        assert_eq!(c.baseline_m, 0.25);
        assert_eq!(c.rate.period_ns, 66_666_667);
        assert_eq!(c.rate.latency_ns, 100_000_000);
        assert_eq!(c.reacquire_frames, 0);
        assert!((c.calibration_rotation_sigma_rad - 0.2f64.to_radians()).abs() < 1e-15);
        assert_eq!(c.calibration_seed, Some(7));
    }

    #[test]
    fn every_field_written_out_is_the_default_rig() {
        let form = read(
            "Cameras(
                look_at: (0.35, 0.0, 0.25),
                distance: 1.0,
                azimuth_deg: 0.0,
                elevation_deg: 30.0,
                baseline: 0.3,
                focal_length: 0.0125,
                cell_size: (11e-6, 13e-6),
                image_size: (768, 494),
                rate_hz: 30.0,
                latency: 0.05,
                pixel_noise: 0.2,
                pixel_quantum: 0.0,
                reacquire_frames: 2,
                occlusion_margin: 0.005,
                calibration_position_error: 0.001,
                calibration_rotation_error_deg: 0.1,
                calibration_focal_error: 0.005,
                calibration_seed: None,
            )",
        )
        .unwrap();
        assert_eq!(form.config().unwrap(), CameraConfig::default());
    }

    #[test]
    fn bad_values_are_errors_at_their_field() {
        let err = read("Cameras(\n  elevation_deg: 90.0)").unwrap_err();
        assert!(
            err.code.to_string().contains("elevation_deg"),
            "{}",
            err.code
        );
        assert_eq!(err.span.start.line, 2);
        let err = read("Cameras(cell_size: (0.011, 0.013))").unwrap_err();
        assert!(err.code.to_string().contains("below 1 mm"), "{}", err.code);
        let err = read("Cameras(image_size: (0, 494))").unwrap_err();
        assert!(
            err.code.to_string().contains("at least 1 px"),
            "{}",
            err.code
        );
        let err = read("Cameras(pixel_nosie: 0.1)").unwrap_err();
        assert!(err.code.to_string().contains("pixel_noise"), "{}", err.code);
        // Across fields: found when the config is made, placed at `baseline`.
        let e = read("Cameras(distance: 0.1, baseline: 0.3)")
            .unwrap()
            .config()
            .unwrap_err();
        assert_eq!(e.at, vec![Seg::Field("baseline")]);
        assert!(e.message.contains("twice `distance`"), "{}", e.message);
    }
}
