//! [`TaskSolve`]: one task's damped least-squares solution, by QR when the task is well
//! conditioned and by [`RowSvd`] otherwise.

use super::{DAMPING_FLOOR, DAMPING_THRESHOLD, RowSvd};
use crate::axes::N_AXES;
use crate::command::AxisVector;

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
        Self::solve(rows, x, None)
    }

    /// [`TaskSolve::of`] with the damping threshold and the rank tolerance relative to
    /// `scale` (a magnitude of the task's rows, at least their largest singular value)
    /// instead of the rows' own `σ_max`. For rows that are a task's rows projected into a
    /// higher level's null space, with `scale` the unprojected rows' norm: a direction the
    /// projection shortened is damped as the near-singularity it is, and still counts as
    /// constrained while the task's rows move along it.
    pub fn of_at_scale(rows: &[AxisVector], x: &[f64], scale: f64) -> TaskSolve {
        Self::solve(rows, x, Some(scale))
    }

    fn solve(rows: &[AxisVector], x: &[f64], scale: Option<f64>) -> TaskSolve {
        Self::well_conditioned(rows, x, scale).unwrap_or_else(|| {
            let svd = RowSvd::of(rows);
            let scale = scale.unwrap_or_else(|| svd.largest());
            let mut basis = [AxisVector::zeros(); N_AXES];
            let mut rank = 0;
            for v in svd.row_space_at(scale).take(N_AXES) {
                basis[rank] = *v;
                rank += 1;
            }
            TaskSolve {
                solution: svd.damped_solve_at(x, scale),
                basis,
                rank,
            }
        })
    }

    /// A solution and the orthonormal basis of the directions it constrains, as built
    /// by a solver other than [`TaskSolve::of`] (`basis[..rank]` orthonormal).
    pub(super) fn from_parts(
        solution: AxisVector,
        basis: [AxisVector; N_AXES],
        rank: usize,
    ) -> Self {
        TaskSolve {
            solution,
            basis,
            rank,
        }
    }

    /// An orthonormal basis of the directions the task constrains.
    pub fn row_space(&self) -> &[AxisVector] {
        &self.basis[..self.rank]
    }

    pub(super) fn well_conditioned(
        rows: &[AxisVector],
        x: &[f64],
        scale: Option<f64>,
    ) -> Option<TaskSolve> {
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
        let eps = (DAMPING_THRESHOLD * scale.unwrap_or(frobenius2.sqrt())).max(DAMPING_FLOOR);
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
