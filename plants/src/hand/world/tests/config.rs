//! Config checks name the field, and no finite or NaN input panics a step.

use nalgebra::Vector2;

use super::support::{point_tip, tip_at, tips_away};
use crate::hand::tip::{TipState, TipSurface};
use crate::hand::world::{
    BlockConfig, ObjectConfig, ObjectStart, ProbeConfig, SlotConfig, World, WorldConfig,
};

#[test]
fn shipped_configs_pass_and_bad_fields_are_named() {
    WorldConfig::default().check().unwrap();
    WorldConfig::peg_insertion().check().unwrap();
    let field = |c: WorldConfig| c.check().unwrap_err().field;
    let light = WorldConfig {
        object: ObjectConfig::Block(BlockConfig {
            mass_kg: -1.0,
            ..BlockConfig::default()
        }),
        ..WorldConfig::default()
    };
    assert_eq!(field(light), "object.mass_kg");
    let closed = WorldConfig {
        slot: Some(SlotConfig {
            gap_m: 0.0,
            ..SlotConfig::default()
        }),
        ..WorldConfig::default()
    };
    assert_eq!(field(closed), "slot.gap_m");
    let floating = WorldConfig {
        table: None,
        start: ObjectStart::OnTable { y_m: 0.0 },
        ..WorldConfig::default()
    };
    assert_eq!(field(floating), "start");
    let aimless = WorldConfig {
        probe: Some(ProbeConfig {
            direction_in_base: Vector2::zeros(),
            ..ProbeConfig::default()
        }),
        ..WorldConfig::default()
    };
    assert_eq!(field(aimless), "probe.direction_in_base");
    let message = WorldConfig {
        gravity_m_s2: f64::NAN,
        ..WorldConfig::default()
    }
    .check()
    .unwrap_err()
    .to_string();
    assert_eq!(
        message,
        "planar hand world: `gravity_m_s2` = NaN must be finite"
    );
}

#[test]
fn nan_inputs_do_not_panic_and_leave_the_world_alone() {
    let mut world = World::new(&WorldConfig::peg_insertion());
    let before = world.object_pose();
    let surfaces = [point_tip(1.0); 2];
    let loads = world.step(f64::NAN, &tips_away(), &surfaces);
    assert_eq!(loads, [crate::hand::tip::TipLoad::default(); 2]);
    assert_eq!(world.object_pose(), before);
    let nan_tip = TipState {
        centre_m: Vector2::new(f64::NAN, 0.0),
        velocity_m_s: Vector2::zeros(),
    };
    let nan_surface = TipSurface {
        radius_m: f64::NAN,
        ..point_tip(1.0)
    };
    let inside = tip_at(Vector2::new(0.0, 0.0));
    let loads = world.step(1e-4, &[nan_tip, inside], &[point_tip(1.0), nan_surface]);
    assert!(loads.iter().all(|l| l.contact.is_none()));
    // Huge but finite: a tip deep inside the handle pushes hard, without panicking.
    let deep = tip_at(Vector2::new(0.0, 0.009));
    let loads = world.step(
        1e-4,
        &[deep, tip_at(Vector2::new(1e300, -1e300))],
        &surfaces,
    );
    assert!(loads[0].contact.is_some());
}

#[test]
fn an_unchecked_config_builds_and_steps_without_panicking() {
    let mut config = WorldConfig::peg_insertion();
    config.object = ObjectConfig::Peg(crate::hand::world::PegConfig {
        diameter_m: -1.0,
        chamfer_m: f64::NAN,
        tip_depth_m: 0.0,
        shaft_mass_kg: 0.0,
        ..Default::default()
    });
    config.slot.as_mut().unwrap().gap_m = f64::NAN;
    config.probe = Some(ProbeConfig {
        direction_in_base: Vector2::zeros(),
        start_s: 0.0,
        ..ProbeConfig::default()
    });
    assert!(World::try_new(&config).is_err());
    let mut world = World::new(&config);
    world.step(1e-4, &tips_away(), &[point_tip(1.0); 2]);
    let zero_block = WorldConfig {
        object: ObjectConfig::Block(BlockConfig {
            length_m: 0.0,
            width_m: -0.01,
            mass_kg: 0.0,
            moment_of_inertia_kg_m2: Some(-1.0),
        }),
        ..WorldConfig::default()
    };
    let mut world = World::new(&zero_block);
    world.step(1e-4, &tips_away(), &[point_tip(1.0); 2]);
}

#[test]
fn absurd_steps_do_not_panic() {
    let mut world = World::new(&WorldConfig::default());
    let surfaces = [point_tip(1.0); 2];
    world.step(1e300, &tips_away(), &surfaces);
    world.step(1e300, &tips_away(), &surfaces);
    world.step(1e-4, &tips_away(), &surfaces);
}
