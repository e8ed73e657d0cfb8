//! The finger rig's spec: one instrumented fingertip on a driven two-axis stage.

use serde::Deserialize;

use crate::check::{Check, Checker, magnitude_at_most, non_negative, positive};
use crate::ron_struct;

ron_struct! {
    /// One instrumented fingertip on a driven two-axis stage, the thesis's bench
    /// apparatus (Fig 2.7, 2.9, 2.12, 3.8): x along the fingertip's outward normal
    /// (towards the fixture), y tangential; commands vx vy; senses the stage position
    /// and the fingertip's sensors. For the sensing experiments of chapters 2 and 3.
    FingerRigSpec as "FingerRig" {
        /// `StressRateTip` (§2: force sensor, skin accelerometer, four stress-rate
        /// strips, 12.5 mm radius) or `TactileTip` (§3: 8×8 tactile array and 3-axis
        /// force/torque sensor, 15.7 mm radius, 35 g).
        fingertip: FingertipSpec = FingertipSpec::StressRateTip,
        /// `Smooth` (direct drive) or `Geared` (transmission vibration, Fig 2.9).
        drive: DriveSpec = DriveSpec::Smooth,
        /// What the fingertip meets: `Free`, `Plate(...)`, `Slide(...)`, `Pin(...)` or
        /// `HeldBox(...)`.
        fixture: FixtureSpec = FixtureSpec::Free,
        /// Stage position at time 0, m.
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
        /// Corner of the stress-rate strips' 2-pole low pass, Hz (30: the thesis's
        /// filter; a corner far above the band, e.g. 1000, is the "unfiltered" trace of
        /// Fig 2.11).
        #[check(positive)]
        stress_rate_corner_hz: f64 = 30.0,
        /// Calibration error of the tactile tip's force/torque sensor: relative standard
        /// deviation of each entry of its decoding matrix (the "calibration
        /// difficulties" of §3.3.2); fixed per sensor unit, not per run.
        #[check(non_negative)]
        calibration_error: f64 = 0.0,
    }
}

/// Which instrumented fingertip the stage carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum FingertipSpec {
    /// The §2 fingertip: force sensor, skin accelerometer, stress-rate strips.
    StressRateTip,
    /// The §3 fingertip: tactile array and fingertip force/torque sensor.
    TactileTip,
}

/// How the stage is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum DriveSpec {
    /// Smooth direct drive (the planar hand).
    Smooth,
    /// A geared transmission with its vibration (the industrial arm of Fig 2.9).
    Geared,
}

/// What the fingertip meets.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum FixtureSpec {
    /// Nothing: free motion.
    Free,
    /// See [`PlateSpec`].
    Plate(PlateSpec),
    /// See [`SlideSpec`].
    Slide(SlideSpec),
    /// See [`PinSpec`].
    Pin(PinSpec),
    /// See [`HeldBoxSpec`].
    HeldBox(HeldBoxSpec),
}

ron_struct! {
    /// A rigid plate facing the fingertip (Fig 2.8, 2.10).
    PlateSpec as "Plate" {
        /// Stage x at which the fingertip touches the plate, m.
        surface: f64 = 0.002,
        /// Where on the fingertip it touches: angle from θ = 0, degrees.
        #[check(magnitude_at_most(80.0))]
        contact_angle_deg: f64 = 0.0,
    }
}

ron_struct! {
    /// The incipient-slip bench of Fig 2.12: a slide on a linear bearing under the
    /// fingertip, pulled along +y by a hanging weight, held by a latch until `release`.
    SlideSpec as "Slide" {
        /// Stage x at which the fingertip touches the slide, m.
        surface: f64 = 0.002,
        /// Pull of the hanging weight, N.
        #[check(non_negative)]
        shear_load: f64 = 0.5,
        /// Static friction coefficient between skin and slide.
        #[check(non_negative)]
        friction: f64 = 0.5,
        /// Kinetic over static friction, in (0, 1].
        #[check(positive)]
        kinetic_ratio: f64 = 0.8,
        /// Mass of slide and weight, kg.
        #[check(positive)]
        mass: f64 = 0.1,
        /// Where on the fingertip the slide touches: angle from θ = 0, degrees (20.2°:
        /// the contact covers the two strips on the +θ side only, as in Fig 2.15).
        #[check(magnitude_at_most(80.0))]
        contact_angle_deg: f64 = 20.17,
        /// When the latch lets the slide go, s.
        #[check(non_negative)]
        release: f64 = 0.5,
    }
}

