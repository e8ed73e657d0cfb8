//! A parallel-sided object between two round tips that move tangentially in opposite
//! directions rolls on them: nothing slips, the tangential springs stay unloaded, the
//! yaw follows the rolling kinematics and each tip's contact angle follows the yaw.
//!
//! Rolling kinematics: with the object's centre fixed, a tip whose centre is `h` from
//! the object's midplane and whose rubber is pressed to a rolling radius `ρ = R − δ`
//! has its centre, in the object frame, at `(ρ·ξ, ±h)` after the object turns by ξ
//! (no relative velocity at the contact), i.e. in base `Rot(ξ)·(±ρξ, ±h)`. For small ξ
//! each tip moves `∓ξ·d/2` along base x: opposite directions.
//!
//! Rolled, the two normal forces are parallel but offset along the faces by `2ρξ`: a
//! couple `2ρξ·f_n` that friction must balance (the grasp-force tilt of eq 5.12), so
//! each tip carries a shear `f_t = 2ρξ·f_n/d`. The tips' tangential springs are made
//! stiff here so that the lag this shear costs (`f_t/k_t` at the contact) is far below
//! the tolerance: what is left is the rolling kinematics.

use nalgebra::{Isometry2, Rotation2, Vector2};

use super::support::cylinder_tip;
use crate::hand::tip::{TipState, TipSurface};
use crate::hand::world::{HandPlane, ObjectStart, World, WorldConfig};

const WIDTH_M: f64 = 0.02;
const GRIP_N: f64 = 1.0;

fn tip_on_rolling_path(side: f64, xi: f64, xi_rate: f64, rho: f64, h: f64) -> TipState {
    let rot = Rotation2::new(xi);
    let q = Vector2::new(side * rho * xi, side * h);
    let dq = Vector2::new(side * rho, 0.0);
    let perp = Vector2::new(-q.y, q.x);
    TipState {
        centre_m: rot * q,
        velocity_m_s: rot * (perp + dq) * xi_rate,
    }
}

#[test]
fn tips_moved_oppositely_roll_the_object_by_the_rolling_kinematics() {
    let config = WorldConfig {
        plane: HandPlane::Horizontal,
        start: ObjectStart::At(Isometry2::identity()),
        table: None,
        ..WorldConfig::default()
    };
    let mut world = World::new(&config);
    let surface = TipSurface {
        tangential_stiffness_n_m: 3e5,
        ..cylinder_tip(1.0)
    };
    let surfaces = [surface; 2];
    let depth = GRIP_N / surface.normal_stiffness_n_m;
    let rho = surface.radius_m - depth;
    let h = 0.5 * WIDTH_M + rho;
    let (dt, duration, xi_end) = (2e-4, 1.0, 0.3);
    let n = (duration / dt) as usize;
    let mut worst_angle: f64 = 0.0;
    let mut shear = [0.0; 2];
    for k in 0..=n {
        let t = k as f64 * dt;
        let phase = std::f64::consts::PI * t / duration;
        let xi = 0.5 * xi_end * (1.0 - phase.cos());
        let rate = 0.5 * xi_end * phase.sin() * std::f64::consts::PI / duration;
        // Finger 0 on the +y side, finger 1 on the −y side.
        let tips = [
            tip_on_rolling_path(1.0, xi, rate, rho, h),
            tip_on_rolling_path(-1.0, xi, rate, rho, h),
        ];
        let loads = world.step(dt, &tips, &surfaces);
        let yaw = world.object_pose().rotation.angle();
        for (i, load) in loads.iter().enumerate() {
            let c = load.contact.expect("both tips touch throughout");
            assert!(!c.slipping, "slipped at t = {t}");
            worst_angle = worst_angle.max((c.angle_rad - yaw).abs());
            shear[i] = c.tangential_force_n;
        }
    }
    let pose = world.object_pose();
    let yaw = pose.rotation.angle();
    // The yaw follows the rolling path to 0.2 % of the 0.3 rad turn.
    assert!((yaw - xi_end).abs() < 6e-4, "yaw {yaw}");
    assert!(pose.translation.vector.norm() < 2e-5, "{pose}");
    // Each contact sits at θ = ξ.
    assert!(
        worst_angle < 1e-3,
        "contact angle off the yaw by {worst_angle}"
    );
    // The shear is the couple's, not a spring wound up by rolling (which would be
    // k_t·ρ·ξ = 1400 N).
    let couple_shear = 2.0 * rho * xi_end * GRIP_N / WIDTH_M;
    for s in shear {
        assert!(
            (s.abs() - couple_shear).abs() < 0.05 * couple_shear,
            "shear {s} vs {couple_shear}"
        );
    }
}
