//! Cartesian object stiffness control (`ControlMode::ObjectStiffness`; §5.2, eq 5.1–5.5,
//! after Salisbury 1985), computed from the measured tips and the task's grasp model only.
//!
//! **Grasp kinematics `g` (eq 5.4).** Contact `i` is on fingertip `i`'s circle (centre
//! `cᵢ`, radius `rᵢ`) at the model's contact angle `θᵢ`: `pᵢ = cᵢ + rᵢ·dᵢ(θᵢ)` with
//! `d₀(θ) = (sin θ, −cos θ)` and `d₁(θ) = (−sin θ, cos θ)` (each tip's θ = 0 line points at
//! the other finger, see [`crate::hand`]). The object frame's origin `o` is midway
//! between the contacts; its yaw is the mean of the two contact angles plus the rotation
//! of the line between the contacts since the grasp model last changed (or the mode was
//! entered): between tactile updates the controller treats the contacts as fixed on the
//! object, the point-contact model of §5.3.1. So with a fixed model, rotating the object
//! by rolling it on round tips is seen only as far as the contact line turns: the real
//! kinematic error of §5.4. The centre of compliance is `cc = o + R(yaw)·cc_object`.
//! Velocities follow from the measured tip velocities with the contacts fixed on the tips.
//!
//! **Wrench (eq 5.1).** `w = K·(x_des − x) − B·ẋ + (W, 0, 0)` over `(x, y, θ)` of the CC in
//! the base frame (`W` the object's weight, fed forward upwards), augmented with the
//! grasp force `f_g` to `[fx, fy, τ, f_g]`.
//!
//! **Grasp matrix (eq 5.2).** `G` maps the forces `fᵢ` the tips exert on the object
//! (base frame) to the augmented wrench:
//!
//! ```text
//! [fx, fy]ᵀ = f₀ + f₁                              net force
//! τ        = Σ (pᵢ − cc) × fᵢ                       moment about the CC
//! f_g      = ½·(f₁ − f₀)·ê,  ê = (p₀ − p₁)/|p₀ − p₁|  squeeze along the contact line
//! ```
//!
//! The controller solves `G·[f₀; f₁] = w` (a 4×4 system, nonsingular while the contacts
//! are apart) and each finger applies `τᵢ = Jᵢᵀ·fᵢ` (eq 5.3).
//!
//! **Set-point.** On entering the mode the desired pose is the current estimate (the
//! gentle option of §5.4.4); afterwards each servo tick moves it by the command's
//! `(vx, vy, wz)·T`, read in the base frame (not the tool frame: the desired pose is a
//! base-frame pose of the CC). `grip` is ignored: the grasp force is a parameter.

use nalgebra::{Matrix4, Vector2, Vector3, Vector4};

use deft_framework::{Axis, Command, GraspModel, ObjectStiffness};

use crate::hand::tip::TipState;

/// Unit vector from fingertip `finger`'s centre to its surface at contact angle
/// `angle_rad`, base frame.
pub fn contact_direction(finger: usize, angle_rad: f64) -> Vector2<f64> {
    let (s, c) = angle_rad.sin_cos();
    if finger == 0 {
        Vector2::new(s, -c)
    } else {
        Vector2::new(-s, c)
    }
}

/// Yaw of the line from contact 1 to contact 0 from base y, positive counter-clockwise
/// (0 when the contacts are level).
fn line_yaw(p0: Vector2<f64>, p1: Vector2<f64>) -> f64 {
    let e = p0 - p1;
    (-e.x).atan2(e.y)
}

/// The grasp as the controller sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspEstimate {
    /// Estimated contact points, base frame, m.
    pub contact_m: [Vector2<f64>; 2],
    /// Centre of compliance `(x, y)` and the object's yaw `θ`, base frame, m and rad.
    pub pose: Vector3<f64>,
    /// Rate of `pose`, m/s and rad/s.
    pub rate: Vector3<f64>,
}

