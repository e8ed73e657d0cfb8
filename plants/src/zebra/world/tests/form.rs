//! The objects' file form: the syntax of DESIGN.md's scenario, defaults that are the
//! world's, and errors at the field.

use crate::zebra::world::form::ZebraObjectForm;
use crate::zebra::world::{HumanPath, ObjectConfig, PenConfig, PlateConfig, RodConfig};

fn options() -> ron::Options {
    ron::Options::default().with_default_extension(
        ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES
            | ron::extensions::Extensions::IMPLICIT_SOME,
    )
}

fn read(text: &str) -> Result<ZebraObjectForm, ron::error::SpannedError> {
    options().from_str(text)
}

#[test]
fn the_design_documents_rod_reads_and_keeps_the_world_defaults() {
    let form = read("Rod(diameter: 0.010, yaw_deg: 10.0, mount: ForceSensor)").unwrap();
    let ObjectConfig::Rod(rod) = form.config().unwrap() else {
        panic!()
    };
    assert!((rod.yaw_rad - 10f64.to_radians()).abs() < 1e-15);
    assert_eq!(
        rod,
        RodConfig {
            yaw_rad: rod.yaw_rad,
            ..RodConfig::default()
        }
    );
    let ObjectConfig::Rod(clamped) = read("Rod(mount: Clamp)").unwrap().config().unwrap() else {
        panic!()
    };
    assert!(!clamped.instrumented);
}

#[test]
fn plates_pens_and_disks_read_with_their_humans() {
    let ObjectConfig::Plate(p) = read("Plate(angle_deg: 10.0)").unwrap().config().unwrap() else {
        panic!()
    };
    assert_eq!(p.handle_size_m, PlateConfig::default().handle_size_m);
    let text = "Pen(human: Human(path: Random(bandwidth: 0.5, rotation_deg: (10.0, 10.0, 5.0))))";
    let ObjectConfig::Pen(pen) = read(text).unwrap().config().unwrap() else {
        panic!()
    };
    // The pen's own hold point and presentation when the file names none.
    let d = PenConfig::default();
    assert_eq!(
        pen.human.hold_point_in_object_m,
        d.human.hold_point_in_object_m
    );
    assert_eq!(
        pen.human.presented_pose_in_base,
        d.human.presented_pose_in_base
    );
    assert!(
        matches!(pen.human.path, HumanPath::Random(r) if (r.rotation_amplitude_rad.z - 5f64.to_radians()).abs() < 1e-15)
    );
    let text = "Floppy(human: Human(path: Waypoints(points: [
        Waypoint(time: 1.0, offset: (0.0, 0.01, 0.0)),
        Waypoint(time: 2.0, rotation_deg: (15.0, 0.0, 0.0)),
    ])))";
    let config = read(text).unwrap().config().unwrap();
    let ObjectConfig::Floppy(f) = config else {
        panic!()
    };
    let HumanPath::Waypoints { points, len } = f.human.path else {
        panic!()
    };
    assert_eq!(len, 2);
    assert!((points[1].rotation_rad.x - 15f64.to_radians()).abs() < 1e-15);
    crate::zebra::world::WorldConfig {
        object: Some(config),
        ..Default::default()
    }
    .validate()
    .unwrap();
}

#[test]
fn bad_values_are_rejected_where_they_are_written() {
    let e = read("Rod(diameter: -0.01)").unwrap_err();
    assert!(
        e.code
            .to_string()
            .contains("`diameter` must be greater than 0"),
        "{e}"
    );
    assert_eq!((e.span.start.line, e.span.start.col), (1, 15));
    let e = read("Rod(diamter: 0.01)").unwrap_err();
    assert!(e.code.to_string().contains("diameter"), "{e}");
    let e = read(
        "Pen(human: Human(path: Waypoints(points: [Waypoint(time: 2.0), Waypoint(time: 1.0)])))",
    )
    .unwrap_err();
    assert!(e.code.to_string().contains("waypoint 1's `time`"), "{e}");
    // Two fields at once: at the one to change.
    let e = read("Rod(wall: 0.006)").unwrap().config().unwrap_err();
    assert_eq!(
        e.at,
        [
            deft_framework::form::Seg::Index(0),
            deft_framework::form::Seg::Field("wall")
        ]
    );
}
