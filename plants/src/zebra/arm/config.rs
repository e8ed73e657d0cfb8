//! The arm's parameters: geometry, limits, drive train and servo of each joint, with
//! defaults from measurements of a real Zebra ZERO where we have them and physical
//! estimates (said so) where we do not.

use std::f64::consts::FRAC_PI_2;

use nalgebra::Vector3;

use crate::config_check::{InvalidField, finite, non_negative, positive, reject};

/// Number of arm joints.
pub const N_JOINTS: usize = 6;

/// One revolute joint: where it sits, how far and fast it may move, and its drive
/// train (motor, gear with backlash, link) and velocity servo, all expressed at the
/// joint's output (motor angles and inertias reflected through the gear ratio), so
/// the encoder reading is the motor angle in output radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointConfig {
    /// Offset from the previous joint (the base for joint 1) to this one along the
    /// previous joint frame's local z, m (see [`super::ArmKinematics`]).
    pub offset_m: f64,
    /// Rotation axis in the joint's own frame (unit vector, one of ±x, ±y, ±z).
    pub axis: Vector3<f64>,
    /// Lowest allowed joint angle, rad.
    pub min_rad: f64,
    /// Highest allowed joint angle, rad.
    pub max_rad: f64,
    /// Fastest allowed joint rate, rad/s.
    pub max_speed_rad_s: f64,
    /// Motor rotor and gear train inertia reflected to the output, kg·m² (> 0).
    pub motor_inertia_kg_m2: f64,
    /// Effective link-side inertia about the joint (constant: the dynamics are
    /// decoupled per joint), kg·m² (> 0).
    pub link_inertia_kg_m2: f64,
    /// Coulomb friction of the motor and gear train, at the output, N·m (≥ 0).
    pub coulomb_friction_nm: f64,
    /// Viscous friction of the motor side, N·m·s/rad (≥ 0).
    pub viscous_friction_nm_s: f64,
    /// Coulomb friction of the output bearing on the link side, N·m (≥ 0): what keeps
    /// a link where the gear leaves it inside the backlash instead of coasting across.
    pub link_friction_nm: f64,
    /// Total width of the gear's dead zone at the output, rad (≥ 0).
    pub backlash_rad: f64,
    /// Gear stiffness between motor and link once the teeth engage, N·m/rad (> 0).
    pub gear_stiffness_nm_per_rad: f64,
    /// Gear damping while engaged, N·m·s/rad (≥ 0).
    pub gear_damping_nm_s: f64,
    /// Servo: proportional gain on the motor velocity error, N·m·s/rad (≥ 0).
    pub velocity_gain_nm_s: f64,
    /// Servo: integral gain, i.e. the stiffness on the integrated velocity error (the
    /// motor's lag behind its reference angle), N·m/rad (≥ 0).
    pub integral_gain_nm_per_rad: f64,
    /// Servo: largest motor torque, at the output, N·m (> 0).
    pub torque_limit_nm: f64,
}

impl JointConfig {
    /// The servo gains for a velocity loop of `bandwidth_hz` on this joint's total
    /// inertia (motor and link, engaged), with the integral corner a quarter of it
    /// (a well damped PI: the position error left by a disturbance decays without
    /// ringing).
    pub fn with_bandwidth(mut self, bandwidth_hz: f64) -> Self {
        let omega = 2.0 * std::f64::consts::PI * bandwidth_hz;
        let inertia = self.motor_inertia_kg_m2 + self.link_inertia_kg_m2;
        self.velocity_gain_nm_s = omega * inertia;
        self.integral_gain_nm_per_rad = self.velocity_gain_nm_s * omega / 4.0;
        self
    }

    fn check(&self, field: &'static [&'static str; 12]) -> Result<(), InvalidField> {
        finite(field[0], self.offset_m)?;
        let unit = (self.axis.norm() - 1.0).abs() < 1e-9;
        if !unit || self.axis.iter().any(|c| !c.is_finite()) {
            reject(field[1], self.axis, "must be a unit vector")?;
        }
        if !(self.min_rad.is_finite() && self.max_rad.is_finite() && self.min_rad < self.max_rad) {
            reject(
                field[2],
                (self.min_rad, self.max_rad),
                "must be finite, min < max",
            )?;
        }
        positive(field[3], self.max_speed_rad_s)?;
        positive(field[4], self.motor_inertia_kg_m2)?;
        positive(field[5], self.link_inertia_kg_m2)?;
        non_negative(field[6], self.coulomb_friction_nm)?;
        non_negative(field[6], self.viscous_friction_nm_s)?;
        non_negative(field[7], self.link_friction_nm)?;
        non_negative(field[8], self.backlash_rad)?;
        positive(field[9], self.gear_stiffness_nm_per_rad)?;
        non_negative(field[9], self.gear_damping_nm_s)?;
        non_negative(field[10], self.velocity_gain_nm_s)?;
        non_negative(field[10], self.integral_gain_nm_per_rad)?;
        positive(field[11], self.torque_limit_nm)
    }
}