/// The grasp estimate from measured tips, tip radii, the model, the CC in the object
/// frame, and the yaw reference (the contact line's yaw when the model was taken).
pub fn estimate(
    measured: &[TipState; 2],
    tip_radius_m: &[f64; 2],
    model: &GraspModel,
    cc_in_object_m: Vector2<f64>,
    line_yaw_reference_rad: f64,
) -> GraspEstimate {
    let theta = model.contact_angle_rad;
    let p = [
        measured[0].centre_m + contact_direction(0, theta[0]) * tip_radius_m[0],
        measured[1].centre_m + contact_direction(1, theta[1]) * tip_radius_m[1],
    ];
    let turn = wrap(line_yaw(p[0], p[1]) - line_yaw_reference_rad);
    let yaw = 0.5 * (theta[0] + theta[1]) + turn;
    let origin = 0.5 * (p[0] + p[1]);
    let (s, c) = yaw.sin_cos();
    let r_cc = Vector2::new(
        c * cc_in_object_m.x - s * cc_in_object_m.y,
        s * cc_in_object_m.x + c * cc_in_object_m.y,
    );
    let cc = origin + r_cc;
    // Contacts ride on the (non-rotating) tips: ṗᵢ = ċᵢ.
    let (v0, v1) = (measured[0].velocity_m_s, measured[1].velocity_m_s);
    let e = p[0] - p[1];
    let e_sq = e.norm_squared();
    let omega = if e_sq > 0.0 {
        cross(e, v0 - v1) / e_sq
    } else {
        0.0
    };
    let v_cc = 0.5 * (v0 + v1) + Vector2::new(-r_cc.y, r_cc.x) * omega;
    GraspEstimate {
        contact_m: p,
        pose: Vector3::new(cc.x, cc.y, yaw),
        rate: Vector3::new(v_cc.x, v_cc.y, omega),
    }
}

/// The contact line's yaw for `measured` tips under `model`: the reference to store when
/// a model is taken up.
pub fn contact_line_yaw(
    measured: &[TipState; 2],
    tip_radius_m: &[f64; 2],
    model: &GraspModel,
) -> f64 {
    let theta = model.contact_angle_rad;
    line_yaw(
        measured[0].centre_m + contact_direction(0, theta[0]) * tip_radius_m[0],
        measured[1].centre_m + contact_direction(1, theta[1]) * tip_radius_m[1],
    )
}

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// `angle` wrapped into (−π, π].
fn wrap(angle: f64) -> f64 {
    let w = angle.rem_euclid(std::f64::consts::TAU);
    if w > std::f64::consts::PI {
        w - std::f64::consts::TAU
    } else {
        w
    }
}

/// The grasp matrix `G` (see the module docs): `[fx, fy, τ, f_g]ᵀ = G·[f₀x, f₀y, f₁x, f₁y]ᵀ`
/// for contacts `contact_m` and the moment taken about `cc_m`.
pub fn grasp_matrix(contact_m: &[Vector2<f64>; 2], cc_m: Vector2<f64>) -> Matrix4<f64> {
    let r0 = contact_m[0] - cc_m;
    let r1 = contact_m[1] - cc_m;
    let e = (contact_m[0] - contact_m[1])
        .try_normalize(0.0)
        .unwrap_or_else(Vector2::y);
    #[rustfmt::skip]
    let g = Matrix4::new(
        1.0, 0.0, 1.0, 0.0,
        0.0, 1.0, 0.0, 1.0,
        -r0.y, r0.x, -r1.y, r1.x,
        -0.5 * e.x, -0.5 * e.y, 0.5 * e.x, 0.5 * e.y,
    );
    g
}

/// The tip forces realising `wrench` under `g`, or `None` if `g` is singular (the
/// contacts coincide) or the answer is not finite.
pub fn tip_forces_for(g: &Matrix4<f64>, wrench: &Vector4<f64>) -> Option<[Vector2<f64>; 2]> {
    let f = g.lu().solve(wrench)?;
    f.iter()
        .all(|v| v.is_finite())
        .then(|| [Vector2::new(f[0], f[1]), Vector2::new(f[2], f[3])])
}

