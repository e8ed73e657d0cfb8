//! The integrator plant as a scenario file writes it: [`IntegratorForm`] (`Integrator(...)`)
//! with its box, [`BoxForm`], mapped onto an [`IntegratorConfig`].

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};
use serde::Deserialize;

use deft_framework::form::check::{nanos_at, non_negative, positive};
use deft_framework::form::{Documented, FormError, ItemDoc, PlantForm, Seg};
use deft_framework::{N_AXES, Plant, SampleRate};

use super::config::{BoxConfig, IntegratorConfig};
use super::plant::IntegratorPlant;
use super::start::start_overlap;
use crate::form_time::{period, physics_step};
use crate::sensors::tactile::TactileArrayConfig;

deft_framework::form! {
    /// The tool frame as a velocity integrator (the robot model of §4.2.1) with optional
    /// lag and speed limits, a parallel-jaw gripper pointing down, and an optional rigid
    /// box on a table between the jaws; senses the tool pose and each finger's normal
    /// force. For framework tests and first examples, not a stand-in for the real
    /// plants.
    IntegratorForm as "Integrator" {
        /// Tool origin (midway between the fingertips) at time 0, base frame, m.
        tool_position: (f64, f64, f64) = (0.0, 0.0, 0.025),
        /// Tool yaw about base z at time 0, degrees (the tool always points down).
        tool_yaw_deg: f64 = 0.0,
        /// Jaw opening at time 0, m.
        #[check(non_negative)]
        opening: f64 = 0.06,
        /// Largest jaw opening, m.
        #[check(positive)]
        max_opening: f64 = 0.08,
        /// First-order lag time constant of every axis, s (0: follows its command).
        #[check(non_negative)]
        lag: f64 = 0.0,
        /// Limit on the tool's linear speed, m/s.
        #[check(positive)]
        max_speed: f64 = 0.25,
        /// Limit on the tool's angular speed, rad/s.
        #[check(positive)]
        max_angular_speed: f64 = 1.0,
        /// Limit on the jaw opening rate, m/s.
        #[check(positive)]
        max_grip_speed: f64 = 0.05,
        /// The jaw drive's force: the jaws stop closing while a pad presses this hard, N.
        #[check(positive)]
        max_grip_force: f64 = 15.0,
        /// Penalty stiffness of pad–box contact, N/m.
        #[check(positive)]
        contact_stiffness: f64 = 5000.0,
        /// Control rate: how often the task is ticked, Hz.
        #[check(positive)]
        control_rate_hz: f64 = 100.0,
        /// Physics step, s.
        #[check(positive)]
        physics_step: f64 = 0.001,
        /// Sample rate of the finger force sensors, Hz.
        #[check(positive)]
        finger_force_rate_hz: f64 = 100.0,
        /// Latency of the finger force sensors, s.
        #[check(non_negative)]
        finger_force_latency: f64 = 0.005,
        /// Standard deviation of the finger force noise, N.
        #[check(non_negative)]
        finger_force_noise: f64 = 0.005,
        /// Quantisation step of the finger force readings, N (0: none).
        #[check(non_negative)]
        finger_force_resolution: f64 = 0.001,
        /// The object between the jaws, or `None`.
        object: Option<ObjectForm> = Some(ObjectForm::Box(BoxForm::default())),
        /// `Pads` (flat jaws, a force sensor each) or `Tactile` (the §3 tactile
        /// fingertip on each jaw: a 15.7 mm cylinder along tool x with an 8×8 array and
        /// a force sensor, so that tactile primitives run here too).
        fingers: FingerChoice = FingerChoice::Pads,
    }
}

/// What the jaws carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "fingers")]
pub enum FingerChoice {
    /// Flat cuboid pads with a normal-force sensor each.
    Pads,
    /// Cylindrical tactile fingertips (see `tips.rs` for why cylinders).
    Tactile,
}

deft_framework::form_value!(FingerChoice => "Pads | Tactile");

/// An object in the world.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename = "object")]
pub enum ObjectForm {
    /// See [`BoxForm`].
    Box(BoxForm),
}

// The box checks its own fields as it is read.
deft_framework::form_value!(ObjectForm => "object");

deft_framework::form! {
    /// A rigid box resting on the table (z = 0).
    BoxForm as "Box" {
        /// Edge lengths along the box's x, y, z, m.
        #[check(positive_edges)]
        size: (f64, f64, f64) = (0.04, 0.04, 0.05),
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.1,
        /// Coulomb friction coefficient between the pads and the box.
        #[check(non_negative)]
        friction: f64 = 0.5,
        /// Position of the box centre on the table, base x and y, m (within 100 m of
        /// the base).
        #[check(on_the_table)]
        position: (f64, f64) = (0.0, 0.0),
        /// Rotation about base z, degrees.
        yaw_deg: f64 = 0.0,
    }
}

/// A box has a volume: an edge of 0 or less is a box that cannot be touched (the
/// config's own check would reject it too, but only at the plant, not at the value).
fn positive_edges(name: &'static str, size: &(f64, f64, f64)) -> Result<(), FormError> {
    let (x, y, z) = *size;
    if [x, y, z].iter().all(|e| *e > 0.0 || !e.is_finite()) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must have edges greater than 0, got ({x}, {y}, {z})"
        )))
    }
}

/// How far from the base the tool may start, m, on each axis.
const MAX_TOOL_DISTANCE_M: f64 = 100.0;

