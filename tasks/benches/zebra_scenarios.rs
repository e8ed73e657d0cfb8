//! Whole Zebra-Zero scenarios, run as `deft run` runs them, measured with criterion;
//! the `thrpt` line in Kelem/s is the real-time factor (see `common`).
//!
//! * `zebra/handoff_pen`: Fig 4.9 (the pen taken from a moving hand: the arm's six
//!   drives, the screw gripper, the world's contacts at 0.125 ms sub-steps, two 8×8
//!   arrays at 30 Hz, the stereo tracker at 30 Hz); target ≥ 100× real time on one core.
//! * `zebra/handoff_floppy`: Fig 4.10 (vision orthogonal to touch).
//! * `zebra/rod_touch`: Fig 4.7–4.8 (vision then touch on the instrumented rod).

mod common;

use criterion::{Criterion, criterion_group, criterion_main};

fn scenarios(c: &mut Criterion) {
    common::bench_scenarios(c, "zebra", &["handoff_pen", "handoff_floppy", "rod_touch"]);
}

criterion_group!(benches, scenarios);
criterion_main!(benches);
