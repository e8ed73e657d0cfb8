//! The control loop: sense, tick the task, command the plant, record, advance.

use crate::axes::Axis;
use crate::command::{AxisVector, Command, ControlMode, ModeKind, ModeSet};
use crate::effort::Effort;
use crate::node::{Node, Status, TickContext, TickLog};
use crate::percepts::Percepts;
use crate::percepts::trust::withhold_untrusted;
use crate::plant::{Plant, SensorSpec};
use crate::safety::{SafetyLimits, SafetyMonitor, SafetyStop};
use crate::time::Nanos;
use crate::trace::{Trace, TraceRow};
use crate::trace_sink::TraceSink;

/// How long to run and with which seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunConfig {
    /// Simulated time after which an unfinished task times out, ns.
    pub duration_ns: Nanos,
    /// Seed for every noise source of the plant.
    pub seed: u64,
}

impl RunConfig {
    /// The most rows a run records at a control period of `control_period_ns`: one per
    /// tick, the tick at time 0 included (room sized at start-up for the whole run).
    pub fn max_ticks(&self, control_period_ns: Nanos) -> usize {
        let ticks = self.duration_ns.div_ceil(control_period_ns.max(1));
        usize::try_from(ticks.saturating_add(1)).unwrap_or(usize::MAX)
    }
}

/// Why a run failed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum FailReason {
    /// The task's root node reported `Failed` (a `Fail` target, a guard, an unhandled
    /// node failure).
    Task,
    /// The task asked for a control mode the plant does not support.
    UnsupportedMode(ModeKind),
    /// The task produced more rows than an effort holds.
    EffortOverflow,
    /// The task produced a NaN or infinite command.
    NonFiniteCommand,
    /// The safety layer saw a sensed quantity cross its limit.
    Safety(SafetyStop),
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Outcome {
    /// The task succeeded.
    Succeeded,
    /// The task failed.
    Failed(FailReason),
    /// The duration ran out with the task still running.
    TimedOut,
    /// The run was stopped from outside before it ended (a signal, a panic of the
    /// plant): its trace and metrics cover the ticks up to then.
    Interrupted,
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Outcome::Succeeded => f.write_str("succeeded"),
            Outcome::TimedOut => f.write_str("timed out"),
            Outcome::Interrupted => f.write_str("interrupted"),
            Outcome::Failed(FailReason::Task) => f.write_str("failed"),
            Outcome::Failed(FailReason::UnsupportedMode(m)) => {
                write!(f, "failed: the plant does not support mode {}", m.name())
            }
            Outcome::Failed(FailReason::EffortOverflow) => {
                write!(
                    f,
                    "failed: more than {} task rows in one tick",
                    crate::effort::MAX_TASK_ROWS
                )
            }
            Outcome::Failed(FailReason::NonFiniteCommand) => {
                f.write_str("failed: non-finite command")
            }
            Outcome::Failed(FailReason::Safety(stop)) => write!(f, "failed: safety stop, {stop}"),
        }
    }
}

/// One run of a task on a plant, a control tick at a time.
///
/// [`Runner::new`] does all the allocating (the trace buffer, the plant reset, the
/// root's start); [`Runner::step`] then allocates nothing (a [`TraceSink`] given to
/// [`Runner::streaming`] may, as it writes its file).
pub struct Runner<'a> {
    plant: &'a mut dyn Plant,
    root: &'a mut dyn Node,
    /// What the plant delivered (what the trace records and the safety layer checks).
    percepts: Percepts,
    /// What the task sees: `percepts` without the channels that are not finite or have
    /// stopped updating ([`crate::percepts::trust`]).
    task_percepts: Percepts,
    sensors: Vec<SensorSpec>,
    effort: Effort,
    log: TickLog,
    now_ns: Nanos,
    end_ns: Nanos,
    period_ns: Nanos,
    actuated: crate::axes::AxisSet,
    max_command: AxisVector,
    modes: ModeSet,
    safety: SafetyMonitor,
    trace: Trace,
    sink: Option<&'a mut dyn TraceSink>,
    last_phase: Option<u16>,
    outcome: Option<Outcome>,
}

impl<'a> Runner<'a> {
    /// Resets the plant with the seed, senses at time 0 and starts the root node; the
    /// safety layer holds the run to the plant's default limits.
    pub fn new(plant: &'a mut dyn Plant, root: &'a mut dyn Node, config: RunConfig) -> Self {
        let limits = plant.spec().safety;
        Self::with_limits(plant, root, config, limits)
    }

