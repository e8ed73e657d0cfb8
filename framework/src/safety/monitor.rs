//! [`SafetyMonitor`]: checks one tick's percepts against the limits.

use nalgebra::Vector3;

use super::limits::{Limit, SafetyLimits, SafetyStop};
use crate::percepts::{N_FINGERS, Percepts};
use crate::time::{Nanos, nanos_to_seconds};

/// A tool velocity estimate: the difference of two successive tool-pose samples, placed
/// at the midpoint of their sample times.
#[derive(Clone, Copy, Debug)]
struct VelocityEstimate {
    velocity_m_s: Vector3<f64>,
    at_ns: f64,
}

/// Checks sensed percepts against [`SafetyLimits`], tick by tick.
///
/// Speed and acceleration are differenced from the tool-pose samples themselves (their
/// sample times, not the control ticks), and only when a new sample arrives: a held
/// sample says nothing new about motion. It keeps the last two samples' worth of state
/// in fixed fields, so checking allocates nothing.
#[derive(Clone, Debug)]
pub struct SafetyMonitor {
    limits: SafetyLimits,
    last_position: Option<(Vector3<f64>, Nanos)>,
    last_velocity: Option<VelocityEstimate>,
}

impl SafetyMonitor {
    /// A monitor holding a run to `limits`.
    pub fn new(limits: SafetyLimits) -> Self {
        SafetyMonitor {
            limits,
            last_position: None,
            last_velocity: None,
        }
    }

    /// The limits it holds the run to.
    pub fn limits(&self) -> &SafetyLimits {
        &self.limits
    }

    /// Checks this tick's percepts: the first limit crossed, if any. A non-finite sensed
    /// value on a limited channel counts as crossing it: the layer cannot vouch for a
    /// quantity it cannot read.
    pub fn check(&mut self, percepts: &Percepts) -> Option<SafetyStop> {
        let l = self.limits;
        let stop = |limit, value: f64, max: Option<f64>| match max {
            Some(max) if value > max || value.is_nan() => Some(SafetyStop {
                limit,
                value,
                max,
                time_ns: percepts.time_ns,
            }),
            _ => None,
        };
        let mut fingers = [None; N_FINGERS];
        for (i, finger) in percepts.fingers.iter().enumerate() {
            fingers[i] = finger.contact_force_n.map(|s| s.value.abs());
            if let Some(f) = fingers[i]
                && let Some(s) = stop(Limit::ContactForce(i), f, l.contact_force_n)
            {
                return Some(s);
            }
        }
        if let [Some(a), Some(b)] = fingers
            && let Some(s) = stop(Limit::GripForce, a.min(b), l.grip_force_n)
        {
            return Some(s);
        }
        if let Some(w) = percepts.wrist {
            let force = stop(Limit::WristForce, w.value.force_n.norm(), l.wrist_force_n);
            let torque = stop(
                Limit::WristTorque,
                w.value.torque_nm.norm(),
                l.wrist_torque_nm,
            );
            if let Some(s) = force.or(torque) {
                return Some(s);
            }
        }
        let (speed, acceleration) = self.tool_motion(percepts);
        if let Some(v) = speed
            && let Some(s) = stop(Limit::ToolSpeed, v, l.tool_speed_m_s)
        {
            return Some(s);
        }
        acceleration.and_then(|a| stop(Limit::ToolAcceleration, a, l.tool_acceleration_m_s2))
    }

