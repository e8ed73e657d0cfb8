//! A body on a flat rests on two points and stays put.

use super::support::{point_tip, run, tips_away};
use crate::hand::world::{ObjectConfig, PegConfig, World, WorldConfig};

#[test]
fn a_block_on_the_table_stays_put_for_two_seconds() {
    let mut world = World::new(&WorldConfig::default());
    let start = world.object_pose();
    let surfaces = [point_tip(1.0); 2];
    // 2 s at 0.2 ms.
    run(&mut world, 2e-4, 10_000, &tips_away(), &surfaces);
    let end = world.object_pose();
    let drift = (end.translation.vector - start.translation.vector).norm();
    assert!(drift < 1e-6, "drift {drift} m");
    assert!(end.rotation.angle().abs() < 1e-6);
    // Two-point support carries the weight, equally, with no tangential load.
    let contacts = world.contacts();
    assert_eq!(contacts.len(), 2);
    let weight = 0.03 * 9.81;
    for c in contacts {
        assert!(
            (c.normal_force_n - 0.5 * weight).abs() < 1e-6 * weight,
            "{c:?}"
        );
        assert!(c.tangential_force_n.abs() < 1e-9, "{c:?}");
    }
    assert!((world.slot_force_n().x - weight).abs() < 1e-6 * weight);
}

#[test]
fn a_peg_standing_on_its_tip_face_rests_on_the_chamfer_corners() {
    let config = WorldConfig {
        object: ObjectConfig::Peg(PegConfig::default()),
        table: Some(crate::hand::world::TableConfig {
            height_m: -0.045,
            ..Default::default()
        }),
        ..WorldConfig::default()
    };
    let mut world = World::new(&config);
    let start = world.object_pose();
    run(&mut world, 5e-4, 2000, &tips_away(), &[point_tip(1.0); 2]);
    let end = world.object_pose();
    assert!((end.translation.vector - start.translation.vector).norm() < 1e-6);
    assert!(end.rotation.angle().abs() < 1e-6);
}
