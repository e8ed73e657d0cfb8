//! The plant as a whole: determinism, free space, the wrist sensor, compliance under a
//! load, force-float, joint limits in the truth, the spec and the form.

use nalgebra::Vector3;

use deft_framework::{Axis, AxisSet, Command, ControlMode, ModeKind, Percepts, Plant, SensorKind};

use super::support::{command, plant, run};
use crate::sensors::tactile::ContactShape;
use crate::zebra::interface::{TipContact, TipLoad};
use crate::zebra::{ZebraZeroConfig, ZebraZeroForm, ZebraZeroPlant};

fn script() -> Vec<(Command, f64)> {
    let mut both = command(Axis::Vy, 0.01);
    both.velocity[Axis::Grip.index()] = -0.005;
    vec![
        (command(Axis::Vz, 0.02), 0.2),
        (both, 0.2),
        (command(Axis::Wx, -0.1), 0.1),
    ]
}

fn trace(seed: u64) -> Vec<(Percepts, deft_framework::GroundTruth)> {
    let mut p = plant(ZebraZeroConfig::default());
    p.reset(seed);
    let mut out = Vec::new();
    for (cmd, s) in script() {
        for _ in 0..(s * 100.0) as usize {
            let until = p.time_ns() + 10_000_000;
            p.advance(&cmd, until);
            let mut percepts = Percepts::default();
            p.sense(&mut percepts);
            out.push((percepts, p.ground_truth()));
        }
    }
    out
}

#[test]
fn the_plant_is_deterministic_per_seed() {
    let a = trace(7);
    assert_eq!(a, trace(7));
    assert_ne!(a, trace(8), "the noise follows the seed");
}

#[test]
fn free_space_has_no_contact() {
    let mut p = plant(ZebraZeroConfig::default());
    run(&mut p, &command(Axis::Vx, 0.01), 0.5);
    let mut percepts = Percepts::default();
    p.sense(&mut percepts);
    let truth = p.ground_truth();
    assert_eq!(truth.contact_force_n, [0.0; 2]);
    assert_eq!(truth.contact_point, [None; 2]);
    for finger in &percepts.fingers {
        let force = finger.contact_force_n.expect("the arrays' sums").value;
        // The arrays' common baseline drift since calibration, summed over 64
        // taxels at the long cables' gain, is ≈ 0.26 N (1σ) of apparent force.
        assert!(force.abs() < 1.0, "{force}");
        assert!(finger.tactile.is_some());
    }
    let tool = percepts.tool.expect("the tool pose").value;
    assert!((tool.opening_m - 0.05).abs() < 1e-12);
    assert!(percepts.wrist.is_some());
}

#[test]
fn the_wrist_sees_the_hands_inertia_but_not_its_weight() {
    let peak = |hand_mass_kg: f64| {
        let mut config = ZebraZeroConfig::default();
        config.wrist.hand_mass_kg = hand_mass_kg;
        let mut p = plant(config);
        let at_rest = p.wrist().true_reading().norm();
        let mut peak: f64 = 0.0;
        for _ in 0..30 {
            let until = p.time_ns() + 10_000_000;
            p.advance(&command(Axis::Vz, 0.1), until);
            peak = peak.max(p.wrist().true_reading().fixed_rows::<3>(0).norm());
        }
        (at_rest, peak)
    };
    let (rest, moving) = peak(0.6);
    println!("wrist at rest {rest:.2e} N; starting a 0.1 m/s move: peak {moving:.3} N");
    assert!(rest < 1e-9, "the weight is tared");
    assert!(moving > 0.1, "{moving}");
    let (_, massless) = peak(0.0);
    assert!(massless < 1e-9, "{massless}");
}

/// The same `force_on_tip_n` (base frame) on both fingertips.
fn push(p: &ZebraZeroPlant, force_in_tool_n: Vector3<f64>) -> [TipLoad; 2] {
    let f = p.tool_in_base().rotation * force_in_tool_n;
    [TipLoad {
        force_on_tip_n: f,
        torque_on_tip_nm: Vector3::zeros(),
        contact: None,
    }; 2]
}

