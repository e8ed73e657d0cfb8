//! The chapter-5 analysis rows of `deft reproduce` (tasks/library/analysis/): each lands
//! in its NUMBERS.md band with the thesis's parameters, names the PlanarHand plant, and
//! fails when the physics it stands for is removed or reversed. A bad analysis file is
//! refused at its line and column.

use std::path::{Path, PathBuf};

use deft_tasks::analysis::{AnalysisSpec, library_rows, rows};
use deft_tasks::load::parse;
use deft_tasks::source::SourceFile;

fn library() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tasks/library")
}

const SHIPPED: &str = include_str!("../../tasks/library/analysis/chapter5.analysis.ron");

/// The shipped file with one edit, evaluated.
fn edited(from: &str, to: &str) -> Vec<deft_tasks::evaluate::ThesisRow> {
    assert!(SHIPPED.contains(from), "{from:?} in the shipped file");
    let file = SourceFile::from_text("edited.analysis.ron", SHIPPED.replacen(from, to, 1));
    let spec: AnalysisSpec = parse(file).unwrap_or_else(|d| panic!("{d}")).spec;
    rows(&spec)
}

#[test]
fn every_analysis_row_is_in_band_and_names_the_planar_hand() {
    let rows = library_rows(&library()).unwrap_or_else(|(p, d)| panic!("{}: {d}", p.display()));
    for r in &rows {
        println!(
            "{:<18} {:<60} {:>10.5} {}",
            r.figure, r.quantity, r.measured, r.band
        );
        assert!(r.pass && r.open.is_none(), "{r:?}");
        assert_eq!(r.plant, "PlanarHand");
    }
    let figures: Vec<&str> = rows.iter().map(|r| r.figure.as_str()).collect();
    assert_eq!(
        figures,
        [
            "Fig 5.10",
            "§5.4.3 (eq 5.15)",
            "§5.4.3 (eq 5.15)",
            "§5.4.3 (eq 5.15)",
            "§5.4.3 (eq 5.15)",
            "§5.4.3 (eq 5.15)",
            "Fig 5.15",
            "eq 5.19",
            "Fig 5.6",
        ]
    );
    // Fig 5.10: d = r_f, μ = 1 gives atan(1/3) = 18.43°.
    assert!(
        (rows[0].measured - 18.435).abs() < 0.01,
        "{}",
        rows[0].measured
    );
    // §5.4.3 to the printed three decimals.
    for (r, printed) in rows[1..6].iter().zip([0.131, -0.006, 0.044, -0.044, 0.996]) {
        assert!((r.measured - printed).abs() <= 0.0005 + 1e-9, "{r:?}");
    }
}

#[test]
fn rows_fail_when_their_physics_is_removed_or_reversed() {
    // Flat jaws (d ≪ r_f) hold no tilt; point tips hold the whole friction cone (45°).
    assert!(!edited("width_over_tip_radius: 1.0", "width_over_tip_radius: 0.01")[0].pass);
    assert!(
        !edited(
            "width_over_tip_radius: 1.0",
            "width_over_tip_radius: 1000.0"
        )[0]
        .pass
    );
    // A right grasp model (no orientation error) gives E = I: every off-diagonal row fails.
    let right = edited(
        "metric: StiffnessError(row: 3, column: 1)",
        "metric: StiffnessError(row: 3, column: 1, error_deg: 0.0)",
    );
    assert!(!right[1].pass && right[1].measured == 0.0, "{:?}", right[1]);
    // The opposite error flips the sign of the τ-from-f_x coupling.
    let reversed = edited(
        "metric: StiffnessError(row: 3, column: 1)",
        "metric: StiffnessError(row: 3, column: 1, error_deg: -5.0)",
    );
    assert!(!reversed[1].pass && (reversed[1].measured + 0.131).abs() < 0.001);
    // With the CC within 2 mm of the tip the k_θ term dominates and the maximum no
    // longer rises with k_x everywhere.
    let near_tip = edited("cc_distances: [0.01,", "cc_distances: [0.002, 0.01,");
    assert!(
        !near_tip[6].pass && near_tip[6].measured < 1.0,
        "{:?}",
        near_tip[6]
    );
    // Without friction the peg slides freely: no force to fall or rise, the row fails.
    let frictionless = edited(
        "cc_distances: [0.01, 0.02, 0.045, 0.1],",
        "cc_distances: [0.01, 0.02, 0.045, 0.1], friction: 0.0,",
    );
    assert!(!frictionless[6].pass, "{:?}", frictionless[6]);
    // Errors past clearance plus chamfer: no stiffness makes the insertion, no ratio.
    let fails = edited("angle_error_deg: 0.1,", "angle_error_deg: 6.0,");
    assert!(
        !fails[7].pass && fails[7].measured.is_nan(),
        "{:?}",
        fails[7]
    );
}

#[test]
fn a_bad_analysis_file_is_refused_at_its_line_and_column() {
    let text = SHIPPED.replacen("row: 3, column: 1", "row: 5, column: 1", 1);
    let file = SourceFile::from_text("bad.analysis.ron", text.clone());
    let err = parse::<AnalysisSpec>(file)
        .err()
        .expect("refused")
        .to_string();
    let line = text[..text.find("row: 5").unwrap()].lines().count();
    assert!(err.contains("rows and columns are 1 to 4"), "{err}");
    assert!(err.contains(&format!("bad.analysis.ron:{line}:")), "{err}");
    let unknown = SHIPPED.replacen("friction: 1.0,", "frictoin: 1.0,", 1);
    let err = parse::<AnalysisSpec>(SourceFile::from_text("u.analysis.ron", &unknown))
        .err()
        .expect("refused")
        .to_string();
    assert!(
        err.contains("frictoin") && err.contains("friction"),
        "{err}"
    );
}
