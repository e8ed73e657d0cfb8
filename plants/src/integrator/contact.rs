//! Pad–box contact: the two finger pads as cuboids in the tool frame, and their overlap
//! with the box from parry's cuboid–cuboid separating-axis queries.
//!
//! The box is rigid and so are the jaws, which are position-controlled through the
//! integrated opening; their contact is a stiff penalty (`f = k·δ + c·δ̇`, see
//! [`super::IntegratorConfig::contact_stiffness_n_per_m`]) on the overlap depth δ. The
//! model holds while δ stays well below the pad thickness and the depth the pads reach
//! down the box's side: beyond that parry's least-penetration axis turns away from the
//! jaw axis, as a real finger would slide off.

use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use parry3d_f64::query::sat;
use parry3d_f64::shape::Cuboid;

use deft_framework::N_FINGERS;

use super::config::IntegratorConfig;
use super::tips::{TipLocation, TipShape};
use crate::geometry::{point3_from_parry, pose3_to_parry, vec3_from_parry, vec3_to_parry};

/// Where one pad overlaps the box (or touches it: a contact of zero depth).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadContact {
    /// Overlap depth, m (≥ 0; 0 is touching without force).
    pub penetration_m: f64,
    /// Unit contact normal in the base frame, pointing from the pad into the box: the
    /// direction in which the pad pushes the box.
    pub normal_in_base: Vector3<f64>,
    /// Centre of the overlap region in the base frame, taken as where the contact force
    /// acts: for a pad face pressed flat on a box face it is the centre of pressure.
    pub point_in_base: Point3<f64>,
    /// Where on the fingertip it touches, for tactile fingertips (`None` on flat pads).
    pub location: Option<TipLocation>,
}

/// The two finger pads, which sit on the jaws: finger 0's inner face at tool
/// y = +opening/2, finger 1's at −opening/2, both centred on the tool x and z axes; or,
/// with tactile fingertips, a cylinder each whose contact surface is where the pad's
/// inner face was (see [`super::tips`]).
#[derive(Clone, Copy, Debug)]
pub struct Pads {
    shape: Cuboid,
    tips: Option<TipShape>,
}

impl Pads {
    /// Pads of the given size (tool x, thickness along tool y, tool z), m.
    pub fn new(size_m: &Vector3<f64>) -> Self {
        Pads {
            shape: Cuboid::new(vec3_to_parry(&(size_m * 0.5))),
            tips: None,
        }
    }

    /// The fingers of `config`: its pads, or cylindrical tactile fingertips of the
    /// array's outer radius and the pads' length along tool x.
    pub fn of(config: &IntegratorConfig) -> Self {
        Pads {
            tips: config.tactile_tips.as_ref().map(|array| TipShape {
                radius_m: array.outer_radius_m(),
                half_length_m: 0.5 * config.pad_size_m.x,
            }),
            ..Pads::new(&config.pad_size_m)
        }
    }

    /// The tactile fingertips' shape, if the fingers are tactile.
    pub fn tips(&self) -> Option<&TipShape> {
        self.tips.as_ref()
    }

    /// Pose of pad `finger`'s centre in the tool frame at jaw opening `opening_m`.
    pub fn pad_in_tool(&self, finger: usize, opening_m: f64) -> Isometry3<f64> {
        let side = if finger == 0 { 1.0 } else { -1.0 };
        let y = side * (0.5 * opening_m + self.shape.half_extents.y);
        Translation3::new(0.0, y, 0.0).into()
    }

    /// Each pad's contact with a box of half extents `box_shape` at `box_in_base`, with
    /// the tool at `tool_in_base` and the jaws `opening_m` apart.
    pub fn contacts(
        &self,
        tool_in_base: &Isometry3<f64>,
        opening_m: f64,
        box_shape: &Cuboid,
        box_in_base: &Isometry3<f64>,
    ) -> [Option<PadContact>; N_FINGERS] {
        if let Some(tips) = &self.tips {
            let half_m = vec3_from_parry(box_shape.half_extents);
            return std::array::from_fn(|finger| {
                let c = tips.contact(finger, tool_in_base, opening_m, &half_m, box_in_base)?;
                Some(PadContact {
                    penetration_m: c.penetration_m,
                    normal_in_base: c.normal_in_base,
                    point_in_base: c.point_in_base,
                    location: Some(c.location),
                })
            });
        }
        std::array::from_fn(|finger| {
            let pad_in_base = tool_in_base * self.pad_in_tool(finger, opening_m);
            cuboid_contact(&self.shape, &pad_in_base, box_shape, box_in_base)
        })
    }
}

