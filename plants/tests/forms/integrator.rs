//! `Integrator(...)`: defaults, checks at the value, the mapping onto the config as
//! the tasks crate did it, and the jaws-inside-the-box check.

use deft_framework::form::{FormError, PlantForm, Seg};
use deft_framework::{Axis, AxisVector, Command, ControlMode, Percepts, Plant, SampleRate};
use deft_plants::integrator::{
    BoxConfig, BoxForm, IntegratorConfig, IntegratorForm, IntegratorPlant, ObjectForm,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};

use super::{read, read_error};

/// The shipped scenario's plant (tasks/library/reach_and_grasp.scenario.ron).
const REACH_AND_GRASP: &str = "Integrator(
    tool_position: (0.10, -0.05, 0.12),
    tool_yaw_deg: 20.0,
    opening: 0.06,
    object: Box(size: (0.04, 0.04, 0.05), mass: 0.1, friction: 0.5, position: (0.0, 0.0)),
)";

/// The config as the tasks crate mapped the scenario's spec before the form existed,
/// operation for operation, for the shipped scenario's values.
fn config_the_old_way() -> IntegratorConfig {
    let d = IntegratorConfig::default();
    let pointing_down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 20.0f64.to_radians());
    let object = Some(BoxConfig {
        size_m: Vector3::new(0.04, 0.04, 0.05),
        mass_kg: 0.1,
        friction_coefficient: 0.5,
        position_xy_m: Vector2::new(0.0, 0.0),
        yaw_rad: 0.0f64.to_radians(),
    });
    let mut config = IntegratorConfig {
        physics_step_ns: deft_framework::seconds_to_nanos(0.001).unwrap(),
        control_period_ns: deft_framework::hertz_to_period(100.0).unwrap(),
        initial_tool_pose_in_base: Isometry3::from_parts(
            Translation3::new(0.10, -0.05, 0.12),
            yaw * pointing_down,
        ),
        initial_opening_m: 0.06,
        max_opening_m: 0.08,
        lag_time_constant_s: [0.0; deft_framework::N_AXES],
        max_linear_speed_m_s: 0.25,
        max_angular_speed_rad_s: 1.0,
        max_grip_speed_m_s: 0.05,
        contact_stiffness_n_per_m: 5000.0,
        object,
        ..d
    };
    config.finger_force_sensor.rate = SampleRate {
        period_ns: deft_framework::hertz_to_period(100.0).unwrap(),
        latency_ns: deft_framework::seconds_to_nanos(0.005).unwrap(),
    };
    config.finger_force_sensor.noise_sigma_n = 0.005;
    config.finger_force_sensor.resolution_n = 0.001;
    config.tool_pose_sensor.rate.period_ns = config.control_period_ns;
    config
}

/// Every percept of a scripted run (close, then lower), in `Debug` form so that equal
/// means bit-for-bit equal (`-0.0` and `0.0` differ).
fn sensed(plant: &mut dyn Plant) -> Vec<String> {
    plant.reset(7);
    let mut percepts = Percepts::default();
    let mut out = Vec::new();
    for tick in 0..150u64 {
        plant.sense(&mut percepts);
        out.push(format!("{percepts:?} {:?}", plant.ground_truth()));
        let mut velocity = AxisVector::zeros();
        let (axis, v) = if tick < 100 {
            (Axis::Grip, -0.01)
        } else {
            (Axis::Vz, -0.02)
        };
        velocity[axis.index()] = v;
        let command = Command {
            velocity,
            mode: ControlMode::Velocity,
        };
        plant.advance(&command, (tick + 1) * 10_000_000);
    }
    out
}

fn build_error(text: &str) -> FormError {
    match read::<IntegratorForm>(text).build() {
        Ok(_) => panic!("{text} builds"),
        Err(e) => e,
    }
}

#[test]
fn an_empty_form_has_every_default() {
    let form: IntegratorForm = read("Integrator()");
    assert_eq!(form.tool_position, (0.0, 0.0, 0.025));
    assert_eq!((form.opening, form.max_opening), (0.06, 0.08));
    assert_eq!(form.control_rate_hz, 100.0);
    assert_eq!(form.object, Some(ObjectForm::Box(BoxForm::default())));
    assert_eq!(form.config().unwrap(), IntegratorConfig::default());
    let none: IntegratorForm = read("Integrator(object: None)");
    assert_eq!(none.object, None);
    let turned: IntegratorForm = read("Integrator(object: Box(yaw_deg: 90.0))");
    let Some(ObjectForm::Box(b)) = turned.object else {
        panic!()
    };
    assert_eq!((b.yaw_deg, b.size), (90.0, (0.04, 0.04, 0.05)));
}

#[test]
fn range_errors_are_at_the_value() {
    let (message, at) = read_error::<IntegratorForm>("Integrator(\n    control_rate_hz: -5.0,\n)");
    assert_eq!(message, "`control_rate_hz` must be greater than 0, got -5");
    assert_eq!(at, (2, 22));
    let (message, at) = read_error::<IntegratorForm>("Integrator(object: Box(mass: 0.0))");
    assert_eq!(message, "`mass` must be greater than 0, got 0");
    assert_eq!(at, (1, 30));
    let (message, _) =
        read_error::<IntegratorForm>("Integrator(object: Box(size: (0.04, 0.0, 0.05)))");
    assert_eq!(
        message,
        "`size` must have edges greater than 0, got (0.04, 0, 0.05)"
    );
    let (message, _) = read_error::<IntegratorForm>("Integrator(opening: 0.05, openin: 0.02)");
    assert!(message.contains("openin"), "{message}");
}

