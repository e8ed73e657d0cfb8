//! The Zebra-Zero as a scenario file writes it: [`ZebraZeroForm`] (`ZebraZero(...)`)
//! with its parts [`ArmForm`], [`GripperForm`], [`TipsForm`], [`WristForm`] and
//! [`ForceFloatForm`], mapped onto a [`ZebraZeroConfig`]. Every parameter the file does
//! not set keeps the documented default of the config it maps onto.

use deft_framework::form::check::{
    at_most, non_negative, non_negative_pair, positive, positive_pair,
};
use deft_framework::form::{Documented, FormError, ItemDoc, PlantForm, Seg};
use deft_framework::{Plant, SampleRate};

use super::arm::{BacklashStart, N_JOINTS};
use super::cameras::CamerasForm;
use super::config::{ZebraZeroConfig, zebra_tactile_array};
use super::plant::ZebraZeroPlant;
use super::world::ZebraObjectForm;
use super::world::form::{
    FloppyForm, HumanForm, PenForm, PlateForm, RandomForm, RodForm, WaypointForm, WaypointsForm,
};
use crate::form_time::{period, physics_step};

deft_framework::form! {
    /// The Zebra-Zero of §4.3.1 in free space: a six-joint arm velocity-controlled in
    /// the tool frame by joint servos with friction and backlash, a screw-driven
    /// parallel-jaw gripper with motor inertia, two 2.54 cm radius cylindrical
    /// fingertips with 8×8 tactile arrays on long cables, a wrist force/torque sensor
    /// and the force-float ("sfloat") mode. Senses the tool pose from its encoders,
    /// the arrays, each array's total force and the wrist wrench; commands
    /// `vx vy vz wx wy wz grip`.
    ZebraZeroForm as "ZebraZero" {
        /// Joint angles at time 0, rad, six of them (`[0.0, 1.5708, ...]`), or `None`
        /// for home (0, π/2, −π/2, 0, −π/2, 0): the tool pointing forward (base +x),
        /// 0.44 m in front of the base and 0.0475 m up, fingertip axes vertical.
        start: Option<Vec<f64>> = None,
        /// Jaw opening at time 0, m.
        #[check(non_negative)]
        opening: f64 = 0.05,
        /// The arm's drives: `Arm(...)`.
        arm: ArmForm = ArmForm::default(),
        /// The screw gripper: `Gripper(...)`.
        gripper: GripperForm = GripperForm::default(),
        /// The fingertips' tactile arrays: `Tips(...)`.
        tips: TipsForm = TipsForm::default(),
        /// The wrist force/torque sensor: `Wrist(...)`.
        wrist: WristForm = WristForm::default(),
        /// The force-float mode's admittance: `Sfloat(...)`.
        force_float: ForceFloatForm = ForceFloatForm::default(),
        /// Control rate: how often the host resolves the command and the task is
        /// ticked, Hz (10–2000: slower than 10 Hz the host could not follow its own
        /// 30 Hz vision).
        #[check(host_rate)]
        control_rate_hz: f64 = 100.0,
        /// Physics step, s (at most 0.001: the stiffest drive mode, ≈ 150 Hz, needs
        /// several steps per cycle to be integrated stably and accurately).
        #[check(physics_step_bound)]
        physics_step: f64 = 0.0005,
        /// Fastest tool speed the host accepts, m/s.
        #[check(positive)]
        max_speed: f64 = 0.3,
        /// Fastest tool turn the host accepts, rad/s.
        #[check(positive)]
        max_angular_speed: f64 = 1.5,
        /// The object of the experiment (`None`: free space).
        object: Option<ZebraObjectForm> = None,
        /// The stereo cameras and their feature tracker.
        cameras: CamerasForm = CamerasForm::default(),
    }
}

