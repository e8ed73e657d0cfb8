//! How a run is shown: a text summary for people and a JSON object for programs.

use std::fmt::Write;
use std::path::Path;

use serde_json::json;

use crate::evaluate::RunReport;
use crate::format::number;

/// The text summary of `deft run`.
pub fn text(path: &Path, r: &RunReport) -> String {
    let m = &r.metrics;
    let mut s = String::new();
    let _ = writeln!(s, "scenario   {} ({})", r.scenario, path.display());
    let _ = writeln!(s, "plant      {}, seed {}", r.plant, r.seed);
    let _ = writeln!(
        s,
        "outcome    {} at {:.3} s simulated ({:.1} ms wall, {} ticks)",
        r.outcome,
        m.end_time_s,
        r.wall_time_s * 1e3,
        r.trace.ticks()
    );
    let phases: Vec<String> = m
        .phases
        .iter()
        .map(|p| format!("{} {:.3} s", p.phase, p.time_s))
        .collect();
    if !phases.is_empty() {
        let _ = writeln!(s, "phases     {}", phases.join(" → "));
    }
    let _ = writeln!(
        s,
        "metrics    peak object force {:.3} N, peak object torque {:.4} N·m, peak grasp force {:.3} N,\n           \
         final grasp force {:.3} N, object lift {:.4} m, final object yaw {:.2}°",
        m.peak_object_force_n,
        m.peak_object_torque_nm,
        m.peak_grasp_force_n,
        m.final_grasp_force_n,
        m.object_lift_m,
        m.final_object_yaw_deg
    );
    for (i, (name, value)) in r.stored.iter().enumerate() {
        let head = if i == 0 { "stored" } else { "" };
        let value = value.map_or_else(|| "never stored".to_owned(), |v| v.to_string());
        let _ = writeln!(s, "{head:<10} {name} = {value}");
    }
    for (i, e) in r.expectations.iter().enumerate() {
        let head = if i == 0 { "expect" } else { "" };
        let mark = if e.pass { "ok  " } else { "FAIL" };
        let _ = writeln!(s, "{head:<10} {mark} {} — {}", e.expectation, e.measured);
    }
    for (i, row) in r.thesis_rows.iter().enumerate() {
        let head = if i == 0 { "thesis" } else { "" };
        let _ = writeln!(
            s,
            "{head:<10} {} {}: thesis {}, deft {}, band {} — {}",
            row.figure,
            row.quantity,
            row.thesis,
            number(row.measured),
            row.band,
            row.result()
        );
        if let Some(why) = &row.open {
            let _ = writeln!(s, "{:<10} open: {why}", "");
        }
    }
    s
}

/// The JSON summary of `deft run --json`.
pub fn json(path: &Path, r: &RunReport) -> serde_json::Value {
    json!({
        "scenario": r.scenario,
        "path": path.display().to_string(),
        "plant": r.plant,
        "seed": r.seed,
        "outcome": r.outcome.to_string(),
        "succeeded": r.outcome == deft_framework::Outcome::Succeeded,
        "safety_stop": r.trace.safety_stop,
        "sim_time_s": r.metrics.end_time_s,
        "wall_time_s": r.wall_time_s,
        "ticks": r.trace.ticks(),
        "metrics": r.metrics,
        "expectations": r.expectations,
        "thesis": r.thesis_rows,
        "stored": r.stored.iter().map(|(name, value)| (name.clone(), value.map(|v| v.to_string()).into())).collect::<serde_json::Map<String, serde_json::Value>>(),
        "passed": r.passed(),
    })
}
