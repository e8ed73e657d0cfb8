//! `Prioritized`: the strict hierarchy of eq 4.7 and its recursive n-level form,
//! checked through the public API by ticking the combinator in a `Harness` and solving
//! the effort it emits, exactly as the `Runner` does.

mod common;

use common::reference::{self, CheckedSvd};
use common::{MS, Probe, TestRng};
use deft_framework::linalg::DAMPING_THRESHOLD;
use deft_framework::{Axis, AxisVector, Harness, Node, Percepts, Prioritized};
use nalgebra::{DMatrix, DVector};

/// The command a node produces on its first tick: its effort solved by damped least
/// squares (what the `Runner` sends the plant, before axis masking).
fn command(node: impl Node) -> AxisVector {
    let mut h = Harness::new(node, 10 * MS);
    let step = h.tick(&Percepts::default());
    let s = step.effort.solve();
    assert!(s.iter().all(|v| v.is_finite()), "non-finite command {s:?}");
    s
}

fn leaf(j: &[AxisVector], x: &[f64]) -> Probe {
    Probe::new("level").rows(j, x)
}

fn prioritized(levels: &[(&[AxisVector], &[f64])]) -> Prioritized {
    Prioritized::new(
        levels
            .iter()
            .map(|(j, x)| Box::new(leaf(j, x)) as Box<dyn Node>)
            .collect(),
    )
}

/// `‖J s‖` for a Jacobian given by its rows.
fn apply_norm(j: &[AxisVector], s: &AxisVector) -> f64 {
    j.iter().map(|r| r.dot(s).powi(2)).sum::<f64>().sqrt()
}

/// `‖J s − x‖`.
fn residual(j: &[AxisVector], x: &[f64], s: &AxisVector) -> f64 {
    j.iter()
        .zip(x)
        .map(|(r, v)| (r.dot(s) - v).powi(2))
        .sum::<f64>()
        .sqrt()
}

fn dmatrix(j: &[AxisVector]) -> DMatrix<f64> {
    DMatrix::from_fn(j.len(), 7, |r, c| j[r][c])
}

/// σ_min / σ_max of a Jacobian (the reference's checked SVD, independent of the
/// framework's).
fn inverse_condition(j: &[AxisVector]) -> f64 {
    reference::inverse_condition(&dmatrix(j)).expect("the reference SVD checks")
}

/// A random Jacobian of `k` rows whose condition number is below 50, so that damping
/// is nowhere near (it starts at σ < 1e-3 σ_max) and J⁺ is the exact pseudo-inverse.
fn well_conditioned(rng: &mut TestRng, k: usize) -> Vec<AxisVector> {
    loop {
        let j = rng.rows(k);
        if inverse_condition(&j) > 1.0 / 50.0 {
            return j;
        }
    }
}

fn pinv(j: &[AxisVector]) -> DMatrix<f64> {
    reference::pinv(&dmatrix(j)).expect("the reference SVD checks")
}

fn to_axis(v: &DVector<f64>) -> AxisVector {
    AxisVector::from_column_slice(v.as_slice())
}

#[test]
fn two_levels_lower_level_never_disturbs_the_first() {
    let mut rng = TestRng::new(1);
    let mut nontrivial = 0;
    for _ in 0..500 {
        let (k1, k2) = (rng.range(1, 4), rng.range(1, 4));
        let (j1, j2) = (rng.rows(k1), rng.rows(k2));
        let (x1, x2) = (rng.values(k1), rng.values(k2));
        let s1 = command(leaf(&j1, &x1));
        let s12 = command(prioritized(&[(&j1, &x1), (&j2, &x2)]));
        let dv = s12 - s1;
        assert!(
            apply_norm(&j1, &dv) < 1e-9,
            "‖J1 Δv‖ = {:e} (k1 {k1}, k2 {k2})",
            apply_norm(&j1, &dv)
        );
        // k1 ≤ 4 leaves at least a 3-dimensional null space, so level 2 does act.
        if dv.norm() > 1e-3 {
            nontrivial += 1;
        }
    }
    assert!(
        nontrivial > 450,
        "level 2 acted in only {nontrivial} of 500 trials"
    );
}

#[test]
fn two_levels_first_level_is_met_exactly_when_well_conditioned() {
    let mut rng = TestRng::new(2);
    for _ in 0..200 {
        let (k1, k2) = (rng.range(1, 4), rng.range(1, 4));
        let j1 = well_conditioned(&mut rng, k1);
        let j2 = rng.rows(k2);
        let (x1, x2) = (rng.values(k1), rng.values(k2));
        let s12 = command(prioritized(&[(&j1, &x1), (&j2, &x2)]));
        assert!(residual(&j1, &x1, &s12) < 1e-10);
    }
}