#[test]
fn the_wrist_lags_a_load_through_the_compliance() {
    let mut p = plant(ZebraZeroConfig::default());
    let loads = push(&p, Vector3::new(0.0, 0.0, -1.0));
    p.set_applied_loads(loads);
    p.advance(&command(Axis::Vx, 0.0), 2_000_000);
    let early = p.wrist().true_reading()[2];
    run(&mut p, &command(Axis::Vx, 0.0), 0.3);
    let late = p.wrist().true_reading()[2];
    println!("wrist fz 2 ms after a −2 N step: {early:.3} N; after 0.3 s: {late:.3} N");
    assert!(early.abs() < 0.5 * 2.0, "{early}");
    assert!((late + 2.0).abs() < 0.1, "{late}");
}

#[test]
fn a_load_pushes_the_arm_back_through_its_compliance() {
    let mut p = plant(ZebraZeroConfig::default());
    let (start, start_measured) = (p.tool_in_base(), p.arm().measured_tool_in_base());
    let loads = push(&p, Vector3::new(0.0, 0.0, -5.0));
    p.set_applied_loads(loads);
    run(&mut p, &command(Axis::Vx, 0.0), 1.0);
    let back = start.inverse() * p.tool_in_base();
    let measured = start_measured.inverse() * p.arm().measured_tool_in_base();
    let (true_z, encoder_z) = (back.translation.z, measured.translation.z);
    println!(
        "10 N on the fingertips: tool pushed back {:.3} mm (encoders see {:.3} mm)",
        -true_z * 1e3,
        -encoder_z * 1e3
    );
    assert!(true_z < -1e-5, "{true_z}");
    assert!(
        encoder_z > true_z,
        "the gear and backlash are invisible to the encoders"
    );
}

fn floated(push_each_n: f64, mode: ControlMode) -> f64 {
    let mut p = plant(ZebraZeroConfig::default());
    let start = p.tool_in_base();
    let loads = push(&p, Vector3::new(0.0, push_each_n, 0.0));
    p.set_applied_loads(loads);
    let cmd = Command {
        mode,
        ..Command::default()
    };
    run(&mut p, &cmd, 1.0);
    (start.inverse() * p.tool_in_base()).translation.y
}

#[test]
fn force_float_yields_to_a_push_beyond_the_dead_band() {
    let float = ControlMode::ForceFloat {
        axes: AxisSet::EMPTY.with(Axis::Vy),
    };
    let yielded = floated(1.0, float);
    let held = floated(1.0, ControlMode::Velocity);
    let below = floated(0.05, float);
    println!(
        "force-float, 2 N along tool y for 1 s: moved {:.1} mm (velocity mode {:.2} mm; 0.1 N: {:.2} mm)",
        yielded * 1e3,
        held * 1e3,
        below * 1e3
    );
    // Held, the arm still gives a little: servo stiffness, gears and backlash.
    assert!(yielded > 0.01, "{yielded}");
    assert!(held.abs() < 0.004 && yielded > 3.0 * held.abs(), "{held}");
    assert!(below.abs() < 0.001, "{below}");
}

#[test]
fn contacts_reach_the_truth_the_arrays_and_the_screw() {
    let mut p = plant(ZebraZeroConfig::default());
    let outward = p.tool_in_base().rotation * Vector3::y();
    let contact = TipContact {
        angle_rad: 0.05,
        axial_m: 0.001,
        normal_force_n: 2.0,
        shear_arc_n: 0.1,
        shear_axial_n: 0.0,
        shape: ContactShape::flat(0.01),
        slipping: false,
    };
    let mut loads = [TipLoad::default(); 2];
    loads[0] = TipLoad {
        force_on_tip_n: 2.0 * outward,
        torque_on_tip_nm: Vector3::zeros(),
        contact: Some(contact),
    };
    p.set_applied_loads(loads);
    let opening = p.opening_m();
    run(&mut p, &command(Axis::Vx, 0.0), 0.2);
    let truth = p.ground_truth();
    assert_eq!(truth.contact_force_n, [2.0, 0.0]);
    let point = truth.contact_point[0].expect("a contact point");
    assert_eq!(point.angle_rad, 0.05);
    assert!((point.surface_radius_m - 0.0284).abs() < 1e-9);
    let mut percepts = Percepts::default();
    p.sense(&mut percepts);
    let sensed = percepts.fingers[0].contact_force_n.unwrap().value;
    println!("2 N on finger 0: its array sums to {sensed:.3} N");
    assert!((sensed - 2.0).abs() < 1.0, "{sensed}");
    assert_eq!(
        p.opening_m(),
        opening,
        "the self-locking screw holds the jaws"
    );
}

