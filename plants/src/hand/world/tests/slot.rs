//! The peg lowered into the slot by the human hand (compliant in all three axes) at
//! the thesis's 10 µm clearance: it goes in without tunnelling, touching the walls only
//! when misaligned or tilted, and friction raises the force it takes.

use nalgebra::{Point2, Rotation2, Vector2};

use super::support::{point_tip, tips_away};
use crate::hand::world::{HumanConfig, HumanMotion, SlotConfig, World, WorldConfig};

/// The physics steps the lead may choose between (0.1–0.5 ms).
const STEPS_S: [f64; 3] = [1e-4, 2e-4, 5e-4];
const TIP_DEPTH_M: f64 = 0.045;

/// What an insertion did.
#[derive(Debug)]
struct Insertion {
    /// Final depth of the peg tip below the mouth along the slot axis, m.
    depth_m: f64,
    /// Largest overlap of any contact, m.
    max_overlap_m: f64,
    /// Largest force of the slot across its axis, N.
    max_lateral_n: f64,
    /// Largest distance of the shaft's centre line (at the top of the chamfer) from the
    /// slot axis once it is 1.5 mm in, m.
    max_off_axis_m: f64,
    /// Mean force of the slot along its axis (resisting the push) while the tip is
    /// 5–15 mm in, N.
    mean_insertion_n: f64,
    /// Final peg yaw, rad.
    yaw_rad: f64,
    /// Steps (of the 5–15 mm stretch) on which the set of touching wall contacts
    /// changed: chatter would make this a large fraction of them.
    contact_changes: usize,
    /// Steps of that stretch.
    steps_in_stretch: usize,
    /// Steps whose active set did not settle.
    unsettled_steps: usize,
}

/// The human presents the peg along the slot's axis, its tip 4 mm above the mouth,
/// `offset_m` across the axis and turned `yaw_error_rad` from it (Whitney's initial
/// errors), and pushes it 25 mm along the axis at 8 mm/s.
fn insert(dt: f64, offset_m: f64, tilt_rad: f64, yaw_error_rad: f64, friction: f64) -> Insertion {
    let mut config = WorldConfig::peg_insertion();
    let slot = config.slot.as_mut().unwrap();
    slot.tilt_rad = tilt_rad;
    slot.contact.friction_coefficient = friction;
    let slot: SlotConfig = *slot;
    let axis = Rotation2::new(tilt_rad) * Vector2::new(-1.0, 0.0);
    let across = Vector2::new(-axis.y, axis.x);
    let mouth = slot.mouth_centre_in_base_m;
    // Sagging 1 mm in the hand under the weight.
    let held = mouth - axis * (TIP_DEPTH_M + 0.005) + across * offset_m;
    config.human = Some(HumanConfig {
        presented_pose: nalgebra::Isometry2::new(held, tilt_rad + yaw_error_rad),
        motion: Some(HumanMotion {
            start_s: 0.2,
            duration_s: 3.0,
            displacement_m: axis * 0.025,
            rotation_rad: 0.0,
        }),
        ..HumanConfig::default()
    });
    config.check().unwrap();
    let mut world = World::new(&config);
    let (tips, surfaces) = (tips_away(), [point_tip(1.0); 2]);
    let mut out = Insertion {
        depth_m: 0.0,
        max_overlap_m: 0.0,
        max_lateral_n: 0.0,
        max_off_axis_m: 0.0,
        mean_insertion_n: 0.0,
        yaw_rad: 0.0,
        contact_changes: 0,
        steps_in_stretch: 0,
        unsettled_steps: 0,
    };
    let mut touching = 0u64;
    let (mut sum, mut count) = (0.0, 0);
    for _ in 0..(3.5 / dt) as usize {
        world.step(dt, &tips, &surfaces);
        let pose = world.object_pose();
        let tip = (pose * Point2::new(-TIP_DEPTH_M, 0.0)).coords - mouth;
        let depth = tip.dot(&axis);
        // The shaft's centre line at the top of the chamfer, where it is full width.
        let shaft = (pose * Point2::new(-TIP_DEPTH_M + 0.0005, 0.0)).coords - mouth;
        for c in world.contacts() {
            out.max_overlap_m = out.max_overlap_m.max(c.depth_m);
        }
        let force = world.slot_force_n();
        out.max_lateral_n = out.max_lateral_n.max(force.dot(&across).abs());
        if depth > 0.002 {
            out.max_off_axis_m = out.max_off_axis_m.max(shaft.dot(&across).abs());
        }
        // Which of the first 64 contact states touch, as a bit set.
        let now = world
            .contacts()
            .iter()
            .filter(|c| c.normal_force_n > 0.0)
            .fold(0u64, |bits, c| bits | 1 << (c.state_index % 64));
        if (0.005..0.015).contains(&depth) {
            sum += -force.dot(&axis);
            count += 1;
            out.steps_in_stretch += 1;
            if now != touching {
                out.contact_changes += 1;
            }
        }
        touching = now;
        if !world.last_step_settled() {
            out.unsettled_steps += 1;
        }
        out.depth_m = depth;
    }
    out.mean_insertion_n = sum / count.max(1) as f64;
    out.yaw_rad = world.object_pose().rotation.angle();
    out
}

