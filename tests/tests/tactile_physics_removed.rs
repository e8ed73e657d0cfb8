//! Table 3.1's array rows with the physics behind them removed: each test runs a shipped
//! §3 scenario with one part of the sensor's physics taken out (by editing the
//! scenario's plant) and shows the row's value leaves its band.

use deft_framework::Outcome;
use deft_tasks::evaluate::run;
use deft_tasks::measure::localization::{Method, Statistic, Window, error_m};

/// The array with none of its imperfections: linear (a saturation pressure far above
/// any load), drift-free, on its exact grid, read all at once, without creep.
const PERFECT_ARRAY: &str = "array: Array(air_saturation: 1.0e12, air_saturation_spread: 0.0, \
     baseline_drift: 0.0, common_baseline_drift: 0.0, gain_drift: 0.0, \
     taxel_position_error: 0.0, row_multiplexed: false, creep_fraction: 0.0), ";

/// Runs shipped scenario `file` with `edits` (text replacements) applied to it, and
/// returns each array method's (RMS, peak) error, m.
fn errors_with(file: &str, edits: &[(&str, &str)]) -> [(f64, f64); 3] {
    let mut s = deft_tests::scenario_with(file, edits);
    let report = run(&mut s, None);
    assert_eq!(report.outcome, Outcome::Succeeded, "{file}");
    let rows = report.trace.rows();
    let window = Window {
        after_s: 0.5,
        min_force_n: 0.05,
    };
    [Method::Centroid, Method::Thresholded, Method::Peak].map(|m| {
        (
            error_m(rows, m, Statistic::Rms, window),
            error_m(rows, m, Statistic::Peak, window),
        )
    })
}

/// Table 3.1, pin translation centred, all six array entries: with the pin back on the
/// grid-symmetric point (midway between four taxels, no placement spread) and a perfect
/// sensor (only its electrical noise left), every error falls below the ×2 lower band:
/// the rows' magnitudes come from the contact's grid phase and the unit's imperfections.
#[test]
fn on_the_grid_with_a_perfect_array_the_centred_translation_errors_fall_below_the_bands() {
    let e = errors_with(
        "sensing/pin_translation.scenario.ron",
        &[(
            "fixture: Pin(",
            &format!("{PERFECT_ARRAY}fixture: Pin(placement_spread: 0.0, "),
        )],
    );
    // Thesis (RMS, peak), mm: centroid 0.05 / 0.12, thresholded 0.10 / 0.17, peak 0.09 / 0.23.
    let lower = [
        (0.025e-3, 0.06e-3),
        (0.05e-3, 0.085e-3),
        (0.045e-3, 0.115e-3),
    ];
    for (k, ((rms, peak), (lo_rms, lo_peak))) in e.iter().zip(lower).enumerate() {
        println!(
            "method {k}: RMS {rms:.2e} m (band from {lo_rms:.1e}), peak {peak:.2e} m (from {lo_peak:.1e})"
        );
        assert!(*rms < lo_rms && *peak < lo_peak, "method {k}: {rms} {peak}");
    }
}

/// Table 3.1, pin rotation off centre, centroid RMS and peak: without the copper strips'
/// shear pickup (§3.2.2), the plain centroid no longer degrades under shear: its errors
/// fall below the ×2 lower bands (0.39 mm RMS, 1.47 mm peak), and it is no longer twice
/// the thresholded centroid's.
#[test]
fn without_the_strips_shear_pickup_the_off_centre_centroid_no_longer_degrades() {
    let with = errors_with("sensing/pin_rotation.scenario.ron", &[]);
    let without = errors_with(
        "sensing/pin_rotation.scenario.ron",
        &[(
            "fixture: Pin(",
            "array: Array(strip_shear_pickup: 0.0), fixture: Pin(",
        )],
    );
    println!(
        "centroid RMS {:.2e} m with the pickup, {:.2e} m without",
        with[0].0, without[0].0
    );
    assert!(without[0].0 < 0.39e-3 && without[0].1 < 1.47e-3);
    assert!(without[0].0 < 0.5 * with[0].0);
    assert!(
        without[0].0 < 2.0 * without[1].0,
        "ratio row: {:?}",
        without
    );
}

/// The array's imperfections and the placement all enter the off-centre rotation's
/// thresholded and peak-fit errors: with a perfect array on the exact placement they
/// change (removing the multiplexing, creep, drift, air gap and taxel errors is not a
/// no-op).
#[test]
fn the_imperfections_change_the_off_centre_rotation_errors() {
    let real = errors_with("sensing/pin_rotation.scenario.ron", &[]);
    let perfect = errors_with(
        "sensing/pin_rotation.scenario.ron",
        &[(
            "fixture: Pin(",
            &format!("{PERFECT_ARRAY}fixture: Pin(placement_spread: 0.0, "),
        )],
    );
    for k in 1..3 {
        println!(
            "method {k}: RMS {:.2e} m real, {:.2e} m perfect",
            real[k].0, perfect[k].0
        );
        assert!((real[k].0 - perfect[k].0).abs() > 0.01e-3);
    }
}
