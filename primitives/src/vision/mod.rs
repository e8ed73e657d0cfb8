//! The vision feedback primitives of §4.2.1 (Hager's task-space kinematic constraints
//! turned into image-space errors): [`PointToPoint`], [`PointToLine`] and
//! [`LineToLine`].
//!
//! Each reads the stereo tracker's frame ([`deft_framework::VisionFrame`]: every
//! feature's pixel in both calibrated cameras) and the tool pose, forms an image error
//! `e` that is zero exactly when its constraint holds, and asks for `ė = −gain · e`
//! through the image Jacobian `J` of the features on the robot (eq 4.1). The framework's
//! solver then computes eq 4.2's `s = −J⁺ e` (and, under `Prioritized`, eq 4.7's
//! null-space projection for what comes below). A feature on the object is taken as
//! still; a feature on the robot moves with the tool ([`Feature::on_robot`]).
//!
//! All three hold still (an empty effort, `Running`) while a feature they use is hidden
//! in either camera, while the newest frame is older than their `max_age`, or without a
//! tool pose: a servo on a lost or old image would drive blind.
//!
//! [`Feature::on_robot`]: deft_framework::Feature::on_robot

mod image_jacobian;
mod image_line;
mod line_task;
mod line_to_line;
mod point_to_line;
mod point_to_point;
mod sight;

#[cfg(test)]
pub(crate) mod testing;

pub use image_jacobian::{
    ImageJacobian, StereoJacobian, TwistRows, command_row, image_jacobian, point_velocity_map,
    project_unclipped, stereo_jacobian, stereo_rows,
};
pub use image_line::{LineDistance, distance_to_line_m, line_distance};
pub use line_to_line::{LineToLine, LineToLineForm};
pub use point_to_line::{PointToLine, PointToLineForm};
pub use point_to_point::{PointToPoint, PointToPointForm};
pub use sight::{DEFAULT_MAX_AGE_S, Sight};
