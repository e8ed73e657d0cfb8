//! Foxglove's well-known message types that the trace uses — `foxglove.PoseInFrame` and
//! `foxglove.FrameTransforms` with their parts — and their JSON Schemas, written after
//! Foxglove's published definitions so that Foxglove's 3D panel shows the poses.

use nalgebra::{Isometry3, UnitQuaternion, Vector3 as NVector3};
use serde::Serialize;
use serde_json::{Value, json};

use deft_framework::time::{NANOS_PER_SECOND, Nanos};

/// The frame every pose in the trace is given in: the plant's base frame.
pub const BASE_FRAME: &str = "base";
/// The tool frame's name in `/tf` (midway between the fingertips).
pub const TOOL_FRAME: &str = "tool";
/// The manipulated object's true frame's name in `/tf`.
pub const OBJECT_FRAME: &str = "object";

/// Foxglove's `time`: simulated time split into whole seconds and nanoseconds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: u64,
    /// Nanoseconds past `sec` (0 – 999 999 999).
    pub nsec: u32,
}

impl Time {
    /// `time_ns` of simulated time.
    pub fn from_nanos(time_ns: Nanos) -> Time {
        Time {
            sec: time_ns / NANOS_PER_SECOND,
            // The remainder is below 10⁹, so it fits.
            nsec: (time_ns % NANOS_PER_SECOND) as u32,
        }
    }
}

/// `foxglove.Vector3`: a point or a vector.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Vector3 {
    /// x component.
    pub x: f64,
    /// y component.
    pub y: f64,
    /// z component.
    pub z: f64,
}

impl From<NVector3<f64>> for Vector3 {
    fn from(v: NVector3<f64>) -> Self {
        Vector3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

/// `foxglove.Quaternion`: an orientation as a unit quaternion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Quaternion {
    /// x (i) component.
    pub x: f64,
    /// y (j) component.
    pub y: f64,
    /// z (k) component.
    pub z: f64,
    /// w (real) component.
    pub w: f64,
}

impl From<UnitQuaternion<f64>> for Quaternion {
    fn from(q: UnitQuaternion<f64>) -> Self {
        Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }
    }
}

/// `foxglove.Pose`: a position and an orientation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pose {
    /// Position, m.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

impl From<Isometry3<f64>> for Pose {
    fn from(pose: Isometry3<f64>) -> Self {
        Pose {
            position: pose.translation.vector.into(),
            orientation: pose.rotation.into(),
        }
    }
}

/// `foxglove.PoseInFrame`: a timestamped pose in a named frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PoseInFrame {
    /// When the pose held.
    pub timestamp: Time,
    /// The frame the pose is given in.
    pub frame_id: &'static str,
    /// The pose.
    pub pose: Pose,
}

/// `foxglove.FrameTransform`: the pose of a child frame in its parent frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameTransform {
    /// When the transform held.
    pub timestamp: Time,
    /// The parent frame.
    pub parent_frame_id: &'static str,
    /// The child frame.
    pub child_frame_id: &'static str,
    /// The child frame's origin in the parent frame, m.
    pub translation: Vector3,
    /// The child frame's orientation in the parent frame.
    pub rotation: Quaternion,
}

impl FrameTransform {
    /// The transform placing `child` at `pose` in `parent`.
    pub fn new(
        time_ns: Nanos,
        parent: &'static str,
        child: &'static str,
        pose: Isometry3<f64>,
    ) -> Self {
        let Pose {
            position,
            orientation,
        } = pose.into();
        FrameTransform {
            timestamp: Time::from_nanos(time_ns),
            parent_frame_id: parent,
            child_frame_id: child,
            translation: position,
            rotation: orientation,
        }
    }
}

/// `foxglove.FrameTransforms`: several transforms at once.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameTransforms {
    /// The transforms.
    pub transforms: Vec<FrameTransform>,
}

/// JSON Schema of `foxglove.Time` with the given description.
pub fn time_schema(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "time",
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        },
        "description": description
    })
}

/// JSON Schema of `foxglove.Vector3` with the given description and unit of each
/// component.
pub fn vector3_schema(description: &str, unit: &str) -> Value {
    let component =
        |axis: &str| json!({"type": "number", "description": format!("{axis} component, {unit}")});
    json!({
        "title": "foxglove.Vector3",
        "description": description,
        "type": "object",
        "properties": {"x": component("x"), "y": component("y"), "z": component("z")}
    })
}

/// JSON Schema of `foxglove.Quaternion` with the given description.
pub fn quaternion_schema(description: &str) -> Value {
    json!({
        "title": "foxglove.Quaternion",
        "description": description,
        "type": "object",
        "properties": {
            "x": {"type": "number", "description": "x value"},
            "y": {"type": "number", "description": "y value"},
            "z": {"type": "number", "description": "z value"},
            "w": {"type": "number", "description": "w value"}
        }
    })
}

/// JSON Schema of `foxglove.Pose` with the given description.
pub fn pose_schema(description: &str) -> Value {
    json!({
        "title": "foxglove.Pose",
        "description": description,
        "type": "object",
        "properties": {
            "position": vector3_schema("Point denoting position in 3D space", "m"),
            "orientation": quaternion_schema("Quaternion denoting orientation in 3D space")
        }
    })
}

/// JSON Schema of `foxglove.PoseInFrame`.
pub fn pose_in_frame_schema() -> Value {
    json!({
        "title": "foxglove.PoseInFrame",
        "description": "A timestamped pose for an object or reference frame in 3D space",
        "type": "object",
        "properties": {
            "timestamp": time_schema("Timestamp of pose (simulated time)"),
            "frame_id": {"type": "string", "description": "Frame of reference for pose position and orientation"},
            "pose": pose_schema("Pose in 3D space")
        }
    })
}

/// JSON Schema of `foxglove.FrameTransforms`.
pub fn frame_transforms_schema() -> Value {
    json!({
        "title": "foxglove.FrameTransforms",
        "description": "An array of FrameTransform messages",
        "type": "object",
        "properties": {
            "transforms": {
                "type": "array",
                "items": {
                    "title": "foxglove.FrameTransform",
                    "description": "A transform between two reference frames in 3D space",
                    "type": "object",
                    "properties": {
                        "timestamp": time_schema("Timestamp of transform (simulated time)"),
                        "parent_frame_id": {"type": "string", "description": "Name of the parent frame"},
                        "child_frame_id": {"type": "string", "description": "Name of the child frame"},
                        "translation": vector3_schema("Translation component of the transform", "m"),
                        "rotation": quaternion_schema("Rotation component of the transform")
                    }
                },
                "description": "Array of transforms"
            }
        }
    })
}
