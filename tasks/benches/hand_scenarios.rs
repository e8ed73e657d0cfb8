//! Whole planar-hand scenarios, run as `deft run` runs them, measured with criterion;
//! the `thrpt` line in Kelem/s is the real-time factor (see `common`).
//!
//! * `hand/peg_insertion`: Fig 5.16 (point tips, the peg in a 10 µm slot, 0.2 ms
//!   physics step, 500 Hz servo, 100 Hz task); target ≥ 200× real time on one core.
//! * `hand/handoff_insert_touch`: Fig 5.18 (tactile tips: two 8×8 arrays at 25 Hz).
//! * `hand/min_stiffness`: Fig 5.4 (56 s of the probe's loop, 0.5 ms physics step).

mod common;

use criterion::{Criterion, criterion_group, criterion_main};

fn scenarios(c: &mut Criterion) {
    common::bench_scenarios(
        c,
        "hand",
        &["peg_insertion", "handoff_insert_touch", "min_stiffness"],
    );
}

criterion_group!(benches, scenarios);
criterion_main!(benches);
