//! One point contact on the object and the step that solves all of them at once.
//!
//! **Law.** Normal force `f_n = k_n·δ + c_n·δ̇ ≥ 0`; tangential force from a spring of
//! stretch `s` (and a little damping) while the contact sticks, capped at `μ·f_n`, slip
//! moving the anchor so the spring holds exactly `μ·f_n`. The stretch grows with the
//! relative tangential velocity of the two material points at the contact (the other
//! body's, and the object's `v + ω × r`), so rolling, which has none, leaves it alone.
//!
//! **Step (linearly implicit Euler).** Every force is evaluated at the end of the step,
//! linearised in the end-of-step velocity `V`: `δ' = δ + dt·δ̇(V)`, `s' = s + dt·u(V)`.
//! That makes `(M + dt·D)·V = M·V₀ + dt·f0` a 3×3 linear solve, stable for any contact
//! stiffness. The inequalities (no pull, friction cap) are an active set: each contact
//! is off, sticking (linear spring) or slipping (force `±μ·f_n(V)`, still implicit in
//! the normal force); the solve is repeated until no contact changes (at most
//! [`MAX_ACTIVE_SET_ITERATIONS`]). The forces reported are then exactly those that
//! moved the body.

use nalgebra::{Matrix3, Vector2, Vector3};

use super::body::{LinearLoad, directional_jacobian};
use super::config::ContactLaw;

/// How many times a step may re-solve when contacts change state.
pub const MAX_ACTIVE_SET_ITERATIONS: usize = 8;

/// How many times one contact may change state within a step before it is held.
const MAX_CHANGES_PER_STEP: u8 = 2;

/// A contact's state in the active set.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ContactMode {
    /// Not pressing (the normal force would pull).
    Off,
    /// Sticking: the tangential spring holds.
    #[default]
    Stick,
    /// Slipping, the friction force on the object being `sign·μ·f_n` along the tangent.
    Slip(f64),
}

/// Who the contact is with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactOwner {
    /// Fingertip 0 or 1.
    Tip(usize),
    /// The table or the slot.
    Environment,
}

/// One point contact on the object for one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactRow {
    /// Who the contact is with.
    pub owner: ContactOwner,
    /// Index of its persistent state (stretch and mode between steps).
    pub state_index: usize,
    /// Where the force acts, base, m.
    pub point_m: Vector2<f64>,
    /// Unit normal along which the normal force pushes the object, base.
    pub normal: Vector2<f64>,
    /// Overlap, m (> 0).
    pub depth_m: f64,
    /// Velocity of the other body's material point at the contact, base, m/s.
    pub other_velocity_m_s: Vector2<f64>,
    /// The contact law.
    pub law: ContactLaw,
    /// Tangential stretch at the start of the step, m, along `tangent()`.
    pub stretch_m: f64,
    /// State in the active set.
    pub mode: ContactMode,
    /// Normal force on the object after the step, N (≥ 0).
    pub normal_force_n: f64,
    /// Tangential force on the object after the step along `tangent()`, N.
    pub tangential_force_n: f64,
    /// Tangential stretch after the step, m.
    pub stretch_after_m: f64,
    changes: u8,
    jn: Vector3<f64>,
    jt: Vector3<f64>,
    fn0: f64,
    gn: f64,
    ft0: f64,
    gt: f64,
}

