//! Where a fingertip cylinder touches an object, from parry's queries.
//!
//! Each fingertip is its axis segment (the cylinder's "core") swept by its radius, and
//! each object a core too: a round bar (rod, pen) is its axis segment swept by its
//! radius, a block (plate handle, floppy disk) a parry cuboid. A contact is then a
//! closest-points query between cores, which never overlap at the depths a rubber skin
//! reaches (a few millimetres against radii of 4–25 mm): GJK on support maps and the
//! segment–segment closest points, both exact and allocation-free (parry's EPA, needed
//! for overlapping shapes, allocates). Conversions go through [`crate::geometry`].
//!
//! - **Round bar.** Depth `R + r − d` between the two axes' closest points. Crossing
//!   the fingertip (the rod and pen of §4.3) it is a point contact whose patch has the
//!   bar's normal curvature: `r/(1 − (t·e)²)` along a surface direction `t` for a bar
//!   along `e`, i.e. the bar's radius across it and a large radius along it (capped at
//!   [`MAX_CONTACT_RADIUS_M`]). Within [`PARALLEL_ANGLE_RAD`] of the fingertip axis it is
//!   a line contact over the bars' axial overlap.
//! - **Flat face.** The face GJK finds nearest the fingertip axis; the fingertip's line
//!   nearest that face (its axis moved by `R` towards the face, across the axis) is
//!   clipped to the face's rectangle and to where it presses in. The depth along it is
//!   linear (a tilted fingertip presses harder at one end): the contact is a line of the
//!   clipped length, its centre the centroid of that depth profile, its depth the mean.
//!   A face turned by φ about the fingertip axis is touched at θ = φ.
//! - **Edge** of a block (the fingertip beyond a face's border): depth `R − d` at GJK's
//!   closest points, a point contact with the edge's radius [`EDGE_RADIUS_M`] across it.
//!
//! The fingertip's ends are treated as rounded (a capsule) where a bar crosses beyond
//! them; the tasks keep contacts within the tip's length.

use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use parry3d_f64::query::ClosestPoints;
use parry3d_f64::query::PointQuery;
use parry3d_f64::query::details::{
    closest_points_segment_segment_with_locations, closest_points_support_map_support_map,
};
use parry3d_f64::shape::{Cuboid, Segment};

use crate::geometry::{point3_from_parry, point3_to_parry, pose3_to_parry, vec3_to_parry};
use crate::sensors::tactile::ContactShape;

/// Largest radius of curvature a contact patch reports, m: a bar lying across the
/// fingertip is straight along its axis (an infinite radius), which the tactile model's
/// point patch takes as this instead (its patch is then as long as the pressure allows).
pub const MAX_CONTACT_RADIUS_M: f64 = 1.0;

/// A bar within this angle of the fingertip's axis touches it along a line, rad (5.7°:
/// where the point patch's axial radius passes 100 bar radii).
pub const PARALLEL_ANGLE_RAD: f64 = 0.1;

/// Radius of a machined block's edge, m: a broken edge of 0.5 mm.
pub const EDGE_RADIUS_M: f64 = 0.0005;

/// An object's surface as the fingertips meet it, in the object's frame.
#[derive(Clone, Copy, Debug)]
pub enum ObjectShape {
    /// A round bar: its axis segment swept by its radius.
    Round {
        /// The axis segment, object frame.
        core: Segment,
        /// Its radius, m.
        radius_m: f64,
    },
    /// A block with flat faces.
    Block {
        /// The block, centred on `centre_in_object_m`, its axes the object's.
        cuboid: Cuboid,
        /// Its centre, object frame, m.
        centre_in_object_m: Vector3<f64>,
    },
}

impl ObjectShape {
    /// A bar of `radius_m` along object x from `x0_m` to `x1_m` (the ends rounded
    /// beyond them).
    pub fn round(x0_m: f64, x1_m: f64, radius_m: f64) -> ObjectShape {
        ObjectShape::Round {
            core: Segment::new(
                point3_to_parry(&Point3::new(x0_m, 0.0, 0.0)),
                point3_to_parry(&Point3::new(x1_m, 0.0, 0.0)),
            ),
            radius_m,
        }
    }

