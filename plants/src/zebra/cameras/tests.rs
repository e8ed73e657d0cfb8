//! The tracker end to end: projection, triangulation with and without noise and
//! calibration error, timing, occlusion and reacquisition, determinism.

use nalgebra::{Isometry3, Point3, Vector2, Vector3};

use deft_framework::{
    Feature, N_CAMERAS, N_FEATURES, Nanos, PinholeCamera, SampleRate, SensorKind, Stamped,
    VisionFrame,
};

use super::config::{CameraConfig, FRAME_PERIOD_NS};
use super::tracker::{Scene, StereoTracker};
use crate::zebra::interface::{Occluder, OccluderShape, Occluders};

type Points = [Option<Point3<f64>>; N_FEATURES];

/// Only the grasp point, at `p`.
fn grasp_at(p: Point3<f64>) -> Points {
    let mut points = [None; N_FEATURES];
    points[Feature::GraspPoint.index()] = Some(p);
    points
}

/// Every feature, spread over the workspace around the look-at point.
fn spread() -> Points {
    let at = CameraConfig::default().look_at_in_base_m;
    let mut points = [None; N_FEATURES];
    for (k, p) in points.iter_mut().enumerate() {
        let k = k as f64;
        *p = Some(at + Vector3::new(0.04 * (k - 2.5), 0.05 * (k - 2.0), 0.03 * (1.0 - k)));
    }
    points
}

/// A config without latency, so a frame is read at the step that takes it.
fn prompt(config: CameraConfig) -> CameraConfig {
    CameraConfig {
        rate: SampleRate {
            period_ns: FRAME_PERIOD_NS,
            latency_ns: 0,
        },
        ..config
    }
}

/// Frame `k` of a prompt tracker.
fn frame(
    tracker: &mut StereoTracker,
    k: u64,
    points: &Points,
    occluders: &Occluders,
) -> VisionFrame {
    tracker.step(k * FRAME_PERIOD_NS, || Scene {
        points_in_base: *points,
        occluders,
    });
    let s = tracker.read().unwrap();
    assert!(s.fresh && s.sampled_ns == k * FRAME_PERIOD_NS);
    s.value
}

/// The textbook pinhole projection, written out independently of `PinholeCamera`.
fn pinhole(camera: &PinholeCamera, p: &Point3<f64>) -> Vector2<f64> {
    let r = camera.camera_in_base.rotation.to_rotation_matrix();
    let t = camera.camera_in_base.translation.vector;
    let q = r.matrix().transpose() * (p.coords - t);
    Vector2::new(
        camera.focal_px.x * q.x / q.z + camera.principal_px.x,
        camera.focal_px.y * q.y / q.z + camera.principal_px.y,
    )
}

#[test]
fn a_known_point_images_where_the_pinhole_formula_puts_it() {
    let config = prompt(CameraConfig::ideal());
    let mut tracker = StereoTracker::new(&config).unwrap();
    let p = config.look_at_in_base_m + Vector3::new(0.03, -0.08, 0.05);
    let f = frame(&mut tracker, 0, &grasp_at(p), &Occluders::new());
    for c in 0..N_CAMERAS {
        let camera = &tracker.true_rig().cameras[c];
        assert!((camera.focal_px.x - 0.0125 / 11e-6).abs() < 1e-9);
        assert!((camera.focal_px.y - 0.0125 / 13e-6).abs() < 1e-9);
        assert_eq!(camera.principal_px, Vector2::new(384.0, 247.0));
        let px = f.pixel(c, Feature::GraspPoint).unwrap();
        assert!((px - pinhole(camera, &p)).norm() < 1e-9, "camera {c}: {px}");
        assert!(f.pixel(c, Feature::Setpoint).is_none(), "no such feature");
    }
    // With no calibration error the frame carries the true cameras.
    assert_eq!(&f.rig, tracker.true_rig());
}

