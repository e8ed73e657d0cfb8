//! The skin's contact law at one fingertip (see [`FingertipConfig`]): the compliant
//! normal force and Coulomb friction with true stick, its shear spring's stretch kept
//! between sub-steps.
//!
//! The stretch is stored in the fingertip's frame and grows with the relative velocity
//! of the two material points at the contact (the fingertip's `v + ω × r` and the
//! object's), also in that frame: a grasp that turns as one body stretches nothing, and
//! neither does rolling, which has no relative velocity at the contact.

use nalgebra::{Isometry3, Vector3};

use super::config::FingertipConfig;
use super::shape::ContactGeometry;

/// A fingertip's friction state between sub-steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactState {
    /// Stretch of the shear spring, fingertip frame, m (in the contact's tangent plane).
    pub stretch_in_tip_m: Vector3<f64>,
}

/// The force one contact puts on the fingertip in one sub-step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce {
    /// Force on the fingertip, fingertip frame, N.
    pub force_on_tip_in_tip_n: Vector3<f64>,
    /// Its normal part, N (≥ 0).
    pub normal_force_n: f64,
    /// Whether the contact slides.
    pub slipping: bool,
}

/// The motion of both bodies' material points at the contact, fingertip frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelativeMotion {
    /// Velocity of the fingertip's point relative to the object's, fingertip frame, m/s.
    pub velocity_in_tip_m_s: Vector3<f64>,
}

impl RelativeMotion {
    /// The relative velocity at `point_in_base` of the fingertip (origin velocity,
    /// angular velocity, base) and the object (centre-of-mass velocity at `com_in_base`,
    /// angular velocity), expressed in the fingertip's frame.
    #[allow(clippy::too_many_arguments)]
    pub fn at(
        tip_in_base: &Isometry3<f64>,
        tip_velocity_m_s: &Vector3<f64>,
        tip_angular_velocity_rad_s: &Vector3<f64>,
        point_in_base: &Vector3<f64>,
        com_in_base: &Vector3<f64>,
        object_velocity_m_s: &Vector3<f64>,
        object_angular_velocity_rad_s: &Vector3<f64>,
    ) -> RelativeMotion {
        let r_tip = point_in_base - tip_in_base.translation.vector;
        let r_obj = point_in_base - com_in_base;
        let v_tip = tip_velocity_m_s + tip_angular_velocity_rad_s.cross(&r_tip);
        let v_obj = object_velocity_m_s + object_angular_velocity_rad_s.cross(&r_obj);
        RelativeMotion {
            velocity_in_tip_m_s: tip_in_base
                .rotation
                .inverse_transform_vector(&(v_tip - v_obj)),
        }
    }
}

impl ContactState {
    /// Forgets the stretch (the contact broke).
    pub fn release(&mut self) {
        self.stretch_in_tip_m = Vector3::zeros();
    }

    /// The force of `contact` on the fingertip with friction coefficient `mu`, advancing
    /// the stretch over `dt_s`.
    pub fn force(
        &mut self,
        skin: &FingertipConfig,
        contact: &ContactGeometry,
        motion: &RelativeMotion,
        mu: f64,
        dt_s: f64,
    ) -> ContactForce {
        let n = contact.normal_in_tip;
        let v = motion.velocity_in_tip_m_s;
        // The fingertip moving against the normal presses in.
        let depth_rate = -v.dot(&n);
        let s = contact.length_fraction;
        let normal_force_n = (s
            * (skin.normal_stiffness_n_m * contact.depth_m
                + skin.normal_damping_n_s_m * depth_rate))
            .max(0.0);
        let v_t = v - n * v.dot(&n);
        // The stretch stays in the current tangent plane as the normal turns.
        let mut stretch = self.stretch_in_tip_m - n * self.stretch_in_tip_m.dot(&n);
        stretch += v_t * dt_s;
        let trial = -stretch * skin.tangential_stiffness_n_m - v_t * skin.tangential_damping_n_s_m;
        let cap = mu * normal_force_n;
        let magnitude = trial.norm();
        let (tangential, slipping) = if magnitude > cap {
            let f = if magnitude > 0.0 {
                trial * (cap / magnitude)
            } else {
                Vector3::zeros()
            };
            // The anchor moves so that the spring alone holds the slip force.
            stretch = -f / skin.tangential_stiffness_n_m;
            (f, true)
        } else {
            (trial, false)
        };
        self.stretch_in_tip_m = stretch;
        ContactForce {
            force_on_tip_in_tip_n: n * normal_force_n + tangential,
            normal_force_n,
            slipping,
        }
    }
}
