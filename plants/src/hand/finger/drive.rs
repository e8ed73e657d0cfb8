//! One finger's direct-drive joint dynamics: inertia, Coulomb and viscous friction, the
//! motor amplifiers' saturation and command quantisation, and the world's load.
//!
//! **Mass model.** `M(q) = diag(I₁, I₂) + m_tip·JᵀJ`: each motor's rotor with the links
//! it turns (and their counterweights) lumped into one constant inertia per joint, plus
//! the fingertip (sensor, bracket and the distal link's share) as a point mass at the tip
//! centre. The equation of motion is
//!
//! ```text
//! M(q)·q̈ + m_tip·Jᵀ·J̇q̇ = τ_motor + Jᵀ·f_load − B·q̇ − τ_friction
//! ```
//!
//! With the defaults the mass reflected to the fingertip at home is
//! `m_tip + I/l² = 0.03 + 2.5e-4/0.08² ≈ 0.069 kg` in every direction.
//!
//! **Gravity.** The linkage is counterbalanced (as direct-drive fingers are, so the
//! motors spend no torque holding the arm up): gravity puts no torque on the joints in
//! either plane, and the servo needs no gravity model. The counterweights' inertia is in
//! `I`. Only the grasped object's weight loads the fingers, through the world.
//!
//! **Friction** is per joint: viscous `B·q̇` and Coulomb with true stick (see
//! [`super::friction`]). Both are given as fingertip equivalents at home (see
//! [`DriveConfig`]).
//!
//! **Amplifiers.** The torque command is quantised by a signed converter of
//! `dac_bits` bits spanning ± the peak torque (12 bits: 2048 counts each way), which also
//! saturates it. The torques are held between servo ticks.
//!
//! **Integration.** Semi-implicit Euler: the velocity update takes viscous damping and
//! Coulomb friction implicitly (exact stick, unconditionally stable in the damping) and
//! everything else explicitly; the angle then moves with the new velocity (symplectic,
//! so a spring held by the servo or the world's rubber neither gains nor loses energy
//! from the integrator at the 0.1–0.5 ms physics step).

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use super::friction::implicit_coulomb_step;
use super::linkage::Linkage;

/// The fingers' drive parameters (both fingers alike).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DriveConfig {
    /// Inertia about each motor axis of the rotor and the links and counterweights it
    /// turns, kg·m² (≥ 0). Default 2.5e-4 (a 60 mm brushless rotor plus aluminium links).
    pub joint_inertia_kg_m2: Vector2<f64>,
    /// Mass of the fingertip as a point at the tip centre, kg (≥ 0; with the joint
    /// inertia the mass reflected to the tip must be positive). Default 0.03.
    pub tip_mass_kg: f64,
    /// Coulomb friction of each joint as the fingertip force along base x that just
    /// balances it at home, N (≥ 0). Default 0.1 (the thesis's 0.1 N); the thesis's
    /// "added friction" is 0.4–0.8.
    pub coulomb_friction_at_tip_n: f64,
    /// Viscous friction of each joint as the fingertip damping it gives at home,
    /// N·s/m (≥ 0): joint damping `b·|Jᵢ|²` for column `i` of the home Jacobian. Default
    /// 0.2 (bearings and motor eddy currents, small against the servo's damping).
    pub viscous_friction_at_tip_n_s_m: f64,
    /// Peak fingertip force along base x at home, N (> 0): each joint's torque limit is
    /// the torque this force needs there. Default 3.5 (the thesis's peak).
    pub peak_tip_force_n: f64,
    /// Bits of the signed torque command converter (0 = an ideal converter; at most
    /// 24). Default 12: a resolution of 3.5 N / 2048 = 0.0017 N at the fingertip.
    pub dac_bits: u32,
}

impl Default for DriveConfig {
    fn default() -> Self {
        DriveConfig {
            joint_inertia_kg_m2: Vector2::new(2.5e-4, 2.5e-4),
            tip_mass_kg: 0.03,
            coulomb_friction_at_tip_n: 0.1,
            viscous_friction_at_tip_n_s_m: 0.2,
            peak_tip_force_n: 3.5,
            dac_bits: 12,
        }
    }
}

/// The drive's parameters referred to the joints (computed once from the config).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointParameters {
    /// Constant part of the joint inertia, kg·m².
    pub inertia_kg_m2: Vector2<f64>,
    /// Fingertip point mass, kg.
    pub tip_mass_kg: f64,
    /// Coulomb friction torque per joint, N·m.
    pub coulomb_n_m: Vector2<f64>,
    /// Viscous friction per joint, N·m·s/rad.
    pub viscous_n_m_s: Vector2<f64>,
    /// Torque limit per joint, N·m.
    pub peak_n_m: Vector2<f64>,
    /// Torque per converter count per joint, N·m (0: ideal converter).
    pub resolution_n_m: Vector2<f64>,
    /// Counts each way of the converter (0: ideal).
    pub counts: f64,
}

