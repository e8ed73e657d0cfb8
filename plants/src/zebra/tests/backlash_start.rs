//! Where the links start inside their backlash: drawn from the run's seed within
//! ±b/2 of the encoders (`Seeded`, the default), or in the middle (`Centred`, the
//! state every run started in before).

use deft_framework::{Axis, Plant};

use super::support::{command, plant, rotation_about_tool_x, run};
use crate::zebra::arm::{BacklashStart, JointDrive, N_JOINTS};
use crate::zebra::{ZebraZeroConfig, ZebraZeroForm, ZebraZeroPlant};

/// The plant of `start` reset with `seed`.
fn reset_with(start: BacklashStart, seed: u64) -> ZebraZeroPlant {
    let mut config = ZebraZeroConfig::default();
    config.arm.backlash_start = start;
    let mut p = plant(config);
    p.reset(seed);
    p
}

/// Each link's angle from its motor (encoder) angle, rad.
fn offsets(p: &ZebraZeroPlant) -> [f64; N_JOINTS] {
    p.arm().joints().map(|j| j.link_rad - j.motor_rad)
}

#[test]
fn seeded_starts_differ_between_seeds_within_half_the_backlash() {
    let config = ZebraZeroConfig::default();
    assert_eq!(config.arm.backlash_start, BacklashStart::Seeded);
    let mut seen = Vec::new();
    for seed in 1..=5 {
        let p = reset_with(BacklashStart::Seeded, seed);
        let o = offsets(&p);
        for (i, (offset, joint)) in o.iter().zip(&config.arm.joints).enumerate() {
            let half = 0.5 * joint.backlash_rad;
            assert!(
                offset.abs() <= half + 1e-15,
                "seed {seed} joint {i}: {offset} beyond ±{half}"
            );
        }
        // The encoders, the servo's reference and the rates are today's rest.
        for (j, q) in p.arm().joints().iter().zip(&config.start_rad) {
            assert_eq!(j.motor_rad, *q);
            assert_eq!(j.reference_rad, *q);
            assert_eq!((j.motor_rad_s, j.link_rad_s), (0.0, 0.0));
        }
        seen.push(o);
    }
    for (a, pair) in seen.iter().enumerate() {
        for b in &seen[a + 1..] {
            for i in 0..N_JOINTS {
                assert_ne!(pair[i], b[i], "joint {i} starts alike on two seeds");
            }
        }
    }
    // Over the five seeds the draws use a good part of each dead zone, on both sides.
    for (i, joint) in config.arm.joints.iter().enumerate() {
        let (lo, hi) = seen.iter().fold((f64::MAX, f64::MIN), |(lo, hi), o| {
            (lo.min(o[i]), hi.max(o[i]))
        });
        assert!(
            hi - lo > 0.3 * joint.backlash_rad,
            "joint {i}: {lo}..{hi} of {}",
            joint.backlash_rad
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_start_and_a_reset_redraws_it() {
    let p = reset_with(BacklashStart::Seeded, 3);
    assert_eq!(offsets(&p), offsets(&reset_with(BacklashStart::Seeded, 3)));
    let mut q = reset_with(BacklashStart::Seeded, 4);
    assert_ne!(offsets(&q), offsets(&p));
    // A plant reused for another run starts where a fresh one of that seed does.
    run(&mut q, &command(Axis::Wx, 0.1), 0.2);
    q.reset(3);
    assert_eq!(q.arm().joints(), p.arm().joints());
    assert_eq!(q.tool_in_base(), p.tool_in_base());
}

#[test]
fn centred_is_the_unseeded_rest_on_every_seed() {
    let config = ZebraZeroConfig::default();
    let today = config.start_rad.map(JointDrive::at_rest);
    for seed in [0, 1, 2, 5, u64::MAX] {
        let p = reset_with(BacklashStart::Centred, seed);
        assert_eq!(*p.arm().joints(), today, "seed {seed}");
        assert_eq!(p.tool_in_base(), p.arm().measured_tool_in_base());
    }
}

#[test]
fn the_seeded_start_puts_the_true_tool_off_the_encoders_pose() {
    // The wrist's 0.6° dead zones turn the true tool about its x (the fingertip axis,
    // what Fig 4.4 measures) off the pose the encoders report; a centred arm has none.
    let mut turns = Vec::new();
    for seed in 1..=5 {
        let p = reset_with(BacklashStart::Seeded, seed);
        let turn = rotation_about_tool_x(&p.arm().measured_tool_in_base(), &p.tool_in_base());
        turns.push(turn.to_degrees());
    }
    let spread = turns.iter().cloned().fold(f64::MIN, f64::max)
        - turns.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread > 0.1 && spread < 1.5, "{turns:?}");
    // Without backlash the seeded start is the centred one.
    let mut ideal = ZebraZeroConfig::default();
    for joint in &mut ideal.arm.joints {
        joint.backlash_rad = 0.0;
    }
    let mut p = plant(ideal);
    p.reset(2);
    assert_eq!(offsets(&p), [0.0; N_JOINTS]);
}

#[test]
fn a_link_started_inside_the_backlash_stays_until_the_motor_takes_it_up() {
    // At rest nothing moves a link that starts inside its dead zone: the gear passes
    // no torque and the bearing friction holds it.
    let mut p = reset_with(BacklashStart::Seeded, 1);
    let before = offsets(&p);
    run(&mut p, &command(Axis::Wx, 0.0), 0.5);
    assert_eq!(offsets(&p), before);
    // Turning takes the dead zone of the joint that turns most up: its link ends on
    // the driving flank, half the backlash behind its motor.
    let motors = p.arm().measured_rad();
    run(&mut p, &command(Axis::Wx, 0.2), 0.5);
    let moved = p.arm().measured_rad();
    let (i, _) = moved
        .iter()
        .zip(&motors)
        .map(|(a, b)| (a - b).abs())
        .enumerate()
        .fold(
            (0, 0.0),
            |best, (i, d)| if d > best.1 { (i, d) } else { best },
        );
    let drive = p.arm().joints()[i];
    let half = 0.5 * p.config().arm.joints[i].backlash_rad;
    let lag = (drive.motor_rad - drive.link_rad) * (moved[i] - motors[i]).signum();
    assert!(
        lag >= half && lag < half + 0.002,
        "joint {} lags {lag} against a half dead zone {half}",
        i + 1
    );
}

#[test]
fn the_form_chooses_the_start_seeded_by_default() {
    let seeded = ZebraZeroForm::default().config().unwrap();
    assert_eq!(seeded.arm.backlash_start, BacklashStart::Seeded);
    let mut form = ZebraZeroForm::default();
    form.arm.backlash_start = crate::zebra::BacklashStartForm::Centred;
    assert_eq!(
        form.config().unwrap().arm.backlash_start,
        BacklashStart::Centred
    );
}
