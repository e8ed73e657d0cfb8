//! A scene for the vision primitives' tests: a calibrated stereo rig, a tool that is a
//! pure integrator of the commanded twist, features fixed to the tool or to the world,
//! and a 30 Hz tracker that projects them (holding each frame between).

use deft_framework::{
    AxisVector, Feature, Harness, N_CAMERAS, N_FEATURES, Nanos, Node, Percepts, PinholeCamera,
    Stamped, Step, StereoRig, ToolState, VisionFrame,
};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};

/// A camera at `at` aimed at `aim`, image y towards base −z (XC-77 with a 12.5 mm lens).
pub fn camera(at: Point3<f64>, aim: Point3<f64>) -> PinholeCamera {
    let look = UnitQuaternion::face_towards(&(aim - at), &-Vector3::z());
    PinholeCamera {
        camera_in_base: Isometry3::from_parts(Translation3::from(at.coords), look),
        focal_px: Vector2::new(1136.0, 1136.0),
        principal_px: Vector2::new(384.0, 247.0),
        image_size_px: Vector2::new(768.0, 494.0),
    }
}

/// Two cameras 1 m from the origin along −x, 0.3 m apart, verging on the origin.
pub fn rig() -> StereoRig {
    StereoRig {
        cameras: [
            camera(Point3::new(-1.0, 0.15, 0.1), Point3::origin()),
            camera(Point3::new(-1.0, -0.15, 0.1), Point3::origin()),
        ],
    }
}

/// A tool pointing down (tool z along base −z) at `position`, yawed by `yaw_rad`.
pub fn tool_pose(position: Vector3<f64>, yaw_rad: f64) -> Isometry3<f64> {
    let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let yaw = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_rad);
    Isometry3::from_parts(Translation3::from(position), yaw * down)
}

/// Period of the scene's tracker: 30 Hz.
pub const FRAME_PERIOD_NS: Nanos = 33_333_333;

/// The scene.
pub struct Scene {
    /// The cameras (true and calibrated alike).
    pub rig: StereoRig,
    /// The tool frame in the base frame.
    pub tool: Isometry3<f64>,
    on_tool: [Option<Vector3<f64>>; N_FEATURES],
    in_world: [Option<Point3<f64>>; N_FEATURES],
    hidden: [[bool; N_FEATURES]; N_CAMERAS],
    frame: Option<Stamped<VisionFrame>>,
    history: Vec<f64>,
    /// White Gaussian noise added to every pixel coordinate of a frame, px.
    pub noise_px: f64,
    rng: u64,
}

impl Scene {
    /// The tool at `position` yawed by `yaw_rad`, its Setpoint at the tool origin and a
    /// tool line along its approach axis (4 cm behind to 2 cm ahead of the origin).
    pub fn new(position: Vector3<f64>, yaw_rad: f64) -> Scene {
        let mut on_tool = [None; N_FEATURES];
        on_tool[Feature::Setpoint.index()] = Some(Vector3::zeros());
        on_tool[Feature::ToolLineStart.index()] = Some(Vector3::new(0.0, 0.0, -0.04));
        on_tool[Feature::ToolLineEnd.index()] = Some(Vector3::new(0.0, 0.0, 0.02));
        Scene {
            rig: rig(),
            tool: tool_pose(position, yaw_rad),
            on_tool,
            in_world: [None; N_FEATURES],
            hidden: [[false; N_FEATURES]; N_CAMERAS],
            frame: None,
            history: Vec::new(),
            noise_px: 0.0,
            rng: 0x9E37_79B9_7F4A_7C15,
        }
    }

    /// Fixes `feature` to the world at `p_in_base`.
    pub fn place(&mut self, feature: Feature, p_in_base: Point3<f64>) {
        self.in_world[feature.index()] = Some(p_in_base);
        self.on_tool[feature.index()] = None;
        self.frame = None;
    }

    /// Fixes `feature` to the tool at `r_in_tool`.
    pub fn attach(&mut self, feature: Feature, r_in_tool: Vector3<f64>) {
        self.on_tool[feature.index()] = Some(r_in_tool);
        self.in_world[feature.index()] = None;
        self.frame = None;
    }

    /// Hides `feature` from `camera` (from the next frame, which is taken at once).
    pub fn hide(&mut self, feature: Feature, camera: usize) {
        self.hidden[camera][feature.index()] = true;
        self.frame = None;
    }

    /// Shows `feature` to both cameras again.
    pub fn show(&mut self, feature: Feature) {
        for camera in &mut self.hidden {
            camera[feature.index()] = false;
        }
        self.frame = None;
    }

