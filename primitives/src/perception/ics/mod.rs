//! Intrinsic contact sensing (§3.3): the contact location on a cylindrical fingertip
//! from the planar force and moment its force/torque sensor measures.
//!
//! The object is assumed to touch the fingertip at a single point and transmit no
//! torque, so the measured moment is the contact force's alone (eq 3.3–3.4); the
//! force's line of action then meets the fingertip's circle (eq 3.5) where the contact
//! is.
//!
//! # Sign conventions, and eq 3.7 as printed
//!
//! The wrench is a [`PlanarWrench`]: the force the object applies *on the fingertip*
//! (pointing into it, r·f < 0), in the fingertip frame (x along the outward normal at
//! θ = 0, y along increasing θ), and its moment about the cylinder axis,
//! m = x·f_y − y·f_x (eq 3.4) for the contact point (x, y) = r(cos θ, sin θ).
//!
//! Writing the force as f·(cos ψ, sin ψ), eq 3.6 holds as printed: m = f·r·sin(ψ − θ).
//! Its two roots are the line of action's two intersections with the circle, θ = ψ − asin(m/(f·r)) and
//! θ = ψ − π + asin(m/(f·r)). Only the second has the force pointing into the fingertip
//! (r·f < 0, the thesis's condition), so in these conventions the contact angle is
//!
//! θ = atan2(−f_y, −f_x) + asin(m / (f·r)).
//!
//! Eq 3.7 as printed, θ = atan(f_y/f_x) − asin(m/(f·r)), has the other sign on the
//! asin: taken with atan2 it is the first root, behind the contact (θ + π − 2β, with β
//! the force's angle from the inward normal, positive towards +θ); with the
//! principal-value arctan (f_x < 0 here) it is θ − 2β, right only without shear.
//! Eq 3.7 is right for the wrench the fingertip applies on the object, (−f, −m):
//! with f' = −f and m' = −m it reads θ = atan2(f'_y, f'_x) − asin(m'/(f·r)), the
//! formula above. The tests check the formula against eq 3.4 for many θ and β.

mod error_bound;
#[cfg(test)]
mod tests;

use deft_framework::PlanarWrench;
use serde::{Deserialize, Serialize};

pub use error_bound::{ics_error_bound, ics_partials};

/// Outer radius of the planar hand's cylindrical fingertips, m (§3.4.1).
pub const FINGERTIP_RADIUS_M: f64 = 0.0157;

/// Force below which ICS does not answer, N, unless told otherwise. At initial contact
/// the signal is at the noise level and the inertial forces of the approach dominate
/// (Fig 3.9); with the fingertip sensor's default noise the arc noise is about 0.5 mm
/// at 0.5 N (it falls as 1/f).
pub const DEFAULT_MIN_FORCE_N: f64 = 0.5;

/// Where the contact is, from the fingertip's force and moment.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IcsContact {
    /// Contact angle θ from the fingertip's x axis, positive towards +y, rad, in (−π, π].
    pub theta_rad: f64,
    /// Arc length r·θ along the fingertip's surface from θ = 0, m.
    pub arc_m: f64,
    /// Magnitude of the contact force, N.
    pub force_n: f64,
    /// Component of the force pressing into the surface at the contact, N (> 0).
    pub normal_force_n: f64,
    /// Component of the force along the surface at the contact, towards +θ, N (shear).
    pub tangential_force_n: f64,
}

/// Why ICS gave no contact location.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IcsError {
    /// The force is below the threshold (or not finite): at these levels the location
    /// is noise (§3.5: "the ICS algorithm should be thresholded").
    BelowThreshold {
        /// The measured force magnitude, N.
        force_n: f64,
        /// The threshold, N.
        min_force_n: f64,
    },
    /// |m/(f·r)| ≥ 1: the force's line of action misses the fingertip, so no single
    /// contact on its surface explains the wrench (a torque is transmitted, or the
    /// sensor or the radius is off).
    MomentTooLarge {
        /// m/(f·r).
        ratio: f64,
    },
    /// The fingertip radius is not positive and finite.
    InvalidRadius {
        /// The radius given, m.
        radius_m: f64,
    },
}

impl std::fmt::Display for IcsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            IcsError::BelowThreshold {
                force_n,
                min_force_n,
            } => write!(
                f,
                "ICS: force {force_n} N is below the {min_force_n} N threshold"
            ),
            IcsError::MomentTooLarge { ratio } => write!(
                f,
                "ICS: |m/(f r)| = {} ≥ 1, the line of action misses the fingertip",
                ratio.abs()
            ),
            IcsError::InvalidRadius { radius_m } => {
                write!(f, "ICS: fingertip radius {radius_m} m must be positive")
            }
        }
    }
}

impl std::error::Error for IcsError {}

/// ICS parameters: what a task file names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ics {
    /// Radius of the fingertip surface the contact is on, m (the outer radius).
    pub radius_m: f64,
    /// Force below which no location is given, N.
    pub min_force_n: f64,
}

impl Default for Ics {
    /// The planar hand's fingertip (15.7 mm) with [`DEFAULT_MIN_FORCE_N`].
    fn default() -> Self {
        Ics {
            radius_m: FINGERTIP_RADIUS_M,
            min_force_n: DEFAULT_MIN_FORCE_N,
        }
    }
}

impl Ics {
    /// The contact location for `wrench` (see [`ics_contact`]).
    pub fn locate(&self, wrench: &PlanarWrench) -> Result<IcsContact, IcsError> {
        ics_contact(wrench, self.radius_m, self.min_force_n)
    }
}

/// The contact location on a fingertip of radius `radius_m` that explains `wrench`
/// (eq 3.7 in the conventions of the module docs), or why there is none: the force is
/// below `min_force_n`, or |m/(f·r)| ≥ 1.
pub fn ics_contact(
    wrench: &PlanarWrench,
    radius_m: f64,
    min_force_n: f64,
) -> Result<IcsContact, IcsError> {
    if !(radius_m.is_finite() && radius_m > 0.0) {
        return Err(IcsError::InvalidRadius { radius_m });
    }
    let PlanarWrench { fx_n, fy_n, m_nm } = *wrench;
    // Not `hypot`: forces are nowhere near overflow, and sqrt is several times faster.
    let force_n = (fx_n * fx_n + fy_n * fy_n).sqrt();
    if !(force_n.is_finite() && force_n > 0.0 && force_n >= min_force_n) {
        return Err(IcsError::BelowThreshold {
            force_n,
            min_force_n,
        });
    }
    let ratio = m_nm / (force_n * radius_m);
    if ratio.is_nan() || ratio.abs() >= 1.0 {
        return Err(IcsError::MomentTooLarge { ratio });
    }
    // m = f·r·sin β with β the force's angle from the inward normal (positive towards
    // +θ), so the outward normal is the direction opposite the force turned on by β.
    let beta = ratio.asin();
    let theta = wrap(f64::atan2(-fy_n, -fx_n) + beta);
    Ok(IcsContact {
        theta_rad: theta,
        arc_m: radius_m * theta,
        force_n,
        normal_force_n: force_n * (1.0 - ratio * ratio).sqrt(),
        tangential_force_n: force_n * ratio,
    })
}

/// `a` wrapped into (−π, π].
fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if a > PI {
        a - TAU
    } else if a <= -PI {
        a + TAU
    } else {
        a
    }
}
