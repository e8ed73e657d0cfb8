//! The hand's servo: on each tick (500 Hz by default) it samples the joint sensors and,
//! from that measured state only, computes each tip's force under the command's mode and
//! the joint torques `τ = Jᵀ·f` (Jacobian at the measured angles), which the amplifiers
//! then hold until the next tick (zero-order hold).
//!
//! Modes: `Velocity` runs the fingertip velocity servo ([`super::tip_stiffness`]);
//! `ObjectStiffness` the Cartesian object stiffness controller
//! ([`super::object_stiffness`]). The hand does not offer `ForceFloat` (it has no wrist
//! sensor); should it arrive anyway, the fingers servo the command's velocity. Entering a
//! mode from another starts it from the measured state: the velocity servo holds the
//! tips where they are, the stiffness controller holds the object where it is.

use nalgebra::Vector2;
use serde::Serialize;

use deft_framework::{Command, ControlMode, ModeKind, Nanos};

use super::object_stiffness::ObjectStiffnessServo;
use super::tip_stiffness::{TipStiffnessConfig, TipVelocityServo};
use crate::hand::tip::TipState;

/// The servo's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ServoConfig {
    /// Servo period, ns (> 0). Default 2 ms (500 Hz, §5.4.4).
    pub period_ns: Nanos,
    /// The fingertip stiffness controller under velocity commands.
    pub tip_stiffness: TipStiffnessConfig,
}

impl Default for ServoConfig {
    fn default() -> Self {
        ServoConfig {
            period_ns: 2_000_000,
            tip_stiffness: TipStiffnessConfig::default(),
        }
    }
}

/// The servo's state between ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Servo {
    /// When the next tick falls due, ns (`None`: at the next step).
    next_tick_ns: Option<Nanos>,
    /// The mode of the last tick (`None` before the first).
    mode: Option<ModeKind>,
    /// The velocity servo's set-points.
    pub velocity: TipVelocityServo,
    /// The object stiffness controller's state.
    pub object: ObjectStiffnessServo,
}

impl Servo {
    /// Forgets the mode and schedules a tick for the next step.
    pub fn reset(&mut self) {
        *self = Servo::default();
    }

    /// Whether a tick falls due at `now_ns`; if so, schedules the next one a period on
    /// (or a period after `now_ns` if the caller skipped ticks).
    pub fn due(&mut self, now_ns: Nanos, period_ns: Nanos) -> bool {
        let due = self.next_tick_ns.is_none_or(|next| now_ns >= next);
        if due {
            let period = period_ns.max(1);
            let next = self
                .next_tick_ns
                .map_or(now_ns, |n| n)
                .saturating_add(period);
            self.next_tick_ns = Some(if next <= now_ns {
                now_ns.saturating_add(period)
            } else {
                next
            });
        }
        due
    }

    /// One tick: the force each tip should exert, base frame, N.
    pub fn tick(
        &mut self,
        config: &ServoConfig,
        command: &Command,
        measured: &[TipState; 2],
        tip_radius_m: &[f64; 2],
    ) -> [Vector2<f64>; 2] {
        let period_s = config.period_ns as f64 * 1e-9;
        let kind = command.mode.kind();
        let entering = self.mode != Some(kind);
        self.mode = Some(kind);
        match &command.mode {
            ControlMode::ObjectStiffness(params) => {
                if entering {
                    self.object.enter(params, measured, tip_radius_m);
                }
                self.object
                    .tick(params, command, measured, tip_radius_m, period_s)
            }
            ControlMode::Velocity | ControlMode::ForceFloat { .. } => {
                if entering {
                    self.velocity.enter(measured);
                }
                self.velocity
                    .tick(&config.tip_stiffness, command, measured, period_s)
            }
        }
    }
}
