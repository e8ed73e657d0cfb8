//! What touches the fingertip, and the Hertz contact patch it makes in the skin.
//!
//! # The patch
//!
//! The skin is loaded over a patch, not at a point, and the patch grows with the load.
//! For a convex object tip (principal radii `r_arc`, `r_axial`) on the convex cylinder
//! (radius `R` around the arc, flat along the axis), Hertz theory gives an elliptical
//! patch with relative radii `R′ = 1/(1/r_arc + 1/R)` and `R″ = r_axial`, equivalent
//! radius `Rₑ = √(R′R″)`, mean semi-axis `c = (3FRₑ/4E*)^⅓` and, in Greenwood's
//! approximation, semi-axes `c·(R′/R″)^⅓` along the arc and `c·(R″/R′)^⅓` along the axis,
//! over which the pressure is ellipsoidal, `p₀√(1 − ξ² − η²)`. `E* = E/(1 − ν²)` for a
//! rigid object on the rubber. The 1.6 mm pin tip of §3.4 at 1 N makes a patch about
//! 1.1 mm in radius, at 3 N about 1.5 mm.
//!
//! A flat face or a cylinder lying along the fingertip axis makes a line contact of the
//! given length: the 2-D Hertz half-width is `b = √(4F′R/πE*)` with `F′ = F/L` and
//! `R = 1/(1/r + 1/R_fingertip)`, the pressure semi-elliptical across the line and uniform
//! along it (edge concentrations at the ends of a real flat, which §3.4.4 saw, are left
//! out).
//!
//! Both treat the 2.4 mm skin as a half space, which overestimates the patch of a thick
//! load on a thin layer somewhat; the patch matters less than the 2.4 mm of spreading
//! through the skin, which dominates the width of the response. The tangential traction
//! is taken proportional to the normal pressure (as in full sliding), so shear acts at
//! the same points as the normal load.
//!
//! # Quadrature
//!
//! The pressure is applied as a few point loads placed by a rule exact for polynomials
//! to degree 5 under the Hertz weight (the response at 2.4 mm depth is smooth on the
//! scale of the patch): for the ellipse, the centre with weight 3/10 and six points on
//! the ring of radius √(4/7) with 7/60 each; across a line, Gauss–Chebyshev (second
//! kind) nodes 0, ±1/√2 with weights 1/2, 1/4, 1/4. Points along the arc are measured on
//! the sensor surface: the patch's arc extent on the outer surface is scaled by
//! `r_sensor/R` (radial spreading keeps angles).

use super::config::TactileConfigError;
use crate::config_check::{InvalidField, positive, reject};

/// How an object's surface meets the fingertip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactShape {
    /// A convex tip touching at a point (an ellipsoidal patch): the object's principal
    /// radii of curvature about the fingertip's arc and axial directions, m (> 0; a
    /// sphere has both equal: the pin of §3.4 has 1.6 mm).
    Point {
        /// Radius of curvature in the plane of the arc, m.
        radius_arc_m: f64,
        /// Radius of curvature in the plane containing the axis, m.
        radius_axial_m: f64,
    },
    /// A line contact along the fingertip axis, centred on the contact's axial position:
    /// a flat face (`radius_m` = ∞, e.g. the box of §3.4) or a cylinder lying parallel to
    /// the fingertip axis.
    Line {
        /// Length of the contact along the axis, m (> 0).
        length_m: f64,
        /// The object's radius of curvature across the line, m (> 0, may be infinite).
        radius_m: f64,
    },
}

impl ContactShape {
    /// A spherical tip of radius `radius_m`.
    pub fn sphere(radius_m: f64) -> Self {
        ContactShape::Point {
            radius_arc_m: radius_m,
            radius_axial_m: radius_m,
        }
    }

    /// A flat face touching along `length_m` of the fingertip axis.
    pub fn flat(length_m: f64) -> Self {
        ContactShape::Line {
            length_m,
            radius_m: f64::INFINITY,
        }
    }

    /// Checks the shape's dimensions (plants check their objects' shapes when built;
    /// the array skips a contact whose shape is invalid).
    pub fn validate(&self) -> Result<(), TactileConfigError> {
        Ok(self.check_fields()?)
    }

    fn check_fields(&self) -> Result<(), InvalidField> {
        match *self {
            ContactShape::Point {
                radius_arc_m,
                radius_axial_m,
            } => {
                positive("shape.radius_arc_m", radius_arc_m)?;
                positive("shape.radius_axial_m", radius_axial_m)
            }
            ContactShape::Line { length_m, radius_m } => {
                positive("shape.length_m", length_m)?;
                if radius_m.is_nan() || radius_m <= 0.0 {
                    reject("shape.radius_m", radius_m, "must be positive (or infinite)")?;
                }
                Ok(())
            }
        }
    }
}

