//! Properties of both `Prioritized` laws over thousands of seeded random stacks, the
//! coupled-rows example of the node's docs, and the threshold counterexamples of
//! issue 15 as regression tests.
//!
//! The stacks mix dense rows with the cases that break solvers: rows nearly parallel
//! to rows above (1e-3 … 1e-12 off), exact duplicates and linear combinations of rows
//! above, zero rows, axis rows, and rows scaled by up to 10^±6. References are
//! independent of the framework's solver and check their own SVD
//! ([`common::reference`]).

mod common;

use common::TestRng;
use common::reference::{self, CheckedSvd, Level};
use deft_framework::combinators::combine_prioritized;
use deft_framework::linalg::{DAMPING_FLOOR, DAMPING_THRESHOLD, NullSpace};
use deft_framework::{AxisVector, Effort, Harness, Node, Prioritized, PriorityLaw};

const LAWS: [PriorityLaw; 2] = [PriorityLaw::Projected, PriorityLaw::Exact];

fn efforts(levels: &[Level]) -> Vec<Effort> {
    levels
        .iter()
        .map(|(j, x)| {
            let mut e = Effort::new();
            j.iter().zip(x).for_each(|(r, v)| e.push_row(*r, *v));
            e
        })
        .collect()
}

fn combine(levels: &[Level], law: PriorityLaw) -> (AxisVector, NullSpace) {
    combine_prioritized(&efforts(levels), law)
}

