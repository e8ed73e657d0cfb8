//! The plant registry: turns a scenario's plant spec into a simulated plant.

use deft_framework::{Plant, SampleRate, hertz_to_period, seconds_to_nanos};
use deft_plants::integrator::{BoxConfig, IntegratorConfig, IntegratorPlant};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};

use crate::check::Checker;
use crate::spec::{
    BoxRollSpec, DriveSpec, FingerRigSpec, FingertipSpec, FixtureSpec, IntegratorSpec, ObjectSpec,
    PinMotionSpec, PlantChoice, RollProfileSpec,
};
use deft_plants::rig::{
    BoxFixture, BoxRoll, FingerRig, FingerRigConfig, Fingertip, Fixture, PinFixture, PinMotion,
    PlateFixture, RollProfile, SlideFixture, StageDrive, StressRateTipConfig, TactileTipConfig,
};
use deft_plants::sensors::lumped_finger::GearedVibration;

/// Names of the plants a scenario can use.
pub const PLANT_NAMES: &[&str] = &["Integrator", "FingerRig"];

/// Builds the plant of a scenario; configuration errors are reported at the plant.
pub fn build_plant(choice: &PlantChoice, c: &mut Checker) -> Option<Box<dyn Plant>> {
    match choice {
        PlantChoice::Integrator(spec) => {
            let plant = integrator_config(spec)
                .and_then(|config| IntegratorPlant::new(config).map_err(|e| e.to_string()));
            match plant {
                Ok(plant) => Some(Box::new(plant)),
                Err(e) => {
                    c.error(format!("impossible Integrator plant: {e}"), None);
                    None
                }
            }
        }
        PlantChoice::FingerRig(spec) => {
            let rig = finger_rig_config(spec)
                .and_then(|config| FingerRig::new(config).map_err(|e| e.to_string()));
            match rig {
                Ok(rig) => Some(Box::new(rig)),
                Err(e) => {
                    c.error(format!("impossible FingerRig: {e}"), None);
                    None
                }
            }
        }
    }
}

/// A plant with its default configuration, by name (for `deft check --plant`).
pub fn default_plant(name: &str) -> Option<Box<dyn Plant>> {
    match name {
        "Integrator" => IntegratorPlant::new(IntegratorConfig::default())
            .ok()
            .map(|p| Box::new(p) as Box<dyn Plant>),
        "FingerRig" => FingerRig::new(FingerRigConfig::default())
            .ok()
            .map(|p| Box::new(p) as Box<dyn Plant>),
        _ => None,
    }
}

fn period(hz: f64, what: &str) -> Result<u64, String> {
    hertz_to_period(hz).ok_or_else(|| format!("{what} {hz} Hz gives no usable period"))
}

/// Maps the RON spec onto the plant's configuration. The tool always points down: its
/// z axis along −base z, its jaw axis (y) along −base y when the yaw is 0.
pub fn integrator_config(s: &IntegratorSpec) -> Result<IntegratorConfig, String> {
    let d = IntegratorConfig::default();
    let pointing_down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), s.tool_yaw_deg.to_radians());
    let (x, y, z) = s.tool_position;
    let object = s.object.as_ref().map(|ObjectSpec::Box(b)| BoxConfig {
        size_m: Vector3::new(b.size.0, b.size.1, b.size.2),
        mass_kg: b.mass,
        friction_coefficient: b.friction,
        position_xy_m: Vector2::new(b.position.0, b.position.1),
        yaw_rad: b.yaw_deg.to_radians(),
    });
    let mut config = IntegratorConfig {
        physics_step_ns: seconds_to_nanos(s.physics_step)
            .filter(|&n| n > 0)
            .ok_or("physics_step rounds to 0 ns")?,
        control_period_ns: period(s.control_rate_hz, "control_rate_hz")?,
        initial_tool_pose_in_base: Isometry3::from_parts(
            Translation3::new(x, y, z),
            yaw * pointing_down,
        ),
        initial_opening_m: s.opening,
        max_opening_m: s.max_opening,
        lag_time_constant_s: [s.lag; deft_framework::N_AXES],
        max_linear_speed_m_s: s.max_speed,
        max_angular_speed_rad_s: s.max_angular_speed,
        max_grip_speed_m_s: s.max_grip_speed,
        contact_stiffness_n_per_m: s.contact_stiffness,
        object,
        ..d
    };
    config.finger_force_sensor.rate = SampleRate {
        period_ns: period(s.finger_force_rate_hz, "finger_force_rate_hz")?,
        latency_ns: seconds_to_nanos(s.finger_force_latency)
            .ok_or("finger_force_latency is out of range")?,
    };
    config.finger_force_sensor.noise_sigma_n = s.finger_force_noise;
    config.finger_force_sensor.resolution_n = s.finger_force_resolution;
    config.tool_pose_sensor.rate.period_ns = config.control_period_ns;
    Ok(config)
}