    /// A block of `size_m` centred on `centre_in_object_m`.
    pub fn block(size_m: &Vector3<f64>, centre_in_object_m: &Vector3<f64>) -> ObjectShape {
        ObjectShape::Block {
            cuboid: Cuboid::new(vec3_to_parry(&(size_m * 0.5))),
            centre_in_object_m: *centre_in_object_m,
        }
    }
}

/// The fingertip as a contact surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipGeometry {
    /// Skin radius, m.
    pub radius_m: f64,
    /// Half the cylinder's length, m.
    pub half_length_m: f64,
}

/// One fingertip's contact with the object, in the fingertip's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactGeometry {
    /// The contact's centre on the fingertip's undeformed surface, fingertip frame, m.
    pub point_in_tip_m: Vector3<f64>,
    /// Unit normal along which the object pushes the fingertip, fingertip frame.
    pub normal_in_tip: Vector3<f64>,
    /// How deep the object presses into the skin, m (> 0; a line's mean depth).
    pub depth_m: f64,
    /// Fraction of the fingertip's length a line contact loads (1 for a point).
    pub length_fraction: f64,
    /// The patch's shape, for the tactile array.
    pub shape: ContactShape,
}

/// The contact of the fingertip at `tip_in_base` with `shape` at `object_in_base`, if
/// they touch.
pub fn tip_contact(
    tip_in_base: &Isometry3<f64>,
    tip: &TipGeometry,
    shape: &ObjectShape,
    object_in_base: &Isometry3<f64>,
) -> Option<ContactGeometry> {
    let object_in_tip = tip_in_base.inv_mul(object_in_base);
    let h = tip.half_length_m;
    let axis = Segment::new(
        point3_to_parry(&Point3::new(0.0, 0.0, -h)),
        point3_to_parry(&Point3::new(0.0, 0.0, h)),
    );
    match shape {
        ObjectShape::Round { core, radius_m } => {
            round_contact(&object_in_tip, tip, &axis, core, *radius_m)
        }
        ObjectShape::Block {
            cuboid,
            centre_in_object_m,
        } => {
            let box_in_tip = object_in_tip * Translation3::from(*centre_in_object_m);
            block_contact(&box_in_tip, tip, &axis, cuboid)
        }
    }
}

fn round_contact(
    object_in_tip: &Isometry3<f64>,
    tip: &TipGeometry,
    axis: &Segment,
    core: &Segment,
    radius_m: f64,
) -> Option<ContactGeometry> {
    let pos12 = pose3_to_parry(object_in_tip);
    let (on_axis, on_core) = closest_points_segment_segment_with_locations(&pos12, axis, core);
    let p_axis = point3_from_parry(axis.point_at(&on_axis));
    let p_core = object_in_tip * point3_from_parry(core.point_at(&on_core));
    let d = p_axis - p_core;
    let distance = d.norm();
    let depth_m = tip.radius_m + radius_m - distance;
    if depth_m <= 0.0 || !depth_m.is_finite() {
        return None;
    }
    // The axes cross (a depth beyond any skin): push straight out along θ = 0.
    let normal = if distance > 1e-12 {
        d / distance
    } else {
        -Vector3::x()
    };
    let core_a = object_in_tip * point3_from_parry(core.a);
    let core_b = object_in_tip * point3_from_parry(core.b);
    let e = (core_b - core_a)
        .try_normalize(1e-15)
        .unwrap_or(Vector3::x());
    let sin2 = 1.0 - e.z * e.z;
    if sin2 < PARALLEL_ANGLE_RAD.sin().powi(2) {
        // Along the fingertip: a line over the axial overlap of the two.
        let h = tip.half_length_m;
        let lo = core_a.z.min(core_b.z).max(-h);
        let hi = core_a.z.max(core_b.z).min(h);
        let across = Vector3::new(normal.x, normal.y, 0.0)
            .try_normalize(1e-12)
            .unwrap_or(-Vector3::x());
        if hi > lo {
            let mid = 0.5 * (lo + hi);
            return Some(ContactGeometry {
                point_in_tip_m: Vector3::new(0.0, 0.0, mid) - across * tip.radius_m,
                normal_in_tip: across,
                depth_m,
                length_fraction: (hi - lo) / (2.0 * h),
                shape: ContactShape::Line {
                    length_m: hi - lo,
                    radius_m,
                },
            });
        }
    }
    let point = p_axis.coords - normal * tip.radius_m;
    Some(ContactGeometry {
        point_in_tip_m: point,
        normal_in_tip: normal,
        depth_m,
        length_fraction: 1.0,
        shape: bar_patch(radius_m, &e, &point, 2.0 * tip.half_length_m),
    })
}

