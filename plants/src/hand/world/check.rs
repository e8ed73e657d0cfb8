//! Checking a [`WorldConfig`] before a world is built from it: a bad scenario is
//! reported with the offending field instead of panicking or producing NaNs mid-run.

use nalgebra::{Isometry2, Vector2};
use thiserror::Error;

use super::config::{
    ContactLaw, HumanConfig, ObjectConfig, ObjectStart, ProbeConfig, SlotConfig, WorldConfig,
};
use crate::config_check::{InvalidField, finite, non_negative, positive, reject, within};

/// Why a [`WorldConfig`] was rejected: the field (a path from the config, such as
/// `slot.gap_m`), its value and what it must be.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("planar hand world: `{field}` = {value} {requirement}")]
pub struct WorldConfigError {
    /// The offending field, as a path from the config.
    pub field: &'static str,
    /// Its value as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl From<InvalidField> for WorldConfigError {
    fn from(e: InvalidField) -> Self {
        WorldConfigError {
            field: e.field,
            value: e.value,
            requirement: e.requirement,
        }
    }
}

fn optional_positive(field: &'static str, value: Option<f64>) -> Result<(), InvalidField> {
    value.map_or(Ok(()), |v| positive(field, v))
}

fn finite_vector(field: &'static str, v: &Vector2<f64>) -> Result<(), InvalidField> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        reject(field, v.as_slice(), "must be finite")
    }
}

fn finite_pose(field: &'static str, pose: &Isometry2<f64>) -> Result<(), InvalidField> {
    let ok = pose.translation.vector.iter().all(|c| c.is_finite())
        && pose.rotation.re.is_finite()
        && pose.rotation.im.is_finite();
    if ok {
        Ok(())
    } else {
        reject(field, pose, "must be finite")
    }
}

/// The five fields of a contact law, each under its own path.
struct LawFields {
    normal_stiffness: &'static str,
    normal_damping: &'static str,
    tangential_stiffness: &'static str,
    tangential_damping: &'static str,
    friction: &'static str,
}

fn check_law(law: &ContactLaw, f: &LawFields) -> Result<(), InvalidField> {
    positive(f.normal_stiffness, law.normal_stiffness_n_m)?;
    non_negative(f.normal_damping, law.normal_damping_n_s_m)?;
    positive(f.tangential_stiffness, law.tangential_stiffness_n_m)?;
    non_negative(f.tangential_damping, law.tangential_damping_n_s_m)?;
    non_negative(f.friction, law.friction_coefficient)
}

fn check_object(object: &ObjectConfig) -> Result<(), InvalidField> {
    match object {
        ObjectConfig::Block(b) => {
            positive("object.length_m", b.length_m)?;
            positive("object.width_m", b.width_m)?;
            positive("object.mass_kg", b.mass_kg)?;
            optional_positive("object.moment_of_inertia_kg_m2", b.moment_of_inertia_kg_m2)
        }
        ObjectConfig::Box(b) => {
            positive("object.length_m", b.length_m)?;
            positive("object.width_m", b.width_m)?;
            positive("object.mass_kg", b.mass_kg)?;
            optional_positive("object.moment_of_inertia_kg_m2", b.moment_of_inertia_kg_m2)
        }
        ObjectConfig::Pin(p) => {
            positive("object.tip_radius_m", p.tip_radius_m)?;
            positive("object.length_m", p.length_m)?;
            if p.length_m <= 2.0 * p.tip_radius_m {
                reject(
                    "object.length_m",
                    p.length_m,
                    "must exceed twice the tip radius",
                )?;
            }
            positive("object.mass_kg", p.mass_kg)?;
            optional_positive("object.moment_of_inertia_kg_m2", p.moment_of_inertia_kg_m2)
        }
        ObjectConfig::Peg(p) => {
            positive("object.diameter_m", p.diameter_m)?;
            within("object.chamfer_m", p.chamfer_m, 0.0, 0.49 * p.diameter_m)?;
            positive("object.handle_width_m", p.handle_width_m)?;
            positive("object.handle_length_m", p.handle_length_m)?;
            let shortest = 0.5 * p.handle_length_m + p.chamfer_m;
            finite("object.tip_depth_m", p.tip_depth_m)?;
            if p.tip_depth_m <= shortest {
                reject(
                    "object.tip_depth_m",
                    p.tip_depth_m,
                    "must reach below the handle by more than the chamfer",
                )?;
            }
            positive("object.shaft_mass_kg", p.shaft_mass_kg)?;
            positive("object.handle_mass_kg", p.handle_mass_kg)
        }
    }
}