#[test]
fn without_noise_or_calibration_error_triangulation_recovers_the_points() {
    let config = prompt(CameraConfig::ideal());
    let mut tracker = StereoTracker::new(&config).unwrap();
    let points = spread();
    let f = frame(&mut tracker, 0, &points, &Occluders::new());
    for feature in Feature::ALL {
        let truth = points[feature.index()].unwrap();
        let seen = f.triangulate(feature).unwrap();
        assert!(
            (seen - truth).norm() < 1e-4,
            "{feature:?}: {seen} vs {truth}"
        );
    }
}

/// Unit vectors of the rig: horizontal right, up in the image plane, and depth from
/// the rig towards the look-at point.
fn rig_axes(tracker: &StereoTracker) -> [Vector3<f64>; 3] {
    let [l, r] = tracker
        .true_rig()
        .cameras
        .map(|c| c.camera_in_base.translation.vector);
    let right = (r - l).normalize();
    let depth = (tracker.config().look_at_in_base_m.coords - 0.5 * (l + r)).normalize();
    [right, right.cross(&depth), depth]
}

/// Standard deviation of the triangulated look-at point along the rig's axes over
/// `frames` frames, m, with the frames' mean error along them.
fn triangulation_spread(config: CameraConfig, frames: u64, seed: u64) -> ([f64; 3], [f64; 3]) {
    spread_along(config, frames, seed, false)
}

/// As [`triangulation_spread`], along the rig's axes or (`in_base`) the base frame's.
fn spread_along(
    config: CameraConfig,
    frames: u64,
    seed: u64,
    in_base: bool,
) -> ([f64; 3], [f64; 3]) {
    let config = prompt(config);
    let mut tracker = StereoTracker::new(&config).unwrap();
    tracker.reset(seed);
    let axes = if in_base {
        [Vector3::x(), Vector3::y(), Vector3::z()]
    } else {
        rig_axes(&tracker)
    };
    let p = config.look_at_in_base_m;
    let (mut sum, mut sum_sq) = ([0.0; 3], [0.0; 3]);
    for k in 0..frames {
        let f = frame(&mut tracker, k, &grasp_at(p), &Occluders::new());
        let e = f.triangulate(Feature::GraspPoint).unwrap() - p;
        for (i, axis) in axes.iter().enumerate() {
            let x = e.dot(axis);
            sum[i] += x;
            sum_sq[i] += x * x;
        }
    }
    let n = frames as f64;
    let mean = sum.map(|s| s / n);
    let std = [0, 1, 2].map(|i| (sum_sq[i] / n - mean[i] * mean[i]).max(0.0).sqrt());
    (std, mean)
}

#[test]
fn pixel_noise_spreads_the_triangulated_point_mostly_in_depth() {
    let config = CameraConfig {
        calibration_position_sigma_m: 0.0,
        calibration_rotation_sigma_rad: 0.0,
        calibration_focal_sigma: 0.0,
        ..CameraConfig::default()
    };
    let (std, mean) = triangulation_spread(config, 4000, 3);
    eprintln!(
        "pixel noise 0.2 px at 1 m: std right {:.3} mm, up {:.3} mm, depth {:.3} mm",
        1e3 * std[0],
        1e3 * std[1],
        1e3 * std[2]
    );
    // Each camera's ray moves sideways by σ·Z/f (0.18 mm along u, 0.21 mm along v at
    // 1.011 m); two rays verged at ±α = 8.5° average that in-plane to σ_l/(√2 cos α)
    // and leave depth at σ_l/(√2 sin α).
    let alpha = (0.15f64).atan2(1.0);
    let z = 1.0f64.hypot(0.15);
    let lateral_u = 0.2 * z / (0.0125 / 11e-6);
    let lateral_v = 0.2 * z / (0.0125 / 13e-6);
    let expected = [
        lateral_u / (2f64.sqrt() * alpha.cos()),
        // The v rays are not parallel to the image plane's up either, but nearly.
        lateral_v / 2f64.sqrt(),
        lateral_u / (2f64.sqrt() * alpha.sin()),
    ];
    for i in 0..3 {
        let ratio = std[i] / expected[i];
        assert!(
            (0.9..1.1).contains(&ratio),
            "axis {i}: {} vs {}",
            std[i],
            expected[i]
        );
        // Zero-mean: no bias from noise alone (standard error ≈ std/63).
        assert!(
            mean[i].abs() < 4.0 * std[i] / 4000f64.sqrt(),
            "axis {i} mean {}",
            mean[i]
        );
    }
    assert!(std[2] > 5.0 * std[0], "depth is stereo's weak axis");
    // The same in the base frame: the rig looks along −x and 30° down, so x carries
    // most of the depth error and z some of it.
    let (base, _) = spread_along(config, 4000, 3, true);
    eprintln!(
        "  in the base frame: x {:.3} mm, y {:.3} mm, z {:.3} mm",
        1e3 * base[0],
        1e3 * base[1],
        1e3 * base[2]
    );
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let expected_x = (c * std[2]).hypot(s * std[1]);
    let expected_z = (s * std[2]).hypot(c * std[1]);
    assert!((base[0] / expected_x - 1.0).abs() < 0.05, "{base:?}");
    assert!((base[1] / std[0] - 1.0).abs() < 0.05, "{base:?}");
    assert!((base[2] / expected_z - 1.0).abs() < 0.05, "{base:?}");
    // Removing the noise removes the spread.
    let (std, _) = triangulation_spread(CameraConfig::ideal(), 50, 3);
    assert!(std.iter().all(|s| *s < 1e-9), "{std:?}");
}

