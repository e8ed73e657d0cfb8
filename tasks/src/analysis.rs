//! Thesis rows that a formula gives rather than a run: `*.analysis.ron` files under the
//! library, each an `Analysis(name:, plant:, reproduces: [Thesis(...), ...])` whose rows
//! name an [`AnalysisMetric`] (a function of [`deft_primitives::analysis`] with its
//! parameters) instead of a run metric. `deft reproduce` prints them after the scenario
//! rows; they do not depend on a seed, so over `--seeds` every seed has the one value.
//!
//! A new analysis row is a `Thesis(...)` in a file; a new kind of analysis is a form here
//! and one arm of [`AnalysisMetric::value`].

use std::path::{Path, PathBuf};

use deft_framework::form::FormError;
use deft_framework::form::check::{non_empty, non_negative, positive};
use deft_primitives::analysis::insertion::{self, TwoPointInsertion};
use deft_primitives::analysis::{grasp_friction, stiffness_error};

use crate::evaluate::ThesisRow;
use crate::load::{Diagnostics, files_under, load};
use crate::spec::BandSpec;

/// How an analysis file's name ends.
pub const ANALYSIS_SUFFIX: &str = ".analysis.ron";

deft_framework::form! {
    /// A file of thesis rows computed by analysis formulas.
    AnalysisSpec as "Analysis" {
        /// Shown in the rows' scenario column.
        #[check(non_empty)]
        name: String,
        /// The plant the formulas model, as scenario files name it.
        #[check(non_empty)]
        plant: String = "PlanarHand".to_owned(),
        /// The rows.
        reproduces: Vec<AnalysisRowSpec>,
    }
}

deft_framework::form! {
    /// One analysis row of `deft reproduce`.
    AnalysisRowSpec as "Thesis" {
        /// Figure, section or equation as the thesis writes it.
        #[check(non_empty)]
        figure: String,
        /// What is compared, with its unit.
        #[check(non_empty)]
        quantity: String,
        /// The thesis's value, as the thesis states it.
        #[check(non_empty)]
        thesis: String,
        /// The formula and its parameters.
        metric: AnalysisMetric,
        /// The band the value is held to (from NUMBERS.md).
        band: BandSpec,
        /// Why deft does not reproduce this row yet ("" when it does).
        open: String = String::new(),
    }
}

deft_framework::form_enum! {
    /// A value an analysis formula gives.
    AnalysisMetric {
        OrientationUncertainty(OrientationUncertaintyForm),
        StiffnessError(StiffnessErrorForm),
        InsertionForceShape(InsertionForceShapeForm),
        MinStiffnessFrictionScaling(MinStiffnessScalingForm),
        CcStiffnessProduct(CcStiffnessProductForm),
    }
}

deft_framework::form! {
    /// Fig 5.6, a study on the simulated planar hand (not a formula): for each CC distance
    /// below the fingers, the largest lateral stiffness the hand holds a block steadily
    /// with (object slower than 1 mm/s, bisection between `bounds`); the value is the
    /// largest relative deviation of `k_max · r_C1` from its mean (see
    /// [`crate::cc_sweep`]).
    CcStiffnessProductForm as "CcStiffnessProduct" {
        /// CC distances below the fingers, m, increasing.
        #[check(increasing)]
        cc_distances: Vec<f64>,
        /// Lateral damping at the CC, N·s/m.
        #[check(non_negative)]
        damping: f64 = 10.0,
        /// Stiffness bounds of the search, N/m (0 < low < high).
        #[check(ordered_bounds)]
        bounds: (f64, f64) = (500.0, 100000.0),
        /// Seed of the runs.
        seed: u64 = 1,
    }
}

deft_framework::form! {
    /// Fig 5.10: the largest stable object tilt between cylindrical tips (eq 5.11–5.12),
    /// degrees.
    OrientationUncertaintyForm as "OrientationUncertainty" {
        /// Friction coefficient μ.
        #[check(non_negative)]
        friction: f64,
        /// Object width over fingertip radius, d/r_f.
        #[check(positive)]
        width_over_tip_radius: f64,
    }
}

