//! Perception: raw sensor signals to contact location and force (§3).

pub mod ics;
pub mod localize;
