//! `PlanarHand(...)`: defaults build the plant the thesis describes; checks at the value;
//! impossible worlds refused at the field.

use deft_framework::form::PlantForm;
use deft_framework::{Axis, AxisSet, ModeKind, SensorKind};
use deft_plants::hand::PlanarHandForm;

use super::{read, read_error};

#[test]
fn the_default_hand_has_point_tips_a_force_sensor_each_and_both_control_modes() {
    let plant = PlanarHandForm::default_plant().unwrap();
    let spec = plant.spec();
    assert_eq!(spec.name, "PlanarHand");
    assert_eq!(
        spec.actuated,
        AxisSet::of(&[Axis::Vx, Axis::Vy, Axis::Wz, Axis::Grip])
    );
    assert!(spec.modes.contains(ModeKind::ObjectStiffness));
    assert!(!spec.modes.contains(ModeKind::ForceFloat));
    let sensors = spec.sensor_set();
    assert!(sensors.contains(SensorKind::ToolPose) && sensors.contains(SensorKind::FingerForce));
    assert!(!sensors.contains(SensorKind::TactileArray));
    // Up is base x: the hand works in the vertical x–y plane.
    assert_eq!(spec.up_in_base, nalgebra::Vector3::x());
}

#[test]
fn tactile_tips_add_the_arrays_at_25_hz() {
    let form: PlanarHandForm = read("PlanarHand(fingertips: Tactile, opening: 0.04)");
    let plant = form.build().unwrap();
    let array = plant
        .spec()
        .sensors
        .iter()
        .find(|s| s.kind == SensorKind::TactileArray)
        .expect("an array");
    assert_eq!(array.rate.period_ns, 40_000_000);
}

#[test]
fn a_negative_friction_is_refused_at_its_value() {
    let text = "PlanarHand(joint_friction: -0.1)";
    let (message, (line, col)) = read_error::<PlanarHandForm>(text);
    assert_eq!(message, "`joint_friction` must not be negative, got -0.1");
    assert_eq!((line, col), (1, text.find("-0.1").unwrap() + 1));
}

#[test]
fn an_object_in_a_human_hand_needs_the_hand() {
    let form: PlanarHandForm = read("PlanarHand(start: InHumanHand)");
    let e = form.build().err().expect("refused");
    assert!(
        e.message.contains("needs a `human: Human(...)`"),
        "{}",
        e.message
    );
}

#[test]
fn tips_out_of_the_fingers_reach_are_refused() {
    let form: PlanarHandForm = read("PlanarHand(opening: 0.5)");
    let e = form.build().err().expect("refused");
    assert!(
        e.message.starts_with("impossible PlanarHand"),
        "{}",
        e.message
    );
}

#[test]
fn a_probe_without_a_direction_is_refused() {
    let form: PlanarHandForm = read("PlanarHand(probe: Probe(direction: (0.0, 0.0)))");
    let e = form.build().err().expect("refused");
    assert!(
        e.message.contains("`direction` must not be (0, 0)"),
        "{}",
        e.message
    );
}

#[test]
fn the_hand_s_mechanics_are_file_parameters() {
    let form: PlanarHandForm = read(
        "PlanarHand(link_lengths: (0.09, 0.07), joint_inertia: 1e-3, tip_mass: 0.05, \
         peak_force: 2.0, servo_rate_hz: 1000.0, tip_servo: (400.0, 6.0), \
         tip_rubber: (5000.0, 2000.0))",
    );
    let config = form.config().unwrap();
    let (l, d, s) = (&config.hand.linkage, &config.hand.drive, &config.hand.servo);
    assert_eq!((l.proximal_link_m, l.distal_link_m), (0.09, 0.07));
    assert_eq!(d.joint_inertia_kg_m2, nalgebra::Vector2::repeat(1e-3));
    assert_eq!((d.tip_mass_kg, d.peak_tip_force_n), (0.05, 2.0));
    assert_eq!(s.period_ns, 1_000_000);
    assert_eq!(
        s.tip_stiffness.stiffness_n_m,
        nalgebra::Vector2::repeat(400.0)
    );
    let surface = config.fingertips.surface();
    assert_eq!(
        (
            surface.normal_stiffness_n_m,
            surface.tangential_stiffness_n_m
        ),
        (5000.0, 2000.0)
    );
    // The motors hang one reach of the links above the origin.
    assert!((l.motor_axis_in_base_m.x - 0.09f64.hypot(0.07)).abs() < 1e-12);
    assert!(form.build().is_ok());
}

#[test]
fn a_link_of_no_length_is_refused_at_its_value() {
    let text = "PlanarHand(link_lengths: (0.08, -0.1))";
    let (message, _) = read_error::<PlanarHandForm>(text);
    assert_eq!(
        message,
        "`link_lengths` must have both values greater than 0, got (0.08, -0.1)"
    );
}
