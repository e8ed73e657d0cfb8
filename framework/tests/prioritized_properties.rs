//! The threshold counterexamples of issue 15 as regression tests.

use deft_framework::combinators::combine_prioritized;
use deft_framework::linalg::NullSpace;
use deft_framework::{AxisVector, Effort};

type Level = (Vec<AxisVector>, Vec<f64>);

fn combine(levels: &[Level]) -> (AxisVector, NullSpace) {
    let efforts: Vec<Effort> = levels
        .iter()
        .map(|(j, x)| {
            let mut e = Effort::new();
            j.iter().zip(x).for_each(|(r, v)| e.push_row(*r, *v));
            e
        })
        .collect();
    combine_prioritized(&efforts)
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

fn vx() -> AxisVector {
    unit(0)
}

fn vy() -> AxisVector {
    unit(1)
}

#[test]
fn a_lower_level_cannot_move_a_row_that_leans_on_a_higher_one_by_5e_10() {
    // J₂'s direction outside J₁ is 5e-10 of its length: the old absolute 1e-9 cut-off
    // dropped it, and level 3 then moved J₂s from 0 to 500.
    let j2 = vx() * 1e6 + vy() * 5e-4;
    let two = vec![(vec![vx()], vec![0.0]), (vec![j2], vec![0.0])];
    let mut three = two.clone();
    three.push((vec![vy() * 1e-6], vec![1.0]));
    let (s2, _) = combine(&two);
    let (s3, constrained) = combine(&three);
    assert!(j2.dot(&s2).abs() < 1e-9, "J₂s = {}", j2.dot(&s2));
    assert!(j2.dot(&s3).abs() < 1e-9, "J₂s = {}", j2.dot(&s3));
    assert_eq!(constrained.constrained_dim(), 2);
}

#[test]
fn the_emitted_rows_solve_to_the_command_for_a_tiny_leaning_row() {
    // J₂ = 1e-9 vx + 5e-19 vy: combine gave s = 0.5 vy, but the old cut-off left vy out
    // of the emitted rows, which then solved to 0.
    let levels = vec![
        (vec![vx()], vec![0.0]),
        (vec![vx() * 1e-9 + vy() * 5e-19], vec![1.0]),
    ];
    let (s, constrained) = combine(&levels);
    approx::assert_abs_diff_eq!(s, vy() * 0.5, epsilon = 1e-15);
    approx::assert_abs_diff_eq!(solve_emitted(&s, &constrained), s, epsilon = 1e-15);
}