deft_framework::form! {
    /// The arm's drive trains, as pairs (shoulder and elbow joints 1–3, wrist joints
    /// 4–6). Every default is an estimate for a geared research arm (see
    /// `ArmConfig`).
    ArmForm as "Arm" {
        /// From the flange to the tool origin (midway between the fingertips), m.
        #[check(non_negative)]
        tool_offset: f64 = 0.10,
        /// Bandwidth of every joint's velocity servo, Hz.
        #[check(positive)]
        servo_bandwidth_hz: f64 = 15.0,
        /// Gear backlash at the output, total dead zone, degrees.
        #[check(non_negative_pair)]
        backlash_deg: (f64, f64) = (0.3, 0.6),
        /// Coulomb friction of motor and gear train at the output, N·m.
        #[check(non_negative_pair)]
        friction: (f64, f64) = (2.0, 0.3),
        /// Coulomb friction of the output bearings, N·m.
        #[check(non_negative_pair)]
        link_friction: (f64, f64) = (0.3, 0.03),
        /// Gear stiffness once engaged, N·m/rad.
        #[check(positive_pair)]
        gear_stiffness: (f64, f64) = (3.0e4, 2.0e3),
        /// Servo torque limit at the output, N·m.
        #[check(positive_pair)]
        torque_limit: (f64, f64) = (30.0, 3.0),
        /// Encoder resolution at the output, rad (0: exact).
        #[check(non_negative)]
        encoder_resolution: f64 = 3.141592653589793e-5,
        /// Where each link starts inside its gear's backlash: `Seeded` (drawn from the
        /// run's seed, uniformly over the dead zone, per joint) or `Centred` (every
        /// link in the middle, the same on every seed).
        backlash_start: BacklashStartForm = BacklashStartForm::Seeded,
    }
}

deft_framework::form_enum! {
    /// Where each link of the arm starts inside its gear's backlash at time 0.
    BacklashStartForm as "Seeded | Centred" {
        /// Drawn from the run's seed, independently per joint and uniformly over the
        /// whole dead zone: a real arm's gears rest wherever the previous motion left
        /// them, which nobody knows at the start of a trial (§4.3.3: "variations ...
        /// due to friction and backlash of the robot").
        Seeded;
        /// Every link in the middle of its backlash on every seed: an arm with no
        /// history, for comparing runs without the backlash's trial-to-trial spread.
        Centred;
    }
}

deft_framework::form! {
    /// The screw gripper: a DC motor with a velocity servo on a self-locking lead screw.
    GripperForm as "Gripper" {
        /// Rotor and gearhead inertia at the screw, kg·m² (its momentum overshoots a
        /// stop).
        #[check(non_negative)]
        motor_inertia: f64 = 5.0e-5,
        /// Motor torque limit at the screw, N·m (sets the stall grip force).
        #[check(positive)]
        torque_limit: f64 = 0.025,
        /// Velocity servo gain, N·m·s/rad.
        #[check(positive)]
        velocity_gain: f64 = 5.0e-3,
        /// No-load Coulomb friction at the screw, N·m.
        #[check(non_negative)]
        friction: f64 = 0.002,
        /// Opening change per screw turn, m.
        #[check(positive)]
        lead: f64 = 0.002,
        /// Screw efficiency, at most 0.5 (self-locking).
        #[check(self_locking)]
        efficiency: f64 = 0.3,
        /// Fastest opening rate, m/s.
        #[check(positive)]
        max_speed: f64 = 0.02,
        /// Largest opening, m.
        #[check(positive)]
        max_opening: f64 = 0.08,
    }
}

deft_framework::form! {
    /// The fingertips' 8×8 tactile arrays on their long cables (§4.3.1).
    TipsForm as "Tips" {
        /// Sensor-to-line capacitance ratio relative to the §3 fingertip (the gain
        /// falls with it), in (0, 1].
        #[check(gain_factor)]
        cable_gain_factor: f64 = 0.5,
        /// Electrical noise on each taxel's output in each scan, V (1σ).
        #[check(non_negative)]
        noise: f64 = 0.005,
        /// Scan rate, Hz (the frame is delivered one scan later).
        #[check(positive)]
        scan_rate_hz: f64 = 30.0,
        /// Unloaded scans averaged to zero each array at the start of a run (0: the
        /// arrays are not zeroed, and their drift since calibration reads as force).
        #[check(tare_count)]
        tare_scans: u32 = 16,
    }
}

