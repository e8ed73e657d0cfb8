//! Peg insertion, §5.5.1–5.5.2: the least object stiffness that gets a peg's chamfer
//! into the hole (eq 5.17–5.20), and Whitney's insertion force in two-point contact
//! (eq 5.21, Fig 5.15). Variables follow Whitney [1982] as the thesis does (Fig 5.14).
//!
//! # Minimum stiffness (eq 5.17–5.20)
//!
//! The tip must land within clearance plus chamfer: `cR + w > L_g θ_o + ε_o` (5.17), where
//! friction at the object adds `f_μ/k_x` and `τ_μ/k_θ` to the sensing errors `ε_a`, `θ_a`
//! (5.18). Solving for the stiffness:
//!
//! ```text
//! k_x > f_μ / (cR + w − L_g θ_o − ε_a)          (5.19)
//! k_θ > τ_μ L_g / (cR + w − L_g θ_a − ε_o)      (5.20)
//! ```
//!
//! The thesis prints `ε_a` in the denominator of eq 5.20; substituting eq 5.18 in full
//! gives `ε_o` (sensing plus friction error), which [`min_rotational_stiffness_n_m_per_rad`]
//! takes as its lateral error: pass `ε_a` for the printed form. Both grow linearly with
//! friction; when the errors alone use up clearance and chamfer the denominator is ≤ 0,
//! no stiffness suffices and the insertion fails ([`InsertionFailure::ErrorsExceedClearance`]).
//!
//! # Two-point insertion force (eq 5.21)
//!
//! ```text
//! F_z = (2μ/l) [(k_x L_g² + k_θ) G + E] + μ (1 + 2μr/l) [−k_x L_g G − E/L_g]
//! E = k_x L_g ε_o^w,  G = θ_o − 2(R − r)/l,  ε_o^w = ε_o + R − r
//! ```
//!
//! The OCR of the print reads the second factor as `(1 + μ 2r / l)` with the bracket in
//! the wrong place; `(1 + μ·2r/l)` is the only reading in which every term is a force
//! (`(1 + 2μr)/l` would add a length to a number), and it is Whitney's. `E/L_g` is
//! evaluated as `k_x ε_o^w`, so `L_g = 0` (CC at the tip) is allowed.
//!
//! **Where two-point contact exists.** At depth `l` the hole lets the peg tilt at most
//! `2(R − r)/l`; the compliance tilts it by `θ_o`. Two-point contact holds once the
//! clearance angle falls below the tilt, `G ≥ 0`, i.e. from `l₂ = 2(R − r)/θ_o` on (none if
//! `θ_o ≤ 0`). [`max_insertion_force`] searches `[l₂, max_depth]` (Fig 5.15 plots that
//! maximum over `k_x` and `L_g`).
//!
//! **Shape.** With the Fig 5.15 condition the maximum falls with smaller `L_g` and with
//! smaller `k_x` for CC distances from about 5 mm up; with the CC within a few mm of the
//! tip the `k_θ` term dominates (≈ 0.3 N) and the maximum barely depends on `k_x` (it
//! even falls slightly with larger `k_x` there, through the `−E/L_g = −k_x ε_o^w` term).

use std::fmt;

use super::error::{AnalysisInputError, finite, non_negative, positive};

/// Why a minimum stiffness has no value.
#[derive(Clone, Debug, PartialEq)]
pub enum InsertionFailure {
    /// An input is not a number in its range.
    BadInput(AnalysisInputError),
    /// The position errors alone use up clearance plus chamfer: no stiffness gets the
    /// peg into the hole. `margin_m` is the (≤ 0) denominator of eq 5.19/5.20, m.
    ErrorsExceedClearance {
        /// `cR + w − L_g θ − ε`, m (≤ 0).
        margin_m: f64,
    },
}

impl fmt::Display for InsertionFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InsertionFailure::BadInput(e) => write!(f, "{e}"),
            InsertionFailure::ErrorsExceedClearance { margin_m } => write!(
                f,
                "the insertion fails: the position errors exceed clearance plus chamfer by {:.3} mm",
                -margin_m * 1000.0
            ),
        }
    }
}

impl std::error::Error for InsertionFailure {}

impl From<AnalysisInputError> for InsertionFailure {
    fn from(e: AnalysisInputError) -> Self {
        InsertionFailure::BadInput(e)
    }
}

/// Eq 5.17's right side: the tip's position error `L_g θ + ε`, m, for a CC
/// `cc_to_tip_m` from the tip, an angle error `angle_error_rad` and a lateral error
/// `lateral_error_m` at the CC.
pub fn tip_position_error_m(cc_to_tip_m: f64, angle_error_rad: f64, lateral_error_m: f64) -> f64 {
    cc_to_tip_m * angle_error_rad + lateral_error_m
}