/// The object-stiffness servo's state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ObjectStiffnessServo {
    /// Desired CC pose `(x, y, θ)`, base frame.
    pub desired: Vector3<f64>,
    /// The grasp model the yaw reference was taken with.
    pub model: GraspModel,
    /// The contact line's yaw when that model was taken, rad.
    pub line_yaw_reference_rad: f64,
    /// The last estimate, for traces and tests.
    pub estimate: Option<GraspEstimate>,
    /// The centre of compliance the desired pose is a pose of, object frame, m.
    pub cc_in_object_m: Vector2<f64>,
}

impl ObjectStiffnessServo {
    /// Starts the mode: takes up the model and sets the desired pose to the estimate.
    pub fn enter(
        &mut self,
        params: &ObjectStiffness,
        measured: &[TipState; 2],
        tip_radius_m: &[f64; 2],
    ) {
        self.take_model(&params.grasp_model, measured, tip_radius_m);
        self.cc_in_object_m = finite_or_zero(params.centre_of_compliance_m);
        let e = estimate(
            measured,
            tip_radius_m,
            &self.model,
            self.cc_in_object_m,
            self.line_yaw_reference_rad,
        );
        self.desired = e.pose;
    }

    /// Moves the centre of compliance to `cc_in_object_m` without moving the desired
    /// object pose: the desired pose is re-expressed at the new CC (a task that hands
    /// over from a CC between the fingers to one at a peg's tip does not see a step in
    /// its set-point).
    fn move_cc(&mut self, cc_in_object_m: Vector2<f64>) {
        let shift = cc_in_object_m - self.cc_in_object_m;
        let (s, c) = self.desired.z.sin_cos();
        self.desired.x += c * shift.x - s * shift.y;
        self.desired.y += s * shift.x + c * shift.y;
        self.cc_in_object_m = cc_in_object_m;
    }

    fn take_model(
        &mut self,
        model: &GraspModel,
        measured: &[TipState; 2],
        tip_radius_m: &[f64; 2],
    ) {
        self.model = *model;
        self.line_yaw_reference_rad = contact_line_yaw(measured, tip_radius_m, model);
    }

    /// One servo tick of `period_s`: the force each tip should exert on the object, base
    /// frame, N (zero if the grasp is degenerate or the inputs are not finite).
    pub fn tick(
        &mut self,
        params: &ObjectStiffness,
        command: &Command,
        measured: &[TipState; 2],
        tip_radius_m: &[f64; 2],
        period_s: f64,
    ) -> [Vector2<f64>; 2] {
        if params.grasp_model != self.model {
            // A new model (e.g. a tactile update): the estimate moves, the desired pose
            // stays, so the controller acts on what it has just learned.
            self.take_model(&params.grasp_model, measured, tip_radius_m);
        }
        let cc = finite_or_zero(params.centre_of_compliance_m);
        if cc != self.cc_in_object_m {
            self.move_cc(cc);
        }
        let axis = |a: Axis| {
            let v = command.velocity[a.index()];
            if v.is_finite() { v } else { 0.0 }
        };
        self.desired += Vector3::new(axis(Axis::Vx), axis(Axis::Vy), axis(Axis::Wz)) * period_s;
        let e = estimate(
            measured,
            tip_radius_m,
            &self.model,
            finite_or_zero(params.centre_of_compliance_m),
            self.line_yaw_reference_rad,
        );
        if !self.desired.iter().all(|d| d.is_finite()) {
            // Never carry a non-finite set-point on: start again from where things are.
            self.desired = e.pose;
        }
        self.estimate = Some(e);
        let mut error = self.desired - e.pose;
        error.z = wrap(error.z);
        let w = params.stiffness.component_mul(&error) - params.damping.component_mul(&e.rate);
        let wrench = Vector4::new(w.x + params.object_weight_n, w.y, w.z, params.grasp_force_n);
        let cc = Vector2::new(e.pose.x, e.pose.y);
        tip_forces_for(&grasp_matrix(&e.contact_m, cc), &wrench).unwrap_or([Vector2::zeros(); 2])
    }
}

fn finite_or_zero(v: Vector2<f64>) -> Vector2<f64> {
    if v.iter().all(|c| c.is_finite()) {
        v
    } else {
        Vector2::zeros()
    }
}
