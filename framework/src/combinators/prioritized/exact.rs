//! `PriorityLaw::Exact`: the task-priority recursion, damped near singularities.

use crate::command::AxisVector;
use crate::effort::Effort;
use crate::linalg::{MAX_TASK_ROWS, NullSpace, TaskSolve};

/// `sₖ = sₖ₋₁ + (Jₖ Pₖ₋₁)⁺ (ẋₖ − Jₖ sₖ₋₁)`: each level solves for what the levels
/// above left undone of it, inside their null space ([`TaskSolve::in_null_space`]).
pub(super) fn combine(levels: &[Effort]) -> (AxisVector, NullSpace) {
    let mut s = AxisVector::zeros();
    let mut null_space = NullSpace::full();
    for level in levels {
        let (rows, x) = (level.jacobian(), level.task_velocity());
        let mut residual = [0.0; MAX_TASK_ROWS];
        for ((r, j), xi) in residual.iter_mut().zip(rows).zip(x) {
            *r = xi - j.dot(&s);
        }
        let task = TaskSolve::in_null_space(rows, &residual[..rows.len()], &null_space);
        s += task.solution;
        for v in task.row_space() {
            null_space.constrain(v);
        }
    }
    (s, null_space)
}
