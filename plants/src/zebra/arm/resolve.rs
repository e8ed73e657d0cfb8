//! From a tool-frame twist to joint-rate set-points: damped least squares, joint
//! position limits and joint velocity limits. This is what the Zebra-Zero's host PC
//! does each control period (§4.3.1: the host "calculat[es] the kinematics, Jacobian,
//! coordinate transformations" and sends joint velocities to the motor controllers).
//!
//! - **Damped least squares.** `q̇ = Σₖ σₖ / (σₖ² + λ²) · vₖ uₖᵀ ẋ` over the SVD
//!   `J = Σ σₖ uₖ vₖᵀ` of the tool Jacobian. The damping follows the smallest singular
//!   value σ_min of the joints in use (Nakamura's and Maciejewski's rule):
//!   `λ² = 0` while `σ_min ≥ ε`, `λ² = (1 − (σ_min/ε)²) · λ_max²` below it, so the
//!   solution is the exact inverse away from singularities and stays bounded (at most
//!   `|ẋ| / (2λ_max)` along the lost direction) at one. ε and λ_max are
//!   [`ArmConfig::singular_threshold`] and [`ArmConfig::max_damping`]; the Jacobian's
//!   rows mix m/rad and rad/rad, so ε is compared with the singular values as they come
//!   (a length scale of 1 m: the arm is about that big).
//! - **Position limits.** A joint within [`ArmConfig::limit_margin_rad`] of a limit
//!   whose rate would drive it further in is taken out (its column removed) and the
//!   twist is solved again without it, until no joint is blocked; the blocked joints
//!   are reported as a bitmask (bit `i` for joint `i + 1`).
//! - **Velocity limits.** If any rate exceeds its joint's limit, the whole rate vector
//!   is scaled down by the largest excess, keeping the twist's direction.

use nalgebra::{Matrix6, Vector6};

use super::config::{ArmConfig, N_JOINTS};
use super::kinematics::JointVector;

/// The joint-rate set-points for one control period.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Resolution {
    /// Joint rate set-points, rad/s.
    pub rates_rad_s: JointVector,
    /// The joints taken out at a position limit, bit `i` for joint `i + 1`.
    pub joints_at_limit: u8,
    /// Smallest singular value of the Jacobian of the joints in use.
    pub smallest_singular_value: f64,
    /// The damping factor λ applied.
    pub damping: f64,
    /// The factor (≤ 1) the rates were scaled by to respect the velocity limits.
    pub speed_scale: f64,
}

/// The damping factor λ for smallest singular value `sigma_min` (see the module docs).
pub fn damping_for(sigma_min: f64, threshold: f64, max_damping: f64) -> f64 {
    if sigma_min >= threshold {
        0.0
    } else {
        let ratio = (sigma_min / threshold).max(0.0);
        max_damping * (1.0 - ratio * ratio).sqrt()
    }
}

/// The damped least-squares rates for `twist` with the joints in `blocked` removed:
/// (rates, smallest singular value in use, λ).
fn solve(
    jacobian: &Matrix6<f64>,
    twist: &Vector6<f64>,
    blocked: u8,
    config: &ArmConfig,
) -> (JointVector, f64, f64) {
    let mut j = *jacobian;
    for i in 0..N_JOINTS {
        if blocked & (1 << i) != 0 {
            j.column_mut(i).fill(0.0);
        }
    }
    let svd = j.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return ([0.0; N_JOINTS], 0.0, config.max_damping);
    };
    let mut sorted = [0.0; N_JOINTS];
    sorted.copy_from_slice(svd.singular_values.as_slice());
    sorted.sort_unstable_by(|a, b| b.total_cmp(a));
    let in_use = N_JOINTS - blocked.count_ones() as usize;
    let sigma_min = if in_use == 0 { 0.0 } else { sorted[in_use - 1] };
    let lambda = damping_for(sigma_min, config.singular_threshold, config.max_damping);
    let mut rates = Vector6::zeros();
    for k in 0..N_JOINTS {
        let s = svd.singular_values[k];
        if s <= 1e-12 {
            continue;
        }
        let along = u.column(k).dot(twist) * s / (s * s + lambda * lambda);
        rates += v_t.row(k).transpose() * along;
    }
    let mut out = [0.0; N_JOINTS];
    for i in 0..N_JOINTS {
        out[i] = if blocked & (1 << i) != 0 || !rates[i].is_finite() {
            0.0
        } else {
            rates[i]
        };
    }
    (out, sigma_min, lambda)
}

/// The joint rates that give tool-frame `twist` (`vx vy vz wx wy wz`) at measured
/// joint angles `q_rad`, with the tool-frame Jacobian `jacobian` there (see the
/// module docs). Allocates nothing.
pub fn resolve_twist(
    jacobian: &Matrix6<f64>,
    q_rad: &JointVector,
    twist: &Vector6<f64>,
    config: &ArmConfig,
) -> Resolution {
    if twist.iter().any(|x| !x.is_finite()) {
        return Resolution {
            speed_scale: 1.0,
            ..Resolution::default()
        };
    }
    let mut blocked = 0u8;
    let (mut rates, mut sigma, mut lambda) = solve(jacobian, twist, blocked, config);
    for _ in 0..N_JOINTS {
        let mut newly = 0u8;
        for (i, joint) in config.joints.iter().enumerate() {
            let at_max = q_rad[i] >= joint.max_rad - config.limit_margin_rad && rates[i] > 0.0;
            let at_min = q_rad[i] <= joint.min_rad + config.limit_margin_rad && rates[i] < 0.0;
            if at_max || at_min {
                newly |= 1 << i;
            }
        }
        if newly == 0 {
            break;
        }
        blocked |= newly;
        (rates, sigma, lambda) = solve(jacobian, twist, blocked, config);
    }
    let mut scale: f64 = 1.0;
    for (rate, joint) in rates.iter().zip(&config.joints) {
        if rate.abs() > joint.max_speed_rad_s {
            scale = scale.min(joint.max_speed_rad_s / rate.abs());
        }
    }
    Resolution {
        rates_rad_s: rates.map(|r| r * scale),
        joints_at_limit: blocked,
        smallest_singular_value: sigma,
        damping: lambda,
        speed_scale: scale,
    }
}
