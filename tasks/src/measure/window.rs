//! Windows of a run by phase and time, shared by the meters that measure inside one.

use deft_framework::TraceRow;

use super::time_s;
use crate::spec::PeakAfterSpec;

/// Whether row `r` is in the phase `name`.
pub fn in_phase(phase_names: &[String], r: &TraceRow, name: &str) -> bool {
    r.phase
        .is_some_and(|i| phase_names.get(usize::from(i)).is_some_and(|n| n == name))
}

/// The rows from the window's `from_phase` first being entered (the first row for "")
/// to just before `until_phase` is first entered (the last row for ""), from `after`
/// on. A named phase never entered leaves the window empty at the start, open at the
/// end; an end entered before the start leaves it empty.
#[derive(Clone, Debug)]
pub struct PhaseWindow {
    spec: PeakAfterSpec,
    started: bool,
    ended: bool,
}

impl PhaseWindow {
    /// The window of `spec`, before the run.
    pub fn new(spec: &PeakAfterSpec) -> PhaseWindow {
        PhaseWindow {
            spec: spec.clone(),
            started: spec.from_phase.is_empty(),
            ended: false,
        }
    }

    /// Whether row `r`, the next of the run, is in the window.
    pub fn contains(&mut self, phase_names: &[String], r: &TraceRow) -> bool {
        let w = &self.spec;
        self.ended |= !w.until_phase.is_empty() && in_phase(phase_names, r, &w.until_phase);
        self.started |= !w.from_phase.is_empty() && in_phase(phase_names, r, &w.from_phase);
        self.started && !self.ended && time_s(r) >= w.after
    }
}
