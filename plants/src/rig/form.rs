//! The finger rig as a scenario file writes it: [`FingerRigForm`] (`FingerRig(...)`),
//! its fingertip and drive choices and its fixture ([`FixtureForm`], in `form/fixtures.rs`),
//! mapped onto a [`FingerRigConfig`].

mod array;
mod fixtures;
mod force_sensor;
mod strips;

pub use array::TactileArrayForm;
pub use force_sensor::ForceSensorForm;

pub use fixtures::{
    BoxRollForm, FixtureForm, HeldBoxForm, PinForm, PinMotionForm, PlateForm, RollForm,
    RollProfileChoice, RotateForm, SlideForm,
};
pub use strips::StressRateForm;

use serde::Deserialize;

use deft_framework::Plant;
use deft_framework::form::check::positive;
use deft_framework::form::{Documented, FormError, ItemDoc, PlantForm, Seg};

use super::config::{
    FingerRigConfig, Fingertip, StageDrive, StressRateTipConfig, TactileTipConfig,
};
use super::plant::FingerRig;
use crate::form_time::{period, physics_step};
use crate::sensors::lumped_finger::GearedVibration;

deft_framework::form! {
    /// One instrumented fingertip on a driven two-axis stage, the thesis's bench
    /// apparatus (Fig 2.7, 2.9, 2.12, 3.8): x along the fingertip's outward normal
    /// (towards the fixture), y tangential; commands vx vy; senses the stage position
    /// and the fingertip's sensors. For the sensing experiments of chapters 2 and 3.
    FingerRigForm as "FingerRig" {
        /// `StressRateTip` (§2: force sensor, skin accelerometer, four stress-rate
        /// strips, 12.5 mm radius) or `TactileTip` (§3: 8×8 tactile array and 3-axis
        /// force/torque sensor, 15.7 mm radius, 35 g).
        fingertip: FingertipChoice = FingertipChoice::StressRateTip,
        /// `Smooth` (direct drive) or `Geared` (transmission vibration, Fig 2.9).
        drive: DriveChoice = DriveChoice::Smooth,
        /// What the fingertip meets: `Free`, `Plate(...)`, `Slide(...)`, `Pin(...)` or
        /// `HeldBox(...)`.
        fixture: FixtureForm = FixtureForm::Free,
        /// Stage position at time 0, m (each coordinate within the stage's ±1 m
        /// travel).
        #[check(within_travel)]
        start: (f64, f64) = (0.0, 0.0),
        /// Stage speed limit, m/s.
        #[check(positive)]
        max_speed: f64 = 0.2,
        /// Stage acceleration limit, m/s² (the corners of a fast path, the reversal).
        #[check(positive)]
        max_acceleration: f64 = 1.3,
        /// Control rate: how often the task is ticked, Hz.
        #[check(positive)]
        control_rate_hz: f64 = 1000.0,
        /// Physics step, s (at most 0.2 ms for the fingertip's 808 Hz mode).
        #[check(positive)]
        physics_step: f64 = 0.0001,
        /// The stress-rate fingertip's sensor parameters: `Strips(low_pass_corner_hz:
        /// 1000.0)` for the "unfiltered" strips of Fig 2.11 (ignored by the tactile
        /// tip).
        strips: StressRateForm = StressRateForm::default(),
        /// The tactile tip's force/torque sensor and its calibration: `ForceSensor(...)`
        /// (ignored by the stress-rate tip).
        force_sensor: ForceSensorForm = ForceSensorForm::default(),
        /// The tactile tip's array imperfections: `Array(...)` (ignored by the
        /// stress-rate tip).
        array: TactileArrayForm = TactileArrayForm::default(),
    }
}

/// Which instrumented fingertip the stage carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "fingertip")]
pub enum FingertipChoice {
    /// The §2 fingertip: force sensor, skin accelerometer, stress-rate strips.
    StressRateTip,
    /// The §3 fingertip: tactile array and fingertip force/torque sensor.
    TactileTip,
}

