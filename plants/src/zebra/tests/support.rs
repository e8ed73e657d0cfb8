//! Shared helpers: a plant, commands, and the tool's rotation about its x axis.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use deft_framework::{Axis, AxisVector, Command, ControlMode, Plant};

use crate::zebra::{ZebraZeroConfig, ZebraZeroPlant};

/// A plant of `config`.
pub fn plant(config: ZebraZeroConfig) -> ZebraZeroPlant {
    ZebraZeroPlant::new(config).expect("a valid config")
}

/// A velocity command on one axis.
pub fn command(axis: Axis, v: f64) -> Command {
    let mut velocity = AxisVector::zeros();
    velocity[axis.index()] = v;
    Command {
        velocity,
        mode: ControlMode::Velocity,
    }
}

/// Runs `command` for `seconds` (whole control periods).
pub fn run(plant: &mut ZebraZeroPlant, command: &Command, seconds: f64) {
    let period = plant.config().control_period_ns;
    let ticks = (seconds * 1e9 / period as f64).round() as u64;
    for _ in 0..ticks {
        let until = plant.time_ns() + period;
        plant.advance(command, until);
    }
}

/// Rotation of `pose` from `reference` about `reference`'s x axis (the tool's
/// cylinder axis: the orientation the fingertips see), rad.
pub fn rotation_about_tool_x(reference: &Isometry3<f64>, pose: &Isometry3<f64>) -> f64 {
    let relative: UnitQuaternion<f64> = reference.rotation.inverse() * pose.rotation;
    relative.scaled_axis().dot(&Vector3::x())
}

/// The default config with the arm's friction and backlash removed.
pub fn ideal_drives() -> ZebraZeroConfig {
    let mut config = ZebraZeroConfig::default();
    for joint in &mut config.arm.joints {
        joint.coulomb_friction_nm = 0.0;
        joint.link_friction_nm = 0.0;
        joint.backlash_rad = 0.0;
    }
    config
}
