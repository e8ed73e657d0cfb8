//! What a task asks the plant for: a tool-frame velocity over the command space and a
//! control mode. The framework owns the vocabulary of modes, so a primitive can ask for
//! a mode without knowing which plant will carry it out; each plant declares which modes
//! it supports.

use nalgebra::{SVector, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::axes::{AxisSet, N_AXES};

/// A vector over the command space `vx vy vz wx wy wz grip` (see [`crate::Axis`]).
pub type AxisVector = SVector<f64, N_AXES>;

/// The kinds of control mode, without their parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename = "mode")]
pub enum ModeKind {
    /// Tool-frame velocity control.
    Velocity,
    /// The Zebra-Zero's built-in force-float mode (§4.3.2).
    ForceFloat,
    /// Cartesian object stiffness control (§5.2).
    ObjectStiffness,
}

crate::form_value!(ModeKind => "Velocity | ForceFloat | ObjectStiffness");

impl ModeKind {
    /// Every mode kind.
    pub const ALL: [ModeKind; 3] = [
        ModeKind::Velocity,
        ModeKind::ForceFloat,
        ModeKind::ObjectStiffness,
    ];

    /// The name used in files and traces.
    pub const fn name(self) -> &'static str {
        match self {
            ModeKind::Velocity => "Velocity",
            ModeKind::ForceFloat => "ForceFloat",
            ModeKind::ObjectStiffness => "ObjectStiffness",
        }
    }
}

/// A set of mode kinds (what a plant supports).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ModeSet(u8);

impl ModeSet {
    /// No modes.
    pub const EMPTY: ModeSet = ModeSet(0);
    /// Only velocity control.
    pub const VELOCITY: ModeSet = ModeSet(1);

    /// Union of two sets.
    pub const fn union(self, other: ModeSet) -> ModeSet {
        ModeSet(self.0 | other.0)
    }

    /// Kinds of `self` not in `other`.
    pub const fn difference(self, other: ModeSet) -> ModeSet {
        ModeSet(self.0 & !other.0)
    }

    /// The set holding the given kinds.
    pub fn of(kinds: &[ModeKind]) -> ModeSet {
        ModeSet(kinds.iter().fold(0, |m, &k| m | 1 << k as u8))
    }

    /// Whether `kind` is in the set.
    pub const fn contains(self, kind: ModeKind) -> bool {
        self.0 & (1 << kind as u8) != 0
    }

    /// The kinds in the set.
    pub fn iter(self) -> impl Iterator<Item = ModeKind> {
        ModeKind::ALL.into_iter().filter(move |&k| self.contains(k))
    }
}

/// Where the fingers hold the object, as the object-stiffness controller believes (§5.2,
/// §5.4): a parallel-sided object touched by each fingertip at a contact angle on the
/// tip. The task supplies it, so a wrong model gives the real kinematic errors of §5.4.3.
///
/// The angle is θ of [`crate::ContactPoint`]: measured on the fingertip from its θ = 0
/// line (the line pointing at the other finger), positive towards +θ. With the planar
/// hand's conventions a parallel-sided object at yaw ξ is touched at θ = ξ by both
/// fingers, so the controller estimates the object's yaw as the mean of the two angles
/// and its origin as the midpoint of the two contact points. `[0, 0]` is what a hand
/// without touch must assume (the thesis's ξ = φ = 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GraspModel {
    /// Per finger, the contact's angle θ on the fingertip, rad.
    pub contact_angle_rad: [f64; 2],
}

/// Parameters of Cartesian object stiffness control (§5.2, eq 5.1–5.5), planar.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectStiffness {
    /// Stiffness `kx` (N/m), `ky` (N/m), `kθ` (N·m/rad) about the centre of compliance.
    pub stiffness: Vector3<f64>,
    /// Damping `bx` (N·s/m), `by` (N·s/m), `bθ` (N·m·s/rad).
    pub damping: Vector3<f64>,
    /// Centre of compliance in the object frame (origin midway between the contacts,
    /// x along the object's sides, y towards finger 0), m.
    pub centre_of_compliance_m: Vector2<f64>,
    /// Internal (squeeze) force between the fingers, N.
    pub grasp_force_n: f64,
    /// Weight of the grasped object, N (≥ 0): the controller adds this force, upwards
    /// (against gravity), to the net force it asks of the fingers, so the object does not
    /// sag by weight/stiffness. 0 when the task does not know the object (or the hand
    /// works in the horizontal plane).
    pub object_weight_n: f64,
    /// The grasp model the controller uses.
    pub grasp_model: GraspModel,
}

/// A control mode with its parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum ControlMode {
    /// The command velocity is a tool-frame velocity set-point.
    #[default]
    Velocity,
    /// Servo the wrist wrench to zero on `axes` (the arm floats with the applied force);
    /// the other axes stay velocity controlled.
    ForceFloat {
        /// The axes that float.
        axes: AxisSet,
    },
    /// The command velocity moves the object set-point, held by a Cartesian stiffness.
    ObjectStiffness(ObjectStiffness),
}

impl ControlMode {
    /// The kind of this mode.
    pub const fn kind(&self) -> ModeKind {
        match self {
            ControlMode::Velocity => ModeKind::Velocity,
            ControlMode::ForceFloat { .. } => ModeKind::ForceFloat,
            ControlMode::ObjectStiffness(_) => ModeKind::ObjectStiffness,
        }
    }
}

impl Serialize for AxisSet {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.names())
    }
}

impl<'de> Deserialize<'de> for AxisSet {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(AxisSet::of(&Vec::<crate::axes::Axis>::deserialize(d)?))
    }
}

/// What the task asks the plant to do until the next control tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Tool-frame velocity and grip rate; axes the plant does not actuate are zero.
    pub velocity: AxisVector,
    /// How the plant interprets the command.
    pub mode: ControlMode,
}
