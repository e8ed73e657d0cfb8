//! The "finger tip gain" of §5.3.3 (eq 5.8–5.10, Fig 5.5–5.7): why a centre of
//! compliance (CC) far from the fingertips limits the object stiffness the fingers can
//! deliver.
//!
//! # Frames and signs
//!
//! The thesis's frame of the planar hand: x along the jaw from finger 1 to finger 2,
//! y vertical, moments counter-clockwise positive about z. (deft's planar-hand plant
//! names these axes the other way round; see `deft_plants::hand`.)
//!
//! The thesis's words call `r_C1` the vector "from the CC to finger 1"; the sign of
//! eq 5.8 and of eq 5.9 as written hold for the vector from finger 1 *to the CC*
//! (`p_CC − p_1`), which is what these functions take: then eq 5.9 says the moment of
//! the object force at the CC about finger 1 equals the moment of the fingertip forces
//! about finger 1. With that, a disturbance `f_x` through a CC a height `r_C1y` above the
//! fingers needs `f_1y = −f_2y = f_x r_C1y / r_12x` (Fig 5.5), and the controller's
//! restoring force `f_x = −k_xx dx_1` gives eq 5.8.

use nalgebra::{Matrix2, Vector2};

use super::error::{AnalysisInputError, finite, non_negative};

/// Eq 5.8: the fingertip gain `k_tip = f_1y/dx_1 = −k_xx r_C1y / r_12x`, N/m: the
/// vertical force finger 1 must produce per metre of horizontal fingertip displacement,
/// for an object x stiffness `kxx_n_per_m` at a CC `cc_height_m` (= r_C1y, from finger
/// 1 to the CC, m) above the fingers and fingers `finger_spacing_m` (= r_12x, m) apart.
pub fn fingertip_gain_n_per_m(
    kxx_n_per_m: f64,
    cc_height_m: f64,
    finger_spacing_m: f64,
) -> Result<f64, AnalysisInputError> {
    let k = finite("kxx_n_per_m", kxx_n_per_m)?;
    let h = finite("cc_height_m", cc_height_m)?;
    let r12 = finite("finger_spacing_m", finger_spacing_m)?;
    if r12 == 0.0 {
        return Err(AnalysisInputError::new(
            "finger_spacing_m",
            "is 0: fingers at one point cannot balance a moment",
        ));
    }
    Ok(-k * h / r12)
}

/// Left side of eq 5.9: the z moment about finger 1, N·m, of the object force the
/// controller asks for at the CC, `r_C1 × k_x δx_CC`, with `r_C1` the vector from finger
/// 1 to the CC (m), `k_x` the translational object stiffness at the CC (N/m) and
/// `δx_CC = G δx_tip` the CC displacement the fingertip displacements map to (desired −
/// actual, m).
pub fn cc_force_moment_n_m(
    r_finger1_to_cc_m: Vector2<f64>,
    k_x_n_per_m: Matrix2<f64>,
    cc_displacement_m: Vector2<f64>,
) -> f64 {
    r_finger1_to_cc_m.perp(&(k_x_n_per_m * cc_displacement_m))
}

/// Right side of eq 5.9 and 5.10: the z moment about finger 1 of the fingertip forces,
/// `Σ r_1i × f_i`, N·m, with `r_1i` the vectors from finger 1 to each finger (m; finger
/// 1's own is zero and adds nothing) and `f_i` the forces they exert (N). Pairs beyond
/// the shorter list are ignored.
pub fn fingertip_moment_n_m(r_finger1_to_i_m: &[Vector2<f64>], forces_n: &[Vector2<f64>]) -> f64 {
    r_finger1_to_i_m
        .iter()
        .zip(forces_n)
        .map(|(r, f)| r.perp(f))
        .sum()
}

/// Left side of eq 5.10 in the plane: the restoring moment `k_θ δθ`, N·m, of a
/// rotational stiffness `k_theta_n_m_per_rad` for a rotation error `rotation_error_rad`.
/// Only the spacing of the fingers amplifies it (no CC lever arm).
pub fn rotational_moment_n_m(k_theta_n_m_per_rad: f64, rotation_error_rad: f64) -> f64 {
    k_theta_n_m_per_rad * rotation_error_rad
}

/// The equal and opposite vertical fingertip forces `(f_1y, f_2y)` of a two-finger grasp
/// that balance a moment `moment_n_m` about finger 1 (Fig 5.5: `−f_1y = f_2y`), N, for
/// fingers `finger_spacing_m` apart along x.
pub fn balancing_vertical_forces_n(
    moment_n_m: f64,
    finger_spacing_m: f64,
) -> Result<(f64, f64), AnalysisInputError> {
    let m = finite("moment_n_m", moment_n_m)?;
    let r12 = finite("finger_spacing_m", finger_spacing_m)?;
    if r12 == 0.0 {
        return Err(AnalysisInputError::new(
            "finger_spacing_m",
            "is 0: fingers at one point cannot balance a moment",
        ));
    }
    let f2y = m / r12;
    Ok((-f2y, f2y))
}