/// One contact on the fingertip, as the plant's contact model finds it.
///
/// Positions are in the frame of [`deft_framework::TactileFrame`]: arc length from the
/// fingertip's θ = 0 line *at the sensor radius*
/// ([`super::TactileArrayConfig::sensor_radius_m`], so that `arc_m / radius_m` of the
/// frame is the contact's angle; use [`super::TactileArrayConfig::arc_at_angle_m`]), and
/// position along the axis, both from the array's centre. Forces are those the object
/// applies to the fingertip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TactileContact {
    /// Arc length of the contact centre from θ = 0, at the sensor radius, m.
    pub arc_m: f64,
    /// Position of the contact centre along the fingertip axis, m.
    pub axial_m: f64,
    /// Normal force pressing into the skin, N. Zero or less (or not finite) is no
    /// contact: the skin does not pull.
    pub normal_force_n: f64,
    /// Tangential force along increasing θ (the arc), N.
    pub shear_arc_n: f64,
    /// Tangential force along the axis, N.
    pub shear_axial_n: f64,
    /// The object's surface at the contact.
    pub shape: ContactShape,
}

impl TactileContact {
    /// A contact pressing with `normal_force_n` and no shear.
    pub fn normal(arc_m: f64, axial_m: f64, normal_force_n: f64, shape: ContactShape) -> Self {
        TactileContact {
            arc_m,
            axial_m,
            normal_force_n,
            shear_arc_n: 0.0,
            shear_axial_n: 0.0,
            shape,
        }
    }

    /// The same contact with the given tangential forces, N.
    pub fn with_shear(self, shear_arc_n: f64, shear_axial_n: f64) -> Self {
        TactileContact {
            shear_arc_n,
            shear_axial_n,
            ..self
        }
    }

    /// Whether the contact loads the skin at all (and its numbers can be used).
    pub(crate) fn is_loading(&self) -> bool {
        self.normal_force_n > 0.0
            && self.normal_force_n.is_finite()
            && self.arc_m.is_finite()
            && self.axial_m.is_finite()
            && self.shear_arc_n.is_finite()
            && self.shear_axial_n.is_finite()
            && self.shape.validate().is_ok()
    }
}

/// The Hertz contact patch on the outer surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactPatch {
    /// An ellipse with these semi-axes, m, measured on the outer surface.
    Ellipse {
        /// Semi-axis along the arc, m.
        semi_arc_m: f64,
        /// Semi-axis along the axis, m.
        semi_axial_m: f64,
        /// Peak pressure at the centre, Pa.
        peak_pressure_pa: f64,
    },
    /// A strip of this half-width across the line, m, and the contact's length.
    Strip {
        /// Half-width along the arc, m.
        half_width_m: f64,
        /// Length along the axis, m.
        length_m: f64,
        /// Peak pressure on the centre line, Pa.
        peak_pressure_pa: f64,
    },
}

/// The Hertz patch `contact` makes on a fingertip of outer radius `fingertip_radius_m`
/// with contact modulus `e_star_pa`.
pub(crate) fn hertz_patch(
    contact: &TactileContact,
    fingertip_radius_m: f64,
    e_star_pa: f64,
) -> ContactPatch {
    let f = contact.normal_force_n.max(0.0);
    match contact.shape {
        ContactShape::Point {
            radius_arc_m,
            radius_axial_m,
        } => {
            let r_arc = 1.0 / (1.0 / radius_arc_m + 1.0 / fingertip_radius_m);
            let r_axial = radius_axial_m;
            let r_eq = (r_arc * r_axial).sqrt();
            let c = (3.0 * f * r_eq / (4.0 * e_star_pa)).cbrt();
            let ratio = (r_arc / r_axial).cbrt();
            let (semi_arc_m, semi_axial_m) = (c * ratio, c / ratio);
            let area = std::f64::consts::PI * semi_arc_m * semi_axial_m;
            ContactPatch::Ellipse {
                semi_arc_m,
                semi_axial_m,
                peak_pressure_pa: if area > 0.0 { 1.5 * f / area } else { 0.0 },
            }
        }
        ContactShape::Line { length_m, radius_m } => {
            let r = 1.0 / (1.0 / radius_m + 1.0 / fingertip_radius_m);
            let per_length = f / length_m;
            let b = (4.0 * per_length * r / (std::f64::consts::PI * e_star_pa)).sqrt();
            ContactPatch::Strip {
                half_width_m: b,
                length_m,
                peak_pressure_pa: if b > 0.0 {
                    2.0 * per_length / (std::f64::consts::PI * b)
                } else {
                    0.0
                },
            }
        }
    }
}

