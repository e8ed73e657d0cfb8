//! §2.3.1, Fig 2.6: the lumped finger model's parameters, resonances and slopes, held to
//! NUMBERS.md §2 (exact parameters; resonances ±2 % of the formulas; slopes ±1 dB/oct).

use deft_primitives::analysis::transient::{
    LumpedFingerParams, accelerometer_resonance_hz, filtered_stress_rate_gain, force_resonance_hz,
    force_sensor_gain, peak_frequency_hz, skin_accelerometer_gain, slope_db_per_octave,
    stress_rate_gain,
};

#[test]
fn the_thesis_parameters_give_its_resonances() {
    let p = LumpedFingerParams::default();
    assert_eq!(
        (p.k1_n_per_m, p.kf_n_per_m, p.ka_n_per_m, p.ma_kg, p.mf_kg),
        (720_000.0, 1100.0, 2000.0, 0.0005, 0.028)
    );
    let tau = std::f64::consts::TAU;
    let accel = accelerometer_resonance_hz(&p);
    assert!(
        (accel / ((2000.0f64 / 0.0005).sqrt() / tau) - 1.0).abs() < 0.02,
        "{accel} Hz"
    );
    assert!((accel - 318.0).abs() < 0.02 * 318.0);
    let force = force_resonance_hz(&p);
    assert!(
        (force / ((721_100.0f64 / 0.028).sqrt() / tau) - 1.0).abs() < 0.02,
        "{force} Hz"
    );
    assert!((force - 800.0).abs() < 0.02 * 808.0, "≈ 800 Hz: {force}");
}

#[test]
fn the_slopes_of_fig_2_6() {
    let p = LumpedFingerParams::default();
    let within = |measured: f64, expected: f64| (measured - expected).abs() <= 1.0;
    let force = slope_db_per_octave(|hz| force_sensor_gain(&p, hz), 5000.0);
    assert!(within(force, -12.0), "force above resonance {force} dB/oct");
    let accel = slope_db_per_octave(|hz| skin_accelerometer_gain(&p, hz), 20.0);
    assert!(
        within(accel, 12.0),
        "accelerometer below resonance {accel} dB/oct"
    );
    for hz in [10.0, 100.0, 5000.0] {
        let stress = slope_db_per_octave(|f| stress_rate_gain(&p, f), hz);
        assert!(
            within(stress, 6.0),
            "stress rate at {hz} Hz: {stress} dB/oct"
        );
    }
    // With the 2-pole 30 Hz low pass the stress-rate gain has a maximum near 30 Hz.
    let peak = peak_frequency_hz(|hz| filtered_stress_rate_gain(&p, hz, 30.0), 1.0, 1000.0);
    assert!(
        (peak / 30.0 - 1.0).abs() < 0.05,
        "filtered stress-rate peak at {peak} Hz"
    );
    let below = slope_db_per_octave(|hz| filtered_stress_rate_gain(&p, hz, 30.0), 2.0);
    let above = slope_db_per_octave(|hz| filtered_stress_rate_gain(&p, hz, 30.0), 300.0);
    assert!(
        below > 5.0 && above < -5.0,
        "rises ({below}) then falls ({above})"
    );
}

/// §3.3.1, Fig 3.6: the ICS error propagation (eq 3.8) for the thesis's case — contact
/// at θ = 0, force at ψ = 30°, r = 15.7 mm — with ±20 % errors on each parameter gives
/// errors of a few millimetres along the surface, and ICS itself is exact without error.
#[test]
fn fig_3_6_ics_errors_are_a_few_millimetres_for_twenty_percent_parameter_errors() {
    use deft_plants::sensors::fingertip_ft::point_contact_wrench;
    use deft_primitives::perception::ics::{ics_contact, ics_error_bound};
    let r = 0.0157;
    let psi = 30f64.to_radians();
    let force = 2.0;
    // The force the object applies, pointing into the fingertip.
    let w = point_contact_wrench(r, 0.0, (-force * psi.cos(), -force * psi.sin()));
    let exact = ics_contact(&w, r, 0.1).expect("a valid contact");
    assert!(exact.theta_rad.abs() < 1e-12, "θ = {}", exact.theta_rad);
    let twenty = |x: f64| 0.2 * x.abs();
    let d_theta = ics_error_bound(
        w.fx_n,
        w.fy_n,
        w.m_nm,
        r,
        twenty(w.fx_n),
        twenty(w.fy_n),
        twenty(w.m_nm),
        twenty(r),
    );
    let along_surface_mm = d_theta * r * 1e3;
    assert!(
        (1.0..6.0).contains(&along_surface_mm),
        "{along_surface_mm} mm"
    );
}