/// Eq 5.19: the least lateral object stiffness, N/m, for which friction
/// `friction_force_n` (f_μ, N) at the object still leaves the tip inside clearance
/// `clearance_m` (cR, m) plus chamfer `chamfer_m` (w, m), with the CC `cc_to_tip_m`
/// (L_g, m) from the tip, total angle error `angle_error_rad` (θ_o, rad) and position
/// sensing error `position_error_m` (ε_a, m). Errors are magnitudes (their absolute
/// value is used). 0 without friction.
pub fn min_lateral_stiffness_n_per_m(
    friction_force_n: f64,
    clearance_m: f64,
    chamfer_m: f64,
    cc_to_tip_m: f64,
    angle_error_rad: f64,
    position_error_m: f64,
) -> Result<f64, InsertionFailure> {
    let f = non_negative("friction_force_n", friction_force_n)?;
    let margin = margin_m(
        clearance_m,
        chamfer_m,
        cc_to_tip_m,
        angle_error_rad,
        position_error_m,
    )?;
    Ok(f / margin)
}

/// Eq 5.20: the least rotational object stiffness, N·m/rad, for friction torque
/// `friction_torque_n_m` (τ_μ, N·m), with the angle sensing error `angle_error_rad`
/// (θ_a) and the lateral error at the CC `lateral_error_m` (ε_o; the print's ε_a, see the
/// module docs); other inputs as [`min_lateral_stiffness_n_per_m`].
pub fn min_rotational_stiffness_n_m_per_rad(
    friction_torque_n_m: f64,
    clearance_m: f64,
    chamfer_m: f64,
    cc_to_tip_m: f64,
    angle_error_rad: f64,
    lateral_error_m: f64,
) -> Result<f64, InsertionFailure> {
    let tau = non_negative("friction_torque_n_m", friction_torque_n_m)?;
    let margin = margin_m(
        clearance_m,
        chamfer_m,
        cc_to_tip_m,
        angle_error_rad,
        lateral_error_m,
    )?;
    Ok(tau * cc_to_tip_m / margin)
}

/// `cR + w − L_g |θ| − |ε|`, m, if positive.
fn margin_m(
    clearance_m: f64,
    chamfer_m: f64,
    cc_to_tip_m: f64,
    angle_error_rad: f64,
    position_error_m: f64,
) -> Result<f64, InsertionFailure> {
    let c = non_negative("clearance_m", clearance_m)?;
    let w = non_negative("chamfer_m", chamfer_m)?;
    let l_g = non_negative("cc_to_tip_m", cc_to_tip_m)?;
    let theta = finite("angle_error_rad", angle_error_rad)?.abs();
    let eps = finite("position_error_m", position_error_m)?.abs();
    let margin = c + w - tip_position_error_m(l_g, theta, eps);
    if margin > 0.0 {
        Ok(margin)
    } else {
        Err(InsertionFailure::ErrorsExceedClearance { margin_m: margin })
    }
}

/// The parameters of eq 5.21, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoPointInsertion {
    /// Lateral object stiffness `k_x` at the CC, N/m.
    pub lateral_stiffness_n_per_m: f64,
    /// Rotational object stiffness `k_θ` at the CC, N·m/rad.
    pub rotational_stiffness_n_m_per_rad: f64,
    /// Distance `L_g` from the CC to the peg tip, m.
    pub cc_to_tip_m: f64,
    /// Initial angular error `θ_o`, rad.
    pub angle_error_rad: f64,
    /// Initial lateral error `ε_o`, m.
    pub lateral_error_m: f64,
    /// Peg–hole friction coefficient `μ`.
    pub friction_coefficient: f64,
    /// Peg radius `r`, m.
    pub peg_radius_m: f64,
    /// Hole radius `R`, m (> r).
    pub hole_radius_m: f64,
}

impl TwoPointInsertion {
    /// The Fig 5.15 condition at one `(k_x, L_g)`: k_θ = 100 N·cm/rad, θ_o = 1°,
    /// ε_o = 0.01 cm, μ = 0.1, r = 0.6325 cm, R = 0.6350 cm.
    pub fn fig_5_15(lateral_stiffness_n_per_m: f64, cc_to_tip_m: f64) -> Self {
        TwoPointInsertion {
            lateral_stiffness_n_per_m,
            rotational_stiffness_n_m_per_rad: 1.0,
            cc_to_tip_m,
            angle_error_rad: 1f64.to_radians(),
            lateral_error_m: 1e-4,
            friction_coefficient: 0.1,
            peg_radius_m: 0.006325,
            hole_radius_m: 0.00635,
        }
    }

