//! A block squeezed between two fixed point tips: it hangs without creep while friction
//! can carry its weight, and slides at `g − 2μ·f_n/m` when it cannot.

use nalgebra::{Isometry2, Vector2};

use super::support::{point_tip, run, tip_at};
use crate::hand::world::{ObjectStart, World, WorldConfig};

const MASS_KG: f64 = 0.03;
const G: f64 = 9.81;

/// The default block, free in the vertical plane, squeezed with `normal_force_n` by
/// each of two point tips at its centre height.
fn squeezed(normal_force_n: f64) -> (World, [crate::hand::tip::TipState; 2]) {
    let config = WorldConfig {
        start: ObjectStart::At(Isometry2::identity()),
        table: None,
        ..WorldConfig::default()
    };
    let world = World::new(&config);
    let surface = point_tip(1.0);
    let depth = normal_force_n / surface.normal_stiffness_n_m;
    let y = 0.01 + surface.radius_m - depth;
    (
        world,
        [tip_at(Vector2::new(0.0, y)), tip_at(Vector2::new(0.0, -y))],
    )
}

#[test]
fn with_friction_above_half_the_weight_per_tip_it_hangs_without_creep() {
    // μ·f_n = 0.3 N per tip against half the weight, 0.147 N.
    let (mut world, tips) = squeezed(0.3);
    let surfaces = [point_tip(1.0); 2];
    run(&mut world, 2e-4, 2500, &tips, &surfaces);
    let settled = world.object_pose().translation.vector;
    let loads = run(&mut world, 2e-4, 7500, &tips, &surfaces);
    let creep = (world.object_pose().translation.vector - settled).norm();
    assert!(creep < 1e-9, "creep {creep} m over 1.5 s");
    // The stuck springs carry the weight: each tip sees half of it, pushed down (−x,
    // which is −θ on finger 0 and +θ on finger 1), and nothing slips.
    for (t, load) in loads.iter().enumerate() {
        let c = load.contact.expect("touching");
        assert!(!c.slipping);
        let sign = if t == 0 { -1.0 } else { 1.0 };
        assert!(
            (c.tangential_force_n - sign * 0.5 * MASS_KG * G).abs() < 1e-6,
            "{c:?}"
        );
        assert!((c.normal_force_n - 0.3).abs() < 0.01, "{c:?}");
    }
    // Action and reaction: at rest the tips carry exactly the weight between them.
    let on_tips: nalgebra::Vector2<f64> = loads.iter().map(|l| l.force_on_tip_n).sum();
    assert!(
        (on_tips - Vector2::new(-MASS_KG * G, 0.0)).norm() < 1e-9,
        "{on_tips}"
    );
    // The sag that loaded the springs: half the weight over k_t.
    let sag = -settled.x;
    let expected = 0.5 * MASS_KG * G / 3000.0;
    assert!(
        (sag - expected).abs() < 0.02 * expected,
        "sag {sag} vs {expected}"
    );
}

#[test]
fn with_friction_below_half_the_weight_it_slides_at_the_rate_kinetic_friction_leaves() {
    // μ·f_n = 0.05 N per tip: a = g − 2·0.05/0.03 = 6.477 m/s².
    let f_n = 0.05;
    let (mut world, tips) = squeezed(f_n);
    let surfaces = [point_tip(1.0); 2];
    let dt = 1e-4;
    run(&mut world, dt, 200, &tips, &surfaces);
    let (v0, _) = world.object_velocity();
    let loads = run(&mut world, dt, 500, &tips, &surfaces);
    let (v1, _) = world.object_velocity();
    let measured = -(v1.x - v0.x) / (500.0 * dt);
    let expected = G - 2.0 * f_n / MASS_KG;
    assert!(
        (measured - expected).abs() < 0.01 * expected,
        "a = {measured} vs {expected}"
    );
    for load in &loads {
        assert!(load.contact.expect("touching").slipping);
    }
}
