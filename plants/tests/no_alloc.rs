//! The control path allocates nothing: `advance` and `sense` of the integrator plant,
//! through a whole close–squeeze–lift–release cycle, under a counting allocator.

use deft_framework::{Axis, AxisVector, Command, ControlMode, Percepts, Plant};
use deft_plants::integrator::{IntegratorConfig, IntegratorPlant};

mod counting_alloc;

use counting_alloc::allocations;

#[test]
fn advance_and_sense_do_not_allocate() {
    let mut config = IntegratorConfig {
        contact_damping_n_s_per_m: 10.0,
        ..IntegratorConfig::default()
    };
    config.tool_pose_sensor.position_noise_sigma_m = 1e-4;
    let mut plant = IntegratorPlant::new(config).unwrap();
    let mut percepts = Percepts::default();
    let command = |axis: Axis, v: f64| {
        let mut velocity = AxisVector::zeros();
        velocity[axis.index()] = v;
        Command {
            velocity,
            mode: ControlMode::Velocity,
        }
    };
    let script = [
        (command(Axis::Grip, -0.01), 2_100),
        (command(Axis::Vz, -0.02), 1_000),
        (command(Axis::Grip, 0.01), 200),
    ];
    assert!(allocations() > 0, "the counter sees the plant being built");
    let before = allocations();
    let (mut t_ns, mut lifted) = (0, false);
    for (cmd, ms) in script {
        for _ in 0..ms / 10 {
            t_ns += 10_000_000;
            plant.advance(&cmd, t_ns);
            plant.sense(&mut percepts);
            std::hint::black_box(plant.ground_truth());
            lifted |= plant.is_lifting();
        }
    }
    assert_eq!(allocations() - before, 0);
    assert!(lifted, "the script exercises holding");
    assert!(!plant.is_holding() && percepts.tool.is_some());
}