#[test]
fn calibration_error_biases_triangulation_by_millimetres_mostly_in_depth() {
    // Pixel noise off: what remains is each run's calibration error, a fixed bias.
    let config = CameraConfig {
        pixel_noise_sigma_px: 0.0,
        ..CameraConfig::default()
    };
    let seeds = 200;
    let mut sum_sq = [0.0; 3];
    for seed in 0..seeds {
        let (std, mean) = triangulation_spread(config, 2, seed);
        assert!(
            std.iter().all(|s| *s < 1e-9),
            "no noise: the same every frame"
        );
        for i in 0..3 {
            sum_sq[i] += mean[i] * mean[i];
        }
    }
    let rms = sum_sq.map(|s| (s / seeds as f64).sqrt());
    eprintln!(
        "calibration error (1 mm, 0.1°, 0.5 %) at 1 m, rms over {seeds} rigs: right {:.2} mm, up {:.2} mm, depth {:.2} mm",
        1e3 * rms[0],
        1e3 * rms[1],
        1e3 * rms[2]
    );
    // Each ray turns by about √(σ_θ² + (σ_p/Z)²) = 2.0 mrad: 2.0 mm sideways at 1 m;
    // in-plane that averages to ≈ 1.4 mm, in depth it becomes ≈ 1.4 mm / tan α ≈ 9 mm.
    assert!((0.8e-3..2.2e-3).contains(&rms[0]), "{rms:?}");
    assert!((0.8e-3..2.2e-3).contains(&rms[1]), "{rms:?}");
    assert!((5e-3..14e-3).contains(&rms[2]), "{rms:?}");
}