    /// [`Runner::new`] with the safety layer holding the run to `limits`.
    pub fn with_limits(
        plant: &'a mut dyn Plant,
        root: &'a mut dyn Node,
        config: RunConfig,
        limits: SafetyLimits,
    ) -> Self {
        let trace = Self::whole_run_trace(&*plant, &*root, config);
        Self::start(plant, root, config, limits, trace, None)
    }

    /// A trace with room for every row of a run of `config` (a row per control tick).
    fn whole_run_trace(plant: &dyn Plant, root: &dyn Node, config: RunConfig) -> Trace {
        let ticks = config.max_ticks(plant.spec().control_period_ns);
        Trace::with_capacity(root.phase_names(), ticks)
    }

    /// A run that keeps no rows: each row goes to `sink` the moment it is recorded
    /// (a trace file, a [`crate::MetricsMeter`]), and the runner's memory does not grow
    /// with the run's length. [`Runner::run`]'s trace then holds the names and the tick
    /// count ([`Trace::ticks`]) but no rows.
    pub fn streaming(
        plant: &'a mut dyn Plant,
        root: &'a mut dyn Node,
        config: RunConfig,
        limits: SafetyLimits,
        sink: &'a mut dyn TraceSink,
    ) -> Self {
        let trace = Trace::keeping_no_rows(root.phase_names());
        Self::start(plant, root, config, limits, trace, Some(sink))
    }

    /// [`Runner::with_limits`] keeping all rows in memory and also giving each to `sink`.
    pub fn keeping_rows_with_sink(
        plant: &'a mut dyn Plant,
        root: &'a mut dyn Node,
        config: RunConfig,
        limits: SafetyLimits,
        sink: &'a mut dyn TraceSink,
    ) -> Self {
        let trace = Self::whole_run_trace(&*plant, &*root, config);
        Self::start(plant, root, config, limits, trace, Some(sink))
    }

    fn start(
        plant: &'a mut dyn Plant,
        root: &'a mut dyn Node,
        config: RunConfig,
        limits: SafetyLimits,
        mut trace: Trace,
        sink: Option<&'a mut dyn TraceSink>,
    ) -> Self {
        plant.reset(config.seed);
        let spec = plant.spec();
        let max_command = spec.max_command;
        let period_ns = spec.control_period_ns.max(1);
        let (actuated, modes) = (spec.actuated, spec.modes.union(ModeSet::VELOCITY));
        trace.stored_names = root.stored().into_iter().map(|(name, _)| name).collect();
        trace.up_in_base = spec.up_in_base;
        trace.sensors = spec.sensor_set();
        let sensors = spec.sensors.clone();
        let mut percepts = Percepts::default();
        plant.sense(&mut percepts);
        let mut task_percepts = percepts;
        withhold_untrusted(&mut task_percepts, &sensors, period_ns);
        let log = TickLog::default();
        root.start(&TickContext {
            now_ns: 0,
            period_ns,
            percepts: &task_percepts,
            log: &log,
        });
        Runner {
            plant,
            root,
            percepts,
            task_percepts,
            sensors,
            effort: Effort::new(),
            log,
            now_ns: 0,
            end_ns: config.duration_ns,
            period_ns,
            actuated,
            max_command,
            modes,
            safety: SafetyMonitor::new(limits),
            trace,
            sink,
            last_phase: None,
            outcome: None,
        }
    }

    /// Ends the run from outside (a signal, a caller's deadline): the task is halted
    /// and the outcome is [`Outcome::Interrupted`]; the trace keeps every tick recorded
    /// so far. A run that has already ended keeps its outcome.
    pub fn interrupt(&mut self) -> Outcome {
        if let Some(outcome) = self.outcome {
            return outcome;
        }
        let ctx = TickContext {
            now_ns: self.now_ns,
            period_ns: self.period_ns,
            percepts: &self.task_percepts,
            log: &self.log,
        };
        self.root.halt(&ctx);
        self.outcome = Some(Outcome::Interrupted);
        Outcome::Interrupted
    }

