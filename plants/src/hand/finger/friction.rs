//! Coulomb joint friction with true stick, solved implicitly over one physics step.
//!
//! The step's velocity update with viscous damping taken implicitly is
//! `A·v⁺ = b − λ`, with `A = M + dt·B` (joint inertia plus viscous damping, symmetric
//! positive definite), `b = M·v + dt·τ` (momentum plus the impulse of every other
//! torque) and `λ` the friction impulse, `|λᵢ| ≤ cᵢ = τ_c,i·dt`, opposing `v⁺ᵢ` when the
//! joint slides and anywhere inside its bound when it sticks (`v⁺ᵢ = 0`). These are the
//! optimality conditions of the convex problem
//!
//! ```text
//! v⁺ = argmin ½·vᵀA·v − bᵀv + Σ cᵢ·|vᵢ|
//! ```
//!
//! whose minimiser is unique. With two joints each is stuck, sliding forwards or
//! sliding backwards: the minimiser is the stationary point of one of those nine
//! patterns, so the solver takes each pattern's stationary point and keeps the one with
//! the lowest objective. This is Karnopp's stick model made exact: a joint at rest stays
//! exactly at rest while the torque on it is within the Coulomb level (no creep), and a
//! joint whose velocity would change sign within a step stops instead of chattering.

use nalgebra::{Matrix2, Vector2};

/// The velocity after one step: the minimiser above. Non-finite input gives zero.
pub fn implicit_coulomb_step(a: &Matrix2<f64>, b: &Vector2<f64>, c: &Vector2<f64>) -> Vector2<f64> {
    // The two common cases first, each accepted only if it meets the optimality
    // conditions exactly: both joints stuck (`|bᵢ| ≤ cᵢ`), and both sliding the way the
    // frictionless update would move them.
    if b.x.abs() <= c.x && b.y.abs() <= c.y {
        return Vector2::zeros();
    }
    if let Some(inverse) = a.try_inverse() {
        let free = inverse * b;
        let s = Vector2::new(free.x.signum(), free.y.signum());
        let v = inverse * (b - s.component_mul(c));
        if v.x * s.x > 0.0 && v.y * s.y > 0.0 {
            return v;
        }
    }
    enumerate(a, b, c)
}

/// The minimiser by trying all nine stick/slide patterns.
fn enumerate(a: &Matrix2<f64>, b: &Vector2<f64>, c: &Vector2<f64>) -> Vector2<f64> {
    let objective =
        |v: &Vector2<f64>| 0.5 * v.dot(&(a * v)) - b.dot(v) + c.x * v.x.abs() + c.y * v.y.abs();
    let mut best = Vector2::zeros();
    let mut best_cost = 0.0;
    const SIGNS: [f64; 2] = [1.0, -1.0];
    // One joint sliding, the other stuck.
    for i in 0..2 {
        if a[(i, i)] > 0.0 {
            for s in SIGNS {
                let mut v = Vector2::zeros();
                v[i] = (b[i] - s * c[i]) / a[(i, i)];
                consider(&mut best, &mut best_cost, v, objective(&v));
            }
        }
    }
    // Both sliding.
    if let Some(inverse) = a.try_inverse() {
        for s0 in SIGNS {
            for s1 in SIGNS {
                let v = inverse * (b - Vector2::new(s0 * c.x, s1 * c.y));
                consider(&mut best, &mut best_cost, v, objective(&v));
            }
        }
    }
    best
}

fn consider(best: &mut Vector2<f64>, best_cost: &mut f64, v: Vector2<f64>, cost: f64) {
    // `<` is false for NaN, so a non-finite candidate never wins over "both stuck".
    if cost < *best_cost {
        *best = v;
        *best_cost = cost;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sticks_below_and_slides_above_the_coulomb_bound() {
        let a = Matrix2::new(2.0, 0.5, 0.5, 1.0);
        let c = Vector2::new(1.0, 1.0);
        // At rest with an impulse inside the bound on both joints: no motion at all.
        assert_eq!(
            implicit_coulomb_step(&a, &Vector2::new(0.9, -0.9), &c),
            Vector2::zeros()
        );
        // Above the bound: the KKT conditions hold for the answer.
        for b in [
            Vector2::new(3.0, 0.2),
            Vector2::new(-4.0, 2.5),
            Vector2::new(0.5, 6.0),
        ] {
            let v = implicit_coulomb_step(&a, &b, &c);
            let lambda = b - a * v;
            for i in 0..2 {
                assert!(lambda[i].abs() <= c[i] + 1e-12, "{b:?}: λ {lambda:?}");
                if v[i] != 0.0 {
                    assert!((lambda[i] - c[i] * v[i].signum()).abs() < 1e-12);
                }
            }
            assert!(v.norm() > 0.0);
        }
        // The shortcuts agree with the full enumeration.
        for k in 0..200 {
            let t = k as f64 * 0.37;
            let b = Vector2::new(3.0 * t.sin(), 2.0 * (1.3 * t).cos());
            let v = implicit_coulomb_step(&a, &b, &c);
            assert!((v - enumerate(&a, &b, &c)).norm() < 1e-12, "{b:?}");
        }
        let nan = Vector2::new(f64::NAN, 0.0);
        assert_eq!(implicit_coulomb_step(&a, &nan, &c), Vector2::zeros());
    }
}