#[test]
fn the_shipped_scenario_builds_the_plant_the_tasks_crate_built() {
    let form: IntegratorForm = read(REACH_AND_GRASP);
    assert_eq!(form.config().unwrap(), config_the_old_way());
    let mut built = form.build().unwrap();
    let mut old = IntegratorPlant::new(config_the_old_way()).unwrap();
    assert_eq!(built.spec(), old.spec());
    assert_eq!(sensed(built.as_mut()), sensed(&mut old));
}

#[test]
fn the_default_form_builds_the_default_plant() {
    let form: IntegratorForm = read("Integrator()");
    let mut built = form.build().unwrap();
    let mut default = IntegratorForm::default_plant().unwrap();
    let mut old = IntegratorPlant::new(IntegratorConfig::default()).unwrap();
    let run = sensed(&mut old);
    assert_eq!(sensed(built.as_mut()), run);
    assert_eq!(sensed(default.as_mut()), run);
}

#[test]
fn jaws_that_would_start_inside_the_box_are_rejected_at_opening() {
    let e = build_error("Integrator(opening: 0.03)");
    assert_eq!(e.at, [Seg::Field("opening")]);
    assert!(
        e.message.starts_with("the jaws would start inside the box"),
        "{}",
        e.message
    );
    assert!(e.message.contains("5.000 mm"), "{}", e.message);
    assert_eq!(e.also, [(vec![Seg::Field("object")], "the box".to_owned())]);
    assert!(
        e.help
            .as_deref()
            .unwrap()
            .contains("0.04 m across the jaw axis")
    );
    // A box turned 45° under an unturned tool is 0.0566 m across the jaws.
    let e = build_error("Integrator(opening: 0.05, object: Box(yaw_deg: 45.0))");
    assert_eq!(e.at, [Seg::Field("opening")]);
    assert!(
        e.help.as_deref().unwrap().contains("0.056569 m"),
        "{:?}",
        e.help
    );
    // The tool turned with it clears it again.
    let form: IntegratorForm =
        read("Integrator(opening: 0.05, tool_yaw_deg: 45.0, object: Box(yaw_deg: 45.0))");
    assert!(form.build().is_ok());
}

#[test]
fn jaws_placed_into_the_box_are_rejected_at_the_tool_position() {
    // Open wide enough, but beside the box: finger 1's pad sits in it.
    let e = build_error("Integrator(tool_position: (0.0, -0.03, 0.025))");
    assert_eq!(e.at, [Seg::Field("tool_position")]);
    assert!(e.message.contains("finger 1"), "{}", e.message);
}

#[test]
fn jaws_touching_or_clear_of_the_box_are_accepted() {
    for text in [
        REACH_AND_GRASP,
        "Integrator()",
        "Integrator(opening: 0.04)",
        "Integrator(opening: 0.03, object: Box(size: (0.04, 0.02, 0.05)))",
        "Integrator(opening: 0.03, tool_position: (0.0, 0.0, 0.2))",
        "Integrator(opening: 0.0, object: None)",
    ] {
        let form: IntegratorForm = read(text);
        if let Err(e) = form.build() {
            panic!("{text}: {e}");
        }
    }
}

#[test]
fn an_opening_beyond_the_largest_is_rejected_at_opening() {
    let e = build_error("Integrator(opening: 0.09)");
    assert_eq!(e.at, [Seg::Field("opening")]);
    assert_eq!(
        e.message,
        "`opening` must not exceed `max_opening` (0.08), got 0.09"
    );
}

#[test]
fn unusable_times_are_rejected_at_their_field() {
    let e = build_error("Integrator(physics_step: 1e-12)");
    assert_eq!(
        (e.at, e.message.as_str()),
        (
            vec![Seg::Field("physics_step")],
            "physics_step rounds to 0 ns"
        )
    );
    let e = build_error("Integrator(finger_force_rate_hz: 1e12)");
    assert_eq!(e.at, [Seg::Field("finger_force_rate_hz")]);
}

#[test]
fn the_box_is_listed_with_the_plant() {
    use deft_framework::form::Documented;
    assert_eq!(IntegratorForm::DOC.name, "Integrator");
    let names: Vec<_> = IntegratorForm::PARTS.iter().map(|d| d.name).collect();
    assert_eq!(names, ["Box"]);
    let opening = IntegratorForm::DOC.fields[2];
    assert_eq!((opening.name, opening.default), ("opening", Some("0.06")));
    assert_eq!(opening.doc, " Jaw opening at time 0, m.");
}

/// Found by the fuzzer: a 1 ns physics step was accepted, and a run took 1e9 steps a
/// simulated second (`deft run` hung).
#[test]
fn regression_a_physics_step_below_10_microseconds_is_rejected_at_its_field() {
    let e = build_error("Integrator(physics_step: 1e-9)");
    assert_eq!(e.at, [Seg::Field("physics_step")]);
    assert!(e.message.contains("shortest physics step"), "{}", e.message);
    assert!(
        read::<IntegratorForm>("Integrator(physics_step: 1e-5)")
            .build()
            .is_ok()
    );
}
