//! `PriorityLaw::Projected`: eq 4.7 and its recursive n-level form.

use crate::command::AxisVector;
use crate::effort::Effort;
use crate::linalg::{NullSpace, TaskSolve};

/// `s = Σₖ N_{k−1} Jₖ⁺ ẋₖ`: each level's own damped solution, projected off everything
/// the levels above it constrain.
pub(super) fn combine(levels: &[Effort]) -> (AxisVector, NullSpace) {
    let mut s = AxisVector::zeros();
    let mut null_space = NullSpace::full();
    for level in levels {
        let task = TaskSolve::of(level.jacobian(), level.task_velocity());
        let mut contribution = task.solution;
        null_space.project(&mut contribution);
        s += contribution;
        for v in task.row_space() {
            null_space.constrain(v);
        }
    }
    (s, null_space)
}
