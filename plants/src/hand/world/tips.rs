//! Fingertip–object contact: the tip's circle against each of the object's parts, and
//! what is reported back on the tip ([`TipContact`] in the tip's own frame).

use nalgebra::Vector2;

use super::config::ContactLaw;
use super::contact::{ContactMode, ContactRow};
use crate::hand::tip::{TipContact, TipSurface};

/// The contact law of a fingertip's rubber. `TipSurface` gives no tangential damping;
/// the tangential spring gets the normal's time constant (`c_t = c_n·k_t/k_n`), a
/// little damping that keeps the stuck spring from ringing.
pub fn tip_law(surface: &TipSurface) -> ContactLaw {
    let ratio = if surface.normal_stiffness_n_m > 0.0 {
        surface.tangential_stiffness_n_m / surface.normal_stiffness_n_m
    } else {
        0.0
    };
    ContactLaw {
        normal_stiffness_n_m: surface.normal_stiffness_n_m.max(0.0),
        normal_damping_n_s_m: surface.normal_damping_n_s_m.max(0.0),
        tangential_stiffness_n_m: surface.tangential_stiffness_n_m.max(1e-9),
        tangential_damping_n_s_m: (surface.normal_damping_n_s_m * ratio).max(0.0),
        friction_coefficient: surface.friction_coefficient.max(0.0),
    }
}

/// Whether a tip's inputs can be used (a non-finite one leaves the tip out).
pub fn usable(surface: &TipSurface, centre_m: &Vector2<f64>, velocity_m_s: &Vector2<f64>) -> bool {
    centre_m
        .iter()
        .chain(velocity_m_s.iter())
        .all(|c| c.is_finite())
        && surface.radius_m.is_finite()
        && surface.radius_m > 0.0
        && surface.normal_stiffness_n_m.is_finite()
        && surface.normal_stiffness_n_m > 0.0
        && surface.normal_damping_n_s_m.is_finite()
        && surface.tangential_stiffness_n_m.is_finite()
        && surface.friction_coefficient.is_finite()
}

/// The contact angle θ on fingertip `tip` of the direction `towards_contact` (unit,
/// from the tip's centre to the contact), in that tip's frame: finger 0's θ = 0 points
/// along −y, growing towards +x; finger 1's along +y, growing towards −x.
pub fn contact_angle_rad(tip: usize, towards_contact: &Vector2<f64>) -> f64 {
    let u = towards_contact;
    if tip == 0 {
        u.x.atan2(-u.y)
    } else {
        (-u.x).atan2(u.y)
    }
}

/// The unit direction of increasing θ on fingertip `tip` at angle `theta_rad`.
pub fn increasing_angle_direction(tip: usize, theta_rad: f64) -> Vector2<f64> {
    let d = Vector2::new(theta_rad.cos(), theta_rad.sin());
    if tip == 0 { d } else { -d }
}

/// The [`TipContact`] of a solved row with fingertip `tip`.
pub fn tip_contact(tip: usize, row: &ContactRow, surface_point_m: &Vector2<f64>) -> TipContact {
    // The tip pushes the object along the row's normal: that is the direction from the
    // tip's centre to the contact.
    let theta = contact_angle_rad(tip, &row.normal);
    let force_on_tip = -row.force_on_object_n();
    TipContact {
        point_m: *surface_point_m,
        angle_rad: theta,
        normal_force_n: row.normal_force_n,
        tangential_force_n: force_on_tip.dot(&increasing_angle_direction(tip, theta)),
        slipping: matches!(row.mode, ContactMode::Slip(_)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn a_parallel_sided_object_at_yaw_xi_is_touched_at_theta_xi_by_both() {
        let xi: f64 = 0.2;
        // The object's y axis; finger 0 touches its +y face, finger 1 its −y face.
        let object_y = Vector2::new(-xi.sin(), xi.cos());
        assert_relative_eq!(contact_angle_rad(0, &-object_y), xi, epsilon = 1e-15);
        assert_relative_eq!(contact_angle_rad(1, &object_y), xi, epsilon = 1e-15);
        // θ grows towards +x on finger 0 and −x on finger 1.
        assert!(increasing_angle_direction(0, 0.0).x > 0.0);
        assert!(increasing_angle_direction(1, 0.0).x < 0.0);
    }
}
