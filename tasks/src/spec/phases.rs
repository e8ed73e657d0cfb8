//! Specs of the phase machine.

use super::event::TransitionSpec;
use super::node::NodeSpec;
use crate::check::non_empty;
use crate::ron_struct;

ron_struct! {
    /// An event-driven phase machine (§1.2): runs one phase's node at a time and moves
    /// between phases on events. Guards are watched in every phase and win over the
    /// phase's own transitions. Leaving a phase halts its node before the next starts.
    /// A node failing in a phase with no `Failed` transition fails the task.
    PhasesSpec as "Phases" {
        /// Name of the phase to start in.
        start: String,
        /// The phases.
        phases: Vec<PhaseSpec>,
        /// `(event, target)` pairs watched in every phase; target is a phase name in
        /// quotes, `Succeed` or `Fail`.
        guards: Vec<TransitionSpec> = Vec::new(),
    }
}

ron_struct! {
    /// One phase: a node to run and the transitions out of it, first match wins.
    PhaseSpec as "Phase" {
        /// The phase's name, unique in its machine.
        #[check(non_empty)]
        name: String,
        /// The node run while the phase is active.
        run: NodeSpec,
        /// `(event, target)` pairs; target is a phase name in quotes, `Succeed` or `Fail`.
        on: Vec<TransitionSpec> = Vec::new(),
    }
}
