//! [`NullSpace`]: the directions higher priorities constrain, as an orthonormal basis.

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