    /// Where `feature` truly is, base frame.
    pub fn position(&self, feature: Feature) -> Point3<f64> {
        let k = feature.index();
        match (self.on_tool[k], self.in_world[k]) {
            (Some(r), _) => self.tool.transform_point(&Point3::from(r)),
            (None, Some(p)) => p,
            (None, None) => panic!("{} is not in the scene", feature.name()),
        }
    }

    /// The true distance between two features, m.
    pub fn distance(&self, a: Feature, b: Feature) -> f64 {
        (self.position(a) - self.position(b)).norm()
    }

    /// Setpoint-to-GraspPoint distances after each step of [`close_loop`], m.
    pub fn distance_history(&self) -> &[f64] {
        &self.history
    }

    /// Restarts the noise from `seed`.
    pub fn seed(&mut self, seed: u64) {
        self.rng = 0x9E37_79B9_7F4A_7C15 ^ seed.wrapping_mul(0xD1B5_4A32_D192_ED03);
        for _ in 0..4 {
            self.gaussian();
        }
    }

    /// A standard normal draw (xorshift64 and Box-Muller: deterministic).
    pub fn gaussian(&mut self) -> f64 {
        let mut uniform = || {
            self.rng ^= self.rng << 13;
            self.rng ^= self.rng >> 7;
            self.rng ^= self.rng << 17;
            ((self.rng >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let (u, v) = (uniform(), uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// The tracker's frame of now.
    fn take_frame(&mut self) -> VisionFrame {
        let mut pixels_px = [[None; N_FEATURES]; N_CAMERAS];
        for (c, camera) in self.rig.cameras.iter().enumerate() {
            for f in Feature::ALL {
                let k = f.index();
                if !self.hidden[c][k] && (self.on_tool[k].is_some() || self.in_world[k].is_some()) {
                    pixels_px[c][k] = camera.project(&self.position(f));
                }
            }
        }
        if self.noise_px > 0.0 {
            for camera in &mut pixels_px {
                for px in camera.iter_mut().flatten() {
                    *px += Vector2::new(self.gaussian(), self.gaussian()) * self.noise_px;
                }
            }
        }
        VisionFrame {
            rig: self.rig,
            pixels_px,
        }
    }

    /// The percepts at `now_ns`: the tool pose, and a new frame every
    /// [`FRAME_PERIOD_NS`] (held, not fresh, between).
    pub fn percepts(&mut self, now_ns: Nanos) -> Percepts {
        match &mut self.frame {
            Some(f) if now_ns < f.sampled_ns + FRAME_PERIOD_NS && now_ns >= f.sampled_ns => {
                f.fresh = false;
            }
            _ => {
                self.frame = Some(Stamped {
                    value: self.take_frame(),
                    sampled_ns: now_ns,
                    fresh: true,
                });
            }
        }
        Percepts {
            time_ns: now_ns,
            tool: Some(Stamped {
                value: ToolState {
                    pose_in_base: self.tool,
                    opening_m: 0.05,
                },
                sampled_ns: now_ns,
                fresh: true,
            }),
            vision: self.frame,
            ..Percepts::default()
        }
    }

    /// Integrates the commanded tool twist for `dt_s` (a pure integrator).
    pub fn step(&mut self, command: &AxisVector, dt_s: f64) {
        let v = Vector3::new(command[0], command[1], command[2]);
        let w = Vector3::new(command[3], command[4], command[5]);
        let rotation = self.tool.rotation * UnitQuaternion::from_scaled_axis(w * dt_s);
        let translation = self.tool.translation.vector + self.tool.rotation * v * dt_s;
        self.tool = Isometry3::from_parts(Translation3::from(translation), rotation);
    }
}

/// Closes the loop for `ticks` ticks: the node sees the scene, its effort's solution
/// moves the tool. Records the Setpoint-to-GraspPoint distance when both exist.
pub fn close_loop<N: Node>(h: &mut Harness<N>, scene: &mut Scene, ticks: usize) -> Vec<Step> {
    let dt_s = 0.01;
    (0..ticks)
        .map(|_| {
            let p = scene.percepts(h.now_ns());
            let step = h.tick(&p);
            scene.step(&step.effort.solve(), dt_s);
            let (s, g) = (Feature::Setpoint.index(), Feature::GraspPoint.index());
            let both = |k: usize| scene.on_tool[k].is_some() || scene.in_world[k].is_some();
            if both(s) && both(g) {
                let d = scene.distance(Feature::Setpoint, Feature::GraspPoint);
                scene.history.push(d);
            }
            step
        })
        .collect()
}