deft_framework::form! {
    /// The wrist force/torque sensor with the gripper in front of it.
    WristForm as "Wrist" {
        /// Sample rate, Hz.
        #[check(positive)]
        rate_hz: f64 = 100.0,
        /// Noise on each force component, N (1σ).
        #[check(non_negative)]
        force_noise: f64 = 0.08,
        /// Noise on each torque component, N·m (1σ).
        #[check(non_negative)]
        torque_noise: f64 = 0.004,
        /// Mass of the gripper in front of the sensor, kg (tared; its inertia shows).
        #[check(non_negative)]
        hand_mass: f64 = 0.6,
        /// Natural frequency of the compliance between contact and sensor, Hz.
        #[check(positive)]
        stage_frequency_hz: f64 = 35.0,
        /// Damping ratio of that compliance.
        #[check(non_negative)]
        stage_damping: f64 = 0.2,
    }
}

deft_framework::form! {
    /// The force-float ("sfloat") mode: on the floating axes the tool moves along the
    /// wrist wrench beyond a dead band at the sensor's noise floor.
    ForceFloatForm as "Sfloat" {
        /// Linear admittance, (m/s)/N.
        #[check(non_negative)]
        linear_gain: f64 = 0.01,
        /// Angular admittance, (rad/s)/(N·m).
        #[check(non_negative)]
        angular_gain: f64 = 0.5,
        /// Dead band on each force component, N.
        #[check(non_negative)]
        force_dead_band: f64 = 0.25,
        /// Dead band on each torque component, N·m.
        #[check(non_negative)]
        torque_dead_band: f64 = 0.012,
    }
}

/// A screw that is self-locking: efficiency in (0, 0.5].
fn self_locking(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    at_most(0.5)(name, x)
}

/// A capacitance ratio: in (0, 1].
fn host_rate(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    if *x < 10.0 {
        return Err(FormError::new(format!(
            "`{name}` must be at least 10 Hz, got {x}"
        )));
    }
    at_most(2000.0)(name, x)
}

fn physics_step_bound(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    at_most(0.001)(name, x)
}

/// Most unloaded scans a tare may average (more would only stall the start).
const MAX_TARE_SCANS: u32 = 1000;

fn tare_count(name: &'static str, n: &u32) -> Result<(), FormError> {
    if *n > MAX_TARE_SCANS {
        return Err(FormError::new(format!(
            "`{name}` must be at most {MAX_TARE_SCANS}, got {n}"
        )));
    }
    Ok(())
}

fn gain_factor(name: &'static str, x: &f64) -> Result<(), FormError> {
    positive(name, x)?;
    at_most(1.0)(name, x)
}

