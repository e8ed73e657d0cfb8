//! The human hand lets go only once both fingertips hold the object firmly enough for
//! long enough, and the grip then carries the object.

use nalgebra::Vector2;

use super::support::{point_tip, tip_at};
use crate::hand::tip::TipState;
use crate::hand::world::{HumanConfig, ObjectStart, World, WorldConfig};

const DT: f64 = 2e-4;

fn presented_block() -> World {
    let config = WorldConfig {
        start: ObjectStart::InHumanHand,
        table: None,
        human: Some(HumanConfig::default()),
        ..WorldConfig::default()
    };
    config.check().unwrap();
    World::new(&config)
}

/// A tip on side `side` (+1: finger 0 at +y) closing at 2 mm/s from 1 mm off the block
/// to `depth_m` into it, at time `t`.
fn closing_tip(side: f64, t: f64, depth_m: f64) -> TipState {
    let (start, speed) = (0.01 + 0.002 + 0.001, 0.002);
    let travel = (speed * t).min(0.001 + depth_m);
    let moving = speed * t < 0.001 + depth_m;
    TipState {
        centre_m: Vector2::new(0.0, side * (start - travel)),
        velocity_m_s: Vector2::new(0.0, if moving { -side * speed } else { 0.0 }),
    }
}

#[test]
fn the_hand_lets_go_after_the_dwell_and_the_grip_holds_the_block() {
    let mut world = presented_block();
    let surfaces = [point_tip(1.0); 2];
    // 1.5 N a tip: 0.3 mm into the 5000 N/m rubber.
    let depth = 1.5 / 5000.0;
    let (mut firm_since, mut released_at) = (None, None);
    let mut held_pose = None;
    for k in 0..(3.0 / DT) as usize {
        let t = k as f64 * DT;
        let tips = [closing_tip(1.0, t, depth), closing_tip(-1.0, t, depth)];
        let loads = world.step(DT, &tips, &surfaces);
        let firm = loads
            .iter()
            .all(|l| l.contact.is_some_and(|c| c.normal_force_n >= 1.0));
        if firm && firm_since.is_none() {
            firm_since = Some(t);
        }
        if !world.human_holds() && released_at.is_none() {
            released_at = Some(t);
            held_pose = Some(world.object_pose());
        }
    }
    let firm_since = firm_since.expect("the grip reached 1 N");
    let released_at = released_at.expect("the hand let go");
    // The hand opens over 0.1 s after a 0.3 s dwell.
    let expected = firm_since + 0.3 + 0.1;
    assert!(
        (released_at - expected).abs() < 3.0 * DT,
        "{released_at} vs {expected}"
    );
    // The weight moved onto the fingertips' stuck springs: a sag of half the weight over
    // k_t per tip (49 µm), no slide.
    let drop = held_pose.unwrap().translation.x - world.object_pose().translation.x;
    assert!(
        drop.abs() < 1e-4,
        "the block dropped {drop} m after release"
    );
}

#[test]
fn the_hand_keeps_holding_while_only_one_tip_presses() {
    let mut world = presented_block();
    let surfaces = [point_tip(1.0); 2];
    for k in 0..(2.0 / DT) as usize {
        let t = k as f64 * DT;
        let tips = [
            closing_tip(1.0, t, 0.0003),
            tip_at(Vector2::new(0.0, -0.05)),
        ];
        world.step(DT, &tips, &surfaces);
    }
    assert!(world.human_holds());
}
