//! The image Jacobian of a point on the robot (eq 4.1): how its pixel moves in a camera
//! per tool-frame twist `(vx vy vz wx wy wz)`.
//!
//! A point fixed to the tool at offset `r` from the tool origin (tool frame) moves in the
//! base frame at `ṗ = R (v + ω × r) = R [I₃ | −[r]×] s` for the tool-frame twist
//! `s = (v, ω)` and the tool's rotation `R` in the base frame; its pixel in camera `i`
//! moves at `∂π_i/∂p · ṗ`. Stacking both cameras gives the stereo image Jacobian `J` of
//! eq 4.1 (4 rows × 6 tool axes). Those 4 rows have rank 3 at most: both pixels are the
//! images of one 3-D point, so they only move along the 3-D family of pixel pairs that
//! satisfy the epipolar constraint. [`stereo_rows`] therefore reduces the stack to 3
//! well-conditioned rows (see there).

use deft_framework::{AxisVector, N_CAMERAS, PinholeCamera, StereoRig};
use nalgebra::{Isometry3, Matrix2x3, Matrix3, Point3, SMatrix, SVector, Vector2, Vector3};

/// Rows over the six tool axes.
pub type TwistRows<const R: usize> = SMatrix<f64, R, 6>;

/// A feature's pixel velocity per tool-frame twist in one camera, px per (m/s, rad/s).
pub type ImageJacobian = TwistRows<2>;

/// Both cameras' [`ImageJacobian`]s stacked, left then right (eq 4.1).
pub type StereoJacobian = TwistRows<4>;

/// `R [I₃ | −[r]×]`: the base-frame velocity of the point of the tool at `p_in_base` per
/// tool-frame twist, with `r = Rᵀ (p − t)` its offset from the tool origin, tool frame.
pub fn point_velocity_map(tool_in_base: &Isometry3<f64>, p_in_base: &Point3<f64>) -> TwistRows<3> {
    let rotation: Matrix3<f64> = tool_in_base.rotation.to_rotation_matrix().into_inner();
    let r_in_tool = tool_in_base.inverse_transform_point(p_in_base).coords;
    let mut map = TwistRows::<3>::zeros();
    map.fixed_view_mut::<3, 3>(0, 0).copy_from(&rotation);
    map.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-rotation * r_in_tool.cross_matrix()));
    map
}

/// The pixel of `p_in_base` in `camera` without the image-bounds check of
/// [`PinholeCamera::project`] (a target displaced by an offset may lie off the image and
/// still be a goal); `None` behind the camera.
pub fn project_unclipped(camera: &PinholeCamera, p_in_base: &Point3<f64>) -> Option<Vector2<f64>> {
    let p = camera.in_camera(p_in_base);
    (p.z > 1e-6).then(|| {
        Vector2::new(
            camera.focal_px.x * p.x / p.z + camera.principal_px.x,
            camera.focal_px.y * p.y / p.z + camera.principal_px.y,
        )
    })
}

/// The [`ImageJacobian`] of the point of the tool at `p_in_base` in `camera`
/// (`None` behind the camera).
pub fn image_jacobian(
    camera: &PinholeCamera,
    tool_in_base: &Isometry3<f64>,
    p_in_base: &Point3<f64>,
) -> Option<ImageJacobian> {
    let projection: Matrix2x3<f64> = camera.point_jacobian(p_in_base)?;
    Some(projection * point_velocity_map(tool_in_base, p_in_base))
}

/// The [`StereoJacobian`] of the point of the tool at `p_in_base` (`None` if it is
/// behind either camera).
pub fn stereo_jacobian(
    rig: &StereoRig,
    tool_in_base: &Isometry3<f64>,
    p_in_base: &Point3<f64>,
) -> Option<StereoJacobian> {
    let mut j = StereoJacobian::zeros();
    for (i, camera) in rig.cameras.iter().enumerate() {
        let ji = image_jacobian(camera, tool_in_base, p_in_base)?;
        j.fixed_view_mut::<2, 6>(2 * i, 0).copy_from(&ji);
    }
    Some(j)
}