fn frobenius(j: &[AxisVector]) -> f64 {
    j.iter().map(|r| r.norm_squared()).sum::<f64>().sqrt()
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// `J s − x`.
fn residual(j: &[AxisVector], x: &[f64], s: &AxisVector) -> Vec<f64> {
    j.iter().zip(x).map(|(r, v)| r.dot(s) - v).collect()
}

fn apply_norm(j: &[AxisVector], s: &AxisVector) -> f64 {
    j.iter().map(|r| r.dot(s).powi(2)).sum::<f64>().sqrt()
}

/// What the node emits for `(s, constrained)`, solved as the runner solves an effort.
fn solve_emitted(s: &AxisVector, constrained: &NullSpace) -> AxisVector {
    let mut e = Effort::new();
    for q in constrained.basis() {
        e.push_row(*q, q.dot(s));
    }
    e.solve()
}

fn unit(i: usize) -> AxisVector {
    AxisVector::from_fn(|r, _| if r == i { 1.0 } else { 0.0 })
}

/// A stack of 1–5 levels of 1–4 rows each, every row one of the hard cases.
fn rough_stack(rng: &mut TestRng) -> Vec<Level> {
    let mut all: Vec<AxisVector> = Vec::new();
    let mut levels = Vec::new();
    for _ in 0..rng.range(1, 5) {
        let k = rng.range(1, 4);
        let mut j = Vec::new();
        for _ in 0..k {
            let pick = |rng: &mut TestRng, all: &[AxisVector]| all[rng.range(0, all.len() - 1)];
            let kind = rng.range(0, 9);
            let row = match kind {
                _ if all.is_empty() && (2..=5).contains(&kind) => rng.row(),
                0 | 1 => rng.row(),
                2 | 3 => {
                    let off = 10f64.powi(-3 * rng.range(1, 4) as i32);
                    pick(rng, &all) * (1.0 + rng.uniform()) + rng.row() * off
                }
                4 => pick(rng, &all) * [1.0, -1.0, 2.0][rng.range(0, 2)],
                5 => pick(rng, &all) * rng.uniform() + pick(rng, &all) * rng.uniform(),
                6 => AxisVector::zeros(),
                7 => unit(rng.range(0, 6)),
                _ => rng.row() * 10f64.powf(6.0 * rng.uniform()),
            };
            all.push(row);
            j.push(row);
        }
        let x = rng.values(k);
        levels.push((j, x));
    }
    levels
}

#[test]
fn both_laws_are_strict_bounded_and_emit_rows_that_solve_back() {
    let mut rng = TestRng::new(15);
    let cases = 3000;
    for case in 0..cases {
        let levels = rough_stack(&mut rng);
        for law in LAWS {
            let ctx = format!("{law:?}, case {case}: {levels:?}");
            let prefixes: Vec<AxisVector> = (0..=levels.len())
                .map(|n| combine(&levels[..n], law).0)
                .collect();
            let (s, constrained) = combine(&levels, law);
            assert!(s.iter().all(|v| v.is_finite()), "{ctx}: s = {s:?}");
            assert_eq!(s, prefixes[levels.len()], "{ctx}");
            for k in 1..levels.len() {
                // Strictness: nothing below level k moves any level up to k.
                let below = s - prefixes[k];
                for (j, _) in &levels[..k] {
                    let moved = apply_norm(j, &below);
                    // Relative to what moved, and to the rounding of `s` itself.
                    let rounding = 1e-14 * frobenius(j) * s.norm();
                    assert!(
                        moved <= 1e-9 * frobenius(j) * below.norm() + rounding,
                        "{ctx}: levels below {k} move a level above by {moved:e}"
                    );
                }
            }
            for (k, (j, x)) in levels.iter().enumerate() {
                // Bounded: a level adds at most its (residual) velocity over the damping
                // threshold, the documented gain bound of the damped pseudo-inverse.
                let added = (prefixes[k + 1] - prefixes[k]).norm();
                let bound = match law {
                    PriorityLaw::Projected => {
                        let sigma_max = frobenius(j) / (j.len() as f64).sqrt();
                        norm(x) / (DAMPING_THRESHOLD * sigma_max).max(DAMPING_FLOOR)
                    }
                    PriorityLaw::Exact => {
                        norm(&residual(j, x, &prefixes[k]))
                            / (DAMPING_THRESHOLD * frobenius(j)).max(DAMPING_FLOOR)
                    }
                };
                assert!(
                    added <= bound * (1.0 + 1e-9) + 1e-300,
                    "{ctx}: level {k} adds {added:e} > {bound:e}"
                );
            }
            let back = solve_emitted(&s, &constrained);
            assert!(
                (back - s).norm() <= 1e-9 * s.norm() + 1e-300,
                "{ctx}: emitted rows solve to {back:?}, not {s:?}"
            );
        }
    }
}

/// A jointly feasible stack (`x = J s*` for one `s*`) whose independent rows are well
/// conditioned: dense and axis rows, duplicates and exact combinations of rows above,
/// zero rows, each level scaled as a whole by up to 10^±3.
fn feasible_stack(rng: &mut TestRng) -> Vec<Level> {
    let target = rng.row();
    let mut all: Vec<AxisVector> = Vec::new();
    let mut levels = Vec::new();
    let mut independent = 0;
    for _ in 0..rng.range(1, 4) {
        let scale = 10f64.powf(3.0 * rng.uniform());
        let mut j = Vec::new();
        for _ in 0..rng.range(1, 3) {
            let kind = if all.is_empty() { 0 } else { rng.range(0, 5) };
            let row = match kind {
                0 | 1 if independent < 6 => {
                    independent += 1;
                    if kind == 0 {
                        rng.row()
                    } else {
                        unit(rng.range(0, 6))
                    }
                }
                2 => all[rng.range(0, all.len() - 1)],
                3 => {
                    let (a, b) = (rng.range(0, all.len() - 1), rng.range(0, all.len() - 1));
                    all[a] * rng.uniform() + all[b] * rng.uniform()
                }
                _ => AxisVector::zeros(),
            } * scale;
            all.push(row);
            j.push(row);
        }
        let x = j.iter().map(|r| r.dot(&target)).collect();
        levels.push((j, x));
    }
    levels
}

/// Whether every level's rows, in the null space of the rows above, are either well
/// conditioned (σ ≥ 1e-2 ‖Jₖ‖_F, far from damping) or exactly dependent (σ ≤ 1e-12
/// ‖Jₖ‖_F): then `Exact` must meet every level. `None` if the reference declines.
fn well_posed(levels: &[Level]) -> Option<bool> {
    let mut above: Vec<AxisVector> = Vec::new();
    for (j, _) in levels {
        let jm = reference::matrix(j);
        let p = if above.is_empty() {
            nalgebra::DMatrix::identity(7, 7)
        } else {
            let a = reference::matrix(&above);
            nalgebra::DMatrix::identity(7, 7) - reference::pinv(&a)? * a
        };
        let scale = jm.norm();
        let svd = CheckedSvd::of(&(&jm * p))?;
        if svd
            .sigma
            .iter()
            .any(|&s| s > 1e-12 * scale && s < 1e-2 * scale)
        {
            return Some(false);
        }
        above.extend_from_slice(j);
    }
    Some(true)
}

#[test]
fn exact_meets_every_level_of_a_jointly_feasible_stack() {
    let mut rng = TestRng::new(16);
    let (mut checked, mut declined, mut ill_posed) = (0, 0, 0);
    while checked < 2000 {
        let levels = feasible_stack(&mut rng);
        match well_posed(&levels) {
            None => {
                declined += 1;
                continue;
            }
            Some(false) => {
                ill_posed += 1;
                continue;
            }
            Some(true) => {}
        }
        let Some(expected) = reference::task_priority(&levels) else {
            declined += 1;
            continue;
        };
        checked += 1;
        let (s, _) = combine(&levels, PriorityLaw::Exact);
        for (k, (j, x)) in levels.iter().enumerate() {
            let r = norm(&residual(j, x, &s));
            assert!(
                r <= 1e-9 * frobenius(j) * (1.0 + s.norm()),
                "level {k} missed by {r:e}: {levels:?}"
            );
        }
        assert!(
            (s - expected).norm() <= 1e-8 * (1.0 + expected.norm()),
            "Exact {s:?} vs task-priority reference {expected:?}: {levels:?}"
        );
    }
    // The reference's self-check rejects few cases; a regression there would hollow
    // out the test. Ill-posed (damped) cases are a minority of what is drawn.
    assert!(declined * 100 <= checked, "reference declined {declined}");
    assert!(ill_posed < checked, "ill-posed {ill_posed} of {checked}");
}

#[test]
fn projected_is_eq_4_7_on_well_conditioned_stacks() {
    let mut rng = TestRng::new(17);
    let mut declined = 0;
    let cases = 2000;
    for _ in 0..cases {
        let levels: Vec<Level> = (0..rng.range(2, 4))
            .map(|_| {
                let k = rng.range(1, 3);
                (rng.rows(k), rng.values(k))
            })
            .collect();
        let conditioned = levels
            .iter()
            .map(|(j, _)| reference::inverse_condition(&reference::matrix(j)))
            .collect::<Option<Vec<f64>>>();
        let (Some(conditioned), Some(expected)) = (conditioned, reference::eq_4_7(&levels)) else {
            declined += 1;
            continue;
        };
        if conditioned.iter().any(|&c| c < 1e-2) {
            continue;
        }
        let (s, _) = combine(&levels, PriorityLaw::Projected);
        assert!(
            (s - expected).norm() <= 1e-9 * (1.0 + expected.norm()),
            "{s:?} vs eq 4.7 {expected:?}: {levels:?}"
        );
    }
    assert!(declined * 100 <= cases, "reference declined {declined}");
}

#[test]
fn scaling_a_level_leaves_both_laws_unchanged() {
    let mut rng = TestRng::new(18);
    for case in 0..2000 {
        // Rough stacks without levels at the 10^±6 extremes, so that no level is scaled
        // below the absolute damping floor (the one threshold that is not relative).
        let levels: Vec<Level> = rough_stack(&mut rng)
            .into_iter()
            .filter(|(j, _)| {
                let f = frobenius(j);
                f > 1e-2 && f < 1e2
            })
            .collect();
        if levels.is_empty() {
            continue;
        }
        let k = rng.range(0, levels.len() - 1);
        // A power of two scales every operation exactly, so the results must agree to
        // the last bit unless a threshold is absolute. (Other factors perturb rounding,
        // which near-parallel rows amplify, so they would test conditioning instead.)
        let c = 2f64.powi(rng.range(0, 20) as i32 - 10);
        let mut scaled = levels.clone();
        scaled[k].0.iter_mut().for_each(|r| *r *= c);
        scaled[k].1.iter_mut().for_each(|v| *v *= c);
        for law in LAWS {
            let (s, ns) = combine(&levels, law);
            let (t, nt) = combine(&scaled, law);
            assert_eq!(
                ns.constrained_dim(),
                nt.constrained_dim(),
                "{law:?}, case {case}, level {k} × {c}: {levels:?}"
            );
            assert!(
                (s - t).norm() <= 1e-14 * (1.0 + s.norm()),
                "{law:?}, case {case}, level {k} × {c}: {s:?} vs {t:?}: {levels:?}"
            );
        }
    }
}

#[test]
fn dense_coupled_levels_are_met_by_exact_and_not_by_projected() {
    // The measurement of issue 15: dense random levels, jointly feasible (at most 7
    // rows in all). Exact meets each to rounding; Projected leaves a large fraction of
    // the lower levels undone (their rows are not orthogonal to the higher ones).
    let mut rng = TestRng::new(19);
    let mut projected_level2 = Vec::new();
    for _ in 0..1000 {
        let levels: Vec<Level> = [2, 2, 1, 1, 1]
            .iter()
            .map(|&k| (rng.rows(k), rng.values(k)))
            .collect();
        let stacked: Vec<AxisVector> = levels.iter().flat_map(|(j, _)| j.clone()).collect();
        match reference::inverse_condition(&reference::matrix(&stacked)) {
            Some(c) if c > 1e-2 => {}
            _ => continue,
        }
        let relative = |law| {
            let (s, _) = combine(&levels, law);
            levels
                .iter()
                .map(|(j, x)| norm(&residual(j, x, &s)) / norm(x))
                .collect::<Vec<f64>>()
        };
        let exact = relative(PriorityLaw::Exact);
        assert!(exact.iter().all(|&r| r < 1e-7), "{exact:?}");
        projected_level2.push(relative(PriorityLaw::Projected)[1]);
    }
    projected_level2.sort_by(f64::total_cmp);
    let median = projected_level2[projected_level2.len() / 2];
    assert!(median > 0.1, "Projected's median level-2 residual {median}");
}

fn vx() -> AxisVector {
    unit(0)
}

fn vy() -> AxisVector {
    unit(1)
}

#[test]
fn the_coupled_rows_example_of_the_docs() {
    // J₁ = vx over J₂ = vx + vy.
    let levels = |x1: f64, x2: f64| vec![(vec![vx()], vec![x1]), (vec![vx() + vy()], vec![x2])];
    let (s, _) = combine(&levels(1.0, 0.0), PriorityLaw::Projected);
    approx::assert_abs_diff_eq!(s, vx(), epsilon = 1e-15);
    let (s, _) = combine(&levels(1.0, 0.0), PriorityLaw::Exact);
    approx::assert_abs_diff_eq!(s, vx() - vy(), epsilon = 1e-15);
    let (s, _) = combine(&levels(0.0, 1.0), PriorityLaw::Projected);
    approx::assert_abs_diff_eq!(s, vy() * 0.5, epsilon = 1e-15);
    let (s, _) = combine(&levels(0.0, 1.0), PriorityLaw::Exact);
    approx::assert_abs_diff_eq!(s, vy(), epsilon = 1e-15);
}

#[test]
fn a_lower_level_cannot_move_a_row_that_leans_on_a_higher_one_by_5e_10() {
    // J₂'s direction outside J₁ is 5e-10 of its length: the old absolute 1e-9 cut-off
    // dropped it, and level 3 then moved J₂s from 0 to 500.
    let j2 = vx() * 1e6 + vy() * 5e-4;
    let two = vec![(vec![vx()], vec![0.0]), (vec![j2], vec![0.0])];
    let mut three = two.clone();
    three.push((vec![vy() * 1e-6], vec![1.0]));
    for law in LAWS {
        let (s2, _) = combine(&two, law);
        let (s3, constrained) = combine(&three, law);
        assert!(j2.dot(&s2).abs() < 1e-9, "{law:?}: J₂s = {}", j2.dot(&s2));
        assert!(j2.dot(&s3).abs() < 1e-9, "{law:?}: J₂s = {}", j2.dot(&s3));
        assert_eq!(constrained.constrained_dim(), 2, "{law:?}");
    }
}

#[test]
fn the_emitted_rows_solve_to_the_command_for_a_tiny_leaning_row() {
    // J₂ = 1e-9 vx + 5e-19 vy: combine gave s = 0.5 vy, but the old cut-off left vy out
    // of the emitted rows, which then solved to 0.
    let levels = vec![
        (vec![vx()], vec![0.0]),
        (vec![vx() * 1e-9 + vy() * 5e-19], vec![1.0]),
    ];
    for law in LAWS {
        let (s, constrained) = combine(&levels, law);
        assert!(s.norm() > 0.1, "{law:?}: {s:?}");
        approx::assert_abs_diff_eq!(solve_emitted(&s, &constrained), s, epsilon = 1e-15);
        // Through the node, as the runner sees it.
        let children = levels
            .iter()
            .map(|(j, x)| Box::new(common::Probe::new("level").rows(j, x)) as Box<dyn Node>)
            .collect();
        let mut h = Harness::new(Prioritized::with_law(law, children), common::MS);
        let step = h.tick(&deft_framework::Percepts::default());
        approx::assert_abs_diff_eq!(step.effort.solve(), s, epsilon = 1e-15);
    }
    let (s, _) = combine(&levels, PriorityLaw::Projected);
    approx::assert_abs_diff_eq!(s, vy() * 0.5, epsilon = 1e-15);
}

#[test]
fn the_reference_checks_its_own_svd_and_rarely_declines() {
    // Rank-deficient and badly scaled matrices from the rough stacks, every level's rows
    // and all rows stacked: where the reference answers, its pseudo-inverse satisfies
    // J J⁺ J = J (up to the directions it drops, below 1e-10 σ_max, and rounding).
    let mut rng = TestRng::new(21);
    let (mut answered, mut declined) = (0, 0);
    for _ in 0..1000 {
        let levels = rough_stack(&mut rng);
        let stacked: Vec<AxisVector> = levels.iter().flat_map(|(j, _)| j.clone()).collect();
        for j in levels.iter().map(|(j, _)| j).chain([&stacked]) {
            let m = reference::matrix(j);
            let Some(svd) = CheckedSvd::of(&m) else {
                declined += 1;
                continue;
            };
            answered += 1;
            let tol = 1e-10 * svd.largest();
            let p = svd.pinv(tol);
            let error = (&m * p * &m - &m).amax();
            // What is dropped, plus rounding amplified by the condition of what is kept.
            let smallest_kept = svd
                .sigma
                .iter()
                .copied()
                .filter(|&s| s > tol)
                .fold(f64::INFINITY, f64::min);
            let bound = 1e-9 * svd.largest() + 1e-13 * m.norm() * svd.largest() / smallest_kept;
            assert!(error <= bound, "J J⁺ J − J = {error:e} > {bound:e}: {j:?}");
        }
    }
    assert!(
        declined * 100 <= answered,
        "declined {declined} of {answered}"
    );
}