/// The sensor unit whose calibration error a rig's `calibration_error` draws: a fixed
/// miscalibration of the sensor, the same in every run whatever the run's seed.
const FORCE_TORQUE_UNIT_SEED: u64 = 1;

/// Maps the rig's RON spec onto its configuration.
pub fn finger_rig_config(s: &FingerRigSpec) -> Result<FingerRigConfig, String> {
    let mut config = FingerRigConfig {
        physics_step_ns: seconds_to_nanos(s.physics_step)
            .filter(|&n| n > 0)
            .ok_or("physics_step rounds to 0 ns")?,
        control_period_ns: period(s.control_rate_hz, "control_rate_hz")?,
        ..FingerRigConfig::default()
    };
    config.stage.initial_position_m = [s.start.0, s.start.1];
    config.stage.max_speed_m_s = s.max_speed;
    config.stage.max_acceleration_m_s2 = s.max_acceleration;
    config.stage.position_rate.period_ns = config.control_period_ns;
    config.stage.drive = match s.drive {
        DriveSpec::Smooth => StageDrive::Smooth,
        DriveSpec::Geared => StageDrive::Geared(GearedVibration::default()),
    };
    config.fingertip = match s.fingertip {
        FingertipSpec::StressRateTip => {
            let mut tip = StressRateTipConfig::default();
            tip.stress_rate.low_pass_corner_hz = s.stress_rate_corner_hz;
            Fingertip::StressRateTip(tip)
        }
        FingertipSpec::TactileTip => {
            let mut tip = TactileTipConfig::default();
            if s.calibration_error > 0.0 {
                tip.force_torque = tip.force_torque.with_random_calibration_error(
                    s.calibration_error,
                    FORCE_TORQUE_UNIT_SEED,
                    tip.unit_id,
                );
            }
            Fingertip::TactileTip(tip)
        }
    };
    config.fixture = match &s.fixture {
        FixtureSpec::Free => Fixture::None,
        FixtureSpec::Plate(p) => Fixture::Plate(PlateFixture {
            surface_x_m: p.surface,
            contact_angle_rad: p.contact_angle_deg.to_radians(),
        }),
        FixtureSpec::Slide(p) => Fixture::Slide(SlideFixture {
            surface_x_m: p.surface,
            shear_load_n: p.shear_load,
            friction_coefficient: p.friction,
            kinetic_ratio: p.kinetic_ratio,
            mass_kg: p.mass,
            contact_angle_rad: p.contact_angle_deg.to_radians(),
            release_s: p.release,
        }),
        FixtureSpec::Pin(p) => Fixture::Pin(PinFixture {
            contact_angle_rad: p.contact_angle_deg.to_radians(),
            grasp_force_n: p.grasp_force,
            force_ramp_s: p.force_ramp,
            impact_overshoot_n: p.impact_overshoot,
            tip_radius_m: p.tip_radius,
            mass_kg: p.mass,
            motion: match &p.motion {
                PinMotionSpec::Hold => PinMotion::Hold,
                PinMotionSpec::Rotate(r) => PinMotion::Rotate {
                    amplitude_rad: r.amplitude_deg.to_radians(),
                    period_s: r.period,
                },
            },
            ..PinFixture::default()
        }),
        FixtureSpec::HeldBox(p) => Fixture::Box(BoxFixture {
            grasp_force_n: p.grasp_force,
            force_ramp_s: p.force_ramp,
            impact_overshoot_n: p.impact_overshoot,
            mass_kg: p.mass,
            roll: match &p.roll {
                BoxRollSpec::Hold => BoxRoll::Hold,
                BoxRollSpec::Roll(r) => BoxRoll::Roll {
                    amplitude_rad: r.amplitude_deg.to_radians(),
                    period_s: r.period,
                    profile: match r.profile {
                        RollProfileSpec::Triangle => RollProfile::Triangle,
                        RollProfileSpec::Trapezoid => RollProfile::Trapezoid,
                    },
                },
            },
            ..BoxFixture::default()
        }),
    };
    Ok(config)
}
