//! Tactile fingertips for the integrator: a cylinder per jaw, its axis along tool x,
//! pressing the box, and where on the cylinder it touches.
//!
//! Why cylinders and not arrays glued onto the flat pads: the tactile primitives
//! (`Reorient`, `SensorSpace`) read the object's angle as φ = α/ρ, the contact
//! centroid's arc over the surface radius (§4.2.2). That is a property of a round
//! fingertip: on a flat pad a face turned about the pad's axis touches at the pad's edge
//! whatever the angle, and the centroid says only its sign. So `Tactile` fingers are the
//! §3 tactile fingertip (15.7 mm outer radius, the same
//! [`TactileArrayConfig`](crate::sensors::tactile::TactileArrayConfig) as the planar
//! hand's, its 8×8 array physics unchanged), mounted where the pads were, so that the
//! same task file reads the same percepts on the integrator as on the Zebra-Zero and the
//! planar hand. The jaws stay kinematic and the contact a penalty on the overlap, as
//! with the pads.
//!
//! # The contact
//!
//! In the box's frame the cylinder (centre `c`, unit axis `a`, radius ρ, half-length
//! `h`) projects onto box axis k over `c_k ± r_k`, `r_k = ρ·√(1 − a_k²) + h·|a_k|`; the
//! overlap along k is `H_k + r_k − |c_k|` (H the box's half extents) and the contact is
//! on the face of least overlap (a separating-axis test over the box's face normals,
//! which is what matters for fingertips pressing a box's sides). On that face, outward
//! normal `n`, the cylinder's line nearest the face is `L(t) = c − ρ·û + t·a` with
//! `û = (n − (n·a)a)/|n − (n·a)a|`, and its depth below the face is
//! `d(t) = H − n·L(t)`: a face parallel to the axis makes a line contact along the whole
//! tip (clipped to the face), a tilted one a shorter line at the deeper end. The load is
//! the penalty on the deepest point; the array sees a flat face's line contact of the
//! clipped length, centred on it, at the angle θ of −û in the fingertip's frame.
//!
//! Fingertip frames as on the Zebra-Zero (`plants/src/zebra/mod.rs`): z along tool x,
//! x the outward normal at θ = 0 (pointing at the other finger), y = z × x. A box face
//! turned by φ about tool x relative to the tool is touched at θ = φ by both fingers.

use nalgebra::{Isometry3, Point3, Vector3};

/// Shortest line contact the array is shown, m: a tip meeting a box's edge or corner
/// touches over a patch of about the rubber's depth, not a mathematical point.
const MIN_LINE_M: f64 = 0.001;

/// A cylindrical fingertip: its radius and half its length along tool x, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipShape {
    /// Outer radius (the contact surface), m.
    pub radius_m: f64,
    /// Half the length along its axis (tool x), m.
    pub half_length_m: f64,
}

/// Where on the fingertip a contact is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipLocation {
    /// Angle θ of the contact line from the fingertip's θ = 0 line, rad.
    pub angle_rad: f64,
    /// Centre of the contact line along the fingertip axis (tool x), m.
    pub axial_m: f64,
    /// Length of the contact line along the axis, m.
    pub length_m: f64,
}

/// One fingertip's contact with the box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipContact {
    /// Overlap depth at the deepest point, m (≥ 0).
    pub penetration_m: f64,
    /// Unit normal in the base frame along which the fingertip pushes the box.
    pub normal_in_base: Vector3<f64>,
    /// Centre of the contact line, base frame, m.
    pub point_in_base: Point3<f64>,
    /// Where it is on the fingertip.
    pub location: TipLocation,
}

impl TipShape {
    /// Pose of finger `finger`'s cylinder centre in the tool frame at jaw opening
    /// `opening_m` (the opening is the gap between the two contact surfaces).
    pub fn tip_in_tool(&self, finger: usize, opening_m: f64) -> Isometry3<f64> {
        let side = if finger == 0 { 1.0 } else { -1.0 };
        Isometry3::translation(0.0, side * (0.5 * opening_m + self.radius_m), 0.0)
    }

