//! `Phases`: the event-driven phase machine of §1.2 and §4.2.2 (approach, load,
//! manipulate, insert, …), with whole-task guards.

mod form;
mod graph;

pub use form::{PhaseForm, PhasesForm, TargetForm};

use crate::effort::Effort;
use crate::event_kind::{EventKind, EventSet};
use crate::events::Detector;
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Where a transition leads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Enter the phase with this index.
    Phase(usize),
    /// End the phase machine as done.
    Succeed,
    /// End the phase machine as failed.
    Fail,
}

/// A detector and where its event leads.
pub struct Transition {
    /// Raises the event.
    pub detector: Box<dyn Detector>,
    /// Where the machine goes when it fires.
    pub target: Target,
}

/// One named phase: a node to run and the transitions out of it, in priority order.
pub struct Phase {
    /// The phase's name (`approach`, `grasp`, …).
    pub name: String,
    /// The node that runs while the phase is active.
    pub node: Box<dyn Node>,
    /// Transitions out, first match wins.
    pub on: Vec<Transition>,
}

/// A phase names a target that does not exist.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PhasesError {
    /// The machine has no phases.
    #[error("a phase machine needs at least one phase")]
    Empty,
    /// A target index is out of range.
    #[error(
        "transition {transition} of phase {phase} targets phase {target}, which does not exist"
    )]
    NoSuchTarget {
        /// Phase index (`None` for a guard).
        phase: usize,
        /// Transition index within the phase.
        transition: usize,
        /// The bad target index.
        target: usize,
    },
}

/// Runs one phase's node at a time and moves between phases on events.
///
/// Each tick, *before* the active node is ticked, every detector of the guards and of
/// the active phase is asked whether its event is happening (with the node's status
/// from the previous tick, which is how `Done` and `Failed` become events). The first
/// guard that fires wins, else the first transition of the phase. On a transition the
/// active node is halted before the next phase's node is started, the new phase's
/// detectors are reset, and the new node is ticked in the same tick.
///
/// A node that fails in a phase with no transition on `Failed` fails the whole machine
/// (an unhandled failure must not be silently held). At most one transition is taken per
/// tick, so a cycle of instantly-true events cannot spin.
pub struct Phases {
    phases: Vec<Phase>,
    guards: Vec<Transition>,
    start: usize,
    active: usize,
    last_status: Status,
    outcome: Option<Status>,
    handles_failure: Vec<bool>,
}

impl Phases {
    /// A phase machine starting in `phases[start]`.
    pub fn new(
        phases: Vec<Phase>,
        start: usize,
        guards: Vec<Transition>,
    ) -> Result<Self, PhasesError> {
        if phases.is_empty() {
            return Err(PhasesError::Empty);
        }
        let n = phases.len();
        if start >= n {
            return Err(PhasesError::NoSuchTarget {
                phase: start,
                transition: 0,
                target: start,
            });
        }
        let all = phases
            .iter()
            .enumerate()
            .flat_map(|(p, ph)| ph.on.iter().enumerate().map(move |(t, tr)| (p, t, tr)));
        for (phase, transition, tr) in
            all.chain(guards.iter().enumerate().map(|(t, tr)| (usize::MAX, t, tr)))
        {
            if let Target::Phase(target) = tr.target
                && target >= n
            {
                return Err(PhasesError::NoSuchTarget {
                    phase,
                    transition,
                    target,
                });
            }
        }
        let handles_failure = phases
            .iter()
            .map(|p| p.on.iter().any(|t| t.detector.kind() == EventKind::FAILED))
            .collect();
        Ok(Phases {
            phases,
            guards,
            start,
            active: start,
            last_status: Status::Running,
            outcome: None,
            handles_failure,
        })
    }

    /// Index of the active phase.
    pub fn active(&self) -> usize {
        self.active
    }

    fn enter(&mut self, index: usize, ctx: &TickContext) {
        self.active = index;
        self.last_status = Status::Running;
        let phase = &mut self.phases[index];
        for t in &mut phase.on {
            t.detector.reset(ctx);
        }
        phase.node.start(ctx);
    }

    /// Asks every detector (guards first); returns the first target that fired.
    fn detect(&mut self, ctx: &TickContext) -> Option<Target> {
        let status = self.last_status;
        let mut fired = EventSet::EMPTY;
        let mut first = None;
        let phase = &mut self.phases[self.active];
        for t in self.guards.iter_mut().chain(phase.on.iter_mut()) {
            if t.detector.detect(ctx, status) {
                fired.insert(t.detector.kind());
                first.get_or_insert(t.target);
            }
        }
        ctx.log.note_events(fired);
        first
    }
}

impl Node for Phases {
    fn name(&self) -> &'static str {
        "Phases"
    }

    fn needs(&self) -> Needs {
        let nodes = self.phases.iter().map(|p| p.node.needs());
        let detectors = self
            .phases
            .iter()
            .flat_map(|p| p.on.iter())
            .chain(self.guards.iter())
            .map(|t| t.detector.needs());
        nodes.chain(detectors).fold(Needs::NONE, Needs::union)
    }

    fn start(&mut self, ctx: &TickContext) {
        self.outcome = None;
        for g in &mut self.guards {
            g.detector.reset(ctx);
        }
        self.enter(self.start, ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        if let Some(outcome) = self.outcome {
            return outcome;
        }
        if let Some(target) = self.detect(ctx) {
            self.phases[self.active].node.halt(ctx);
            match target {
                Target::Phase(next) => self.enter(next, ctx),
                Target::Succeed | Target::Fail => {
                    let outcome = if target == Target::Succeed {
                        Status::Done
                    } else {
                        Status::Failed
                    };
                    self.outcome = Some(outcome);
                    ctx.log.note_phase(self.active);
                    return outcome;
                }
            }
        }
        ctx.log.note_phase(self.active);
        let status = self.phases[self.active].node.tick(ctx, effort);
        self.last_status = status;
        if status == Status::Failed && !self.handles_failure[self.active] {
            self.phases[self.active].node.halt(ctx);
            self.outcome = Some(Status::Failed);
            return Status::Failed;
        }
        Status::Running
    }

    fn halt(&mut self, ctx: &TickContext) {
        if self.outcome.is_none() {
            self.phases[self.active].node.halt(ctx);
        }
    }

    fn phase_names(&self) -> Vec<String> {
        self.phases.iter().map(|p| p.name.clone()).collect()
    }
}
