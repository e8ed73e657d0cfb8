//! Physics and sensor tests of the integrator plant, through its `Plant` interface.

use approx::assert_relative_eq;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use deft_framework::{
    Axis, AxisSet, AxisVector, Command, ControlMode, Effort, GroundTruth, Needs, Node, Outcome,
    Percepts, Plant, RunConfig, Runner, SensorKind, Status, TickContext,
};
use deft_plants::integrator::{IntegratorConfig, IntegratorPlant};

const MS: u64 = 1_000_000;

fn velocity(axes: &[(Axis, f64)]) -> Command {
    let mut v = AxisVector::zeros();
    for &(axis, value) in axes {
        v[axis.index()] = value;
    }
    Command {
        velocity: v,
        mode: ControlMode::Velocity,
    }
}

/// A plant with no box, starting at the base origin.
fn free_plant(edit: impl FnOnce(&mut IntegratorConfig)) -> IntegratorPlant {
    let mut config = IntegratorConfig {
        initial_tool_pose_in_base: Isometry3::identity(),
        object: None,
        ..IntegratorConfig::default()
    };
    edit(&mut config);
    IntegratorPlant::new(config).unwrap()
}

/// Advances in control periods until `t_ns` under `command`.
fn run_until(plant: &mut IntegratorPlant, command: &Command, t_ns: u64) {
    let period = plant.spec().control_period_ns;
    while plant.time_ns() < t_ns {
        let next = (plant.time_ns() + period).min(t_ns);
        plant.advance(command, next);
    }
}

#[test]
fn spec_declares_the_integrator() {
    let plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let spec = plant.spec();
    assert_eq!(spec.name, "Integrator");
    assert_eq!(spec.actuated, AxisSet::ALL);
    assert_eq!(
        (spec.physics_step_ns, spec.control_period_ns),
        (MS, 10 * MS)
    );
    let kinds: Vec<_> = spec.sensors.iter().map(|s| s.kind).collect();
    assert_eq!(kinds, [SensorKind::ToolPose, SensorKind::FingerForce]);
    assert_eq!(spec.sensors[1].rate.period_ns, 10 * MS);
    assert_eq!(spec.sensors[1].rate.latency_ns, 5 * MS);
    let needs = Needs::new(AxisSet::ALL, &[SensorKind::FingerForce]);
    assert_eq!(spec.missing(needs), Needs::NONE);
}

#[test]
fn pure_integration_moves_exactly_v_t_in_the_tool_frame() {
    // Tool pointing down: tool y is −base y, tool z is −base z.
    let mut plant = free_plant(|c| {
        c.initial_tool_pose_in_base = IntegratorConfig::default().initial_tool_pose_in_base;
    });
    let p0 = plant.tool_pose_in_base().translation.vector;
    let cmd = velocity(&[(Axis::Vx, 0.1), (Axis::Vy, 0.05), (Axis::Vz, 0.02)]);
    run_until(&mut plant, &cmd, 1_500 * MS);
    let moved = plant.tool_pose_in_base().translation.vector - p0;
    assert_relative_eq!(moved, Vector3::new(0.15, -0.075, -0.03), epsilon = 1e-12);
    // Odd end times are reached exactly, with a short last step.
    plant.advance(&cmd, 1_500 * MS + 333);
    assert_eq!(plant.time_ns(), 1_500 * MS + 333);
}

#[test]
fn lag_reaches_63_percent_after_one_time_constant() {
    let tau_s = 0.1;
    let mut plant = free_plant(|c| {
        c.lag_time_constant_s[Axis::Vx.index()] = tau_s;
        c.lag_time_constant_s[Axis::Grip.index()] = tau_s;
    });
    let cmd = velocity(&[(Axis::Vx, 0.1), (Axis::Vy, 0.1), (Axis::Grip, 0.01)]);
    run_until(&mut plant, &cmd, 100 * MS);
    let v = plant.tool_velocity();
    let expected = 1.0 - (-1.0f64).exp(); // 0.632
    assert!(
        (v[Axis::Vx.index()] / 0.1 - expected).abs() < 0.01,
        "vx {}",
        v[0]
    );
    assert!((v[Axis::Grip.index()] / 0.01 - expected).abs() < 0.01);
    // An axis without lag follows at once.
    assert_eq!(v[Axis::Vy.index()], 0.1);
    run_until(&mut plant, &cmd, 500 * MS);
    let v = plant.tool_velocity();
    assert!((v[Axis::Vx.index()] / 0.1 - (1.0 - (-5.0f64).exp())).abs() < 0.01);
}

