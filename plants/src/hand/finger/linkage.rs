//! The five-bar parallel linkage of one finger: forward kinematics, its Jacobian and the
//! inverse kinematics used at start-up.
//!
//! **Mechanism.** Two direct-drive motors sit coaxially at the finger's base. Motor 1
//! turns the proximal link (length `l1`) to absolute angle `q1`; motor 2 turns a short
//! crank to `q2`, which a parallelogram carries out to the distal link (length `l2`),
//! so the distal link's absolute angle is `q2` whatever `q1` is. The fingertip centre is
//!
//! ```text
//! p = l1·(cos q1, sin q1) + l2·(cos q2, sin q2)        (finger frame)
//! ```
//!
//! and a second parallelogram keeps the fingertip's orientation fixed (so the tip has no
//! rotation coordinate). The Jacobian's columns are the links turned by a quarter turn:
//! `J = [l1·(−sin q1, cos q1), l2·(−sin q2, cos q2)]`, singular when the links are
//! aligned (`q1 − q2 = 0` or `π`).
//!
//! **Finger frame.** Origin on the motor axis, x along base x (up), y along base y for
//! finger 0 and along −base y for finger 1: finger 1 is finger 0 mirrored about the hand's
//! centre line (base y = 0), so both fingers share one set of joint angles, and finger
//! 1's joint angles are those of its mirror image.
//!
//! **Defaults** (the thesis gives no link lengths; Howe 1992 describes a desk-sized
//! direct-drive finger): `l1 = l2 = 80 mm`, motor axes at base (0, ±25 mm), home at
//! `q = (45°, −45°)`, the elbow out to the finger's own side. At home the tip is 113 mm
//! above its motor axis, the two tips are 50 mm apart (a 20 mm block between 15.7 mm
//! tactile tips needs 51 mm, between 2 mm point tips 24 mm), and the Jacobian is
//! isotropic (its columns are orthogonal and equally long), so forces and motions at the
//! tip are equally well resolved in every direction.

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

/// Geometry of the fingers (finger 0; finger 1 is its mirror image).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LinkageConfig {
    /// Proximal link length `l1` (motor axis to elbow), m (> 0). Default 0.08.
    pub proximal_link_m: f64,
    /// Distal link length `l2` (elbow to fingertip centre), m (> 0). Default 0.08.
    pub distal_link_m: f64,
    /// Finger 0's motor axis in the base frame, m; finger 1's is its mirror image
    /// (y negated). Default (0, 0.025).
    pub motor_axis_in_base_m: Vector2<f64>,
    /// The home configuration `(q1, q2)`, rad: where the fingertip-equivalent friction,
    /// peak force and sensor noise are referred to the joints. Default (π/4, −π/4).
    pub home_joint_angles_rad: Vector2<f64>,
    /// Smallest elbow angle `q1 − q2` the start-up inverse kinematics accepts, rad
    /// (keeps the start pose clear of the stretched-out singularity). Default 20°.
    pub min_elbow_angle_rad: f64,
    /// Largest elbow angle `q1 − q2` the start-up inverse kinematics accepts, rad (clear
    /// of the folded singularity). Default 160°.
    pub max_elbow_angle_rad: f64,
}

impl Default for LinkageConfig {
    fn default() -> Self {
        LinkageConfig {
            proximal_link_m: 0.08,
            distal_link_m: 0.08,
            motor_axis_in_base_m: Vector2::new(0.0, 0.025),
            home_joint_angles_rad: Vector2::new(
                std::f64::consts::FRAC_PI_4,
                -std::f64::consts::FRAC_PI_4,
            ),
            min_elbow_angle_rad: 20f64.to_radians(),
            max_elbow_angle_rad: 160f64.to_radians(),
        }
    }
}

/// Why a fingertip position cannot be reached at start-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unreachable {
    /// The point is further from the motor axis than the stretched finger allows (with
    /// the elbow-angle margin).
    TooFar,
    /// The point is closer to the motor axis than the folded finger allows.
    TooClose,
    /// The point is not finite.
    NotFinite,
}

/// One finger's linkage, placed in the base frame (finger 0 or its mirror image).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linkage {
    l1_m: f64,
    l2_m: f64,
    axis_in_base_m: Vector2<f64>,
    /// +1 for finger 0, −1 for finger 1: the sign of base y in the finger frame.
    mirror: f64,
    min_elbow_rad: f64,
    max_elbow_rad: f64,
}

impl Linkage {
    /// The linkage of `finger` (0 or 1; anything else is taken as 1).
    pub fn new(config: &LinkageConfig, finger: usize) -> Self {
        let mirror = if finger == 0 { 1.0 } else { -1.0 };
        let axis = config.motor_axis_in_base_m;
        Linkage {
            l1_m: config.proximal_link_m,
            l2_m: config.distal_link_m,
            axis_in_base_m: Vector2::new(axis.x, mirror * axis.y),
            mirror,
            min_elbow_rad: config.min_elbow_angle_rad,
            max_elbow_rad: config.max_elbow_angle_rad,
        }
    }

