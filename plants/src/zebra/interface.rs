//! What the arm, the world and the cameras of the Zebra-Zero exchange each physics step:
//! the fingertips' true motion from the arm to the world, the load the world puts on
//! each fingertip back, and the bodies that can hide a tracked feature from a camera.
//! All in the base frame, SI units.

use nalgebra::{Isometry3, Point3, Vector3};

use crate::sensors::tactile::ContactShape;

/// A fingertip's true pose and velocity (see the fingertip frame in [`super`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FingertipPose {
    /// Pose of the fingertip frame in the base frame.
    pub tip_in_base: Isometry3<f64>,
    /// Velocity of the fingertip frame's origin, base frame, m/s.
    pub linear_velocity_m_s: Vector3<f64>,
    /// Angular velocity of the fingertip, base frame, rad/s.
    pub angular_velocity_rad_s: Vector3<f64>,
}

/// One contact between a fingertip and an object, in the fingertip's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipContact {
    /// Angle θ of the contact centre about the cylinder axis from the θ = 0 line,
    /// positive towards fingertip +y, rad.
    pub angle_rad: f64,
    /// Position of the contact centre along the cylinder axis from the fingertip's
    /// middle, m.
    pub axial_m: f64,
    /// Normal force pressing on the fingertip, N (≥ 0).
    pub normal_force_n: f64,
    /// Shear force on the fingertip along increasing θ, N.
    pub shear_arc_n: f64,
    /// Shear force on the fingertip along the cylinder axis, N.
    pub shear_axial_n: f64,
    /// How the object's surface meets the fingertip (for the tactile array's patch).
    pub shape: ContactShape,
    /// Whether the contact slides this step.
    pub slipping: bool,
}

/// What the world puts on one fingertip this step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TipLoad {
    /// Net force on the fingertip from everything it touches, base frame, N.
    pub force_on_tip_n: Vector3<f64>,
    /// Net torque on the fingertip about its frame's origin, base frame, N·m.
    pub torque_on_tip_nm: Vector3<f64>,
    /// The contact with the object, if any.
    pub contact: Option<TipContact>,
}

/// A body that can stand between a camera and a feature: a box or a capsule, enough
/// for a gripper's fingers and palm, a human hand, and an object's own bulk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OccluderShape {
    /// A box with these half extents along its own axes, m.
    Cuboid {
        /// Half extents, m.
        half_extents_m: Vector3<f64>,
    },
    /// A capsule along its own z axis: half the length of its segment, and its radius, m.
    Capsule {
        /// Half the segment's length, m.
        half_height_m: f64,
        /// Radius, m.
        radius_m: f64,
    },
}

/// An occluding body placed in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Occluder {
    /// Its shape.
    pub shape: OccluderShape,
    /// Its pose in the base frame.
    pub pose_in_base: Isometry3<f64>,
}

/// Most occluding bodies one scene has (gripper and wrist, a human hand, the object):
/// the plant keeps them in a fixed array so the tick allocates nothing.
pub const MAX_OCCLUDERS: usize = 8;

/// The occluders of one instant, in a fixed buffer.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Occluders {
    len: usize,
    items: [Option<Occluder>; MAX_OCCLUDERS],
}

impl Occluders {
    /// No occluders.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one; beyond [`MAX_OCCLUDERS`] it is dropped (the scene builder is checked
    /// never to need more).
    pub fn push(&mut self, occluder: Occluder) {
        if self.len < MAX_OCCLUDERS {
            self.items[self.len] = Some(occluder);
            self.len += 1;
        }
    }

    /// Removes them all.
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// The occluders held.
    pub fn iter(&self) -> impl Iterator<Item = &Occluder> {
        self.items[..self.len].iter().flatten()
    }
}

/// Where the object's tracked features truly are, base frame (`None`: the object has
/// no such feature).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ObjectFeatures {
    /// The point to grasp.
    pub grasp_point: Option<Point3<f64>>,
    /// The two ends of a straight edge.
    pub edge: Option<[Point3<f64>; 2]>,
}
