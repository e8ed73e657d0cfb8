//! The probe on the two-axis force sensor (§5.3.2) and the experimenter's scripted
//! cycle: push until the sensor reads `+F_max`, pull back until `−F_max`, push until it
//! reads zero, stop.

use nalgebra::{Matrix2, Vector2, Vector3};

use super::body::{LinearLoad, PointSpring};
use super::config::ProbeConfig;

/// Where the probe is in its cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ProbePhase {
    /// Not yet attached (before `start_s`).
    #[default]
    Waiting,
    /// Moving along its direction until the sensor reads `+max_force_n`.
    Pushing,
    /// Moving back until it reads `−max_force_n`.
    Pulling,
    /// Moving forward again until it reads zero.
    Returning,
    /// Stopped, still attached.
    Done,
}

/// The probe's state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProbeState {
    /// Phase of the cycle.
    pub phase: ProbePhase,
    /// The probe's travel along its direction since it attached, m.
    pub travel_m: f64,
    /// The sensor's end of the attachment, base, m.
    pub anchor_in_base_m: Vector2<f64>,
    /// The sensor's reading: the force the probe puts on the object, base, N.
    pub force_n: Vector2<f64>,
}

/// The probe and its script.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    config: ProbeConfig,
    direction: Vector2<f64>,
    stiffness: Matrix2<f64>,
    damping: Matrix2<f64>,
    state: ProbeState,
    spring: Option<PointSpring>,
}

impl Probe {
    /// The probe of a checked config.
    pub fn new(config: &ProbeConfig) -> Probe {
        let d = config.direction_in_base.normalize();
        let along = d * d.transpose();
        let across = Matrix2::identity() - along;
        let lateral_ratio = config.lateral_stiffness_n_m / config.axial_stiffness_n_m;
        Probe {
            config: *config,
            direction: d,
            stiffness: along * config.axial_stiffness_n_m + across * config.lateral_stiffness_n_m,
            damping: (along + across * lateral_ratio) * config.damping_n_s_m,
            state: ProbeState::default(),
            spring: None,
        }
    }

    /// Back to waiting, unattached.
    pub fn reset(&mut self) {
        self.state = ProbeState::default();
        self.spring = None;
    }

    /// The probe's state.
    pub fn state(&self) -> &ProbeState {
        &self.state
    }

    /// The attachment point, object frame, m.
    pub fn point_in_object_m(&self) -> Vector2<f64> {
        self.config.point_in_object_m
    }

    fn velocity_m_s(&self) -> Vector2<f64> {
        let speed = self.config.speed_m_s;
        match self.state.phase {
            ProbePhase::Pushing | ProbePhase::Returning => self.direction * speed,
            ProbePhase::Pulling => -self.direction * speed,
            ProbePhase::Waiting | ProbePhase::Done => Vector2::zeros(),
        }
    }

    /// Adds the probe's spring for this step: the attachment point is `point_m` (base),
    /// `r_m` from the centre of mass. At `time_s ≥ start_s` a waiting probe attaches
    /// there, unstretched.
    pub fn add_load(
        &mut self,
        time_s: f64,
        point_m: &Vector2<f64>,
        r_m: &Vector2<f64>,
        dt_s: f64,
        load: &mut LinearLoad,
    ) {
        if self.state.phase == ProbePhase::Waiting {
            if time_s + 0.5 * dt_s < self.config.start_s {
                self.spring = None;
                self.state.anchor_in_base_m = *point_m;
                return;
            }
            self.state.phase = ProbePhase::Pushing;
            self.state.anchor_in_base_m = *point_m;
        }
        let spring = PointSpring::new(
            r_m,
            &(point_m - self.state.anchor_in_base_m),
            &self.velocity_m_s(),
            &self.stiffness,
            &self.damping,
            dt_s,
        );
        spring.add_to(load);
        self.spring = Some(spring);
    }

    /// After the solve: the sensor reading, the probe moved, the script advanced.
    pub fn finish(&mut self, twist: &Vector3<f64>, dt_s: f64) {
        let Some(spring) = &self.spring else {
            return;
        };
        self.state.force_n = spring.force_n(twist);
        let v = self.velocity_m_s();
        self.state.anchor_in_base_m += v * dt_s;
        self.state.travel_m += v.dot(&self.direction) * dt_s;
        let reading = self.state.force_n.dot(&self.direction);
        let f_max = self.config.max_force_n;
        self.state.phase = match self.state.phase {
            ProbePhase::Pushing if reading >= f_max => ProbePhase::Pulling,
            ProbePhase::Pulling if reading <= -f_max => ProbePhase::Returning,
            ProbePhase::Returning if reading >= 0.0 => ProbePhase::Done,
            phase => phase,
        };
    }
}
