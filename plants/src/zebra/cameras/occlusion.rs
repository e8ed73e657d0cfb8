//! Whether a body stands between a camera's optical centre and a feature: a ray cast
//! (parry3d) along the line of sight against each [`Occluder`], ignoring the last
//! `margin_m` of the line next to the feature, where the feature's own surface is.

use nalgebra::Point3;
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::{Capsule, Cuboid};

use crate::geometry::{point3_to_parry, pose3_to_parry, vec3_to_parry};
use crate::zebra::interface::{Occluder, OccluderShape, Occluders};

/// Whether any of `occluders` crosses the segment from `eye` to `point` further than
/// `margin_m` from `point`. Solid shapes: an eye inside a body sees nothing. A point
/// within `margin_m` of the eye cannot be hidden (no room for a body before it).
pub fn hidden(
    eye: &Point3<f64>,
    point: &Point3<f64>,
    occluders: &Occluders,
    margin_m: f64,
) -> bool {
    let along = point - eye;
    let length = along.norm();
    let reach = length - margin_m;
    // NaN (a point that is not finite) falls here too: nothing to cast.
    if reach.is_nan() || reach <= 0.0 {
        return false;
    }
    let ray = Ray::new(point3_to_parry(eye), vec3_to_parry(&(along / length)));
    occluders.iter().any(|o| blocks(o, &ray, reach))
}

/// Whether `occluder` meets `ray` within `reach` of its origin (unit direction, so the
/// time of impact is a distance, m).
fn blocks(occluder: &Occluder, ray: &Ray, reach: f64) -> bool {
    let pose = pose3_to_parry(&occluder.pose_in_base);
    match occluder.shape {
        OccluderShape::Cuboid { half_extents_m } => Cuboid::new(vec3_to_parry(&half_extents_m))
            .cast_ray(&pose, ray, reach, true)
            .is_some(),
        OccluderShape::Capsule {
            half_height_m,
            radius_m,
        } => Capsule::new_z(half_height_m, radius_m)
            .cast_ray(&pose, ray, reach, true)
            .is_some(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry3, Vector3};

    fn scene(shape: OccluderShape, at: Vector3<f64>) -> Occluders {
        let mut o = Occluders::new();
        o.push(Occluder {
            shape,
            pose_in_base: Isometry3::translation(at.x, at.y, at.z),
        });
        o
    }

    const EYE: Point3<f64> = Point3::new(0.0, 0.0, 0.0);

    #[test]
    fn a_box_on_the_line_of_sight_hides_and_one_beside_it_does_not() {
        let cube = OccluderShape::Cuboid {
            half_extents_m: Vector3::repeat(0.02),
        };
        let p = Point3::new(1.0, 0.0, 0.0);
        assert!(hidden(
            &EYE,
            &p,
            &scene(cube, Vector3::new(0.5, 0.0, 0.0)),
            0.005
        ));
        assert!(!hidden(
            &EYE,
            &p,
            &scene(cube, Vector3::new(0.5, 0.05, 0.0)),
            0.005
        ));
        // Behind the point: not between.
        assert!(!hidden(
            &EYE,
            &p,
            &scene(cube, Vector3::new(1.5, 0.0, 0.0)),
            0.005
        ));
        assert!(!hidden(&EYE, &p, &Occluders::new(), 0.005));
    }

    #[test]
    fn a_capsule_hides_along_its_own_z_axis_extent() {
        // A vertical rod 0.2 m long (segment) of radius 5 mm at x = 0.5.
        let rod = OccluderShape::Capsule {
            half_height_m: 0.1,
            radius_m: 0.005,
        };
        let at = Vector3::new(0.5, 0.0, 0.0);
        let seen = |z: f64, y: f64| !hidden(&EYE, &Point3::new(1.0, y, z), &scene(rod, at), 0.005);
        assert!(
            !seen(0.1, 0.0),
            "the rod's segment spans z ±0.1 at x = 0.5: ±0.2 at 1 m"
        );
        assert!(
            seen(0.0, 0.03),
            "5 mm radius at half the range: 10 mm at 1 m"
        );
        assert!(seen(0.5, 0.0), "above its end");
    }

    #[test]
    fn a_feature_on_a_body_is_hidden_only_by_its_far_side_seen_through_the_near_side() {
        let cube = OccluderShape::Cuboid {
            half_extents_m: Vector3::repeat(0.02),
        };
        let bodies = scene(cube, Vector3::new(1.0, 0.0, 0.0));
        // A mark on the face towards the eye: its own surface, within the margin.
        let near_face = Point3::new(0.98, 0.0, 0.0);
        assert!(!hidden(&EYE, &near_face, &bodies, 0.005));
        // A mark on the far face: the box's near side hides it.
        let far_face = Point3::new(1.02, 0.0, 0.0);
        assert!(hidden(&EYE, &far_face, &bodies, 0.005));
        // A mark 1 mm under the near face (a patch on a slightly rounded or rough
        // surface) stays visible with the margin and is hidden by its own surface
        // without it: the margin is what keeps a surface feature visible.
        let under_face = Point3::new(0.981, 0.0, 0.0);
        assert!(!hidden(&EYE, &under_face, &bodies, 0.005));
        assert!(hidden(&EYE, &under_face, &bodies, 0.0));
    }

    #[test]
    fn an_eye_inside_a_body_sees_nothing() {
        let cube = OccluderShape::Cuboid {
            half_extents_m: Vector3::repeat(0.1),
        };
        let p = Point3::new(1.0, 0.0, 0.0);
        assert!(hidden(&EYE, &p, &scene(cube, Vector3::zeros()), 0.005));
    }
}