deft_framework::form! {
    /// §5.4.3: one entry of the stiffness error matrix E (eq 5.15) of the printed example,
    /// in the thesis's units (N, N·cm).
    StiffnessErrorForm as "StiffnessError" {
        /// Fingertip radius r_f, m.
        #[check(non_negative)]
        tip_radius: f64 = 0.015,
        /// Object width d, m.
        #[check(positive)]
        width: f64 = 0.02,
        /// Actual orientation while the controller assumes 0, degrees.
        #[check(within_right_angle)]
        error_deg: f64 = 5.0,
        /// Row, 1 to 4 as printed (f_x, f_y, τ, f_g).
        #[check(one_to_four)]
        row: u8,
        /// Column, 1 to 4 as printed.
        #[check(one_to_four)]
        column: u8,
    }
}

deft_framework::form! {
    /// Fig 5.15: over a grid of lateral stiffnesses and CC distances, the fraction of
    /// neighbouring grid steps (along L_g at each k_x, along k_x at each L_g) in which the
    /// maximum two-point insertion force (eq 5.21) rises; 1 when it falls with smaller
    /// L_g and with smaller k_x everywhere. The other parameters default to the Fig 5.15
    /// condition.
    InsertionForceShapeForm as "InsertionForceShape" {
        /// Lateral stiffnesses k_x, N/m, increasing.
        #[check(increasing)]
        lateral_stiffnesses: Vec<f64>,
        /// CC-to-tip distances L_g, m, increasing.
        #[check(increasing)]
        cc_distances: Vec<f64>,
        /// Rotational stiffness k_θ, N·m/rad.
        #[check(non_negative)]
        rotational_stiffness: f64 = 1.0,
        /// Initial angular error θ_o, degrees.
        #[check(positive)]
        angle_error_deg: f64 = 1.0,
        /// Initial lateral error ε_o, m.
        lateral_error: f64 = 1e-4,
        /// Peg–hole friction μ.
        #[check(non_negative)]
        friction: f64 = 0.1,
        /// Peg radius r, m.
        #[check(positive)]
        peg_radius: f64 = 0.006325,
        /// Hole radius R, m.
        #[check(positive)]
        hole_radius: f64 = 0.00635,
        /// Deepest insertion depth searched, m.
        #[check(positive)]
        max_depth: f64 = 0.05,
    }
}

deft_framework::form! {
    /// Eq 5.19: the minimum lateral stiffness at the second friction force over that at
    /// the first, divided by the ratio of the frictions: 1 when it grows linearly.
    MinStiffnessScalingForm as "MinStiffnessFrictionScaling" {
        /// Two friction forces f_μ at the object, N.
        frictions: (f64, f64),
        /// Peg–hole clearance cR, m.
        #[check(non_negative)]
        clearance: f64,
        /// Chamfer width w, m.
        #[check(non_negative)]
        chamfer: f64,
        /// CC-to-tip distance L_g, m.
        #[check(non_negative)]
        cc_to_tip: f64,
        /// Angle error θ_o, degrees.
        angle_error_deg: f64 = 0.0,
        /// Position sensing error ε_a, m.
        position_error: f64 = 0.0,
    }
}

fn ordered_bounds(name: &'static str, b: &(f64, f64)) -> Result<(), FormError> {
    if 0.0 < b.0 && b.0 < b.1 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be (low, high) with 0 < low < high, got ({}, {})",
            b.0, b.1
        )))
    }
}

fn one_to_four(_: &'static str, i: &u8) -> Result<(), FormError> {
    if (1..=4).contains(i) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "E is 4×4: rows and columns are 1 to 4, got {i}"
        )))
    }
}

fn within_right_angle(name: &'static str, deg: &f64) -> Result<(), FormError> {
    if deg.abs() < 90.0 {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must be within ±90°, got {deg}"
        )))
    }
}

fn increasing(name: &'static str, xs: &[f64]) -> Result<(), FormError> {
    if xs.len() < 2 || xs.windows(2).any(|w| w[1] <= w[0]) || xs[0] < 0.0 {
        return Err(FormError::new(format!(
            "`{name}` must list at least two values ≥ 0 in increasing order"
        )));
    }
    Ok(())
}

