//! Specs of the plants a scenario can run on.

use serde::Deserialize;

use crate::check::{Check, Checker, non_negative, positive};
use crate::ron_struct;

/// The plant of a scenario.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum PlantChoice {
    /// See [`IntegratorSpec`].
    Integrator(IntegratorSpec),
    /// See [`FingerRigSpec`](super::FingerRigSpec).
    FingerRig(super::FingerRigSpec),
}

impl Check for PlantChoice {
    fn check(&self, c: &mut Checker) {
        match self {
            PlantChoice::Integrator(s) => s.check(c),
            PlantChoice::FingerRig(s) => s.check(c),
        }
    }
}

ron_struct! {
    /// The tool frame as a velocity integrator (the robot model of §4.2.1) with optional
    /// lag and speed limits, a parallel-jaw gripper pointing down, and an optional rigid
    /// box on a table between the jaws; senses the tool pose and each finger's normal
    /// force. For framework tests and first examples, not a stand-in for the real
    /// plants.
    IntegratorSpec as "Integrator" {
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
        object: Option<ObjectSpec> = Some(ObjectSpec::Box(BoxSpec::default())),
    }
}

/// An object in the world.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum ObjectSpec {
    /// See [`BoxSpec`].
    Box(BoxSpec),
}

impl Check for ObjectSpec {
    fn check(&self, c: &mut Checker) {
        match self {
            ObjectSpec::Box(s) => s.check(c),
        }
    }
}

ron_struct! {
    /// A rigid box resting on the table (z = 0).
    BoxSpec as "Box" {
        /// Edge lengths along the box's x, y, z, m.
        size: (f64, f64, f64) = (0.04, 0.04, 0.05),
        /// Mass, kg.
        #[check(positive)]
        mass: f64 = 0.1,
        /// Coulomb friction coefficient between the pads and the box.
        #[check(non_negative)]
        friction: f64 = 0.5,
        /// Position of the box centre on the table, base x and y, m.
        position: (f64, f64) = (0.0, 0.0),
        /// Rotation about base z, degrees.
        yaw_deg: f64 = 0.0,
    }
}

impl Default for BoxSpec {
    fn default() -> Self {
        BoxSpec {
            size: (0.04, 0.04, 0.05),
            mass: 0.1,
            friction: 0.5,
            position: (0.0, 0.0),
            yaw_deg: 0.0,
        }
    }
}
