//! The experimenter's hand of §4.3.2's hand-off: where it is along its path, how firmly
//! it still holds, and when it lets go (the rule is on [`HumanConfig`]).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::config::{HumanConfig, HumanPath, RANDOM_PATH_TERMS, RandomPath, Waypoint};

/// One sinusoid of a random path: frequency (rad/s) and phase (rad).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Term {
    omega_rad_s: f64,
    phase_rad: f64,
}

/// Stream of the human path's random numbers (separate from every sensor's noise).
const PATH_STREAM: u64 = 0x0048_554d_414e;

/// Where the hand is: its displacement and rotation (a rotation vector about the hold
/// point, base) from where it presented the object, and their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HandOffset {
    /// Displacement, base, m.
    pub offset_m: Vector3<f64>,
    /// Rotation vector, base, rad.
    pub rotation_rad: Vector3<f64>,
    /// Velocity, base, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// Rate of the rotation vector, base, rad/s (the angular velocity for a rotation
    /// about a fixed axis; close to it for the small turns of a hand-off).
    pub angular_velocity_rad_s: Vector3<f64>,
}

/// The human hand and its release logic.
#[derive(Clone, Debug, PartialEq)]
pub struct Human {
    config: HumanConfig,
    terms: [[Term; RANDOM_PATH_TERMS]; 6],
    dwell_s: f64,
    release_elapsed_s: Option<f64>,
}

impl Human {
    /// The hand of a checked config, holding, its random path drawn from `seed`.
    pub fn new(config: &HumanConfig, seed: u64) -> Human {
        let mut human = Human {
            config: *config,
            terms: [[Term::default(); RANDOM_PATH_TERMS]; 6],
            dwell_s: 0.0,
            release_elapsed_s: None,
        };
        human.reset(seed);
        human
    }

    /// Holding again at the start of its path, the path redrawn from `seed`.
    pub fn reset(&mut self, seed: u64) {
        self.dwell_s = 0.0;
        self.release_elapsed_s = None;
        if let HumanPath::Random(r) = &self.config.path {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(PATH_STREAM);
            let top = std::f64::consts::TAU * r.bandwidth_hz;
            for axis in self.terms.iter_mut() {
                for term in axis.iter_mut() {
                    term.omega_rad_s = top * rng.random_range(0.3..1.0);
                    term.phase_rad = std::f64::consts::TAU * rng.random_range(0.0..1.0);
                }
            }
        }
    }

    /// The config.
    pub fn config(&self) -> &HumanConfig {
        &self.config
    }

    /// How firmly the hand still holds: 1 holding, falling to 0 as it opens.
    pub fn grip(&self) -> f64 {
        match self.release_elapsed_s {
            None => 1.0,
            Some(_) if self.config.release_duration_s <= 0.0 => 0.0,
            Some(t) => (1.0 - t / self.config.release_duration_s).max(0.0),
        }
    }

    /// Whether the hand has begun to let go.
    pub fn released(&self) -> bool {
        self.release_elapsed_s.is_some()
    }

    /// The hand's offset along its path at `time_s`.
    pub fn offset(&self, time_s: f64) -> HandOffset {
        match &self.config.path {
            HumanPath::Still => HandOffset::default(),
            HumanPath::Waypoints { points, len } => {
                waypoint_offset(&points[..(*len).min(points.len())], time_s)
            }
            HumanPath::Random(r) => self.random_offset(r, time_s),
        }
    }

    /// The hand's pose (its frame at the hold point, the object's axes as presented,
    /// moved along the path) at `time_s`, and its offset.
    pub fn hand_pose(&self, time_s: f64) -> (Isometry3<f64>, HandOffset) {
        let o = self.offset(time_s);
        (self.pose_at(&o), o)
    }

    /// The hand's pose (as [`Self::hand_pose`]) at offset `o` along its path.
    pub fn pose_at(&self, o: &HandOffset) -> Isometry3<f64> {
        let c = &self.config;
        let presented = c.presented_pose_in_base * Translation3::from(c.hold_point_in_object_m);
        Isometry3::from_parts(
            Translation3::from(presented.translation.vector + o.offset_m),
            UnitQuaternion::from_scaled_axis(o.rotation_rad) * presented.rotation,
        )
    }