#[test]
fn three_levels_are_a_strict_hierarchy() {
    let mut rng = TestRng::new(3);
    let mut nontrivial = 0;
    for _ in 0..500 {
        let ks = [rng.range(1, 4), rng.range(1, 4), rng.range(1, 4)];
        let [j1, j2, j3] = ks.map(|k| rng.rows(k));
        let [x1, x2, x3] = ks.map(|k| rng.values(k));
        let s1 = command(leaf(&j1, &x1));
        let s12 = command(prioritized(&[(&j1, &x1), (&j2, &x2)]));
        let s123 = command(prioritized(&[(&j1, &x1), (&j2, &x2), (&j3, &x3)]));
        let dv = s123 - s1;
        let d3 = s123 - s12;
        assert!(
            apply_norm(&j1, &dv) < 1e-9,
            "‖J1 Δv‖ = {:e}",
            apply_norm(&j1, &dv)
        );
        assert!(
            apply_norm(&j1, &d3) < 1e-9,
            "‖J1 Δ3‖ = {:e}",
            apply_norm(&j1, &d3)
        );
        assert!(
            apply_norm(&j2, &d3) < 1e-9,
            "level 3 leaks into level 2: ‖J2 Δ3‖ = {:e} (ks {ks:?})",
            apply_norm(&j2, &d3)
        );
        if ks[0] + ks[1] < 7 && d3.norm() > 1e-3 {
            nontrivial += 1;
        }
        if ks[0] + ks[1] >= 7 {
            // Levels 1 and 2 constrain the whole command space: nothing is left for 3.
            assert!(d3.norm() < 1e-9, "‖Δ3‖ = {:e}", d3.norm());
        }
    }
    assert!(
        nontrivial > 300,
        "level 3 acted in only {nontrivial} trials"
    );
}

#[test]
fn three_levels_with_overlapping_row_spaces_use_the_augmented_projector() {
    // J2 shares a direction with J1 and J3 is J2 itself plus a free direction: projecting
    // level 3 only by level 2's null space would let it move along J1's row, projecting
    // only by level 1's would let it move along J2's.
    let e = |i: usize| AxisVector::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
    let j1 = [e(0) + e(1)];
    let j2 = [e(1), e(2)];
    let j3 = [e(0), e(1) + e(2), e(3)];
    let (x1, x2, x3) = ([0.2], [0.1, -0.3], [0.5, 0.7, 0.9]);
    let s12 = command(prioritized(&[(&j1, &x1), (&j2, &x2)]));
    let s123 = command(prioritized(&[(&j1, &x1), (&j2, &x2), (&j3, &x3)]));
    let d3 = s123 - s12;
    assert!(apply_norm(&j1, &d3) < 1e-12);
    assert!(apply_norm(&j2, &d3) < 1e-12);
    // The only direction left to level 3 among its rows is e3.
    approx::assert_abs_diff_eq!(d3, e(3) * 0.9, epsilon = 1e-12);
    // Level 1 is met exactly; level 2 in J1's null space: s = J1⁺x1 + N1 J2⁺x2.
    approx::assert_abs_diff_eq!(j1[0].dot(&s123), 0.2, epsilon = 1e-12);
}

#[test]
fn two_levels_equal_eq_4_7_with_independent_pseudo_inverses() {
    let mut rng = TestRng::new(4);
    for _ in 0..300 {
        let (k1, k2) = (rng.range(1, 4), rng.range(1, 4));
        let j1 = well_conditioned(&mut rng, k1);
        let j2 = well_conditioned(&mut rng, k2);
        let (x1, x2) = (rng.values(k1), rng.values(k2));
        let (p1, p2) = (pinv(&j1), pinv(&j2));
        let (v1, v2) = (DVector::from_vec(x1.clone()), DVector::from_vec(x2.clone()));
        // s = J1⁺x1 + (I − J1⁺J1) J2⁺x2
        let expected = &p1 * &v1 + (DMatrix::identity(7, 7) - &p1 * dmatrix(&j1)) * (&p2 * &v2);
        let s12 = command(prioritized(&[(&j1, &x1), (&j2, &x2)]));
        approx::assert_abs_diff_eq!(s12, to_axis(&expected), epsilon = 1e-10);
        // One level alone is J⁺x.
        let s1 = command(leaf(&j1, &x1));
        approx::assert_abs_diff_eq!(s1, to_axis(&(&p1 * &v1)), epsilon = 1e-10);
    }
}

