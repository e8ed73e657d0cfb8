//! What the physics tests share: fingertip surfaces, tips far away, and stepping.

use nalgebra::Vector2;

use crate::hand::tip::{TipLoad, TipState, TipSurface};
use crate::hand::world::World;

/// The "point" fingertip: 2 mm rubber edge.
pub fn point_tip(friction_coefficient: f64) -> TipSurface {
    TipSurface {
        radius_m: 0.002,
        normal_stiffness_n_m: 5000.0,
        normal_damping_n_s_m: 5.0,
        tangential_stiffness_n_m: 3000.0,
        friction_coefficient,
    }
}

/// The tactile cylinder: 15.7 mm radius.
pub fn cylinder_tip(friction_coefficient: f64) -> TipSurface {
    TipSurface {
        radius_m: 0.0157,
        ..point_tip(friction_coefficient)
    }
}

/// A tip resting at `centre_m`.
pub fn tip_at(centre_m: Vector2<f64>) -> TipState {
    TipState {
        centre_m,
        velocity_m_s: Vector2::zeros(),
    }
}

/// Both tips well away from anything.
pub fn tips_away() -> [TipState; 2] {
    [
        tip_at(Vector2::new(1.0, 1.0)),
        tip_at(Vector2::new(1.0, -1.0)),
    ]
}

/// Steps the world `n` times with the tips and surfaces fixed.
pub fn run(
    world: &mut World,
    dt_s: f64,
    n: usize,
    tips: &[TipState; 2],
    surfaces: &[TipSurface; 2],
) -> [TipLoad; 2] {
    let mut loads = [TipLoad::default(); 2];
    for _ in 0..n {
        loads = world.step(dt_s, tips, surfaces);
    }
    loads
}
