//! `deft analyze` end to end: the chapter-5 formulas print the thesis's numbers, and bad
//! input is one line and exit 2, never a panic.

mod common;

use common::*;

fn assert_bad(args: &[&str], mentions: &str) {
    let out = deft(args);
    assert_eq!(out.code, 2, "{args:?}: exit 2; stderr:\n{}", out.stderr);
    assert!(out.stderr.starts_with("error: "), "{}", out.stderr);
    assert!(
        out.stderr.contains(mentions),
        "{mentions:?} in {}",
        out.stderr
    );
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
}

#[test]
fn orientation_uncertainty_of_tips_as_wide_as_the_object_is_15_to_20_degrees() {
    let out = deft(&[
        "analyze",
        "orientation-uncertainty",
        "--friction",
        "1",
        "--tip-radius",
        "0.015",
        "--width",
        "0.015",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.contains("ξ_max = ±18.43 deg"), "{}", out.stdout);
}

#[test]
fn stiffness_error_prints_the_thesis_matrix() {
    let out = deft(&[
        "analyze",
        "stiffness-error",
        "--tip-radius",
        "0.015",
        "--width",
        "0.02",
        "--error-deg",
        "5",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout
            .contains("[  0.131  -0.006   1.000   0.000]\n  [  0.000   0.044  -0.044   0.996]"),
        "{}",
        out.stdout
    );
}

#[test]
fn insertion_min_stiffness_and_tip_gain_print_their_values() {
    let force = deft(&[
        "analyze",
        "insertion-force",
        "--lateral-stiffness",
        "400",
        "--cc-to-tip",
        "0.045",
    ]);
    assert_eq!(force.code, 0, "{}", force.stderr);
    assert!(
        force
            .stdout
            .contains("maximum insertion force (eq 5.21) = 0.6086 N"),
        "{}",
        force.stdout
    );
    let args = [
        "analyze",
        "min-stiffness",
        "--friction-force",
        "0.4",
        "--clearance",
        "1e-5",
        "--chamfer",
        "5e-4",
        "--cc-to-tip",
        "0.045",
        "--position-error",
        "1e-4",
        "--angle-error-deg",
    ];
    let fits = deft(&[&args[..], &["0.1"]].concat());
    assert_eq!(fits.code, 0, "{}", fits.stderr);
    assert!(
        fits.stdout.contains("k_x (eq 5.19) = 1207 N/m"),
        "{}",
        fits.stdout
    );
    // §5.5.3: 6° at 45 mm is far past a 0.5 mm chamfer: an answer, not bad input.
    let fails = deft(&[&args[..], &["6"]].concat());
    assert_eq!(fails.code, 1, "{}", fails.stderr);
    assert!(
        fails.stdout.contains("the insertion fails"),
        "{}",
        fails.stdout
    );
    let gain = deft(&[
        "analyze",
        "tip-gain",
        "--stiffness",
        "80000",
        "--cc-height",
        "0.04",
        "--finger-spacing",
        "0.02",
        "--tip-gain-limit",
        "20000",
    ]);
    assert_eq!(gain.code, 0, "{}", gain.stderr);
    assert!(
        gain.stdout.contains("k_tip (eq 5.8) = -1.600e5 N/m"),
        "{}",
        gain.stdout
    );
    assert!(gain.stdout.contains("= 10000 N/m"), "{}", gain.stdout);
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let base = ["analyze", "orientation-uncertainty", "--friction"];
    assert_bad(
        &[
            &base[..],
            &["1", "--tip-radius", "-0.01", "--width", "0.02"],
        ]
        .concat(),
        "--tip-radius: must not be negative",
    );
    assert_bad(
        &[
            &base[..],
            &["NaN", "--tip-radius", "0.01", "--width", "0.02"],
        ]
        .concat(),
        "--friction: must be a finite number",
    );
    assert_bad(
        &[&base[..], &["1", "--tip-radius", "0", "--width", "0"]].concat(),
        "no grasp",
    );
    assert_bad(
        &[
            "analyze",
            "stiffness-error",
            "--tip-radius",
            "0.015",
            "--width",
            "0.02",
            "--error-deg",
            "inf",
        ],
        "--error-deg",
    );
    assert_bad(
        &[
            "analyze",
            "insertion-force",
            "--lateral-stiffness",
            "400",
            "--cc-to-tip",
            "0.045",
            "--hole-radius",
            "0.006",
        ],
        "--hole-radius: must be larger than the peg radius",
    );
    assert_bad(&["analyze", "tip-gain", "--stiffness", "1"], "--cc-height");
    let one_line = deft(&[&base[..], &["1", "--tip-radius", "-1", "--width", "1"]].concat());
    assert_eq!(one_line.stderr.lines().count(), 1, "{}", one_line.stderr);
}

#[test]
fn analysis_rows_appear_in_reproduce_as_text_json_and_over_seeds() {
    let json = deft(&["reproduce", "chapter-5-analysis", "--json"]);
    assert_eq!(json.code, 0, "{}", json.stderr);
    let rows: Vec<serde_json::Value> = serde_json::from_str(&json.stdout).unwrap();
    assert_eq!(rows.len(), 8, "{rows:?}");
    for row in &rows {
        assert_eq!(row["plant"], "PlanarHand", "{row}");
        assert_eq!(row["pass"], true, "{row}");
    }
    let swept = deft(&[
        "reproduce",
        "chapter-5-analysis",
        "--seeds",
        "1..4",
        "--json",
    ]);
    assert_eq!(swept.code, 0, "{}", swept.stderr);
    let spreads: Vec<serde_json::Value> = serde_json::from_str(&swept.stdout).unwrap();
    assert_eq!(spreads.len(), 8);
    for (s, r) in spreads.iter().zip(&rows) {
        assert_eq!((&s["seeds"], &s["passed"]), (&4.into(), &4.into()), "{s}");
        assert_eq!(
            (&s["min"], &s["max"]),
            (&r["measured"], &r["measured"]),
            "{s}"
        );
        assert_eq!(s["plant"], "PlanarHand");
    }
    let text = deft(&["reproduce", "Fig 5.10"]);
    assert_eq!(text.code, 0, "{}", text.stderr);
    assert!(
        text.stdout.contains("PlanarHand") && text.stdout.contains("18.43"),
        "{}",
        text.stdout
    );
}

#[test]
fn deft_check_validates_an_analysis_file_with_located_errors() {
    let shipped = "library/analysis/chapter5.analysis.ron";
    let ok = deft(&["check", shipped]);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(
        ok.stdout.contains("8 thesis rows, 8 in band"),
        "{}",
        ok.stdout
    );
    let text =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(shipped))
            .unwrap();
    let dir = scratch("analysis-check");
    let (path, edited) = write_edited(
        &dir,
        "bad.analysis.ron",
        &text,
        "row: 3, column: 1",
        "row: 9, column: 1",
    );
    let at = edited.find("row: 9").unwrap();
    let bad = deft(&["check", path.to_str().unwrap()]);
    let line = edited[..at].lines().count();
    assert_eq!(bad.code, 2, "{}", bad.stderr);
    assert!(
        bad.stderr.contains("rows and columns are 1 to 4"),
        "{}",
        bad.stderr
    );
    assert!(
        bad.stderr.contains(&format!("bad.analysis.ron:{line}:")),
        "{}",
        bad.stderr
    );
    assert!(!bad.stderr.contains("panicked"), "{}", bad.stderr);
}
