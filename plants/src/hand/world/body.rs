//! The object as a planar rigid body, and the forces on it that are linear in its
//! velocity over one step (gravity, springs to moving anchors), in the form the step's
//! implicit solve takes them: a generalised force `F(V) = f0 − D·V` on `V = (v, ω)` of
//! the centre of mass.

use nalgebra::{Matrix2, Matrix2x3, Matrix3, Vector2, Vector3};

/// The body's state: its centre of mass in base and its angle, and their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyState {
    /// Centre of mass, base, m.
    pub com_m: Vector2<f64>,
    /// Angle of the object frame (its x axis from base x, counter-clockwise), rad.
    pub angle_rad: f64,
    /// Velocity of the centre of mass, base, m/s.
    pub velocity_m_s: Vector2<f64>,
    /// Angular velocity, rad/s.
    pub angular_velocity_rad_s: f64,
}

impl BodyState {
    /// The generalised velocity `(vx, vy, ω)`.
    pub fn twist(&self) -> Vector3<f64> {
        Vector3::new(
            self.velocity_m_s.x,
            self.velocity_m_s.y,
            self.angular_velocity_rad_s,
        )
    }
}

/// The velocity Jacobian of the body point at `r_m` from the centre of mass:
/// `v_p = J·(v, ω) = v + ω × r`.
pub fn point_jacobian(r_m: &Vector2<f64>) -> Matrix2x3<f64> {
    Matrix2x3::new(1.0, 0.0, -r_m.y, 0.0, 1.0, r_m.x)
}

/// The row of [`point_jacobian`] along unit `direction`: `direction · v_p`.
pub fn directional_jacobian(r_m: &Vector2<f64>, direction: &Vector2<f64>) -> Vector3<f64> {
    Vector3::new(direction.x, direction.y, r_m.perp(direction))
}

/// The forces on the body that are linear over a step: `F(V) = f0 − D·V` with `V` the
/// end-of-step generalised velocity (springs evaluated at the end-of-step position,
/// `x + dt·V`: linearly implicit).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearLoad {
    /// Constant part, (N, N, N·m).
    pub f0: Vector3<f64>,
    /// Velocity part, (N·s/m …).
    pub d: Matrix3<f64>,
}

/// A spring–damper from a body point to an anchor moving at constant velocity over
/// the step; its force on the body at the end of the step is `f0 − G·V`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSpring {
    jacobian: Matrix2x3<f64>,
    f0: Vector2<f64>,
    g: Matrix2<f64>,
}

impl PointSpring {
    /// The spring of stiffness `k` and damping `c` (2×2, base) between the body point
    /// at `r_m` from the centre of mass, `offset_m` = point − anchor now, and the anchor
    /// moving at `anchor_velocity_m_s`.
    pub fn new(
        r_m: &Vector2<f64>,
        offset_m: &Vector2<f64>,
        anchor_velocity_m_s: &Vector2<f64>,
        k: &Matrix2<f64>,
        c: &Matrix2<f64>,
        dt_s: f64,
    ) -> PointSpring {
        let g = k * dt_s + c;
        PointSpring {
            jacobian: point_jacobian(r_m),
            f0: -k * offset_m + g * anchor_velocity_m_s,
            g,
        }
    }

    /// Adds the spring to `load`.
    pub fn add_to(&self, load: &mut LinearLoad) {
        let jt = self.jacobian.transpose();
        load.f0 += jt * self.f0;
        load.d += jt * self.g * self.jacobian;
    }

    /// The force on the body for end-of-step velocity `twist`, N.
    pub fn force_n(&self, twist: &Vector3<f64>) -> Vector2<f64> {
        self.f0 - self.g * (self.jacobian * twist)
    }
}

impl LinearLoad {
    /// Adds a constant force at the centre of mass.
    pub fn add_force(&mut self, force_n: &Vector2<f64>) {
        self.f0.x += force_n.x;
        self.f0.y += force_n.y;
    }

    /// Adds a rotational spring–damper pulling the angle, `error_rad` past its target
    /// now, towards a target turning at `target_rate_rad_s`.
    pub fn add_angular_spring(
        &mut self,
        error_rad: f64,
        target_rate_rad_s: f64,
        stiffness: f64,
        damping: f64,
        dt_s: f64,
    ) {
        let g = stiffness * dt_s + damping;
        self.f0.z += -stiffness * error_rad + g * target_rate_rad_s;
        self.d[(2, 2)] += g;
    }
}
