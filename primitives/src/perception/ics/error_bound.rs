//! First-order error propagation through the ICS formula (eq 3.8, Fig 3.6).
//!
//! # Where this differs from eq 3.8 as printed
//!
//! With s = m/(f·r) and q = √(1 − s²), the partial derivatives of the contact angle
//! θ = atan2(−f_y, −f_x) + asin(s) are
//!
//! - ∂θ/∂f_x = −f_y/f² − m·f_x/(r·f³·q)
//! - ∂θ/∂f_y = f_x/f² − m·f_y/(r·f³·q)
//! - ∂θ/∂m = 1/(f·r·q)
//! - ∂θ/∂r = −m/(f·r²·q)
//!
//! (in the thesis's convention, the wrench on the object, every partial has the
//! opposite sign; the squares below are the same). Eq 3.8 as printed differs in three
//! places:
//!
//! 1. In its first term the atan part is multiplied by Δf_y; it must be Δf_x — the whole
//!    of ∂θ/∂f_x multiplies Δf_x: (−f_y/f² − m·f_x/(r·f³·q))·Δf_x.
//! 2. Its moment term is Δm²/(f·r·(f·r − m)) = Δm²/((f·r)²·(1 − s)); the square of
//!    ∂θ/∂m·Δm is Δm²/((f·r)²·(1 − s²)) = Δm²/((f·r − m)(f·r + m)).
//! 3. Its radius term has (1 − m/(f·r)) where (1 − s²) belongs:
//!    m²·Δr²/(f²·r⁴·(1 − s²)).
//!
//! Points 2 and 3 look like a lost square, point 1 like a copied subscript. The printed
//! moment and radius terms (already squares) are (1 + s') times the right ones, with
//! s' = m'/(f·r) in the thesis's sign, so too large for shear one way and too small for
//! the other. At Fig 3.6's operating point (θ = 0, ψ = 30°, ±20 % on every parameter)
//! this first-order propagation gives 0.200 rad, 3.14 mm on the 15.7 mm fingertip, and
//! the printed form 0.234 rad, 3.67 mm: both "a few millimetres".

/// The partial derivatives (∂θ/∂f_x, ∂θ/∂f_y, ∂θ/∂m, ∂θ/∂r) of the ICS contact angle
/// (rad per N, per N, per N·m and per m) at the wrench (`fx`, `fy`, `m`) on a fingertip
/// of radius `r`, in [`super::ics_contact`]'s conventions; `None` where the formula is
/// not defined (zero force, r ≤ 0, |m/(f·r)| ≥ 1).
pub fn ics_partials(fx: f64, fy: f64, m: f64, r: f64) -> Option<[f64; 4]> {
    let f2 = fx * fx + fy * fy;
    let f = f2.sqrt();
    let s = m / (f * r);
    if !(f > 0.0 && r > 0.0 && s.abs() < 1.0) {
        return None;
    }
    let q = (1.0 - s * s).sqrt();
    let asin_term = m / (r * f2 * f * q);
    Some([
        -fy / f2 - fx * asin_term,
        fx / f2 - fy * asin_term,
        1.0 / (f * r * q),
        -m / (f * r * r * q),
    ])
}

/// The first-order error of the ICS contact angle, rad: the root sum of squares of each
/// parameter's error times its partial derivative (eq 3.8, corrected as the module docs
/// say), for errors `dfx`, `dfy` (N), `dm` (N·m) and `dr` (m) on the wrench (`fx`, `fy`,
/// `m`) and the radius `r`. Multiply by `r` for the error along the surface.
///
/// The thesis calls this the maximum error; it is the expected size for independent
/// errors. Errors that conspire add up to the sum of the terms' magnitudes instead
/// (build it from [`ics_partials`]). Infinite where ICS is not defined (zero force,
/// r ≤ 0, |m/(f·r)| ≥ 1): the sensitivity grows without bound as the line of action
/// becomes tangent to the fingertip.
#[allow(clippy::too_many_arguments)] // eq 3.8's own parameter list, in its order
pub fn ics_error_bound(
    fx: f64,
    fy: f64,
    m: f64,
    r: f64,
    dfx: f64,
    dfy: f64,
    dm: f64,
    dr: f64,
) -> f64 {
    match ics_partials(fx, fy, m, r) {
        Some([a, b, c, d]) => {
            let terms = [a * dfx, b * dfy, c * dm, d * dr];
            terms.iter().map(|t| t * t).sum::<f64>().sqrt()
        }
        None => f64::INFINITY,
    }
}
