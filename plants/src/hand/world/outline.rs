//! A convex outline: a convex polygon, or a segment, grown by a radius (parry's round
//! shapes). The shapes are built and checked by parry2d (`ConvexPolygon` orders and
//! normalises the polygon and rejects a non-convex one; `Capsule` is the rounded
//! segment); the per-step point query is done here on the vertices and normals parry
//! computed, because parry's own point projection on a convex polygon runs GJK and,
//! for a point inside, EPA, which allocates: a contact is a point *inside* a shape, and
//! nothing may allocate in a physics step.

use nalgebra::{Isometry2, Vector2};
use parry2d_f64::shape::{Capsule, ConvexPolygon};

use crate::geometry::{vec2_to_parry, vecs2_from_parry};

/// The nearest point of an outline's surface to a query point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Signed distance from the surface, m: positive outside, negative inside.
    pub distance_m: f64,
    /// The nearest point on the surface, m (the outline's frame).
    pub point_m: Vector2<f64>,
    /// The outward unit normal there.
    pub normal: Vector2<f64>,
}

/// A convex polygon (≥ 3 vertices, counter-clockwise) or a segment (2 vertices), grown
/// by `radius_m`.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    vertices_m: Vec<Vector2<f64>>,
    normals: Vec<Vector2<f64>>,
    radius_m: f64,
}

impl Outline {
    /// The convex polygon through `vertices_m`, counter-clockwise (parry drops
    /// collinear vertices and computes the face normals), or `None` if it is not a
    /// convex counter-clockwise polygon.
    pub fn polygon(vertices_m: &[Vector2<f64>]) -> Option<Outline> {
        let pts = crate::geometry::vecs2_to_parry(vertices_m);
        let polygon = ConvexPolygon::from_convex_polyline(pts)?;
        let vertices = vecs2_from_parry(polygon.points());
        // parry assumes a counter-clockwise convex polyline; hold it to that, since a
        // clockwise one would give inward normals.
        let n = vertices.len();
        let convex = (0..n).all(|i| {
            let e0 = vertices[(i + 1) % n] - vertices[i];
            let e1 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
            e0.perp(&e1) > 0.0
        });
        if !convex {
            return None;
        }
        Some(Outline {
            vertices_m: vertices,
            normals: vecs2_from_parry(polygon.normals()),
            radius_m: 0.0,
        })
    }

    /// The rectangle of half extents `half_m` centred at the origin.
    pub fn rectangle(half_m: Vector2<f64>) -> Option<Outline> {
        let (x, y) = (half_m.x, half_m.y);
        Outline::polygon(&[
            Vector2::new(-x, -y),
            Vector2::new(x, -y),
            Vector2::new(x, y),
            Vector2::new(-x, y),
        ])
    }

    /// The capsule from `a_m` to `b_m` of radius `radius_m`.
    pub fn capsule(a_m: Vector2<f64>, b_m: Vector2<f64>, radius_m: f64) -> Outline {
        let capsule = Capsule::new(vec2_to_parry(&a_m), vec2_to_parry(&b_m), radius_m);
        Outline {
            vertices_m: vecs2_from_parry(&[capsule.segment.a, capsule.segment.b]),
            normals: Vec::new(),
            radius_m: capsule.radius,
        }
    }

    /// This outline with every vertex mapped by `pose`.
    pub fn transformed(&self, pose: &Isometry2<f64>) -> Outline {
        Outline {
            vertices_m: self
                .vertices_m
                .iter()
                .map(|v| pose.transform_vector(v) + pose.translation.vector)
                .collect(),
            normals: self
                .normals
                .iter()
                .map(|n| pose.transform_vector(n))
                .collect(),
            radius_m: self.radius_m,
        }
    }

    /// The polygon's vertices, or the segment's two ends (the rounding's centres), m.
    pub fn vertices_m(&self) -> &[Vector2<f64>] {
        &self.vertices_m
    }

    /// The rounding radius, m (0 for a sharp polygon).
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// The nearest surface point to `p_m` (same frame as the outline).
    pub fn query(&self, p_m: &Vector2<f64>) -> SurfacePoint {
        let core = if self.normals.is_empty() {
            self.query_segment(p_m)
        } else {
            self.query_polygon(p_m)
        };
        SurfacePoint {
            distance_m: core.distance_m - self.radius_m,
            point_m: core.point_m + core.normal * self.radius_m,
            normal: core.normal,
        }
    }

    /// The nearest surface point to a disc at `p_m` of `radius_m` if the disc overlaps
    /// the outline, else `None`. Cheaper than [`Outline::query`] for the common case of
    /// a point clear of a polygon: the first face it is further outside than `radius_m`
    /// decides.
    pub fn overlap(&self, p_m: &Vector2<f64>, radius_m: f64) -> Option<SurfacePoint> {
        if !self.normals.is_empty() {
            let reach = radius_m + self.radius_m;
            for (v, n) in self.vertices_m.iter().zip(&self.normals) {
                let s = n.dot(&(p_m - v));
                if s.is_nan() || s > reach {
                    return None;
                }
            }
        }
        let sp = self.query(p_m);
        (sp.distance_m < radius_m).then_some(sp)
    }

