//! The planar hand's fingers, measured with criterion (target: well under 0.5 µs a
//! physics step).
//!
//! * `hand_finger/step_velocity`: [`Hand::step`] at a 0.2 ms physics step under the
//!   fingertip velocity servo, the 500 Hz servo falling due every tenth call: the average
//!   cost of a physics step.
//! * `hand_finger/step_object_stiffness`: the same under Cartesian object stiffness
//!   control (the 4×4 grasp solve on servo ticks).
//! * `hand_finger/step_servo_tick`: a step on which the servo ticks, every call.
//! * `hand_finger/step_no_tick`: a step between ticks (integration only).
//!
//! Before measuring, the bench counts heap allocations made by `step` over a simulated
//! second in each mode (they must be none) and prints the count.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use deft_framework::{Axis, AxisVector, Command, ControlMode, GraspModel, ObjectStiffness};
use deft_plants::hand::finger::{Hand, HandConfig};
use deft_plants::hand::tip::TipLoad;
use nalgebra::{Vector2, Vector3};

#[path = "../tests/counting_alloc/mod.rs"]
mod counting_alloc;

use counting_alloc::allocations;

const DT_NS: u64 = 200_000;
const DT_S: f64 = 2e-4;

fn hand() -> Hand {
    let mut hand = Hand::new(&HandConfig::default(), [0.0157; 2]);
    hand.reset([Vector2::new(0.11, 0.0257), Vector2::new(0.11, -0.0257)], 1)
        .expect("reachable");
    hand
}

fn velocity() -> Command {
    let mut velocity = AxisVector::zeros();
    velocity[Axis::Vx.index()] = 0.002;
    velocity[Axis::Grip.index()] = -0.001;
    Command {
        velocity,
        mode: ControlMode::Velocity,
    }
}

fn object_stiffness() -> Command {
    let mut velocity = AxisVector::zeros();
    velocity[Axis::Wz.index()] = 0.05;
    Command {
        velocity,
        mode: ControlMode::ObjectStiffness(ObjectStiffness {
            stiffness: Vector3::new(400.0, 400.0, 0.5),
            damping: Vector3::new(3.0, 3.0, 0.005),
            centre_of_compliance_m: Vector2::new(0.02, 0.0),
            grasp_force_n: 1.0,
            object_weight_n: 0.2,
            grasp_model: GraspModel {
                contact_angle_rad: [0.05, 0.04],
            },
        }),
    }
}

/// A squeeze on both tips, as a grasped object would give.
fn loads() -> [TipLoad; 2] {
    [
        TipLoad {
            force_on_tip_n: Vector2::new(-0.1, 1.0),
            contact: None,
        },
        TipLoad {
            force_on_tip_n: Vector2::new(-0.1, -1.0),
            contact: None,
        },
    ]
}

fn count_allocations(command: &Command) -> usize {
    let mut hand = hand();
    let loads = loads();
    let before = allocations();
    for k in 0..5000u64 {
        hand.step(k * DT_NS, DT_S, command, &loads);
        black_box(hand.tips());
        black_box(hand.measured_tips());
        black_box(hand.commanded_tip_forces_n());
    }
    allocations() - before
}

fn hand_finger(c: &mut Criterion) {
    for (name, command) in [
        ("velocity", velocity()),
        ("object_stiffness", object_stiffness()),
    ] {
        println!(
            "hand_finger: heap allocations in one simulated second of {name} steps: {}",
            count_allocations(&command)
        );
    }
    let loads = loads();
    let mut group = c.benchmark_group("hand_finger");
    for (name, command) in [
        ("step_velocity", velocity()),
        ("step_object_stiffness", object_stiffness()),
    ] {
        let mut h = hand();
        let mut now = 0;
        group.bench_function(name, |b| {
            b.iter(|| {
                h.step(now, DT_S, black_box(&command), black_box(&loads));
                now += DT_NS;
            })
        });
    }
    let command = object_stiffness();
    let mut h = hand();
    let mut now = 0;
    group.bench_function("step_servo_tick", |b| {
        b.iter(|| {
            h.step(now, DT_S, black_box(&command), black_box(&loads));
            now += 2_000_000;
        })
    });
    let mut h = hand();
    h.step(0, DT_S, &command, &loads);
    let mut now = 0;
    group.bench_function("step_no_tick", |b| {
        b.iter(|| {
            // Stay within the first servo period: never due.
            now = (now + 1) % 1_999_999 + 1;
            h.step(now, DT_S, black_box(&command), black_box(&loads));
        })
    });
    group.finish();
}

criterion_group!(benches, hand_finger);
criterion_main!(benches);
