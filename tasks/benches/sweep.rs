//! Speed of sweeps and of every shipped scenario, as plain timings (`cargo bench -p
//! deft-tasks --bench sweep`; a sweep trial is too long for criterion's sampling to be
//! worth its time):
//!
//! * trials per second of `library/sweeps/grasp_friction.sweep.ron` (reach and grasp,
//!   the box's friction drawn per trial) on one and on two workers, and the scaling
//!   (target ≥ 1.8× on two cores);
//! * 10,000 trials of it on every core (target: under 5 minutes);
//! * each shipped scenario's real-time factor on one core, slowest first (target ≥ 50×).
//!
//! `DEFT_BENCH_TRIALS` sets the trial count of the first part (default 1,000).

use std::path::{Path, PathBuf};
use std::time::Instant;

use deft_tasks::evaluate::{Rows, run_with};
use deft_tasks::parallel::WORKERS_VAR;
use deft_tasks::scenario::load_scenario;
use deft_tasks::study::{Shard, load_sweep, run};

fn library() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("library")
}

/// Runs the first `trials` trials of the friction sweep on `workers` workers; trials/s.
fn trials_per_s(trials: u64, workers: usize) -> f64 {
    let mut plan = load_sweep(&library().join("sweeps/grasp_friction.sweep.ron"))
        .unwrap_or_else(|d| panic!("{d}"));
    plan.spec.seeds.last = plan.spec.seeds.first + trials - 1;
    // SAFETY: the benchmark is single-threaded here; the workers read the variable
    // after it is set, in `run`.
    unsafe { std::env::set_var(WORKERS_VAR, workers.to_string()) };
    let started = Instant::now();
    let table = run(&plan, Shard::ALL, || false, || {}).expect("the sweep runs");
    assert_eq!(table.rows.len() as u64, trials);
    trials as f64 / started.elapsed().as_secs_f64()
}

/// Every `*.scenario.ron` under `dir`.
fn scenarios(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            scenarios(&path, out);
        } else if path.to_string_lossy().ends_with(".scenario.ron") {
            out.push(path);
        }
    }
}

fn main() {
    let trials = std::env::var("DEFT_BENCH_TRIALS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000);
    let one = trials_per_s(trials, 1);
    let two = trials_per_s(trials, 2);
    println!(
        "sweep/grasp_friction  {trials} trials: 1 worker {one:.1} trials/s, 2 workers {two:.1} trials/s, scaling {:.2}x",
        two / one
    );
    let started = Instant::now();
    let rate = trials_per_s(10_000, 2);
    println!(
        "sweep/grasp_friction  10000 trials on 2 workers: {:.1} s ({rate:.1} trials/s)",
        started.elapsed().as_secs_f64()
    );
    let mut paths = Vec::new();
    scenarios(&library(), &mut paths);
    let mut factors = Vec::new();
    for path in paths {
        let mut scenario = load_scenario(&path).unwrap_or_else(|d| panic!("{d}"));
        // Best of three: the machine is shared.
        let mut best = 0.0f64;
        for _ in 0..3 {
            let r = run_with(&mut scenario, None, Rows::Streamed, &[], None, &|| false);
            best = best.max(r.metrics.end_time_s / r.wall_time_s);
        }
        let name = path.strip_prefix(library()).unwrap().display().to_string();
        factors.push((best, name));
    }
    factors.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (factor, name) in factors {
        println!("realtime/{name:<50} {factor:>8.1}x real time");
    }
}
