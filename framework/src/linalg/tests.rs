//! The solver's own checks against nalgebra on generic and singular matrices.

use super::*;
use crate::command::AxisVector;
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
    // The minimum-norm solution of a full-row-rank system, s = Jᵀ (J Jᵀ)⁻¹ x, by
    // Cholesky of the (well-conditioned) Gram matrix: a route independent of any SVD.
    let m = generic(2);
    let x = nalgebra::Vector3::new(0.3, -0.2, 0.1);
    let ours = RowSvd::of(&rows_of(&m)).damped_solve(x.as_slice());
    let gram = (m * m.transpose())
        .cholesky()
        .expect("generic rows are independent");
    let theirs = m.transpose() * gram.solve(&x);
    approx::assert_relative_eq!(ours, theirs, epsilon = 1e-10);
    approx::assert_relative_eq!(m * ours, x, epsilon = 1e-10);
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
        let fast = TaskSolve::well_conditioned(&rows, &x, None)
            .expect("a generic 3×7 is well conditioned");
        let svd = RowSvd::of(&rows).damped_solve(&x);
        approx::assert_relative_eq!(fast.solution, svd, epsilon = 1e-12);
        assert_eq!(fast.row_space().len(), 3);
    }
    let mut r = AxisVector::zeros();
    r[0] = 1.0;
    let mut near = r;
    near[1] = 1e-7;
    for rows in [vec![r, r], vec![r, near], vec![AxisVector::zeros()]] {
        assert!(TaskSolve::well_conditioned(&rows, &[1.0, -1.0], None).is_none());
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