/// Fig 5.6: the largest x stiffness at a CC `cc_distance_m` (|r_C1|, m) from the
/// fingers that keeps the fingertip gain (eq 5.8) within `tip_gain_limit_n_per_m`,
/// N/m: `k_tip,max · r_12x / r_C1`, so that `k_x,max · r_C1` is constant for one object
/// width (`finger_spacing_m`, m). Capped at `between_fingers_max_n_per_m`, the largest
/// stiffness reachable with the CC between the fingers (thesis: 800 N/cm = 80,000 N/m),
/// which is also the value at `r_C1 = 0`; below the cap the product is constant, as the
/// thesis observes.
pub fn max_cc_stiffness_n_per_m(
    tip_gain_limit_n_per_m: f64,
    cc_distance_m: f64,
    finger_spacing_m: f64,
    between_fingers_max_n_per_m: f64,
) -> Result<f64, AnalysisInputError> {
    let limit = non_negative("tip_gain_limit_n_per_m", tip_gain_limit_n_per_m)?;
    let r_c1 = finite("cc_distance_m", cc_distance_m)?.abs();
    let r12 = non_negative("finger_spacing_m", finger_spacing_m)?;
    let cap = non_negative("between_fingers_max_n_per_m", between_fingers_max_n_per_m)?;
    if r_c1 == 0.0 {
        return Ok(cap);
    }
    Ok((limit * r12 / r_c1).min(cap))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_5_8_grows_with_cc_height_and_falls_with_spacing() {
        // k_xx = 800 N/cm, CC 4 cm above fingers 2 cm apart: 1600 N/cm at the tip.
        let k = fingertip_gain_n_per_m(80_000.0, 0.04, 0.02).unwrap();
        assert!((k + 160_000.0).abs() < 1e-6, "{k}");
        assert_eq!(fingertip_gain_n_per_m(1.0, 0.0, 0.02), Ok(0.0));
        assert!(fingertip_gain_n_per_m(1.0, 0.01, 0.0).is_err());
        assert!(fingertip_gain_n_per_m(f64::NAN, 0.01, 0.02).is_err());
    }

    /// Eq 5.8 follows from eq 5.9: a translation dx of both tips, a CC at height h, the
    /// controller's restoring force, and the vertical forces that balance its moment.
    #[test]
    fn eq_5_9_moment_balance_gives_eq_5_8() {
        let (kxx, h, r12, dx) = (5000.0, 0.03, 0.025, 0.001);
        let k = Matrix2::new(kxx, 0.0, 0.0, 2000.0);
        // δx = desired − actual = −dx: the restoring force points back.
        let moment = cc_force_moment_n_m(Vector2::new(r12 / 2.0, h), k, Vector2::new(-dx, 0.0));
        let (f1y, f2y) = balancing_vertical_forces_n(moment, r12).unwrap();
        let tips = [Vector2::zeros(), Vector2::new(r12, 0.0)];
        let forces = [Vector2::new(0.0, f1y), Vector2::new(0.0, f2y)];
        assert!((fingertip_moment_n_m(&tips, &forces) - moment).abs() < 1e-12);
        let k_tip = fingertip_gain_n_per_m(kxx, h, r12).unwrap();
        assert!(
            (f1y / dx - k_tip).abs() < 1e-6 * k_tip.abs(),
            "{f1y} {k_tip}"
        );
        assert_eq!(rotational_moment_n_m(2.5, 0.1), 0.25);
    }

    #[test]
    fn fig_5_6_product_is_constant_below_the_cap() {
        let (limit, r12, cap) = (20_000.0, 0.02, 80_000.0);
        let products: Vec<f64> = [0.01, 0.02, 0.05, 0.1]
            .iter()
            .map(|&r| max_cc_stiffness_n_per_m(limit, r, r12, cap).unwrap() * r)
            .collect();
        assert!(
            products.iter().all(|p| (p - limit * r12).abs() < 1e-9),
            "{products:?}"
        );
        // Close to the fingers the cap holds.
        assert_eq!(max_cc_stiffness_n_per_m(limit, 0.001, r12, cap), Ok(cap));
        assert_eq!(max_cc_stiffness_n_per_m(limit, 0.0, r12, cap), Ok(cap));
        assert!(max_cc_stiffness_n_per_m(-1.0, 0.01, r12, cap).is_err());
    }
}
