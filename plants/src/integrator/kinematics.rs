//! The tool frame as a velocity-controlled device (thesis §4.2.1): the commanded twist,
//! through an optional first-order lag and the speed limits, becomes the actual twist,
//! which is integrated into the tool pose and the jaw opening.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use deft_framework::{Axis, AxisVector, N_AXES};

use super::config::IntegratorConfig;

/// The tool's kinematic state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolKinematics {
    /// Pose of the tool frame in the base frame.
    pub tool_pose_in_base: Isometry3<f64>,
    /// Distance between the pads' inner faces, m.
    pub opening_m: f64,
    /// Actual velocity over the command space `vx vy vz wx wy wz grip`, tool frame
    /// (m/s, rad/s, and m/s of opening).
    pub velocity: AxisVector,
}

impl ToolKinematics {
    /// The state at time 0: at rest at the configured pose and opening.
    pub fn initial(config: &IntegratorConfig) -> Self {
        ToolKinematics {
            tool_pose_in_base: config.initial_tool_pose_in_base,
            opening_m: config.initial_opening_m,
            velocity: AxisVector::zeros(),
        }
    }

    /// Advances by `dt_s` seconds under the commanded velocity `command`.
    ///
    /// The velocity is updated first and then integrated (explicit Euler on the
    /// position with the new velocity), so that without lag a constant command moves
    /// the tool by exactly `v·t`. Translation uses the orientation at the start of the
    /// step: `p += R·v·dt`; rotation is body-fixed: `R ← R·exp(ω·dt)`.
    pub fn step(&mut self, command: &AxisVector, dt_s: f64, config: &IntegratorConfig) {
        self.velocity = limit(
            &lagged(&self.velocity, command, dt_s, &config.lag_time_constant_s),
            config,
        );
        let v_tool = self.velocity.fixed_rows::<3>(Axis::Vx.index()).into_owned();
        let w_tool: Vector3<f64> = self.velocity.fixed_rows::<3>(Axis::Wx.index()).into_owned();
        let pose = &mut self.tool_pose_in_base;
        pose.translation.vector += pose.rotation * v_tool * dt_s;
        pose.rotation *= UnitQuaternion::from_scaled_axis(w_tool * dt_s);
        // Keep the quaternion unit over long runs of products.
        pose.rotation.renormalize_fast();

        let grip = Axis::Grip.index();
        let opening = self.opening_m + self.velocity[grip] * dt_s;
        self.opening_m = opening.clamp(config.min_opening_m, config.max_opening_m);
        if self.opening_m != opening {
            // The jaws are on their stop: they do not move, whatever the command.
            self.velocity[grip] = 0.0;
        }
    }
}

/// One step of the per-axis first-order lag from `actual` towards `command`.
///
/// The exact discretisation for a command held over the step (`1 − e^(−dt/τ)`), so the
/// response after a time τ is 63.2 % whatever the step. Non-finite command entries are
/// taken as zero: the plant stops an axis rather than propagating NaN into its state.
fn lagged(
    actual: &AxisVector,
    command: &AxisVector,
    dt_s: f64,
    tau_s: &[f64; N_AXES],
) -> AxisVector {
    AxisVector::from_fn(|i, _| {
        let target = if command[i].is_finite() {
            command[i]
        } else {
            0.0
        };
        if tau_s[i] > 0.0 {
            actual[i] + (target - actual[i]) * -f64::exp_m1(-dt_s / tau_s[i])
        } else {
            target
        }
    })
}

/// The velocity within the plant's limits: the linear and angular parts are scaled down
/// as vectors (keeping their direction, as a Cartesian speed limit does) and the grip
/// rate is clamped.
fn limit(velocity: &AxisVector, config: &IntegratorConfig) -> AxisVector {
    let mut v = *velocity;
    for (first, max) in [
        (Axis::Vx.index(), config.max_linear_speed_m_s),
        (Axis::Wx.index(), config.max_angular_speed_rad_s),
    ] {
        let mut part = v.fixed_rows_mut::<3>(first);
        let norm = part.norm();
        if norm > max {
            part *= max / norm;
        }
    }
    let grip = Axis::Grip.index();
    v[grip] = v[grip].clamp(-config.max_grip_speed_m_s, config.max_grip_speed_m_s);
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn config() -> IntegratorConfig {
        IntegratorConfig {
            initial_tool_pose_in_base: Isometry3::identity(),
            object: None,
            ..IntegratorConfig::default()
        }
    }

    fn run(config: &IntegratorConfig, command: AxisVector, steps: usize) -> ToolKinematics {
        let mut k = ToolKinematics::initial(config);
        for _ in 0..steps {
            k.step(&command, 1e-3, config);
        }
        k
    }

    #[test]
    fn rotation_preserves_translation_speed_in_the_tool_frame() {
        // Driving along tool x while turning about tool z traces a circle of radius v/ω.
        let c = config();
        let mut cmd = AxisVector::zeros();
        cmd[Axis::Vx.index()] = 0.01;
        cmd[Axis::Wz.index()] = 0.5;
        let k = run(&c, cmd, 12_566); // one full turn: 2π/0.5 s
        assert_relative_eq!(
            k.tool_pose_in_base.translation.vector.norm(),
            0.0,
            epsilon = 2e-5
        );
    }

    #[test]
    fn angular_limit_keeps_the_axis_direction() {
        let c = config();
        let mut cmd = AxisVector::zeros();
        cmd[Axis::Wx.index()] = 3.0;
        cmd[Axis::Wy.index()] = 4.0;
        let k = run(&c, cmd, 1);
        assert_relative_eq!(k.velocity[Axis::Wx.index()], 0.6, epsilon = 1e-12);
        assert_relative_eq!(k.velocity[Axis::Wy.index()], 0.8, epsilon = 1e-12);
    }

    #[test]
    fn jaws_stop_at_their_limits() {
        let c = config();
        let mut cmd = AxisVector::zeros();
        cmd[Axis::Grip.index()] = 0.05;
        let k = run(&c, cmd, 1000);
        assert_eq!(k.opening_m, c.max_opening_m);
        assert_eq!(k.velocity[Axis::Grip.index()], 0.0);
        cmd[Axis::Grip.index()] = -0.05;
        let k = run(&c, cmd, 2000);
        assert_eq!(k.opening_m, c.min_opening_m);
    }

    #[test]
    fn non_finite_commands_stop_the_axis() {
        let c = config();
        let mut cmd = AxisVector::zeros();
        cmd[Axis::Vx.index()] = f64::NAN;
        cmd[Axis::Vy.index()] = 0.1;
        let k = run(&c, cmd, 10);
        assert_eq!(k.velocity[Axis::Vx.index()], 0.0);
        assert!(
            k.tool_pose_in_base
                .translation
                .vector
                .iter()
                .all(|c| c.is_finite())
        );
    }
}