/// Where each link starts inside its gear's dead zone.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BacklashStart {
    /// Every link exactly in the middle of its backlash, on every seed: an arm with no
    /// history (the state deft started every run in before the start was seeded).
    Centred,
    /// Each link drawn from the run's seed, independently per joint and uniformly over
    /// its whole dead zone `[−b/2, +b/2]` from the motor (encoder) angle. Uniform
    /// because what the previous motion left is unknown at the start of a trial: the
    /// teeth on either flank or, after a reversal or a link coasting on against its
    /// bearing friction when the motor stopped, anywhere between, and nothing the
    /// thesis reports favours one place; on a bounded interval with no other
    /// knowledge the uniform is the least informed (largest entropy) choice. It
    /// includes both flanks, so it spans the whole spread the backlash can make.
    #[default]
    Seeded,
}

/// The whole arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmConfig {
    /// The joints, from the base out.
    pub joints: [JointConfig; N_JOINTS],
    /// From the flange (joint 6's frame) along its z to the tool frame's origin, m:
    /// the gripper's length to the point midway between the fingertips. Default 0.10:
    /// a screw gripper's motor housing and jaws (about 6 cm) plus the 2.54 cm radius of
    /// the fingertip cylinders, whose axes carry the contact surfaces.
    pub tool_offset_m: f64,
    /// The home joint angles, rad: (0, π/2, −π/2, 0, −π/2, 0).
    pub home_rad: [f64; N_JOINTS],
    /// Damped least squares: below this smallest singular value of the tool Jacobian
    /// the damping starts to grow (see [`super::resolve_twist`]). Default 0.04.
    pub singular_threshold: f64,
    /// Damped least squares: the damping factor λ at a singularity. Default 0.04.
    pub max_damping: f64,
    /// How close to a position limit a joint counts as at it, rad. Default 0.5°.
    pub limit_margin_rad: f64,
    /// Where each link starts inside its backlash at a reset. Default
    /// [`BacklashStart::Seeded`]: drawn from the run's seed, as a real arm's gears rest
    /// wherever the previous motion left them.
    pub backlash_start: BacklashStart,
}

/// The servo bandwidth of the default joints, Hz: 15, in the 10–20 Hz a geared
/// research arm's velocity loops reach (a motor control IC per joint, §4.3.1).
pub const DEFAULT_SERVO_BANDWIDTH_HZ: f64 = 15.0;

/// A shoulder or elbow joint of the default arm (joints 1–3): the big motors and
/// gear trains. Estimates (no measurement of the Zebra ZERO's drives is at hand):
/// reflected rotor inertia 0.1 kg·m² (a 10⁻⁵ kg·m² rotor through ≈ 100:1), 2 N·m of
/// Coulomb friction (a few per cent of the 30 N·m torque limit), 0.3° of backlash
/// (a spur gear train), 3·10⁴ N·m/rad gear stiffness.
fn big_joint(offset_m: f64, axis: Vector3<f64>, link_inertia_kg_m2: f64) -> JointConfig {
    JointConfig {
        offset_m,
        axis,
        min_rad: -170f64.to_radians(),
        max_rad: 170f64.to_radians(),
        max_speed_rad_s: 1.5,
        motor_inertia_kg_m2: 0.1,
        link_inertia_kg_m2,
        coulomb_friction_nm: 2.0,
        viscous_friction_nm_s: 0.5,
        link_friction_nm: 0.3,
        backlash_rad: 0.3f64.to_radians(),
        gear_stiffness_nm_per_rad: 3.0e4,
        gear_damping_nm_s: 5.0,
        velocity_gain_nm_s: 0.0,
        integral_gain_nm_per_rad: 0.0,
        torque_limit_nm: 30.0,
    }
    .with_bandwidth(DEFAULT_SERVO_BANDWIDTH_HZ)
}

