//! The joint drives' emergent effects at the tool: the friction dead band, backlash
//! on a reversal (the spread of a corrected orientation), and the servo's lag.

use deft_framework::{Axis, Plant};

use super::support::{command, ideal_drives, plant, rotation_about_tool_x, run};
use crate::zebra::ZebraZeroConfig;

/// Turns the tool about its x axis at `rate` for `forward_s`, then back at `rate` for
/// `back_s`, then rests for 0.5 s; returns (true, encoder) rotation during the
/// reversal and rest, rad.
fn reversal(config: ZebraZeroConfig, rate: f64, forward_s: f64, back_s: f64) -> (f64, f64) {
    let mut p = plant(config);
    run(&mut p, &command(Axis::Wx, rate), forward_s);
    let (true_before, measured_before) = (p.tool_in_base(), p.arm().measured_tool_in_base());
    run(&mut p, &command(Axis::Wx, -rate), back_s);
    run(&mut p, &command(Axis::Wx, 0.0), 0.5);
    (
        rotation_about_tool_x(&true_before, &p.tool_in_base()),
        rotation_about_tool_x(&measured_before, &p.arm().measured_tool_in_base()),
    )
}

#[test]
fn a_small_reversal_is_lost_in_backlash_and_friction() {
    let asked: f64 = -0.1 * 0.05;
    let (truth, encoders) = reversal(ZebraZeroConfig::default(), 0.1, 0.5, 0.05);
    let (ideal_truth, ideal_encoders) = reversal(ideal_drives(), 0.1, 0.5, 0.05);
    println!(
        "reversal asked {:.3}°: true {:.3}°, encoders {:.3}°; ideal drives: true {:.3}°, encoders {:.3}°",
        asked.to_degrees(),
        truth.to_degrees(),
        encoders.to_degrees(),
        ideal_truth.to_degrees(),
        ideal_encoders.to_degrees()
    );
    // Most of the small correction never reaches the tool.
    assert!(
        (truth - asked).abs() > 0.5 * asked.abs(),
        "{truth} vs {asked}"
    );
    // Without friction and backlash the tool does what it is told.
    assert!(
        (ideal_truth - asked).abs() < 0.05 * asked.abs(),
        "{ideal_truth}"
    );
    assert!((ideal_encoders - ideal_truth).abs() < 1e-3 * asked.abs());
}

/// Final orientation errors, degrees, of eight small corrective turns (a turn of
/// ±1.7°, then a correction of 0.2–0.8° back), under `config`.
fn corrected_errors_deg(config: impl Fn() -> ZebraZeroConfig) -> [f64; 8] {
    std::array::from_fn(|k| {
        let mut p = plant(config());
        let start = p.tool_in_base();
        let first = if k % 2 == 0 { 0.1 } else { -0.1 };
        let second = 0.02 * (1.0 + k as f64 * 0.37);
        run(&mut p, &command(Axis::Wx, first), 0.3);
        run(&mut p, &command(Axis::Wx, -first.signum() * second), 0.2);
        run(&mut p, &command(Axis::Wx, 0.0), 0.5);
        let asked = first * 0.3 - first.signum() * second * 0.2;
        (rotation_about_tool_x(&start, &p.tool_in_base()) - asked).to_degrees()
    })
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|e| e * e).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn corrected_orientations_spread_by_a_fraction_of_a_degree() {
    let real = corrected_errors_deg(ZebraZeroConfig::default);
    let ideal = corrected_errors_deg(ideal_drives);
    println!(
        "final orientation error after small corrections: rms {:.3}°, max {:.3}° ({real:.3?}); ideal drives rms {:.2e}°",
        rms(&real),
        real.iter().fold(0.0f64, |m, e| m.max(e.abs())),
        rms(&ideal)
    );
    assert!((0.05..=2.0).contains(&rms(&real)), "{real:?}");
    assert!(rms(&ideal) < 0.005, "{ideal:?}");
}

#[test]
fn a_tiny_turn_is_lost_in_the_friction_dead_band() {
    // No backlash: only the servo's torque left by a small error against the Coulomb
    // level (c / K_i, 0.31° for a wrist joint) stops the turn short.
    let no_backlash = || {
        let mut c = ZebraZeroConfig::default();
        for j in &mut c.arm.joints {
            j.backlash_rad = 0.0;
        }
        c
    };
    let turn = |config: ZebraZeroConfig| {
        let mut p = plant(config);
        let start = p.tool_in_base();
        run(&mut p, &command(Axis::Wx, 0.02), 0.1);
        run(&mut p, &command(Axis::Wx, 0.0), 1.0);
        rotation_about_tool_x(&start, &p.tool_in_base())
    };
    let asked = 0.002;
    let with_friction = turn(no_backlash());
    let without = turn(ideal_drives());
    println!(
        "a {:.3}° turn: {:.3}° with friction, {:.3}° without",
        f64::to_degrees(asked),
        with_friction.to_degrees(),
        without.to_degrees()
    );
    assert!(with_friction < 0.7 * asked, "{with_friction}");
    assert!((without - asked).abs() < 0.02 * asked, "{without}");
}

/// Time for the tool's speed along tool x to reach 63 % of a 20 mm/s step, s.
fn rise_time_s(config: ZebraZeroConfig) -> f64 {
    let mut p = plant(config);
    let step = command(Axis::Vx, 0.02);
    for i in 1..=400 {
        let until = p.time_ns() + 500_000;
        p.advance(&step, until);
        let (v, _) = p.arm().tool_twist_in_base();
        if (p.tool_in_base().rotation.inverse() * v).x > 0.632 * 0.02 {
            return i as f64 * 0.5e-3;
        }
    }
    f64::INFINITY
}

#[test]
fn the_tool_lags_a_step_by_the_servo_bandwidth() {
    let with_bandwidth = |hz: f64, ideal: bool| {
        let mut c = if ideal {
            ideal_drives()
        } else {
            ZebraZeroConfig::default()
        };
        for j in &mut c.arm.joints {
            *j = j.with_bandwidth(hz);
        }
        c
    };
    let ideal = rise_time_s(with_bandwidth(15.0, true));
    // Faster servos alone are held back by the gears' compliance (the shoulder's
    // link mode is ≈ 27 Hz); with faster servos and 30× stiffer gears (and a
    // physics step to resolve them) the lag shrinks.
    let mut stiff = with_bandwidth(60.0, true);
    for j in &mut stiff.arm.joints {
        j.gear_stiffness_nm_per_rad *= 30.0;
        j.gear_damping_nm_s *= 5.0;
    }
    stiff.physics_step_ns = 50_000;
    let fast = rise_time_s(stiff);
    let real = rise_time_s(ZebraZeroConfig::default());
    println!(
        "63 % rise of a tool velocity step: {:.1} ms (ideal drives, 15 Hz servos: \
         ≈ {:.1} Hz first-order equivalent), {:.1} ms at 60 Hz, {:.1} ms with friction and backlash",
        ideal * 1e3,
        1.0 / (2.0 * std::f64::consts::PI * ideal),
        fast * 1e3,
        real * 1e3
    );
    assert!((0.004..=0.03).contains(&ideal), "{ideal}");
    assert!(fast < 0.5 * ideal, "{fast} vs {ideal}");
    // Taking up the backlash adds a dead time.
    assert!(real > ideal, "{real} vs {ideal}");
}
