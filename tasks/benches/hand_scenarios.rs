//! Whole planar-hand scenarios, run as `deft run` runs them (load once, then one run per
//! iteration: reset, every control tick, the trace and the metrics), measured with
//! criterion. Each reports its simulated milliseconds as throughput, so criterion's
//! `thrpt` line in Kelem/s is the real-time factor (simulated ms per wall ms).
//!
//! * `hand/peg_insertion`: Fig 5.16 (point tips, the peg in a 10 µm slot, 0.2 ms
//!   physics step, 500 Hz servo, 100 Hz task); target ≥ 200× real time on one core.
//! * `hand/handoff_insert_touch`: Fig 5.18 (tactile tips: two 8×8 arrays at 25 Hz).
//! * `hand/min_stiffness`: Fig 5.4 (56 s of the probe's loop, 0.5 ms physics step).

use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use deft_tasks::evaluate::run;
use deft_tasks::scenario::load_scenario;

fn library(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("library/hand")
        .join(file)
}

fn scenarios(c: &mut Criterion) {
    let mut group = c.benchmark_group("hand");
    group.sample_size(10);
    for name in ["peg_insertion", "handoff_insert_touch", "min_stiffness"] {
        let path = library(&format!("{name}.scenario.ron"));
        let mut scenario = load_scenario(&path).unwrap_or_else(|d| panic!("{d}"));
        let simulated_s = run(&mut scenario, None).metrics.end_time_s;
        // Throughput in "elements": simulated milliseconds per iteration.
        group.throughput(Throughput::Elements((simulated_s * 1000.0) as u64));
        group.bench_function(name, |b| {
            b.iter(|| run(&mut scenario, None).metrics.end_time_s)
        });
    }
    group.finish();
}

criterion_group!(benches, scenarios);
criterion_main!(benches);