#[test]
fn limits_clamp_speed_norms_and_grip_rate() {
    let mut plant = free_plant(|_| {});
    let cmd = velocity(&[
        (Axis::Vx, 1.0),
        (Axis::Vy, 1.0),
        (Axis::Wz, 5.0),
        (Axis::Grip, -1.0),
    ]);
    run_until(&mut plant, &cmd, 100 * MS);
    let v = plant.tool_velocity();
    let c = plant.config();
    let linear = v.fixed_rows::<3>(0).norm();
    assert_relative_eq!(linear, c.max_linear_speed_m_s, epsilon = 1e-12);
    assert_relative_eq!(v[Axis::Vx.index()], v[Axis::Vy.index()], epsilon = 1e-15);
    assert_relative_eq!(
        v[Axis::Wz.index()],
        c.max_angular_speed_rad_s,
        epsilon = 1e-12
    );
    assert_relative_eq!(
        v[Axis::Grip.index()],
        -c.max_grip_speed_m_s,
        epsilon = 1e-15
    );
    assert_relative_eq!(plant.opening_m(), 0.06 - 0.05 * 0.1, epsilon = 1e-12);
}

#[test]
fn rotation_about_tool_z_by_omega_t() {
    let start = Isometry3::from_parts(
        Vector3::new(0.1, 0.2, 0.3).into(),
        UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0),
    );
    let mut plant = free_plant(|c| c.initial_tool_pose_in_base = start);
    run_until(&mut plant, &velocity(&[(Axis::Wz, 0.5)]), 2_000 * MS);
    let pose = plant.tool_pose_in_base();
    // Body-fixed rotation: R = R0 · Rz(ω t); the origin does not move.
    let expected = start.rotation * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
    assert_relative_eq!(pose.rotation, expected, epsilon = 1e-12);
    assert_relative_eq!(
        pose.translation.vector,
        start.translation.vector,
        epsilon = 1e-15
    );
}

/// Default plant (jaws straddling the box), closed to `opening_m` in 1 ms physics steps.
fn squeezed(opening_m: f64) -> IntegratorPlant {
    let mut plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let close = velocity(&[(Axis::Grip, -0.01)]);
    while plant.opening_m() > opening_m + 1e-12 {
        let to_go_s = (plant.opening_m() - opening_m) / 0.01;
        let step_ns = ((to_go_s * 1e9).round() as u64).clamp(1, 10 * MS);
        let t = plant.time_ns();
        plant.advance(&close, t + step_ns);
    }
    plant
}

const K_N_PER_M: f64 = 5000.0;
const BOX_WIDTH_M: f64 = 0.04;
const WEIGHT_N: f64 = 0.1 * 9.81;

#[test]
fn closing_on_a_centred_box_gives_equal_forces_of_k_times_overlap() {
    let opening = 0.0398;
    let plant = squeezed(opening);
    let depth = (BOX_WIDTH_M - plant.opening_m()) / 2.0;
    assert_relative_eq!(depth, 1e-4, epsilon = 1e-10);
    let truth = plant.ground_truth();
    let [f0, f1] = truth.contact_force_n;
    assert_relative_eq!(f0, K_N_PER_M * depth, max_relative = 1e-9);
    assert_relative_eq!(f0, f1, max_relative = 1e-12);
    // The squeeze is internal: no net force or torque on the box.
    assert!(
        truth.force_on_object_n.norm() < 1e-9,
        "{}",
        truth.force_on_object_n
    );
    assert!(
        truth.torque_on_object_nm.norm() < 1e-12,
        "{}",
        truth.torque_on_object_nm
    );
    // 2 × 0.5 N × μ 0.5 = 0.5 N < 0.981 N: not held.
    assert!(!plant.is_holding());
}