    /// Runs one control tick; returns the outcome once the run has ended. The tick that
    /// ends the run (done, failed, or the last before the duration) is recorded but its
    /// command is not applied: the run stops at that tick's time.
    pub fn step(&mut self) -> Option<Outcome> {
        if self.outcome.is_some() {
            return self.outcome;
        }
        self.effort.clear();
        self.log.clear();
        self.percepts.time_ns = self.now_ns;
        // The reflex comes before the task: a limit crossed stops the run on the tick
        // that senses it, and the task is not asked for another command.
        if let Some(stop) = self.safety.check(&self.percepts) {
            return Some(self.safety_stop(stop));
        }
        self.task_percepts = self.percepts;
        withhold_untrusted(&mut self.task_percepts, &self.sensors, self.period_ns);
        let ctx = TickContext {
            now_ns: self.now_ns,
            period_ns: self.period_ns,
            percepts: &self.task_percepts,
            log: &self.log,
        };
        let status = self.root.tick(&ctx, &mut self.effort);
        let (command, fault) = self.command();
        record(
            &mut self.trace,
            &mut self.sink,
            &mut self.last_phase,
            TraceRow {
                time_ns: self.now_ns,
                phase: self.log.phase(),
                events: self.log.events(),
                writes: self.log.writes(),
                status,
                command: command.velocity,
                mode: command.mode.kind(),
                percepts: self.percepts,
                truth: self.plant.ground_truth(),
            },
        );
        let next_ns = self.now_ns + self.period_ns;
        let outcome = match (status, fault) {
            (Status::Done, _) => Some(Outcome::Succeeded),
            (Status::Failed, _) => Some(Outcome::Failed(FailReason::Task)),
            (_, Some(reason)) => Some(Outcome::Failed(reason)),
            _ if next_ns >= self.end_ns => Some(Outcome::TimedOut),
            _ => None,
        };
        if outcome.is_some() {
            self.root.halt(&ctx);
            self.outcome = outcome;
            return outcome;
        }
        self.plant.advance(&command, next_ns);
        self.now_ns = next_ns;
        self.plant.sense(&mut self.percepts);
        None
    }

    /// Ends the run for a limit crossed: the tick is recorded with a zero command, the
    /// `SafetyStop` event and status `Failed`, and the task is halted.
    fn safety_stop(&mut self, stop: SafetyStop) -> Outcome {
        self.log
            .note_events(crate::event_kind::EventSet::of(SafetyStop::EVENT));
        self.trace.safety_stop = Some(stop);
        let phase = self.last_phase;
        record(
            &mut self.trace,
            &mut self.sink,
            &mut self.last_phase,
            TraceRow {
                time_ns: self.now_ns,
                phase,
                events: self.log.events(),
                writes: self.log.writes(),
                status: Status::Failed,
                command: AxisVector::zeros(),
                mode: ModeKind::Velocity,
                percepts: self.percepts,
                truth: self.plant.ground_truth(),
            },
        );
        let ctx = TickContext {
            now_ns: self.now_ns,
            period_ns: self.period_ns,
            percepts: &self.task_percepts,
            log: &self.log,
        };
        self.root.halt(&ctx);
        let outcome = Outcome::Failed(FailReason::Safety(stop));
        self.outcome = Some(outcome);
        outcome
    }

    /// Runs until the task ends or times out.
    pub fn run(mut self) -> (Outcome, Trace) {
        loop {
            if let Some(outcome) = self.step() {
                return (outcome, self.trace);
            }
        }
    }

    /// The trace, for a run driven by [`Runner::step`] (ended or not).
    pub fn into_trace(self) -> Trace {
        self.trace
    }

    /// The trace so far.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// Current simulated time.
    pub fn now_ns(&self) -> Nanos {
        self.now_ns
    }

    /// Turns the root's effort into a command the plant can carry out; a fault stops
    /// the run rather than sending the plant something it cannot do.
    fn command(&self) -> (Command, Option<FailReason>) {
        let mut velocity: AxisVector = self.effort.solve();
        // Checked before masking: a NaN on an axis the plant lacks is still a bug in
        // the task, not something to drop silently.
        let finite = velocity.iter().all(|v| v.is_finite());
        for axis in Axis::ALL {
            let i = axis.index();
            if !self.actuated.contains(axis) || !finite {
                velocity[i] = 0.0;
            }
            // The plant's declared command limits: a task never asks for more than the
            // hardware is rated for, whatever its gains.
            velocity[i] = velocity[i].clamp(-self.max_command[i], self.max_command[i]);
        }
        let mode = self.effort.mode().unwrap_or(ControlMode::Velocity);
        let fault = if self.effort.overflowed() {
            Some(FailReason::EffortOverflow)
        } else if !finite {
            Some(FailReason::NonFiniteCommand)
        } else if !self.modes.contains(mode.kind()) {
            Some(FailReason::UnsupportedMode(mode.kind()))
        } else {
            None
        };
        (Command { velocity, mode }, fault)
    }
}

/// Records a row in the trace, hands it to the sink, and remembers its phase (for the
/// row of a safety stop, which has no phase machine tick of its own).
fn record(
    trace: &mut Trace,
    sink: &mut Option<&mut dyn TraceSink>,
    last_phase: &mut Option<u16>,
    row: TraceRow,
) {
    *last_phase = row.phase;
    trace.record(row);
    if let Some(sink) = sink.as_deref_mut() {
        sink.record(trace, &row);
    }
}
