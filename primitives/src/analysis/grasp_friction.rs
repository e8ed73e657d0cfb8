//! Orientation uncertainty from friction, §5.4.1 (eq 5.11–5.12, Fig 5.9–5.10): how far a
//! parallel-sided object may stay tilted between two cylindrical fingertips before the
//! grasp force leaves the friction cone and the object slides square.
//!
//! # The geometry
//!
//! Two fingertips of radius `r_f`, their centres level, squeeze an object of width `d`
//! whose faces are tilted by `ξ` from vertical. Each contact sits where the tip's normal
//! is the face normal, so the contact line between them is tilted by the grasp-force
//! angle `φ` (both angles from the horizontal):
//!
//! ```text
//! φ   = asin(2 r_f sin ξ / r12)                              (5.12)
//! r12 = sqrt(((d + 2 r_f) tan ξ)² + d²)    contact-to-contact distance
//! ```
//!
//! (Derived here from the tip centres `(d + 2 r_f)/cos ξ` apart: the contact vector is
//! `((d + 2r_f)/cos ξ − 2 r_f cos ξ, −2 r_f sin ξ)`, whose length squared is the `r12²`
//! above: the thesis's expression is exact, not a small-angle one.) The grasp force acts
//! along the contact line, at `φ + ξ` from the face normal; the grasp holds while that is
//! inside the friction cone `ψ = atan μ` (eq 5.11: `ψ ≥ φ + ξ`). The largest stable tilt
//! `ξ_max` solves `φ(ξ) + ξ = ψ`.
//!
//! `φ + ξ` depends on the sizes only through `d/r_f`, rises from 0 at `ξ = 0`, and is at
//! least `ξ`; so the root lies in `[0, ψ]`. It is found as the first sign change of
//! `φ(ξ) + ξ − ψ` on a 256-point grid of `[0, ψ]`, refined by bisection (60 halvings, to
//! the last bit of an angle): the first crossing is the edge of the stable set that
//! contains `ξ = 0`, whether or not the residual is monotone (it is, for every ratio
//! tried in the tests).
//!
//! # Limits
//!
//! - Point tips (`r_f ≪ d`, or `r_f = 0`): `φ → 0`, `ξ_max → atan μ`.
//! - Flat jaws (`r_f ≫ d`, or `d = 0`): `φ → 90° − ξ`, `ξ_max → 0`.
//! - `μ = 0`: `ψ = 0`, `ξ_max = 0`: without friction the object always slides square.
//! - `r_f = d = 0` has no geometry and is refused, as are negative sizes or friction and
//!   anything not finite.

use super::error::{AnalysisInputError, non_negative};

/// Grid points on `[0, ψ]` searched for the first crossing before bisection.
const SCAN_POINTS: usize = 256;

/// The friction cone's half-angle `ψ = atan μ`, rad (eq 5.11).
pub fn friction_cone_angle_rad(friction_coefficient: f64) -> f64 {
    friction_coefficient.atan()
}

/// The contact-to-contact distance `r12` (eq 5.12), m, for fingertips of radius
/// `tip_radius_m` on an object of width `width_m` tilted by `object_angle_rad`
/// (|ξ| < 90°).
pub fn contact_distance_m(object_angle_rad: f64, tip_radius_m: f64, width_m: f64) -> f64 {
    ((width_m + 2.0 * tip_radius_m) * object_angle_rad.tan()).hypot(width_m)
}

/// The grasp-force angle `φ` from the horizontal (eq 5.12), rad, for fingertips of
/// radius `tip_radius_m` on an object of width `width_m` tilted by `object_angle_rad`.
/// At `ξ = 0` it is 0 (for `d = 0` that is the limit from the side `d > 0`).
pub fn grasp_force_angle_rad(object_angle_rad: f64, tip_radius_m: f64, width_m: f64) -> f64 {
    let r12 = contact_distance_m(object_angle_rad, tip_radius_m, width_m);
    if r12 == 0.0 {
        return 0.0;
    }
    // |2 r_f sin ξ| ≤ r12 exactly (r12 ≥ 2 r_f |tan ξ|); clamp the last-bit excess.
    (2.0 * tip_radius_m * object_angle_rad.sin() / r12)
        .clamp(-1.0, 1.0)
        .asin()
}