#[test]
fn open_jaws_sense_nothing_and_a_single_finger_pushes_without_moving_the_box() {
    let mut plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    assert_eq!(plant.ground_truth().contact_force_n, [0.0, 0.0]);
    let box0 = plant.box_pose_in_base().unwrap();
    // Tool y is −base y: moving the tool along +y brings finger 1 (at tool −y) into the box.
    // Its inner face starts 0.01 m from the box face; move 0.0104 m.
    run_until(&mut plant, &velocity(&[(Axis::Vy, 0.0104)]), 1_000 * MS);
    let truth = plant.ground_truth();
    assert_eq!(truth.contact_force_n[0], 0.0);
    assert_relative_eq!(
        truth.contact_force_n[1],
        K_N_PER_M * 4e-4,
        max_relative = 1e-6
    );
    assert_eq!(
        plant.box_pose_in_base().unwrap(),
        box0,
        "a resting box does not slide"
    );
    // Finger 1 pushes the box towards tool +y, i.e. base −y.
    assert_relative_eq!(
        truth.force_on_object_n,
        Vector3::new(0.0, -2.0, 0.0),
        epsilon = 1e-5
    );
}

#[test]
fn box_is_lifted_only_when_friction_can_carry_its_weight() {
    let up = velocity(&[(Axis::Vz, -0.05)]); // tool z points down
    // Too weak a squeeze: μ(f0 + f1) = 0.5 · 2 · 0.5 N < m g. The pads slide off the top.
    let mut weak = squeezed(0.0398);
    let t = weak.time_ns();
    run_until(&mut weak, &up, t + 1_000 * MS);
    assert!(!weak.is_holding());
    assert_relative_eq!(weak.box_pose_in_base().unwrap().translation.z, 0.025);
    assert_eq!(weak.ground_truth().contact_force_n, [0.0, 0.0]);

    // μ(f0 + f1) = 0.5 · 2 · 1.25 N = 1.25 N > 0.981 N: held and lifted 5 cm.
    let mut firm = squeezed(0.0395);
    assert!(firm.is_holding() && !firm.is_lifting());
    let t = firm.time_ns();
    run_until(&mut firm, &up, t + 1_000 * MS);
    assert!(firm.is_lifting());
    let box_pose = firm.box_pose_in_base().unwrap();
    assert_relative_eq!(box_pose.translation.z, 0.025 + 0.05, epsilon = 1e-12);
    let truth: GroundTruth = firm.ground_truth();
    assert_relative_eq!(truth.contact_force_n[0], 1.25, max_relative = 1e-6);
    assert_relative_eq!(
        truth.force_on_object_n,
        Vector3::new(0.0, 0.0, WEIGHT_N),
        epsilon = 1e-9
    );
    assert!(truth.torque_on_object_nm.norm() < 1e-12);
    assert_eq!(truth.object_pose_in_base, Some(box_pose));

    // Carrying it sideways and turning it: it moves rigidly with the tool.
    let t = firm.time_ns();
    run_until(
        &mut firm,
        &velocity(&[(Axis::Vx, 0.02), (Axis::Wz, 0.3)]),
        t + 500 * MS,
    );
    let moved = firm.box_pose_in_base().unwrap();
    let box_in_tool = firm.tool_pose_in_base().inv_mul(&moved);
    assert_relative_eq!(box_in_tool.translation.vector.norm(), 0.0, epsilon = 1e-12);
    assert!(moved.translation.x > 0.009);

    // Opening the jaws releases it: it falls back onto the table where it is.
    let t = firm.time_ns();
    run_until(&mut firm, &velocity(&[(Axis::Grip, 0.01)]), t + 100 * MS);
    assert!(!firm.is_holding());
    let dropped = firm.box_pose_in_base().unwrap();
    assert_relative_eq!(dropped.translation.z, 0.025, epsilon = 1e-12);
    assert_relative_eq!(dropped.translation.x, moved.translation.x, epsilon = 1e-12);
    assert_relative_eq!(
        dropped.rotation.angle(),
        moved.rotation.angle(),
        epsilon = 1e-9
    );
    assert_eq!(firm.ground_truth().force_on_object_n, Vector3::zeros());
}

