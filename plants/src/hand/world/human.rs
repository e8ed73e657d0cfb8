//! The experimenter's hand (§5.5.3): it holds the object compliantly at a presented
//! pose, optionally moving it, and lets go once the robot holds the object (the rule is
//! on [`HumanConfig`]).

use nalgebra::{Isometry2, Matrix2, Vector2};

use super::body::{LinearLoad, PointSpring};
use super::config::HumanConfig;

/// The human hand and its release logic.
#[derive(Clone, Debug, PartialEq)]
pub struct Human {
    config: HumanConfig,
    dwell_s: f64,
    release_elapsed_s: Option<f64>,
}

impl Human {
    /// The hand of a checked config, holding.
    pub fn new(config: &HumanConfig) -> Human {
        Human {
            config: *config,
            dwell_s: 0.0,
            release_elapsed_s: None,
        }
    }

    /// Holding again, the dwell forgotten.
    pub fn reset(&mut self) {
        self.dwell_s = 0.0;
        self.release_elapsed_s = None;
    }

    /// How firmly the hand still holds: 1 holding, falling to 0 as it opens.
    pub fn grip(&self) -> f64 {
        match self.release_elapsed_s {
            None => 1.0,
            Some(_) if self.config.release_duration_s <= 0.0 => 0.0,
            Some(t) => (1.0 - t / self.config.release_duration_s).max(0.0),
        }
    }

    /// Whether the hand holds the object at all.
    pub fn holds(&self) -> bool {
        self.grip() > 0.0
    }

    /// The pose the hand holds the object's frame at, and its velocity and angular
    /// velocity, at `time_s`.
    pub fn target(&self, time_s: f64) -> (Isometry2<f64>, Vector2<f64>, f64) {
        let base = self.config.presented_pose;
        let Some(m) = &self.config.motion else {
            return (base, Vector2::zeros(), 0.0);
        };
        let s = ((time_s - m.start_s) / m.duration_s).clamp(0.0, 1.0);
        let moving = time_s >= m.start_s && time_s < m.start_s + m.duration_s;
        let pose = Isometry2::new(
            base.translation.vector + m.displacement_m * s,
            base.rotation.angle() + m.rotation_rad * s,
        );
        if moving {
            (
                pose,
                m.displacement_m / m.duration_s,
                m.rotation_rad / m.duration_s,
            )
        } else {
            (pose, Vector2::zeros(), 0.0)
        }
    }

    /// Adds the hand's springs for this step, the object's frame being at
    /// `object_in_base` with its origin `r_m` from the centre of mass.
    pub fn add_load(
        &self,
        time_s: f64,
        object_in_base: &Isometry2<f64>,
        r_m: &Vector2<f64>,
        dt_s: f64,
        load: &mut LinearLoad,
    ) {
        let grip = self.grip();
        if grip <= 0.0 {
            return;
        }
        let c = &self.config;
        let (target, velocity, rate) = self.target(time_s);
        let offset = object_in_base.translation.vector - target.translation.vector;
        PointSpring::new(
            r_m,
            &offset,
            &velocity,
            &(Matrix2::identity() * (grip * c.translational_stiffness_n_m)),
            &(Matrix2::identity() * (grip * c.translational_damping_n_s_m)),
            dt_s,
        )
        .add_to(load);
        let error = (object_in_base.rotation * target.rotation.inverse()).angle();
        load.add_angular_spring(
            error,
            rate,
            grip * c.rotational_stiffness_n_m_rad,
            grip * c.rotational_damping_n_m_s_rad,
            dt_s,
        );
    }

    /// After a step of `dt_s` whose fingertip normal forces were `tip_normal_forces_n`
    /// (0 for a tip not touching): advances the release rule.
    pub fn finish(&mut self, tip_normal_forces_n: [f64; 2], dt_s: f64) {
        if let Some(t) = &mut self.release_elapsed_s {
            *t += dt_s;
            return;
        }
        let threshold = self.config.release_normal_force_n;
        if tip_normal_forces_n.iter().all(|f| *f >= threshold) {
            self.dwell_s += dt_s;
        } else {
            self.dwell_s = 0.0;
        }
        if self.dwell_s >= self.config.release_dwell_s - 1e-12 && self.dwell_s > 0.0 {
            self.release_elapsed_s = Some(0.0);
        }
    }
}
