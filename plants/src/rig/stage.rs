//! The two-axis stage: velocity commands tracked at a bounded acceleration.

use nalgebra::Vector2;

use super::config::StageConfig;

/// The stage's kinematic state, base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Stage {
    /// Position of the fingertip's reference surface point, m.
    pub position_m: Vector2<f64>,
    /// Velocity, m/s.
    pub velocity_m_s: Vector2<f64>,
    /// Mean acceleration over the last step, m/s² (what the rate limiter applied).
    pub acceleration_m_s2: Vector2<f64>,
}

impl Stage {
    /// At rest at the configured start.
    pub fn initial(config: &StageConfig) -> Self {
        Stage {
            position_m: Vector2::from(config.initial_position_m),
            velocity_m_s: Vector2::zeros(),
            acceleration_m_s2: Vector2::zeros(),
        }
    }

    /// One step of `dt_s` towards the commanded velocity: the command is limited to the
    /// top speed (keeping its direction), the velocity moves towards it by at most
    /// `max_acceleration·dt` (keeping the direction of the change, so a corner of a
    /// square path accelerates at the limit along the diagonal), and the position
    /// integrates the velocity by the trapezoidal rule (exact for constant acceleration).
    pub fn step(&mut self, command_m_s: Vector2<f64>, dt_s: f64, config: &StageConfig) {
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        let mut target = command_m_s.map(finite);
        let speed = target.norm();
        if speed > config.max_speed_m_s {
            target *= config.max_speed_m_s / speed;
        }
        let mut change = target - self.velocity_m_s;
        let limit = config.max_acceleration_m_s2 * dt_s;
        let asked = change.norm();
        if asked > limit {
            change *= limit / asked;
        }
        let previous = self.velocity_m_s;
        self.velocity_m_s += change;
        self.acceleration_m_s2 = change / dt_s;
        self.position_m += 0.5 * (previous + self.velocity_m_s) * dt_s;
    }
}
