//! The safety layer in the control loop: commands clamped to the plant's declared
//! command limits, a plant's default limits applied without a scenario, and a force
//! limit stopping the run on the tick it is sensed while an unloaded wrist under tight
//! wrist limits does not (the shipped plants have no wrist sensor; the wrist limits'
//! crossings are unit-tested in `safety::monitor`).

mod common;

use common::*;
use deft_framework::{FailReason, Limit, Outcome, RunConfig, Runner, SafetyLimits};

fn far_move() -> MoveTo {
    MoveTo {
        target_m: 10.0,
        gain: 100.0,
        tolerance_m: 1e-3,
    }
}

#[test]
fn commands_are_clamped_to_the_plants_declared_command_limits() {
    let mut plant = NoisyIntegrator::new(0.0).with_max_vx(0.1);
    let config = RunConfig {
        duration_ns: 1_000 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut far_move(), config).run();
    assert_eq!(outcome, Outcome::TimedOut);
    // The gain asks for up to 1000 m/s; every command sent is at most 0.1 m/s, and the
    // tool moved accordingly (one second, less the unapplied last tick).
    let fastest = trace
        .rows()
        .iter()
        .map(|r| r.command[0].abs())
        .fold(0.0, f64::max);
    assert_eq!(fastest, 0.1);
    assert!((plant.x() - 0.099).abs() < 1e-9, "{}", plant.x());
}

#[test]
fn the_plants_default_limits_hold_without_a_scenario() {
    let limits = SafetyLimits {
        tool_speed_m_s: Some(0.5),
        ..SafetyLimits::default()
    };
    let mut plant = NoisyIntegrator::new(0.0)
        .with_max_vx(1.0)
        .with_safety(limits);
    let config = RunConfig {
        duration_ns: 1_000 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut far_move(), config).run();
    let Outcome::Failed(FailReason::Safety(stop)) = outcome else {
        panic!("expected a safety stop, got {outcome}");
    };
    assert_eq!((stop.limit, stop.max), (Limit::ToolSpeed, 0.5));
    // The first speed estimate (1 m/s, from the samples at 0 and 10 ms) stops it on
    // the second tick, before its command is applied.
    assert_eq!(trace.rows().len(), 2);
    assert!((stop.value - 1.0).abs() < 1e-9, "{stop}");
}

#[test]
fn a_finger_force_past_its_limit_stops_the_run_on_the_tick_it_is_sensed() {
    // The plant's fingers sense a force rising 1 N/s; its wrist senses zero wrench, so
    // a wrist limit alone never trips while a finger limit does at 0.5 s.
    let mut plant = NoisyIntegrator::new(0.0)
        .with_max_vx(0.001)
        .with_finger_force(|t| t as f64 * 1e-9);
    let limits = SafetyLimits {
        wrist_force_n: Some(1e-3),
        wrist_torque_nm: Some(1e-3),
        contact_force_n: Some(0.5),
        ..SafetyLimits::default()
    };
    let config = RunConfig {
        duration_ns: 2_000 * MS,
        seed: 1,
    };
    let root = &mut far_move();
    let (outcome, trace) = Runner::with_limits(&mut plant, root, config, limits).run();
    let Outcome::Failed(FailReason::Safety(stop)) = outcome else {
        panic!("expected a safety stop, got {outcome}");
    };
    assert!(matches!(stop.limit, Limit::ContactForce(_)), "{stop}");
    // Sensed every 10 ms with no latency: stopped at the first tick past 0.5 N.
    assert_eq!(stop.time_ns, 510 * MS, "{stop}");
    assert_eq!(trace.rows().last().unwrap().time_ns, 510 * MS);
}
