//! Fault injection ([`FaultyPlant`]): each fault does to the percepts or the command
//! what its doc says, deterministically from the seed; and in the control loop, a
//! channel that goes bad is withheld from the task so no NaN reaches a command.

mod common;

use common::*;
use deft_framework::fault::{Fault, FaultAction, FaultyPlant, Window};
use deft_framework::time::Nanos;
use deft_framework::{
    Axis, AxisSet, Command, Effort, Needs, Node, Outcome, Percepts, Plant, RunConfig, Runner,
    SensorKind, Status, TickContext,
};

const PERIOD_NS: Nanos = NoisyIntegrator::CONTROL_PERIOD_NS;

/// Finger force that says the time it was sensed: `t` in seconds, N.
fn force_is_time(t: Nanos) -> f64 {
    t as f64 * 1e-9
}

fn window_ms(from: u64, until: u64) -> Window {
    Window {
        from_ns: from * MS,
        until_ns: until * MS,
    }
}

/// A faulty plant over the test integrator whose finger force is the time.
fn faulty(action: FaultAction, window: Window) -> FaultyPlant {
    let inner = NoisyIntegrator::new(0.0).with_finger_force(force_is_time);
    FaultyPlant::new(Box::new(inner), vec![Fault { window, action }])
}

/// The percepts of `ticks` control ticks with a zero command.
fn sensed(plant: &mut dyn Plant, seed: u64, ticks: usize) -> Vec<Percepts> {
    plant.reset(seed);
    let mut out = Vec::new();
    for i in 0..ticks {
        let mut p = Percepts::default();
        plant.sense(&mut p);
        out.push(p);
        plant.advance(&Command::default(), (i as Nanos + 1) * PERIOD_NS);
    }
    out
}

fn force(p: &Percepts) -> Option<(f64, Nanos, bool)> {
    p.fingers[0]
        .contact_force_n
        .map(|s| (s.value, s.sampled_ns, s.fresh))
}

#[test]
fn a_dropout_repeats_the_last_sample_before_it_with_its_old_stamp() {
    let mut plant = faulty(
        FaultAction::Dropout(SensorKind::FingerForce),
        window_ms(50, 100),
    );
    let p = sensed(&mut plant, 1, 15);
    assert_eq!(force(&p[4]), Some((0.04, 40 * MS, true)));
    for tick in &p[5..10] {
        assert_eq!(force(tick), Some((0.04, 40 * MS, false)));
    }
    assert_eq!(force(&p[10]), Some((0.1, 100 * MS, true)));
}

#[test]
fn a_stuck_sensor_keeps_its_value_with_fresh_stamps() {
    let mut plant = faulty(
        FaultAction::Stuck(SensorKind::FingerForce),
        window_ms(50, 100),
    );
    let p = sensed(&mut plant, 1, 12);
    for (i, tick) in p.iter().enumerate().take(10).skip(5) {
        assert_eq!(force(tick), Some((0.04, i as Nanos * PERIOD_NS, true)));
    }
    assert_eq!(force(&p[10]).map(|f| f.0), Some(0.1));
}

#[test]
fn extra_latency_delivers_each_sample_later_with_its_true_stamp() {
    let action = FaultAction::Latency {
        sensor: SensorKind::FingerForce,
        extra_ns: 30 * MS,
    };
    let mut plant = faulty(action, Window::ALWAYS);
    let p = sensed(&mut plant, 1, 10);
    for tick in &p[..3] {
        assert_eq!(
            force(tick),
            None,
            "nothing was sensed 30 ms before the start"
        );
    }
    for (i, tick) in p.iter().enumerate().skip(3) {
        let sampled_ns = (i as Nanos - 3) * PERIOD_NS;
        assert_eq!(
            force(tick),
            Some((force_is_time(sampled_ns), sampled_ns, true))
        );
    }
    // The other channels are on time.
    assert_eq!(p[5].wrist.map(|w| w.sampled_ns), Some(50 * MS));
}

#[test]
fn spikes_add_their_size_and_are_the_same_for_the_same_seed() {
    let action = FaultAction::Spikes {
        sensor: SensorKind::FingerForce,
        size: 1.0,
        probability: 0.5,
    };
    let mut plant = faulty(action, Window::ALWAYS);
    let a = sensed(&mut plant, 7, 200);
    let b = sensed(&mut plant, 7, 200);
    let c = sensed(&mut plant, 8, 200);
    assert_eq!(a, b, "the same seed gives the same spikes");
    assert_ne!(a, c, "another seed gives others");
    let mut spiked = 0;
    for (i, tick) in a.iter().enumerate() {
        let truth = force_is_time(i as Nanos * PERIOD_NS);
        let off = (force(tick).unwrap().0 - truth).abs();
        assert!(
            off < 1e-12 || (off - 1.0).abs() < 1e-12,
            "tick {i}: off by {off}"
        );
        spiked += usize::from(off > 0.5);
    }
    // Each of the two fingers' 200 samples spiked with probability 0.5: finger 0 has
    // about 100 (binomial sd 7).
    assert!((70..130).contains(&spiked), "{spiked} spikes");
}

#[test]
fn added_noise_has_the_asked_for_standard_deviation() {
    let action = FaultAction::Noise {
        sensor: SensorKind::FingerForce,
        sd: 0.2,
    };
    let mut plant = faulty(action, Window::ALWAYS);
    let p = sensed(&mut plant, 3, 4000);
    let errors: Vec<f64> = p
        .iter()
        .enumerate()
        .map(|(i, tick)| force(tick).unwrap().0 - force_is_time(i as Nanos * PERIOD_NS))
        .collect();
    let n = errors.len() as f64;
    let mean = errors.iter().sum::<f64>() / n;
    let sd = (errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n).sqrt();
    assert!(mean.abs() < 0.015, "mean {mean}");
    assert!((sd - 0.2).abs() < 0.01, "sd {sd}");
}