    /// The tool's speed and acceleration from a fresh tool-pose sample (`None` while the
    /// sample is held, or before there are enough samples to difference).
    fn tool_motion(&mut self, percepts: &Percepts) -> (Option<f64>, Option<f64>) {
        let Some(tool) = percepts.tool.filter(|t| t.fresh) else {
            return (None, None);
        };
        let position = tool.value.position_m();
        let previous = self.last_position.replace((position, tool.sampled_ns));
        let Some((p0, t0)) = previous.filter(|&(_, t0)| tool.sampled_ns > t0) else {
            return (None, None);
        };
        let dt_s = nanos_to_seconds(tool.sampled_ns - t0);
        let estimate = VelocityEstimate {
            velocity_m_s: (position - p0) / dt_s,
            at_ns: (tool.sampled_ns as f64 + t0 as f64) / 2.0,
        };
        let acceleration = self.last_velocity.replace(estimate).map(|v0| {
            let dt_s = (estimate.at_ns - v0.at_ns) * 1e-9;
            (estimate.velocity_m_s - v0.velocity_m_s).norm() / dt_s
        });
        (Some(estimate.velocity_m_s.norm()), acceleration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::percepts::{ToolState, Wrench};
    use crate::sample::Stamped;
    use nalgebra::Isometry3;

    fn stamped<T>(value: T, sampled_ns: Nanos, fresh: bool) -> Option<Stamped<T>> {
        Some(Stamped {
            value,
            sampled_ns,
            fresh,
        })
    }

    fn tool_at(x_m: f64, sampled_ns: Nanos, fresh: bool) -> Percepts {
        Percepts {
            time_ns: sampled_ns,
            tool: stamped(
                ToolState {
                    pose_in_base: Isometry3::translation(x_m, 0.0, 0.0),
                    opening_m: 0.0,
                },
                sampled_ns,
                fresh,
            ),
            ..Percepts::default()
        }
    }

    const MS: Nanos = 1_000_000;

    #[test]
    fn each_force_limit_names_itself_with_value_and_limit() {
        let limits = SafetyLimits {
            contact_force_n: Some(3.0),
            grip_force_n: Some(2.0),
            wrist_force_n: Some(10.0),
            wrist_torque_nm: Some(1.0),
            ..SafetyLimits::default()
        };
        let mut p = Percepts::default();
        let check = |p: &Percepts| SafetyMonitor::new(limits).check(p);
        assert_eq!(check(&p), None, "nothing sensed, nothing crossed");
        p.fingers[0].contact_force_n = stamped(1.5, 0, true);
        p.fingers[1].contact_force_n = stamped(3.2, 0, true);
        let stop = check(&p).unwrap();
        assert_eq!(
            (stop.limit, stop.value, stop.max),
            (Limit::ContactForce(1), 3.2, 3.0)
        );
        // Both fingers at 2.5 N: each under the contact limit, the squeeze over the grip's.
        p.fingers[0].contact_force_n = stamped(2.5, 0, true);
        p.fingers[1].contact_force_n = stamped(2.6, 0, true);
        let stop = check(&p).unwrap();
        assert_eq!((stop.limit, stop.value), (Limit::GripForce, 2.5));
        p.fingers = Default::default();
        let wrench = |f: f64, t: f64| Wrench {
            force_n: Vector3::new(0.0, f, 0.0),
            torque_nm: Vector3::new(t, 0.0, 0.0),
        };
        p.wrist = stamped(wrench(9.0, 0.9), 0, true);
        assert_eq!(check(&p), None, "under both wrist limits");
        p.wrist = stamped(wrench(-11.0, 0.0), 0, true);
        assert_eq!(check(&p).unwrap().limit, Limit::WristForce);
        p.wrist = stamped(wrench(0.0, -1.5), 0, true);
        assert_eq!(check(&p).unwrap().limit, Limit::WristTorque);
    }

    #[test]
    fn a_non_finite_reading_on_a_limited_channel_stops_the_run() {
        let limits = SafetyLimits {
            contact_force_n: Some(3.0),
            ..SafetyLimits::default()
        };
        let mut p = Percepts::default();
        p.fingers[0].contact_force_n = stamped(f64::NAN, 0, true);
        let stop = SafetyMonitor::new(limits).check(&p).unwrap();
        assert_eq!(stop.limit, Limit::ContactForce(0));
        assert!(stop.value.is_nan());
        // Unlimited, it is not this layer's business.
        assert_eq!(SafetyMonitor::new(SafetyLimits::default()).check(&p), None);
    }

    #[test]
    fn speed_and_acceleration_come_from_fresh_tool_samples_only() {
        let limits = SafetyLimits {
            tool_speed_m_s: Some(0.5),
            tool_acceleration_m_s2: Some(20.0),
            ..SafetyLimits::default()
        };
        let mut m = SafetyMonitor::new(limits);
        // 0.4 m/s from rest: the first difference is a speed, the second a zero
        // acceleration (constant speed).
        assert_eq!(m.check(&tool_at(0.0, 0, true)), None);
        assert_eq!(m.check(&tool_at(0.004, 10 * MS, true)), None);
        // A held sample at a later tick is not motion.
        let mut held = tool_at(0.004, 10 * MS, false);
        held.time_ns = 15 * MS;
        assert_eq!(m.check(&held), None);
        assert_eq!(m.check(&tool_at(0.008, 20 * MS, true)), None);
        // Speeding up to 0.6 m/s in 10 ms: 20 m/s², at the acceleration limit, but the
        // speed crosses its limit.
        let stop = m.check(&tool_at(0.014, 30 * MS, true)).unwrap();
        assert_eq!(stop.limit, Limit::ToolSpeed);
        assert!((stop.value - 0.6).abs() < 1e-9, "{}", stop.value);
        assert_eq!(stop.time_ns, 30 * MS);
    }

    #[test]
    fn an_abrupt_change_of_speed_crosses_the_acceleration_limit() {
        let limits = SafetyLimits {
            tool_acceleration_m_s2: Some(5.0),
            ..SafetyLimits::default()
        };
        let mut m = SafetyMonitor::new(limits);
        for (x, t) in [(0.0, 0), (0.001, 10), (0.002, 20)] {
            assert_eq!(m.check(&tool_at(x, t * MS, true)), None);
        }
        // From 0.1 to 0.2 m/s between estimates 10 ms apart: 10 m/s².
        let stop = m.check(&tool_at(0.004, 30 * MS, true)).unwrap();
        assert_eq!(stop.limit, Limit::ToolAcceleration);
        assert!((stop.value - 10.0).abs() < 1e-6, "{}", stop.value);
    }
}