/// How the stage is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename = "drive")]
pub enum DriveChoice {
    /// Smooth direct drive (the planar hand).
    Smooth,
    /// A geared transmission with its vibration (the industrial arm of Fig 2.9).
    Geared,
}

deft_framework::form_value!(
    FingertipChoice => "StressRateTip | TactileTip",
    DriveChoice => "Smooth | Geared",
);

/// How far the stage travels from its origin along each axis, m. The rig is a bench
/// stage whose fixtures sit millimetres from the origin; the bound refuses a start such
/// as 1e308 m (found by the fuzzer), from which a task's position error overflows into
/// a non-finite command.
const TRAVEL_M: f64 = 1.0;

/// `#[check(within_travel)]`: both coordinates within ±[`TRAVEL_M`] (a non-finite one
/// is left to the finiteness check).
fn within_travel(name: &'static str, p: &(f64, f64)) -> Result<(), FormError> {
    match [p.0, p.1]
        .into_iter()
        .find(|x| x.is_finite() && x.abs() > TRAVEL_M)
    {
        Some(x) => Err(FormError::new(format!(
            "`{name}` must be within the stage's travel of ±{TRAVEL_M} m, got {x}"
        ))),
        None => Ok(()),
    }
}

impl FingerRigForm {
    /// The rig's configuration. Every parameter the file does not set keeps
    /// [`FingerRigConfig::default`].
    pub fn config(&self) -> Result<FingerRigConfig, FormError> {
        let mut config = FingerRigConfig {
            physics_step_ns: physics_step(self.physics_step, "physics_step")?,
            control_period_ns: period(self.control_rate_hz, "control_rate_hz")?,
            ..FingerRigConfig::default()
        };
        config.stage.initial_position_m = [self.start.0, self.start.1];
        config.stage.max_speed_m_s = self.max_speed;
        config.stage.max_acceleration_m_s2 = self.max_acceleration;
        config.stage.position_rate.period_ns = config.control_period_ns;
        config.stage.drive = match self.drive {
            DriveChoice::Smooth => StageDrive::Smooth,
            DriveChoice::Geared => StageDrive::Geared(GearedVibration::default()),
        };
        config.fingertip = match self.fingertip {
            FingertipChoice::StressRateTip => {
                let mut tip = StressRateTipConfig::default();
                self.strips.apply(&mut tip);
                Fingertip::StressRateTip(tip)
            }
            FingertipChoice::TactileTip => {
                let mut tip = TactileTipConfig::default();
                self.array.apply(&mut tip.array);
                tip.force_torque = self
                    .force_sensor
                    .config()
                    .map_err(|e| e.under(Seg::Field("force_sensor")))?;
                Fingertip::TactileTip(tip)
            }
        };
        config.fixture = self
            .fixture
            .fixture()
            .map_err(|e| e.under(Seg::Field("fixture")))?;
        Ok(config)
    }
}

impl PlantForm for FingerRigForm {
    const PARTS: &'static [ItemDoc] = &[
        ItemDoc::positional("Free", "Free", "Nothing to touch: free motion."),
        PlateForm::DOC,
        SlideForm::DOC,
        PinForm::DOC,
        HeldBoxForm::DOC,
        RotateForm::DOC,
        RollForm::DOC,
        StressRateForm::DOC,
        ForceSensorForm::DOC,
        TactileArrayForm::DOC,
    ];

    fn build(&self) -> Result<Box<dyn Plant>, FormError> {
        let rig = FingerRig::new(self.config()?).map_err(|e| {
            // The form's own checks reject every value of a file that the config
            // would; what the config still finds is reported at the plant.
            FormError::new(format!("impossible FingerRig: {e}"))
        })?;
        Ok(Box::new(rig))
    }

    fn default_plant() -> Result<Box<dyn Plant>, FormError> {
        let rig = FingerRig::new(FingerRigConfig::default())
            .map_err(|e| FormError::new(format!("impossible FingerRig: {e}")))?;
        Ok(Box::new(rig))
    }
}
