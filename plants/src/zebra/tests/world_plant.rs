//! The plant with its world and cameras attached: the jaws closing on the rod load
//! the fingertips, the rod's mount and the arrays; the tracker sees the set-point where
//! the tool is and the rod's end where it is.

use nalgebra::{Point3, Vector3};

use deft_framework::{Axis, Feature, Percepts, Plant};

use super::support::{command, plant, run};
use crate::zebra::ZebraZeroConfig;
use crate::zebra::world::{ObjectConfig, RodConfig};

/// The default plant with the rod's free end 1 cm inside the jaws at the home pose,
/// the tube running away from the robot along the approach axis (base +x).
fn rod_in_the_jaws() -> ZebraZeroConfig {
    let mut config = ZebraZeroConfig::default();
    let tool = plant(config.clone()).tool_in_base();
    let approach = tool.rotation * Vector3::z();
    let end = tool.translation.vector - 0.01 * approach;
    config.world.object = Some(ObjectConfig::Rod(RodConfig {
        free_end_in_base_m: end,
        yaw_rad: std::f64::consts::PI + approach.y.atan2(approach.x),
        ..RodConfig::default()
    }));
    config
}

#[test]
fn closing_on_the_rod_loads_both_tips_its_mount_and_the_arrays() {
    let mut p = plant(rod_in_the_jaws());
    p.reset(1);
    let truth = p.ground_truth();
    assert_eq!(truth.contact_force_n, [0.0, 0.0], "open jaws touch nothing");
    // 0.05 m open onto a 10 mm rod: contact after about 4 s at 1 cm/s; then a little
    // more squeeze.
    run(&mut p, &command(Axis::Grip, -0.01), 4.1);
    run(&mut p, &command(Axis::Grip, 0.0), 0.5);
    let truth = p.ground_truth();
    for (i, f) in truth.contact_force_n.iter().enumerate() {
        assert!(*f > 0.2 && *f < 15.0, "finger {i}: {f} N");
    }
    let mount = truth.mount_wrench.expect("the rod is on its sensor");
    // The squeeze is internal: the mount sees what is left of it (the jaws are not
    // exactly centred on a flexible arm), well under either finger's force.
    let squeeze = truth.contact_force_n[0].min(truth.contact_force_n[1]);
    assert!(
        mount.force_n.norm() < squeeze,
        "{:?} vs {squeeze}",
        mount.force_n
    );
    let mut percepts = Percepts::default();
    p.sense(&mut percepts);
    for (i, finger) in percepts.fingers.iter().enumerate() {
        let sensed = finger.contact_force_n.expect("array sum").value;
        assert!(
            (sensed - truth.contact_force_n[i]).abs() < 0.5 * truth.contact_force_n[i] + 0.8,
            "finger {i}: sensed {sensed} N, true {} N",
            truth.contact_force_n[i]
        );
    }
}

#[test]
fn the_tracker_sees_the_set_point_and_the_rods_end_where_they_are() {
    let config = rod_in_the_jaws();
    let Some(ObjectConfig::Rod(rod)) = config.world.object else {
        unreachable!()
    };
    let mut p = plant(config);
    p.reset(2);
    run(&mut p, &command(Axis::Grip, 0.0), 0.5);
    let mut percepts = Percepts::default();
    p.sense(&mut percepts);
    let frame = percepts.vision.expect("a tracker frame").value;
    let set_point = frame
        .triangulate(Feature::Setpoint)
        .expect("set-point seen");
    let tool = Point3::from(p.tool_in_base().translation.vector);
    // Calibration error (≈ 1 mm, 0.1°) dominates: ~1.5 mm across, ~1 cm in depth.
    assert!((set_point - tool).norm() < 0.03, "{set_point} vs {tool}");
    let grasp = frame
        .triangulate(Feature::GraspPoint)
        .expect("rod end seen");
    assert!(
        (grasp - Point3::from(rod.free_end_in_base_m)).norm() < 0.03,
        "{grasp} vs {}",
        rod.free_end_in_base_m
    );
    // Both features see the same calibration error, so their difference (what
    // point-to-point servoing nulls) is far better than either.
    let relative = (grasp - set_point) - (Point3::from(rod.free_end_in_base_m) - tool);
    assert!(relative.norm() < 0.005, "{relative}");
}

/// The arrays' summed force with nothing touching them, per finger, after 0.5 s.
fn force_at_rest_n(config: &ZebraZeroConfig, seed: u64) -> [f64; 2] {
    let mut p = plant(config.clone());
    p.reset(seed);
    run(&mut p, &command(Axis::Grip, 0.0), 0.5);
    let mut percepts = Percepts::default();
    p.sense(&mut percepts);
    percepts
        .fingers
        .map(|f| f.contact_force_n.expect("array sum").value)
}

#[test]
fn the_tare_zeroes_the_arrays_drift_and_without_it_the_drift_reads_as_contact() {
    let tared = ZebraZeroConfig::default();
    let untared = ZebraZeroConfig {
        tactile_tare_scans: 0,
        ..ZebraZeroConfig::default()
    };
    let mut worst_tared: f64 = 0.0;
    let mut worst_untared: f64 = 0.0;
    for seed in 1..=5 {
        for f in force_at_rest_n(&tared, seed) {
            worst_tared = worst_tared.max(f.abs());
        }
        for f in force_at_rest_n(&untared, seed) {
            worst_untared = worst_untared.max(f.abs());
        }
    }
    // Tared, what is left is each scan's noise summed over 64 taxels (≈ 0.015 N, so
    // a worst of 5 seeds × 2 fingers near 3σ); untared, the drift since calibration.
    assert!(worst_tared < 0.1, "tared: {worst_tared} N");
    assert!(worst_untared > 0.2, "untared: {worst_untared} N");
}
