//! Which sensed channels a task may act on. The control loop withholds from the task
//! (sets to `None`) every channel whose sample is not finite or too old, so that no NaN
//! and no stale value reaches a command: primitives hold when a channel they use is
//! missing, as they do before its first sample, and a task that must react says so
//! with a `Stale(sensor, max_age)` event. The trace keeps what the plant delivered.

use super::channel::{self, Op};
use super::{Percepts, SensorSet};
use crate::plant::SensorSpec;
use crate::time::Nanos;

/// How many sample periods beyond its latency a sample may age before it is too old: a
/// channel delivers one every period, so four missed in a row is a sensor that has
/// stopped, not one that is slow.
pub const MISSED_SAMPLES: u64 = 4;

/// The oldest a sample of `sensor` may be, ns, for a loop ticking every
/// `control_period_ns`: its latency, [`MISSED_SAMPLES`] sample periods and a control
/// period (the tick may fall just before a delivery).
pub fn max_age_ns(sensor: &SensorSpec, control_period_ns: Nanos) -> Nanos {
    sensor
        .rate
        .latency_ns
        .saturating_add(sensor.rate.period_ns.saturating_mul(MISSED_SAMPLES))
        .saturating_add(control_period_ns)
}

/// Withholds from `percepts` every channel of `sensors` whose sample is not finite or
/// is older than [`max_age_ns`]; returns the sensors withheld.
pub fn withhold_untrusted(
    percepts: &mut Percepts,
    sensors: &[SensorSpec],
    control_period_ns: Nanos,
) -> SensorSet {
    let mut withheld = SensorSet::EMPTY;
    for sensor in sensors {
        let state = channel::state(sensor.kind, percepts);
        let too_old = state.oldest_sampled_ns.is_some_and(|sampled_ns| {
            percepts.time_ns.saturating_sub(sampled_ns) > max_age_ns(sensor, control_period_ns)
        });
        if !state.finite || too_old {
            channel::apply(sensor.kind, percepts, Op::Clear);
            withheld = withheld.union(SensorSet::of(&[sensor.kind]));
        }
    }
    withheld
}
