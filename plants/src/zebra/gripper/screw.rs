//! The screw gripper's mechanism, integrated at the physics step.
//!
//! The motor angle φ at the screw sets the opening, `s = s₀ + r·φ` with
//! `r = lead / 2π`. The jaws are rigid on the screw: the fingertips' rubber is the
//! compliance (the world's penetration contact). The jaw force `Q` is the generalised
//! force on the opening, half the sum of the two jaws' outward forces (virtual work:
//! each jaw moves half the opening change), positive when the object pushes the jaws
//! apart. Through the screw it puts `Q·r` on the motor, plus a friction whose Coulomb
//! level grows with the load, `|Q|·r·(1/η − 1)` (the thread's friction at efficiency
//! η). Driving the jaws closed thus takes `Q·r/η`; a jaw force alone can never turn
//! the motor, because for η ≤ 0.5 the friction it raises is at least its own torque:
//! the screw is self-locking, and the jaws hold when the motor stops.
//!
//! The motor is a velocity servo `τ = K_v (ω_ref − ω)`, limited to ±τ_max, on a rotor
//! of inertia `J`. After a stop command the rotor's momentum carries the jaws on for
//! about `J / K_v` (braked by the servo, the friction and the jaw force); with `J → 0`
//! they stop at once. Integration is semi-implicit with the servo's damping and the
//! Coulomb friction taken implicitly ([`coulomb_step`]), so `J = 0` is exact.

use super::config::GripperConfig;
use crate::zebra::arm::coulomb_step;

/// The gripper's state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScrewGripper {
    /// Jaw opening (between the fingertips' contact surfaces), m.
    pub opening_m: f64,
    /// Motor velocity at the screw, rad/s (opening rate = `r`·this).
    pub motor_rad_s: f64,
    /// Servo torque, N·m (last step).
    pub motor_torque_nm: f64,
}

impl ScrewGripper {
    /// At rest with `opening_m` (clamped to the limits).
    pub fn at_rest(config: &GripperConfig, opening_m: f64) -> Self {
        ScrewGripper {
            opening_m: opening_m.clamp(config.min_opening_m, config.max_opening_m),
            ..ScrewGripper::default()
        }
    }

    /// Jaw opening rate, m/s.
    pub fn opening_rate_m_s(&self, config: &GripperConfig) -> f64 {
        self.motor_rad_s * config.opening_per_rad_m()
    }

    /// One physics step of `dt_s`: `rate_ref_m_s` the opening-rate set-point (positive
    /// opens; limited to the gripper's speed), `jaw_force_n` the generalised jaw force
    /// (positive pushes the jaws apart).
    pub fn step(&mut self, c: &GripperConfig, rate_ref_m_s: f64, jaw_force_n: f64, dt_s: f64) {
        let r = c.opening_per_rad_m();
        let rate = if rate_ref_m_s.is_finite() {
            rate_ref_m_s
        } else {
            0.0
        };
        let q = if jaw_force_n.is_finite() {
            jaw_force_n
        } else {
            0.0
        };
        let omega_ref = rate.clamp(-c.max_speed_m_s, c.max_speed_m_s) / r;
        let load = q * r;
        let friction = dt_s * (c.coulomb_friction_nm + q.abs() * r * (1.0 / c.efficiency - 1.0));
        let j = c.motor_inertia_kg_m2;
        let kv = c.velocity_gain_nm_s;
        let a = j + dt_s * (c.viscous_friction_nm_s + kv);
        let b = j * self.motor_rad_s + dt_s * (kv * omega_ref + load);
        let mut omega = coulomb_step(a, b, friction);
        let mut torque = kv * (omega_ref - omega);
        if torque.abs() > c.torque_limit_nm {
            torque = torque.clamp(-c.torque_limit_nm, c.torque_limit_nm);
            let a = j + dt_s * c.viscous_friction_nm_s;
            let b = j * self.motor_rad_s + dt_s * (torque + load);
            // A massless rotor at its torque limit: the jaws move as fast as the
            // friction and load let the limit turn them (a = 0 would divide by 0).
            omega = if a > 0.0 {
                coulomb_step(a, b, friction)
            } else {
                0.0
            };
        }
        // Back EMF: the motor's no-load speed, twice the servo's speed limit.
        let no_load = 2.0 * c.max_speed_m_s / r;
        omega = omega.clamp(-no_load, no_load);
        self.motor_torque_nm = torque;
        let opening = self.opening_m + r * omega * dt_s;
        // The jaws' mechanical end stops.
        if opening <= c.min_opening_m || opening >= c.max_opening_m {
            self.opening_m = opening.clamp(c.min_opening_m, c.max_opening_m);
            self.motor_rad_s = 0.0;
        } else {
            self.opening_m = opening;
            self.motor_rad_s = omega;
        }
    }
}
