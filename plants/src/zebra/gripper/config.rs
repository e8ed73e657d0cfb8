//! The screw gripper's parameters.

use crate::config_check::{InvalidField, non_negative, positive, reject, within};

/// The 1-DOF parallel-jaw gripper: a DC motor with a velocity servo turning a lead
/// screw that moves both jaws symmetrically (§4.3.1: "actuated using an electric motor
/// with a screw gear"). Angles and inertias are at the screw shaft (a gearhead, if any,
/// is folded in). Estimates: no data sheet of the Zebra's gripper is at hand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GripperConfig {
    /// Rotor and gearhead inertia at the screw, kg·m² (≥ 0). Default 5·10⁻⁵: a
    /// ≈ 5 g·cm² rotor (a 22 mm DC motor) through a 10:1 gearhead, the inertia growing
    /// with the square of the ratio. Its momentum carries the jaws on after a stop
    /// command: the overshoot of Fig 4.7.
    pub motor_inertia_kg_m2: f64,
    /// Largest motor torque at the screw, N·m (> 0). Default 0.025 (2.5 mN·m through
    /// the 10:1 gearhead).
    pub torque_limit_nm: f64,
    /// The servo's gain on the motor velocity error, N·m·s/rad (> 0). Default 5·10⁻³:
    /// with the default inertia a velocity time constant of 10 ms (16 Hz). A
    /// proportional loop, no integral: a jaw stalled on an object does not wind its
    /// torque up once the command stops (the self-locking screw holds it).
    pub velocity_gain_nm_s: f64,
    /// No-load Coulomb friction of motor, gearhead and screw, N·m (≥ 0). Default 0.002.
    pub coulomb_friction_nm: f64,
    /// Viscous friction at the screw, N·m·s/rad (≥ 0). Default 10⁻⁶.
    pub viscous_friction_nm_s: f64,
    /// Change of the jaw opening per screw revolution (both jaws together), m (> 0).
    /// Default 0.002 (1 mm per jaw per turn).
    pub lead_m_per_rev: f64,
    /// Forward efficiency of the screw, in (0, 0.5]. Default 0.3 (an acme thread). At
    /// most 0.5: the screw's friction then exceeds any torque a jaw force can put on
    /// it, so the gripper is not back-drivable (self-locking), as the Zebra's is.
    pub efficiency: f64,
    /// Fastest jaw opening rate, m/s (> 0). Default 0.02 (the screw at 600 rpm, the
    /// motor at 6000).
    pub max_speed_m_s: f64,
    /// Smallest opening (jaws' contact surfaces together), m (≥ 0). Default 0.
    pub min_opening_m: f64,
    /// Largest opening, m (> min). Default 0.08.
    pub max_opening_m: f64,
}

impl Default for GripperConfig {
    fn default() -> Self {
        GripperConfig {
            motor_inertia_kg_m2: 5.0e-5,
            torque_limit_nm: 0.025,
            velocity_gain_nm_s: 5.0e-3,
            coulomb_friction_nm: 0.002,
            viscous_friction_nm_s: 1.0e-6,
            lead_m_per_rev: 0.002,
            efficiency: 0.3,
            max_speed_m_s: 0.02,
            min_opening_m: 0.0,
            max_opening_m: 0.08,
        }
    }
}

impl GripperConfig {
    /// Opening change per radian of the screw, m/rad.
    pub fn opening_per_rad_m(&self) -> f64 {
        self.lead_m_per_rev / (2.0 * std::f64::consts::PI)
    }

    /// The squeeze at which the motor stalls at its torque limit, N: the jaw force
    /// (per jaw) whose torque through the screw, with its friction, takes all of it.
    /// ≈ 21.7 N with the defaults.
    pub fn max_grip_force_n(&self) -> f64 {
        ((self.torque_limit_nm - self.coulomb_friction_nm).max(0.0)) * self.efficiency
            / self.opening_per_rad_m()
    }

    /// Checks every field, naming the first offending one.
    pub fn check(&self) -> Result<(), InvalidField> {
        non_negative("gripper.motor_inertia_kg_m2", self.motor_inertia_kg_m2)?;
        positive("gripper.torque_limit_nm", self.torque_limit_nm)?;
        positive("gripper.velocity_gain_nm_s", self.velocity_gain_nm_s)?;
        non_negative("gripper.coulomb_friction_nm", self.coulomb_friction_nm)?;
        non_negative("gripper.viscous_friction_nm_s", self.viscous_friction_nm_s)?;
        positive("gripper.lead_m_per_rev", self.lead_m_per_rev)?;
        within("gripper.efficiency", self.efficiency, 1e-3, 0.5)?;
        positive("gripper.max_speed_m_s", self.max_speed_m_s)?;
        non_negative("gripper.min_opening_m", self.min_opening_m)?;
        positive("gripper.max_opening_m", self.max_opening_m)?;
        if self.max_opening_m <= self.min_opening_m {
            reject(
                "gripper.max_opening_m",
                self.max_opening_m,
                "must exceed min_opening_m",
            )?;
        }
        Ok(())
    }
}
