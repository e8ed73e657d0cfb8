//! The screw gripper against a test spring: the overshoot of a stop from the motor's
//! inertia, self-locking, the stall force, the speed limit.

use crate::zebra::gripper::{GripperConfig, ScrewGripper};

const DT_S: f64 = 0.0005;
/// The host decides once per 10 ms control period.
const STEPS_PER_TICK: usize = 20;
/// Where the test spring is touched (opening), m, and its stiffness in the opening
/// coordinate (the jaw force per metre of squeeze), N/m.
const TOUCH_M: f64 = 0.03;
const SPRING_N_PER_M: f64 = 5000.0;

fn spring_force_n(opening_m: f64) -> f64 {
    (SPRING_N_PER_M * (TOUCH_M - opening_m)).max(0.0)
}

fn step(g: &mut ScrewGripper, c: &GripperConfig, rate_m_s: f64) {
    let q = spring_force_n(g.opening_m);
    g.step(c, rate_m_s, q, DT_S);
}

/// Closes at `rate_m_s` (< 0) from just outside the spring until the host sees
/// `stop_n`, then commands 0 for 0.5 s: (force seen at the stop, final force, jaw
/// travel after the stop, m).
fn close_and_stop(c: &GripperConfig, rate_m_s: f64, stop_n: f64) -> (f64, f64, f64) {
    let mut g = ScrewGripper::at_rest(c, TOUCH_M + 0.001);
    for _ in 0..2000 {
        if spring_force_n(g.opening_m) >= stop_n {
            break;
        }
        for _ in 0..STEPS_PER_TICK {
            step(&mut g, c, rate_m_s);
        }
    }
    let (seen, at_stop) = (spring_force_n(g.opening_m), g.opening_m);
    for _ in 0..1000 {
        step(&mut g, c, 0.0);
    }
    (seen, spring_force_n(g.opening_m), at_stop - g.opening_m)
}

#[test]
fn the_rotor_carries_the_jaws_on_after_a_stop() {
    let c = GripperConfig::default();
    let (seen, last, travel) = close_and_stop(&c, -0.004, 2.0);
    println!(
        "gripper stop at {seen:.3} N: final {last:.3} N, travel after stop {:.1} µm",
        travel * 1e6
    );
    assert!(travel > 20e-6, "the rotor's momentum carries on: {travel}");
    assert!(last > seen + 0.1, "the force overshoots: {seen} → {last}");
    // Without the rotor's inertia the jaws stop where they were told to.
    let light = GripperConfig {
        motor_inertia_kg_m2: 1e-12,
        ..c
    };
    let (seen, last, travel) = close_and_stop(&light, -0.004, 2.0);
    assert!(travel.abs() < 0.5e-6, "{travel}");
    assert!((last - seen).abs() < 0.005, "{seen} → {last}");
    // A heavier rotor overshoots further.
    let heavy = GripperConfig {
        motor_inertia_kg_m2: 2.0 * c.motor_inertia_kg_m2,
        ..c
    };
    let (_, _, heavy_travel) = close_and_stop(&heavy, -0.004, 2.0);
    assert!(heavy_travel > 1.3 * close_and_stop(&c, -0.004, 2.0).2);
}

#[test]
fn the_self_locking_screw_holds_the_squeeze() {
    let c = GripperConfig::default();
    let mut g = ScrewGripper::at_rest(&c, TOUCH_M);
    while spring_force_n(g.opening_m) < 10.0 {
        step(&mut g, &c, -0.01);
    }
    // Let the rotor stop, then hold with no command for 2 s.
    for _ in 0..200 {
        step(&mut g, &c, 0.0);
    }
    let held = g.opening_m;
    for _ in 0..4000 {
        step(&mut g, &c, 0.0);
    }
    assert_eq!(g.opening_m, held, "a jaw force never turns the motor");
    // A back-drivable screw (efficiency above 0.5) lets the spring push the jaws open.
    let loose = GripperConfig {
        efficiency: 0.9,
        coulomb_friction_nm: 0.0,
        ..c
    };
    let before = spring_force_n(g.opening_m);
    for _ in 0..4000 {
        step(&mut g, &loose, 0.0);
    }
    // (slowly: the velocity servo, asked for zero, resists the motion it sees)
    assert!(spring_force_n(g.opening_m) < before - 0.5, "{before}");
}

#[test]
fn the_motor_stalls_at_its_torque_limit() {
    let c = GripperConfig::default();
    let mut g = ScrewGripper::at_rest(&c, TOUCH_M);
    for _ in 0..20_000 {
        step(&mut g, &c, -c.max_speed_m_s);
    }
    let stall = spring_force_n(g.opening_m);
    let expected = c.max_grip_force_n();
    println!("stall force {stall:.2} N (torque-limit force {expected:.2} N)");
    assert!((15.0..=30.0).contains(&expected));
    // The rotor arrives at full speed with its momentum: the squeeze ends well above
    // the torque limit's, and the self-locking screw keeps it.
    assert!(
        stall >= expected && stall < 2.5 * expected,
        "{stall} vs {expected}"
    );
    assert!(g.motor_rad_s == 0.0);
    // Without the rotor's inertia it stalls exactly there.
    let light = GripperConfig {
        motor_inertia_kg_m2: 1e-12,
        ..c
    };
    let mut g = ScrewGripper::at_rest(&light, TOUCH_M);
    for _ in 0..20_000 {
        step(&mut g, &light, -light.max_speed_m_s);
    }
    let stall = spring_force_n(g.opening_m);
    assert!(
        (stall - expected).abs() < 0.01 * expected,
        "{stall} vs {expected}"
    );
}

#[test]
fn the_jaws_open_no_faster_than_the_speed_limit() {
    let c = GripperConfig::default();
    let mut g = ScrewGripper::at_rest(&c, 0.04);
    for _ in 0..600 {
        g.step(&c, 1.0, 0.0, DT_S);
    }
    let rate = g.opening_rate_m_s(&c);
    // Within the droop the no-load friction leaves a proportional servo (0.6 %).
    assert!(
        (rate - c.max_speed_m_s).abs() < 0.01 * c.max_speed_m_s,
        "{rate}"
    );
    for _ in 0..20_000 {
        g.step(&c, 1.0, 0.0, DT_S);
    }
    assert_eq!(g.opening_m, c.max_opening_m);
}
