//! The two fingers and their servo: the part of the planar hand the plant composes with
//! the world.

use nalgebra::{Matrix2, Vector2};

use deft_framework::{Command, Nanos};

use super::config::{HandConfig, HandConfigError};
use super::linkage::Unreachable;
use super::one_finger::Finger;
use super::sensing::JointReading;
use super::servo::Servo;
use crate::hand::tip::{TipLoad, TipState};

/// The fingers of the planar hand with their servo.
#[derive(Clone, Debug)]
pub struct Hand {
    config: HandConfig,
    tip_radius_m: [f64; 2],
    fingers: [Finger; 2],
    servo: Servo,
    readings: [JointReading; 2],
    measured: [TipState; 2],
}

impl Hand {
    /// The hand for `config` (which [`HandConfig::check`] should have accepted; a bad one
    /// gives a hand that misbehaves but does not panic) with fingertip contact circles of
    /// `tip_radius_m`, at home and at rest.
    pub fn new(config: &HandConfig, tip_radius_m: [f64; 2]) -> Hand {
        let fingers = [Finger::new(config, 0), Finger::new(config, 1)];
        let readings = [0, 1].map(|i| JointReading {
            q_rad: fingers[i].drive.q_rad,
            qd_rad_s: Vector2::zeros(),
        });
        let measured = [0, 1].map(|i| fingers[i].measured_tip(&readings[i]));
        Hand {
            config: *config,
            tip_radius_m,
            fingers,
            servo: Servo::default(),
            readings,
            measured,
        }
    }

    /// Places the tips (IK) at rest and seeds the sensors. Err if out of reach.
    pub fn reset(
        &mut self,
        tip_centres_m: [Vector2<f64>; 2],
        seed: u64,
    ) -> Result<(), HandConfigError> {
        const FIELDS: [&str; 2] = ["tip_centres_m[0]", "tip_centres_m[1]"];
        let mut q = [Vector2::zeros(); 2];
        for i in 0..2 {
            q[i] = self.fingers[i]
                .linkage
                .inverse(tip_centres_m[i])
                .map_err(|why| HandConfigError {
                    field: FIELDS[i],
                    value: format!("{:?}", tip_centres_m[i].as_slice()),
                    requirement: match why {
                        Unreachable::TooFar => "is beyond the finger's reach (elbow-angle limit)",
                        Unreachable::TooClose => "is too close to the finger's motor axis to reach",
                        Unreachable::NotFinite => "must be finite",
                    },
                })?;
        }
        for (i, finger) in self.fingers.iter_mut().enumerate() {
            finger.drive = super::drive::Drive::at_rest(q[i]);
            finger.sensors.reset(seed);
            self.readings[i] = JointReading {
                q_rad: q[i],
                qd_rad_s: Vector2::zeros(),
            };
            self.measured[i] = finger.measured_tip(&self.readings[i]);
        }
        self.servo.reset();
        Ok(())
    }

    /// One physics step of `dt_s` at time `now_ns`: runs the servo if a servo tick falls
    /// due, then integrates the drives under the world's loads.
    pub fn step(&mut self, now_ns: Nanos, dt_s: f64, command: &Command, loads: &[TipLoad; 2]) {
        if self.servo.due(now_ns, self.config.servo.period_ns) {
            // The Jacobian at the measured angles serves both the measured tip velocity
            // and τ = Jᵀ·f.
            let mut jacobians = [Matrix2::zeros(); 2];
            for (i, finger) in self.fingers.iter_mut().enumerate() {
                let reading = finger.sensors.sample(finger.drive.q_rad);
                (self.measured[i], jacobians[i]) =
                    finger.tip_and_jacobian_for(reading.q_rad, reading.qd_rad_s);
                self.readings[i] = reading;
            }
            let force_n = self.servo.tick(
                &self.config.servo,
                command,
                &self.measured,
                &self.tip_radius_m,
            );
            for ((finger, jacobian), force) in self.fingers.iter_mut().zip(&jacobians).zip(force_n)
            {
                finger.command_tip_force_through(jacobian, force);
            }
        }
        for (finger, load) in self.fingers.iter_mut().zip(loads) {
            finger.step(load.force_on_tip_n, dt_s);
        }
    }

    /// The true fingertips.
    pub fn tips(&self) -> [TipState; 2] {
        [self.fingers[0].tip(), self.fingers[1].tip()]
    }

    /// The fingertips from the joint sensors, as the servo saw them at its last tick.
    pub fn measured_tips(&self) -> [TipState; 2] {
        self.measured
    }

    /// The force each motor pair exerts at its true fingertip, base frame, N: the servo's
    /// request after saturation and quantisation, held since the last tick.
    pub fn commanded_tip_forces_n(&self) -> [Vector2<f64>; 2] {
        [
            self.fingers[0].motor_tip_force_n(),
            self.fingers[1].motor_tip_force_n(),
        ]
    }

    /// The config the hand was built with.
    pub fn config(&self) -> &HandConfig {
        &self.config
    }

    /// The fingertip contact radii the controller uses, m.
    pub fn tip_radius_m(&self) -> [f64; 2] {
        self.tip_radius_m
    }

    /// Finger `i`'s joint state (truth), for traces and tests.
    pub fn finger(&self, i: usize) -> &Finger {
        &self.fingers[i.min(1)]
    }

    /// The servo's state (set-points, desired object pose, last estimate).
    pub fn servo(&self) -> &Servo {
        &self.servo
    }

    /// The servo's state, to perturb set-points in tests.
    #[cfg(test)]
    pub(crate) fn servo_mut(&mut self) -> &mut Servo {
        &mut self.servo
    }
}