impl ZebraZeroForm {
    /// The plant's configuration.
    pub fn config(&self) -> Result<ZebraZeroConfig, FormError> {
        let mut c = ZebraZeroConfig::default();
        if let Some(start) = &self.start {
            let Ok(q) = <[f64; N_JOINTS]>::try_from(start.as_slice()) else {
                return Err(FormError::new(format!(
                    "`start` must list {N_JOINTS} joint angles, got {}",
                    start.len()
                ))
                .at(&[Seg::Field("start")]));
            };
            for (i, (angle, joint)) in q.iter().zip(&c.arm.joints).enumerate() {
                if !(joint.min_rad..=joint.max_rad).contains(angle) {
                    return Err(FormError::new(format!(
                        "`start`: joint {} at {angle} rad is outside its limits [{:.4}, {:.4}] rad",
                        i + 1,
                        joint.min_rad,
                        joint.max_rad
                    ))
                    .at(&[Seg::Field("start")]));
                }
            }
            c.start_rad = q;
        }
        let a = &self.arm;
        c.arm.tool_offset_m = a.tool_offset;
        for (i, joint) in c.arm.joints.iter_mut().enumerate() {
            let pick = |pair: (f64, f64)| if i < 3 { pair.0 } else { pair.1 };
            joint.backlash_rad = pick(a.backlash_deg).to_radians();
            joint.coulomb_friction_nm = pick(a.friction);
            joint.link_friction_nm = pick(a.link_friction);
            joint.gear_stiffness_nm_per_rad = pick(a.gear_stiffness);
            joint.torque_limit_nm = pick(a.torque_limit);
            *joint = joint.with_bandwidth(a.servo_bandwidth_hz);
        }
        c.encoder_resolution_rad = a.encoder_resolution;
        c.arm.backlash_start = match a.backlash_start {
            BacklashStartForm::Seeded => BacklashStart::Seeded,
            BacklashStartForm::Centred => BacklashStart::Centred,
        };
        let g = &self.gripper;
        c.gripper.motor_inertia_kg_m2 = g.motor_inertia;
        c.gripper.torque_limit_nm = g.torque_limit;
        c.gripper.velocity_gain_nm_s = g.velocity_gain;
        c.gripper.coulomb_friction_nm = g.friction;
        c.gripper.lead_m_per_rev = g.lead;
        c.gripper.efficiency = g.efficiency;
        c.gripper.max_speed_m_s = g.max_speed;
        c.gripper.max_opening_m = g.max_opening;
        if self.opening > g.max_opening {
            return Err(FormError::new(format!(
                "`opening` must not exceed the gripper's `max_opening` ({}), got {}",
                g.max_opening, self.opening
            ))
            .at(&[Seg::Field("opening")])
            .also_at(
                &[Seg::Field("gripper"), Seg::Field("max_opening")],
                "the largest opening",
            ));
        }
        c.start_opening_m = self.opening;
        let t = &self.tips;
        c.tactile = zebra_tactile_array(t.cable_gain_factor, t.noise);
        c.tactile.scan_rate_hz = t.scan_rate_hz;
        c.tactile_tare_scans = t.tare_scans as usize;
        c.tactile.latency_s = 1.0 / t.scan_rate_hz;
        let w = &self.wrist;
        c.wrist.rate = SampleRate {
            period_ns: period(w.rate_hz, "rate_hz").map_err(|e| e.under(Seg::Field("wrist")))?,
            latency_ns: 0,
        };
        c.wrist.force_noise_sigma_n = w.force_noise;
        c.wrist.torque_noise_sigma_nm = w.torque_noise;
        c.wrist.hand_mass_kg = w.hand_mass;
        c.wrist.stage_frequency_hz = w.stage_frequency_hz;
        c.wrist.stage_damping_ratio = w.stage_damping;
        let f = &self.force_float;
        c.force_float.linear_gain_m_s_per_n = f.linear_gain;
        c.force_float.angular_gain_rad_s_per_nm = f.angular_gain;
        c.force_float.force_dead_band_n = f.force_dead_band;
        c.force_float.torque_dead_band_nm = f.torque_dead_band;
        c.physics_step_ns = physics_step(self.physics_step, "physics_step")?;
        c.control_period_ns = period(self.control_rate_hz, "control_rate_hz")?;
        if c.control_period_ns < c.physics_step_ns {
            return Err(FormError::new(
                "`control_rate_hz` must give a control period no shorter than the physics step"
                    .to_owned(),
            )
            .at(&[Seg::Field("control_rate_hz")]));
        }
        c.max_tool_speed_m_s = self.max_speed;
        c.max_tool_angular_speed_rad_s = self.max_angular_speed;
        if let Some(object) = &self.object {
            c.world.object = Some(object.config().map_err(|e| e.under(Seg::Field("object")))?);
        }
        c.cameras = self
            .cameras
            .config()
            .map_err(|e| e.under(Seg::Field("cameras")))?;
        Ok(c)
    }
}

fn impossible(e: impl std::fmt::Display) -> FormError {
    // The form's own checks reject every value of a file that the config would; what
    // the config still finds is reported at the plant.
    FormError::new(format!("impossible ZebraZero: {e}"))
}

impl PlantForm for ZebraZeroForm {
    const PARTS: &'static [ItemDoc] = &[
        ArmForm::DOC,
        GripperForm::DOC,
        TipsForm::DOC,
        WristForm::DOC,
        ForceFloatForm::DOC,
        RodForm::DOC,
        PlateForm::DOC,
        PenForm::DOC,
        FloppyForm::DOC,
        HumanForm::DOC,
        WaypointsForm::DOC,
        WaypointForm::DOC,
        RandomForm::DOC,
        CamerasForm::DOC,
    ];

    fn build(&self) -> Result<Box<dyn Plant>, FormError> {
        Ok(Box::new(
            ZebraZeroPlant::new(self.config()?).map_err(impossible)?,
        ))
    }

    fn default_plant() -> Result<Box<dyn Plant>, FormError> {
        let config = ZebraZeroForm::default().config()?;
        Ok(Box::new(ZebraZeroPlant::new(config).map_err(impossible)?))
    }
}