#[test]
fn a_held_box_is_stopped_by_the_table() {
    let mut plant = squeezed(0.0395);
    let t = plant.time_ns();
    run_until(&mut plant, &velocity(&[(Axis::Vz, 0.01)]), t + 500 * MS); // push down 5 mm
    assert!(plant.is_holding() && !plant.is_lifting());
    assert_relative_eq!(
        plant.box_pose_in_base().unwrap().translation.z,
        0.025,
        epsilon = 1e-12
    );
    // On the table the table carries the weight, not the grasp.
    assert!(plant.ground_truth().force_on_object_n.norm() < 1e-9);
}

#[test]
fn contact_damping_adds_force_while_closing() {
    let config = IntegratorConfig {
        contact_damping_n_s_per_m: 50.0,
        ..IntegratorConfig::default()
    };
    let mut plant = IntegratorPlant::new(config).unwrap();
    let close = velocity(&[(Axis::Grip, -0.01)]);
    run_until(&mut plant, &close, 2_030 * MS); // 0.3 mm past the box faces (0.15 mm each)
    let depth = (BOX_WIDTH_M - plant.opening_m()) / 2.0;
    // Each face closes at 5 mm/s: 50 N·s/m × 0.005 m/s = 0.25 N on top of k·δ.
    let f = plant.contact_force_n();
    assert_relative_eq!(f[0], K_N_PER_M * depth + 0.25, max_relative = 1e-6);
}

/// Fresh samples as (time first seen, time sampled), ns.
type Arrivals = Vec<(u64, u64)>;

/// Records, sensing after every millisecond, when each fresh sample arrived.
fn fresh_samples(plant: &mut IntegratorPlant, until_ns: u64) -> (Arrivals, Arrivals) {
    let mut percepts = Percepts::default();
    let (mut tool, mut force) = (Vec::new(), Vec::new());
    let cmd = velocity(&[(Axis::Grip, -0.01)]);
    loop {
        plant.sense(&mut percepts);
        let now = plant.time_ns();
        if let Some(s) = percepts.tool.filter(|s| s.fresh) {
            tool.push((now, s.sampled_ns));
        }
        let [f0, f1] = percepts.fingers.map(|f| f.contact_force_n);
        if let (Some(a), Some(b)) = (f0, f1) {
            assert_eq!((a.sampled_ns, a.fresh), (b.sampled_ns, b.fresh));
            if a.fresh {
                force.push((now, a.sampled_ns));
            }
        } else {
            assert!(f0.is_none() && f1.is_none());
        }
        if now >= until_ns {
            return (tool, force);
        }
        plant.advance(&cmd, now + MS);
    }
}

#[test]
fn force_samples_are_spaced_by_the_period_and_delayed_by_the_latency() {
    let mut plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let mut percepts = Percepts::default();
    plant.sense(&mut percepts);
    assert_eq!(
        percepts.fingers[0].contact_force_n, None,
        "nothing delivered at t = 0"
    );
    let tool = percepts
        .tool
        .expect("zero-latency tool pose is there at t = 0");
    assert!(tool.fresh && tool.sampled_ns == 0);
    assert_eq!(percepts.wrist, None);

    let (tool, force) = fresh_samples(&mut plant, 60 * MS);
    let expected_force: Vec<_> = (0..6)
        .map(|i| (i * 10 * MS + 5 * MS, i * 10 * MS))
        .collect();
    assert_eq!(force, expected_force);
    // The tool pose at t = 0 was read above; after that one every 10 ms, without delay.
    let expected_tool: Vec<_> = (1..=6).map(|i| (i * 10 * MS, i * 10 * MS)).collect();
    assert_eq!(tool, expected_tool);
}