/// The largest stable object tilt `ξ_max` (eq 5.11–5.12), rad: the root of
/// `φ(ξ) + ξ = atan μ` for cylindrical tips of radius `tip_radius_m` squeezing a
/// parallel-sided object of width `width_m` with friction coefficient
/// `friction_coefficient`. The object may rest anywhere in `±ξ_max`: that is the
/// orientation uncertainty of a grasp made without tactile sensing. See the module docs
/// for the limits (`μ = 0` gives 0; point tips `atan μ`; flat jaws 0).
pub fn max_stable_orientation_rad(
    friction_coefficient: f64,
    tip_radius_m: f64,
    width_m: f64,
) -> Result<f64, AnalysisInputError> {
    let mu = non_negative("friction_coefficient", friction_coefficient)?;
    let r_f = non_negative("tip_radius_m", tip_radius_m)?;
    let d = non_negative("width_m", width_m)?;
    if r_f == 0.0 && d == 0.0 {
        return Err(AnalysisInputError::new(
            "width_m",
            "and `tip_radius_m` are both 0: there is no grasp to evaluate",
        ));
    }
    if d == 0.0 {
        // Flat jaws: any tilt puts the contact line along the face.
        return Ok(0.0);
    }
    Ok(stable_angle_for_ratio(mu, r_f / d))
}

/// [`max_stable_orientation_rad`] for a width-to-tip-radius ratio `d/r_f` (the only way
/// the sizes enter), rad. `width_over_tip_radius` may be `+∞` (point tips); 0 is flat
/// jaws.
pub fn max_stable_orientation_for_ratio_rad(
    friction_coefficient: f64,
    width_over_tip_radius: f64,
) -> Result<f64, AnalysisInputError> {
    let mu = non_negative("friction_coefficient", friction_coefficient)?;
    if width_over_tip_radius.is_nan() || width_over_tip_radius < 0.0 {
        return Err(AnalysisInputError::new(
            "width_over_tip_radius",
            format!("must be a number ≥ 0 (∞ for point tips), got {width_over_tip_radius}"),
        ));
    }
    if width_over_tip_radius == 0.0 {
        return Ok(0.0);
    }
    Ok(stable_angle_for_ratio(mu, width_over_tip_radius.recip()))
}

/// One curve of Fig 5.10: `(μ, ξ_max in rad)` at each friction coefficient of
/// `friction_coefficients`, for one width-to-tip-radius ratio `d/r_f`.
pub fn orientation_uncertainty_curve(
    width_over_tip_radius: f64,
    friction_coefficients: &[f64],
) -> Result<Vec<(f64, f64)>, AnalysisInputError> {
    friction_coefficients
        .iter()
        .map(|&mu| {
            max_stable_orientation_for_ratio_rad(mu, width_over_tip_radius).map(|xi| (mu, xi))
        })
        .collect()
}

