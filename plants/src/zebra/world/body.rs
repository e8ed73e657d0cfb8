//! A free rigid body (the rod on its mount, a pen or a disk in a hand) and the one step
//! that moves it.
//!
//! **Step (semi-implicit Euler, the anchor linearly implicit).** The contact and gravity
//! forces are taken at the start of the sub-step (explicit; the sub-step is short enough
//! for the skin, see [`super::WorldConfig::max_substep_s`]); the anchor's springs and
//! dampers (the rod's mount, the human's grip, both far stiffer than the skin relative to
//! what they hold) are evaluated at the end of the sub-step, linearised in the
//! end-of-step twist `V`: `(M + dt·Jᵀ(dt·K + C)J)·V = M·V₀ + dt·(F + Jᵀf₀)`, one 6×6
//! solve on the stack. That is stable for any anchor stiffness: the rod's mount
//! (5·10⁶ N/m on 11 g, ≈ 2·10⁴ rad/s) integrates at 0.125 ms where explicit Euler
//! would need a tenth of that. Then `x += dt·v`, `R = exp(dt·ω)·R`.

use nalgebra::{Isometry3, Matrix3, Matrix6, Translation3, UnitQuaternion, Vector3, Vector6};

/// Mass properties of an object, in its own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass, kg (> 0).
    pub mass_kg: f64,
    /// Centre of mass, object frame, m.
    pub com_in_object_m: Vector3<f64>,
    /// Inertia about the centre of mass, object axes, kg·m².
    pub inertia_kg_m2: Matrix3<f64>,
}

/// A spring-damper holding the body: a point spring from a point of the body to a
/// target point and a rotational spring from the body's orientation to a target one,
/// with an optional weight support (the holder carries the body's weight, so that at
/// the target it rests).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anchor {
    /// The held point, object frame, m.
    pub point_in_object_m: Vector3<f64>,
    /// Where the held point is pulled to, base frame, m.
    pub target_point_in_base_m: Vector3<f64>,
    /// The target point's velocity, base frame, m/s.
    pub target_velocity_m_s: Vector3<f64>,
    /// The orientation the object's frame is pulled to.
    pub target_rotation: UnitQuaternion<f64>,
    /// The target's angular velocity, base frame, rad/s.
    pub target_angular_velocity_rad_s: Vector3<f64>,
    /// Translational stiffness, base frame, N/m.
    pub stiffness_n_m: Matrix3<f64>,
    /// Translational damping, base frame, N·s/m.
    pub damping_n_s_m: Matrix3<f64>,
    /// Rotational stiffness, base frame, N·m/rad.
    pub rotational_stiffness_n_m_rad: Matrix3<f64>,
    /// Rotational damping, base frame, N·m·s/rad.
    pub rotational_damping_n_m_s_rad: Matrix3<f64>,
    /// Fraction of the body's weight the holder carries (1: all of it).
    pub weight_support: f64,
}

/// What the anchor applied to the body over a sub-step (at its end).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AnchorWrench {
    /// The springs' and dampers' force on the body at the held point, base, N.
    pub elastic_force_n: Vector3<f64>,
    /// Their pure torque on the body, base, N·m.
    pub elastic_torque_nm: Vector3<f64>,
    /// The weight support's force on the body, base, N.
    pub support_force_n: Vector3<f64>,
    /// The weight support's torque on the body about the held point, base, N·m.
    pub support_torque_nm: Vector3<f64>,
    /// Where the held point was, base, m.
    pub point_in_base_m: Vector3<f64>,
}

/// A rigid body's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Pose of the object's frame in base.
    pub pose: Isometry3<f64>,
    /// Velocity of the centre of mass, base, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Angular velocity, base, rad/s.
    pub angular_velocity_rad_s: Vector3<f64>,
    /// Its mass properties.
    pub mass: MassProperties,
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

impl Body {
    /// A body at rest at `pose`.
    pub fn at_rest(pose: Isometry3<f64>, mass: MassProperties) -> Body {
        Body {
            pose,
            velocity_m_s: Vector3::zeros(),
            angular_velocity_rad_s: Vector3::zeros(),
            mass,
        }
    }

    /// Centre of mass, base, m.
    pub fn com_in_base(&self) -> Vector3<f64> {
        (self.pose * nalgebra::Point3::from(self.mass.com_in_object_m)).coords
    }