    /// These parameters if each is a number in its range (stiffnesses, distances and
    /// friction ≥ 0, radii > 0 with the hole wider than the peg).
    pub fn checked(self) -> Result<Self, AnalysisInputError> {
        non_negative("lateral_stiffness_n_per_m", self.lateral_stiffness_n_per_m)?;
        non_negative(
            "rotational_stiffness_n_m_per_rad",
            self.rotational_stiffness_n_m_per_rad,
        )?;
        non_negative("cc_to_tip_m", self.cc_to_tip_m)?;
        finite("angle_error_rad", self.angle_error_rad)?;
        finite("lateral_error_m", self.lateral_error_m)?;
        non_negative("friction_coefficient", self.friction_coefficient)?;
        let r = positive("peg_radius_m", self.peg_radius_m)?;
        let big_r = positive("hole_radius_m", self.hole_radius_m)?;
        if big_r <= r {
            return Err(AnalysisInputError::new(
                "hole_radius_m",
                format!("must be larger than the peg radius {r} m, got {big_r} m"),
            ));
        }
        Ok(self)
    }

    /// Where two-point contact begins, `l₂ = 2(R − r)/θ_o`, m; `None` if `θ_o ≤ 0` (the
    /// compliance does not tilt the peg into the far wall).
    pub fn two_point_start_m(&self) -> Option<f64> {
        (self.angle_error_rad > 0.0)
            .then(|| 2.0 * (self.hole_radius_m - self.peg_radius_m) / self.angle_error_rad)
    }

    /// Eq 5.21: the insertion force `F_z` at insertion depth `depth_m` (l > 0), N. Only
    /// meaningful in two-point contact (`l ≥ l₂`).
    pub fn force_n(&self, depth_m: f64) -> f64 {
        let p = self;
        let (mu, l, k, l_g) = (
            p.friction_coefficient,
            depth_m,
            p.lateral_stiffness_n_per_m,
            p.cc_to_tip_m,
        );
        let clearance = p.hole_radius_m - p.peg_radius_m;
        let eps_w = p.lateral_error_m + clearance;
        let e = k * l_g * eps_w;
        let e_over_lg = k * eps_w;
        let g = p.angle_error_rad - 2.0 * clearance / l;
        let moment = (k * l_g * l_g + p.rotational_stiffness_n_m_per_rad) * g + e;
        let lateral = -k * l_g * g - e_over_lg;
        2.0 * mu / l * moment + mu * (1.0 + 2.0 * mu * p.peg_radius_m / l) * lateral
    }
}

