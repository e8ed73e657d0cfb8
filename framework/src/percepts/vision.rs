//! What a stereo vision system delivers (§4.2.1, §4.3.1): the image positions of named
//! features in two calibrated pinhole cameras, with the calibration itself.
//!
//! The calibration travels with every frame so that a primitive can form the stereo
//! image error and image Jacobian (eq 4.1–4.2) without knowing the plant: the cameras
//! here are the *calibrated* models the vision system believes, which a plant may make
//! differ from its true cameras.
//!
//! Frames: a camera's frame has its origin at the optical centre, z along the optical
//! axis (out of the lens), x to the right of the image and y down it; pixel `(u, v)` is
//! `(f_u·x/z + c_u, f_v·y/z + c_v)`.

use nalgebra::{Isometry3, Matrix2x3, Matrix3, Point3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Cameras of a stereo rig.
pub const N_CAMERAS: usize = 2;

/// The features a tracker can follow, by what they are on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Feature {
    /// The gripper's set-point: a tracked point on the gripper, which the plant places
    /// at the tool frame origin (midway between the fingertips).
    Setpoint,
    /// The point of the object where it is to be grasped.
    GraspPoint,
    /// First end of a straight edge of the object.
    EdgeStart,
    /// Second end of that edge.
    EdgeEnd,
    /// A point on the gripper on the tool's approach (z) axis, nearer the wrist.
    ToolLineStart,
    /// A second point on the tool's approach axis, nearer the fingertips.
    ToolLineEnd,
}

/// Number of [`Feature`]s.
pub const N_FEATURES: usize = 6;

impl Feature {
    /// Every feature, in index order.
    pub const ALL: [Feature; N_FEATURES] = [
        Feature::Setpoint,
        Feature::GraspPoint,
        Feature::EdgeStart,
        Feature::EdgeEnd,
        Feature::ToolLineStart,
        Feature::ToolLineEnd,
    ];

    /// The feature's index in a frame's arrays.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The name used in files and trace columns.
    pub fn name(self) -> &'static str {
        match self {
            Feature::Setpoint => "Setpoint",
            Feature::GraspPoint => "GraspPoint",
            Feature::EdgeStart => "EdgeStart",
            Feature::EdgeEnd => "EdgeEnd",
            Feature::ToolLineStart => "ToolLineStart",
            Feature::ToolLineEnd => "ToolLineEnd",
        }
    }

    /// Whether the feature is on the robot (it moves with the tool) rather than on the
    /// object.
    pub const fn on_robot(self) -> bool {
        matches!(
            self,
            Feature::Setpoint | Feature::ToolLineStart | Feature::ToolLineEnd
        )
    }
}

crate::form_value!(Feature => "Setpoint | GraspPoint | EdgeStart | EdgeEnd | ToolLineStart | ToolLineEnd");

/// A calibrated pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinholeCamera {
    /// Pose of the camera frame (see the [module docs](self)) in the robot base frame.
    pub camera_in_base: Isometry3<f64>,
    /// Focal length in pixels along u and v (lens focal length / pixel pitch).
    pub focal_px: Vector2<f64>,
    /// Principal point, px.
    pub principal_px: Vector2<f64>,
    /// Image width and height, px: a projection outside is not seen.
    pub image_size_px: Vector2<f64>,
}

impl PinholeCamera {
    /// A point of the base frame in the camera frame, m.
    pub fn in_camera(&self, p_in_base: &Point3<f64>) -> Point3<f64> {
        self.camera_in_base.inverse_transform_point(p_in_base)
    }

    /// Where a point of the base frame images, px (`None` if it lies behind the camera
    /// or outside the image).
    pub fn project(&self, p_in_base: &Point3<f64>) -> Option<Vector2<f64>> {
        let p = self.in_camera(p_in_base);
        if p.z <= 1e-6 {
            return None;
        }
        let px = Vector2::new(
            self.focal_px.x * p.x / p.z + self.principal_px.x,
            self.focal_px.y * p.y / p.z + self.principal_px.y,
        );
        let inside = px.x >= 0.0
            && px.y >= 0.0
            && px.x <= self.image_size_px.x
            && px.y <= self.image_size_px.y;
        inside.then_some(px)
    }

    /// The image Jacobian `∂π/∂p` at a point of the base frame: how its pixel moves per
    /// metre it moves in the base frame, px/m (`None` behind the camera).
    pub fn point_jacobian(&self, p_in_base: &Point3<f64>) -> Option<Matrix2x3<f64>> {
        let p = self.in_camera(p_in_base);
        if p.z <= 1e-6 {
            return None;
        }
        let (fu, fv, z) = (self.focal_px.x, self.focal_px.y, p.z);
        let in_camera = Matrix2x3::new(
            fu / z,
            0.0,
            -fu * p.x / (z * z),
            0.0,
            fv / z,
            -fv * p.y / (z * z),
        );
        let base_to_camera: Matrix3<f64> = self
            .camera_in_base
            .rotation
            .inverse()
            .to_rotation_matrix()
            .into_inner();
        Some(in_camera * base_to_camera)
    }

    /// The viewing ray through pixel `px`: the optical centre and a unit direction,
    /// base frame.
    pub fn ray(&self, px: &Vector2<f64>) -> (Point3<f64>, Vector3<f64>) {
        let d = Vector3::new(
            (px.x - self.principal_px.x) / self.focal_px.x,
            (px.y - self.principal_px.y) / self.focal_px.y,
            1.0,
        );
        let origin = Point3::from(self.camera_in_base.translation.vector);
        (origin, (self.camera_in_base.rotation * d).normalize())
    }
}