/// `ξ_max` for `μ ≥ 0` and `r_f/d` in `[0, ∞)` (d = 1).
fn stable_angle_for_ratio(mu: f64, tip_over_width: f64) -> f64 {
    let psi = friction_cone_angle_rad(mu);
    if psi == 0.0 || tip_over_width == 0.0 {
        // No friction: no stable tilt. Point tips: φ ≡ 0, the friction cone itself.
        return psi;
    }
    if !tip_over_width.is_finite() {
        // r_f/d overflowed (a huge tip on a vanishing width): flat jaws.
        return 0.0;
    }
    // A residual that overflows to NaN counts as unstable: the answer errs small.
    let residual = |xi: f64| {
        let r = grasp_force_angle_rad(xi, tip_over_width, 1.0) + xi - psi;
        if r.is_nan() { 0.0 } else { r }
    };
    // residual(0) = −ψ < 0 and residual(ψ) ≥ 0: a crossing exists in (0, ψ].
    let at = |i: usize| psi * i as f64 / SCAN_POINTS as f64;
    let upper = (1..=SCAN_POINTS)
        .find(|&i| residual(at(i)) >= 0.0)
        .unwrap_or(SCAN_POINTS);
    let (mut lo, mut hi) = (at(upper - 1), at(upper));
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) >= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn thesis_point_r_f_about_d_and_mu_1_is_15_to_20_degrees() {
        // §5.4.1: r_f ≈ d, μ ≈ 1 gives ±15–20°.
        let xi = max_stable_orientation_rad(1.0, 0.015, 0.015).unwrap() / DEG;
        println!("ξ_max(μ = 1, d = r_f) = {xi:.3}°");
        assert!((15.0..=20.0).contains(&xi), "{xi}");
        // The root satisfies eq 5.11 with equality.
        let phi = grasp_force_angle_rad(xi * DEG, 0.015, 0.015);
        assert!((phi + xi * DEG - 45.0 * DEG).abs() < 1e-12);
    }

    #[test]
    fn point_tips_give_the_friction_cone_and_flat_jaws_nothing() {
        for mu in [0.2, 0.5, 1.0, 2.0] {
            let point = max_stable_orientation_rad(mu, 1e-6, 0.02).unwrap();
            assert!((point - mu.atan()).abs() < 1e-3, "{mu}: {point}");
            assert_eq!(max_stable_orientation_rad(mu, 0.0, 0.02), Ok(mu.atan()));
            let flat = max_stable_orientation_rad(mu, 10.0, 0.02).unwrap();
            assert!(flat < 0.01 * mu.atan(), "{mu}: {flat}");
            assert_eq!(max_stable_orientation_rad(mu, 0.015, 0.0), Ok(0.0));
        }
    }

    #[test]
    fn frictionless_grasps_always_square_the_object() {
        assert_eq!(max_stable_orientation_rad(0.0, 0.015, 0.02), Ok(0.0));
        assert_eq!(max_stable_orientation_for_ratio_rad(0.0, 1.0), Ok(0.0));
    }

    #[test]
    fn only_the_ratio_matters_and_bigger_tips_hold_less_tilt() {
        let a = max_stable_orientation_rad(0.8, 0.015, 0.03).unwrap();
        let b = max_stable_orientation_rad(0.8, 0.15, 0.3).unwrap();
        let c = max_stable_orientation_for_ratio_rad(0.8, 2.0).unwrap();
        assert!((a - b).abs() < 1e-12 && (a - c).abs() < 1e-12);
        // Fig 5.10: curves fall as d/r_f falls, rise with μ.
        let ratios = [f64::INFINITY, 10.0, 2.0, 1.0, 0.5, 0.1];
        let mus = [0.1, 0.3, 0.6, 1.0, 1.5];
        let mut previous: Option<Vec<(f64, f64)>> = None;
        for ratio in ratios {
            let curve = orientation_uncertainty_curve(ratio, &mus).unwrap();
            assert!(
                curve.windows(2).all(|w| w[1].1 > w[0].1),
                "{ratio}: {curve:?}"
            );
            if let Some(p) = previous {
                assert!(p.iter().zip(&curve).all(|(a, b)| b.1 < a.1), "{ratio}");
            }
            previous = Some(curve);
        }
    }

    #[test]
    fn the_residual_is_monotone_so_the_root_is_unique() {
        for ratio in [0.05, 0.3, 1.0, 3.0, 30.0] {
            let f = |xi: f64| grasp_force_angle_rad(xi, 1.0 / ratio, 1.0) + xi;
            let steps: Vec<f64> = (0..=400)
                .map(|i| f(i as f64 * 89.0 / 400.0 * DEG))
                .collect();
            assert!(steps.windows(2).all(|w| w[1] >= w[0]), "{ratio}");
        }
    }

    /// Every finite input, however extreme, gives an error or an angle in `[0, atan μ]`.
    #[test]
    fn extreme_finite_inputs_give_an_angle_in_the_cone_or_an_error() {
        let values = [
            0.0,
            1e-308,
            1e-12,
            0.5,
            1.0,
            3.0,
            1e12,
            1e308,
            f64::MAX,
            -1.0,
        ];
        for &mu in &values {
            for &r_f in &values {
                for &d in &values {
                    if let Ok(xi) = max_stable_orientation_rad(mu, r_f, d) {
                        assert!((0.0..=mu.atan()).contains(&xi), "{mu} {r_f} {d}: {xi}");
                    }
                }
            }
        }
    }

    #[test]
    fn bad_input_is_refused_never_a_panic() {
        assert!(max_stable_orientation_rad(f64::NAN, 0.01, 0.01).is_err());
        assert!(max_stable_orientation_rad(1.0, -0.01, 0.01).is_err());
        assert!(max_stable_orientation_rad(1.0, 0.01, f64::INFINITY).is_err());
        assert!(max_stable_orientation_rad(-0.1, 0.01, 0.01).is_err());
        let both_zero = max_stable_orientation_rad(1.0, 0.0, 0.0).unwrap_err();
        assert!(both_zero.to_string().contains("no grasp"), "{both_zero}");
        assert!(max_stable_orientation_for_ratio_rad(1.0, f64::NAN).is_err());
        // Huge but finite inputs still give an angle in [0, atan μ], flat jaws 0.
        let xi = max_stable_orientation_rad(1e300, 1e-300, 1e300).unwrap();
        assert!((0.0..=std::f64::consts::FRAC_PI_2).contains(&xi));
        assert_eq!(max_stable_orientation_rad(1.0, 1e300, 1e-300), Ok(0.0));
        let huge = max_stable_orientation_rad(1.0, f64::MAX, 1.0).unwrap();
        assert!(huge < 1e-6, "{huge}");
    }
}
