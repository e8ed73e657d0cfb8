//! A node test's `Vision` channel: the rig's cameras, each track's position at a time,
//! and the frame the tracker would deliver.

use deft_framework::{N_CAMERAS, N_FEATURES, PinholeCamera, StereoRig, VisionFrame};
use deft_plants::noise::NoiseSource;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};

use crate::spec::{RigSpec, TrackSpec, VisionChannel};

/// The two cameras of `rig`, left (+y) then right.
pub fn cameras(rig: &RigSpec) -> StereoRig {
    let aim = Point3::new(rig.aim.0, rig.aim.1, rig.aim.2);
    let camera = |side: f64| {
        let at = aim + Vector3::new(-rig.distance, side * rig.baseline / 2.0, rig.height);
        let look = UnitQuaternion::face_towards(&(aim - at), &-Vector3::z());
        PinholeCamera {
            camera_in_base: Isometry3::from_parts(Translation3::from(at.coords), look),
            focal_px: Vector2::new(rig.focal_px, rig.focal_px),
            principal_px: Vector2::new(384.0, 247.0),
            image_size_px: Vector2::new(768.0, 494.0),
        }
    };
    StereoRig {
        cameras: [camera(1.0), camera(-1.0)],
    }
}

/// Where `track` is at `t_s`, base frame (`None`: on the tool without a tool pose).
fn position(track: &TrackSpec, tool: Option<Isometry3<f64>>, t_s: f64) -> Option<Point3<f64>> {
    let p = Point3::new(track.x.at(t_s), track.y.at(t_s), track.z.at(t_s));
    if track.on_tool {
        Some(tool?.transform_point(&p))
    } else {
        Some(p)
    }
}

/// Whether `track` is hidden from `camera` at `t_s`.
fn hidden(track: &TrackSpec, camera: usize, t_s: f64) -> bool {
    let in_camera = track.camera.is_none_or(|c| usize::from(c) == camera);
    in_camera
        && track
            .hidden
            .iter()
            .any(|&(from, until)| (from..until).contains(&t_s))
}

/// The frame of `channel` at `t_s`, every pixel coordinate with noise of σ `sigma_px`
/// (drawn for every feature and camera, seen or not, so the stream does not depend on
/// what is seen).
pub fn frame(
    channel: &VisionChannel,
    tool: Option<Isometry3<f64>>,
    t_s: f64,
    sigma_px: f64,
    noise: &mut NoiseSource,
) -> VisionFrame {
    let rig = cameras(&channel.rig);
    let mut pixels_px = [[None; N_FEATURES]; N_CAMERAS];
    for track in &channel.features {
        let p = position(track, tool, t_s);
        for (c, camera) in rig.cameras.iter().enumerate() {
            let n = Vector2::new(noise.gaussian(sigma_px), noise.gaussian(sigma_px));
            if hidden(track, c, t_s) {
                continue;
            }
            pixels_px[c][track.feature.index()] =
                p.and_then(|p| camera.project(&p)).map(|px| px + n);
        }
    }
    VisionFrame { rig, pixels_px }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::ron_options;
    use deft_framework::Feature;

    #[test]
    fn a_track_projects_through_both_cameras_and_hides_in_its_spans() {
        let channel: VisionChannel = ron_options()
            .from_str(
                "Vision(features: [Track(feature: GraspPoint, x: Constant(0.02), \
                 hidden: [(0.5, 0.7)], camera: 1), Track(feature: Setpoint, on_tool: true)])",
            )
            .unwrap();
        let mut noise = NoiseSource::new(1, 0);
        let tool = Isometry3::translation(0.0, 0.05, 0.0);
        let f = frame(&channel, Some(tool), 0.0, 0.0, &mut noise);
        let grasp = f.triangulate(Feature::GraspPoint).unwrap();
        assert!((grasp - Point3::new(0.02, 0.0, 0.0)).norm() < 1e-9);
        let setpoint = f.triangulate(Feature::Setpoint).unwrap();
        assert!((setpoint - Point3::new(0.0, 0.05, 0.0)).norm() < 1e-9);
        let later = frame(&channel, None, 0.6, 0.0, &mut noise);
        assert!(later.pixel(0, Feature::GraspPoint).is_some());
        assert!(later.pixel(1, Feature::GraspPoint).is_none());
        assert!(
            later.pixel(0, Feature::Setpoint).is_none(),
            "no tool, not seen"
        );
    }
}
