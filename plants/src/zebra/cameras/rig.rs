//! The two true cameras a [`CameraConfig`] places, and the calibrated models the vision
//! system believes, which differ from them by a seeded calibration error.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};

use deft_framework::{N_CAMERAS, PinholeCamera, StereoRig};

use super::config::CameraConfig;
use crate::noise::NoiseSource;

/// The true cameras, left (index 0) then right, as seen from behind them.
pub fn true_rig(config: &CameraConfig) -> StereoRig {
    let (az, el) = (config.azimuth_rad, config.elevation_rad);
    let towards_rig = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
    let centre = config.look_at_in_base_m + config.distance_m * towards_rig;
    // The rig's horizontal right: image x of a camera at the centre looking at the
    // look-at point with image y down (down × forward, forward = −towards_rig).
    let right = Vector3::new(0.0, 0.0, -1.0)
        .cross(&-towards_rig)
        .normalize();
    let half = 0.5 * config.baseline_m * right;
    let camera = |optical_centre: Point3<f64>| PinholeCamera {
        camera_in_base: Isometry3::from_parts(
            Translation3::from(optical_centre.coords),
            // Optical axis at the look-at point, image y as near straight down as the
            // axis allows (no roll).
            UnitQuaternion::face_towards(
                &(config.look_at_in_base_m - optical_centre),
                &-Vector3::z(),
            ),
        ),
        focal_px: config.focal_px(),
        principal_px: 0.5 * config.image_size(),
        image_size_px: config.image_size(),
    };
    StereoRig {
        cameras: [camera(centre - half), camera(centre + half)],
    }
}

/// The calibration of `truth`: each camera moved by a Gaussian position error (σ per
/// base axis), turned by a Gaussian rotation vector (σ per camera axis) and its focal
/// length scaled by a Gaussian relative error, all drawn from `noise` in a fixed order
/// (so a zero σ on one term does not change the others' draws).
pub fn calibrated_rig(
    truth: &StereoRig,
    config: &CameraConfig,
    noise: &mut NoiseSource,
) -> StereoRig {
    let mut rig = *truth;
    for camera in rig.cameras.iter_mut().take(N_CAMERAS) {
        let mut draw3 = |sigma: f64| {
            Vector3::new(
                noise.gaussian(sigma),
                noise.gaussian(sigma),
                noise.gaussian(sigma),
            )
        };
        let dp = draw3(config.calibration_position_sigma_m);
        let dtheta = draw3(config.calibration_rotation_sigma_rad);
        let scale = 1.0 + noise.gaussian(config.calibration_focal_sigma);
        let pose = camera.camera_in_base;
        camera.camera_in_base = Isometry3::from_parts(
            Translation3::from(pose.translation.vector + dp),
            // A rotation about the camera's own axes: applied on the right.
            pose.rotation * UnitQuaternion::from_scaled_axis(dtheta),
        );
        camera.focal_px = Vector2::new(camera.focal_px.x * scale, camera.focal_px.y * scale);
    }
    rig
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_optical_axes_pass_through_the_look_at_point() {
        let config = CameraConfig::default();
        let rig = true_rig(&config);
        for camera in &rig.cameras {
            let px = camera.project(&config.look_at_in_base_m).unwrap();
            assert!((px - camera.principal_px).norm() < 1e-9, "{px}");
        }
        let [left, right] = rig.cameras;
        let baseline =
            left.camera_in_base.translation.vector - right.camera_in_base.translation.vector;
        assert!((baseline.norm() - config.baseline_m).abs() < 1e-12);
        assert!(baseline.z.abs() < 1e-12, "the baseline is horizontal");
        // Facing the robot from +x: the left camera (seen from behind) is on base −y.
        assert!(left.camera_in_base.translation.vector.y < 0.0);
        // Rig centre 1 m from the look-at point, 30° up.
        let centre = 0.5
            * (left.camera_in_base.translation.vector + right.camera_in_base.translation.vector);
        let d = centre - config.look_at_in_base_m.coords;
        assert!((d.norm() - 1.0).abs() < 1e-12);
        assert!((d.z - 0.5).abs() < 1e-12);
    }

    #[test]
    fn image_y_points_down_and_x_to_the_right() {
        let config = CameraConfig::default();
        let rig = true_rig(&config);
        let at = config.look_at_in_base_m;
        for camera in &rig.cameras {
            let c = camera.principal_px;
            let above = camera
                .project(&(at + Vector3::new(0.0, 0.0, 0.05)))
                .unwrap();
            assert!(above.y < c.y, "a point above images higher");
            // Facing −x, the viewer's right is base +y.
            let right = camera
                .project(&(at + Vector3::new(0.0, 0.05, 0.0)))
                .unwrap();
            assert!(right.x > c.x);
            // No roll: image x is horizontal.
            let image_x = camera.camera_in_base.rotation * Vector3::x();
            assert!(image_x.z.abs() < 1e-12, "{image_x}");
        }
    }

    #[test]
    fn both_cameras_see_a_0_3_m_cube_of_workspace_around_the_look_at_point() {
        let config = CameraConfig::default();
        let rig = true_rig(&config);
        for corner in 0..8 {
            let sign = |bit: usize| {
                if corner & (1 << bit) == 0 {
                    -0.15
                } else {
                    0.15
                }
            };
            let p = config.look_at_in_base_m + Vector3::new(sign(0), sign(1), sign(2));
            for (c, camera) in rig.cameras.iter().enumerate() {
                assert!(camera.project(&p).is_some(), "camera {c} misses corner {p}");
            }
        }
        // Far outside: not imaged.
        let aside = config.look_at_in_base_m + Vector3::new(0.0, 0.5, 0.0);
        assert!(rig.cameras.iter().all(|c| c.project(&aside).is_none()));
    }
}