#[test]
fn either_order_of_priority_meets_its_top_level_exactly() {
    let mut rng = TestRng::new(5);
    let mut order_mattered = 0;
    for _ in 0..300 {
        let (ka, kb) = (rng.range(1, 4), rng.range(1, 4));
        let ja = well_conditioned(&mut rng, ka);
        let jb = well_conditioned(&mut rng, kb);
        let (xa, xb) = (rng.values(ka), rng.values(kb));
        let s_ab = command(prioritized(&[(&ja, &xa), (&jb, &xb)]));
        let s_ba = command(prioritized(&[(&jb, &xb), (&ja, &xa)]));
        assert!(residual(&ja, &xa, &s_ab) < 1e-10);
        assert!(residual(&jb, &xb, &s_ba) < 1e-10);
        // Swapped, each is eq 4.7 with the roles exchanged.
        let (pa, pb) = (pinv(&ja), pinv(&jb));
        let (va, vb) = (DVector::from_vec(xa.clone()), DVector::from_vec(xb.clone()));
        let i7 = DMatrix::<f64>::identity(7, 7);
        let ab = &pa * &va + (&i7 - &pa * dmatrix(&ja)) * (&pb * &vb);
        let ba = &pb * &vb + (&i7 - &pb * dmatrix(&jb)) * (&pa * &va);
        approx::assert_abs_diff_eq!(s_ab, to_axis(&ab), epsilon = 1e-10);
        approx::assert_abs_diff_eq!(s_ba, to_axis(&ba), epsilon = 1e-10);
        if (s_ab - s_ba).norm() > 1e-3 {
            order_mattered += 1;
        }
    }
    assert!(
        order_mattered > 250,
        "order mattered in only {order_mattered}"
    );
}

#[test]
fn touch_over_vision_and_vision_over_touch_by_hand() {
    // Touch: approach along z at −10 mm/s. Vision: a row coupling x and z asks 50 mm/s.
    let mut touch = AxisVector::zeros();
    touch[Axis::Vz.index()] = 1.0;
    let mut vision = AxisVector::zeros();
    vision[Axis::Vx.index()] = 1.0;
    vision[Axis::Vz.index()] = 1.0;
    let (jt, xt) = ([touch], [-0.01]);
    let (jv, xv) = ([vision], [0.05]);

    // Touch on top: vz = −0.01 exactly; vision's J⁺x = (0.025, 0, 0.025) loses its z.
    let s = command(prioritized(&[(&jt, &xt), (&jv, &xv)]));
    let mut expected = AxisVector::zeros();
    expected[Axis::Vx.index()] = 0.025;
    expected[Axis::Vz.index()] = -0.01;
    approx::assert_abs_diff_eq!(s, expected, epsilon = 1e-15);

    // Vision on top: vx + vz = 0.05 exactly; touch's (0, 0, −0.01) projected off the
    // vision row is (0.005, 0, −0.005), so s = (0.03, 0, 0.02).
    let s = command(prioritized(&[(&jv, &xv), (&jt, &xt)]));
    expected[Axis::Vx.index()] = 0.03;
    expected[Axis::Vz.index()] = 0.02;
    approx::assert_abs_diff_eq!(s, expected, epsilon = 1e-15);
}

/// What the singular cases assert, and why:
///
/// * the command is finite, and bounded by the damped pseudo-inverse's documented gain
///   bound (every direction's gain ≤ 1/ε with ε = DAMPING_THRESHOLD·σ_max), plus the
///   lower level's own command (the null-space projection never lengthens a vector);
/// * along the well-conditioned part of J1 (the shared direction r of duplicated rows)
///   level 1 gets its least-squares value (the mean of the contradictory targets) and
///   level 2 adds nothing: ‖r·Δv‖ < 1e-9. For rows that differ by 1e-12 the whole J1
///   must stay undisturbed to 1e-9 (the difference row is 1e-12 long, so even a
///   direction the null space does not remove moves it by ≤ 1e-12·‖Δv‖).
struct SingularCase {
    name: &'static str,
    j1: Vec<AxisVector>,
    x1: Vec<f64>,
    /// The well-conditioned direction of J1 and the value level 1 should get along it.
    r: AxisVector,
    along_r: f64,
}

