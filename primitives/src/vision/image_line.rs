//! A point's distance to a line in one image, with its gradients: the error of the
//! point-to-line and line-to-line primitives (§4.2.1).

use nalgebra::{Point3, Vector2, Vector3};

/// The signed distance of pixel `p` from the image line through `a` and `b`, px, and
/// its gradient with respect to each of the three pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineDistance {
    /// `(b − a) × (p − a) / |b − a|`: positive on the left of `a → b` in image axes.
    pub distance_px: f64,
    /// `∂d/∂p`: the line's unit normal.
    pub d_point: Vector2<f64>,
    /// `∂d/∂a`.
    pub d_start: Vector2<f64>,
    /// `∂d/∂b`.
    pub d_end: Vector2<f64>,
}

/// Shortest image line a distance is measured to, px: closer ends give no direction.
const MIN_LINE_PX: f64 = 1e-6;

/// The distance of `p` to the line `a b` and its gradients (`None` when `a` and `b`
/// coincide, so there is no line).
pub fn line_distance(p: &Vector2<f64>, a: &Vector2<f64>, b: &Vector2<f64>) -> Option<LineDistance> {
    let u = b - a;
    let w = p - a;
    let length = u.norm();
    if length < MIN_LINE_PX {
        return None;
    }
    let cross = u.x * w.y - u.y * w.x;
    let distance_px = cross / length;
    let d_point = Vector2::new(-u.y, u.x) / length;
    // d = c(u, w) / |u| with u = b − a, w = p − a.
    let d_u = Vector2::new(w.y, -w.x) / length - u * (cross / length.powi(3));
    Some(LineDistance {
        distance_px,
        d_point,
        d_start: -d_u - d_point,
        d_end: d_u,
    })
}

/// The distance of `p` from the 3-D line through `a` and `b`, m (`None` when they
/// coincide).
pub fn distance_to_line_m(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> Option<f64> {
    let u: Vector3<f64> = b - a;
    let length = u.norm();
    (length > 1e-9).then(|| u.cross(&(p - a)).norm() / length)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gradients_match_finite_differences() {
        let (p, a, b) = (
            Vector2::new(120.0, 80.0),
            Vector2::new(40.0, 30.0),
            Vector2::new(300.0, 200.0),
        );
        let d = line_distance(&p, &a, &b).unwrap();
        let h = 1e-5;
        let f = |p: Vector2<f64>, a: Vector2<f64>, b: Vector2<f64>| {
            line_distance(&p, &a, &b).unwrap().distance_px
        };
        for k in 0..2 {
            let mut e = Vector2::zeros();
            e[k] = h;
            let dp = (f(p + e, a, b) - f(p - e, a, b)) / (2.0 * h);
            let da = (f(p, a + e, b) - f(p, a - e, b)) / (2.0 * h);
            let db = (f(p, a, b + e) - f(p, a, b - e)) / (2.0 * h);
            assert!((dp - d.d_point[k]).abs() < 1e-7, "point {k}");
            assert!((da - d.d_start[k]).abs() < 1e-7, "start {k}");
            assert!((db - d.d_end[k]).abs() < 1e-7, "end {k}");
        }
    }

    #[test]
    fn distances_are_signed_in_the_image_and_unsigned_in_space() {
        let (a, b) = (Vector2::new(0.0, 0.0), Vector2::new(10.0, 0.0));
        // Image y is down: (5, 3) is to the right of a → b seen on screen, +3 here.
        let d = line_distance(&Vector2::new(5.0, 3.0), &a, &b).unwrap();
        assert!((d.distance_px - 3.0).abs() < 1e-12);
        assert!(line_distance(&Vector2::new(5.0, 3.0), &a, &a).is_none());
        let m = distance_to_line_m(
            &Point3::new(0.0, 0.02, 0.0),
            &Point3::new(-1.0, 0.0, 0.0),
            &Point3::new(1.0, 0.0, 0.0),
        );
        assert!((m.unwrap() - 0.02).abs() < 1e-12);
    }
}
