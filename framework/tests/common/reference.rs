//! Reference linear algebra for the prioritised combinator's tests, independent of the
//! framework's solver and checking itself: nalgebra's SVD is accepted only if it
//! reconstructs the matrix and its factors are orthonormal (in ~1 % of rank-deficient
//! cases nalgebra 0.35's is not: rows differing by 1e-6 reconstruct to only 3e-11);
//! otherwise a QR route (the SVD of the small triangular factor) and then the SVD of the
//! transpose are tried, and if all fail the reference declines (`None`) and the caller
//! skips the case, counting how often.

use deft_framework::AxisVector;
use nalgebra::{DMatrix, DVector};

/// Relative accuracy a decomposition must reach to be trusted.
const CHECK: f64 = 1e-11;

/// `J = U Σ Vᵀ`, verified.
pub struct CheckedSvd {
    pub u: DMatrix<f64>,
    pub sigma: DVector<f64>,
    pub v_t: DMatrix<f64>,
}

/// Whether the columns of `m` kept by `keep` are orthonormal.
fn orthonormal_columns(m: &DMatrix<f64>, keep: &[usize]) -> bool {
    let m = m.select_columns(keep);
    let gram = m.transpose() * &m;
    (gram - DMatrix::identity(m.ncols(), m.ncols())).amax() <= CHECK
}

fn verified(
    j: &DMatrix<f64>,
    u: DMatrix<f64>,
    sigma: DVector<f64>,
    v_t: DMatrix<f64>,
) -> Option<CheckedSvd> {
    let scale = j.norm().max(f64::MIN_POSITIVE);
    let rebuilt = &u * DMatrix::from_diagonal(&sigma) * &v_t;
    // Singular vectors of (numerically) zero singular values are arbitrary and unused:
    // only the others must be orthonormal.
    let max = sigma.iter().copied().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..sigma.len())
        .filter(|&i| sigma[i] > 1e-14 * max)
        .collect();
    let ok = (rebuilt - j).amax() <= CHECK * scale
        && sigma.iter().all(|s| s.is_finite() && *s >= 0.0)
        && orthonormal_columns(&u, &keep)
        && orthonormal_columns(&v_t.transpose(), &keep);
    ok.then_some(CheckedSvd { u, sigma, v_t })
}

impl CheckedSvd {
    /// The thin SVD of `j`, or `None` if neither `j`'s nor `jᵀ`'s passes the check.
    pub fn of(j: &DMatrix<f64>) -> Option<CheckedSvd> {
        let svd = j.clone().svd(true, true);
        if let (Some(u), Some(v_t)) = (svd.u, svd.v_t)
            && let Some(ok) = verified(j, u, svd.singular_values, v_t)
        {
            return Some(ok);
        }
        // QR first: jᵀ = Q R, so j = Rᵀ Qᵀ, and with Rᵀ = U Σ Wᵀ (a small square
        // matrix, on which nalgebra's SVD converges where it did not on j),
        // j = U Σ (Q W)ᵀ.
        if j.nrows() <= j.ncols() {
            let qr = j.transpose().qr();
            let (q, r) = (qr.q(), qr.r());
            let svd = r.transpose().svd(true, true);
            if let (Some(u), Some(w_t)) = (svd.u, svd.v_t)
                && let Some(ok) = verified(j, u, svd.singular_values, w_t * q.transpose())
            {
                return Some(ok);
            }
        }
        let svd = j.transpose().svd(true, true);
        let (u, v_t) = (svd.u?, svd.v_t?);
        // jᵀ = U Σ Vᵀ, so j = V Σ Uᵀ.
        verified(j, v_t.transpose(), svd.singular_values, u.transpose())
    }

    /// The largest singular value.
    pub fn largest(&self) -> f64 {
        self.sigma.iter().copied().fold(0.0, f64::max)
    }

    /// The pseudo-inverse, with singular values at most `tol` treated as zero.
    pub fn pinv(&self, tol: f64) -> DMatrix<f64> {
        let inv = self.sigma.map(|s| if s > tol { 1.0 / s } else { 0.0 });
        self.v_t.transpose() * DMatrix::from_diagonal(&inv) * self.u.transpose()
    }
}

/// The rows as a `k × 7` matrix.
pub fn matrix(j: &[AxisVector]) -> DMatrix<f64> {
    DMatrix::from_fn(j.len(), 7, |r, c| j[r][c])
}

/// The pseudo-inverse of `j` (singular values below `1e-10 σ_max` dropped), checked.
pub fn pinv(j: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let svd = CheckedSvd::of(j)?;
    Some(svd.pinv(1e-10 * svd.largest()))
}

/// σ_min / σ_max of `j` (0 if rank-deficient), checked.
pub fn inverse_condition(j: &DMatrix<f64>) -> Option<f64> {
    let svd = CheckedSvd::of(j)?;
    let max = svd.largest();
    let min = svd.sigma.iter().copied().fold(f64::INFINITY, f64::min);
    Some(if max > 0.0 { min / max } else { 0.0 })
}

/// One level of a stack: rows and desired velocities.
pub type Level = (Vec<AxisVector>, Vec<f64>);

/// The undamped task-priority solution `sₖ = sₖ₋₁ + (Jₖ Pₖ₋₁)⁺ (xₖ − Jₖ sₖ₋₁)`,
/// `Pₖ = Pₖ₋₁ − (JₖPₖ₋₁)⁺ JₖPₖ₋₁`, directions below `1e-10 ‖Jₖ‖_F` dropped.
pub fn task_priority(levels: &[Level]) -> Option<AxisVector> {
    let mut s = DVector::zeros(7);
    let mut p = DMatrix::identity(7, 7);
    for (j, x) in levels {
        let j = matrix(j);
        let jp = &j * &p;
        let svd = CheckedSvd::of(&jp)?;
        let pinv = svd.pinv(1e-10 * j.norm());
        let r = DVector::from_column_slice(x) - &j * &s;
        s += &pinv * r;
        p -= &pinv * &jp;
    }
    Some(AxisVector::from_column_slice(s.as_slice()))
}

/// Eq 4.7 and its recursive form, `s = Σₖ N_{k−1} Jₖ⁺ xₖ` with `N_{k−1}` the projector
/// onto the null space of the stacked rows above.
pub fn eq_4_7(levels: &[Level]) -> Option<AxisVector> {
    let mut s = DVector::zeros(7);
    let mut above: Vec<AxisVector> = Vec::new();
    for (j, x) in levels {
        let n = if above.is_empty() {
            DMatrix::identity(7, 7)
        } else {
            let a = matrix(&above);
            DMatrix::identity(7, 7) - pinv(&a)? * a
        };
        s += n * (pinv(&matrix(j))? * DVector::from_column_slice(x));
        above.extend_from_slice(j);
    }
    Some(AxisVector::from_column_slice(s.as_slice()))
}