    /// Inertia about the centre of mass in base axes, kg·m².
    pub fn inertia_in_base(&self) -> Matrix3<f64> {
        let r = self.pose.rotation.to_rotation_matrix();
        r.matrix() * self.mass.inertia_kg_m2 * r.matrix().transpose()
    }

    /// Advances by `dt_s` under `force_n` at the centre of mass and `torque_nm` (base;
    /// contacts and gravity), held by `anchor`; returns what the anchor applied.
    pub fn step(
        &mut self,
        force_n: &Vector3<f64>,
        torque_nm: &Vector3<f64>,
        anchor: Option<&Anchor>,
        gravity_m_s2: f64,
        dt_s: f64,
    ) -> Option<AnchorWrench> {
        let m = self.mass.mass_kg;
        let inertia = self.inertia_in_base();
        let com = self.com_in_base();
        let mut a = Matrix6::zeros();
        a.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m));
        a.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia);
        let v0 = Vector6::new(
            self.velocity_m_s.x,
            self.velocity_m_s.y,
            self.velocity_m_s.z,
            self.angular_velocity_rad_s.x,
            self.angular_velocity_rad_s.y,
            self.angular_velocity_rad_s.z,
        );
        let weight = Vector3::new(0.0, 0.0, -m * gravity_m_s2);
        let gyroscopic = -self
            .angular_velocity_rad_s
            .cross(&(inertia * self.angular_velocity_rad_s));
        let mut f = Vector6::zeros();
        f.fixed_rows_mut::<3>(0).copy_from(&(force_n + weight));
        f.fixed_rows_mut::<3>(3)
            .copy_from(&(torque_nm + gyroscopic));
        let mut b = a * v0 + f * dt_s;
        // Linearised anchor: f(V) = f0 − G·J·V, τ(V) = τ0 − Gr·ω.
        let mut held = None;
        if let Some(anchor) = anchor {
            let point = (self.pose * nalgebra::Point3::from(anchor.point_in_object_m)).coords;
            let r = point - com;
            let mut j = nalgebra::Matrix3x6::zeros();
            j.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&Matrix3::identity());
            j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(&r)));
            let g = anchor.stiffness_n_m * dt_s + anchor.damping_n_s_m;
            let f0 = -anchor.stiffness_n_m * (point - anchor.target_point_in_base_m)
                + g * anchor.target_velocity_m_s;
            let error = (self.pose.rotation * anchor.target_rotation.inverse()).scaled_axis();
            let gr =
                anchor.rotational_stiffness_n_m_rad * dt_s + anchor.rotational_damping_n_m_s_rad;
            let tau0 = -anchor.rotational_stiffness_n_m_rad * error
                + gr * anchor.target_angular_velocity_rad_s;
            // The holder carries the weight: an upward force at the held point and the
            // torque that makes it act as if at the centre of mass.
            let support = -weight * anchor.weight_support;
            let support_torque = -r.cross(&support);
            a += j.transpose() * g * j * dt_s;
            let mut angular = a.fixed_view_mut::<3, 3>(3, 3);
            angular += gr * dt_s;
            // The support at the held point with its torque: a net force at the centre
            // of mass, no torque.
            let mut anchor_f = j.transpose() * (f0 + support);
            let mut torque_rows = anchor_f.fixed_rows_mut::<3>(3);
            torque_rows += tau0 + support_torque;
            b += anchor_f * dt_s;
            held = Some((j, g, f0, gr, tau0, support, support_torque, point));
        }
        let v = solve_6x6(&a, &b).unwrap_or(v0);
        let v = if v.iter().all(|c| c.is_finite()) {
            v
        } else {
            v0
        };
        self.velocity_m_s = v.fixed_rows::<3>(0).into_owned();
        self.angular_velocity_rad_s = v.fixed_rows::<3>(3).into_owned();
        let new_com = com + self.velocity_m_s * dt_s;
        let rotation = UnitQuaternion::from_scaled_axis(self.angular_velocity_rad_s * dt_s)
            * self.pose.rotation;
        let com_offset = rotation * self.mass.com_in_object_m;
        self.pose = Isometry3::from_parts(Translation3::from(new_com - com_offset), rotation);
        held.map(
            |(j, g, f0, gr, tau0, support, support_torque, point)| AnchorWrench {
                elastic_force_n: f0 - g * (j * v),
                elastic_torque_nm: tau0 - gr * self.angular_velocity_rad_s,
                support_force_n: support,
                support_torque_nm: support_torque,
                point_in_base_m: point,
            },
        )
    }
}