/// The stereo point task of a point of the tool at `p_in_base`, reduced to 3
/// well-conditioned rows, with its error reduced alike: `(Qᵀ J, Qᵀ e)`, where `Q`
/// (4×3, orthonormal columns) spans the stacked projection Jacobian `A = [∂π₁/∂p;
/// ∂π₂/∂p]` and `J = A · R [I₃ | −[r]×]`.
///
/// Why: `J` has rank 3, so its fourth singular value is zero up to rounding, and a
/// solver asked for the four rows would either divide the error's epipolar component
/// (pure noise and calibration error: no motion of the point can produce it) by a
/// near-zero singular value or depend on its damping to refuse it. Since `Q` spans the
/// range of `J`, `(Qᵀ J)⁺ Qᵀ e = J⁺ e`: the three rows ask for exactly eq 4.2's
/// `s = −J⁺ e`, and dropping the epipolar residual is the least-squares reading of a
/// pixel pair that is not quite consistent.
///
/// `error_px` is the 4-vector `[r₁ − t₁; r₂ − t₂]` of eq 4.1. `None` behind a camera or
/// when the rig sees the point along parallel rays (A rank-deficient).
pub fn stereo_rows(
    rig: &StereoRig,
    tool_in_base: &Isometry3<f64>,
    p_in_base: &Point3<f64>,
    error_px: &SVector<f64, 4>,
) -> Option<(TwistRows<3>, Vector3<f64>)> {
    let mut a = SMatrix::<f64, 4, 3>::zeros();
    for (i, camera) in rig.cameras.iter().enumerate().take(N_CAMERAS) {
        a.fixed_view_mut::<2, 3>(2 * i, 0)
            .copy_from(&camera.point_jacobian(p_in_base)?);
    }
    let qr = a.qr();
    let r = qr.r();
    // A rank-deficient A (a point on the baseline, the rays parallel) has a near-zero
    // diagonal in R: no stereo task there.
    let scale = a.norm();
    if (0..3).any(|k| r[(k, k)].abs() <= 1e-9 * scale) {
        return None;
    }
    let q = qr.q();
    let rows = r * point_velocity_map(tool_in_base, p_in_base);
    Some((rows, q.transpose() * error_px))
}

/// A row over the tool axes as a row over the command space (grip 0).
pub fn command_row(row: &SMatrix<f64, 1, 6>) -> AxisVector {
    let mut out = AxisVector::zeros();
    for k in 0..6 {
        out[k] = row[k];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vision::testing::{rig, tool_pose};
    use nalgebra::UnitQuaternion;

    /// The tool moved by the twist `s` for `dt` (tool-frame velocities).
    fn moved(tool: &Isometry3<f64>, s: &SVector<f64, 6>, dt: f64) -> Isometry3<f64> {
        let v = Vector3::new(s[0], s[1], s[2]);
        let w = Vector3::new(s[3], s[4], s[5]);
        let rotation = tool.rotation * UnitQuaternion::from_scaled_axis(w * dt);
        Isometry3::from_parts(
            (tool.translation.vector + tool.rotation * v * dt).into(),
            rotation,
        )
    }

    #[test]
    fn the_stereo_jacobian_matches_finite_differences() {
        let rig = rig();
        let tool = tool_pose(Vector3::new(0.05, -0.03, 0.02), 0.4);
        // A point of the tool off its origin, so rotations move it too.
        let r_in_tool = Vector3::new(0.01, -0.02, 0.06);
        let p = tool.transform_point(&Point3::from(r_in_tool));
        let j = stereo_jacobian(&rig, &tool, &p).unwrap();
        let h = 1e-6;
        for axis in 0..6 {
            let mut s = SVector::<f64, 6>::zeros();
            s[axis] = 1.0;
            let image = |t: &Isometry3<f64>| {
                let q = t.transform_point(&Point3::from(r_in_tool));
                let (a, b) = (
                    rig.cameras[0].project(&q).unwrap(),
                    rig.cameras[1].project(&q).unwrap(),
                );
                SVector::<f64, 4>::new(a.x, a.y, b.x, b.y)
            };
            let numeric = (image(&moved(&tool, &s, h)) - image(&moved(&tool, &s, -h))) / (2.0 * h);
            let analytic = j.column(axis);
            assert!(
                (numeric - analytic).norm() < 1e-3 * analytic.norm().max(1.0),
                "axis {axis}: {numeric} vs {analytic}"
            );
        }
        assert!(j.norm() > 100.0, "pixels per metre: a real Jacobian");
    }

    #[test]
    fn three_rows_ask_for_what_the_four_do() {
        let rig = rig();
        let tool = tool_pose(Vector3::new(0.02, 0.01, -0.01), -0.2);
        let p = tool.transform_point(&Point3::new(0.0, 0.005, 0.03));
        let j = stereo_jacobian(&rig, &tool, &p).unwrap();
        // An error the point can make (its image after a small motion) plus an epipolar
        // residual it cannot.
        let motion = SVector::<f64, 6>::new(0.01, -0.02, 0.005, 0.1, 0.0, -0.1);
        let e = j * motion + SVector::<f64, 4>::new(0.0, 0.3, 0.0, -0.3);
        let (rows, reduced) = stereo_rows(&rig, &tool, &p, &e).unwrap();
        let full = j.pseudo_inverse(1e-9).unwrap() * e;
        let three = rows.pseudo_inverse(1e-12).unwrap() * reduced;
        assert!(
            (full - three).norm() < 1e-6 * full.norm(),
            "{full} vs {three}"
        );
        assert_eq!(rows.rank(1e-6), 3);
        assert_eq!(
            j.rank(1e-6 * j.norm()),
            3,
            "the four stereo rows have rank 3"
        );
    }

    #[test]
    fn a_point_at_the_tool_origin_is_not_moved_by_rotation() {
        let tool = tool_pose(Vector3::new(0.0, 0.0, 0.0), 0.3);
        let map = point_velocity_map(&tool, &Point3::from(tool.translation.vector));
        assert!(map.fixed_view::<3, 3>(0, 3).norm() < 1e-12);
        let behind = Point3::new(-2.0, 0.0, 0.0);
        assert!(stereo_jacobian(&rig(), &tool, &behind).is_none());
    }
}
