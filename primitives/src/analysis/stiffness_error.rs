//! The stiffness error matrix of §5.4.3 (eq 5.13–5.16): what a wrong grasp model does to
//! the object stiffness a Cartesian object-stiffness controller delivers.
//!
//! # Vectors
//!
//! Planar two-finger grasp, the thesis's frame (x along the jaw from finger 1 to finger
//! 2, y vertical, moments counter-clockwise about z). Object force and displacement are
//! augmented with the grasp force (eq 5.15 context): `f_obj = [f_x, f_y, τ, f_g]` (N, N,
//! N·m, N) and `δx = [x, y, θ, 1]` (m, m, rad, –); the fingertip forces are
//! `f_tip = [f_1x, f_1y, f_2x, f_2y]` (N).
//!
//! # Conventions: grasp matrix and Jacobian
//!
//! - **Grasp matrix.** `f_tip = Gᵀ f_obj` (eq 5.2), so `G⁻ᵀ = W` maps fingertip forces to
//!   the object force: `f_x = f_1x + f_2x`, `f_y = f_1y + f_2y`, `τ = c_1 × f_1 + c_2 × f_2`
//!   (the contacts `c_i` relative to the CC) and `f_g = f_1 · n`, finger 1's push along
//!   the grasp direction `n` (finger 2 reacts). A [`PlanarGrasp`] is one such model; its
//!   [`wrench_map`] is `W`.
//! - **Jacobian.** `J` maps joint rates to the contact points' velocities. The planar
//!   hand's fingertips keep their orientation (parallel linkages, §5.3.1), so a contact
//!   point moves with its tip whatever its place on the tip: `J_act = J_cal` and the
//!   Jacobians cancel in eq 5.15. What remains is the grasp model:
//!   `E = G_act⁻ᵀ G_calᵀ = W_act W_cal⁻¹` (eq 5.15) and `K_act = E K_obj Eᵀ` (eq 5.16), with
//!   `f_act = E f_cmd` and `δx_cal = Eᵀ δx_act`. A right model gives `E = I`.
//!
//! # The §5.4.3 example, and what reproduces the printed E
//!
//! Tips of radius `r_f` on an object of width `d`; the controller assumes `ξ = φ = 0`:
//! contacts at `(∓d/2, 0)` from a CC midway, `n = x̂`. The object is really tilted by
//! `ξ`. The printed matrix (r_f = 1.5 cm, d = 2 cm, ξ = 5°)
//!
//! ```text
//! E = [[1, 0, 0, 0], [0, 1, 0, 0], [0.131, −0.006, 1, 0], [0, 0.044, −0.044, 0.996]]
//! ```
//!
//! is, entry for entry, `r_f sin ξ`, `−r_f (1 − cos ξ)`, `sin ξ / 2`, `−sin ξ / d` and
//! `cos ξ` with lengths in **cm** (torque in N·cm). [`printed_example_grasps`] is the
//! actual model that gives exactly these: the grasp direction turned to the object's
//! normal, `n = (cos ξ, sin ξ)`, and both contacts displaced, relative to the CC, by
//! finger 1's contact error `Δ = r_f (cos ξ − 1, −sin ξ)` (the contact rolled by ξ on a
//! tip of radius r_f). The `Δ` rows give the τ row (`τ_act = τ + Δ × f`), the turned
//! normal the f_g row. This is a reconstruction from the print: a rigid tilted
//! parallel-sided object would move the two contacts in opposite directions, and finger
//! 1's contact up rather than down; [`tilted_object_grasps`] is that model, whose E
//! couples τ to f_g instead (tested below; it does not reproduce the print).
//!
//! **Units.** Functions here are SI (m, N·m): the τ row's force entries are metres and the
//! f_g row's τ entry is 1/m. [`in_thesis_units`] rescales to N·cm, where the printed
//! numbers appear (`E_cm = S E S⁻¹`, `S = diag(1, 1, 100, 1)`).

