//! [`RowSvd`]: the singular value decomposition of a short, wide matrix by one-sided
//! (Hestenes) Jacobi rotations of its rows, on the stack.

use super::{DAMPING_FLOOR, DAMPING_THRESHOLD, MAX_TASK_ROWS, RANK_TOLERANCE};
use crate::command::AxisVector;

/// Jacobi sweeps before giving up (the rotations converge quadratically; 7 columns need
/// about five).
const MAX_SWEEPS: usize = 30;

/// `A = Σ uᵢ σᵢ vᵢᵀ` for a matrix `A` given by its rows.
#[derive(Clone, Copy, Debug)]
pub struct RowSvd {
    k: usize,
    /// Right singular vectors (unit length; undefined where σ = 0).
    v: [AxisVector; MAX_TASK_ROWS],
    /// Left singular vectors: `u[i][r]` is row `r` of the i-th column of U.
    u: [[f64; MAX_TASK_ROWS]; MAX_TASK_ROWS],
    sigma: [f64; MAX_TASK_ROWS],
}

impl RowSvd {
    /// Decomposes the matrix whose rows are `rows` (at most [`MAX_TASK_ROWS`]).
    pub fn of(rows: &[AxisVector]) -> RowSvd {
        let k = rows.len().min(MAX_TASK_ROWS);
        let mut b = [AxisVector::zeros(); MAX_TASK_ROWS];
        b[..k].copy_from_slice(&rows[..k]);
        let mut u = [[0.0; MAX_TASK_ROWS]; MAX_TASK_ROWS];
        for (i, col) in u.iter_mut().enumerate().take(k) {
            col[i] = 1.0;
        }
        for _ in 0..MAX_SWEEPS {
            let mut rotated = false;
            for i in 0..k {
                for j in i + 1..k {
                    let alpha = b[i].norm_squared();
                    let beta = b[j].norm_squared();
                    let gamma = b[i].dot(&b[j]);
                    if gamma == 0.0 || gamma.abs() <= 1e-15 * (alpha * beta).sqrt() {
                        continue;
                    }
                    rotated = true;
                    let zeta = (beta - alpha) / (2.0 * gamma);
                    let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                    let c = 1.0 / (1.0 + t * t).sqrt();
                    let s = c * t;
                    let (bi, bj) = (b[i], b[j]);
                    b[i] = bi * c - bj * s;
                    b[j] = bi * s + bj * c;
                    let (head, tail) = u.split_at_mut(j);
                    for (ui, uj) in head[i][..k].iter_mut().zip(&mut tail[0][..k]) {
                        (*ui, *uj) = (c * *ui - s * *uj, s * *ui + c * *uj);
                    }
                }
            }
            if !rotated {
                break;
            }
        }
        let mut sigma = [0.0; MAX_TASK_ROWS];
        let mut v = [AxisVector::zeros(); MAX_TASK_ROWS];
        for i in 0..k {
            sigma[i] = b[i].norm();
            if sigma[i] > 0.0 {
                v[i] = b[i] / sigma[i];
            }
        }
        RowSvd { k, v, u, sigma }
    }

    /// The singular values, one per input row (unsorted; zeros where rows were dependent).
    pub fn singular_values(&self) -> &[f64] {
        &self.sigma[..self.k]
    }

    /// The largest singular value, `σ_max` (0 for an empty or all-zero matrix).
    pub fn largest(&self) -> f64 {
        self.singular_values().iter().copied().fold(0.0, f64::max)
    }

    /// The right singular vectors spanning the row space (σ above the rank tolerance
    /// relative to `σ_max`).
    pub fn row_space(&self) -> impl Iterator<Item = &AxisVector> {
        self.row_space_at(self.largest())
    }

    /// The right singular vectors whose σ exceeds `RANK_TOLERANCE · scale`: the row space
    /// as a matrix of magnitude `scale` sees it. A task solved in a higher level's null
    /// space passes its own rows' scale, so that a direction the projection made short,
    /// but that the task's rows still move along, stays in the row space.
    pub fn row_space_at(&self, scale: f64) -> impl Iterator<Item = &AxisVector> {
        let tol = (RANK_TOLERANCE * scale).max(f64::MIN_POSITIVE);
        (0..self.k)
            .filter(move |&i| self.sigma[i] > tol)
            .map(move |i| &self.v[i])
    }

    /// `A⁺ x` with singular-value damping: each direction's gain is `1/σ` above the
    /// threshold `ε = max(DAMPING_THRESHOLD·σ_max, DAMPING_FLOOR)` and `σ/ε²` below it,
    /// which is continuous, bounded by `1/ε`, and zero at an exactly singular direction.
    /// Away from singularities this is the exact pseudo-inverse, so a task that is well
    /// conditioned is met exactly. Directions outside [`RowSvd::row_space`] get no
    /// command, so the solution lies in the row space the null space is built from.
    pub fn damped_solve(&self, x: &[f64]) -> AxisVector {
        self.damped_solve_at(x, self.largest())
    }

    /// [`RowSvd::damped_solve`] with both thresholds relative to `scale` instead of
    /// `σ_max` (`ε = max(DAMPING_THRESHOLD·scale, DAMPING_FLOOR)`, and no command
    /// outside [`RowSvd::row_space_at`]`(scale)`).
    pub fn damped_solve_at(&self, x: &[f64], scale: f64) -> AxisVector {
        let eps = (DAMPING_THRESHOLD * scale).max(DAMPING_FLOOR);
        let tol = (RANK_TOLERANCE * scale).max(f64::MIN_POSITIVE);
        let mut s = AxisVector::zeros();
        for i in 0..self.k {
            let sigma = self.sigma[i];
            if sigma <= tol {
                continue;
            }
            let gain = if sigma >= eps {
                1.0 / sigma
            } else {
                sigma / (eps * eps)
            };
            let ux: f64 = (0..self.k).map(|r| self.u[i][r] * x[r]).sum();
            s += self.v[i] * (gain * ux);
        }
        s
    }
}
