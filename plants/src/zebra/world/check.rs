//! Checking a [`WorldConfig`] before a world is built from it: a bad value is reported
//! with the field it is in, never as a panic or a NaN mid-run.

use nalgebra::{Isometry3, Vector3};
use thiserror::Error;

use super::config::{
    FingertipConfig, HumanConfig, HumanPath, MAX_WAYPOINTS, ObjectConfig, WorldConfig,
};
use crate::config_check::{InvalidField, finite, non_negative, positive, reject, within};

/// Why a [`WorldConfig`] was rejected: the field (a path from the config, such as
/// `object.diameter_m`), its value and what it must be.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("Zebra-Zero world: `{field}` = {value} {requirement}")]
pub struct WorldError {
    /// The offending field, as a path from the config.
    pub field: &'static str,
    /// Its value as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl From<InvalidField> for WorldError {
    fn from(e: InvalidField) -> Self {
        WorldError {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

/// How far from the base anything may be placed, m: the arm's world is a bench top,
/// and kilometres are a typo that would only overflow the contact queries.
pub const MAX_DISTANCE_M: f64 = 100.0;

fn vector_within(field: &'static str, v: &Vector3<f64>, limit: f64) -> Result<(), InvalidField> {
    if v.iter().all(|c| c.is_finite() && c.abs() <= limit) {
        Ok(())
    } else {
        reject(
            field,
            v.as_slice(),
            "must be finite and within 100 m on each axis",
        )
    }
}

fn positive_vector(field: &'static str, v: &Vector3<f64>) -> Result<(), InvalidField> {
    if v.iter()
        .all(|c| c.is_finite() && *c > 0.0 && *c <= MAX_DISTANCE_M)
    {
        Ok(())
    } else {
        reject(
            field,
            v.as_slice(),
            "must have every component positive (and at most 100 m)",
        )
    }
}

fn non_negative_vector(
    field: &'static str,
    v: &Vector3<f64>,
    max: f64,
) -> Result<(), InvalidField> {
    if v.iter().all(|c| c.is_finite() && *c >= 0.0 && *c <= max) {
        Ok(())
    } else {
        reject(
            field,
            v.as_slice(),
            "must have every component within its allowed range (see the field's docs)",
        )
    }
}

fn pose(field: &'static str, p: &Isometry3<f64>) -> Result<(), InvalidField> {
    let q = p.rotation.coords;
    if q.iter().all(|c| c.is_finite()) && (q.norm() - 1.0).abs() < 1e-6 {
        vector_within(field, &p.translation.vector, MAX_DISTANCE_M)
    } else {
        reject(field, p, "must be a finite pose with a unit rotation")
    }
}

impl WorldConfig {
    /// Checks every field; the error names the first one out of range.
    pub fn validate(&self) -> Result<(), WorldError> {
        check_fingertip(&self.fingertip)?;
        within("gravity_m_s2", self.gravity_m_s2, 0.0, 100.0)?;
        within("max_substep_s", self.max_substep_s, 1e-7, 0.01)?;
        if let Some(object) = &self.object {
            check_object(object)?;
        }
        Ok(())
    }
}

fn check_fingertip(f: &FingertipConfig) -> Result<(), InvalidField> {
    within("fingertip.radius_m", f.radius_m, 1e-4, 1.0)?;
    within("fingertip.length_m", f.length_m, 1e-4, 1.0)?;
    positive("fingertip.normal_stiffness_n_m", f.normal_stiffness_n_m)?;
    non_negative("fingertip.normal_damping_n_s_m", f.normal_damping_n_s_m)?;
    positive(
        "fingertip.tangential_stiffness_n_m",
        f.tangential_stiffness_n_m,
    )?;
    non_negative(
        "fingertip.tangential_damping_n_s_m",
        f.tangential_damping_n_s_m,
    )
}

fn check_object(object: &ObjectConfig) -> Result<(), InvalidField> {
    match object {
        ObjectConfig::Rod(r) => {
            vector_within(
                "object.free_end_in_base_m",
                &r.free_end_in_base_m,
                MAX_DISTANCE_M,
            )?;
            finite("object.yaw_rad", r.yaw_rad)?;
            within("object.diameter_m", r.diameter_m, 1e-4, 1.0)?;
            within("object.length_m", r.length_m, 1e-3, 10.0)?;
            if r.length_m <= r.diameter_m {
                reject("object.length_m", r.length_m, "must exceed the diameter")?;
            }
            positive("object.wall_m", r.wall_m)?;
            if r.wall_m > 0.5 * r.diameter_m {
                reject(
                    "object.wall_m",
                    r.wall_m,
                    "must be at most the tube's radius",
                )?;
            }
            positive("object.density_kg_m3", r.density_kg_m3)?;
            positive("object.youngs_modulus_pa", r.youngs_modulus_pa)?;
            positive("object.shear_modulus_pa", r.shear_modulus_pa)?;
            positive("object.sensor_stiffness_n_m", r.sensor_stiffness_n_m)?;
            within("object.damping_ratio", r.damping_ratio, 0.0, 10.0)?;
            non_negative("object.friction_coefficient", r.friction_coefficient)
        }
        ObjectConfig::Plate(p) => {
            vector_within(
                "object.handle_centre_in_base_m",
                &p.handle_centre_in_base_m,
                MAX_DISTANCE_M,
            )?;
            finite("object.angle_rad", p.angle_rad)?;
            positive_vector("object.handle_size_m", &p.handle_size_m)?;
            positive_vector("object.upright_size_m", &p.upright_size_m)?;
            positive("object.mass_kg", p.mass_kg)?;
            non_negative("object.friction_coefficient", p.friction_coefficient)
        }
        ObjectConfig::Pen(p) => {
            within("object.diameter_m", p.diameter_m, 1e-4, 1.0)?;
            within("object.length_m", p.length_m, 1e-3, 10.0)?;
            if p.length_m <= p.diameter_m {
                reject("object.length_m", p.length_m, "must exceed the diameter")?;
            }
            positive("object.mass_kg", p.mass_kg)?;
            non_negative("object.friction_coefficient", p.friction_coefficient)?;
            check_human(&p.human)
        }
        ObjectConfig::Floppy(f) => {
            positive_vector("object.size_m", &f.size_m)?;
            positive("object.mass_kg", f.mass_kg)?;
            non_negative("object.friction_coefficient", f.friction_coefficient)?;
            check_human(&f.human)
        }
    }
}

fn check_human(h: &HumanConfig) -> Result<(), InvalidField> {
    vector_within(
        "object.human.hold_point_in_object_m",
        &h.hold_point_in_object_m,
        MAX_DISTANCE_M,
    )?;
    pose(
        "object.human.presented_pose_in_base",
        &h.presented_pose_in_base,
    )?;
    positive(
        "object.human.translational_stiffness_n_m",
        h.translational_stiffness_n_m,
    )?;
    non_negative(
        "object.human.translational_damping_n_s_m",
        h.translational_damping_n_s_m,
    )?;
    positive(
        "object.human.rotational_stiffness_n_m_rad",
        h.rotational_stiffness_n_m_rad,
    )?;
    non_negative(
        "object.human.rotational_damping_n_m_s_rad",
        h.rotational_damping_n_m_s_rad,
    )?;
    positive(
        "object.human.release_normal_force_n",
        h.release_normal_force_n,
    )?;
    within(
        "object.human.release_dwell_s",
        h.release_dwell_s,
        0.0,
        3600.0,
    )?;
    within(
        "object.human.release_duration_s",
        h.release_duration_s,
        0.0,
        3600.0,
    )?;
    positive_vector("object.human.hand_half_extents_m", &h.hand_half_extents_m)?;
    match &h.path {
        HumanPath::Still => Ok(()),
        HumanPath::Waypoints { points, len } => {
            if *len == 0 || *len > MAX_WAYPOINTS {
                reject("object.human.path.len", len, "must be 1 to 16")?;
            }
            let mut last_s = 0.0;
            for w in &points[..(*len).min(MAX_WAYPOINTS)] {
                within("object.human.path.time_s", w.time_s, 0.0, 3600.0)?;
                if w.time_s <= last_s {
                    reject(
                        "object.human.path.time_s",
                        w.time_s,
                        "must be after time 0 and after the previous waypoint's",
                    )?;
                }
                last_s = w.time_s;
                vector_within("object.human.path.offset_m", &w.offset_m, MAX_DISTANCE_M)?;
                if !w.rotation_rad.iter().all(|c| c.is_finite())
                    || w.rotation_rad.norm() >= std::f64::consts::PI
                {
                    reject(
                        "object.human.path.rotation_rad",
                        w.rotation_rad.as_slice(),
                        "must be finite with a magnitude below π",
                    )?;
                }
            }
            Ok(())
        }
        HumanPath::Random(r) => {
            non_negative_vector(
                "object.human.path.translation_amplitude_m",
                &r.translation_amplitude_m,
                1.0,
            )?;
            non_negative_vector(
                "object.human.path.rotation_amplitude_rad",
                &r.rotation_amplitude_rad,
                1.0,
            )?;
            within("object.human.path.bandwidth_hz", r.bandwidth_hz, 1e-3, 10.0)?;
            within("object.human.path.start_s", r.start_s, 0.0, 3600.0)
        }
    }
}