impl ContactRow {
    /// A contact of the object (centre of mass at `com_m`) at `point_m`, with its
    /// persistent `stretch_m` and `mode` from the last step.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        owner: ContactOwner,
        state_index: usize,
        point_m: Vector2<f64>,
        normal: Vector2<f64>,
        depth_m: f64,
        other_velocity_m_s: Vector2<f64>,
        law: ContactLaw,
        stretch_m: f64,
        mode: ContactMode,
    ) -> ContactRow {
        ContactRow {
            owner,
            state_index,
            point_m,
            normal,
            depth_m,
            other_velocity_m_s,
            law,
            stretch_m,
            mode: if mode == ContactMode::Off {
                ContactMode::Stick
            } else {
                mode
            },
            normal_force_n: 0.0,
            tangential_force_n: 0.0,
            stretch_after_m: 0.0,
            changes: 0,
            jn: Vector3::zeros(),
            jt: Vector3::zeros(),
            fn0: 0.0,
            gn: 0.0,
            ft0: 0.0,
            gt: 0.0,
        }
    }

    /// The tangent: the normal turned a quarter counter-clockwise.
    pub fn tangent(&self) -> Vector2<f64> {
        Vector2::new(-self.normal.y, self.normal.x)
    }

    /// The force on the object after the step, base, N.
    pub fn force_on_object_n(&self) -> Vector2<f64> {
        self.normal * self.normal_force_n + self.tangent() * self.tangential_force_n
    }

    fn prepare(&mut self, com_m: &Vector2<f64>, dt_s: f64) {
        let r = self.point_m - com_m;
        let t = self.tangent();
        self.jn = directional_jacobian(&r, &self.normal);
        self.jt = directional_jacobian(&r, &t);
        let law = &self.law;
        // f_n(V) = fn0 − gn·jn·V and f_t,stick(V) = ft0 − gt·jt·V.
        self.gn = law.normal_stiffness_n_m * dt_s + law.normal_damping_n_s_m;
        self.fn0 = law.normal_stiffness_n_m * self.depth_m
            + self.gn * self.normal.dot(&self.other_velocity_m_s);
        self.gt = law.tangential_stiffness_n_m * dt_s + law.tangential_damping_n_s_m;
        self.ft0 = -law.tangential_stiffness_n_m * self.stretch_m
            + self.gt * t.dot(&self.other_velocity_m_s);
    }

    fn normal_force(&self, twist: &Vector3<f64>) -> f64 {
        self.fn0 - self.gn * self.jn.dot(twist)
    }

    fn stick_force(&self, twist: &Vector3<f64>) -> f64 {
        self.ft0 - self.gt * self.jt.dot(twist)
    }

    fn add_to(&self, a: &mut Matrix3<f64>, b: &mut Vector3<f64>, dt_s: f64) {
        match self.mode {
            ContactMode::Off => {}
            ContactMode::Stick => {
                *b += (self.jn * self.fn0 + self.jt * self.ft0) * dt_s;
                *a += (self.jn * self.jn.transpose() * self.gn
                    + self.jt * self.jt.transpose() * self.gt)
                    * dt_s;
            }
            ContactMode::Slip(sign) => {
                let mu = sign * self.law.friction_coefficient;
                let j = self.jn + self.jt * mu;
                *b += j * (self.fn0 * dt_s);
                *a += j * self.jn.transpose() * (self.gn * dt_s);
            }
        }
    }

    /// The mode the solved `twist` calls for.
    fn next_mode(&self, twist: &Vector3<f64>) -> ContactMode {
        let f_n = self.normal_force(twist);
        if f_n.is_nan() || f_n <= 0.0 {
            return ContactMode::Off;
        }
        let cap = self.law.friction_coefficient * f_n;
        let trial = self.stick_force(twist);
        let slip = ContactMode::Slip(if trial >= 0.0 { 1.0 } else { -1.0 });
        match self.mode {
            ContactMode::Off | ContactMode::Stick if trial.abs() <= cap => ContactMode::Stick,
            ContactMode::Slip(_) if trial.abs() < cap => ContactMode::Stick,
            _ => slip,
        }
    }

    fn finish(&mut self, twist: &Vector3<f64>, dt_s: f64) {
        let law = self.law;
        match self.mode {
            ContactMode::Off => {
                self.normal_force_n = 0.0;
                self.tangential_force_n = 0.0;
                self.stretch_after_m = 0.0;
            }
            ContactMode::Stick => {
                self.normal_force_n = self.normal_force(twist).max(0.0);
                self.tangential_force_n = self.stick_force(twist);
                let u = self.jt.dot(twist) - self.tangent().dot(&self.other_velocity_m_s);
                self.stretch_after_m = self.stretch_m + dt_s * u;
            }
            ContactMode::Slip(sign) => {
                self.normal_force_n = self.normal_force(twist).max(0.0);
                self.tangential_force_n = sign * law.friction_coefficient * self.normal_force_n;
                // The anchor moves so that the spring alone holds the slip force.
                self.stretch_after_m = -self.tangential_force_n / law.tangential_stiffness_n_m;
            }
        }
    }
}