/// The patch of a bar (or edge) of radius `radius_m` along `e` (fingertip frame)
/// touching at `point`: its normal curvature along the arc and along the axis.
fn bar_patch(radius_m: f64, e: &Vector3<f64>, point: &Vector3<f64>, line_m: f64) -> ContactShape {
    let theta = point.y.atan2(point.x);
    let arc = Vector3::new(-theta.sin(), theta.cos(), 0.0);
    let along = |t: &Vector3<f64>| {
        let c = t.dot(e);
        let k = 1.0 - c * c;
        if k * MAX_CONTACT_RADIUS_M > radius_m {
            radius_m / k
        } else {
            MAX_CONTACT_RADIUS_M
        }
    };
    let radius_axial_m = along(&Vector3::z());
    if radius_axial_m >= MAX_CONTACT_RADIUS_M {
        return ContactShape::Line {
            length_m: line_m,
            radius_m,
        };
    }
    ContactShape::Point {
        radius_arc_m: along(&arc),
        radius_axial_m,
    }
}

fn block_contact(
    box_in_tip: &Isometry3<f64>,
    tip: &TipGeometry,
    axis: &Segment,
    cuboid: &Cuboid,
) -> Option<ContactGeometry> {
    let pos12 = pose3_to_parry(box_in_tip);
    let r = tip.radius_m;
    let tip_in_box = box_in_tip.inverse();
    // The fingertip axis's ends in the block's frame.
    let a = tip_in_box * Point3::new(0.0, 0.0, -tip.half_length_m);
    let b = tip_in_box * Point3::new(0.0, 0.0, tip.half_length_m);
    let (normal_in_box, gjk) = match closest_points_support_map_support_map(&pos12, axis, cuboid, r)
    {
        ClosestPoints::Disjoint => return None,
        ClosestPoints::WithinMargin(p_axis, p_box) => {
            let p_axis = point3_from_parry(p_axis);
            let p_box = point3_from_parry(p_box);
            let d = tip_in_box * p_axis - p_box;
            let distance = d.norm();
            if distance <= 1e-12 {
                (nearest_face_normal(cuboid, &nalgebra::center(&a, &b)), None)
            } else {
                (d / distance, Some((p_axis, p_box, distance)))
            }
        }
        // The axis inside the block (deeper than any skin): the face nearest its middle.
        ClosestPoints::Intersecting => {
            (nearest_face_normal(cuboid, &nalgebra::center(&a, &b)), None)
        }
    };
    let (i, _) = (normal_in_box.iamax(), ());
    let face = normal_in_box[i].abs() > (0.5f64).to_radians().cos();
    if face || gjk.is_none() {
        let sign = normal_in_box[i].signum();
        let mut n = Vector3::zeros();
        n[i] = sign;
        if let Some(c) = face_contact(cuboid, &a, &b, &n, i, tip) {
            return Some(ContactGeometry {
                point_in_tip_m: (box_in_tip * Point3::from(c.point_in_tip_m)).coords,
                normal_in_tip: box_in_tip.rotation * c.normal_in_tip,
                ..c
            });
        }
        if face {
            return None;
        }
    }
    // An edge or a corner: a point at GJK's closest points.
    let (p_axis, _, distance) = gjk?;
    let depth_m = r - distance;
    if depth_m <= 0.0 {
        return None;
    }
    let normal = box_in_tip.rotation * normal_in_box;
    let point = p_axis.coords - normal * r;
    let (k, _) = (normal_in_box.iamin(), ());
    let edge = box_in_tip.rotation * Vector3::ith(k, 1.0);
    Some(ContactGeometry {
        point_in_tip_m: point,
        normal_in_tip: normal,
        depth_m,
        length_fraction: 1.0,
        shape: bar_patch(EDGE_RADIUS_M, &edge, &point, 2.0 * tip.half_length_m),
    })
}

