//! [`NullSpace`]: the directions higher priorities constrain, as an orthonormal basis.

use super::RANK_TOLERANCE;
use crate::axes::N_AXES;
use crate::command::AxisVector;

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

    /// Adds the direction of `v` to the constrained row space, unless it already lies in
    /// it: unless what is left of `v` after projection is at most `RANK_TOLERANCE·‖v‖`.
    /// The test is relative to `v`'s own length, so a task's direction counts the same
    /// whatever its rows' scale; and it is at the level of rounding (not of control), so
    /// a row that leans on the constrained space by as little as 1e-10 of its length
    /// still removes its own direction from lower levels' null space: otherwise they
    /// could move it, at whatever gain their own scale asks for.
    pub fn constrain(&mut self, v: &AxisVector) {
        if self.n == self.basis.len() {
            return;
        }
        let mut w = *v;
        self.project(&mut w);
        let norm = w.norm();
        if norm > RANK_TOLERANCE * v.norm() {
            self.basis[self.n] = w / norm;
            self.n += 1;
        }
    }

    /// An orthonormal basis of the null space itself (the complement of
    /// [`NullSpace::basis`]), `7 − constrained_dim()` directions, from the command axes
    /// projected off the constrained space.
    ///
    /// Taking the axes in order and keeping each whose remainder `w` has `‖w‖² ≥ 1/8`
    /// always completes the basis: were a unit `u` of the null space left over, each axis
    /// `eᵢ` would have `(u·eᵢ)² ≤ ‖wᵢ‖² < 1/8`, so `Σ (u·eᵢ)² < 7/8`, while it is `‖u‖² = 1`.
    pub fn complement(&self) -> ([AxisVector; N_AXES], usize) {
        let mut all = *self;
        let mut m = 0;
        let mut out = [AxisVector::zeros(); N_AXES];
        for axis in 0..N_AXES {
            if all.n == N_AXES {
                break;
            }
            let mut w = AxisVector::zeros();
            w[axis] = 1.0;
            all.project(&mut w);
            let norm2 = w.norm_squared();
            if norm2 >= 0.125 {
                let z = w / norm2.sqrt();
                all.basis[all.n] = z;
                all.n += 1;
                out[m] = z;
                m += 1;
            }
        }
        (out, m)
    }
}
