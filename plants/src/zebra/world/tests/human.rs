//! The human hand: its path (deterministic per seed, different across seeds, turning
//! out of the plane), its let-go once the robot holds the object, and the object then
//! carried by friction alone, or sliding out without it.

use nalgebra::{Isometry3, Vector3};

use super::{DT_S, run, tips_at, tips_away, tool, world};
use crate::zebra::world::human::Human;
use crate::zebra::world::{
    HumanConfig, HumanPath, MAX_WAYPOINTS, ObjectConfig, PenConfig, RandomPath, Waypoint,
    ZebraWorld,
};

fn pen_with(path: HumanPath, mu: f64) -> ZebraWorld {
    let mut pen = PenConfig {
        friction_coefficient: mu,
        ..PenConfig::default()
    };
    pen.human.path = path;
    world(ObjectConfig::Pen(pen))
}

fn random() -> HumanPath {
    HumanPath::Random(RandomPath::default())
}

/// The pen's pose every 0.25 s over `seconds`, fingertips away.
fn trajectory(w: &mut ZebraWorld, seed: u64, seconds: f64) -> Vec<Isometry3<f64>> {
    w.reset(seed);
    let mut t = 0;
    let steps = (0.25 / DT_S) as usize;
    (0..(seconds / 0.25) as usize)
        .map(|_| {
            run(w, &mut t, steps, &tips_away());
            w.object_pose().unwrap()
        })
        .collect()
}

#[test]
fn the_random_path_is_the_same_for_a_seed_and_differs_across_seeds() {
    let mut w = pen_with(random(), 0.8);
    let a = trajectory(&mut w, 1, 4.0);
    let b = trajectory(&mut w, 1, 4.0);
    assert_eq!(a, b, "one seed, one path, bit for bit");
    let c = trajectory(&mut w, 2, 4.0);
    let apart = a
        .iter()
        .zip(&c)
        .map(|(p, q)| (p.translation.vector - q.translation.vector).norm())
        .fold(0.0, f64::max);
    assert!(apart > 0.003, "seeds 1 and 2 only {apart} m apart");
    // It starts at rest at the presented pose and moves by about its amplitude.
    let presented = PenConfig::default().human.presented_pose_in_base;
    let reach = a
        .iter()
        .map(|p| (p.translation.vector - presented.translation.vector).norm())
        .fold(0.0, f64::max);
    assert!(reach > 0.004 && reach < 0.04, "reach {reach} m");
}

#[test]
fn the_random_path_turns_the_object_out_of_the_horizontal_plane() {
    for seed in 1..=5 {
        let human = Human::new(
            &HumanConfig {
                path: random(),
                ..HumanConfig::default()
            },
            seed,
        );
        let most = (0..400)
            .map(|k| {
                let r = human.offset(k as f64 * 0.05).rotation_rad;
                r.x.hypot(r.y)
            })
            .fold(0.0, f64::max);
        assert!(most > 3f64.to_radians(), "seed {seed}: {most} rad");
    }
    // The pen itself tilts: its axis (along base y as presented) leaves the horizontal.
    let mut w = pen_with(random(), 0.8);
    let tilt = trajectory(&mut w, 3, 10.0)
        .iter()
        .map(|p| (p.rotation * Vector3::x()).z.abs())
        .fold(0.0, f64::max);
    assert!(tilt > 2f64.to_radians().sin(), "tilt {tilt}");
    // Without rotation amplitude out of the plane, none.
    let flat = HumanPath::Random(RandomPath {
        rotation_amplitude_rad: Vector3::new(0.0, 0.0, 0.15),
        ..RandomPath::default()
    });
    let mut w = pen_with(flat, 0.8);
    let tilt = trajectory(&mut w, 3, 10.0)
        .iter()
        .map(|p| (p.rotation * Vector3::x()).z.abs())
        .fold(0.0, f64::max);
    assert!(tilt < 1e-3, "tilt {tilt}");
}

#[test]
fn a_still_hand_holds_the_object_where_it_presented_it_and_waypoints_move_it() {
    let mut w = pen_with(HumanPath::Still, 0.8);
    let start = w.object_pose().unwrap();
    let mut t = 0;
    run(&mut w, &mut t, 2000, &tips_away());
    let moved = (w.object_pose().unwrap().translation.vector - start.translation.vector).norm();
    assert!(moved < 1e-9, "the hand carries the weight: moved {moved} m");
    let mut points = [Waypoint::default(); MAX_WAYPOINTS];
    points[0] = Waypoint {
        time_s: 1.0,
        offset_m: Vector3::new(0.0, 0.0, 0.02),
        rotation_rad: Vector3::new(0.2, 0.0, 0.0),
    };
    let mut w = pen_with(HumanPath::Waypoints { points, len: 1 }, 0.8);
    let mut t = 0;
    run(&mut w, &mut t, 4000, &tips_away());
    let hand = w.human_hand_pose().unwrap();
    let presented = PenConfig::default().human.presented_pose_in_base
        * nalgebra::Translation3::new(0.055, 0.0, 0.0);
    let shift = hand.translation.vector - presented.translation.vector;
    assert!((shift - Vector3::new(0.0, 0.0, 0.02)).norm() < 1e-12);
    // The pen follows its hand (turned 0.2 rad about base x about the hold point).
    let pen = w.object_pose().unwrap();
    let expected = hand * nalgebra::Translation3::new(-0.055, 0.0, 0.0);
    let lag = (pen.translation.vector - expected.translation.vector).norm();
    assert!(lag < 5e-4, "lag {lag} m");
}

