//! The box's motion, quasi-static: it rests on the table, or it is held rigidly by the
//! jaws while Coulomb friction can carry its weight.
//!
//! - **Resting.** A box not held stays where it is, flat on the table. It does not slide:
//!   a single finger (or an off-centre squeeze) pushing it just builds contact force
//!   against it, as against a box too heavy or too sticky to move.
//! - **Held.** When both pads touch it and `μ·(f0 + f1) ≥ m·g`, its pose in the tool
//!   frame is latched and it moves rigidly with the tool from then on.
//! - **Released.** When the friction capacity drops below the weight it falls back onto
//!   the table at once (no flight phase), at its current x, y and yaw, upright with its
//!   centre at half its height.
//! - **Table.** A held box never goes below the table: if the tool pushes it down, it
//!   stops on the table and slips up in the grasp (its latched pose in the tool frame is
//!   moved up), as the table's reaction would push it past the friction.

use nalgebra::{Isometry3, Vector2};
use parry3d_f64::shape::Cuboid;

use super::config::{BoxConfig, resting_pose};
use crate::geometry::vec3_to_parry;

/// Height above the table below which a box counts as resting on it, m: absorbs the
/// rounding of pose products, far below any physical scale of the plant.
const ON_TABLE_TOLERANCE_M: f64 = 1e-9;

/// The box and how it is held.
#[derive(Clone, Copy, Debug)]
pub struct BoxState {
    config: BoxConfig,
    shape: Cuboid,
    pose_in_base: Isometry3<f64>,
    /// The box's pose in the tool frame, while it is held.
    box_in_tool: Option<Isometry3<f64>>,
}

impl BoxState {
    /// The box at rest at its configured place.
    pub fn initial(config: &BoxConfig) -> Self {
        BoxState {
            config: *config,
            shape: Cuboid::new(vec3_to_parry(&(config.size_m * 0.5))),
            pose_in_base: config.resting_pose_in_base(),
            box_in_tool: None,
        }
    }

    /// The box's collision shape.
    pub fn shape(&self) -> &Cuboid {
        &self.shape
    }

    /// Pose of the box centre in the base frame.
    pub fn pose_in_base(&self) -> Isometry3<f64> {
        self.pose_in_base
    }

    /// Whether the jaws hold the box.
    pub fn is_held(&self) -> bool {
        self.box_in_tool.is_some()
    }

    /// Whether the box is held clear of the table, so that the grasp carries its weight.
    pub fn is_lifted(&self) -> bool {
        self.is_held() && self.height_above_table_m() > ON_TABLE_TOLERANCE_M
    }

    /// The box's weight, N.
    pub fn weight_n(&self, gravity_m_s2: f64) -> f64 {
        self.config.mass_kg * gravity_m_s2
    }

    /// Moves a held box with the tool, stopping it on the table.
    pub fn follow_tool(&mut self, tool_in_base: &Isometry3<f64>) {
        let Some(box_in_tool) = self.box_in_tool else {
            return;
        };
        self.pose_in_base = tool_in_base * box_in_tool;
        let below = -self.height_above_table_m();
        if below > 0.0 {
            self.pose_in_base.translation.z += below;
            self.box_in_tool = Some(tool_in_base.inv_mul(&self.pose_in_base));
        }
    }

    /// Latches or releases the box for the pads' normal forces `force_n` (each ≥ 0, zero
    /// when a pad does not touch). Returns whether the box was released (and so moved:
    /// the contacts computed before are stale).
    pub fn update_grip(
        &mut self,
        force_n: [f64; 2],
        tool_in_base: &Isometry3<f64>,
        gravity_m_s2: f64,
    ) -> bool {
        let both_touch = force_n.iter().all(|&f| f > 0.0);
        let capacity_n = self.config.friction_coefficient * (force_n[0] + force_n[1]);
        let can_hold = both_touch && capacity_n >= self.weight_n(gravity_m_s2);
        match (self.box_in_tool, can_hold) {
            (None, true) => {
                self.box_in_tool = Some(tool_in_base.inv_mul(&self.pose_in_base));
                false
            }
            (Some(_), false) => {
                self.box_in_tool = None;
                self.fall_to_table();
                true
            }
            _ => false,
        }
    }

    /// Height of the box's lowest corner above the table, m (negative below it).
    fn height_above_table_m(&self) -> f64 {
        let r = self.pose_in_base.rotation.to_rotation_matrix();
        let half = self.config.size_m * 0.5;
        let reach_down: f64 = (0..3).map(|i| r[(2, i)].abs() * half[i]).sum();
        self.pose_in_base.translation.z - reach_down
    }

    /// Puts the box upright on the table below where it is, keeping its heading.
    fn fall_to_table(&mut self) {
        let r = self.pose_in_base.rotation.to_rotation_matrix();
        let yaw_rad = f64::atan2(r[(1, 0)], r[(0, 0)]);
        let t = &self.pose_in_base.translation;
        self.pose_in_base = resting_pose(Vector2::new(t.x, t.y), yaw_rad, self.config.size_m.z);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{UnitQuaternion, Vector3};

    fn held_box() -> (BoxState, Isometry3<f64>) {
        let mut b = BoxState::initial(&BoxConfig::default());
        let tool = Isometry3::translation(0.0, 0.0, 0.025);
        // 0.1 kg, μ 0.5: 2 × 1 N carries 0.981 N.
        assert!(!b.update_grip([1.0, 1.0], &tool, 9.81));
        assert!(b.is_held() && !b.is_lifted());
        (b, tool)
    }

    #[test]
    fn one_finger_or_too_little_squeeze_does_not_hold() {
        let mut b = BoxState::initial(&BoxConfig::default());
        let tool = Isometry3::identity();
        b.update_grip([5.0, 0.0], &tool, 9.81);
        assert!(!b.is_held());
        b.update_grip([0.98, 0.98], &tool, 9.81);
        assert!(!b.is_held());
    }

    #[test]
    fn held_box_follows_the_tool_and_falls_upright_when_released() {
        let (mut b, mut tool) = held_box();
        tool.translation.vector += Vector3::new(0.01, 0.0, 0.1);
        tool.rotation = UnitQuaternion::from_euler_angles(0.2, 0.0, 0.3);
        b.follow_tool(&tool);
        assert!(b.is_lifted());
        assert!(b.update_grip([0.5, 0.5], &tool, 9.81), "released");
        let pose = b.pose_in_base();
        assert_relative_eq!(pose.translation.z, 0.025, epsilon = 1e-12);
        let (roll, pitch, _) = pose.rotation.euler_angles();
        assert_relative_eq!(roll, 0.0, epsilon = 1e-12);
        assert_relative_eq!(pitch, 0.0, epsilon = 1e-12);
    }

    #[test]
    fn table_stops_a_held_box_pushed_down() {
        let (mut b, mut tool) = held_box();
        tool.translation.z -= 0.01;
        b.follow_tool(&tool);
        assert_relative_eq!(b.pose_in_base().translation.z, 0.025, epsilon = 1e-15);
        // The grasp slipped: 2 cm up from the pushed-down tool raises the box 2 cm.
        tool.translation.z += 0.02;
        b.follow_tool(&tool);
        assert_relative_eq!(b.pose_in_base().translation.z, 0.045, epsilon = 1e-12);
    }
}
