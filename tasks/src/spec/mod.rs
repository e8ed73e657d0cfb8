//! The file formats tasks owns: [`TaskSpec`] (what to do, plant-agnostic) and
//! [`ScenarioSpec`] (a task bound to a plant, a world, a seed and expectations), with the
//! expectations and metrics a scenario checks. Nodes, events and plants are declared by
//! their own crates and listed in [`crate::registry`].

mod expect;
mod fault_class;
mod node_test;
mod plot;
mod scenario;
mod task;

pub use crate::registry::{EventKindName, EventSpec, NodeSpec, PlantChoice};
pub use expect::{
    AngleAtPhaseSpec, AngleCalibrationSpec, BandSpec, Expectation, FinalGraspForceSpec,
    LocalizationSpec, MetricBandSpec, MetricSpec, PeakAfterSpec, ProbeLoopSpec, RestWindowSpec,
    SaturationSpec, SignalWindowSpec, SlipLeadSpec, StripPeakSpec, ThesisRowSpec,
};
pub use fault_class::FaultClass;
pub use node_test::{
    ChannelSpec, CommandExpectation, CommandWithinExpectation, FingerForceChannel,
    FiresExpectation, ModeExpectation, NodeExpectation, NodeTestSpec, QuietExpectation, RampSpec,
    RigSpec, SamplingSpec, SignalSpec, SpeedBelowExpectation, StatusExpectation, StepSpec,
    StoredExpectation, StripsChannel, TactileChannel, TactileContactChannel, TipWrenchChannel,
    ToolChannel, TrackSpec, VisionChannel, WindowSpec, WristChannel,
};
pub use plot::{MarkerSpec, PlotSpec, PlotStyle, SeriesSpec, Source};
pub use scenario::{ScenarioSpec, TaskSource};
pub use task::TaskSpec;
