//! Kinematic servoing of the tool frame from its sensed pose.

mod move_to;
mod stay_on_line;
mod turn_to;

pub use move_to::{MoveTo, MoveToForm};
pub use stay_on_line::{StayOnLine, StayOnLineForm};
pub use turn_to::{TurnTo, TurnToForm};

use deft_framework::{AxisVector, Percepts, ToolState};
use nalgebra::Vector3;

/// The latest tool state, if the plant has delivered one.
fn tool(percepts: &Percepts) -> Option<ToolState> {
    percepts.tool.map(|t| t.value)
}

/// A point or direction as a file writes it, as a vector.
fn vec3(v: (f64, f64, f64)) -> Vector3<f64> {
    Vector3::new(v.0, v.1, v.2)
}

/// The task row over the command space whose product with the command is the tool
/// origin's velocity along `direction_in_base` (a unit vector in the base frame): the
/// command's linear part is in the tool frame, so the row is `dᵀR` on `vx vy vz`.
fn linear_row(tool: &ToolState, direction_in_base: &Vector3<f64>) -> AxisVector {
    let in_tool = tool.pose_in_base.rotation.inverse() * direction_in_base;
    let mut row = AxisVector::zeros();
    row.fixed_rows_mut::<3>(0).copy_from(&in_tool);
    row
}

/// Like [`linear_row`] for the tool's angular velocity about `axis_in_base`.
fn angular_row(tool: &ToolState, axis_in_base: &Vector3<f64>) -> AxisVector {
    let in_tool = tool.pose_in_base.rotation.inverse() * axis_in_base;
    let mut row = AxisVector::zeros();
    row.fixed_rows_mut::<3>(3).copy_from(&in_tool);
    row
}

#[cfg(test)]
fn percepts_at(position: Vector3<f64>, yaw_rad: f64) -> Percepts {
    use deft_framework::Stamped;
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};
    Percepts {
        tool: Some(Stamped {
            value: ToolState {
                pose_in_base: Isometry3::from_parts(
                    Translation3::from(position),
                    UnitQuaternion::from_euler_angles(0.0, 0.0, yaw_rad),
                ),
                opening_m: 0.05,
            },
            sampled_ns: 0,
            fresh: true,
        }),
        ..Percepts::default()
    }
}
