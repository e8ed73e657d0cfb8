//! One joint's drive train, integrated at the physics step: a velocity servo on the
//! motor, Coulomb and viscous friction with exact stick on the motor side, a gear with
//! backlash and stiffness, and the link with its bearing friction and the external
//! torque the world's loads put on it.
//!
//! All angles are at the joint's output: the motor angle is the encoder's (on the motor
//! side, so the backlash between motor and link is invisible to it, as on the real arm,
//! whose encoders sit on the motor shafts).
//!
//! - **Servo** (one motor control IC per joint, §4.3.1, in velocity mode): a PI loop on
//!   the motor velocity, `τ = K_v (ω_ref − ω_m) + K_i (θ_ref − θ_m)`, where
//!   `θ_ref = ∫ω_ref` is the integrated set-point, limited to ±τ_max (the reference is
//!   pulled back so the integral never winds beyond what the limit can deliver). The
//!   integral is what makes a commanded rotation end where it was asked to in spite
//!   of friction — up to the friction dead band `c / K_i`, where the servo torque left
//!   by a small error no longer overcomes the Coulomb level and the motor sticks.
//! - **Gravity** is compensated by the controller (the real controller does): the
//!   links feel no weight, only the world's loads.
//! - **Gear**: the teeth engage outside a dead zone of total width `b` around zero
//!   motor–link deflection, then transmit `k·(|δ| − b/2) + d·δ̇` (pushing only); inside
//!   it the link is free of the motor.
//! - **Integration**: semi-implicit (symplectic) Euler. The servo's damping and the
//!   friction are taken implicitly — each velocity is the exact minimiser of the step's
//!   1-D Coulomb problem (stick when the impulse is within the Coulomb bound), as in
//!   the planar hand's `implicit_coulomb_step` — and the gear explicitly, stable while
//!   `√(k (1/J_m + 1/J_l))·dt < 2` (the defaults at 0.5 ms: ≤ 0.5).

use super::config::JointConfig;

/// One step's velocity under Coulomb friction with exact stick: the `v` minimising
/// `½ a v² − b v + c |v|` (`a > 0` the inertia plus implicit damping, `b` the momentum
/// plus every other impulse, `c` the Coulomb impulse bound). Non-finite input gives 0.
pub fn coulomb_step(a: f64, b: f64, c: f64) -> f64 {
    if !(a > 0.0 && b.is_finite() && c.is_finite()) || b.abs() <= c {
        0.0
    } else {
        (b - c * b.signum()) / a
    }
}

/// The state of one joint's drive train.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointDrive {
    /// Motor (encoder) angle at the output, rad.
    pub motor_rad: f64,
    /// Motor velocity at the output, rad/s.
    pub motor_rad_s: f64,
    /// Link angle, rad.
    pub link_rad: f64,
    /// Link velocity, rad/s.
    pub link_rad_s: f64,
    /// The servo's integrated set-point, rad.
    pub reference_rad: f64,
    /// Torque the gear passes to the link, N·m (last step).
    pub gear_torque_nm: f64,
    /// Servo torque, N·m (last step).
    pub servo_torque_nm: f64,
}

impl JointDrive {
    /// At rest at `angle_rad`, the link in the middle of the backlash.
    pub fn at_rest(angle_rad: f64) -> Self {
        JointDrive::at_rest_in_backlash(angle_rad, 0.0)
    }

    /// At rest with the motor (encoder) and the servo's reference at `angle_rad` and
    /// the link `link_offset_rad` from it (inside the backlash for `|offset| ≤ b/2`:
    /// then the gear passes no torque and the link's bearing friction holds it there).
    pub fn at_rest_in_backlash(angle_rad: f64, link_offset_rad: f64) -> Self {
        JointDrive {
            motor_rad: angle_rad,
            link_rad: angle_rad + link_offset_rad,
            reference_rad: angle_rad,
            ..JointDrive::default()
        }
    }

    /// The gear's torque on the link at the current state, N·m.
    fn gear_torque(&self, c: &JointConfig) -> f64 {
        let deflection = self.motor_rad - self.link_rad;
        let half = 0.5 * c.backlash_rad;
        let engaged = if deflection > half {
            deflection - half
        } else if deflection < -half {
            deflection + half
        } else {
            return 0.0;
        };
        let torque = c.gear_stiffness_nm_per_rad * engaged
            + c.gear_damping_nm_s * (self.motor_rad_s - self.link_rad_s);
        // Teeth push, never pull: damping cannot make a separating mesh stick.
        if torque * engaged < 0.0 { 0.0 } else { torque }
    }

    /// One physics step of `dt_s` with motor rate set-point `rate_ref_rad_s` and
    /// `external_torque_nm` on the link. The set-point never leads the servo past the
    /// joint's limits.
    pub fn step(
        &mut self,
        c: &JointConfig,
        rate_ref_rad_s: f64,
        external_torque_nm: f64,
        dt_s: f64,
    ) {
        let rate_ref = if rate_ref_rad_s.is_finite() {
            rate_ref_rad_s
        } else {
            0.0
        };
        let external = if external_torque_nm.is_finite() {
            external_torque_nm
        } else {
            0.0
        };
        self.reference_rad = (self.reference_rad + rate_ref * dt_s).clamp(c.min_rad, c.max_rad);
        // Anti-windup: the integral holds at most what the torque limit delivers.
        if c.integral_gain_nm_per_rad > 0.0 {
            let most = c.torque_limit_nm / c.integral_gain_nm_per_rad;
            let error = (self.reference_rad - self.motor_rad).clamp(-most, most);
            self.reference_rad = self.motor_rad + error;
        }
        let error = self.reference_rad - self.motor_rad;
        let gear = self.gear_torque(c);
        let friction = c.coulomb_friction_nm * dt_s;
        let (kv, ki) = (c.velocity_gain_nm_s, c.integral_gain_nm_per_rad);
        // The servo implicit in the new motor velocity (θ⁺ = θ + dt·ω⁺).
        let a = c.motor_inertia_kg_m2 + dt_s * (c.viscous_friction_nm_s + kv + ki * dt_s);
        let b =
            c.motor_inertia_kg_m2 * self.motor_rad_s + dt_s * (kv * rate_ref + ki * error - gear);
        let mut motor = coulomb_step(a, b, friction);
        let mut servo = kv * (rate_ref - motor) + ki * (error - dt_s * motor);
        if servo.abs() > c.torque_limit_nm {
            servo = servo.clamp(-c.torque_limit_nm, c.torque_limit_nm);
            let a = c.motor_inertia_kg_m2 + dt_s * c.viscous_friction_nm_s;
            let b = c.motor_inertia_kg_m2 * self.motor_rad_s + dt_s * (servo - gear);
            motor = coulomb_step(a, b, friction);
        }
        let link = coulomb_step(
            c.link_inertia_kg_m2,
            c.link_inertia_kg_m2 * self.link_rad_s + dt_s * (gear + external),
            c.link_friction_nm * dt_s,
        );
        self.motor_rad_s = motor;
        self.link_rad_s = link;
        self.motor_rad += dt_s * motor;
        self.link_rad += dt_s * link;
        self.gear_torque_nm = gear;
        self.servo_torque_nm = servo;
    }
}