/// Half the clearance, plus what the steel's compliance lets in (0.5 µm/N).
const OFF_AXIS_LIMIT_M: f64 = 0.5 * 10e-6 + 2e-6;

#[test]
fn an_aligned_peg_goes_in_without_touching_the_walls() {
    for dt in STEPS_S {
        let run = insert(dt, 0.0, 0.0, 0.0, 0.1);
        assert!(run.depth_m > 0.018, "dt {dt}: {run:?}");
        assert_eq!(run.max_lateral_n, 0.0, "dt {dt}: {run:?}");
        assert!(run.max_off_axis_m <= OFF_AXIS_LIMIT_M, "dt {dt}: {run:?}");
    }
}

/// Largest overlap: a newton presses the steel 0.5 µm, and a corner closing at up to
/// 4 mm/s gets `v·dt` (2 µm at 0.5 ms) in before the step that finds it.
const OVERLAP_LIMIT_M: f64 = 3e-6;

#[test]
fn a_peg_off_by_less_than_the_chamfer_is_guided_in_by_it_without_tunnelling() {
    for dt in STEPS_S {
        let run = insert(dt, 0.0003, 0.0, 0.0, 0.1);
        assert!(run.depth_m > 0.018, "dt {dt}: {run:?}");
        // The chamfer pushed it over: the human's 500 N/m over 0.3 mm is 0.15 N.
        assert!(run.max_lateral_n > 0.05, "dt {dt}: {run:?}");
        assert!(run.max_off_axis_m <= OFF_AXIS_LIMIT_M, "dt {dt}: {run:?}");
        assert!(run.max_overlap_m < OVERLAP_LIMIT_M, "dt {dt}: {run:?}");
    }
}

#[test]
fn a_peg_goes_into_a_slot_tilted_4_6_degrees() {
    let tilt = 4.6f64.to_radians();
    for dt in STEPS_S {
        // Presented along the slot, 0.2 mm and 1° off.
        let run = insert(dt, 0.0002, tilt, 1f64.to_radians(), 0.1);
        assert!(run.depth_m > 0.015, "dt {dt}: {run:?}");
        assert!(run.max_lateral_n > 0.05, "dt {dt}: {run:?}");
        assert!(run.max_off_axis_m <= OFF_AXIS_LIMIT_M, "dt {dt}: {run:?}");
        // Inside, the peg lies along the slot to within clearance over engagement.
        assert!((run.yaw_rad - tilt).abs() < 2e-3, "dt {dt}: {run:?}");
        assert!(run.max_overlap_m < OVERLAP_LIMIT_M, "dt {dt}: {run:?}");
        // Two-point contact holds steadily: no chatter between the walls.
        assert!(
            run.contact_changes * 100 < run.steps_in_stretch,
            "dt {dt}: {run:?}"
        );
        assert_eq!(run.unsettled_steps, 0, "dt {dt}: {run:?}");
    }
}

#[test]
fn friction_raises_the_force_needed_to_push_the_peg_in() {
    let tilt = 4.6f64.to_radians();
    let [none, low, high] =
        [0.0, 0.1, 0.3].map(|mu| insert(2e-4, 0.0002, tilt, 1f64.to_radians(), mu));
    // Without friction the walls push across the axis only.
    assert!(
        none.mean_insertion_n.abs() < 0.2 * low.mean_insertion_n,
        "{none:?} {low:?}"
    );
    assert!(low.mean_insertion_n > 0.01, "{low:?}");
    // Coulomb: the force along the walls scales with μ (the normal forces are set by
    // the misalignment the compliance takes up, nearly the same in both).
    let ratio = high.mean_insertion_n / low.mean_insertion_n;
    assert!(
        (2.0..4.5).contains(&ratio),
        "ratio {ratio}: {low:?} {high:?}"
    );
}