    fn query_segment(&self, p: &Vector2<f64>) -> SurfacePoint {
        let (a, b) = (self.vertices_m[0], self.vertices_m[1]);
        let ab = b - a;
        let length2 = ab.norm_squared();
        let t = if length2 > 0.0 {
            ((p - a).dot(&ab) / length2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = a + ab * t;
        let d = p - q;
        let distance = d.norm();
        let normal = if distance > 1e-15 {
            d / distance
        } else if length2 > 0.0 {
            Vector2::new(-ab.y, ab.x) / length2.sqrt()
        } else {
            Vector2::x()
        };
        SurfacePoint {
            distance_m: distance,
            point_m: q,
            normal,
        }
    }

    fn query_polygon(&self, p: &Vector2<f64>) -> SurfacePoint {
        let n = self.vertices_m.len();
        // The face the point is furthest outside of (or least inside).
        let mut best = 0;
        let mut best_s = f64::NEG_INFINITY;
        for i in 0..n {
            let s = self.normals[i].dot(&(p - self.vertices_m[i]));
            if s > best_s {
                best_s = s;
                best = i;
            }
        }
        if best_s == f64::NEG_INFINITY {
            // A non-finite query point: no distance (a contact test on it fails).
            return SurfacePoint {
                distance_m: f64::NAN,
                point_m: *p,
                normal: self.normals[0],
            };
        }
        if best_s <= 0.0 {
            // Inside: the nearest face is the least-penetrated one.
            let normal = self.normals[best];
            return SurfacePoint {
                distance_m: best_s,
                point_m: p - normal * best_s,
                normal,
            };
        }
        // Outside: the nearest feature is an edge (or its end) on a face the point is
        // outside of.
        let mut result = SurfacePoint {
            distance_m: f64::INFINITY,
            point_m: *p,
            normal: self.normals[best],
        };
        for i in 0..n {
            let a = self.vertices_m[i];
            if self.normals[i].dot(&(p - a)) <= 0.0 {
                continue;
            }
            let b = self.vertices_m[(i + 1) % n];
            let ab = b - a;
            let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            let q = a + ab * t;
            let d = (p - q).norm();
            if d < result.distance_m {
                let normal = if d > 1e-15 {
                    (p - q) / d
                } else {
                    self.normals[i]
                };
                result = SurfacePoint {
                    distance_m: d,
                    point_m: q,
                    normal,
                };
            }
        }
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rectangle_distances_inside_and_outside() {
        let r = Outline::rectangle(Vector2::new(0.02, 0.01)).unwrap();
        let out = r.query(&Vector2::new(0.0, 0.015));
        assert_relative_eq!(out.distance_m, 0.005, epsilon = 1e-15);
        assert_relative_eq!(out.normal, Vector2::y(), epsilon = 1e-15);
        assert_relative_eq!(out.point_m, Vector2::new(0.0, 0.01), epsilon = 1e-15);
        let corner = r.query(&Vector2::new(0.023, 0.014));
        assert_relative_eq!(corner.distance_m, 0.005, epsilon = 1e-12);
        assert_relative_eq!(corner.point_m, Vector2::new(0.02, 0.01), epsilon = 1e-15);
        let inside = r.query(&Vector2::new(0.019, 0.0));
        assert_relative_eq!(inside.distance_m, -0.001, epsilon = 1e-15);
        assert_relative_eq!(inside.normal, Vector2::x(), epsilon = 1e-15);
    }

    #[test]
    fn capsule_is_a_rounded_segment() {
        let c = Outline::capsule(Vector2::new(-0.05, 0.0), Vector2::new(0.05, 0.0), 0.002);
        let side = c.query(&Vector2::new(0.01, -0.005));
        assert_relative_eq!(side.distance_m, 0.003, epsilon = 1e-15);
        assert_relative_eq!(side.normal, -Vector2::y(), epsilon = 1e-12);
        let end = c.query(&Vector2::new(0.0515, 0.0));
        assert_relative_eq!(end.distance_m, -0.0005, epsilon = 1e-15);
        assert_relative_eq!(end.point_m, Vector2::new(0.052, 0.0), epsilon = 1e-15);
    }

    #[test]
    fn nan_queries_do_not_panic() {
        let r = Outline::rectangle(Vector2::new(0.02, 0.01)).unwrap();
        let q = r.query(&Vector2::new(f64::NAN, 0.0));
        assert!(q.distance_m.is_nan() || q.distance_m >= 0.0);
    }
}