    /// Finger `finger`'s contact with a box of half extents `half_m` at `box_in_base`,
    /// the tool at `tool_in_base` with the jaws `opening_m` apart (see the module docs).
    pub fn contact(
        &self,
        finger: usize,
        tool_in_base: &Isometry3<f64>,
        opening_m: f64,
        half_m: &Vector3<f64>,
        box_in_base: &Isometry3<f64>,
    ) -> Option<TipContact> {
        let tip_in_base = tool_in_base * self.tip_in_tool(finger, opening_m);
        let tip_in_box = box_in_base.inv_mul(&tip_in_base);
        let c = tip_in_box.translation.vector;
        let a = tip_in_box.rotation * Vector3::x();
        let (rho, h) = (self.radius_m, self.half_length_m);
        // The box axis of least overlap.
        let (k, overlap_m) = (0..3)
            .map(|k| {
                let r = rho * (1.0 - a[k] * a[k]).max(0.0).sqrt() + h * a[k].abs();
                (k, half_m[k] + r - c[k].abs())
            })
            .min_by(|x, y| x.1.total_cmp(&y.1))?;
        // Separated (or a non-finite pose): no contact.
        if overlap_m.is_nan() || overlap_m < 0.0 {
            return None;
        }
        let n = Vector3::ith(k, if c[k] >= 0.0 { 1.0 } else { -1.0 });
        let radial = n - a * n.dot(&a);
        let u = radial.try_normalize(1e-12).unwrap_or_else(Vector3::zeros);
        let base = c - u * rho;
        // The stretch of the line below the face and within it.
        let (mut t0, mut t1) = (-h, h);
        let slope = n.dot(&a);
        let depth_at_centre = half_m[k] - n.dot(&base);
        if slope.abs() > 1e-12 {
            // d(t) = depth_at_centre − t·slope > 0.
            let t_zero = depth_at_centre / slope;
            if slope > 0.0 {
                t1 = t1.min(t_zero);
            } else {
                t0 = t0.max(t_zero);
            }
        }
        for j in (0..3).filter(|&j| j != k) {
            if a[j].abs() > 1e-12 {
                let (lo, hi) = ((-half_m[j] - base[j]) / a[j], (half_m[j] - base[j]) / a[j]);
                t0 = t0.max(lo.min(hi));
                t1 = t1.min(lo.max(hi));
            }
        }
        let deepest_t = -h * slope.signum();
        let (mid_t, length_m) = if t1 > t0 {
            (0.5 * (t0 + t1), (t1 - t0).max(MIN_LINE_M))
        } else {
            (deepest_t, MIN_LINE_M)
        };
        let point_in_box = base + a * mid_t;
        // θ of the contact direction −û in the fingertip's frame (tool coordinates).
        let to_contact_in_tool = tip_in_base.rotation.inverse() * (box_in_base.rotation * (-u));
        let x_tip = if finger == 0 {
            -Vector3::y()
        } else {
            Vector3::y()
        };
        let y_tip = Vector3::x().cross(&x_tip);
        let angle_rad = to_contact_in_tool
            .dot(&y_tip)
            .atan2(to_contact_in_tool.dot(&x_tip));
        Some(TipContact {
            penetration_m: overlap_m,
            normal_in_base: box_in_base.rotation * (-n),
            point_in_base: box_in_base * Point3::from(point_in_box),
            location: TipLocation {
                angle_rad,
                axial_m: mid_t,
                length_m,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::UnitQuaternion;

    const TIP: TipShape = TipShape {
        radius_m: 0.0157,
        half_length_m: 0.01,
    };
    const HALF: Vector3<f64> = Vector3::new(0.02, 0.02, 0.025);

    /// The integrator's default tool (pointing down, its x along base x) at the box's
    /// centre, turned `roll` about its own x.
    fn tool(roll: f64) -> Isometry3<f64> {
        let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        Isometry3::from_parts(
            Vector3::new(0.0, 0.0, 0.025).into(),
            down * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll),
        )
    }

    fn box_pose() -> Isometry3<f64> {
        Isometry3::translation(0.0, 0.0, 0.025)
    }

    #[test]
    fn square_jaws_touch_both_faces_along_the_whole_tip_at_theta_zero() {
        // 0.039 m between the contact surfaces on a 0.040 m box: 0.5 mm each side.
        for finger in 0..2 {
            let c = TIP
                .contact(finger, &tool(0.0), 0.039, &HALF, &box_pose())
                .unwrap();
            assert_relative_eq!(c.penetration_m, 0.0005, epsilon = 1e-12);
            assert_relative_eq!(c.location.angle_rad, 0.0, epsilon = 1e-12);
            assert_relative_eq!(c.location.axial_m, 0.0, epsilon = 1e-12);
            assert_relative_eq!(c.location.length_m, 0.02, epsilon = 1e-12);
            // Finger 0 sits on the tool's +y, which is base −y: it pushes along +y.
            let push = if finger == 0 { 1.0 } else { -1.0 };
            assert_relative_eq!(c.normal_in_base, Vector3::y() * push, epsilon = 1e-12);
        }
        assert_eq!(TIP.contact(0, &tool(0.0), 0.041, &HALF, &box_pose()), None);
    }

    #[test]
    fn a_face_turned_by_phi_about_tool_x_is_touched_at_theta_phi_by_both_fingers() {
        // Turning the tool by −φ about its x leaves the box at +φ relative to it.
        let phi = 0.08;
        for finger in 0..2 {
            let c = TIP
                .contact(finger, &tool(-phi), 0.035, &HALF, &box_pose())
                .unwrap();
            assert_relative_eq!(c.location.angle_rad, phi, epsilon = 1e-9);
        }
    }

    #[test]
    fn a_tip_tilted_off_the_face_touches_at_its_deeper_end() {
        // Tool yawed about its approach axis (base z): the tip's axis crosses the face.
        let yawed = Isometry3::from_parts(
            Vector3::new(0.0, 0.0, 0.025).into(),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.05) * tool(0.0).rotation,
        );
        let c = TIP.contact(0, &yawed, 0.0395, &HALF, &box_pose()).unwrap();
        assert!(
            c.location.length_m < 0.02 && c.location.axial_m.abs() > 0.001,
            "{c:?}"
        );
        assert_relative_eq!(c.location.angle_rad, 0.0, epsilon = 1e-9);
    }
}