/// `a.lu().solve(b)` as nalgebra 0.35 computes it, operation for operation (so the
/// same bits, NaN and singular cases included), on fixed arrays: the generic LU was a
/// tenth of a hand-off's run time, its views, permutation sequence and bounds checks
/// more than the arithmetic. Partial pivoting on the first largest |pivot|; a zero
/// pivot column is skipped; `None` if a pivot of the upper factor is zero. The updates
/// are written as nalgebra's `axpy` writes them (`−a·x + y`) and indexed as its columns
/// are, so the correspondence can be read line by line.
#[allow(clippy::assign_op_pattern, clippy::needless_range_loop)]
fn solve_6x6(a: &Matrix6<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    const N: usize = 6;
    let mut lu = [[0.0; N]; N];
    for (r, row) in lu.iter_mut().enumerate() {
        for (c, value) in row.iter_mut().enumerate() {
            *value = a[(r, c)];
        }
    }
    let mut swaps = [(0, 0); N];
    let mut n_swaps = 0;
    for i in 0..N {
        let mut piv = i;
        let mut the_max = lu[i][i].abs();
        for (r, row) in lu.iter().enumerate().skip(i + 1) {
            let value = row[i].abs();
            if value > the_max {
                the_max = value;
                piv = r;
            }
        }
        let diag = lu[piv][i];
        if diag == 0.0 {
            continue;
        }
        if piv != i {
            swaps[n_swaps] = (i, piv);
            n_swaps += 1;
            lu.swap(i, piv);
        }
        let inv_diag = 1.0 / diag;
        for row in lu.iter_mut().skip(i + 1) {
            row[i] *= inv_diag;
        }
        for c in i + 1..N {
            let pivot = lu[i][c];
            for r in i + 1..N {
                lu[r][c] = -pivot * lu[r][i] + lu[r][c];
            }
        }
    }
    let mut x = [b[0], b[1], b[2], b[3], b[4], b[5]];
    for &(i, j) in &swaps[..n_swaps] {
        x.swap(i, j);
    }
    // Unit lower factor (nalgebra divides by the unit diagonal: exact).
    for i in 0..N - 1 {
        let coeff = x[i] / 1.0;
        for r in i + 1..N {
            x[r] = -coeff * lu[r][i] + x[r];
        }
    }
    for i in (0..N).rev() {
        let diag = lu[i][i];
        if diag == 0.0 {
            return None;
        }
        let coeff = x[i] / diag;
        x[i] = coeff;
        for r in 0..i {
            x[r] = -coeff * lu[r][i] + x[r];
        }
    }
    Some(Vector6::from(x))
}

#[cfg(test)]
mod solve_tests {
    use super::*;

    /// The fixed-array solve gives nalgebra's LU solve bit for bit, on well and badly
    /// conditioned, pivoting, singular and non-finite systems.
    #[test]
    fn the_6x6_solve_is_nalgebras_bit_for_bit() {
        let mut state = 0x1234_5678_9abc_def0_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut cases = Vec::new();
        for k in 0..400 {
            let mut a = Matrix6::from_fn(|_, _| next());
            let b = Vector6::from_fn(|_, _| next() * 10.0);
            match k % 5 {
                0 => a += Matrix6::identity() * 1e4,
                1 => a.set_row(3, &(a.row(1) * 2.0)),
                2 => a.set_column(2, &Vector6::zeros()),
                3 => a[(k % 6, (k / 6) % 6)] = f64::NAN,
                _ => {}
            }
            cases.push((a, b));
        }
        for (a, b) in cases {
            let expected = a.lu().solve(&b);
            let got = solve_6x6(&a, &b);
            match (expected, got) {
                (None, None) => {}
                (Some(e), Some(g)) => {
                    // A NaN's sign and payload are not specified (they differ between
                    // optimisation levels), so a NaN need only meet a NaN.
                    for (e, g) in e.iter().zip(g.iter()) {
                        if e.is_nan() {
                            assert!(g.is_nan(), "{a} {b}");
                        } else {
                            assert_eq!(e.to_bits(), g.to_bits(), "{a} {b}");
                        }
                    }
                }
                (e, g) => panic!("{e:?} vs {g:?} for {a}"),
            }
        }
    }
}