/// Points and weights of the 7-point rule on the unit disc under the weight
/// `√(1 − r²)`: `(ξ, η, weight)`.
pub(crate) const DISC_RULE: [(f64, f64, f64); 7] = {
    // √(4/7) and the hexagon's sin 60°.
    const R: f64 = 0.755_928_946_018_454_4;
    const S: f64 = 0.866_025_403_784_438_6;
    const W: f64 = 0.7 / 6.0;
    [
        (0.0, 0.0, 0.3),
        (R, 0.0, W),
        (0.5 * R, S * R, W),
        (-0.5 * R, S * R, W),
        (-R, 0.0, W),
        (-0.5 * R, -S * R, W),
        (0.5 * R, -S * R, W),
    ]
};

/// Nodes and weights of the 3-point rule on [−1, 1] under the weight `√(1 − ξ²)`.
pub(crate) const STRIP_RULE: [(f64, f64); 3] = [
    (-std::f64::consts::FRAC_1_SQRT_2, 0.25),
    (0.0, 0.5),
    (std::f64::consts::FRAC_1_SQRT_2, 0.25),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_reproduce_the_hertz_moments() {
        // Unit disc, weight √(1 − r²) normalised: E[ξ²] = 1/5, E[ξ⁴] = 3/35, E[ξ²η²] = 1/35.
        let moment = |f: &dyn Fn(f64, f64) -> f64| {
            DISC_RULE.iter().map(|&(x, y, w)| w * f(x, y)).sum::<f64>()
        };
        assert!((moment(&|_, _| 1.0) - 1.0).abs() < 1e-15);
        assert!((moment(&|x, _| x * x) - 0.2).abs() < 1e-12);
        assert!((moment(&|_, y| y * y) - 0.2).abs() < 1e-12);
        assert!((moment(&|x, _| x.powi(4)) - 3.0 / 35.0).abs() < 1e-12);
        assert!((moment(&|x, y| x * x * y * y) - 1.0 / 35.0).abs() < 1e-12);
        assert!(moment(&|x, y| x * y).abs() < 1e-12);
        // Semi-ellipse on [−1, 1]: E[ξ²] = 1/4, E[ξ⁴] = 1/8.
        let m = |k: i32| STRIP_RULE.iter().map(|&(x, w)| w * x.powi(k)).sum::<f64>();
        assert!((m(0) - 1.0).abs() < 1e-15);
        assert!((m(2) - 0.25).abs() < 1e-12);
        assert!((m(4) - 0.125).abs() < 1e-12);
    }

    #[test]
    fn patch_grows_as_the_cube_root_of_load() {
        let e_star = 7.0e5 / 0.75;
        let pin = |f| TactileContact::normal(0.0, 0.0, f, ContactShape::sphere(0.0016));
        let semi = |f| match hertz_patch(&pin(f), 0.0157, e_star) {
            ContactPatch::Ellipse {
                semi_arc_m,
                semi_axial_m,
                ..
            } => (semi_arc_m, semi_axial_m),
            ContactPatch::Strip { .. } => unreachable!(),
        };
        let (a1, b1) = semi(1.0);
        let (a8, b8) = semi(8.0);
        assert!((a8 / a1 - 2.0).abs() < 1e-12 && (b8 / b1 - 2.0).abs() < 1e-12);
        // The fingertip's curvature narrows the patch along the arc.
        assert!(a1 < b1);
        // About a millimetre for the pin at 1 N.
        assert!((0.9e-3..1.3e-3).contains(&(a1 * b1).sqrt()), "{a1} {b1}");
        let flat = TactileContact::normal(0.0, 0.0, 2.0, ContactShape::flat(0.016));
        let ContactPatch::Strip { half_width_m, .. } = hertz_patch(&flat, 0.0157, e_star) else {
            unreachable!()
        };
        assert!((1.0e-3..2.5e-3).contains(&half_width_m), "{half_width_m}");
    }

    #[test]
    fn invalid_shapes_are_rejected() {
        assert!(ContactShape::sphere(0.0).validate().is_err());
        assert!(ContactShape::flat(f64::NAN).validate().is_err());
        assert!(ContactShape::flat(0.01).validate().is_ok());
        let c = TactileContact::normal(0.0, 0.0, 1.0, ContactShape::sphere(-1.0));
        assert!(!c.is_loading());
    }
}
