//! What the fingers and the world exchange each physics step: the fingertip's true
//! motion one way, the load the world puts on it the other. All vectors are in the base
//! frame of the hand's plane (see [`super`]), in m, m/s and N.

use nalgebra::Vector2;

/// A fingertip's contact surface: a circle in the hand's plane (the "point" tip's 2 mm
/// rubber edge or the 15.7 mm tactile cylinder) and the compliance of its rubber.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipSurface {
    /// Radius of the contact surface, m.
    pub radius_m: f64,
    /// Normal stiffness of the rubber at the contact, N/m.
    pub normal_stiffness_n_m: f64,
    /// Normal damping of the rubber, N·s/m.
    pub normal_damping_n_s_m: f64,
    /// Tangential (shear) stiffness of the rubber while the contact sticks, N/m.
    pub tangential_stiffness_n_m: f64,
    /// Coulomb friction coefficient between the rubber and the object.
    pub friction_coefficient: f64,
}

/// A fingertip's true motion: the centre of its contact circle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipState {
    /// Centre of the contact circle, m.
    pub centre_m: Vector2<f64>,
    /// Velocity of the centre, m/s.
    pub velocity_m_s: Vector2<f64>,
}

/// One contact between a fingertip and the object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipContact {
    /// Contact point on the object's surface, m.
    pub point_m: Vector2<f64>,
    /// Angle θ of the contact on the fingertip, in the fingertip's own frame (see
    /// [`super`]), rad.
    pub angle_rad: f64,
    /// Normal force pressing on the fingertip, N (≥ 0).
    pub normal_force_n: f64,
    /// Tangential force on the fingertip along increasing θ, N.
    pub tangential_force_n: f64,
    /// Whether the contact is sliding this step.
    pub slipping: bool,
}

/// What the world puts on one fingertip this step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipLoad {
    /// Net force on the fingertip from everything it touches, N.
    pub force_on_tip_n: Vector2<f64>,
    /// The contact with the object, if any.
    pub contact: Option<TipContact>,
}
