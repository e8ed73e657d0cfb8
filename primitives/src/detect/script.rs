//! Scripted percepts for the detectors' unit tests.

use deft_framework::{N_STRESS_STRIPS, Nanos, Percepts, Stamped, Status};

/// Control period of the scripts: 2 ms (the planar hand's 500 Hz servo, §5.4.4).
pub const PERIOD_NS: Nanos = 2_000_000;

/// What the scripts report as the node's status.
pub const RUNNING: Status = Status::Running;

/// The tick index of time `t`.
pub fn tick(t: Nanos) -> u64 {
    t / PERIOD_NS
}

/// The first tick that fired.
pub fn first(fired: &[bool]) -> Option<usize> {
    fired.iter().position(|&f| f)
}

/// Sets finger `i`'s normal force, N.
pub fn set_finger_force(p: &mut Percepts, i: usize, force_n: f64, sampled_ns: Nanos, fresh: bool) {
    p.fingers[i].contact_force_n = Some(Stamped {
        value: force_n,
        sampled_ns,
        fresh,
    });
}

/// Sets finger `i`'s stress-rate strips, V.
pub fn set_stress_rate(
    p: &mut Percepts,
    i: usize,
    v: [f64; N_STRESS_STRIPS],
    sampled_ns: Nanos,
    fresh: bool,
) {
    p.fingers[i].stress_rate_v = Some(Stamped {
        value: v,
        sampled_ns,
        fresh,
    });
}