/// Two calibrated cameras.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StereoRig {
    /// The cameras, left then right.
    pub cameras: [PinholeCamera; N_CAMERAS],
}

impl StereoRig {
    /// The point nearest both viewing rays through `px` (midpoint triangulation),
    /// base frame; `None` when the rays are parallel.
    pub fn triangulate(&self, px: &[Vector2<f64>; N_CAMERAS]) -> Option<Point3<f64>> {
        let (o1, d1) = self.cameras[0].ray(&px[0]);
        let (o2, d2) = self.cameras[1].ray(&px[1]);
        let w = o1 - o2;
        let b = d1.dot(&d2);
        let denom = 1.0 - b * b;
        if denom < 1e-12 {
            return None;
        }
        let (d, e) = (d1.dot(&w), d2.dot(&w));
        let s = (b * e - d) / denom;
        let t = (e - b * d) / denom;
        Some(Point3::from(
            0.5 * ((o1 + d1 * s).coords + (o2 + d2 * t).coords),
        ))
    }
}

/// One frame of the tracker: where each feature images in each camera (`None` while it
/// is hidden, out of view, or lost), with the rig's calibration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VisionFrame {
    /// The calibration the vision system uses.
    pub rig: StereoRig,
    /// `pixels_px[camera][feature.index()]`, px.
    pub pixels_px: [[Option<Vector2<f64>>; N_FEATURES]; N_CAMERAS],
}

impl VisionFrame {
    /// Where `feature` images in `camera`, px.
    pub fn pixel(&self, camera: usize, feature: Feature) -> Option<Vector2<f64>> {
        self.pixels_px[camera][feature.index()]
    }

    /// Where `feature` images in both cameras (`None` unless both see it).
    pub fn stereo(&self, feature: Feature) -> Option<[Vector2<f64>; N_CAMERAS]> {
        Some([self.pixel(0, feature)?, self.pixel(1, feature)?])
    }

    /// The feature's position, triangulated from both cameras, base frame, m.
    pub fn triangulate(&self, feature: Feature) -> Option<Point3<f64>> {
        self.rig.triangulate(&self.stereo(feature)?)
    }

    /// Every pixel coordinate of the frame, in order (camera, feature, u then v), with
    /// its flat index; a hidden feature's two coordinates are skipped.
    pub fn for_each_coordinate(&mut self, f: &mut dyn FnMut(usize, f64) -> f64) {
        for (c, camera) in self.pixels_px.iter_mut().enumerate() {
            for (k, px) in camera.iter_mut().enumerate() {
                if let Some(px) = px {
                    let i = 2 * (c * N_FEATURES + k);
                    px.x = f(i, px.x);
                    px.y = f(i + 1, px.y);
                }
            }
        }
    }

    /// Whether every number of the frame (pixels and calibration) is finite.
    pub fn finite(&self) -> bool {
        let pixels = self
            .pixels_px
            .iter()
            .flatten()
            .flatten()
            .all(|p| p.iter().all(|x| x.is_finite()));
        let cameras = self.rig.cameras.iter().all(|c| {
            c.camera_in_base
                .translation
                .vector
                .iter()
                .chain(c.camera_in_base.rotation.coords.iter())
                .chain(c.focal_px.iter())
                .chain(c.principal_px.iter())
                .all(|x| x.is_finite())
        });
        pixels && cameras
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    /// A camera 1 m from the base origin along −x, looking along +x (image x along
    /// −base y, image y along −base z).
    fn camera(at_y: f64) -> PinholeCamera {
        let look = UnitQuaternion::face_towards(&Vector3::x(), &-Vector3::z());
        PinholeCamera {
            camera_in_base: Isometry3::from_parts(Translation3::new(-1.0, at_y, 0.0), look),
            focal_px: Vector2::new(1136.0, 1136.0),
            principal_px: Vector2::new(384.0, 247.0),
            image_size_px: Vector2::new(768.0, 494.0),
        }
    }

    #[test]
    fn the_optical_axis_images_at_the_principal_point() {
        let c = camera(0.0);
        let px = c.project(&Point3::new(0.0, 0.0, 0.0)).unwrap();
        assert!((px - c.principal_px).norm() < 1e-9);
        assert!(c.project(&Point3::new(-2.0, 0.0, 0.0)).is_none(), "behind");
    }

    #[test]
    fn the_point_jacobian_matches_finite_differences() {
        let c = camera(0.1);
        let p = Point3::new(0.05, -0.02, 0.03);
        let j = c.point_jacobian(&p).unwrap();
        for axis in 0..3 {
            let mut dp = Vector3::zeros();
            dp[axis] = 1e-6;
            let numeric = (c.project(&(p + dp)).unwrap() - c.project(&(p - dp)).unwrap()) / 2e-6;
            assert!((numeric - j.column(axis)).norm() < 1e-3, "axis {axis}");
        }
    }

    #[test]
    fn triangulation_recovers_the_point_both_cameras_see() {
        let rig = StereoRig {
            cameras: [camera(0.2), camera(-0.2)],
        };
        let p = Point3::new(0.03, 0.04, -0.05);
        let px = [
            rig.cameras[0].project(&p).unwrap(),
            rig.cameras[1].project(&p).unwrap(),
        ];
        assert!((rig.triangulate(&px).unwrap() - p).norm() < 1e-9);
    }
}
