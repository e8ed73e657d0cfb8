//! Checking an [`IntegratorConfig`] before a plant is built from it, so that a bad
//! scenario file is reported with the offending field instead of panicking or producing
//! NaNs mid-run.

use nalgebra::Vector3;
use thiserror::Error;

use super::config::{BoxConfig, IntegratorConfig};
use crate::config_check::{InvalidField, finite, non_negative, positive, rate, reject};

/// Why an [`IntegratorConfig`] was rejected.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("integrator plant: `{field}` = {value} {requirement}")]
pub struct IntegratorConfigError {
    /// The offending field, as a path from the config (`object.mass_kg`).
    pub field: &'static str,
    /// Its value as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl From<InvalidField> for IntegratorConfigError {
    fn from(e: InvalidField) -> Self {
        IntegratorConfigError {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

fn positive_size(field: &'static str, size: &Vector3<f64>) -> Result<(), InvalidField> {
    if size.iter().all(|s| s.is_finite() && *s > 0.0) {
        Ok(())
    } else {
        reject(field, size.as_slice(), "must have finite, positive edges")
    }
}

impl IntegratorConfig {
    /// Accepts the config or names the first field that is out of range. A box wider
    /// than the largest opening is accepted: it simply cannot be grasped.
    pub fn validate(&self) -> Result<(), IntegratorConfigError> {
        if self.physics_step_ns == 0 {
            reject("physics_step_ns", self.physics_step_ns, "must be positive")?;
        }
        if self.control_period_ns == 0 {
            reject(
                "control_period_ns",
                self.control_period_ns,
                "must be positive",
            )?;
        }
        let pose = &self.initial_tool_pose_in_base;
        let pose_finite = pose.translation.vector.iter().all(|c| c.is_finite())
            && pose.rotation.coords.iter().all(|c| c.is_finite());
        if !pose_finite {
            reject("initial_tool_pose_in_base", pose, "must be finite")?;
        }
        non_negative("min_opening_m", self.min_opening_m)?;
        finite("max_opening_m", self.max_opening_m)?;
        if self.max_opening_m < self.min_opening_m {
            reject(
                "max_opening_m",
                self.max_opening_m,
                "must not be below min_opening_m",
            )?;
        }
        finite("initial_opening_m", self.initial_opening_m)?;
        if !(self.min_opening_m..=self.max_opening_m).contains(&self.initial_opening_m) {
            reject(
                "initial_opening_m",
                self.initial_opening_m,
                "must lie within [min_opening_m, max_opening_m]",
            )?;
        }
        if !self
            .lag_time_constant_s
            .iter()
            .all(|t| t.is_finite() && *t >= 0.0)
        {
            reject(
                "lag_time_constant_s",
                self.lag_time_constant_s,
                "must be finite and not negative on every axis",
            )?;
        }
        positive("max_linear_speed_m_s", self.max_linear_speed_m_s)?;
        positive("max_angular_speed_rad_s", self.max_angular_speed_rad_s)?;
        positive("max_grip_speed_m_s", self.max_grip_speed_m_s)?;
        positive("max_grip_force_n", self.max_grip_force_n)?;
        positive_size("pad_size_m", &self.pad_size_m)?;
        positive("contact_stiffness_n_per_m", self.contact_stiffness_n_per_m)?;
        non_negative("contact_damping_n_s_per_m", self.contact_damping_n_s_per_m)?;
        non_negative("gravity_m_s2", self.gravity_m_s2)?;
        if let Some(object) = &self.object {
            validate_box(object)?;
        }
        let tool = &self.tool_pose_sensor;
        rate("tool_pose_sensor.rate", tool.rate)?;
        non_negative(
            "tool_pose_sensor.position_noise_sigma_m",
            tool.position_noise_sigma_m,
        )?;
        non_negative(
            "tool_pose_sensor.opening_noise_sigma_m",
            tool.opening_noise_sigma_m,
        )?;
        let force = &self.finger_force_sensor;
        rate("finger_force_sensor.rate", force.rate)?;
        non_negative("finger_force_sensor.noise_sigma_n", force.noise_sigma_n)?;
        non_negative("finger_force_sensor.resolution_n", force.resolution_n)?;
        Ok(())
    }
}

fn validate_box(object: &BoxConfig) -> Result<(), IntegratorConfigError> {
    positive_size("object.size_m", &object.size_m)?;
    positive("object.mass_kg", object.mass_kg)?;
    non_negative("object.friction_coefficient", object.friction_coefficient)?;
    if !object.position_xy_m.iter().all(|c| c.is_finite()) {
        reject(
            "object.position_xy_m",
            object.position_xy_m.as_slice(),
            "must be finite",
        )?;
    }
    Ok(finite("object.yaw_rad", object.yaw_rad)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn field_of(config: IntegratorConfig) -> &'static str {
        config.validate().unwrap_err().field
    }

    #[test]
    fn default_is_valid() {
        assert_eq!(IntegratorConfig::default().validate(), Ok(()));
    }

    #[test]
    fn rejects_out_of_range_values_naming_the_field() {
        let base = IntegratorConfig::default;
        let mut c = base();
        c.physics_step_ns = 0;
        assert_eq!(field_of(c), "physics_step_ns");
        let mut c = base();
        c.control_period_ns = 0;
        assert_eq!(field_of(c), "control_period_ns");
        let mut c = base();
        c.lag_time_constant_s[3] = -0.1;
        assert_eq!(field_of(c), "lag_time_constant_s");
        let mut c = base();
        c.min_opening_m = 0.09;
        assert_eq!(field_of(c), "max_opening_m");
        let mut c = base();
        c.initial_opening_m = 0.1;
        assert_eq!(field_of(c), "initial_opening_m");
        let mut c = base();
        c.max_linear_speed_m_s = f64::INFINITY;
        assert_eq!(field_of(c), "max_linear_speed_m_s");
        let mut c = base();
        c.contact_stiffness_n_per_m = f64::NAN;
        assert_eq!(field_of(c), "contact_stiffness_n_per_m");
        let mut c = base();
        c.object.as_mut().unwrap().mass_kg = -1.0;
        assert_eq!(field_of(c), "object.mass_kg");
        let mut c = base();
        c.object.as_mut().unwrap().size_m.y = 0.0;
        assert_eq!(field_of(c), "object.size_m");
        let mut c = base();
        c.finger_force_sensor.rate.period_ns = 0;
        assert_eq!(field_of(c), "finger_force_sensor.rate");
        let mut c = base();
        c.initial_tool_pose_in_base.translation.x = f64::NAN;
        assert_eq!(field_of(c), "initial_tool_pose_in_base");
    }

    #[test]
    fn accepts_a_box_wider_than_the_jaws_and_reports_readably() {
        let mut c = IntegratorConfig::default();
        c.object.as_mut().unwrap().size_m.y = 1.0;
        assert_eq!(c.validate(), Ok(()));
        c.object.as_mut().unwrap().mass_kg = -1.0;
        let message = c.validate().unwrap_err().to_string();
        assert_eq!(
            message,
            "integrator plant: `object.mass_kg` = -1.0 must be positive"
        );
    }
}