#[test]
fn the_calibrated_cameras_differ_from_the_true_ones_by_the_drawn_error() {
    let config = CameraConfig::default();
    let mut tracker = StereoTracker::new(&config).unwrap();
    let p = config.look_at_in_base_m;
    let (mut position, mut focal, mut du, mut dv, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for seed in 0..300 {
        tracker.reset(seed);
        let truth = tracker.true_rig().cameras;
        for (c, calibrated) in tracker.calibrated_rig().cameras.iter().enumerate() {
            let d = calibrated.camera_in_base.translation.vector
                - truth[c].camera_in_base.translation.vector;
            position += d.norm_squared() / 3.0;
            focal += (calibrated.focal_px.x / truth[c].focal_px.x - 1.0).powi(2);
            // The aspect ratio is kept.
            let aspect = |cam: &PinholeCamera| cam.focal_px.x / cam.focal_px.y;
            assert!((aspect(calibrated) - aspect(&truth[c])).abs() < 1e-12);
            // Where the vision system believes the look-at point images, against where
            // it truly does (the principal point).
            let e = calibrated.project(&p).unwrap() - truth[c].project(&p).unwrap();
            du += e.x * e.x;
            dv += e.y * e.y;
            n += 1.0;
        }
    }
    let rms = |s: f64| (s / n).sqrt();
    let (position, focal, du, dv) = (rms(position), rms(focal), rms(du), rms(dv));
    eprintln!(
        "calibration: position {:.2} mm per axis, focal {:.2} %, look-at reprojection u {du:.2} px, v {dv:.2} px",
        1e3 * position,
        1e2 * focal
    );
    assert!((0.9e-3..1.1e-3).contains(&position), "{position}");
    assert!((0.0045..0.0055).contains(&focal), "{focal}");
    // u: f_u·√(σ_θ² + (σ_p/Z)²) = 1136·√(1.745e-3² + 0.989e-3²) = 2.28 px; v: 962·… = 1.93.
    assert!((2.28 * 0.88..2.28 * 1.12).contains(&du), "{du}");
    assert!((1.93 * 0.88..1.93 * 1.12).contains(&dv), "{dv}");
    // Without calibration error the calibration is the truth.
    let mut exact = StereoTracker::new(&CameraConfig::ideal()).unwrap();
    exact.reset(5);
    assert_eq!(exact.calibrated_rig(), exact.true_rig());
}

#[test]
fn frames_come_at_30_hz_and_arrive_50_ms_after_exposure() {
    let mut tracker = StereoTracker::new(&CameraConfig::default()).unwrap();
    assert_eq!(tracker.spec().kind, SensorKind::StereoCamera);
    assert_eq!(tracker.spec().rate.latency_ns, 50_000_000);
    let step_ns: Nanos = 1_000_000;
    let mut arrivals: Vec<(Nanos, Stamped<VisionFrame>)> = Vec::new();
    for i in 0..=1_050 {
        let now = i * step_ns;
        let none = Occluders::new();
        tracker.step(now, || Scene {
            points_in_base: spread(),
            occluders: &none,
        });
        match tracker.read() {
            Some(s) if s.fresh => arrivals.push((now, s)),
            Some(_) => {}
            None => assert!(now < 50_000_000, "nothing before the first frame's latency"),
        }
    }
    assert_eq!(
        arrivals[0].0, 50_000_000,
        "the first frame (exposed at 0) arrives at 50 ms"
    );
    // Exposed at 0, 1/30 s, 2/30 s, … (on the first physics step at or after each).
    for (k, (arrived, s)) in arrivals.iter().enumerate() {
        let due = (k as u64 * FRAME_PERIOD_NS).div_ceil(step_ns) * step_ns;
        assert_eq!(s.sampled_ns, due, "frame {k}");
        assert!(arrived - s.sampled_ns >= 50_000_000 && arrived - s.sampled_ns < 51_000_000);
    }
    // 1.05 s: frames exposed by 1.0 s, 31 of them.
    assert_eq!(arrivals.len(), 31);
}

/// A 4 cm cube on camera 0's line of sight to `p`, halfway, clear of camera 1's.
fn blocker_of_camera_0(tracker: &StereoTracker, p: &Point3<f64>) -> Occluders {
    let eye = Point3::from(
        tracker.true_rig().cameras[0]
            .camera_in_base
            .translation
            .vector,
    );
    let centre = eye + 0.5 * (p - eye);
    let mut occluders = Occluders::new();
    occluders.push(Occluder {
        shape: OccluderShape::Cuboid {
            half_extents_m: Vector3::repeat(0.02),
        },
        pose_in_base: Isometry3::translation(centre.x, centre.y, centre.z),
    });
    occluders
}

/// Which camera sees the grasp point in each of frames `0..n`, with the occluder
/// in place for the first `hidden_frames`.
fn visibility(config: CameraConfig, hidden_frames: u64, n: u64) -> Vec<[bool; 2]> {
    let mut tracker = StereoTracker::new(&prompt(config)).unwrap();
    let p = config.look_at_in_base_m;
    let blocker = blocker_of_camera_0(&tracker, &p);
    (0..n)
        .map(|k| {
            let occluders = if k < hidden_frames {
                blocker
            } else {
                Occluders::new()
            };
            let f = frame(&mut tracker, k, &grasp_at(p), &occluders);
            [0, 1].map(|c| f.pixel(c, Feature::GraspPoint).is_some())
        })
        .collect()
}

#[test]
fn a_hidden_feature_is_lost_in_that_camera_and_reacquired_two_frames_after_it_reappears() {
    let seen = visibility(CameraConfig::default(), 3, 8);
    let camera_0: Vec<bool> = seen.iter().map(|s| s[0]).collect();
    // Hidden in frames 0–2; visible again from frame 3, delivered from frame 5.
    assert_eq!(
        camera_0,
        [false, false, false, false, false, true, true, true]
    );
    assert!(
        seen.iter().all(|s| s[1]),
        "camera 1 sees past the box: {seen:?}"
    );
    // Without the reacquisition delay it is back the frame it reappears.
    let prompt_reacquire = CameraConfig {
        reacquire_frames: 0,
        ..CameraConfig::default()
    };
    let camera_0: Vec<bool> = visibility(prompt_reacquire, 3, 5)
        .iter()
        .map(|s| s[0])
        .collect();
    assert_eq!(camera_0, [false, false, false, true, true]);
    // Without the occluder nothing is ever lost.
    assert!(
        visibility(CameraConfig::default(), 0, 5)
            .iter()
            .all(|s| s[0] && s[1])
    );
}

#[test]
fn a_feature_outside_the_image_is_lost_and_reacquired_like_a_hidden_one() {
    let config = prompt(CameraConfig::default());
    let mut tracker = StereoTracker::new(&config).unwrap();
    let inside = config.look_at_in_base_m;
    // 0.5 m to the side: outside both 0.68 m-wide images.
    let outside = inside + Vector3::new(0.0, 0.5, 0.0);
    let none = Occluders::new();
    let seen: Vec<bool> = [outside, inside, inside, inside]
        .iter()
        .enumerate()
        .map(|(k, p)| {
            frame(&mut tracker, k as u64, &grasp_at(*p), &none)
                .stereo(Feature::GraspPoint)
                .is_some()
        })
        .collect();
    assert_eq!(seen, [false, false, false, true]);
}

/// Pixels of `frames` frames of every feature for `seed`.
fn run(config: &CameraConfig, seed: u64, frames: u64) -> Vec<VisionFrame> {
    let mut tracker = StereoTracker::new(&prompt(*config)).unwrap();
    tracker.reset(seed);
    (0..frames)
        .map(|k| frame(&mut tracker, k, &spread(), &Occluders::new()))
        .collect()
}

#[test]
fn one_seed_repeats_bit_for_bit_and_other_seeds_differ() {
    let config = CameraConfig::default();
    assert_eq!(run(&config, 4, 10), run(&config, 4, 10));
    let (a, b) = (run(&config, 4, 10), run(&config, 5, 10));
    assert_ne!(a[0].rig, b[0].rig, "another calibration");
    assert_ne!(a[0].pixels_px, b[0].pixels_px, "other pixel noise");
    // A reset starts the run again exactly.
    let mut tracker = StereoTracker::new(&prompt(config)).unwrap();
    tracker.reset(4);
    frame(&mut tracker, 0, &spread(), &Occluders::new());
    tracker.reset(4);
    assert_eq!(frame(&mut tracker, 0, &spread(), &Occluders::new()), a[0]);
    // A fixed calibration seed keeps one rig across runs; the pixel noise still varies.
    let fixed = CameraConfig {
        calibration_seed: Some(11),
        ..config
    };
    let (a, b) = (run(&fixed, 4, 1), run(&fixed, 5, 1));
    assert_eq!(a[0].rig, b[0].rig);
    assert_ne!(a[0].pixels_px, b[0].pixels_px);
}

#[test]
fn quantised_pixels_fall_on_the_quantum() {
    let config = CameraConfig {
        pixel_quantum_px: 1.0,
        ..CameraConfig::default()
    };
    for f in run(&config, 2, 3) {
        for px in f.pixels_px.iter().flatten().flatten() {
            assert_eq!(px.x, px.x.round());
            assert_eq!(px.y, px.y.round());
        }
    }
}
