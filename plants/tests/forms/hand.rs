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