/// The box stands on the table top, as near the base as the tool may start: one at
/// 1e308 m tripped parry's cuboid–cuboid separation check in the start-overlap query
/// (found by the fuzzer, case 74039 of seed 4166).
fn on_the_table(name: &'static str, position: &(f64, f64)) -> Result<(), FormError> {
    let (x, y) = *position;
    if [x, y].iter().all(|c| c.abs() <= MAX_TOOL_DISTANCE_M) {
        Ok(())
    } else {
        Err(FormError::new(format!(
            "`{name}` must lie within {MAX_TOOL_DISTANCE_M} m of the base on each axis, got ({x}, {y})"
        )))
    }
}

impl IntegratorForm {
    /// The plant's configuration: the tool always points down, its z axis along
    /// −base z, its jaw axis (y) along −base y when the yaw is 0. Every other parameter
    /// keeps [`IntegratorConfig::default`].
    pub fn config(&self) -> Result<IntegratorConfig, FormError> {
        if self.opening > self.max_opening {
            return Err(FormError::new(format!(
                "`opening` must not exceed `max_opening` ({}), got {}",
                self.max_opening, self.opening
            ))
            .at(&[Seg::Field("opening")])
            .also_at(&[Seg::Field("max_opening")], "the largest opening"));
        }
        // The plant's world is a table top: a start kilometres away is a typo, and one
        // of 1e308 m overflowed parry's contact query into a panic (found by the fuzzer).
        let (x, y, z) = self.tool_position;
        if [x, y, z].iter().any(|c| c.abs() > MAX_TOOL_DISTANCE_M) {
            return Err(FormError::new(format!(
                "`tool_position` must lie within {MAX_TOOL_DISTANCE_M} m of the base on each axis"
            ))
            .at(&[Seg::Field("tool_position")]));
        }
        let d = IntegratorConfig::default();
        let pointing_down =
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        let yaw =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.tool_yaw_deg.to_radians());
        let (x, y, z) = self.tool_position;
        let object = self.object.as_ref().map(|ObjectForm::Box(b)| BoxConfig {
            size_m: Vector3::new(b.size.0, b.size.1, b.size.2),
            mass_kg: b.mass,
            friction_coefficient: b.friction,
            position_xy_m: Vector2::new(b.position.0, b.position.1),
            yaw_rad: b.yaw_deg.to_radians(),
        });
        let mut config = IntegratorConfig {
            physics_step_ns: physics_step(self.physics_step, "physics_step")?,
            control_period_ns: period(self.control_rate_hz, "control_rate_hz")?,
            initial_tool_pose_in_base: Isometry3::from_parts(
                Translation3::new(x, y, z),
                yaw * pointing_down,
            ),
            initial_opening_m: self.opening,
            max_opening_m: self.max_opening,
            lag_time_constant_s: [self.lag; N_AXES],
            max_linear_speed_m_s: self.max_speed,
            max_angular_speed_rad_s: self.max_angular_speed,
            max_grip_speed_m_s: self.max_grip_speed,
            max_grip_force_n: self.max_grip_force,
            contact_stiffness_n_per_m: self.contact_stiffness,
            object,
            tactile_tips: match self.fingers {
                FingerChoice::Pads => None,
                FingerChoice::Tactile => Some(TactileArrayConfig::default()),
            },
            ..d
        };
        config.finger_force_sensor.rate = SampleRate {
            period_ns: period(self.finger_force_rate_hz, "finger_force_rate_hz")?,
            latency_ns: nanos_at("finger_force_latency", self.finger_force_latency)?,
        };
        config.finger_force_sensor.noise_sigma_n = self.finger_force_noise;
        config.finger_force_sensor.resolution_n = self.finger_force_resolution;
        config.tool_pose_sensor.rate.period_ns = config.control_period_ns;
        check_start(&config)?;
        Ok(config)
    }
}

/// The jaws must not start inside the box. When an opening wider than the box would
/// clear it, the opening is what to change; otherwise the tool is placed into the box.
fn check_start(config: &IntegratorConfig) -> Result<(), FormError> {
    let Some(overlap) = start_overlap(config) else {
        return Ok(());
    };
    let depth_mm = overlap.depth_m * 1e3;
    let message = format!(
        "the jaws would start inside the box: finger {}'s pad overlaps it by {depth_mm:.3} mm",
        overlap.finger
    );
    let box_label = "the box";
    let error = if config.initial_opening_m <= overlap.box_across_jaws_m {
        FormError::new(message)
            .at(&[Seg::Field("opening")])
            .with_help(format!(
                "open the jaws wider than the box ({} m across the jaw axis), or start the \
                 tool clear of it",
                round_to_micrometres(overlap.box_across_jaws_m)
            ))
    } else {
        FormError::new(message)
            .at(&[Seg::Field("tool_position")])
            .with_help("start the tool with the box between the jaws, or clear of it")
    };
    Err(error.also_at(&[Seg::Field("object")], box_label))
}

/// A length for a message, without the rounding noise of the pose products.
fn round_to_micrometres(x_m: f64) -> f64 {
    (x_m * 1e6).round() / 1e6
}

impl PlantForm for IntegratorForm {
    const PARTS: &'static [ItemDoc] = &[BoxForm::DOC];

    fn build(&self) -> Result<Box<dyn Plant>, FormError> {
        let plant = IntegratorPlant::new(self.config()?).map_err(|e| {
            // The form's own checks reject every value of a file that the config
            // would; what the config still finds is reported at the plant.
            FormError::new(format!("impossible Integrator plant: {e}"))
        })?;
        Ok(Box::new(plant))
    }

    fn default_plant() -> Result<Box<dyn Plant>, FormError> {
        let plant = IntegratorPlant::new(IntegratorConfig::default())
            .map_err(|e| FormError::new(format!("impossible Integrator plant: {e}")))?;
        Ok(Box::new(plant))
    }
}
