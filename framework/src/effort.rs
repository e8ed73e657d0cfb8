//! What a primitive asks for in one tick: task Jacobian rows over the command space and
//! the desired task velocity along each row, plus optionally a control mode.
//!
//! An axis task is a selection row (a unit vector on one axis); the vision
//! point-to-point task is the stereo image Jacobian (eq 4.1–4.2). Storage is fixed-size
//! so that building and combining efforts never allocates.

use crate::axes::{Axis, AxisSet};
use crate::command::{AxisVector, ControlMode};
use crate::linalg::TaskSolve;

// The row capacity is the solver's: an effort never holds more rows than `linalg` can
// decompose. It lives there so that `linalg` needs nothing from this module.
pub use crate::linalg::MAX_TASK_ROWS;

/// Task Jacobian rows and desired task velocities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Effort {
    rows: [AxisVector; MAX_TASK_ROWS],
    velocity: [f64; MAX_TASK_ROWS],
    n_rows: usize,
    mode: Option<ControlMode>,
    overflowed: bool,
}

impl Default for Effort {
    fn default() -> Self {
        Effort {
            rows: [AxisVector::zeros(); MAX_TASK_ROWS],
            velocity: [0.0; MAX_TASK_ROWS],
            n_rows: 0,
            mode: None,
            overflowed: false,
        }
    }
}

impl Effort {
    /// An empty effort: constrains nothing.
    pub fn new() -> Self {
        Self::default()
    }

    /// Removes every row and the mode request.
    pub fn clear(&mut self) {
        self.n_rows = 0;
        self.mode = None;
        self.overflowed = false;
    }

    /// Number of task rows.
    pub fn len(&self) -> usize {
        self.n_rows
    }

    /// Whether the effort constrains nothing.
    pub fn is_empty(&self) -> bool {
        self.n_rows == 0
    }

    /// The Jacobian rows (each over the command space).
    pub fn jacobian(&self) -> &[AxisVector] {
        &self.rows[..self.n_rows]
    }

    /// The desired task velocity, one entry per row.
    pub fn task_velocity(&self) -> &[f64] {
        &self.velocity[..self.n_rows]
    }

    /// Adds a task row `j` (so that `j · s` is the task velocity) with its desired value.
    /// A row past [`MAX_TASK_ROWS`] is dropped and marks the effort as overflowed.
    pub fn push_row(&mut self, j: AxisVector, desired: f64) {
        if self.n_rows == MAX_TASK_ROWS {
            self.overflowed = true;
            return;
        }
        self.rows[self.n_rows] = j;
        self.velocity[self.n_rows] = desired;
        self.n_rows += 1;
    }

    /// Adds a selection row asking for `velocity` on `axis`.
    pub fn push_axis(&mut self, axis: Axis, velocity: f64) {
        let mut j = AxisVector::zeros();
        j[axis.index()] = 1.0;
        self.push_row(j, velocity);
    }

    /// A bookmark of the current rows and mode, to [`Effort::rewind`] to later.
    pub fn mark(&self) -> EffortMark {
        EffortMark {
            n_rows: self.n_rows,
            mode: self.mode,
            overflowed: self.overflowed,
        }
    }

    /// Drops every row and mode request made since `mark` (a node that finished and
    /// handed over within the same tick takes back what it asked for).
    pub fn rewind(&mut self, mark: EffortMark) {
        self.n_rows = mark.n_rows.min(self.n_rows);
        self.mode = mark.mode;
        self.overflowed = mark.overflowed;
    }

    /// Appends every row of `other`; the mode request of `self` wins if both have one.
    pub fn append(&mut self, other: &Effort) {
        for (j, &v) in other.jacobian().iter().zip(other.task_velocity()) {
            self.push_row(*j, v);
        }
        self.overflowed |= other.overflowed;
        if self.mode.is_none() {
            self.mode = other.mode;
        }
    }

    /// Asks for a control mode. The first request in a tick wins, so in a combination
    /// the higher-priority (or earlier) child decides.
    pub fn request_mode(&mut self, mode: ControlMode) {
        if self.mode.is_none() {
            self.mode = Some(mode);
        }
    }

    /// The mode requested, if any.
    pub fn mode(&self) -> Option<ControlMode> {
        self.mode
    }

    /// Marks the effort as overflowed (a combinator passing a child's overflow up).
    pub fn flag_overflow(&mut self) {
        self.overflowed = true;
    }

    /// Whether rows were dropped for lack of room.
    pub fn overflowed(&self) -> bool {
        self.overflowed
    }

    /// Axes on which some row has a non-zero entry: the axes this effort acts on.
    pub fn axes(&self) -> AxisSet {
        Axis::ALL
            .into_iter()
            .filter(|a| self.jacobian().iter().any(|j| j[a.index()] != 0.0))
            .fold(AxisSet::EMPTY, AxisSet::with)
    }

    /// The command velocity that best realises this effort on its own: the damped
    /// least-squares solution `s = J⁺ ẋ` (eq 4.2 with `ẋ = −e`). Unconstrained axes get 0.
    pub fn solve(&self) -> AxisVector {
        TaskSolve::of(self.jacobian(), self.task_velocity()).solution
    }
}

/// A bookmark into an [`Effort`]; see [`Effort::mark`].
#[derive(Clone, Copy, Debug)]
pub struct EffortMark {
    n_rows: usize,
    mode: Option<ControlMode>,
    overflowed: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selection_rows_solve_to_their_velocities() {
        let mut e = Effort::new();
        e.push_axis(Axis::Vz, -0.01);
        e.push_axis(Axis::Grip, 0.002);
        let s = e.solve();
        assert_eq!(e.axes(), AxisSet::of(&[Axis::Vz, Axis::Grip]));
        assert!((s[Axis::Vz.index()] + 0.01).abs() < 1e-15);
        assert!((s[Axis::Grip.index()] - 0.002).abs() < 1e-15);
        assert_eq!(s[Axis::Vx.index()], 0.0);
    }

    #[test]
    fn overflow_is_flagged_not_silent() {
        let mut e = Effort::new();
        for _ in 0..=MAX_TASK_ROWS {
            e.push_axis(Axis::Vx, 0.0);
        }
        assert_eq!(e.len(), MAX_TASK_ROWS);
        assert!(e.overflowed());
    }
}