fn check_slot(slot: &SlotConfig) -> Result<(), InvalidField> {
    finite_vector("slot.mouth_centre_in_base_m", &slot.mouth_centre_in_base_m)?;
    positive("slot.gap_m", slot.gap_m)?;
    positive("slot.depth_m", slot.depth_m)?;
    positive("slot.wall_thickness_m", slot.wall_thickness_m)?;
    let quarter = std::f64::consts::FRAC_PI_4;
    within("slot.tilt_rad", slot.tilt_rad, -quarter, quarter)?;
    check_law(
        &slot.contact,
        &LawFields {
            normal_stiffness: "slot.contact.normal_stiffness_n_m",
            normal_damping: "slot.contact.normal_damping_n_s_m",
            tangential_stiffness: "slot.contact.tangential_stiffness_n_m",
            tangential_damping: "slot.contact.tangential_damping_n_s_m",
            friction: "slot.contact.friction_coefficient",
        },
    )
}

fn check_probe(probe: &ProbeConfig) -> Result<(), InvalidField> {
    finite_vector("probe.point_in_object_m", &probe.point_in_object_m)?;
    finite_vector("probe.direction_in_base", &probe.direction_in_base)?;
    if probe.direction_in_base.norm() < 1e-9 {
        reject(
            "probe.direction_in_base",
            probe.direction_in_base.as_slice(),
            "must not be zero",
        )?;
    }
    positive("probe.axial_stiffness_n_m", probe.axial_stiffness_n_m)?;
    non_negative("probe.lateral_stiffness_n_m", probe.lateral_stiffness_n_m)?;
    non_negative("probe.damping_n_s_m", probe.damping_n_s_m)?;
    positive("probe.speed_m_s", probe.speed_m_s)?;
    positive("probe.max_force_n", probe.max_force_n)?;
    non_negative("probe.start_s", probe.start_s)
}

fn check_human(human: &HumanConfig) -> Result<(), InvalidField> {
    finite_pose("human.presented_pose", &human.presented_pose)?;
    if let Some(m) = &human.motion {
        non_negative("human.motion.start_s", m.start_s)?;
        positive("human.motion.duration_s", m.duration_s)?;
        finite_vector("human.motion.displacement_m", &m.displacement_m)?;
        finite("human.motion.rotation_rad", m.rotation_rad)?;
    }
    positive(
        "human.translational_stiffness_n_m",
        human.translational_stiffness_n_m,
    )?;
    non_negative(
        "human.translational_damping_n_s_m",
        human.translational_damping_n_s_m,
    )?;
    positive(
        "human.rotational_stiffness_n_m_rad",
        human.rotational_stiffness_n_m_rad,
    )?;
    non_negative(
        "human.rotational_damping_n_m_s_rad",
        human.rotational_damping_n_m_s_rad,
    )?;
    positive("human.release_normal_force_n", human.release_normal_force_n)?;
    non_negative("human.release_dwell_s", human.release_dwell_s)?;
    non_negative("human.release_duration_s", human.release_duration_s)
}

impl WorldConfig {
    /// Accepts the config or names the first field that is out of range.
    pub fn check(&self) -> Result<(), WorldConfigError> {
        check_object(&self.object)?;
        non_negative("gravity_m_s2", self.gravity_m_s2)?;
        match &self.start {
            ObjectStart::OnTable { y_m } => {
                finite("start.y_m", *y_m)?;
                if self.table.is_none() {
                    reject("start", "OnTable", "needs a table")?;
                }
            }
            ObjectStart::InHumanHand => {
                if self.human.is_none() {
                    reject("start", "InHumanHand", "needs a human hand")?;
                }
            }
            ObjectStart::At(pose) => finite_pose("start", pose)?,
        }
        if let Some(table) = &self.table {
            finite("table.height_m", table.height_m)?;
            check_law(
                &table.contact,
                &LawFields {
                    normal_stiffness: "table.contact.normal_stiffness_n_m",
                    normal_damping: "table.contact.normal_damping_n_s_m",
                    tangential_stiffness: "table.contact.tangential_stiffness_n_m",
                    tangential_damping: "table.contact.tangential_damping_n_s_m",
                    friction: "table.contact.friction_coefficient",
                },
            )?;
        }
        if let Some(slot) = &self.slot {
            check_slot(slot)?;
        }
        if let Some(probe) = &self.probe {
            check_probe(probe)?;
        }
        if let Some(human) = &self.human {
            check_human(human)?;
        }
        positive("tracker.period_s", self.tracker.period_s)?;
        non_negative(
            "tracker.noise_peak_to_peak_m",
            self.tracker.noise_peak_to_peak_m,
        )?;
        positive("tracker.led_spacing_m", self.tracker.led_spacing_m)?;
        Ok(())
    }
}