use nalgebra::{Matrix4, Vector2};

use super::error::{AnalysisInputError, finite, non_negative};

/// One grasp model of a planar two-finger grasp: where the contacts are relative to the
/// CC and along which direction finger 1 pushes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanarGrasp {
    /// Finger 1's contact relative to the CC, m.
    pub contact_1_m: Vector2<f64>,
    /// Finger 2's contact relative to the CC, m.
    pub contact_2_m: Vector2<f64>,
    /// Unit direction of finger 1's grasp force into the object (the face normal).
    pub grasp_direction: Vector2<f64>,
}

/// `W = G⁻ᵀ` of a grasp model: fingertip forces `[f_1x, f_1y, f_2x, f_2y]` (N) to the
/// object force `[f_x, f_y, τ, f_g]` (N, N, N·m, N).
pub fn wrench_map(g: &PlanarGrasp) -> Matrix4<f64> {
    let (c1, c2, n) = (g.contact_1_m, g.contact_2_m, g.grasp_direction);
    #[rustfmt::skip]
    let w = Matrix4::new(
        1.0, 0.0, 1.0, 0.0,
        0.0, 1.0, 0.0, 1.0,
        -c1.y, c1.x, -c2.y, c2.x,
        n.x, n.y, 0.0, 0.0,
    );
    w
}

/// Eq 5.15: the stiffness error matrix `E = W_act W_cal⁻¹` (SI) of a controller that
/// uses grasp model `calculated` while the grasp is really `actual` (the Jacobians
/// cancel; see the module docs). Refused if the calculated model cannot be inverted
/// (contacts at one point or a grasp direction along the contact line's normal).
pub fn stiffness_error_matrix(
    actual: &PlanarGrasp,
    calculated: &PlanarGrasp,
) -> Result<Matrix4<f64>, AnalysisInputError> {
    for g in [actual, calculated] {
        let parts = [
            g.contact_1_m.x,
            g.contact_1_m.y,
            g.contact_2_m.x,
            g.contact_2_m.y,
            g.grasp_direction.x,
            g.grasp_direction.y,
        ];
        if let Some(bad) = parts.iter().find(|v| !v.is_finite()) {
            return Err(AnalysisInputError::new(
                "grasp",
                format!("has a coordinate that is not finite ({bad})"),
            ));
        }
    }
    let inverse = wrench_map(calculated).try_inverse().ok_or_else(|| {
        AnalysisInputError::new(
            "calculated",
            "grasp model is singular: its fingertip forces cannot be found from an object force",
        )
    })?;
    Ok(wrench_map(actual) * inverse)
}

/// Eq 5.16: the actual object stiffness `K_act = E K_obj Eᵀ`, in the units of `k_obj`
/// (which must match `e`'s).
pub fn actual_stiffness(e: &Matrix4<f64>, k_obj: &Matrix4<f64>) -> Matrix4<f64> {
    e * k_obj * e.transpose()
}

/// `e` (SI) in the thesis's units, torque in N·cm and lengths in cm: `S e S⁻¹` with
/// `S = diag(1, 1, 100, 1)`.
pub fn in_thesis_units(e: &Matrix4<f64>) -> Matrix4<f64> {
    let s = Matrix4::from_diagonal(&nalgebra::Vector4::new(1.0, 1.0, 100.0, 1.0));
    let s_inv = Matrix4::from_diagonal(&nalgebra::Vector4::new(1.0, 1.0, 0.01, 1.0));
    s * e * s_inv
}

/// The controller's model of §5.4.3 with no tactile sensing (`ξ = φ = 0`): contacts at
/// `(∓width/2, 0)` from a CC midway, grasp along x.
pub fn assumed_square_grasp(width_m: f64) -> PlanarGrasp {
    PlanarGrasp {
        contact_1_m: Vector2::new(-width_m / 2.0, 0.0),
        contact_2_m: Vector2::new(width_m / 2.0, 0.0),
        grasp_direction: Vector2::x(),
    }
}