/// Squeezes the pen at its middle with 1 mm of skin each side (3 N) for 0.6 s, then
/// lifts the tool 20 mm over 1 s; returns the world and the pen's pose at 0.6 s.
fn hand_off(mu: f64) -> (ZebraWorld, Isometry3<f64>, Vector3<f64>) {
    let mut w = pen_with(HumanPath::Still, mu);
    let centre = PenConfig::default()
        .human
        .presented_pose_in_base
        .translation
        .vector;
    let grip = tool(centre, Vector3::x());
    let opening = 0.008 - 0.002;
    let mut t = 0;
    run(&mut w, &mut t, 400, &tips_at(&grip, opening));
    assert_eq!(w.human_holds(), Some(true), "0.2 s: still holding");
    run(&mut w, &mut t, 800, &tips_at(&grip, opening));
    assert_eq!(
        w.human_holds(),
        Some(false),
        "0.6 s: let go after 0.3 s + 0.1 s"
    );
    let at_release = w.object_pose().unwrap();
    let lift = Vector3::new(0.0, 0.0, 0.02);
    let mut tips = tips_at(&grip, opening);
    for k in 0..2000 {
        let s = k as f64 / 2000.0;
        let lifted = tool(centre + lift * s, Vector3::x());
        tips = tips_at(&lifted, opening);
        for tip in &mut tips {
            tip.linear_velocity_m_s = lift;
        }
        run(&mut w, &mut t, 1, &tips);
    }
    let _ = tips;
    (w, at_release, lift)
}

#[test]
fn the_hand_lets_go_of_a_held_pen_and_friction_carries_it() {
    let (w, at_release, lift) = hand_off(0.8);
    let pen = w.object_pose().unwrap();
    let carried = pen.translation.vector - at_release.translation.vector;
    // Lifted with the tool, having slid at most a fraction of a millimetre.
    assert!((carried - lift).norm() < 3e-4, "carried {carried:?}");
    let mut truth = deft_framework::GroundTruth::default();
    w.truth(&mut truth);
    // The fingertips now carry its weight (8 g).
    assert!(
        (truth.force_on_object_n.z - 0.008 * 9.81).abs() < 2e-3,
        "{:?}",
        truth.force_on_object_n
    );
    let mut occluders = crate::zebra::interface::Occluders::new();
    w.occluders(&mut occluders);
    assert_eq!(occluders.iter().count(), 0, "the hand has withdrawn");
}

#[test]
fn without_friction_the_released_pen_slides_out_of_the_grip() {
    let (w, at_release, _) = hand_off(0.0);
    let pen = w.object_pose().unwrap();
    let fell = at_release.translation.vector.z - pen.translation.vector.z;
    assert!(fell > 0.1, "fell only {fell} m");
}

#[test]
fn a_floppy_disk_is_pinched_on_its_faces_along_a_line_and_carried_after_the_hand_lets_go() {
    let mut w = world(ObjectConfig::Floppy(
        crate::zebra::world::FloppyConfig::default(),
    ));
    // The disk hangs with its faces normal to base y, grasped edge on top at z = 0.2:
    // vertical fingertips 15 mm below the edge, jaws along y, 0.5 mm into each face.
    let centre = Vector3::new(0.4, 0.0, 0.2 - 0.015);
    let grip = tool(centre, Vector3::y());
    let opening = 0.0033 - 0.001;
    let mut t = 0;
    let loads = run(&mut w, &mut t, 1200, &tips_at(&grip, opening));
    assert_eq!(w.human_holds(), Some(false));
    for load in loads {
        let c = load.contact.unwrap();
        let crate::sensors::tactile::ContactShape::Line { length_m, .. } = c.shape else {
            panic!("{:?}", c.shape)
        };
        assert!((length_m - 0.025).abs() < 1e-9, "{length_m}");
        assert!(c.angle_rad.abs() < 1e-3, "θ = {}", c.angle_rad);
        assert!(
            (c.normal_force_n - 1.5).abs() < 0.05,
            "{}",
            c.normal_force_n
        );
    }
    let at_release = w.object_pose().unwrap();
    run(&mut w, &mut t, 2000, &tips_at(&grip, opening));
    let slid = (w.object_pose().unwrap().translation.vector - at_release.translation.vector).norm();
    assert!(slid < 2e-4, "slid {slid} m");
}