fn singular_cases(rng: &mut TestRng) -> Vec<SingularCase> {
    let r = rng.row();
    let mut e3 = AxisVector::zeros();
    e3[3] = 1.0;
    vec![
        SingularCase {
            name: "duplicate rows, contradictory targets",
            j1: vec![r, r],
            x1: vec![1.0, -1.0],
            r,
            along_r: 0.0,
        },
        SingularCase {
            name: "duplicate rows, consistent targets",
            j1: vec![r, r],
            x1: vec![0.3, 0.3],
            r,
            along_r: 0.3,
        },
        SingularCase {
            name: "a zero row",
            j1: vec![r, AxisVector::zeros()],
            x1: vec![0.5, 0.7],
            r,
            along_r: 0.5,
        },
        SingularCase {
            name: "rows differing by 1e-12",
            j1: vec![r, r + e3 * 1e-12],
            x1: vec![1.0, -1.0],
            r,
            along_r: 0.0,
        },
        SingularCase {
            name: "rows differing by 1e-6 (inside the damping band)",
            j1: vec![r, r + e3 * 1e-6],
            x1: vec![1.0, -1.0],
            // The exact pseudo-inverse would command ~1e6 along the tiny direction; the
            // damped one commands O(1) there and keeps r·s at the mean up to that
            // direction's small coupling into r (≈ 2e-7 here).
            r,
            along_r: 0.0,
        },
        SingularCase {
            name: "all-zero Jacobian",
            j1: vec![AxisVector::zeros()],
            x1: vec![1.0],
            r: AxisVector::zeros(),
            along_r: 0.0,
        },
    ]
}

#[test]
fn singular_first_level_gives_finite_bounded_commands_and_keeps_its_null_space() {
    let mut rng = TestRng::new(6);
    for trial in 0..50 {
        let cases = singular_cases(&mut rng);
        let j2 = well_conditioned(&mut rng, 3);
        let x2 = rng.values(3);
        let s2 = command(leaf(&j2, &x2));
        for case in &cases {
            let ctx = format!("{} (trial {trial})", case.name);
            let s1 = command(leaf(&case.j1, &case.x1));
            let s12 = command(prioritized(&[(&case.j1, &case.x1), (&j2, &x2)]));
            let dv = s12 - s1;

            let sigma_max = CheckedSvd::of(&dmatrix(&case.j1))
                .unwrap_or_else(|| panic!("{ctx}: the reference SVD does not check"))
                .largest();
            let x1_norm = case.x1.iter().map(|v| v * v).sum::<f64>().sqrt();
            if sigma_max > 0.0 {
                let bound = x1_norm / (DAMPING_THRESHOLD * sigma_max);
                assert!(s1.norm() <= bound, "{ctx}: ‖s1‖ {} > {bound}", s1.norm());
            } else {
                assert_eq!(s1, AxisVector::zeros(), "{ctx}");
            }
            assert!(
                dv.norm() <= s2.norm() * (1.0 + 1e-12),
                "{ctx}: ‖Δv‖ {} > ‖s2‖ {}",
                dv.norm(),
                s2.norm()
            );

            // Level 1 along its well-conditioned direction: least squares, undisturbed.
            let tol_r = if case.name.contains("1e-6") {
                1e-6
            } else {
                1e-9
            };
            approx::assert_abs_diff_eq!(case.r.dot(&s1), case.along_r, epsilon = tol_r);
            approx::assert_abs_diff_eq!(case.r.dot(&s12), case.along_r, epsilon = tol_r);
            assert!(
                case.r.dot(&dv).abs() < 1e-9,
                "{ctx}: r·Δv = {:e}",
                case.r.dot(&dv)
            );
            if case.name.contains("differing") {
                assert!(
                    apply_norm(&case.j1, &dv) < 1e-9,
                    "{ctx}: ‖J1 Δv‖ = {:e}",
                    apply_norm(&case.j1, &dv)
                );
            }
            if case.name.contains("1e-12") {
                // The exact pseudo-inverse would command ~1e12 along the 1e-12 direction;
                // damping (gain σ/ε² ≈ 1e-7 there) all but removes it.
                assert!(s1.norm() < 1e-5, "{ctx}: ‖s1‖ = {:e}", s1.norm());
            }
            if case.name.contains("zero row") {
                // The zero row constrains nothing: level 2 loses only its r component.
                let rh = case.r / case.r.norm();
                approx::assert_abs_diff_eq!(dv, s2 - rh * rh.dot(&s2), epsilon = 1e-12);
            }
            if case.name.contains("all-zero") {
                approx::assert_abs_diff_eq!(s12, s2, epsilon = 1e-15);
            }
        }
    }
}
