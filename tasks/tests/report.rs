//! `deft report` and the plots scenarios declare: located errors for a plot that could
//! not draw what it names, every shipped thesis row drawn with data, and figures that
//! show what the run did (the browser test is `report_browser.rs`).

mod common;

use common::*;
use deft_tasks::report::{figure, load_and_run, plot_for};

/// The example scenario with its task beside it in a scratch folder, one edit made.
fn edited_example(test: &str, from: &str, to: &str) -> (std::path::PathBuf, String) {
    let dir = scratch(test);
    std::fs::write(dir.join("reach_and_grasp.task.ron"), EXAMPLE_TASK).unwrap();
    write_edited(&dir, "s.scenario.ron", EXAMPLE_SCENARIO, from, to)
}

#[test]
fn a_plot_of_a_column_the_trace_lacks_is_an_error_with_a_suggestion() {
    let (path, text) = edited_example(
        "column",
        r#"Column("true_finger1_force")"#,
        r#"Column("true_finger1_forse")"#,
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let at = location_of(&path, &text, r#"Column("true_finger1_forse")"#);
    assert_error_at(
        &out,
        "the trace has no numeric column `true_finger1_forse`",
        &at,
    );
    assert!(
        out.stderr.contains("did you mean `true_finger1_force`"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_marker_of_an_unknown_event_kind_is_an_error() {
    let (path, text) = edited_example("marker", r#"Phase("grasp")"#, r#"Event("Contakt")"#);
    let out = deft(&["check", path.to_str().unwrap()]);
    let at = location_of(&path, &text, r#"Event("Contakt")"#);
    assert_error_at(&out, "there is no event kind `Contakt`", &at);
    assert!(
        out.stderr.contains("did you mean `Contact`"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_row_naming_a_plot_the_scenario_lacks_is_an_error_at_its_plot_field() {
    let (path, text) = edited_example(
        "row_plot",
        "band: Between(2.0, 2.8),",
        "band: Between(2.0, 2.8), plot: \"forces\",",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    let at = location_of(&path, &text, "\"forces\"");
    assert_error_at(&out, "the scenario has no plot named `forces`", &at);
}

#[test]
fn a_plot_without_series_is_an_error() {
    let (path, _) = edited_example(
        "no_series",
        r#"Series(of: Column("true_finger0_force"), label: "finger 0, true normal force"),
                Series(of: Column("true_finger1_force"), label: "finger 1, true normal force"),
                Series(of: Column("finger0_force"), label: "finger 0, sensed"),"#,
        "",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("a plot needs at least one series in `y`"),
        "{}",
        out.stderr
    );
}

/// Every shipped scenario's every thesis row has a declared plot that draws data.
#[test]
fn every_shipped_thesis_row_is_drawn_with_data() {
    let library = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("library");
    let mut scenarios = Vec::new();
    let mut stack = vec![library];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(dir).unwrap().flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.to_string_lossy().ends_with(".scenario.ron") {
                scenarios.push(path);
            }
        }
    }
    let mut rows = 0;
    for path in scenarios {
        let run = load_and_run(&path).unwrap_or_else(|d| panic!("{}: {d}", path.display()));
        for (r, row) in run.report.thesis_rows.iter().enumerate() {
            let plot = plot_for(&run.spec, r).unwrap_or_else(|| {
                panic!(
                    "{}: no plot of {} for its row {r}",
                    path.display(),
                    row.figure
                )
            });
            let chart = figure::chart(plot, &run.report.trace);
            assert!(
                chart.drawn_points() > 10,
                "{}: the plot of {} draws {} points",
                path.display(),
                row.figure,
                chart.drawn_points()
            );
            chart.svg().unwrap();
            rows += 1;
        }
    }
    assert!(rows >= 57, "{rows} rows");
}

/// Fig 5.4's figure is the probe's loop: displacement against force, going to ±1 N
/// and, at 200 N/m, spanning about ±5 mm, with the friction's hysteresis between the
/// strokes (the two strokes cross 0 mm at forces of opposite sign).
#[test]
fn the_fig_5_4_figure_is_the_probe_loop_of_the_run() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("library/hand/min_stiffness.scenario.ron");
    let run = load_and_run(&path).unwrap();
    let chart = figure::chart(plot_for(&run.spec, 0).unwrap(), &run.report.trace);
    let loop_points = &chart.curves[0].points;
    let finite: Vec<(f64, f64)> = loop_points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let max_force = finite.iter().fold(0.0_f64, |m, p| m.max(p.1.abs()));
    let max_x_mm = finite.iter().fold(0.0_f64, |m, p| m.max(p.0.abs()));
    assert!((0.95..1.1).contains(&max_force), "peak force {max_force} N");
    assert!(
        (3.0..7.0).contains(&max_x_mm),
        "peak displacement {max_x_mm} mm"
    );
    let forces_near_zero: Vec<f64> = finite
        .iter()
        .filter(|p| p.0.abs() < 0.2)
        .map(|p| p.1)
        .collect();
    let spread = forces_near_zero
        .iter()
        .cloned()
        .fold(f64::NEG_INFINITY, f64::max)
        - forces_near_zero
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
    assert!(spread > 0.2, "no hysteresis at 0 mm: {spread} N");
}

/// The README's example plot, in the Fig 5.4 scenario in place of its own, loads and
/// draws the loop.
#[test]
fn the_readme_plot_example_draws() {
    let readme = include_str!("../../README.md");
    let start = readme.find("```ron\nplots:").expect("a plots block") + "```ron\n".len();
    let block = &readme[start..start + readme[start..].find("```").unwrap()];
    let library = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("library/hand");
    let shipped = std::fs::read_to_string(library.join("min_stiffness.scenario.ron")).unwrap();
    let own = shipped.find("    plots: [").expect("the scenario's plots");
    let dir = scratch("readme_plot");
    std::fs::copy(
        library.join("hold_block.task.ron"),
        dir.join("hold_block.task.ron"),
    )
    .unwrap();
    let path = dir.join("s.scenario.ron");
    std::fs::write(&path, format!("{}{block})\n", &shipped[..own])).unwrap();
    let run = load_and_run(&path).unwrap_or_else(|d| panic!("{d}"));
    let chart = figure::chart(plot_for(&run.spec, 0).unwrap(), &run.report.trace);
    assert!(
        chart.drawn_points() > 1000,
        "{} points",
        chart.drawn_points()
    );
}

#[test]
fn deft_report_writes_one_file_and_refuses_bad_paths() {
    let dir = scratch("cli");
    let out_path = dir.join("r.html");
    let out = deft(&[
        "report",
        "library/sensing/contact_detection.scenario.ron",
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let html = std::fs::read_to_string(&out_path).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert_eq!(html.matches(r#"<figure class="thesis-row""#).count(), 4);
    assert!(html.contains("Fig 2.8: stress rate"), "the declared title");
    assert!(html.contains(r#"class="timeline""#), "the phase timeline");

    let missing = deft(&["report", "library/nope", "-o", out_path.to_str().unwrap()]);
    assert_eq!(missing.code, 2);
    assert!(
        missing.stderr.contains("does not exist"),
        "{}",
        missing.stderr
    );

    let (bad, _) = edited_example("cli_bad", "seed: 1", "seed: -1");
    let out = deft(&[
        "report",
        bad.to_str().unwrap(),
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(out.stderr.contains("s.scenario.ron:"), "{}", out.stderr);
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
}
