//! What a vision primitive sees in one tick: the newest frame if it is recent enough,
//! with the tool pose, and the image motion of each feature per tool twist.

use deft_framework::{Feature, Nanos, TickContext, VisionFrame};
use nalgebra::{Isometry3, Point3, SMatrix};

use super::image_jacobian::{ImageJacobian, image_jacobian};
use super::image_line::{LineDistance, line_distance};

/// Default oldest usable frame, s: a 30 Hz tracker delivers a frame every 33 ms, a
/// frame is one to two frames old when it arrives, so 0.15 s (four to five frame
/// periods) means the tracker has missed at least two frames in a row.
pub const DEFAULT_MAX_AGE_S: f64 = 0.15;

/// The newest vision frame, recent enough, with the tool pose of the same tick.
#[derive(Clone, Copy, Debug)]
pub struct Sight {
    /// The frame.
    pub frame: VisionFrame,
    /// The tool frame in the base frame.
    pub tool_in_base: Isometry3<f64>,
}

impl Sight {
    /// What `ctx` offers: `None` without a frame no older than `max_age_ns` or without
    /// a tool pose.
    pub fn of(ctx: &TickContext, max_age_ns: Nanos) -> Option<Sight> {
        let vision = ctx.percepts.vision?;
        if ctx.now_ns.saturating_sub(vision.sampled_ns) > max_age_ns || !vision.value.finite() {
            return None;
        }
        let tool = ctx.percepts.tool?;
        Some(Sight {
            frame: vision.value,
            tool_in_base: tool.value.pose_in_base,
        })
    }

    /// The feature's position triangulated from both cameras, base frame, m.
    pub fn position(&self, feature: Feature) -> Option<Point3<f64>> {
        self.frame.triangulate(feature)
    }

    /// How `feature`'s pixel in `camera` moves per tool twist: zero for a feature on
    /// the object (it is taken as still), the [`ImageJacobian`] at its triangulated
    /// position for one on the robot. `None` if it is hidden in either camera.
    pub fn feature_jacobian(&self, camera: usize, feature: Feature) -> Option<ImageJacobian> {
        let p = self.position(feature)?;
        if feature.on_robot() {
            image_jacobian(&self.frame.rig.cameras[camera], &self.tool_in_base, &p)
        } else {
            Some(ImageJacobian::zeros())
        }
    }

    /// In `camera`, the distance of `point` from the image line through `line`, px, and
    /// its rate per tool twist (a row over the six tool axes). `None` if a feature is
    /// hidden in either camera or the line's ends coincide in the image.
    pub fn point_line(
        &self,
        camera: usize,
        point: Feature,
        line: (Feature, Feature),
    ) -> Option<(SMatrix<f64, 1, 6>, f64)> {
        let px = |f| self.frame.pixel(camera, f);
        let d: LineDistance = line_distance(&px(point)?, &px(line.0)?, &px(line.1)?)?;
        let row = d.d_point.transpose() * self.feature_jacobian(camera, point)?
            + d.d_start.transpose() * self.feature_jacobian(camera, line.0)?
            + d.d_end.transpose() * self.feature_jacobian(camera, line.1)?;
        Some((row, d.distance_px))
    }
}
