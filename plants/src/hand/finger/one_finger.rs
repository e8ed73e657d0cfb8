//! One finger: its linkage, drive and joint sensors, and the maps between its joints and
//! its fingertip in the base frame.

use nalgebra::{Matrix2, Vector2};

use super::HandConfig;
use super::drive::{Drive, JointParameters};
use super::linkage::Linkage;
use super::sensing::{JointReading, JointSensors};
use crate::hand::tip::TipState;

/// One finger of the hand.
#[derive(Clone, Debug)]
pub struct Finger {
    /// Its linkage (mirrored for finger 1).
    pub linkage: Linkage,
    /// Its drive parameters referred to the joints.
    pub joints: JointParameters,
    /// Its joint state (truth).
    pub drive: Drive,
    /// Its joint sensors.
    pub sensors: JointSensors,
}

impl Finger {
    /// Finger `index` (0 or 1) of a hand built from `config`, at home, at rest.
    pub fn new(config: &HandConfig, index: usize) -> Self {
        let linkage = Linkage::new(&config.linkage, index);
        let home = config.linkage.home_joint_angles_rad;
        Finger {
            linkage,
            joints: JointParameters::new(&config.drive, &linkage, home),
            drive: Drive::at_rest(home),
            sensors: JointSensors::new(&config.sensing, &linkage, home, index),
        }
    }

    /// The fingertip for joint angles and velocities `q_rad`, `qd_rad_s`.
    pub fn tip_for(&self, q_rad: Vector2<f64>, qd_rad_s: Vector2<f64>) -> TipState {
        self.tip_and_jacobian_for(q_rad, qd_rad_s).0
    }

    /// The fingertip and the base-frame Jacobian for `q_rad`, `qd_rad_s`.
    pub fn tip_and_jacobian_for(
        &self,
        q_rad: Vector2<f64>,
        qd_rad_s: Vector2<f64>,
    ) -> (TipState, Matrix2<f64>) {
        let j = self.linkage.jacobian_in_base(q_rad);
        let tip = TipState {
            centre_m: self.linkage.tip_centre_in_base_m(q_rad),
            velocity_m_s: j * qd_rad_s,
        };
        (tip, j)
    }

    /// The true fingertip.
    pub fn tip(&self) -> TipState {
        self.tip_for(self.drive.q_rad, self.drive.qd_rad_s)
    }

    /// The fingertip as `reading` shows it.
    pub fn measured_tip(&self, reading: &JointReading) -> TipState {
        self.tip_for(reading.q_rad, reading.qd_rad_s)
    }

    /// Sets the motor torques for tip force `force_in_base_n` mapped through the Jacobian
    /// at the measured angles `reading` (`τ = Jᵀ·f`), through the amplifiers.
    pub fn command_tip_force(&mut self, reading: &JointReading, force_in_base_n: Vector2<f64>) {
        let j = self.linkage.jacobian_in_base(reading.q_rad);
        self.command_tip_force_through(&j, force_in_base_n);
    }

    /// As [`Finger::command_tip_force`] with the measured base-frame Jacobian given.
    pub fn command_tip_force_through(
        &mut self,
        jacobian_in_base: &Matrix2<f64>,
        force_in_base_n: Vector2<f64>,
    ) {
        self.drive.motor_n_m = self
            .joints
            .amplify(jacobian_in_base.transpose() * force_in_base_n);
    }

    /// The force the motors' delivered torques exert at the true fingertip, base frame, N
    /// (zero at a singular configuration).
    pub fn motor_tip_force_n(&self) -> Vector2<f64> {
        let jt = self.linkage.jacobian_in_base(self.drive.q_rad).transpose();
        jt.try_inverse()
            .map(|jt_inv| jt_inv * self.drive.motor_n_m)
            .unwrap_or_else(Vector2::zeros)
    }

    /// One physics step of `dt_s` under the world's force on the tip.
    pub fn step(&mut self, load_on_tip_n: Vector2<f64>, dt_s: f64) {
        self.drive
            .step(&self.linkage, &self.joints, load_on_tip_n, dt_s);
        self.sensors.track(self.drive.qd_rad_s, dt_s);
    }
}