/// Solves one step for the body's end-of-step twist, given its mass matrix `(m, m, I)`,
/// its twist now, the linear loads and the contacts (whose modes and forces it
/// settles). Returns the twist and whether the active set settled.
pub fn solve_step(
    mass: &Vector3<f64>,
    twist_now: &Vector3<f64>,
    com_m: &Vector2<f64>,
    load: &LinearLoad,
    rows: &mut [ContactRow],
    dt_s: f64,
) -> (Vector3<f64>, bool) {
    for row in rows.iter_mut() {
        row.prepare(com_m, dt_s);
    }
    let m = Matrix3::from_diagonal(mass);
    let mut twist = *twist_now;
    let mut settled = false;
    for _ in 0..MAX_ACTIVE_SET_ITERATIONS {
        let mut a = m + load.d * dt_s;
        let mut b = m * twist_now + load.f0 * dt_s;
        for row in rows.iter() {
            row.add_to(&mut a, &mut b, dt_s);
        }
        twist = match a.try_inverse() {
            Some(inverse) => inverse * b,
            // Singular only for a degenerate (zero-mass) body: hold still.
            None => *twist_now,
        };
        let mut changed = false;
        for row in rows.iter_mut() {
            let next = row.next_mode(&twist);
            // A contact on the stick–slip (or touch–part) boundary could cycle: after
            // two changes in a step it may only go to a state whose force needs no
            // spring to agree with (slipping at the cap, or off).
            let held = row.changes >= MAX_CHANGES_PER_STEP
                && !matches!(
                    (row.mode, next),
                    (ContactMode::Stick, ContactMode::Slip(_)) | (_, ContactMode::Off)
                );
            if next != row.mode && !held {
                row.mode = next;
                row.changes += 1;
                changed = true;
            }
        }
        if !changed {
            settled = true;
            break;
        }
    }
    if !settled {
        // The modes changed after the last solve: solve once more with them, so that
        // the forces reported are still exactly those that move the body.
        let mut a = m + load.d * dt_s;
        let mut b = m * twist_now + load.f0 * dt_s;
        for row in rows.iter() {
            row.add_to(&mut a, &mut b, dt_s);
        }
        if let Some(inverse) = a.try_inverse() {
            twist = inverse * b;
        }
    }
    for row in rows.iter_mut() {
        row.finish(&twist, dt_s);
    }
    (twist, settled)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn law(mu: f64) -> ContactLaw {
        ContactLaw {
            normal_stiffness_n_m: 1e4,
            normal_damping_n_s_m: 0.0,
            tangential_stiffness_n_m: 1e4,
            tangential_damping_n_s_m: 0.0,
            friction_coefficient: mu,
        }
    }

    fn row(depth_m: f64, mu: f64, other_velocity: Vector2<f64>) -> ContactRow {
        ContactRow::new(
            ContactOwner::Environment,
            0,
            Vector2::new(0.0, -0.01),
            Vector2::y(),
            depth_m,
            other_velocity,
            law(mu),
            0.0,
            ContactMode::Stick,
        )
    }

    #[test]
    fn a_pressed_contact_pushes_along_its_normal_and_never_pulls() {
        let mass = Vector3::new(0.1, 0.1, 1e-4);
        let mut rows = [row(1e-4, 0.5, Vector2::zeros())];
        let load = LinearLoad::default();
        let dt = 1e-4;
        let (v, settled) = solve_step(
            &mass,
            &Vector3::zeros(),
            &Vector2::zeros(),
            &load,
            &mut rows,
            dt,
        );
        assert!(settled);
        assert!(v.y > 0.0);
        // The force that moved the body is the one reported.
        assert_relative_eq!(rows[0].normal_force_n * dt / 0.1, v.y, max_relative = 1e-9);
        // Moving away fast: the damped force would pull; it is off instead.
        let mut rows = [ContactRow {
            law: ContactLaw {
                normal_damping_n_s_m: 100.0,
                ..law(0.5)
            },
            ..row(1e-6, 0.5, Vector2::zeros())
        }];
        let (_, _) = solve_step(
            &mass,
            &Vector3::new(0.0, 1.0, 0.0),
            &Vector2::zeros(),
            &load,
            &mut rows,
            dt,
        );
        assert_eq!(rows[0].mode, ContactMode::Off);
        assert_eq!(rows[0].normal_force_n, 0.0);
    }

    #[test]
    fn a_dragged_contact_sticks_below_the_cap_and_slips_above() {
        let mass = Vector3::new(0.1, 0.1, 1e-4);
        let load = LinearLoad::default();
        // The other body drags along −x (the tangent is −x for a +y normal).
        let mut slow = [row(1e-4, 0.5, Vector2::new(-1e-3, 0.0))];
        solve_step(
            &mass,
            &Vector3::zeros(),
            &Vector2::zeros(),
            &load,
            &mut slow,
            1e-4,
        );
        assert_eq!(slow[0].mode, ContactMode::Stick);
        let mut hard = [ContactRow {
            stretch_m: -1e-3,
            ..row(1e-4, 0.5, Vector2::zeros())
        }];
        solve_step(
            &mass,
            &Vector3::zeros(),
            &Vector2::zeros(),
            &load,
            &mut hard,
            1e-4,
        );
        assert!(matches!(hard[0].mode, ContactMode::Slip(_)));
        assert_relative_eq!(
            hard[0].tangential_force_n.abs(),
            0.5 * hard[0].normal_force_n,
            max_relative = 1e-12
        );
    }
}
