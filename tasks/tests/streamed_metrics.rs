//! Metrics measured as the run goes: a run that keeps no rows (`Rows::Streamed`, as
//! `deft run` and `deft sweep` run) judges every shipped scenario's expectations and
//! thesis rows exactly as a run that keeps them all, and a sweep's extra metrics
//! (`also`) need no rows either.

use std::path::{Path, PathBuf};

use deft_tasks::evaluate::{Rows, RunReport, run_with};
use deft_tasks::measure::signals::Channel;
use deft_tasks::scenario::load_scenario;
use deft_tasks::spec::MetricSpec;

fn scenarios(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            scenarios(&path, out);
        } else if path.to_string_lossy().ends_with(".scenario.ron") {
            out.push(path);
        }
    }
}

fn run(path: &Path, rows: Rows, also: &[MetricSpec]) -> RunReport {
    let mut scenario = load_scenario(path).unwrap_or_else(|d| panic!("{d}"));
    run_with(&mut scenario, None, rows, also, None, &|| false)
}

/// The judged numbers of a report, bit for bit (NaN included), as text.
fn judged(r: &RunReport) -> String {
    let bits =
        |values: &mut dyn Iterator<Item = f64>| -> Vec<u64> { values.map(f64::to_bits).collect() };
    let expectations: Vec<_> = (r.expectations.iter())
        .map(|e| (&e.expectation, &e.measured, e.pass))
        .collect();
    format!(
        "{} {:?} {expectations:?} {:?}",
        r.outcome,
        bits(&mut r.thesis_rows.iter().map(|t| t.measured)),
        bits(&mut r.also.iter().copied()),
    )
}

#[test]
fn every_shipped_scenario_is_judged_the_same_with_and_without_its_rows_kept() {
    let mut paths = Vec::new();
    scenarios(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("library"),
        &mut paths,
    );
    paths.sort();
    assert!(paths.len() >= 26, "{} scenarios", paths.len());
    let judged_rows = std::sync::atomic::AtomicUsize::new(0);
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(path) = paths.get(i) else { break };
                    let kept = run(path, Rows::All, &[]);
                    let streamed = run(path, Rows::Streamed, &[]);
                    let name = path.display();
                    assert!(streamed.trace.rows().is_empty(), "{name} kept rows");
                    assert_eq!(streamed.trace.ticks(), kept.trace.rows().len(), "{name}");
                    assert_eq!(judged(&streamed), judged(&kept), "{name}");
                    judged_rows.fetch_add(
                        kept.thesis_rows.len() + kept.expectations.len(),
                        std::sync::atomic::Ordering::Relaxed,
                    );
                }
            });
        }
    });
    // The library's 57 thesis rows and its expectations were compared.
    let judged_rows = judged_rows.into_inner();
    assert!(judged_rows > 57, "{judged_rows}");
}

#[test]
fn metrics_asked_for_besides_the_scenarios_own_are_measured_without_rows() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("library/sensing/contact_detection.scenario.ron");
    let also = [
        MetricSpec::ContactPeak(Channel::StressRate),
        MetricSpec::PeakTrueForce,
        MetricSpec::PeakGraspForce,
    ];
    let kept = run(&path, Rows::All, &also);
    let streamed = run(&path, Rows::Streamed, &also);
    assert!(streamed.trace.rows().is_empty());
    assert_eq!(judged(&streamed), judged(&kept));
    // The strips peak near 0.1 V in contact (Fig 2.8) and the fingertip touches with a
    // few centinewtons before it reverses: values measured, not the NaN of a metric
    // without rows.
    let also = &streamed.also;
    assert!((0.05..0.2).contains(&also[0]), "{also:?}");
    assert!((0.01..1.0).contains(&also[1]), "{also:?}");
    assert_eq!(streamed.also[2], streamed.metrics.peak_grasp_force_n);
}
