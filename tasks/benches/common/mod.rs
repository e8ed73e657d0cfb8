//! What the whole-scenario benchmarks share: each scenario run as `deft run` runs it
//! (load once, then one run per iteration: reset, every control tick, the trace and the
//! metrics), measured with criterion. Each reports its simulated milliseconds as
//! throughput, so criterion's `thrpt` line in Kelem/s is the real-time factor
//! (simulated ms per wall ms).

use std::path::PathBuf;

use criterion::{Criterion, Throughput};
use deft_tasks::evaluate::run;
use deft_tasks::scenario::load_scenario;

/// Benchmarks `tasks/library/{dir}/{name}.scenario.ron` for each of `names`, in the
/// criterion group `dir`.
pub fn bench_scenarios(c: &mut Criterion, dir: &str, names: &[&str]) {
    let mut group = c.benchmark_group(dir);
    group.sample_size(10);
    for name in names {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("library")
            .join(dir)
            .join(format!("{name}.scenario.ron"));
        let mut scenario = load_scenario(&path).unwrap_or_else(|d| panic!("{d}"));
        let simulated_s = run(&mut scenario, None).metrics.end_time_s;
        // Throughput in "elements": simulated milliseconds per iteration.
        group.throughput(Throughput::Elements((simulated_s * 1000.0) as u64));
        group.bench_function(*name, |b| {
            b.iter(|| run(&mut scenario, None).metrics.end_time_s)
        });
    }
    group.finish();
}