/// Contact of cuboid `pad` at `pad_in_base` with cuboid `object` at `object_in_base`.
///
/// The depth and normal come from parry's separating-axis tests (the face normals of
/// both cuboids and their edge–edge axes): the axis of largest separation is the axis
/// of least penetration. parry's own `contact_cuboid_cuboid` is not used because it
/// projects a support *corner* of one cuboid onto the other, which misses entirely when
/// a small pad presses the middle of a large face (it reports no contact); the generic
/// `query::contact` goes through EPA, which allocates, and this runs every physics step.
fn cuboid_contact(
    pad: &Cuboid,
    pad_in_base: &Isometry3<f64>,
    object: &Cuboid,
    object_in_base: &Isometry3<f64>,
) -> Option<PadContact> {
    let object_in_pad = pose3_to_parry(&pad_in_base.inv_mul(object_in_base));
    let pad_in_object = object_in_pad.inverse();
    // Each axis comes oriented from the first cuboid towards the second.
    let pad_faces =
        sat::cuboid_cuboid_find_local_separating_normal_oneway(pad, object, &object_in_pad);
    let (sep, n) =
        sat::cuboid_cuboid_find_local_separating_normal_oneway(object, pad, &pad_in_object);
    let object_faces = (sep, -(object_in_pad.rotation * n));
    let edges = sat::cuboid_cuboid_find_local_separating_edge_twoway(pad, object, &object_in_pad);
    // Faces win ties: an aligned pad's edge axes repeat its face normals.
    let mut best = pad_faces;
    for candidate in [object_faces, edges] {
        if candidate.0 > best.0 {
            best = candidate;
        }
    }
    let (separation_m, normal_in_pad) = best;
    if separation_m > 0.0 {
        return None;
    }
    let overlap = pad
        .aabb(&pad_in_object)
        .intersection(&object.local_aabb())?;
    Some(PadContact {
        penetration_m: -separation_m,
        normal_in_base: pad_in_base.rotation * vec3_from_parry(normal_in_pad),
        point_in_base: object_in_base * point3_from_parry(overlap.center()),
        location: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn pads_overlapping_a_centred_box_push_it_inwards_along_the_jaw_axis() {
        let pads = Pads::new(&Vector3::new(0.02, 0.01, 0.02));
        let box_shape = Cuboid::new(vec3_to_parry(&Vector3::new(0.02, 0.02, 0.025)));
        let tool = Isometry3::translation(0.0, 0.0, 0.025);
        let object = Isometry3::translation(0.0, 0.0, 0.025);
        // 0.039 m opening on a 0.040 m box: 0.5 mm overlap each side.
        let [c0, c1] = pads
            .contacts(&tool, 0.039, &box_shape, &object)
            .map(Option::unwrap);
        assert_relative_eq!(c0.penetration_m, 0.0005, epsilon = 1e-12);
        assert_relative_eq!(c1.penetration_m, 0.0005, epsilon = 1e-12);
        assert_relative_eq!(c0.normal_in_base, -Vector3::y(), epsilon = 1e-12);
        assert_relative_eq!(c1.normal_in_base, Vector3::y(), epsilon = 1e-12);
        // Centre of the overlap: half a penetration inside the box's face.
        assert_relative_eq!(
            c0.point_in_base,
            Point3::new(0.0, 0.01975, 0.025),
            epsilon = 1e-12
        );
    }

    #[test]
    fn open_jaws_do_not_touch() {
        let pads = Pads::new(&Vector3::new(0.02, 0.01, 0.02));
        let box_shape = Cuboid::new(vec3_to_parry(&Vector3::new(0.02, 0.02, 0.025)));
        let pose = Isometry3::translation(0.0, 0.0, 0.025);
        assert_eq!(pads.contacts(&pose, 0.041, &box_shape, &pose), [None, None]);
    }

    #[test]
    fn a_slightly_turned_pad_still_pushes_along_its_jaw_axis() {
        let pads = Pads::new(&Vector3::new(0.02, 0.01, 0.02));
        let box_shape = Cuboid::new(vec3_to_parry(&Vector3::new(0.02, 0.02, 0.025)));
        let object = Isometry3::new(Vector3::new(0.1, 0.2, 0.025), Vector3::z() * 0.7);
        // Tool yawed 0.02 rad off the box, jaws 0.5 mm inside each face at the centre.
        let tool = Isometry3::new(Vector3::new(0.1, 0.2, 0.025), Vector3::z() * 0.72);
        let [c0, c1] = pads
            .contacts(&tool, 0.039, &box_shape, &object)
            .map(Option::unwrap);
        // The pad's inner face (0.0195 m from the tool axis, 0.02 m wide) turned by θ: its
        // deepest corner reaches 0.0195·cos θ − 0.01·sin θ from the box centre.
        let theta = 0.02f64;
        let deepest = 0.02 - (0.0195 * theta.cos() - 0.01 * theta.sin());
        assert_relative_eq!(c0.penetration_m, deepest, max_relative = 1e-9);
        assert_relative_eq!(c1.penetration_m, c0.penetration_m, max_relative = 1e-9);
        assert_relative_eq!(c0.normal_in_base, -(c1.normal_in_base), epsilon = 1e-12);
        // The normal is the box's face normal (the box face is the separating face).
        let box_y = object.rotation * Vector3::y();
        assert_relative_eq!(c0.normal_in_base, -box_y, epsilon = 1e-9);
    }
}