ron_struct! {
    /// A pin held against the fingertip by the other finger (§3.4.3), pressing with the
    /// grasp force along the grasp axis; optionally rotated about its centre.
    PinSpec as "Pin" {
        /// Where on the fingertip the pin touches: angle from θ = 0, degrees (−10.9°
        /// is the thesis's 3 mm off centre).
        #[check(magnitude_at_most(80.0))]
        contact_angle_deg: f64 = 0.0,
        /// Grasp force, N.
        #[check(non_negative)]
        grasp_force: f64 = 3.0,
        /// Time the grasp force takes to ramp up at the start, s.
        #[check(non_negative)]
        force_ramp: f64 = 0.1,
        /// Impact overshoot at the end of the ramp, N (about 1 N in Fig 3.9).
        #[check(non_negative)]
        impact_overshoot: f64 = 0.0,
        /// Radius of the pin's spherical tip, m.
        #[check(positive)]
        tip_radius: f64 = 0.0016,
        /// Pin mass, kg.
        #[check(non_negative)]
        mass: f64 = 0.0042,
        /// `Hold`, or `Rotate(amplitude_deg: 20.0, period: 2.0)`: the force direction
        /// swings by a triangle wave.
        motion: PinMotionSpec = PinMotionSpec::Hold,
    }
}

/// What the hand does with the pin.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum PinMotionSpec {
    /// Keeps it still.
    Hold,
    /// See [`RotateSpec`].
    Rotate(RotateSpec),
}

ron_struct! {
    /// The pin rotated about its centre: its force direction follows a triangle wave.
    RotateSpec as "Rotate" {
        /// Amplitude, degrees.
        #[check(magnitude_at_most(80.0))]
        amplitude_deg: f64 = 20.0,
        /// Period, s.
        #[check(positive)]
        period: f64 = 2.0,
    }
}

ron_struct! {
    /// A flat box face held against the fingertip (§3.4.4), rolling on it as the hand
    /// turns it: the line contact moves to the face's tilt.
    HeldBoxSpec as "HeldBox" {
        /// Grasp force along the face normal, N.
        #[check(non_negative)]
        grasp_force: f64 = 3.0,
        /// Time the grasp force takes to ramp up at the start, s.
        #[check(non_negative)]
        force_ramp: f64 = 0.1,
        /// Impact overshoot at the end of the ramp, N.
        #[check(non_negative)]
        impact_overshoot: f64 = 0.0,
        /// Box mass, kg.
        #[check(non_negative)]
        mass: f64 = 0.077,
        /// `Hold`, or `Roll(amplitude_deg, period, profile: Triangle | Trapezoid)`.
        roll: BoxRollSpec = BoxRollSpec::Hold,
    }
}

/// The box's roll program.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub enum BoxRollSpec {
    /// The face stays square to the fingertip.
    Hold,
    /// See [`RollSpec`].
    Roll(RollSpec),
}

ron_struct! {
    /// The face tilts back and forth: `Triangle` (box rotation, Fig 3.14) or
    /// `Trapezoid` (box translation, the fingers rolling mostly on one leg, Fig 3.13).
    RollSpec as "Roll" {
        /// Amplitude, degrees.
        #[check(magnitude_at_most(80.0))]
        amplitude_deg: f64 = 20.0,
        /// Period, s.
        #[check(positive)]
        period: f64 = 4.0,
        /// `Triangle` or `Trapezoid`.
        profile: RollProfileSpec = RollProfileSpec::Triangle,
    }
}

/// Shape of a roll program.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum RollProfileSpec {
    /// Constant-rate back and forth.
    Triangle,
    /// Twice as fast, with dwells at the ends.
    Trapezoid,
}

impl Check for FixtureSpec {
    fn check(&self, c: &mut Checker) {
        match self {
            FixtureSpec::Free => {}
            FixtureSpec::Plate(s) => s.check(c),
            FixtureSpec::Slide(s) => s.check(c),
            FixtureSpec::Pin(s) => s.check(c),
            FixtureSpec::HeldBox(s) => s.check(c),
        }
    }
}

impl Check for PinMotionSpec {
    fn check(&self, c: &mut Checker) {
        if let PinMotionSpec::Rotate(s) = self {
            s.check(c);
        }
    }
}

impl Check for BoxRollSpec {
    fn check(&self, c: &mut Checker) {
        if let BoxRollSpec::Roll(s) = self {
            s.check(c);
        }
    }
}

macro_rules! check_nothing {
    ($($t:ty),*) => { $( impl Check for $t { fn check(&self, _: &mut Checker) {} } )* };
}
check_nothing!(FingertipSpec, DriveSpec, RollProfileSpec);
