//! A task solved inside the null space of the tasks above it: the step of the
//! task-priority recursion, `Δs = (J P)⁺ (ẋ − J s)`, damped near singularities.

use super::{DAMPING_FLOOR, DAMPING_THRESHOLD, MAX_TASK_ROWS, NullSpace, TaskSolve};
use crate::axes::N_AXES;
use crate::command::AxisVector;

impl TaskSolve {
    /// The damped least-squares solution `y = (J P)⁺ x` of a task restricted to the null
    /// space `P = I − QQᵀ` of `null_space`, and an orthonormal basis of the row space of
    /// `J P` (the directions this task adds to what is constrained). `y` lies in the
    /// null space, so it never moves anything `null_space` constrains.
    ///
    /// The damping threshold and rank tolerance are relative to `‖J‖_F`, the task's own
    /// scale *before* projection (at least its largest singular value): a direction the
    /// projection shortened to a small fraction of the rows is a near-singularity of
    /// the hierarchy (the task's rows lean on a higher task's), and is damped as one
    /// instead of being inverted at `1/σ`; and it is still constrained while the rows
    /// move along it by more than rounding, so lower levels cannot disturb it.
    ///
    /// Fast path when the task has more rows than the null space has directions (a
    /// posture task under others): `J P = (J Z) Zᵀ` with `Z` an orthonormal basis of the
    /// null space, and `J Z` is tall, `k × (7 − n)`; its column QR gives the exact
    /// least-squares solution when no direction would be damped (the same test as
    /// [`TaskSolve::of`]'s, on `R`). Otherwise, and when the task has few rows, the
    /// projected rows go to [`TaskSolve::of_at_scale`], which falls back to the SVD.
    pub fn in_null_space(rows: &[AxisVector], x: &[f64], null_space: &NullSpace) -> TaskSolve {
        let k = rows.len().min(x.len()).min(MAX_TASK_ROWS);
        let (rows, x) = (&rows[..k], &x[..k]);
        let scale = rows.iter().map(|r| r.norm_squared()).sum::<f64>().sqrt();
        let free = N_AXES - null_space.constrained_dim();
        // An all-zero task or a full null space: nothing to solve, nothing constrained.
        // (A NaN scale goes on, so that the NaN reaches the runner's check.)
        if k == 0 || free == 0 || scale == 0.0 {
            return TaskSolve::from_parts(AxisVector::zeros(), [AxisVector::zeros(); N_AXES], 0);
        }
        if k > free
            && let Some(solved) = Self::tall_well_conditioned(rows, x, null_space, scale)
        {
            return solved;
        }
        let mut projected = [AxisVector::zeros(); MAX_TASK_ROWS];
        for (p, r) in projected.iter_mut().zip(rows) {
            *p = *r;
            null_space.project(p);
        }
        let mut solved = TaskSolve::of_at_scale(&projected[..k], x, scale);
        // The solution is a combination of projected rows; projecting once more keeps it
        // out of the constrained space to working precision, which is what strictness is.
        null_space.project(&mut solved.solution);
        solved
    }

    /// `y = Z R⁻¹ Q_Aᵀ x` for `J Z = Q_A R` (CGS2 on the columns of `J Z`), or `None` if
    /// `1/‖R⁻¹‖_F`, a lower bound of the smallest singular value, is below the damping
    /// threshold (then some direction would be damped, and the SVD decides).
    fn tall_well_conditioned(
        rows: &[AxisVector],
        x: &[f64],
        null_space: &NullSpace,
        scale: f64,
    ) -> Option<TaskSolve> {
        let (z, m) = null_space.complement();
        let k = rows.len();
        // Columns of A = J Z, orthonormalised into q; l = Rᵀ (lower triangular).
        let mut q = [[0.0; MAX_TASK_ROWS]; N_AXES];
        let mut l = [[0.0; N_AXES]; N_AXES];
        for j in 0..m {
            let mut w = [0.0; MAX_TASK_ROWS];
            for (wi, r) in w.iter_mut().zip(rows) {
                *wi = r.dot(&z[j]);
            }
            for _ in 0..2 {
                let mut c = [0.0; N_AXES];
                for (cp, qp) in c.iter_mut().zip(&q[..j]) {
                    *cp = dot(&qp[..k], &w[..k]);
                }
                for ((cp, qp), lp) in c.iter().zip(&q[..j]).zip(&mut l[j][..j]) {
                    for (wi, qi) in w[..k].iter_mut().zip(&qp[..k]) {
                        *wi -= cp * qi;
                    }
                    *lp += cp;
                }
            }
            let norm = dot(&w[..k], &w[..k]).sqrt();
            if norm.is_nan() || norm <= 0.0 {
                return None;
            }
            l[j][j] = norm;
            for (qi, wi) in q[j][..k].iter_mut().zip(&w[..k]) {
                *qi = wi / norm;
            }
        }
        // ‖R⁻¹‖_F = ‖L⁻¹‖_F, column by column (L Y = I by forward substitution).
        let mut inverse2 = 0.0;
        for col in 0..m {
            let mut y = [0.0; N_AXES];
            for i in col..m {
                let mut acc = if i == col { 1.0 } else { 0.0 };
                for p in col..i {
                    acc -= l[i][p] * y[p];
                }
                y[i] = acc / l[i][i];
                inverse2 += y[i] * y[i];
            }
        }
        let eps = (DAMPING_THRESHOLD * scale).max(DAMPING_FLOOR);
        if inverse2 * eps * eps > 1.0 {
            return None;
        }
        // R y = Q_Aᵀ x by back substitution (R = Lᵀ), then s = Z y.
        let mut b = [0.0; N_AXES];
        for (bj, qj) in b.iter_mut().zip(&q[..m]) {
            *bj = dot(&qj[..k], x);
        }
        let mut y = [0.0; N_AXES];
        for j in (0..m).rev() {
            let mut acc = b[j];
            for p in j + 1..m {
                acc -= l[p][j] * y[p];
            }
            y[j] = acc / l[j][j];
        }
        let mut solution = AxisVector::zeros();
        for (zj, yj) in z[..m].iter().zip(&y[..m]) {
            solution += zj * *yj;
        }
        Some(TaskSolve::from_parts(solution, z, m))
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
