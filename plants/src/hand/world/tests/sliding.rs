//! A block pushed sideways along the table by a fingertip: the table's friction holds
//! it until the push reaches `μ·m·g`, then it slides at the tip's speed with that force.

use nalgebra::Vector2;

use super::support::point_tip;
use crate::hand::tip::TipState;
use crate::hand::world::{World, WorldConfig};

#[test]
fn a_pushed_block_sticks_to_the_table_until_mu_m_g_then_slides() {
    let mut world = World::new(&WorldConfig::default());
    let surfaces = [point_tip(1.0); 2];
    let (mu, weight) = (0.3, 0.03 * 9.81);
    let start_y = world.object_pose().translation.y;
    // Finger 1 pushes the block's −y face 5 mm above the table (too low to tip it:
    // that needs m·g·(w/2)/h = 0.59 N), closing at 1 mm/s from 0.1 mm away.
    let (dt, speed, height) = (2e-4, 0.001, -0.03 + 0.005);
    let mut stuck_travel: f64 = 0.0;
    let mut sliding_forces = Vec::new();
    for k in 0..(1.5 / dt) as usize {
        let t = k as f64 * dt;
        let y = -0.01 - 0.002 - 0.0001 + speed * t;
        let tips = [
            TipState {
                centre_m: Vector2::new(1.0, 1.0),
                velocity_m_s: Vector2::zeros(),
            },
            TipState {
                centre_m: Vector2::new(height, y),
                velocity_m_s: Vector2::new(0.0, speed),
            },
        ];
        let loads = world.step(dt, &tips, &surfaces);
        let push = loads[1].contact.map_or(0.0, |c| c.normal_force_n);
        let travel = world.object_pose().translation.y - start_y;
        if push < 0.9 * mu * weight {
            stuck_travel = stuck_travel.max(travel.abs());
        }
        if t > 1.0 {
            sliding_forces.push(push);
            let (v, _) = world.object_velocity();
            assert!((v.y - speed).abs() < 0.02 * speed, "v {v} at {t}");
        }
    }
    assert!(
        stuck_travel < 1e-6,
        "crept {stuck_travel} m before the push reached μmg"
    );
    let mean = sliding_forces.iter().sum::<f64>() / sliding_forces.len() as f64;
    assert!(
        (mean - mu * weight).abs() < 0.02 * mu * weight,
        "{mean} vs {}",
        mu * weight
    );
    assert!(world.object_pose().rotation.angle().abs() < 1e-3);
}