/// The §5.4.3 example as printed: `(actual, calculated)` for tips of radius
/// `tip_radius_m` on an object of width `width_m` that is really at
/// `orientation_error_rad` while the controller assumes 0. The actual model is the
/// reconstruction in the module docs (both contacts displaced by finger 1's contact
/// error, grasp along the tilted normal); with [`stiffness_error_matrix`] and
/// [`in_thesis_units`] it gives the printed E.
pub fn printed_example_grasps(
    tip_radius_m: f64,
    width_m: f64,
    orientation_error_rad: f64,
) -> Result<(PlanarGrasp, PlanarGrasp), AnalysisInputError> {
    let (r_f, d, xi) = example_inputs(tip_radius_m, width_m, orientation_error_rad)?;
    let calculated = assumed_square_grasp(d);
    let shift = r_f * Vector2::new(xi.cos() - 1.0, -xi.sin());
    let actual = PlanarGrasp {
        contact_1_m: calculated.contact_1_m + shift,
        contact_2_m: calculated.contact_2_m + shift,
        grasp_direction: Vector2::new(xi.cos(), xi.sin()),
    };
    Ok((actual, calculated))
}

/// A rigid parallel-sided object tilted by `orientation_error_rad` between level tips of
/// radius `tip_radius_m` (Fig 5.9 geometry), `(actual, calculated)`: the tip centres
/// `(d + 2 r_f)/cos ξ` apart, each contact where the tip's normal is the face normal
/// `(cos ξ, sin ξ)`, the CC midway; the controller assumes the contacts `r_f` from each
/// centre along x. For comparison with [`printed_example_grasps`] (see the module docs).
pub fn tilted_object_grasps(
    tip_radius_m: f64,
    width_m: f64,
    orientation_error_rad: f64,
) -> Result<(PlanarGrasp, PlanarGrasp), AnalysisInputError> {
    let (r_f, d, xi) = example_inputs(tip_radius_m, width_m, orientation_error_rad)?;
    let half_centres = (d + 2.0 * r_f) / xi.cos() / 2.0;
    let n = Vector2::new(xi.cos(), xi.sin());
    let actual = PlanarGrasp {
        contact_1_m: Vector2::new(-half_centres, 0.0) + r_f * n,
        contact_2_m: Vector2::new(half_centres, 0.0) - r_f * n,
        grasp_direction: n,
    };
    Ok((actual, assumed_square_grasp(2.0 * (half_centres - r_f))))
}

