//! Whole Zebra-Zero scenarios, run as `deft run` runs them (load once, then one run per
//! iteration: reset, every control tick, the trace and the metrics), measured with
//! criterion. Each reports its simulated milliseconds as throughput, so criterion's
//! `thrpt` line in Kelem/s is the real-time factor (simulated ms per wall ms).
//!
//! * `zebra/handoff_pen`: Fig 4.9 (the pen taken from a moving hand: the arm's six
//!   drives, the screw gripper, the world's contacts at 0.125 ms sub-steps, two 8×8
//!   arrays at 30 Hz, the stereo tracker at 30 Hz); target ≥ 100× real time on one core.
//! * `zebra/handoff_floppy`: Fig 4.10 (vision orthogonal to touch).
//! * `zebra/rod_touch`: Fig 4.7–4.8 (vision then touch on the instrumented rod).

use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use deft_tasks::evaluate::run;
use deft_tasks::scenario::load_scenario;

fn library(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("library/zebra")
        .join(file)
}

fn scenarios(c: &mut Criterion) {
    let mut group = c.benchmark_group("zebra");
    group.sample_size(10);
    for name in ["handoff_pen", "handoff_floppy", "rod_touch"] {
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
