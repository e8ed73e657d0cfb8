//! Forward kinematics and the geometric Jacobian of the six-joint arm.
//!
//! **Interpretation of the measured offsets.** Each "A→B d m" of the Zebra ZERO's
//! geometry is the offset along the previous frame's local z to the next joint: frame
//! `i` is `T_i = T_{i−1} · Trans(0, 0, d_i) · Rot(a_i, q_i)` with `T_0` the base, `d_i`
//! the joint's [`JointConfig::offset_m`](super::JointConfig) and `a_i` its axis in its
//! own frame; the flange is `T_6` and the tool frame `T_6 · Trans(0, 0, tool_offset)`.
//! The arm is a chain of links along their local z, each turned by its joint.
//!
//! **Home pose** (0, π/2, −π/2, 0, −π/2, 0): the upper arm reaches forward
//! horizontally from the shoulder (0.285 m up), the forearm hangs down from the elbow
//! (0.30 m forward; the wrist's first 0.045 m continue down), and the wrist turns the
//! hand forward again: the tool points **forward** (tool z = base +x) 0.44 m in front
//! of the base and 0.0475 m up,
//! its jaw axis (tool y) along base +y and its fingertip cylinders (tool x) vertical,
//! pointing down. A rod or plate standing on the table in front of the arm is met
//! from the side, and an object's orientation about tool x is its yaw.

use nalgebra::{Isometry3, Matrix6, Translation3, Unit, UnitQuaternion, Vector3};

use super::config::{ArmConfig, N_JOINTS};

/// Joint angles (or rates), one per joint, rad (rad/s).
pub type JointVector = [f64; N_JOINTS];

/// The arm's geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmKinematics {
    offsets_m: [f64; N_JOINTS],
    axes: [Unit<Vector3<f64>>; N_JOINTS],
    tool_offset_m: f64,
}

impl ArmKinematics {
    /// The geometry of `config` (its axes are normalised; a zero axis becomes z).
    pub fn new(config: &ArmConfig) -> Self {
        ArmKinematics {
            offsets_m: config.joints.map(|j| j.offset_m),
            axes: config
                .joints
                .map(|j| Unit::try_new(j.axis, 1e-12).unwrap_or(Vector3::z_axis())),
            tool_offset_m: config.tool_offset_m,
        }
    }

    /// The pose of each joint's frame (after its rotation) in the base frame.
    pub fn joint_frames(&self, q: &JointVector) -> [Isometry3<f64>; N_JOINTS] {
        let mut frames = [Isometry3::identity(); N_JOINTS];
        let mut t = Isometry3::identity();
        for i in 0..N_JOINTS {
            t *= Isometry3::from_parts(
                Translation3::new(0.0, 0.0, self.offsets_m[i]),
                UnitQuaternion::from_axis_angle(&self.axes[i], q[i]),
            );
            frames[i] = t;
        }
        frames
    }

    /// The flange (joint 6's frame) in the base frame.
    pub fn flange_in_base(&self, q: &JointVector) -> Isometry3<f64> {
        self.joint_frames(q)[N_JOINTS - 1]
    }

    /// The tool frame in the base frame.
    pub fn tool_in_base(&self, q: &JointVector) -> Isometry3<f64> {
        self.flange_in_base(q) * Translation3::new(0.0, 0.0, self.tool_offset_m)
    }

    /// From the flange to the tool origin along flange z, m.
    pub fn tool_offset_m(&self) -> f64 {
        self.tool_offset_m
    }

    /// The geometric Jacobian in the base frame: column `i` is the twist (linear
    /// velocity of the tool origin, angular velocity; base frame) per unit rate of
    /// joint `i`.
    pub fn jacobian_in_base(&self, q: &JointVector) -> Matrix6<f64> {
        let frames = self.joint_frames(q);
        let tool = frames[N_JOINTS - 1] * Translation3::new(0.0, 0.0, self.tool_offset_m);
        let p_tool = tool.translation.vector;
        let mut j = Matrix6::zeros();
        for (i, frame) in frames.iter().enumerate() {
            let axis = frame.rotation * self.axes[i].into_inner();
            let linear = axis.cross(&(p_tool - frame.translation.vector));
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
            j.fixed_view_mut::<3, 1>(3, i).copy_from(&axis);
        }
        j
    }

    /// The geometric Jacobian in the tool frame: column `i` is the tool-frame twist
    /// (`vx vy vz wx wy wz` of the command space) per unit rate of joint `i`.
    pub fn jacobian_in_tool(&self, q: &JointVector) -> Matrix6<f64> {
        let r = self
            .tool_in_base(q)
            .rotation
            .to_rotation_matrix()
            .transpose();
        let mut j = self.jacobian_in_base(q);
        for i in 0..N_JOINTS {
            let linear = r * j.fixed_view::<3, 1>(0, i).into_owned();
            let angular = r * j.fixed_view::<3, 1>(3, i).into_owned();
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
            j.fixed_view_mut::<3, 1>(3, i).copy_from(&angular);
        }
        j
    }
}
