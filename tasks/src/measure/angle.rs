//! The gripper's orientation with respect to an object (Fig 4.4), from the truth: read by
//! the `FinalToolToObjectAngle` metric and fitted by the orientation calibration.

use deft_framework::GroundTruth;

/// Which axis of an object's frame is the normal of the faces a gripper takes it by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename = "face normal")]
pub enum FaceNormal {
    /// The object's y axis (the plate's handle, the rod).
    Y,
    /// The object's z axis (the floppy disk, whose frame has x along its grasped edge
    /// and y into the disk).
    Z,
}

deft_framework::form_value!(FaceNormal => "Y | Z");

impl FaceNormal {
    /// The axis, object frame.
    fn in_object(self) -> nalgebra::Vector3<f64> {
        match self {
            FaceNormal::Y => nalgebra::Vector3::y(),
            FaceNormal::Z => nalgebra::Vector3::z(),
        }
    }
}

/// The gripper's orientation with respect to the object, degrees (see
/// [`crate::spec::MetricSpec::FinalToolToObjectAngle`]); NaN without a tool or an object
/// pose.
pub fn tool_to_object_angle_deg(truth: &GroundTruth) -> f64 {
    tool_to_faces_angle_deg(truth, FaceNormal::Y)
}

/// The gripper's orientation with respect to the object whose faces have the normal
/// `normal`, degrees: the turn about the tool's x that takes that normal onto the jaw
/// axis, folded into ±90°; NaN without a tool or an object pose.
pub fn tool_to_faces_angle_deg(truth: &GroundTruth, normal: FaceNormal) -> f64 {
    let (Some(tool), Some(object)) = (truth.tool_pose_in_base, truth.object_pose_in_base) else {
        return f64::NAN;
    };
    // The object's face normal in the tool frame, seen along the tool's x axis: its
    // angle from the jaw axis is the turn from the jaw axis to the normal, so the turn
    // that takes the normal onto the jaw axis is minus it.
    let normal_in_tool = tool.rotation.inverse() * (object.rotation * normal.in_object());
    let angle = -normal_in_tool.z.atan2(normal_in_tool.y).to_degrees();
    // y and −y are the same pair of faces.
    if angle > 90.0 {
        angle - 180.0
    } else if angle < -90.0 {
        angle + 180.0
    } else {
        angle
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry3, UnitQuaternion, Vector3};

    fn truth(tool: UnitQuaternion<f64>, object: UnitQuaternion<f64>) -> GroundTruth {
        GroundTruth {
            tool_pose_in_base: Some(Isometry3::from_parts(Vector3::zeros().into(), tool)),
            object_pose_in_base: Some(Isometry3::from_parts(Vector3::x().into(), object)),
            ..GroundTruth::default()
        }
    }

    #[test]
    fn the_tool_to_object_angle_is_the_turn_about_the_tools_x_folded_to_90_degrees() {
        let about_x =
            |deg: f64| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), deg.to_radians());
        let id = UnitQuaternion::identity();
        let angle = |tool, object| tool_to_object_angle_deg(&truth(tool, object));
        assert!(angle(id, id).abs() < 1e-12);
        // The gripper with respect to the object: an object turned +10° about the
        // tool's x leaves the gripper at −10° to it.
        assert!((angle(id, about_x(10.0)) + 10.0).abs() < 1e-9);
        assert!((angle(about_x(-4.0), about_x(6.0)) + 10.0).abs() < 1e-9);
        assert!((angle(about_x(3.0), id) - 3.0).abs() < 1e-9);
        // The opposite face is the same grasp.
        assert!((angle(id, about_x(190.0)) + 10.0).abs() < 1e-9);
        assert!((angle(id, about_x(-175.0)) + 5.0).abs() < 1e-9);
        // The disk's faces are normal to its z: the same turn about the tool's x of an
        // object whose z lies along the jaw axis.
        let z_on_jaws = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -90f64.to_radians());
        let disk =
            |tool, turn| tool_to_faces_angle_deg(&truth(tool, turn * z_on_jaws), FaceNormal::Z);
        assert!(disk(id, id).abs() < 1e-9);
        assert!((disk(id, about_x(10.0)) + 10.0).abs() < 1e-9);
        assert!((disk(about_x(3.0), id) - 3.0).abs() < 1e-9);
        // Without a tool pose there is no angle.
        let mut r = truth(id, id);
        r.tool_pose_in_base = None;
        assert!(tool_to_object_angle_deg(&r).is_nan());
    }
}