fn example_inputs(
    tip_radius_m: f64,
    width_m: f64,
    orientation_error_rad: f64,
) -> Result<(f64, f64, f64), AnalysisInputError> {
    let r_f = non_negative("tip_radius_m", tip_radius_m)?;
    let d = non_negative("width_m", width_m)?;
    let xi = finite("orientation_error_rad", orientation_error_rad)?;
    if d == 0.0 {
        return Err(AnalysisInputError::new(
            "width_m",
            "is 0: contacts at one point cannot carry a moment",
        ));
    }
    if xi.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(AnalysisInputError::new(
            "orientation_error_rad",
            format!("must be within ±90°, got {:.1}°", xi.to_degrees()),
        ));
    }
    Ok((r_f, d, xi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[rustfmt::skip]
    const PRINTED: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.131, -0.006, 1.0, 0.0],
        [0.0, 0.044, -0.044, 0.996],
    ];

    fn printed_e(error_deg: f64) -> Matrix4<f64> {
        let (act, cal) = printed_example_grasps(0.015, 0.02, error_deg.to_radians()).unwrap();
        in_thesis_units(&stiffness_error_matrix(&act, &cal).unwrap())
    }

    #[test]
    fn the_5_degree_example_gives_the_printed_matrix() {
        let e = printed_e(5.0);
        println!("E (N, N·cm) =\n{e:.3}");
        for (i, row) in PRINTED.iter().enumerate() {
            for (j, &want) in row.iter().enumerate() {
                assert!(
                    (e[(i, j)] - want).abs() <= 0.003,
                    "E[{i}][{j}] = {} vs {want}",
                    e[(i, j)]
                );
            }
        }
        // The printed K_actual for K_obj = I is E Eᵀ to first order (its (3,3) drops r_f² sin² ξ).
        let k = actual_stiffness(&e, &Matrix4::identity());
        assert!((k[(0, 2)] - 0.131).abs() <= 0.003 && (k[(1, 3)] - 0.044).abs() <= 0.003);
        assert!((k[(2, 3)] + 0.044).abs() <= 0.003 && (k[(3, 3)] - 0.996).abs() <= 0.003);
        assert!((k - k.transpose()).norm() < 1e-12);
    }

    #[test]
    fn a_right_model_gives_the_identity() {
        for g in [
            assumed_square_grasp(0.02),
            printed_example_grasps(0.015, 0.02, 0.1).unwrap().0,
            tilted_object_grasps(0.015, 0.02, -0.2).unwrap().0,
        ] {
            let e = stiffness_error_matrix(&g, &g).unwrap();
            assert!((e - Matrix4::identity()).norm() < 1e-12, "{e}");
        }
        assert_eq!(printed_e(0.0), Matrix4::identity());
    }

    #[test]
    fn minus_5_degrees_flips_the_odd_entries_only() {
        let (plus, minus) = (printed_e(5.0), printed_e(-5.0));
        for (i, j) in [(2, 0), (3, 1), (3, 2)] {
            assert!((plus[(i, j)] + minus[(i, j)]).abs() < 1e-12, "[{i}][{j}]");
            assert!(plus[(i, j)].abs() > 0.04);
        }
        for (i, j) in [(2, 1), (3, 3), (2, 2)] {
            assert!((plus[(i, j)] - minus[(i, j)]).abs() < 1e-12, "[{i}][{j}]");
        }
        assert!((minus[(2, 0)] + 0.131).abs() <= 0.003 && (minus[(3, 1)] + 0.044).abs() <= 0.003);
    }

    #[test]
    fn si_entries_are_the_thesis_entries_in_metres() {
        let (act, cal) = printed_example_grasps(0.015, 0.02, 5f64.to_radians()).unwrap();
        let e = stiffness_error_matrix(&act, &cal).unwrap();
        assert!((e[(2, 0)] - 0.015 * 5f64.to_radians().sin()).abs() < 1e-12);
        assert!((e[(3, 2)] + 5f64.to_radians().sin() / 0.02).abs() < 1e-9);
    }

    /// The rigid tilted-object model does not give the print: it couples the grasp
    /// force into the moment (the contacts sit on opposite sides of the CC line).
    #[test]
    fn the_rigid_tilted_object_model_differs_from_the_print() {
        let (act, cal) = tilted_object_grasps(0.015, 0.02, 5f64.to_radians()).unwrap();
        let e = in_thesis_units(&stiffness_error_matrix(&act, &cal).unwrap());
        println!("rigid tilted object, E (N, N·cm) =\n{e:.3}");
        assert!(
            (e[(2, 0)] - 0.131).abs() > 0.05 || e[(2, 3)].abs() > 0.05,
            "{e}"
        );
    }

    #[test]
    fn bad_models_are_refused() {
        let mut g = assumed_square_grasp(0.02);
        g.contact_2_m = g.contact_1_m;
        g.grasp_direction = Vector2::y();
        assert!(stiffness_error_matrix(&assumed_square_grasp(0.02), &g).is_err());
        assert!(printed_example_grasps(f64::NAN, 0.02, 0.1).is_err());
        assert!(printed_example_grasps(0.015, 0.0, 0.1).is_err());
        assert!(printed_example_grasps(0.015, 0.02, 2.0).is_err());
        g.contact_1_m.x = f64::INFINITY;
        assert!(stiffness_error_matrix(&g, &assumed_square_grasp(0.02)).is_err());
    }
}
