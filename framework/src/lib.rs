//! deft-framework: the core of deft, knowing nothing of any particular robot or sensor
//! physics.
//!
//! One control tick: the plant is sensed into [`Percepts`]; detectors turn percepts into
//! events; the [`Phases`] machine picks the running node; nodes produce an [`Effort`]
//! each (task Jacobian rows and desired task velocities); combinators ([`Serial`],
//! [`Prioritized`], [`Orthogonal`]) merge them, and [`Fallback`], [`Retry`] and
//! [`Timeout`] recover from failures; the result becomes a [`Command`] for the
//! plant, and a [`TraceRow`] records the tick. [`Runner`] is that loop; [`Harness`]
//! unit-tests one node against scripted percepts. Each node and detector declares its
//! file form next to its code (see [`form`](mod@form)).

#![warn(missing_docs)]

pub mod axes;
pub mod combinators;
pub mod command;
pub mod detector;
pub mod effort;
pub mod event_kind;
pub mod events;
pub mod fault;
pub mod form;
pub mod harness;
pub mod linalg;
pub mod metrics;
pub mod needs;
pub mod node;
pub mod percepts;
pub mod phases;
pub mod plant;
pub mod runner;
pub mod safety;
pub mod sample;
pub mod store;
pub mod testing;
pub mod time;
pub mod trace;
pub mod trace_sink;

pub use axes::{Axis, AxisSet, N_AXES};
pub use combinators::{
    Fallback, FallbackForm, Orthogonal, OrthogonalForm, OverlapError, Prioritized, PrioritizedForm,
    PriorityLaw, Retry, RetryForm, Serial, SerialForm, Timeout, TimeoutForm,
};
pub use command::{
    AxisVector, Command, ControlMode, GraspModel, ModeKind, ModeSet, ObjectStiffness,
};
pub use effort::{Effort, MAX_TASK_ROWS};
pub use events::{
    After, AfterForm, Detector, DoneForm, EventKind, EventSet, FailedForm, ForceAbove,
    ForceAboveForm, ForceSource, ForceSourceForm, NodeDone, NodeFailed, Stale, StaleForm,
};
pub use harness::{Harness, Step, run_detector};
pub use metrics::{Metrics, MetricsMeter, PhaseEntry};
pub use needs::Needs;
pub use node::{Node, Status, TickContext, TickLog};
pub use percepts::{
    Column, Feature, FingerPercepts, N_CAMERAS, N_FEATURES, N_FINGERS, N_STRESS_STRIPS, Percepts,
    PinholeCamera, PlanarWrench, SensorKind, SensorSet, StereoRig, TACTILE_COLS, TACTILE_ROWS,
    TactileFrame, ToolState, VisionFrame, Wrench,
};
pub use phases::{
    Phase, PhaseForm, Phases, PhasesError, PhasesForm, Target, TargetForm, Transition,
};
pub use plant::{ContactPoint, GroundTruth, Plant, PlantSpec, SensorSpec};
pub use runner::{FailReason, Outcome, RunConfig, Runner};
pub use safety::{Limit, LimitsForm, SafetyLimits, SafetyMonitor, SafetyStop};
pub use sample::{SampleRate, SampledChannel, Stamped};
pub use time::{Nanos, hertz_to_period, nanos_to_seconds, seconds_to_nanos};
pub use trace::{Trace, TraceRow};
pub use trace_sink::{NoSink, Tee, TraceSink};
