//! The Zebra-Zero's stereo tracker allocates nothing per step: `step` and `read` over
//! frames with occluders, hidden and reacquired features, under a counting allocator.

use nalgebra::{Isometry3, Point3, Vector3};

use deft_framework::{Feature, N_FEATURES};
use deft_plants::zebra::cameras::{CameraConfig, Scene, StereoTracker};
use deft_plants::zebra::interface::{Occluder, OccluderShape, Occluders};

mod counting_alloc;

use counting_alloc::allocations;

#[test]
fn step_and_read_do_not_allocate() {
    let config = CameraConfig::default();
    let mut tracker = StereoTracker::new(&config).unwrap();
    let p = config.look_at_in_base_m;
    let mut points = [None; N_FEATURES];
    points[Feature::GraspPoint.index()] = Some(p);
    points[Feature::Setpoint.index()] = Some(p + Vector3::new(-0.05, 0.0, 0.02));
    let eye = Point3::from(
        tracker.true_rig().cameras[0]
            .camera_in_base
            .translation
            .vector,
    );
    let mid = eye + 0.5 * (p - eye);
    let mut blocker = Occluders::new();
    blocker.push(Occluder {
        shape: OccluderShape::Cuboid {
            half_extents_m: Vector3::repeat(0.02),
        },
        pose_in_base: Isometry3::translation(mid.x, mid.y, mid.z),
    });
    blocker.push(Occluder {
        shape: OccluderShape::Capsule {
            half_height_m: 0.05,
            radius_m: 0.01,
        },
        pose_in_base: Isometry3::translation(0.2, 0.3, 0.2),
    });
    let none = Occluders::new();
    let before = allocations();
    let (mut delivered, mut lost) = (0, 0);
    for i in 0..2_000u64 {
        let occluders = if (i / 200) % 2 == 0 { &blocker } else { &none };
        tracker.step(i * 1_000_000, || Scene {
            points_in_base: points,
            occluders,
        });
        if let Some(s) = tracker.read().filter(|s| s.fresh) {
            match s.value.pixel(0, Feature::GraspPoint) {
                Some(_) => delivered += 1,
                None => lost += 1,
            }
        }
    }
    assert_eq!(allocations() - before, 0);
    assert!(
        delivered > 0 && lost > 0,
        "the run hides and reacquires: {delivered} {lost}"
    );
}
