//! The fingertip velocity servo (`ControlMode::Velocity`): the command's tool-frame twist
//! and grip rate become a velocity per fingertip, integrated into a set-point per tip
//! that a fingertip stiffness holds:
//!
//! ```text
//! f = K·(x_set − x) + B·(v_set − v),   τ = Jᵀ·f          (per tip, base frame)
//! ```
//!
//! **Tool frame.** Origin midway between the two set-points, y along the line from
//! finger 1's set-point to finger 0's (the jaw), x that line turned a quarter turn
//! clockwise (base x when the tips are level), z out of the plane. Tip `i` moves with
//! `v_o + ω × r_i ± (grip/2)·ŷ`, `r_i` from the origin to its set-point, `+` for finger 0:
//! a positive grip opens the jaw. The frame comes from the set-points rather than the
//! measured tips so sensor noise does not turn into set-point motion.
//!
//! **Sampled-data limit.** The gains act through a 500 Hz zero-order hold on a tip of
//! reflected mass `m`. For that loop with an ideal velocity and no friction the sampled
//! system is stable only while `K·T/2 < B < 2m/T`: with the default `m ≈ 0.069 kg` and
//! `T = 2 ms`, `B = 5 N·s/m` goes unstable above `K ≈ 5000 N/m` (ω·T ≈ 0.55; the 150 Hz
//! velocity amplifier's lag brings it nearer 4500), and no damping makes `K` above
//! `4m/T² ≈ 69 000 N/m` stable. Joint Coulomb friction moves the onset for finite kicks
//! up (the dead band swallows small oscillations). The tests check both sides.
//!
//! **Anti-windup.** After each update the set-point's lead over the measured tip is
//! clipped to `max_set_point_lead_m`, so a tip blocked by an object pushes with at most
//! `K·lead` (plus damping) and backs off at once when the command reverses.

use nalgebra::Vector2;
use serde::Serialize;

use deft_framework::{Axis, Command};

use crate::hand::tip::TipState;

/// The fingertip stiffness controller's gains (both fingers alike).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TipStiffnessConfig {
    /// Stiffness along base x and y, N/m (≥ 0). Default (300, 300): ω = 66 rad/s with
    /// the 0.069 kg reflected mass, well inside the 500 Hz servo's stable range.
    pub stiffness_n_m: Vector2<f64>,
    /// Damping along base x and y, N·s/m (≥ 0). Default (5, 5): ζ ≈ 0.55.
    pub damping_n_s_m: Vector2<f64>,
    /// Largest lead of a set-point over its measured tip, m (≥ 0). Default 0.005: a
    /// blocked tip pushes with at most 1.5 N at the default stiffness.
    pub max_set_point_lead_m: f64,
}

impl Default for TipStiffnessConfig {
    fn default() -> Self {
        TipStiffnessConfig {
            stiffness_n_m: Vector2::new(300.0, 300.0),
            damping_n_s_m: Vector2::new(5.0, 5.0),
            max_set_point_lead_m: 0.005,
        }
    }
}

/// The velocity servo's state: one set-point per tip.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipVelocityServo {
    /// Set-point of each tip centre, base frame, m.
    pub set_point_m: [Vector2<f64>; 2],
}

impl TipVelocityServo {
    /// Starts holding the tips where they are measured to be.
    pub fn enter(&mut self, measured: &[TipState; 2]) {
        self.set_point_m = [measured[0].centre_m, measured[1].centre_m];
    }

    /// One servo tick of `period_s`: moves the set-points by the command and returns the
    /// force each tip should exert, base frame, N.
    pub fn tick(
        &mut self,
        config: &TipStiffnessConfig,
        command: &Command,
        measured: &[TipState; 2],
        period_s: f64,
    ) -> [Vector2<f64>; 2] {
        let v_set = tip_velocities(command, &self.set_point_m);
        let mut force_n = [Vector2::zeros(); 2];
        for i in 0..2 {
            let x = measured[i].centre_m;
            let mut set = self.set_point_m[i] + v_set[i] * period_s;
            let lead = set - x;
            let norm = lead.norm();
            if norm > config.max_set_point_lead_m {
                set = x + lead * (config.max_set_point_lead_m / norm);
            }
            if set.iter().all(|s| s.is_finite()) {
                self.set_point_m[i] = set;
            }
            let error = self.set_point_m[i] - x;
            let rate_error = v_set[i] - measured[i].velocity_m_s;
            force_n[i] = config.stiffness_n_m.component_mul(&error)
                + config.damping_n_s_m.component_mul(&rate_error);
        }
        force_n
    }
}

/// The velocity of each tip for the command's `vx vy wz grip` with the tips at
/// `tips_m` (see the module docs). Non-finite command entries count as zero.
pub fn tip_velocities(command: &Command, tips_m: &[Vector2<f64>; 2]) -> [Vector2<f64>; 2] {
    let axis = |a: Axis| {
        let v = command.velocity[a.index()];
        if v.is_finite() { v } else { 0.0 }
    };
    let (vx, vy, wz, grip) = (
        axis(Axis::Vx),
        axis(Axis::Vy),
        axis(Axis::Wz),
        axis(Axis::Grip),
    );
    let jaw = tips_m[0] - tips_m[1];
    let y_axis = jaw.try_normalize(1e-9).unwrap_or_else(Vector2::y);
    let x_axis = Vector2::new(y_axis.y, -y_axis.x);
    let origin = 0.5 * (tips_m[0] + tips_m[1]);
    let v_origin = x_axis * vx + y_axis * vy;
    let mut v = [Vector2::zeros(); 2];
    for (i, sign) in [(0, 1.0), (1, -1.0)] {
        let r = tips_m[i] - origin;
        v[i] = v_origin + Vector2::new(-r.y, r.x) * wz + y_axis * (sign * 0.5 * grip);
    }
    v
}
