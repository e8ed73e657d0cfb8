//! Quantities measured from a run's trace for the experiments of §2 and §3: sensor
//! signals in free motion and in contact, the force at the moment an event fired,
//! incipient-slip lead times, and localisation errors of the array algorithms and ICS;
//! and for §5, the force–displacement loop of a probe on a held object.
//! Each works on what the run recorded (percepts and ground truth per tick), so the
//! numbers come out of the simulation, not out of the metric; each is measured as the
//! run goes, row by row ([`meter`]), so judging a run needs none of its rows kept.

pub mod angle;
pub mod calibration;
pub mod localization;
pub mod meter;
pub mod signals;
pub mod slip;
pub mod stiffness;
pub mod window;

use deft_framework::{TraceRow, nanos_to_seconds};

/// Whether any finger truly touches something on this row.
pub fn in_contact(row: &TraceRow) -> bool {
    row.truth.contact_force_n.iter().any(|&f| f > 0.0)
}

/// Simulated time of a row, s.
pub fn time_s(row: &TraceRow) -> f64 {
    nanos_to_seconds(row.time_ns)
}
