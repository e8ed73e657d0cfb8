//! The fingers' parameters in one struct, and their check.

use serde::Serialize;
use thiserror::Error;

use super::drive::DriveConfig;
use super::linkage::LinkageConfig;
use super::sensing::SensingConfig;
use super::servo::ServoConfig;
use crate::config_check::{InvalidField, finite, non_negative, positive, reject, within};

/// Everything that defines the fingers and their servo. `Default` is the thesis's hand
/// (see each part for where its numbers come from).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct HandConfig {
    /// The five-bar linkage geometry.
    pub linkage: LinkageConfig,
    /// Joint inertia, friction and the amplifiers.
    pub drive: DriveConfig,
    /// The joint sensors.
    pub sensing: SensingConfig,
    /// The servo and its fingertip stiffness gains.
    pub servo: ServoConfig,
}

/// Why a [`HandConfig`] (or a start pose) was rejected.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("planar hand fingers: `{field}` = {value} {requirement}")]
pub struct HandConfigError {
    /// The offending field, as a path from the config (`drive.tip_mass_kg`), or
    /// `tip_centres_m[i]` for a start pose out of reach.
    pub field: &'static str,
    /// Its value as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl From<InvalidField> for HandConfigError {
    fn from(e: InvalidField) -> Self {
        HandConfigError {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

impl HandConfig {
    /// Accepts the config or names the first field out of range.
    pub fn check(&self) -> Result<(), HandConfigError> {
        let l = &self.linkage;
        positive("linkage.proximal_link_m", l.proximal_link_m)?;
        positive("linkage.distal_link_m", l.distal_link_m)?;
        finite("linkage.motor_axis_in_base_m.x", l.motor_axis_in_base_m.x)?;
        finite("linkage.motor_axis_in_base_m.y", l.motor_axis_in_base_m.y)?;
        let pi = std::f64::consts::PI;
        within(
            "linkage.min_elbow_angle_rad",
            l.min_elbow_angle_rad,
            0.0,
            pi,
        )?;
        within(
            "linkage.max_elbow_angle_rad",
            l.max_elbow_angle_rad,
            0.0,
            pi,
        )?;
        if l.max_elbow_angle_rad <= l.min_elbow_angle_rad {
            reject(
                "linkage.max_elbow_angle_rad",
                l.max_elbow_angle_rad,
                "must exceed linkage.min_elbow_angle_rad",
            )?;
        }
        let home = l.home_joint_angles_rad;
        finite("linkage.home_joint_angles_rad.x", home.x)?;
        finite("linkage.home_joint_angles_rad.y", home.y)?;
        let elbow = home.x - home.y;
        if !(l.min_elbow_angle_rad..=l.max_elbow_angle_rad).contains(&elbow) {
            reject(
                "linkage.home_joint_angles_rad",
                home.as_slice(),
                "must have an elbow angle q1 − q2 within the elbow-angle limits",
            )?;
        }
        let d = &self.drive;
        non_negative("drive.joint_inertia_kg_m2.x", d.joint_inertia_kg_m2.x)?;
        non_negative("drive.joint_inertia_kg_m2.y", d.joint_inertia_kg_m2.y)?;
        non_negative("drive.tip_mass_kg", d.tip_mass_kg)?;
        if d.joint_inertia_kg_m2.min() <= 0.0 && d.tip_mass_kg <= 0.0 {
            reject(
                "drive.tip_mass_kg",
                d.tip_mass_kg,
                "must be positive when a joint inertia is zero (the finger needs mass)",
            )?;
        }
        non_negative(
            "drive.coulomb_friction_at_tip_n",
            d.coulomb_friction_at_tip_n,
        )?;
        non_negative(
            "drive.viscous_friction_at_tip_n_s_m",
            d.viscous_friction_at_tip_n_s_m,
        )?;
        positive("drive.peak_tip_force_n", d.peak_tip_force_n)?;
        if d.dac_bits > 24 {
            reject("drive.dac_bits", d.dac_bits, "must be at most 24")?;
        }
        if d.dac_bits == 1 {
            reject(
                "drive.dac_bits",
                d.dac_bits,
                "must be 0 (ideal) or at least 2",
            )?;
        }
        let s = &self.sensing;
        non_negative(
            "sensing.tip_noise_peak_to_peak_m",
            s.tip_noise_peak_to_peak_m,
        )?;
        non_negative("sensing.angle_resolution_rad", s.angle_resolution_rad)?;
        positive("sensing.velocity_corner_hz", s.velocity_corner_hz)?;
        non_negative(
            "sensing.tip_velocity_noise_sigma_m_s",
            s.tip_velocity_noise_sigma_m_s,
        )?;
        non_negative(
            "sensing.velocity_resolution_rad_s",
            s.velocity_resolution_rad_s,
        )?;
        let v = &self.servo;
        if v.period_ns == 0 {
            reject("servo.period_ns", v.period_ns, "must be positive")?;
        }
        let t = &v.tip_stiffness;
        non_negative("servo.tip_stiffness.stiffness_n_m.x", t.stiffness_n_m.x)?;
        non_negative("servo.tip_stiffness.stiffness_n_m.y", t.stiffness_n_m.y)?;
        non_negative("servo.tip_stiffness.damping_n_s_m.x", t.damping_n_s_m.x)?;
        non_negative("servo.tip_stiffness.damping_n_s_m.y", t.damping_n_s_m.y)?;
        non_negative(
            "servo.tip_stiffness.max_set_point_lead_m",
            t.max_set_point_lead_m,
        )?;
        Ok(())
    }
}