/// The largest insertion force over two-point contact, from `l₂` to `max_depth_m`:
/// `(depth, force)` in m and N, or `None` if two-point contact does not occur before
/// `max_depth_m`. A logarithmic scan of 2000 depths refined by golden-section search.
pub fn max_insertion_force(
    p: &TwoPointInsertion,
    max_depth_m: f64,
) -> Result<Option<(f64, f64)>, AnalysisInputError> {
    let p = p.checked()?;
    let max_depth = positive("max_depth_m", max_depth_m)?;
    let Some(start) = p.two_point_start_m() else {
        return Ok(None);
    };
    if start > max_depth {
        return Ok(None);
    }
    const N: usize = 2000;
    let (lo, hi) = (start.ln(), max_depth.ln());
    let at = |i: usize| (lo + (hi - lo) * i as f64 / N as f64).exp();
    let best = (0..=N)
        .map(|i| (i, p.force_n(at(i))))
        .fold((0, f64::NEG_INFINITY), |b, c| if c.1 > b.1 { c } else { b })
        .0;
    let (mut a, mut b) = (at(best.saturating_sub(1)), at((best + 1).min(N)));
    let inv_phi = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..80 {
        let c = b - inv_phi * (b - a);
        let d = a + inv_phi * (b - a);
        if p.force_n(c) >= p.force_n(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let l = 0.5 * (a + b);
    Ok(Some((l, p.force_n(l))))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmax(kx_n_per_cm: f64, l_g_cm: f64) -> f64 {
        let p = TwoPointInsertion::fig_5_15(kx_n_per_cm * 100.0, l_g_cm / 100.0);
        max_insertion_force(&p, 0.05).unwrap().unwrap().1
    }

    #[test]
    fn fig_5_15_max_force_falls_with_smaller_cc_distance_and_stiffness() {
        let kxs = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0];
        let lgs = [1.0, 2.0, 4.5, 10.0];
        for &kx in &kxs {
            let row: Vec<f64> = lgs.iter().map(|&l| fmax(kx, l)).collect();
            println!("k_x = {kx} N/cm: F_max = {row:.3?} N at L_g = {lgs:?} cm");
            assert!(row.windows(2).all(|w| w[1] > w[0]), "{kx}: {row:?}");
        }
        for &l in &lgs {
            let col: Vec<f64> = kxs.iter().map(|&k| fmax(k, l)).collect();
            assert!(col.windows(2).all(|w| w[1] > w[0]), "{l}: {col:?}");
        }
        // Magnitudes: a fraction of a newton to a few newtons.
        assert!((0.2..0.5).contains(&fmax(1.0, 1.0)));
        assert!((3.0..10.0).contains(&fmax(20.0, 10.0)));
    }

    #[test]
    fn the_maximum_is_inside_two_point_contact_and_is_a_maximum() {
        let p = TwoPointInsertion::fig_5_15(400.0, 0.045);
        let l2 = p.two_point_start_m().unwrap();
        assert!((l2 - 2.0 * 2.5e-5 / 1f64.to_radians()).abs() < 1e-12);
        let (l, f) = max_insertion_force(&p, 0.05).unwrap().unwrap();
        assert!(l > l2 && l < 0.05, "{l}");
        assert!(f >= p.force_n(l * 0.9) && f >= p.force_n(l * 1.1));
        // G = 0 at l₂: only the E terms remain there.
        let eps_w = 1e-4 + 2.5e-5;
        let at_start = 2.0 * 0.1 / l2 * 400.0 * 0.045 * eps_w
            - 0.1 * (1.0 + 2.0 * 0.1 * 0.006325 / l2) * 400.0 * eps_w;
        assert!((p.force_n(l2) - at_start).abs() < 1e-9);
        // No two-point contact before the depth limit, or without a tilt.
        assert_eq!(max_insertion_force(&p, l2 / 2.0), Ok(None));
        let level = TwoPointInsertion {
            angle_error_rad: 0.0,
            ..p
        };
        assert_eq!(max_insertion_force(&level, 0.05), Ok(None));
    }

    #[test]
    fn frictionless_insertion_needs_no_force() {
        let p = TwoPointInsertion {
            friction_coefficient: 0.0,
            ..TwoPointInsertion::fig_5_15(400.0, 0.045)
        };
        assert_eq!(p.force_n(0.01), 0.0);
    }

    #[test]
    fn eq_5_19_grows_linearly_with_friction_and_fails_past_the_chamfer() {
        let k = |f| min_lateral_stiffness_n_per_m(f, 1e-5, 5e-4, 0.045, 0.002, 1e-4).unwrap();
        assert!((k(0.4) / k(0.1) - 4.0).abs() < 1e-12);
        let margin = 1e-5 + 5e-4 - 0.045 * 0.002 - 1e-4;
        assert!((k(0.1) - 0.1 / margin).abs() < 1e-9);
        assert_eq!(k(0.0), 0.0);
        let fails = min_lateral_stiffness_n_per_m(0.1, 1e-5, 5e-4, 0.045, 6f64.to_radians(), 0.0);
        // §5.5.3: a 6° error at 45 mm is 4.7 mm at the tip, far past a 0.5 mm chamfer.
        match fails {
            Err(InsertionFailure::ErrorsExceedClearance { margin_m }) => {
                assert!((margin_m + 0.045 * 6f64.to_radians() - 5.1e-4).abs() < 1e-12)
            }
            other => panic!("{other:?}"),
        }
        let kt = min_rotational_stiffness_n_m_per_rad(0.01, 1e-5, 5e-4, 0.045, 0.002, 1e-4);
        assert!((kt.unwrap() - 0.01 * 0.045 / margin).abs() < 1e-9);
        assert!(matches!(
            min_lateral_stiffness_n_per_m(f64::NAN, 1e-5, 5e-4, 0.045, 0.0, 0.0),
            Err(InsertionFailure::BadInput(_))
        ));
    }

    #[test]
    fn bad_parameters_are_refused() {
        let p = TwoPointInsertion::fig_5_15(400.0, 0.045);
        let tight = TwoPointInsertion {
            hole_radius_m: p.peg_radius_m,
            ..p
        };
        assert!(max_insertion_force(&tight, 0.05).is_err());
        let nan = TwoPointInsertion {
            lateral_stiffness_n_per_m: f64::NAN,
            ..p
        };
        assert!(max_insertion_force(&nan, 0.05).is_err());
        assert!(max_insertion_force(&p, -1.0).is_err());
    }
}