impl AnalysisMetric {
    /// The formula's value (NaN if its parameters have no value, e.g. a hole narrower
    /// than the peg).
    pub fn value(&self) -> f64 {
        match self {
            AnalysisMetric::OrientationUncertainty(m) => {
                grasp_friction::max_stable_orientation_for_ratio_rad(
                    m.friction,
                    m.width_over_tip_radius,
                )
                .map_or(f64::NAN, f64::to_degrees)
            }
            AnalysisMetric::StiffnessError(m) => stiffness_error::printed_example_grasps(
                m.tip_radius,
                m.width,
                m.error_deg.to_radians(),
            )
            .and_then(|(act, cal)| stiffness_error::stiffness_error_matrix(&act, &cal))
            .map_or(f64::NAN, |e| {
                stiffness_error::in_thesis_units(&e)
                    [(usize::from(m.row) - 1, usize::from(m.column) - 1)]
            }),
            AnalysisMetric::InsertionForceShape(m) => insertion_shape(m),
            AnalysisMetric::CcStiffnessProduct(m) => {
                crate::cc_sweep::product_spread(&m.cc_distances, m.damping, m.bounds, m.seed)
            }
            AnalysisMetric::MinStiffnessFrictionScaling(m) => {
                let k = |f| {
                    insertion::min_lateral_stiffness_n_per_m(
                        f,
                        m.clearance,
                        m.chamfer,
                        m.cc_to_tip,
                        m.angle_error_deg.to_radians(),
                        m.position_error,
                    )
                    .unwrap_or(f64::NAN)
                };
                let (f1, f2) = m.frictions;
                (k(f2) / k(f1)) / (f2 / f1)
            }
        }
    }
}

/// The Fig 5.15 grid's fraction of rising steps.
fn insertion_shape(m: &InsertionForceShapeForm) -> f64 {
    let fmax = |k: f64, l_g: f64| {
        let p = TwoPointInsertion {
            lateral_stiffness_n_per_m: k,
            rotational_stiffness_n_m_per_rad: m.rotational_stiffness,
            cc_to_tip_m: l_g,
            angle_error_rad: m.angle_error_deg.to_radians(),
            lateral_error_m: m.lateral_error,
            friction_coefficient: m.friction,
            peg_radius_m: m.peg_radius,
            hole_radius_m: m.hole_radius,
        };
        match insertion::max_insertion_force(&p, m.max_depth) {
            Ok(Some((_, f))) => f,
            _ => f64::NAN,
        }
    };
    let grid: Vec<Vec<f64>> = m
        .lateral_stiffnesses
        .iter()
        .map(|&k| m.cc_distances.iter().map(|&l| fmax(k, l)).collect())
        .collect();
    if grid.iter().flatten().any(|f| !f.is_finite()) {
        return f64::NAN;
    }
    let (nk, nl) = (grid.len(), m.cc_distances.len());
    let along_l = (0..nk).flat_map(|i| (1..nl).map(move |j| (i, j - 1, i, j)));
    let along_k = (1..nk).flat_map(|i| (0..nl).map(move |j| (i - 1, j, i, j)));
    let steps: Vec<bool> = along_l
        .chain(along_k)
        .map(|(i0, j0, i1, j1)| grid[i1][j1] > grid[i0][j0])
        .collect();
    steps.iter().filter(|&&up| up).count() as f64 / steps.len() as f64
}

/// The rows of one analysis file, evaluated.
pub fn rows(spec: &AnalysisSpec) -> Vec<ThesisRow> {
    spec.reproduces
        .iter()
        .map(|row| {
            let measured = row.metric.value();
            ThesisRow {
                figure: row.figure.clone(),
                scenario: spec.name.clone(),
                plant: spec.plant.clone(),
                quantity: row.quantity.clone(),
                thesis: row.thesis.clone(),
                measured,
                band: row.band.to_string(),
                pass: row.band.contains(measured),
                open: (!row.open.is_empty()).then(|| row.open.clone()),
            }
        })
        .collect()
}

/// Loads an analysis file; errors are located at their line and column.
pub fn load_analysis(path: &Path) -> Result<AnalysisSpec, Diagnostics> {
    load::<AnalysisSpec>(path).map(|parsed| parsed.spec)
}

/// Every `*.analysis.ron` under `dir`, sorted.
pub fn analysis_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    files_under(
        dir,
        &|p| p.to_string_lossy().ends_with(ANALYSIS_SUFFIX),
        &mut found,
    );
    found.sort();
    found
}

/// Every analysis row of the files under `dir`, in file order, or the first file that
/// does not load with its diagnostics.
pub fn library_rows(dir: &Path) -> Result<Vec<ThesisRow>, (PathBuf, Diagnostics)> {
    let mut all = Vec::new();
    for path in analysis_files(dir) {
        let spec = load_analysis(&path).map_err(|d| (path.clone(), d))?;
        all.extend(rows(&spec));
    }
    Ok(all)
}