#[test]
fn a_dead_axis_carries_out_nothing_and_a_saturated_one_is_clamped() {
    let run = |action: FaultAction| {
        let inner = NoisyIntegrator::new(0.0);
        let mut plant = FaultyPlant::new(
            Box::new(inner),
            vec![Fault {
                window: Window::ALWAYS,
                action,
            }],
        );
        let mut node = MoveTo {
            target_m: 1.0,
            gain: 10.0,
            tolerance_m: 1e-3,
        };
        let config = RunConfig {
            duration_ns: 500 * MS,
            seed: 1,
        };
        let (_, trace) = Runner::new(&mut plant, &mut node, config).run();
        let last = trace.rows().last().unwrap();
        last.truth.object_pose_in_base.unwrap().translation.x
    };
    assert_eq!(run(FaultAction::DeadAxis(Axis::Vx)), 0.0);
    let clamped = run(FaultAction::SaturatedAxis {
        axis: Axis::Vx,
        limit: 0.01,
    });
    // 0.49 s of commands applied at most 0.01 m/s.
    assert!(clamped > 0.0 && clamped <= 0.01 * 0.49 + 1e-12, "{clamped}");
}

/// Pushes `vx` equal to the finger force it senses, and counts the ticks it had one.
struct ForceFollower {
    sensed: usize,
}

impl Node for ForceFollower {
    fn name(&self) -> &'static str {
        "ForceFollower"
    }
    fn needs(&self) -> Needs {
        Needs::new(AxisSet::of(&[Axis::Vx]), &[SensorKind::FingerForce])
    }
    fn start(&mut self, _: &TickContext) {}
    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        // No force: hold still (as deft's primitives do).
        let f = ctx.percepts.fingers[0]
            .contact_force_n
            .map_or(0.0, |s| s.value);
        self.sensed += usize::from(ctx.percepts.fingers[0].contact_force_n.is_some());
        effort.push_axis(Axis::Vx, f);
        Status::Running
    }
    fn halt(&mut self, _: &TickContext) {}
}

#[test]
fn nan_samples_are_withheld_from_the_task_so_no_nan_reaches_a_command() {
    let action = FaultAction::NanSamples {
        sensor: SensorKind::FingerForce,
        probability: 0.5,
    };
    let mut plant = faulty(action, window_ms(200, 400));
    let mut node = ForceFollower { sensed: 0 };
    let config = RunConfig {
        duration_ns: 600 * MS,
        seed: 1,
    };
    let (outcome, trace) = Runner::new(&mut plant, &mut node, config).run();
    assert_eq!(outcome, Outcome::TimedOut);
    // The trace keeps what the plant delivered: NaNs in the window (each finger's
    // sample NaN with probability 0.5, so 3 ticks in 4 have one) ...
    let nan_ticks = trace
        .rows()
        .iter()
        .filter(|r| {
            (r.percepts.fingers.iter()).any(|f| f.contact_force_n.is_some_and(|s| s.value.is_nan()))
        })
        .count();
    assert!((10..20).contains(&nan_ticks), "{nan_ticks} NaN ticks of 20");
    // ... the task got none of them (the channel is withheld whole), and every
    // command was finite.
    assert_eq!(node.sensed, trace.rows().len() - nan_ticks);
    assert!(
        trace
            .rows()
            .iter()
            .all(|r| r.command.iter().all(|v| v.is_finite()))
    );
}

#[test]
fn a_channel_that_stops_updating_is_withheld_after_its_max_age() {
    let mut plant = faulty(
        FaultAction::Dropout(SensorKind::FingerForce),
        window_ms(100, 1000),
    );
    let mut node = ForceFollower { sensed: 0 };
    let config = RunConfig {
        duration_ns: 300 * MS,
        seed: 1,
    };
    let (_, trace) = Runner::new(&mut plant, &mut node, config).run();
    // The last sample is taken at 90 ms; the max age is latency 0 + 4 periods of 10 ms
    // + a 10 ms control period = 50 ms: the task has it through 140 ms, then nothing.
    assert_eq!(node.sensed, 15);
    assert_eq!(trace.rows().len(), 30);
}

#[test]
fn a_fault_on_what_the_plant_lacks_is_refused_with_the_reason() {
    let plant = NoisyIntegrator::new(0.0);
    let check = |action| {
        Fault {
            window: Window::ALWAYS,
            action,
        }
        .check(&plant)
    };
    let err = check(FaultAction::Dropout(SensorKind::TactileArray)).unwrap_err();
    assert!(err.contains("no TactileArray sensor"), "{err}");
    let err = check(FaultAction::DeadAxis(Axis::Grip)).unwrap_err();
    assert!(err.contains("does not actuate `grip`"), "{err}");
    let err = check(FaultAction::Disturbance(nalgebra::Vector3::x())).unwrap_err();
    assert!(err.contains("takes no disturbance"), "{err}");
    assert_eq!(check(FaultAction::DeadAxis(Axis::Vx)), Ok(()));
    // The delay line holds 4096 control periods (10 ms here): 40.96 s, not more.
    let latency = |s: u64| FaultAction::Latency {
        sensor: SensorKind::FingerForce,
        extra_ns: s * 10 * MS,
    };
    assert_eq!(check(latency(4096)), Ok(()));
    let err = check(latency(4097)).unwrap_err();
    assert!(err.contains("more than 4096 control periods"), "{err}");
}
