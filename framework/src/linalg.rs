//! Small dense linear algebra for task Jacobians over the 7-axis command space, on the
//! stack: [`TaskSolve`] gives a task's damped least-squares solution and an orthonormal
//! basis of its row space. A Gram–Schmidt (QR) fast path serves the common case, a
//! well-conditioned task, exactly; anything rank-deficient or ill-conditioned falls back
//! to a singular value decomposition by one-sided (Hestenes) Jacobi rotations of the
//! rows ([`RowSvd`]) with singular-value damping.
//!
//! Why not nalgebra's SVD: task Jacobians are short and wide (1–4 rows typically) and
//! must be decomposed every tick without allocating; rotating the rows of a k×7 matrix
//! costs O(k²) dot products per sweep, far less than a full 7×7 bidiagonalisation, and
//! the QR path is cheaper still (a 7-row task: ~0.8 µs instead of ~5 µs).

use crate::axes::N_AXES;
use crate::command::AxisVector;

/// Most task rows one effort can hold (and so the solver decomposes). Twelve covers a
/// stereo point-to-point task (4 image coordinates) stacked with axis tasks on every
/// axis, with room to spare.
pub const MAX_TASK_ROWS: usize = 12;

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

/// One task's damped least-squares solution `s = J⁺ ẋ` and an orthonormal basis of the
/// row space of `J`.
#[derive(Clone, Copy, Debug)]
pub struct TaskSolve {
    /// The command velocity that best realises the task on its own.
    pub solution: AxisVector,
    basis: [AxisVector; N_AXES],
    rank: usize,
}

impl TaskSolve {
    /// Solves the task with Jacobian rows `rows` and desired velocities `x`.
    ///
    /// Fast path: Gram–Schmidt twice (CGS2) gives `J = L Qᵀ`; if `1/‖L⁻¹‖_F`, a lower
    /// bound of the smallest singular value, is at least the damping threshold
    /// `ε = max(DAMPING_THRESHOLD·‖J‖_F, DAMPING_FLOOR)`, no direction would be damped
    /// (`‖J‖_F ≥ σ_max`, so this ε is at least [`RowSvd::damped_solve`]'s), and the
    /// damped solution is exactly `Q L⁻¹ ẋ`. Otherwise the task is rank-deficient or
    /// near-singular, and [`RowSvd`] decides with damping.
    pub fn of(rows: &[AxisVector], x: &[f64]) -> TaskSolve {
        Self::well_conditioned(rows, x).unwrap_or_else(|| {
            let svd = RowSvd::of(rows);
            let mut basis = [AxisVector::zeros(); N_AXES];
            let mut rank = 0;
            for v in svd.row_space().take(N_AXES) {
                basis[rank] = *v;
                rank += 1;
            }
            TaskSolve {
                solution: svd.damped_solve(x),
                basis,
                rank,
            }
        })
    }

    /// An orthonormal basis of the directions the task constrains.
    pub fn row_space(&self) -> &[AxisVector] {
        &self.basis[..self.rank]
    }

    fn well_conditioned(rows: &[AxisVector], x: &[f64]) -> Option<TaskSolve> {
        let k = rows.len();
        if k > N_AXES {
            return None;
        }
        let mut q = [AxisVector::zeros(); N_AXES];
        let mut l = [[0.0; N_AXES]; N_AXES];
        let mut frobenius2 = 0.0;
        for i in 0..k {
            let mut w = rows[i];
            frobenius2 += w.norm_squared();
            for _ in 0..2 {
                let mut c = [0.0; N_AXES];
                for (cp, qp) in c.iter_mut().zip(&q[..i]) {
                    *cp = qp.dot(&w);
                }
                for ((cp, qp), lp) in c.iter().zip(&q[..i]).zip(&mut l[i][..i]) {
                    w -= qp * *cp;
                    *lp += cp;
                }
            }
            let norm = w.norm();
            // Also rejects NaN: the SVD path lets it through to the runner's check.
            if norm.is_nan() || norm <= 0.0 {
                return None;
            }
            l[i][i] = norm;
            q[i] = w / norm;
        }
        // ‖L⁻¹‖_F² column by column (L Z = I by forward substitution).
        let mut inverse2 = 0.0;
        for col in 0..k {
            let mut z = [0.0; N_AXES];
            for i in col..k {
                let mut acc = if i == col { 1.0 } else { 0.0 };
                for p in col..i {
                    acc -= l[i][p] * z[p];
                }
                z[i] = acc / l[i][i];
                inverse2 += z[i] * z[i];
            }
        }
        let eps = (DAMPING_THRESHOLD * frobenius2.sqrt()).max(DAMPING_FLOOR);
        if inverse2 * eps * eps > 1.0 {
            return None;
        }
        // s = Q L⁻¹ ẋ, with L y = ẋ by forward substitution.
        let mut y = [0.0; N_AXES];
        let mut solution = AxisVector::zeros();
        for i in 0..k {
            let mut acc = x[i];
            for p in 0..i {
                acc -= l[i][p] * y[p];
            }
            y[i] = acc / l[i][i];
            solution += q[i] * y[i];
        }
        Some(TaskSolve {
            solution,
            basis: q,
            rank: k,
        })
    }
}

/// An orthonormal basis, grown one direction at a time, of the row space that higher
/// priorities constrain; `I − QQᵀ` is the projector onto their common null space
/// (the augmented null-space projector of the recursive prioritised form).
#[derive(Clone, Copy, Debug)]
pub struct NullSpace {
    basis: [AxisVector; N_AXES],
    n: usize,
}

impl Default for NullSpace {
    fn default() -> Self {
        NullSpace {
            basis: [AxisVector::zeros(); N_AXES],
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
        // Classical Gram–Schmidt twice ("twice is enough" for working-precision
        // orthogonality): the coefficients of a pass are independent, so they pipeline.
        let basis = &self.basis[..self.n];
        for _ in 0..2 {
            let mut c = [0.0; N_AXES];
            for (ci, q) in c.iter_mut().zip(basis) {
                *ci = q.dot(x);
            }
            for (ci, q) in c.iter().zip(basis) {
                *x -= q * *ci;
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
    fn fast_path_and_svd_agree_and_singular_tasks_fall_back() {
        for seed in 1..50 {
            let m = generic(seed);
            let rows = rows_of(&m);
            let x = [0.3, -0.2, 0.1];
            let fast =
                TaskSolve::well_conditioned(&rows, &x).expect("a generic 3×7 is well conditioned");
            let svd = RowSvd::of(&rows).damped_solve(&x);
            approx::assert_relative_eq!(fast.solution, svd, epsilon = 1e-12);
            assert_eq!(fast.row_space().len(), 3);
        }
        let mut r = AxisVector::zeros();
        r[0] = 1.0;
        let mut near = r;
        near[1] = 1e-7;
        for rows in [vec![r, r], vec![r, near], vec![AxisVector::zeros()]] {
            assert!(TaskSolve::well_conditioned(&rows, &[1.0, -1.0]).is_none());
            let s = TaskSolve::of(&rows, &[1.0, -1.0]);
            assert!(s.solution.iter().all(|v| v.is_finite()));
            assert!(s.row_space().len() <= 2);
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