#[test]
fn joints_at_a_limit_show_in_the_truth() {
    let mut config = ZebraZeroConfig::default();
    config.start_rad[0] = config.arm.joints[0].max_rad - 0.1f64.to_radians();
    let mut p = plant(config);
    run(&mut p, &command(Axis::Vy, 0.02), 0.1);
    assert_eq!(p.ground_truth().joints_at_limit & 1, 1);
    run(&mut p, &command(Axis::Vy, -0.02), 0.1);
    assert_eq!(p.ground_truth().joints_at_limit, 0);
}

#[test]
fn the_spec_lists_the_hardware() {
    let p = plant(ZebraZeroConfig::default());
    let spec = p.spec();
    assert_eq!(spec.name, "ZebraZero");
    assert_eq!(spec.actuated, AxisSet::ALL);
    assert!(spec.modes.contains(ModeKind::ForceFloat));
    for kind in [
        SensorKind::ToolPose,
        SensorKind::TactileArray,
        SensorKind::FingerForce,
        SensorKind::WristForce,
    ] {
        assert!(spec.sensor_set().contains(kind), "{kind:?}");
    }
    let grip = spec.safety.grip_force_n.unwrap();
    assert!((20.0..=40.0).contains(&grip), "{grip}");
    assert!(spec.max_command.iter().all(|m| m.is_finite() && *m > 0.0));
}

#[test]
fn the_form_maps_onto_the_config_and_checks_the_start() {
    let config = ZebraZeroForm::default().config().unwrap();
    assert_eq!(config, ZebraZeroConfig::default());
    let wrong = ZebraZeroForm {
        start: Some(vec![0.0; 5]),
        ..ZebraZeroForm::default()
    };
    let message = wrong.config().unwrap_err().to_string();
    assert!(message.contains("`start`"), "{message}");
    let outside = ZebraZeroForm {
        start: Some(vec![0.0, 1.57, -1.57, 0.0, 3.0, 0.0]),
        ..ZebraZeroForm::default()
    };
    assert!(
        outside
            .config()
            .unwrap_err()
            .to_string()
            .contains("joint 5")
    );
}

/// The plate's handle at 10°, its centre 5 cm beyond the home tool, with the jaws
/// `opening_m` open.
fn plate_at_10_deg(opening_m: f64) -> ZebraZeroConfig {
    use crate::zebra::world::{ObjectConfig, PlateConfig};
    let mut config = ZebraZeroConfig {
        start_opening_m: opening_m,
        ..ZebraZeroConfig::default()
    };
    config.world.object = Some(ObjectConfig::Plate(PlateConfig {
        handle_centre_in_base_m: Vector3::new(0.49, 0.0, 0.0475),
        angle_rad: 190f64.to_radians(),
        ..PlateConfig::default()
    }));
    config
}

#[test]
fn a_start_with_the_object_inside_a_fingertip_is_refused() {
    use crate::zebra::ZebraConfigError;
    // 32 mm open, the turned handle's free end is inside finger 1's skin.
    match ZebraZeroPlant::new(plate_at_10_deg(0.032)) {
        Err(ZebraConfigError::StartOverlap { finger, depth_m }) => {
            assert_eq!(finger, 1);
            assert!((0.002..0.004).contains(&depth_m), "{depth_m}");
        }
        other => panic!("expected a start overlap, got {:?}", other.map(|_| ())),
    }
    // 40 mm open it is clear, and nothing touches at time 0.
    let p = ZebraZeroPlant::new(plate_at_10_deg(0.040)).expect("a clear start");
    assert_eq!(p.ground_truth().contact_force_n, [0.0; 2]);
}