/// The outward normal of the face of `cuboid` nearest `p` (block frame).
fn nearest_face_normal(cuboid: &Cuboid, p: &Point3<f64>) -> Vector3<f64> {
    let projection = cuboid.project_local_point(point3_to_parry(p), false);
    let on_face = point3_from_parry(projection.point);
    let h = cuboid.half_extents;
    let gaps = [
        h.x - on_face.x.abs(),
        h.y - on_face.y.abs(),
        h.z - on_face.z.abs(),
    ];
    let mut i = 0;
    for j in 1..3 {
        if gaps[j] < gaps[i] {
            i = j;
        }
    }
    let mut n = Vector3::zeros();
    n[i] = if on_face[i] >= 0.0 { 1.0 } else { -1.0 };
    n
}

/// The fingertip's contact with face `i` (outward normal `n`) of `cuboid`, the
/// fingertip axis running from `a` to `b` (block frame); the result in the block frame.
fn face_contact(
    cuboid: &Cuboid,
    a: &Point3<f64>,
    b: &Point3<f64>,
    n: &Vector3<f64>,
    i: usize,
    tip: &TipGeometry,
) -> Option<ContactGeometry> {
    let ab = b - a;
    let length = ab.norm();
    let axis = ab / length;
    let across = n - axis * n.dot(&axis);
    let m = across.norm();
    if m < 1e-6 {
        // The fingertip's end flat on the face: not a contact the cylinder's side makes.
        return None;
    }
    let u = across / m;
    // The fingertip's line nearest the face: P(λ) = a + λ·ab − R·u, λ ∈ [0, 1].
    let p0 = a.coords - u * tip.radius_m;
    let h = cuboid.half_extents;
    let half = [h.x, h.y, h.z];
    let mut lo = 0.0f64;
    let mut hi = 1.0f64;
    // Presses in: depth(λ) = h_i − n·P(λ) ≥ 0.
    let depth0 = half[i] - n.dot(&p0);
    let depth1 = -n.dot(&ab);
    clip(&mut lo, &mut hi, depth0, depth1);
    // Within the face: |P_j(λ)| ≤ h_j on the other two axes.
    for j in (0..3).filter(|j| *j != i) {
        clip(&mut lo, &mut hi, half[j] - p0[j], -ab[j]);
        clip(&mut lo, &mut hi, half[j] + p0[j], ab[j]);
    }
    if hi - lo <= 1e-12 {
        return None;
    }
    let d_lo = depth0 + depth1 * lo;
    let d_hi = depth0 + depth1 * hi;
    let mean = 0.5 * (d_lo + d_hi);
    if mean <= 0.0 || !mean.is_finite() {
        return None;
    }
    // Centroid of a linear profile from d_lo to d_hi.
    let lambda = lo + (hi - lo) * (d_lo + 2.0 * d_hi) / (3.0 * (d_lo + d_hi));
    let loaded_m = (hi - lo) * length;
    Some(ContactGeometry {
        point_in_tip_m: p0 + ab * lambda,
        normal_in_tip: *n,
        depth_m: mean,
        length_fraction: loaded_m / (2.0 * tip.half_length_m),
        shape: ContactShape::flat(loaded_m),
    })
}

/// Narrows `[lo, hi]` to where `f0 + f1·λ ≥ 0`.
fn clip(lo: &mut f64, hi: &mut f64, f0: f64, f1: f64) {
    if f1.abs() < 1e-15 {
        if f0 < 0.0 {
            *hi = *lo;
        }
        return;
    }
    let root = -f0 / f1;
    if f1 > 0.0 {
        *lo = lo.max(root);
    } else {
        *hi = hi.min(root);
    }
}