impl JointParameters {
    /// Refers `config` to the joints at `linkage`'s home configuration `home_rad`.
    pub fn new(config: &DriveConfig, linkage: &Linkage, home_rad: Vector2<f64>) -> Self {
        let j = linkage.jacobian_in_finger(home_rad);
        // Torques a unit fingertip force along x needs at home (|Jᵀ·x̂|).
        let per_newton_x = Vector2::new(j[(0, 0)].abs(), j[(0, 1)].abs());
        let column_sq = Vector2::new(j.column(0).norm_squared(), j.column(1).norm_squared());
        let peak = per_newton_x * config.peak_tip_force_n;
        let counts = if config.dac_bits == 0 {
            0.0
        } else {
            2f64.powi(config.dac_bits.min(24) as i32 - 1)
        };
        JointParameters {
            inertia_kg_m2: config.joint_inertia_kg_m2,
            tip_mass_kg: config.tip_mass_kg,
            coulomb_n_m: per_newton_x * config.coulomb_friction_at_tip_n,
            viscous_n_m_s: column_sq * config.viscous_friction_at_tip_n_s_m,
            peak_n_m: peak,
            resolution_n_m: if counts > 0.0 {
                peak / counts
            } else {
                Vector2::zeros()
            },
            counts,
        }
    }

    /// The torque the amplifiers deliver for a requested torque: saturated at the peak,
    /// quantised to the converter (counts −2ⁿ⁻¹ … 2ⁿ⁻¹ − 1). Non-finite requests give 0.
    pub fn amplify(&self, request_n_m: Vector2<f64>) -> Vector2<f64> {
        Vector2::from_fn(|i, _| {
            let r = if request_n_m[i].is_finite() {
                request_n_m[i]
            } else {
                0.0
            };
            let peak = self.peak_n_m[i];
            let step = self.resolution_n_m[i];
            if step > 0.0 {
                (r / step).round().clamp(-self.counts, self.counts - 1.0) * step
            } else {
                r.max(-peak).min(peak)
            }
        })
    }
}

/// One finger's joint state, integrated under the held motor torque and the load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// Joint angles, rad.
    pub q_rad: Vector2<f64>,
    /// Joint velocities, rad/s.
    pub qd_rad_s: Vector2<f64>,
    /// Motor torque delivered (held since the last servo tick), N·m.
    pub motor_n_m: Vector2<f64>,
}

impl Drive {
    /// At rest at `q_rad`, motors off.
    pub fn at_rest(q_rad: Vector2<f64>) -> Self {
        Drive {
            q_rad,
            qd_rad_s: Vector2::zeros(),
            motor_n_m: Vector2::zeros(),
        }
    }

    /// Joint inertia `M(q)`, kg·m².
    pub fn inertia(&self, linkage: &Linkage, p: &JointParameters) -> Matrix2<f64> {
        let j = linkage.jacobian_in_finger(self.q_rad);
        Matrix2::from_diagonal(&p.inertia_kg_m2) + j.transpose() * j * p.tip_mass_kg
    }

    /// One step of `dt_s` under `load_on_tip_in_base_n` (the world's force on the tip).
    /// A non-finite load is taken as none; a non-positive or non-finite step does nothing.
    pub fn step(
        &mut self,
        linkage: &Linkage,
        p: &JointParameters,
        load_on_tip_in_base_n: Vector2<f64>,
        dt_s: f64,
    ) {
        if !(dt_s > 0.0 && dt_s.is_finite()) {
            return;
        }
        let load = if load_on_tip_in_base_n.iter().all(|f| f.is_finite()) {
            linkage.base_to_finger(load_on_tip_in_base_n)
        } else {
            Vector2::zeros()
        };
        let (j, centripetal) = linkage.jacobian_and_centripetal(self.q_rad, self.qd_rad_s);
        let jt = j.transpose();
        let m = Matrix2::from_diagonal(&p.inertia_kg_m2) + jt * j * p.tip_mass_kg;
        let torque = self.motor_n_m + jt * (load - centripetal * p.tip_mass_kg);
        let a = m + Matrix2::from_diagonal(&(p.viscous_n_m_s * dt_s));
        let b = m * self.qd_rad_s + torque * dt_s;
        let qd = implicit_coulomb_step(&a, &b, &(p.coulomb_n_m * dt_s));
        if qd.iter().all(|v| v.is_finite()) {
            self.qd_rad_s = qd;
            self.q_rad += qd * dt_s;
        } else {
            self.qd_rad_s = Vector2::zeros();
        }
    }
}
