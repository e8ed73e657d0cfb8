//! Comparison files (`*.comparison.ron`): rows that reduce several seeded runs to a
//! statistic. Their values equal the statistics of direct runs of the scenario at the
//! same seeds; bad files get located errors and exit 2; `deft reproduce`, `deft check`
//! and `deft report` show them.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::*;
use deft_tasks::comparison::{load_comparison, rows};
use deft_tasks::evaluate::{ThesisRow, run};
use deft_tasks::scenario::load_scenario;

/// The fixture comparison: `grasp_integrator.scenario.ron` at seeds 1–3.
fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/grasp_integrator.comparison.ron")
}

/// The scenario the fixture compares, by its absolute path (for files written
/// elsewhere).
fn scenario() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("library/cross_plant/grasp_integrator.scenario.ron")
}

/// The final grasp force of direct runs of the scenario at seeds 1–3.
fn direct_final_grasp_forces() -> Vec<f64> {
    (1..=3)
        .map(|seed| {
            let mut s = load_scenario(&scenario()).unwrap();
            run(&mut s, Some(seed)).metrics.final_grasp_force_n
        })
        .collect()
}

fn row<'a>(rows: &'a [ThesisRow], quantity_starts: &str) -> &'a ThesisRow {
    rows.iter()
        .find(|r| r.quantity.starts_with(quantity_starts))
        .unwrap_or_else(|| panic!("a row `{quantity_starts}` in {rows:?}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(1.0)
}

#[test]
fn statistics_equal_those_of_direct_runs_at_the_same_seeds() {
    let direct = direct_final_grasp_forces();
    let n = direct.len() as f64;
    let mean = direct.iter().sum::<f64>() / n;
    let sd = (direct.iter().map(|f| (f - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let min = direct.iter().copied().fold(f64::INFINITY, f64::min);
    let max = direct.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        max > min,
        "the seeds give different forces, so the statistics tell them apart: {direct:?}"
    );

    let comparison = load_comparison(&fixture()).unwrap();
    assert_eq!(
        comparison.run_count(),
        3,
        "one run per seed, shared by every row"
    );
    let rows = rows(&comparison);
    assert_eq!(rows.len(), 8);
    for r in &rows {
        assert_eq!(
            (r.scenario.as_str(), r.plant.as_str()),
            ("grasp-integrator-seeds", "Integrator")
        );
    }
    let measured = |q| row(&rows, q).measured;
    assert!(
        close(measured("mean final"), mean),
        "{} vs {mean}",
        measured("mean final")
    );
    assert!(
        close(measured("sd of"), sd),
        "{} vs {sd}",
        measured("sd of")
    );
    assert_eq!(measured("smallest"), min);
    assert_eq!(measured("largest final"), max);
    assert!(close(measured("largest over"), max / min));
    assert!(close(measured("largest minus"), max - mean));
    for r in &rows[..7] {
        assert!(r.pass, "in band: {r:?}");
    }
    let out_of_band = row(&rows, "mean final grasp force, out of band");
    assert!(out_of_band.fails(), "{out_of_band:?}");
    assert_eq!(out_of_band.result(), "FAIL");
}

/// `deft` run in `dir` (where `tasks/library` under it is the library `deft reproduce`
/// reads).
fn deft_in(dir: &Path, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_deft"))
        .args(args)
        .current_dir(dir)
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("deft runs");
    Output {
        code: out.status.code().expect("deft exits normally"),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The fixture's text with its scenario named by absolute path, so it reads the same
/// from any folder.
fn fixture_text_anywhere() -> String {
    std::fs::read_to_string(fixture()).unwrap().replace(
        "\"../../library/cross_plant/grasp_integrator.scenario.ron\"",
        &format!("{:?}", scenario().display().to_string()),
    )
}

#[test]
fn reproduce_prints_comparison_rows_with_the_file_plant_filtered_and_over_seeds() {
    let dir = scratch("reproduce");
    let library = dir.join("tasks/library");
    std::fs::create_dir_all(&library).unwrap();
    let text = fixture_text_anywhere();
    std::fs::write(library.join("grasp.comparison.ron"), &text).unwrap();

    // The out-of-band row fails the whole run.
    let all = deft_in(&dir, &["reproduce", "--json"]);
    assert_eq!(all.code, 1, "{}{}", all.stdout, all.stderr);
    let rows: Vec<serde_json::Value> = serde_json::from_str(&all.stdout).unwrap();
    assert_eq!(rows.len(), 8, "{rows:?}");
    assert!(rows.iter().all(|r| r["plant"] == "Integrator"));
    assert_eq!(rows[7]["pass"], false);

    // A filter on the figure keeps only its rows (and runs only what they read).
    let fig1 = deft_in(&dir, &["reproduce", "Test 1", "--json"]);
    assert_eq!(fig1.code, 0, "{}", fig1.stderr);
    let fig1: Vec<serde_json::Value> = serde_json::from_str(&fig1.stdout).unwrap();
    assert_eq!(fig1.len(), 4);
    assert_eq!(fig1[0]["measured"], rows[0]["measured"]);

    // A filter on the comparison's name keeps them all; the text table has the name and
    // plant columns.
    let text_out = deft_in(&dir, &["reproduce", "integrator-seeds"]);
    assert_eq!(text_out.code, 1, "{}", text_out.stderr);
    assert!(
        text_out.stdout.contains("grasp-integrator-seeds")
            && text_out.stdout.contains("Integrator")
            && text_out.stdout.contains("FAIL"),
        "{}",
        text_out.stdout
    );

    // Over outer seeds the rows do not change: every seed has their one value.
    let swept = deft_in(&dir, &["reproduce", "Test 1", "--seeds", "1..2", "--json"]);
    assert_eq!(swept.code, 0, "{}", swept.stderr);
    let spreads: Vec<serde_json::Value> = serde_json::from_str(&swept.stdout).unwrap();
    assert_eq!(spreads.len(), 4);
    for (s, r) in spreads.iter().zip(&fig1) {
        assert_eq!((&s["seeds"], &s["passed"]), (&2.into(), &2.into()), "{s}");
        assert_eq!((&s["min"], &s["max"]), (&r["measured"], &r["measured"]));
    }

    // A comparison that does not load stops `deft reproduce` before anything runs.
    let broken = text.replacen("run: \"grasp\"", "run: \"grsp\"", 1);
    std::fs::write(library.join("grasp.comparison.ron"), &broken).unwrap();
    let bad = deft_in(&dir, &["reproduce"]);
    assert_eq!(bad.code, 2, "{}", bad.stderr);
    assert!(
        bad.stderr.contains("no run set is named `grsp`"),
        "{}",
        bad.stderr
    );
}

#[test]
fn check_validates_without_running_and_report_shows_the_rows() {
    let ok = deft(&["check", fixture().to_str().unwrap()]);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(
        ok.stdout
            .contains("1 run sets, 3 runs, 8 thesis rows (checked, not run)"),
        "{}",
        ok.stdout
    );
    let dir = scratch("report");
    std::fs::write(dir.join("c.comparison.ron"), fixture_text_anywhere()).unwrap();
    let html = dir.join("report.html");
    let out = deft(&[
        "report",
        dir.to_str().unwrap(),
        "-o",
        html.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains("8 comparison and formula rows"),
        "{}",
        out.stdout
    );
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(
        page.contains("grasp-integrator-seeds") && page.contains("mean final grasp force"),
        "the rows are in the summary table"
    );
}

/// The fixture with one edit, written to a scratch folder; `deft check` of it.
fn check_edited(test: &str, from: &str, to: &str) -> (Output, PathBuf, String) {
    let dir = scratch(test);
    let (path, text) = write_edited(&dir, "c.comparison.ron", &fixture_text_anywhere(), from, to);
    (deft(&["check", path.to_str().unwrap()]), path, text)
}

fn assert_help(out: &Output, help: &str) {
    assert!(
        out.stderr.contains(&format!("= help: {help}")),
        "help {help:?} in:\n{}",
        out.stderr
    );
}

#[test]
fn an_unknown_run_name_is_located_with_a_suggestion() {
    let (out, path, text) = check_edited("bad-run", "Sd(run: \"grasp\"", "Sd(run: \"grsp\"");
    let at = location_of(&path, &text, "\"grsp\"");
    assert_error_at(&out, "error: no run set is named `grsp`", &at);
    assert_help(&out, "did you mean `grasp`?");

    // Inside a Ratio, the second operand.
    let (out, path, text) = check_edited(
        "bad-run-nested",
        "Min(run: \"grasp\", of: FinalGraspForce),\n            ),",
        "Min(run: \"grap\", of: FinalGraspForce),\n            ),",
    );
    assert_error_at(
        &out,
        "no run set is named `grap`",
        &location_of(&path, &text, "\"grap\""),
    );
}

#[test]
fn a_missing_or_broken_scenario_is_pointed_at_in_scenario() {
    let abs = format!("{:?}", scenario().display().to_string());
    let (out, path, text) = check_edited("missing", &abs, "\"nope.scenario.ron\"");
    assert_error_at(
        &out,
        "error: scenario file `nope.scenario.ron` not found",
        &location_of(&path, &text, "\"nope.scenario.ron\""),
    );
    assert_help(&out, "the path is relative to the comparison file");

    // A scenario that does not load: the comparison points at `scenario:`, then the
    // scenario's own error at its place.
    let dir = scratch("broken");
    let bad_scenario = dir.join("bad.scenario.ron");
    std::fs::write(
        &bad_scenario,
        std::fs::read_to_string(scenario())
            .unwrap()
            .replace("duration: 10.0", "duration: -1.0")
            .replace(
                "\"grasp.task.ron\"",
                &format!(
                    "{:?}",
                    scenario()
                        .with_file_name("grasp.task.ron")
                        .display()
                        .to_string()
                ),
            ),
    )
    .unwrap();
    let (path, text) = write_edited(
        &dir,
        "c.comparison.ron",
        &fixture_text_anywhere(),
        &abs,
        "\"bad.scenario.ron\"",
    );
    let out = deft(&["check", path.to_str().unwrap()]);
    assert_error_at(
        &out,
        "error: scenario `bad.scenario.ron` does not load",
        &location_of(&path, &text, "\"bad.scenario.ron\""),
    );
    assert!(
        out.stderr.contains("bad.scenario.ron:")
            && out.stderr.contains("`duration` must be greater than 0"),
        "{}",
        out.stderr
    );
}

#[test]
fn bad_seeds_are_located() {
    let (out, path, text) = check_edited("seeds-empty", "seeds: (1, 3)", "seeds: (5, 1)");
    assert_error_at(
        &out,
        "`seeds` (5, 1) is empty",
        &location_of(&path, &text, "(5, 1)"),
    );
    assert_help(&out, "write the smaller seed first: (1, 5)");
    let (out, path, text) = check_edited("seeds-many", "seeds: (1, 3)", "seeds: (1, 5000)");
    assert_error_at(
        &out,
        "`seeds` (1, 5000) is 5000 seeds; a run set runs at most 1000",
        &location_of(&path, &text, "(1, 5000)"),
    );
    // A standard deviation over one seed has no value.
    let (out, path, text) = check_edited("seeds-one", "seeds: (1, 3)", "seeds: (2, 2)");
    assert_error_at(
        &out,
        "a sample standard deviation needs at least two seeds; `grasp` has one",
        &location_of(&path, &text, "Sd(run"),
    );
}

#[test]
fn duplicate_run_sets_unknown_plants_and_unused_run_sets() {
    let second = "        Runs(name: \"grasp\", scenario: \"x.scenario.ron\", seeds: (1, 2)),\n    ],\n    reproduces";
    let (out, path, text) = check_edited("duplicate", "    ],\n    reproduces", second);
    let at = text.find("Runs(name: \"grasp\"").unwrap() + "Runs(name: ".len();
    assert_error_at(
        &out,
        "a second run set named `grasp`",
        &location_at(&path, &text, at),
    );

    let (out, path, text) = check_edited("plant", "plant: \"Integrator\"", "plant: \"Integrater\"");
    assert_error_at(
        &out,
        "unknown plant `Integrater`",
        &location_of(&path, &text, "\"Integrater\""),
    );
    assert_help(&out, "did you mean `Integrator`?");

    // A run set no row reads: a warning, and it is not run.
    let unused = format!(
        "        Runs(name: \"spare\", scenario: {:?}, seeds: (1, 2)),\n    ],\n    reproduces",
        scenario().display().to_string()
    );
    let (out, _, _) = check_edited("unused", "    ],\n    reproduces", &unused);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("warning: no row reads the run set `spare`: it is not run"),
        "{}",
        out.stderr
    );
    assert!(out.stdout.contains("2 run sets, 3 runs"), "{}", out.stdout);

    // A scenario on another plant than the file says: a warning.
    let (out, _, _) = check_edited(
        "other-plant",
        "plant: \"Integrator\"",
        "plant: \"ZebraZero\"",
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("runs on plant Integrator, not on this comparison's ZebraZero"),
        "{}",
        out.stderr
    );
}

#[test]
fn the_example_of_docs_thesis_bands_reads_as_a_comparison() {
    let page = include_str!("../../docs/thesis-bands.md");
    let start = page
        .find("```ron\nComparison(")
        .expect("a Comparison block")
        + "```ron\n".len();
    let end = start + page[start..].find("```").unwrap();
    let file = deft_tasks::source::SourceFile::from_text("thesis-bands.md", &page[start..end]);
    let parsed = deft_tasks::load::parse::<deft_tasks::comparison::ComparisonSpec>(file)
        .unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(parsed.spec.runs.len(), 2);
    assert_eq!(parsed.spec.reproduces.len(), 2);
}

#[test]
fn a_run_without_a_value_fails_its_row_and_only_the_run_sets_rows_read_are_run() {
    let dir = scratch("nan");
    let path = dir.join("nan.comparison.ron");
    let scenario = format!("{:?}", scenario().display().to_string());
    std::fs::write(
        &path,
        format!(
            "Comparison(name: \"nan\", plant: \"Integrator\",
    runs: [
        Runs(name: \"a\", scenario: {scenario}, seeds: (1, 2)),
        Runs(name: \"b\", scenario: {scenario}, seeds: (3, 5)),
    ],
    reproduces: [
        Thesis(figure: \"A\", quantity: \"a phase never entered (s)\", thesis: \"-\",
               metric: Max(run: \"a\", of: PhaseEntered(\"never\")), band: AtLeast(0.0)),
        Thesis(figure: \"A\", quantity: \"the same inside a difference (s)\", thesis: \"-\",
               metric: Difference(Mean(run: \"a\", of: EndTime),
                                  Min(run: \"a\", of: PhaseEntered(\"never\"))),
               band: AtMost(1000.0)),
        Thesis(figure: \"B\", quantity: \"end time (s)\", thesis: \"-\",
               metric: Mean(run: \"b\", of: EndTime), band: AtLeast(0.0)),
    ],
)"
        ),
    )
    .unwrap();
    let mut comparison = load_comparison(&path).unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(comparison.run_count(), 5);
    let all = rows(&comparison);
    for r in &all[..2] {
        assert!(
            r.measured.is_nan() && r.fails(),
            "NaN fails, never passes: {r:?}"
        );
    }
    assert!(all[2].pass, "{:?}", all[2]);

    // Keeping only the rows of figure A runs only run set `a`, and gives the same rows.
    comparison.spec.reproduces.retain(|r| r.figure == "A");
    assert_eq!(comparison.run_count(), 2);
    let kept = rows(&comparison);
    assert_eq!(kept.len(), 2);
    assert_eq!(kept[0].quantity, all[0].quantity);
}