    fn random_offset(&self, r: &RandomPath, time_s: f64) -> HandOffset {
        let t = time_s - r.start_s;
        if t <= 0.0 {
            return HandOffset::default();
        }
        // Fade in with smoothstep over one period of the bandwidth.
        let fade_s = 1.0 / r.bandwidth_hz;
        let (fade, fade_rate) = smoothstep(t / fade_s);
        let fade_rate = fade_rate / fade_s;
        let mut value = [0.0; 6];
        let mut rate = [0.0; 6];
        for (axis, terms) in self.terms.iter().enumerate() {
            let amplitude = if axis < 3 {
                r.translation_amplitude_m[axis]
            } else {
                r.rotation_amplitude_rad[axis - 3]
            } / RANDOM_PATH_TERMS as f64;
            let (mut s, mut ds) = (0.0, 0.0);
            for term in terms {
                let angle = term.omega_rad_s * t + term.phase_rad;
                s += amplitude * angle.sin();
                ds += amplitude * term.omega_rad_s * angle.cos();
            }
            value[axis] = fade * s;
            rate[axis] = fade * ds + fade_rate * s;
        }
        HandOffset {
            offset_m: Vector3::new(value[0], value[1], value[2]),
            rotation_rad: Vector3::new(value[3], value[4], value[5]),
            velocity_m_s: Vector3::new(rate[0], rate[1], rate[2]),
            angular_velocity_rad_s: Vector3::new(rate[3], rate[4], rate[5]),
        }
    }

    /// After a sub-step of `dt_s` whose fingertip normal forces were `normal_forces_n`
    /// (0 for a fingertip not touching): advances the release rule.
    pub fn finish(&mut self, normal_forces_n: [f64; 2], dt_s: f64) {
        if let Some(t) = &mut self.release_elapsed_s {
            *t += dt_s;
            return;
        }
        let threshold = self.config.release_normal_force_n;
        if normal_forces_n.iter().all(|f| *f >= threshold) {
            self.dwell_s += dt_s;
        } else {
            self.dwell_s = 0.0;
        }
        if self.dwell_s > 0.0 && self.dwell_s >= self.config.release_dwell_s - 1e-12 {
            self.release_elapsed_s = Some(0.0);
        }
    }
}

impl HandOffset {
    /// The offset a fraction `s` of the way from `self` to `to`, every component (and
    /// rate) interpolated linearly: `s = 0` gives `self`, `s = 1` gives `to` exactly.
    pub fn lerp(&self, to: &HandOffset, s: f64) -> HandOffset {
        HandOffset {
            offset_m: self.offset_m.lerp(&to.offset_m, s),
            rotation_rad: self.rotation_rad.lerp(&to.rotation_rad, s),
            velocity_m_s: self.velocity_m_s.lerp(&to.velocity_m_s, s),
            angular_velocity_rad_s: self
                .angular_velocity_rad_s
                .lerp(&to.angular_velocity_rad_s, s),
        }
    }
}

/// Smoothstep of `x` clamped to [0, 1], and its derivative.
fn smoothstep(x: f64) -> (f64, f64) {
    if x <= 0.0 {
        (0.0, 0.0)
    } else if x >= 1.0 {
        (1.0, 0.0)
    } else {
        (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x))
    }
}

/// The offset along scripted waypoints (after an implicit one at time 0 with no offset).
fn waypoint_offset(points: &[Waypoint], time_s: f64) -> HandOffset {
    let mut from = Waypoint::default();
    for to in points {
        if time_s < to.time_s {
            let span = to.time_s - from.time_s;
            let (s, ds) = smoothstep((time_s - from.time_s) / span);
            let ds = ds / span;
            return HandOffset {
                offset_m: from.offset_m.lerp(&to.offset_m, s),
                rotation_rad: from.rotation_rad.lerp(&to.rotation_rad, s),
                velocity_m_s: (to.offset_m - from.offset_m) * ds,
                angular_velocity_rad_s: (to.rotation_rad - from.rotation_rad) * ds,
            };
        }
        from = *to;
    }
    HandOffset {
        offset_m: from.offset_m,
        rotation_rad: from.rotation_rad,
        ..HandOffset::default()
    }
}
