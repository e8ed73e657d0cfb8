//! The one place where nalgebra meets parry.
//!
//! deft's plants do their kinematics and dynamics in nalgebra (the framework's vocabulary:
//! `Isometry3`, `Vector3`), while parry 0.31 is built on glam (`DVec3`, `DQuat`, and the
//! glamx poses `DPose3` / `DPose2`). Every crossing between the two goes through these
//! functions, so that a change of either library touches one file. They are thin wrappers
//! over the `From` impls of glamx's `nalgebra` feature and nalgebra's `convert-glam033`
//! feature; none allocates.
//!
//! A parry pose maps points from the shape's local frame to the frame it is placed in,
//! exactly like a nalgebra isometry (`pose * p_local = p_in_frame`).

use nalgebra::{
    Isometry2, Isometry3, Point2, Point3, UnitComplex, UnitQuaternion, Vector2, Vector3,
};

/// parry3d's pose type (glamx `DPose3`: a unit quaternion and a translation).
pub type Pose3 = parry3d_f64::math::Pose;
/// parry3d's vector and point type (glam `DVec3`; parry does not distinguish the two).
pub type Vec3 = parry3d_f64::math::Vector;
/// parry2d's pose type (glamx `DPose2`: a unit complex rotation and a translation).
pub type Pose2 = parry2d_f64::math::Pose;
/// parry2d's vector and point type (glam `DVec2`).
pub type Vec2 = parry2d_f64::math::Vector;

/// A nalgebra 3-D isometry as a parry pose.
pub fn pose3_to_parry(pose: &Isometry3<f64>) -> Pose3 {
    Pose3::from(*pose)
}

/// A parry 3-D pose as a nalgebra isometry. The quaternion is renormalised on the way,
/// so the round trip is exact only to rounding.
pub fn pose3_from_parry(pose: &Pose3) -> Isometry3<f64> {
    Isometry3::from(*pose)
}

/// A nalgebra unit quaternion as parry's rotation type (glam `DQuat`).
pub fn rot3_to_parry(rotation: &UnitQuaternion<f64>) -> parry3d_f64::math::Rotation {
    (*rotation).into()
}

/// A parry 3-D rotation as a nalgebra unit quaternion (renormalised).
pub fn rot3_from_parry(rotation: parry3d_f64::math::Rotation) -> UnitQuaternion<f64> {
    rotation.into()
}

/// A nalgebra 3-D vector as a parry vector.
pub fn vec3_to_parry(v: &Vector3<f64>) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

/// A parry 3-D vector as a nalgebra vector.
pub fn vec3_from_parry(v: Vec3) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// A nalgebra 3-D point as a parry point (a `DVec3`).
pub fn point3_to_parry(p: &Point3<f64>) -> Vec3 {
    Vec3::new(p.x, p.y, p.z)
}

/// A parry 3-D point as a nalgebra point.
pub fn point3_from_parry(p: Vec3) -> Point3<f64> {
    Point3::new(p.x, p.y, p.z)
}

/// A nalgebra 2-D isometry as a parry2d pose.
pub fn pose2_to_parry(pose: &Isometry2<f64>) -> Pose2 {
    Pose2::from(*pose)
}

/// A parry2d pose as a nalgebra 2-D isometry.
pub fn pose2_from_parry(pose: &Pose2) -> Isometry2<f64> {
    Isometry2::from(*pose)
}

/// A nalgebra unit complex number as parry2d's rotation type.
pub fn rot2_to_parry(rotation: &UnitComplex<f64>) -> parry2d_f64::math::Rotation {
    (*rotation).into()
}

/// A parry2d rotation as a nalgebra unit complex number.
pub fn rot2_from_parry(rotation: parry2d_f64::math::Rotation) -> UnitComplex<f64> {
    rotation.into()
}

/// A nalgebra 2-D vector as a parry2d vector.
pub fn vec2_to_parry(v: &Vector2<f64>) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// A parry2d vector as a nalgebra 2-D vector.
pub fn vec2_from_parry(v: Vec2) -> Vector2<f64> {
    Vector2::new(v.x, v.y)
}

/// nalgebra 2-D vectors (a polygon's vertices) as parry2d vectors, for building a
/// shape. Allocates: for construction, not for a physics step.
pub fn vecs2_to_parry(vs: &[Vector2<f64>]) -> Vec<Vec2> {
    vs.iter().map(vec2_to_parry).collect()
}

/// parry2d vectors (a shape's vertices or normals) as nalgebra 2-D vectors. Allocates:
/// for construction, not for a physics step.
pub fn vecs2_from_parry(vs: &[Vec2]) -> Vec<Vector2<f64>> {
    vs.iter().copied().map(vec2_from_parry).collect()
}

/// A nalgebra 2-D point as a parry2d point (a `DVec2`).
pub fn point2_to_parry(p: &Point2<f64>) -> Vec2 {
    Vec2::new(p.x, p.y)
}

/// A parry2d point as a nalgebra 2-D point.
pub fn point2_from_parry(p: Vec2) -> Point2<f64> {
    Point2::new(p.x, p.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Translation3;

    fn pose3() -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(0.1, -0.2, 0.3),
            UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.1, 0.7)),
        )
    }

    #[test]
    fn pose3_round_trips_and_maps_points_the_same_way() {
        let iso = pose3();
        let pose = pose3_to_parry(&iso);
        assert_relative_eq!(pose3_from_parry(&pose), iso, epsilon = 1e-15);
        // Same transform, not just the same numbers: a point maps to the same place.
        let p = Point3::new(0.01, 0.02, -0.03);
        let by_parry = point3_from_parry(pose * point3_to_parry(&p));
        assert_relative_eq!(by_parry, iso * p, epsilon = 1e-15);
        let r = rot3_from_parry(rot3_to_parry(&iso.rotation));
        assert_relative_eq!(r, iso.rotation, epsilon = 1e-15);
    }

    #[test]
    fn vectors_and_points_round_trip_exactly() {
        let v = Vector3::new(1.5, -2.25, 1e-9);
        assert_eq!(vec3_from_parry(vec3_to_parry(&v)), v);
        let p = Point3::new(-3.0, 0.125, 7.0);
        assert_eq!(point3_from_parry(point3_to_parry(&p)), p);
        let v2 = Vector2::new(0.5, -0.75);
        assert_eq!(vec2_from_parry(vec2_to_parry(&v2)), v2);
        let p2 = Point2::new(4.0, -1e-6);
        assert_eq!(point2_from_parry(point2_to_parry(&p2)), p2);
    }

    #[test]
    fn pose2_round_trips_and_maps_points_the_same_way() {
        let iso = Isometry2::new(Vector2::new(0.05, -0.02), 0.7);
        let pose = pose2_to_parry(&iso);
        assert_relative_eq!(pose2_from_parry(&pose), iso, epsilon = 1e-15);
        let p = Point2::new(0.01, 0.03);
        let by_parry = point2_from_parry(pose * point2_to_parry(&p));
        assert_relative_eq!(by_parry, iso * p, epsilon = 1e-15);
        let r = rot2_from_parry(rot2_to_parry(&iso.rotation));
        assert_relative_eq!(r.angle(), 0.7, epsilon = 1e-15);
    }
}