    /// A base-frame vector in the finger frame (and back: the map is its own inverse).
    pub fn base_to_finger(&self, v: Vector2<f64>) -> Vector2<f64> {
        Vector2::new(v.x, self.mirror * v.y)
    }

    /// Fingertip centre in the base frame for joint angles `q_rad`, m.
    pub fn tip_centre_in_base_m(&self, q_rad: Vector2<f64>) -> Vector2<f64> {
        let (s1, c1) = q_rad.x.sin_cos();
        let (s2, c2) = q_rad.y.sin_cos();
        let p = Vector2::new(
            self.l1_m * c1 + self.l2_m * c2,
            self.l1_m * s1 + self.l2_m * s2,
        );
        self.axis_in_base_m + self.base_to_finger(p)
    }

    /// Jacobian `∂p/∂q` of the fingertip centre in the finger frame, m/rad.
    pub fn jacobian_in_finger(&self, q_rad: Vector2<f64>) -> Matrix2<f64> {
        self.jacobian_and_centripetal(q_rad, Vector2::zeros()).0
    }

    /// The Jacobian in the finger frame and `J̇·q̇` (see
    /// [`Linkage::centripetal_in_finger_m_s2`]) from one evaluation of the link angles.
    pub fn jacobian_and_centripetal(
        &self,
        q_rad: Vector2<f64>,
        qd_rad_s: Vector2<f64>,
    ) -> (Matrix2<f64>, Vector2<f64>) {
        let (s1, c1) = q_rad.x.sin_cos();
        let (s2, c2) = q_rad.y.sin_cos();
        let a1 = self.l1_m * qd_rad_s.x * qd_rad_s.x;
        let a2 = self.l2_m * qd_rad_s.y * qd_rad_s.y;
        let centripetal = -Vector2::new(a1 * c1 + a2 * c2, a1 * s1 + a2 * s2);
        let j = Matrix2::new(
            -self.l1_m * s1,
            -self.l2_m * s2,
            self.l1_m * c1,
            self.l2_m * c2,
        );
        (j, centripetal)
    }

    /// Jacobian `∂p/∂q` of the fingertip centre in the base frame, m/rad.
    pub fn jacobian_in_base(&self, q_rad: Vector2<f64>) -> Matrix2<f64> {
        let mut j = self.jacobian_in_finger(q_rad);
        j.row_mut(1).scale_mut(self.mirror);
        j
    }

    /// The centripetal part of the tip's acceleration, `J̇·q̇`, in the finger frame, m/s²:
    /// each link end swings inwards at `l·q̇²`.
    pub fn centripetal_in_finger_m_s2(
        &self,
        q_rad: Vector2<f64>,
        qd_rad_s: Vector2<f64>,
    ) -> Vector2<f64> {
        let (s1, c1) = q_rad.x.sin_cos();
        let (s2, c2) = q_rad.y.sin_cos();
        let a1 = self.l1_m * qd_rad_s.x * qd_rad_s.x;
        let a2 = self.l2_m * qd_rad_s.y * qd_rad_s.y;
        -Vector2::new(a1 * c1 + a2 * c2, a1 * s1 + a2 * s2)
    }

    /// Joint angles placing the fingertip centre at `tip_in_base_m`, elbow out to the
    /// finger's own side (`0 < q1 − q2 < π`), within the configured elbow-angle margin.
    pub fn inverse(&self, tip_in_base_m: Vector2<f64>) -> Result<Vector2<f64>, Unreachable> {
        if !(tip_in_base_m.x.is_finite() && tip_in_base_m.y.is_finite()) {
            return Err(Unreachable::NotFinite);
        }
        let p = self.base_to_finger(tip_in_base_m - self.axis_in_base_m);
        let r = p.norm();
        let (l1, l2) = (self.l1_m, self.l2_m);
        // The elbow angle γ = q1 − q2 sets the reach: r² = l1² + l2² + 2·l1·l2·cos γ.
        let reach = |gamma: f64| (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * gamma.cos()).sqrt();
        if r > reach(self.min_elbow_rad) {
            return Err(Unreachable::TooFar);
        }
        if r < reach(self.max_elbow_rad) || r == 0.0 {
            return Err(Unreachable::TooClose);
        }
        // Angle at the motor axis between the tip direction and the proximal link.
        let cos_alpha = ((l1 * l1 + r * r - l2 * l2) / (2.0 * l1 * r)).clamp(-1.0, 1.0);
        let q1 = p.y.atan2(p.x) + cos_alpha.acos();
        let elbow = Vector2::new(l1 * q1.cos(), l1 * q1.sin());
        let to_tip = p - elbow;
        let q2 = to_tip.y.atan2(to_tip.x);
        Ok(Vector2::new(q1, q2))
    }
}
