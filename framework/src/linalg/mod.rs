//! Small dense linear algebra for task Jacobians over the 7-axis command space, on the
//! stack: [`TaskSolve`] gives a task's damped least-squares solution and an orthonormal
//! basis of its row space. A Gram–Schmidt (QR) fast path serves the common case, a
//! well-conditioned task, exactly; anything rank-deficient or ill-conditioned falls back
//! to a singular value decomposition by one-sided (Hestenes) Jacobi rotations of the
//! rows ([`RowSvd`]) with singular-value damping. [`TaskSolve::in_null_space`] solves a
//! task inside the null space of higher priorities ([`NullSpace`]), the step of the
//! task-priority recursion, with its thresholds relative to the task's own rows.
//!
//! Why not nalgebra's SVD: task Jacobians are short and wide (1–4 rows typically) and
//! must be decomposed every tick without allocating; rotating the rows of a k×7 matrix
//! costs O(k²) dot products per sweep, far less than a full 7×7 bidiagonalisation, and
//! the QR path is cheaper still (a 7-row task: ~0.8 µs instead of ~5 µs).

mod in_null_space;
mod null_space;
mod row_svd;
mod task_solve;

pub use null_space::NullSpace;
pub use row_svd::RowSvd;
pub use task_solve::TaskSolve;

/// Most task rows one effort can hold (and so the solver decomposes). Twelve covers a
/// stereo point-to-point task (4 image coordinates) stacked with axis tasks on every
/// axis, with room to spare.
pub const MAX_TASK_ROWS: usize = 12;

/// Below this fraction of the largest singular value a direction is damped (§ damped
/// least squares: the inverse gain ramps linearly to zero instead of growing as 1/σ).
pub const DAMPING_THRESHOLD: f64 = 1e-3;

/// Absolute floor of the damping threshold, so an all-tiny Jacobian is still damped
/// (its command stays bounded by `‖ẋ‖ / DAMPING_FLOOR`). The one threshold that is not
/// relative: a task whose rows are all shorter than `DAMPING_FLOOR / DAMPING_THRESHOLD`
/// (1e-6) is damped more than the same task written at a larger scale.
pub const DAMPING_FLOOR: f64 = 1e-9;

/// Below this fraction of the largest singular value a direction counts as outside the
/// row space: it is neither commanded nor removed from lower priorities' null space.
/// The same fraction of a row's length decides whether what is left of it after
/// projection off the constrained space is a new direction
/// ([`NullSpace::constrain`]). Both are relative, so scaling a task's rows and
/// velocities by any factor leaves what it commands and constrains unchanged.
pub const RANK_TOLERANCE: f64 = 1e-12;

#[cfg(test)]
mod tests;