/// A wrist joint of the default arm (joints 4–6): small motors and gears, relatively
/// more friction and backlash (0.3 N·m, 0.6°) — small gear trains are the loose
/// ones — 2·10³ N·m/rad, 3 N·m torque limit.
fn wrist_joint(offset_m: f64, axis: Vector3<f64>, link_inertia_kg_m2: f64) -> JointConfig {
    JointConfig {
        offset_m,
        axis,
        min_rad: -170f64.to_radians(),
        max_rad: 170f64.to_radians(),
        max_speed_rad_s: 3.0,
        motor_inertia_kg_m2: 0.005,
        link_inertia_kg_m2,
        coulomb_friction_nm: 0.3,
        viscous_friction_nm_s: 0.02,
        link_friction_nm: 0.03,
        backlash_rad: 0.6f64.to_radians(),
        gear_stiffness_nm_per_rad: 2.0e3,
        gear_damping_nm_s: 0.2,
        velocity_gain_nm_s: 0.0,
        integral_gain_nm_per_rad: 0.0,
        torque_limit_nm: 3.0,
    }
    .with_bandwidth(DEFAULT_SERVO_BANDWIDTH_HZ)
}

impl Default for ArmConfig {
    /// The Zebra ZERO's geometry as measured: base→J1 0.045 m (axis z), J1→J2 0.24 m
    /// (y), J2→J3 0.30 m (−y), J3→J4 0.1925 m (z), J4→J5 0.045 m (y), J5→J6 0.04 m (z);
    /// link inertias are estimates for an arm of about 10 kg (upper arm and what it
    /// carries about the shoulder ≈ 1 kg·m²).
    fn default() -> Self {
        let (y, z) = (Vector3::y(), Vector3::z());
        let mut joints = [
            big_joint(0.045, z, 1.0),
            big_joint(0.24, y, 1.0),
            big_joint(0.30, -y, 0.3),
            wrist_joint(0.1925, z, 0.02),
            wrist_joint(0.045, y, 0.02),
            wrist_joint(0.04, z, 0.004),
        ];
        // The shoulder and elbow pitch joints cannot fold the arm into the base.
        joints[1].min_rad = -10f64.to_radians();
        joints[1].max_rad = 190f64.to_radians();
        joints[2].min_rad = -170f64.to_radians();
        joints[2].max_rad = 10f64.to_radians();
        joints[4].min_rad = -120f64.to_radians();
        joints[4].max_rad = 120f64.to_radians();
        ArmConfig {
            joints,
            tool_offset_m: 0.10,
            home_rad: [0.0, FRAC_PI_2, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0],
            singular_threshold: 0.04,
            max_damping: 0.04,
            limit_margin_rad: 0.5f64.to_radians(),
            backlash_start: BacklashStart::Seeded,
        }
    }
}

/// Field names per joint, for messages.
const JOINT_FIELDS: [[&str; 12]; N_JOINTS] = {
    macro_rules! joint {
        ($i:literal) => {
            [
                concat!("arm.joints[", $i, "].offset_m"),
                concat!("arm.joints[", $i, "].axis"),
                concat!("arm.joints[", $i, "].min_rad/max_rad"),
                concat!("arm.joints[", $i, "].max_speed_rad_s"),
                concat!("arm.joints[", $i, "].motor_inertia_kg_m2"),
                concat!("arm.joints[", $i, "].link_inertia_kg_m2"),
                concat!("arm.joints[", $i, "].friction"),
                concat!("arm.joints[", $i, "].link_friction_nm"),
                concat!("arm.joints[", $i, "].backlash_rad"),
                concat!("arm.joints[", $i, "].gear"),
                concat!("arm.joints[", $i, "].servo gains"),
                concat!("arm.joints[", $i, "].torque_limit_nm"),
            ]
        };
    }
    [
        joint!(0),
        joint!(1),
        joint!(2),
        joint!(3),
        joint!(4),
        joint!(5),
    ]
};

impl ArmConfig {
    /// Checks every field, naming the first offending one.
    pub fn check(&self) -> Result<(), InvalidField> {
        for (joint, fields) in self.joints.iter().zip(&JOINT_FIELDS) {
            joint.check(fields)?;
        }
        non_negative("arm.tool_offset_m", self.tool_offset_m)?;
        for (i, q) in self.home_rad.iter().enumerate() {
            let j = &self.joints[i];
            if !(q.is_finite() && (j.min_rad..=j.max_rad).contains(q)) {
                reject(
                    "arm.home_rad",
                    self.home_rad,
                    "must lie within the joint limits",
                )?;
            }
        }
        positive("arm.singular_threshold", self.singular_threshold)?;
        non_negative("arm.max_damping", self.max_damping)?;
        non_negative("arm.limit_margin_rad", self.limit_margin_rad)
    }
}
