//! The Zebra-Zero's control path allocates nothing: `advance`, `sense` and
//! `ground_truth` through moves, a grip and force-float, under a counting allocator.

use nalgebra::Vector3;

use deft_framework::{Axis, AxisSet, AxisVector, Command, ControlMode, Percepts, Plant};
use deft_plants::zebra::interface::TipLoad;
use deft_plants::zebra::{ZebraZeroConfig, ZebraZeroPlant};

mod counting_alloc;

use counting_alloc::allocations;

#[test]
fn zebra_advance_and_sense_do_not_allocate() {
    let mut plant = ZebraZeroPlant::new(ZebraZeroConfig::default()).unwrap();
    let push = TipLoad {
        force_on_tip_n: Vector3::new(0.0, 0.5, 0.0),
        ..TipLoad::default()
    };
    plant.set_applied_loads([push; 2]);
    let mut percepts = Percepts::default();
    let mut velocity = AxisVector::zeros();
    velocity[Axis::Vx.index()] = 0.01;
    velocity[Axis::Wx.index()] = 0.05;
    velocity[Axis::Grip.index()] = -0.005;
    let script = [
        Command {
            velocity,
            mode: ControlMode::Velocity,
        },
        Command {
            velocity,
            mode: ControlMode::ForceFloat {
                axes: AxisSet::TRANSLATION,
            },
        },
    ];
    assert!(allocations() > 0, "the counter sees the plant being built");
    let before = allocations();
    let mut t_ns = 0;
    for command in &script {
        for _ in 0..50 {
            t_ns += 10_000_000;
            plant.advance(command, t_ns);
            plant.sense(&mut percepts);
            std::hint::black_box(plant.ground_truth());
        }
    }
    assert_eq!(allocations() - before, 0);
    assert!(percepts.tool.is_some() && percepts.wrist.is_some());
}
