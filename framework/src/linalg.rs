//! Small dense linear algebra for task Jacobians: a singular value decomposition of up to
//! [`MAX_TASK_ROWS`] rows over the 7-axis command space, computed on the stack by
//! one-sided (Hestenes) Jacobi rotations of the rows, and the damped pseudo-inverse built
//! on it.
//!
//! Why not nalgebra's SVD: task Jacobians are short and wide (1–4 rows typically) and
//! must be decomposed every tick without allocating; rotating the rows of a k×7 matrix
//! costs O(k²) dot products per sweep, far less than a full 7×7 bidiagonalisation.

use crate::command::AxisVector;
use crate::effort::MAX_TASK_ROWS;

/// Below this fraction of the largest singular value a direction is damped (§ damped
/// least squares: the inverse gain ramps linearly to zero instead of growing as 1/σ).
pub const DAMPING_THRESHOLD: f64 = 1e-3;

/// Absolute floor of the damping threshold, so an all-tiny Jacobian is still damped.
pub const DAMPING_FLOOR: f64 = 1e-9;

/// Below this fraction of the largest singular value a direction counts as outside the
/// row space: it is neither commanded nor removed from lower priorities' null space.
pub const RANK_TOLERANCE: f64 = 1e-12;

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

    fn largest(&self) -> f64 {
        self.singular_values().iter().copied().fold(0.0, f64::max)
    }

    /// The right singular vectors spanning the row space (σ above the rank tolerance).
    pub fn row_space(&self) -> impl Iterator<Item = &AxisVector> {
        let tol = (RANK_TOLERANCE * self.largest()).max(f64::MIN_POSITIVE);
        (0..self.k)
            .filter(move |&i| self.sigma[i] > tol)
            .map(move |i| &self.v[i])
    }

    /// `A⁺ x` with singular-value damping: each direction's gain is `1/σ` above the
    /// threshold `ε = max(DAMPING_THRESHOLD·σ_max, DAMPING_FLOOR)` and `σ/ε²` below it,
    /// which is continuous, bounded by `1/ε`, and zero at an exactly singular direction.
    /// Away from singularities this is the exact pseudo-inverse, so a task that is well
    /// conditioned is met exactly.
    pub fn damped_solve(&self, x: &[f64]) -> AxisVector {
        let eps = (DAMPING_THRESHOLD * self.largest()).max(DAMPING_FLOOR);
        let mut s = AxisVector::zeros();
        for i in 0..self.k {
            let sigma = self.sigma[i];
            if sigma == 0.0 {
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

/// An orthonormal basis, grown one direction at a time, of the row space that higher
/// priorities constrain; `I − QQᵀ` is the projector onto their common null space
/// (the augmented null-space projector of the recursive prioritised form).
#[derive(Clone, Copy, Debug)]
pub struct NullSpace {
    basis: [AxisVector; crate::axes::N_AXES],
    n: usize,
}

impl Default for NullSpace {
    fn default() -> Self {
        NullSpace {
            basis: [AxisVector::zeros(); crate::axes::N_AXES],
            n: 0,
        }
    }
}

impl NullSpace {
    /// The whole command space (nothing constrained yet).
    pub fn full() -> Self {
        Self::default()
    }

    /// Dimension of the constrained row space.
    pub fn constrained_dim(&self) -> usize {
        self.n
    }

    /// The orthonormal basis of the constrained row space.
    pub fn basis(&self) -> &[AxisVector] {
        &self.basis[..self.n]
    }

    /// Removes from `x` its components along the constrained directions.
    pub fn project(&self, x: &mut AxisVector) {
        // Twice, for orthogonality to working precision (Gram–Schmidt "twice is enough").
        for _ in 0..2 {
            for q in &self.basis[..self.n] {
                *x -= q * q.dot(x);
            }
        }
    }

    /// Adds the direction `v` (unit length) to the constrained row space, unless it
    /// already lies in it.
    pub fn constrain(&mut self, v: &AxisVector) {
        if self.n == self.basis.len() {
            return;
        }
        let mut w = *v;
        self.project(&mut w);
        let norm = w.norm();
        if norm > 1e-9 {
            self.basis[self.n] = w / norm;
            self.n += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// A generic (full-rank) matrix from a fixed pseudo-random sequence.
    fn generic(seed: u64) -> SMatrix<f64, 3, 7> {
        let mut x = seed;
        SMatrix::from_fn(|_, _| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
    }

    fn rows_of(m: &SMatrix<f64, 3, 7>) -> Vec<AxisVector> {
        (0..3).map(|r| m.row(r).transpose()).collect()
    }

    #[test]
    fn singular_values_match_nalgebra() {
        let m = generic(1);
        let ours = RowSvd::of(&rows_of(&m));
        let mut a: Vec<f64> = ours.singular_values().to_vec();
        a.sort_by(f64::total_cmp);
        let mut b: Vec<f64> = m
            .svd(false, false)
            .singular_values
            .iter()
            .copied()
            .collect();
        b.sort_by(f64::total_cmp);
        for (x, y) in a.iter().zip(&b) {
            approx::assert_relative_eq!(x, y, epsilon = 1e-12);
        }
    }

    #[test]
    fn well_conditioned_solve_is_the_pseudo_inverse() {
        let m = generic(2);
        let x = [0.3, -0.2, 0.1];
        let ours = RowSvd::of(&rows_of(&m)).damped_solve(&x);
        let pinv = m.pseudo_inverse(1e-12).unwrap();
        let theirs = pinv * nalgebra::Vector3::from_column_slice(&x);
        approx::assert_relative_eq!(ours, theirs, epsilon = 1e-10);
        approx::assert_relative_eq!(
            m * ours,
            nalgebra::Vector3::from_column_slice(&x),
            epsilon = 1e-10
        );
    }

    #[test]
    fn damped_solve_is_finite_at_singular_jacobians() {
        let mut r = AxisVector::zeros();
        r[0] = 1.0;
        r[1] = 1.0;
        // Two identical rows asking for contradictory velocities; and a near-duplicate.
        let mut near = r;
        near[2] = 1e-11;
        for rows in [vec![r, r], vec![r, near], vec![AxisVector::zeros()]] {
            let s = RowSvd::of(&rows).damped_solve(&[1.0, -1.0]);
            assert!(s.iter().all(|x| x.is_finite()));
            assert!(s.norm() < 1e3, "damped solution bounded, got {}", s.norm());
        }
    }

    #[test]
    fn null_space_projection_annihilates_constrained_directions() {
        let m = generic(3);
        let svd = RowSvd::of(&rows_of(&m));
        let mut ns = NullSpace::full();
        for v in svd.row_space() {
            ns.constrain(v);
        }
        assert_eq!(ns.constrained_dim(), 3);
        let mut x = AxisVector::from_fn(|i, _| i as f64 - 2.5);
        ns.project(&mut x);
        assert!((m * x).norm() < 1e-12);
    }
}
