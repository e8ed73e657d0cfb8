//! A `Prioritized` tick allocates nothing after start-up, by either law, on stacks that
//! take every solver path (QR, the tall null-space QR, the Jacobi SVD fallback).

mod common;

use common::{Probe, TestRng};
use deft_framework::testing::{CountingAllocator, count_allocations};
use deft_framework::{
    AxisVector, Effort, Node, Percepts, Prioritized, PriorityLaw, TickContext, TickLog,
};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

#[test]
fn a_prioritized_tick_allocates_nothing_by_either_law() {
    let mut rng = TestRng::new(20);
    let r = rng.row();
    let stacks: Vec<Vec<Vec<AxisVector>>> = vec![
        // Dense levels, then a 7-row posture task under a 5-row hierarchy.
        vec![rng.rows(3), rng.rows(2), rng.rows(7)],
        // A duplicated and a near-parallel row: the SVD fallback.
        vec![vec![r], vec![r, r + rng.row() * 1e-9], rng.rows(12)],
    ];
    let percepts = Percepts::default();
    let log = TickLog::default();
    let ctx = TickContext {
        now_ns: 0,
        period_ns: 1_000_000,
        percepts: &percepts,
        log: &log,
    };
    for law in [PriorityLaw::Projected, PriorityLaw::Exact] {
        for stack in &stacks {
            let children = stack
                .iter()
                .map(|j| {
                    let x = rng.values(j.len());
                    Box::new(Probe::new("level").rows(j, &x)) as Box<dyn Node>
                })
                .collect();
            let mut node = Prioritized::with_law(law, children);
            node.start(&ctx);
            let mut effort = Effort::new();
            let ((), allocations) = count_allocations(|| {
                for _ in 0..100 {
                    effort.clear();
                    node.tick(&ctx, &mut effort);
                }
            });
            assert_eq!(allocations, 0, "{law:?}");
            assert!(effort.solve().iter().all(|v| v.is_finite()));
        }
    }
}
