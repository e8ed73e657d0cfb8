//! [`Arm`]: the six joints' drive trains under the host's joint-rate set-points.

use nalgebra::{Isometry3, Vector3, Vector6};

use super::config::{ArmConfig, N_JOINTS};
use super::drive::JointDrive;
use super::kinematics::{ArmKinematics, JointVector};
use super::resolve::{Resolution, resolve_twist};
use super::settle::link_offsets_in_backlash;

/// The arm: its geometry, the joint drives, and the set-points the host last sent.
#[derive(Clone, Debug)]
pub struct Arm {
    config: ArmConfig,
    kinematics: ArmKinematics,
    joints: [JointDrive; N_JOINTS],
    setpoint: Resolution,
}

impl Arm {
    /// The arm of `config` at rest at `start_rad`, as [`Arm::reset`] leaves it with
    /// `seed` (call [`ArmConfig::check`] first).
    pub fn new(config: ArmConfig, start_rad: &JointVector, seed: u64) -> Self {
        let mut arm = Arm {
            kinematics: ArmKinematics::new(&config),
            config,
            joints: start_rad.map(JointDrive::at_rest),
            setpoint: Resolution::default(),
        };
        arm.reset(start_rad, seed);
        arm
    }

    /// Back at rest with the encoders at `start_rad`, no set-point, each link where
    /// `config.backlash_start` puts it inside its backlash for the run seeded `seed`
    /// (see [`link_offsets_in_backlash`]).
    pub fn reset(&mut self, start_rad: &JointVector, seed: u64) {
        let offsets = link_offsets_in_backlash(&self.config, seed);
        self.joints =
            std::array::from_fn(|i| JointDrive::at_rest_in_backlash(start_rad[i], offsets[i]));
        self.setpoint = Resolution::default();
    }

    /// The configuration.
    pub fn config(&self) -> &ArmConfig {
        &self.config
    }

    /// The geometry.
    pub fn kinematics(&self) -> &ArmKinematics {
        &self.kinematics
    }

    /// The joint drives.
    pub fn joints(&self) -> &[JointDrive; N_JOINTS] {
        &self.joints
    }

    /// The encoders' angles (motor side), rad.
    pub fn measured_rad(&self) -> JointVector {
        self.joints.map(|j| j.motor_rad)
    }

    /// The links' true angles, rad.
    pub fn link_rad(&self) -> JointVector {
        self.joints.map(|j| j.link_rad)
    }

    /// The links' true rates, rad/s.
    pub fn link_rad_s(&self) -> JointVector {
        self.joints.map(|j| j.link_rad_s)
    }

    /// The set-points the host last sent.
    pub fn setpoint(&self) -> &Resolution {
        &self.setpoint
    }

    /// The host's control step: resolves the tool-frame `twist` (`vx vy vz wx wy wz`)
    /// at the encoders' angles into joint-rate set-points held until the next one.
    pub fn command(&mut self, twist: &Vector6<f64>) {
        let q = self.measured_rad();
        let jacobian = self.kinematics.jacobian_in_tool(&q);
        self.setpoint = resolve_twist(&jacobian, &q, twist, &self.config);
    }

    /// One physics step of `dt_s` with `external_torque_nm` on each link.
    pub fn step(&mut self, external_torque_nm: &JointVector, dt_s: f64) {
        let rates = self.setpoint.rates_rad_s;
        let drives = self.joints.iter_mut().zip(&self.config.joints);
        for ((drive, config), (rate, torque)) in drives.zip(rates.iter().zip(external_torque_nm)) {
            drive.step(config, *rate, *torque, dt_s);
        }
    }

    /// The true tool pose (from the link angles), base frame.
    pub fn tool_in_base(&self) -> Isometry3<f64> {
        self.kinematics.tool_in_base(&self.link_rad())
    }

    /// The tool pose the encoders imply, base frame.
    pub fn measured_tool_in_base(&self) -> Isometry3<f64> {
        self.kinematics.tool_in_base(&self.measured_rad())
    }

    /// The true twist of the tool frame (linear velocity of its origin, angular
    /// velocity), base frame.
    pub fn tool_twist_in_base(&self) -> (Vector3<f64>, Vector3<f64>) {
        let q = self.link_rad();
        let twist = self.kinematics.jacobian_in_base(&q) * Vector6::from(self.link_rad_s());
        (
            twist.fixed_rows::<3>(0).into_owned(),
            twist.fixed_rows::<3>(3).into_owned(),
        )
    }

    /// The joint torques a wrench on the tool puts on the links (`τ = Jᵀ·w`): force
    /// `force_n` at the tool origin and torque `torque_nm`, base frame.
    pub fn joint_torques(&self, force_n: &Vector3<f64>, torque_nm: &Vector3<f64>) -> JointVector {
        let j = self.kinematics.jacobian_in_base(&self.link_rad());
        let mut wrench = Vector6::zeros();
        wrench.fixed_rows_mut::<3>(0).copy_from(force_n);
        wrench.fixed_rows_mut::<3>(3).copy_from(torque_nm);
        let tau = j.transpose() * wrench;
        let mut out = [0.0; N_JOINTS];
        out.copy_from_slice(tau.as_slice());
        out
    }
}
