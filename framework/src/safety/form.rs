//! `Limits(...)`: the safety limits as a scenario writes them.

use super::limits::SafetyLimits;
use crate::form::check::positive_if_set;

crate::form! {
    /// The safety layer's limits for a run, checked every control tick on what is sensed;
    /// crossing one stops the run as failed with the limit named. A field left out takes
    /// the plant's default (see the plant's docs: e.g. the planar hand's 3.5 N peak
    /// fingertip force); a plant that cannot sense a quantity never checks it.
    LimitsForm as "Limits" {
        /// Largest normal force on any one fingertip, as its force sensor reads it, N.
        #[check(positive_if_set)]
        contact_force: Option<f64> = None,
        /// Largest wrist force magnitude, as the wrist sensor reads it, N.
        #[check(positive_if_set)]
        wrist_force: Option<f64> = None,
        /// Largest wrist torque magnitude, as the wrist sensor reads it, N·m.
        #[check(positive_if_set)]
        wrist_torque: Option<f64> = None,
        /// Largest tool-origin speed, differenced from successive tool-pose samples, m/s.
        #[check(positive_if_set)]
        tool_speed: Option<f64> = None,
        /// Largest tool-origin acceleration, differenced from successive speed
        /// estimates, m/s².
        #[check(positive_if_set)]
        tool_acceleration: Option<f64> = None,
        /// Largest grip (squeeze) force: the smaller of the two fingers' sensed normal
        /// forces, N.
        #[check(positive_if_set)]
        grip_force: Option<f64> = None,
    }
}

impl LimitsForm {
    /// The limits for a run: each field the scenario set, else the plant's default.
    pub fn over(&self, defaults: SafetyLimits) -> SafetyLimits {
        SafetyLimits {
            contact_force_n: self.contact_force.or(defaults.contact_force_n),
            wrist_force_n: self.wrist_force.or(defaults.wrist_force_n),
            wrist_torque_nm: self.wrist_torque.or(defaults.wrist_torque_nm),
            tool_speed_m_s: self.tool_speed.or(defaults.tool_speed_m_s),
            tool_acceleration_m_s2: self.tool_acceleration.or(defaults.tool_acceleration_m_s2),
            grip_force_n: self.grip_force.or(defaults.grip_force_n),
        }
    }
}