#[test]
fn force_readings_are_noisy_quantised_and_near_the_truth() {
    let mut plant = squeezed(0.0398); // 0.5 N per finger
    let mut percepts = Percepts::default();
    let hold = velocity(&[]);
    let mut errors = Vec::new();
    for _ in 0..200 {
        let t = plant.time_ns();
        plant.advance(&hold, t + 10 * MS);
        plant.sense(&mut percepts);
        let reading = percepts.fingers[0].contact_force_n.unwrap().value;
        let steps = reading / 0.001;
        assert!(
            (steps - steps.round()).abs() < 1e-6,
            "quantised to 1 mN: {reading}"
        );
        errors.push(reading - plant.contact_force_n()[0]);
    }
    let n = errors.len() as f64;
    let mean = errors.iter().sum::<f64>() / n;
    let std = (errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // σ = 5 mN (plus 0.3 mN of quantisation); 200 samples pin the std to about ±10 %.
    assert!(mean.abs() < 0.0015, "mean error {mean}");
    assert!((std - 0.005).abs() < 0.0012, "std {std}");
}

/// A scripted run: close, squeeze, lift. Every percept and truth along the way.
fn scripted_run(plant: &mut IntegratorPlant, seed: u64) -> Vec<(Percepts, GroundTruth)> {
    plant.reset(seed);
    let mut out = Vec::new();
    let mut percepts = Percepts::default();
    for tick in 0..400u64 {
        plant.sense(&mut percepts);
        out.push((percepts, plant.ground_truth()));
        let cmd = if tick < 210 {
            velocity(&[(Axis::Grip, -0.01)])
        } else {
            velocity(&[(Axis::Vz, -0.02)])
        };
        plant.advance(&cmd, (tick + 1) * 10 * MS);
    }
    out
}

#[test]
fn same_seed_gives_identical_runs_and_another_seed_other_noise() {
    let mut plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let a = scripted_run(&mut plant, 5);
    let b = scripted_run(&mut plant, 5);
    let mut other = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let c = scripted_run(&mut other, 5);
    assert_eq!(a, b, "reset restores the state exactly");
    assert_eq!(a, c, "a fresh plant with the same seed gives the same run");
    assert!(plant.is_lifting(), "the script lifts the box");

    let d = scripted_run(&mut plant, 6);
    let readings = |run: &[(Percepts, GroundTruth)]| -> Vec<f64> {
        run.iter()
            .filter_map(|(p, _)| p.fingers[0].contact_force_n.map(|s| s.value))
            .collect()
    };
    let differing = readings(&a)
        .iter()
        .zip(readings(&d))
        .filter(|(x, y)| **x != *y)
        .count();
    assert!(
        differing > 300,
        "only {differing} readings differ between seeds"
    );
    // The truth does not depend on the seed.
    let truths = |run: &[(Percepts, GroundTruth)]| run.iter().map(|r| r.1).collect::<Vec<_>>();
    assert_eq!(truths(&a), truths(&d));
}

/// A tiny first example: close the jaws until both fingers sense 1.2 N.
struct Squeeze;

impl Node for Squeeze {
    fn name(&self) -> &'static str {
        "Squeeze"
    }
    fn needs(&self) -> Needs {
        Needs::new(AxisSet::of(&[Axis::Grip]), &[SensorKind::FingerForce])
    }
    fn start(&mut self, _: &TickContext) {}
    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let force = ctx
            .percepts
            .fingers
            .map(|f| f.contact_force_n.map_or(0.0, |s| s.value));
        if force.iter().all(|&f| f >= 1.2) {
            effort.push_axis(Axis::Grip, 0.0);
            Status::Done
        } else {
            effort.push_axis(Axis::Grip, -0.01);
            Status::Running
        }
    }
    fn halt(&mut self, _: &TickContext) {}
}

#[test]
fn runs_under_the_framework_runner() {
    let mut plant = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let mut node = Squeeze;
    let config = RunConfig {
        duration_ns: 5_000 * MS,
        seed: 1,
    };
    let (outcome, _trace) = Runner::new(&mut plant, &mut node, config).run();
    assert_eq!(outcome, Outcome::Succeeded);
    // Sensing lags by up to 15 ms at 5 mm/s per face, i.e. 0.075 mm ≈ 0.4 N of overshoot.
    let f = plant.contact_force_n();
    assert!(f[0] >= 1.2 && f[0] < 1.7, "{f:?}");
    assert!(plant.is_holding());
}
