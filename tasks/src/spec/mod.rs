//! The RON formats: [`TaskSpec`] (what to do, plant-agnostic) and [`ScenarioSpec`] (a
//! task bound to a plant, a world, a seed and expectations). Every type here only
//! describes; `crate::build` turns specs into framework nodes and plants.

mod event;
mod expect;
mod node;
mod phases;
mod plant;
mod primitives;
mod rig;
mod scenario;
mod task;

pub use event::{
    AfterSpec, BreakContactSpec, ContactSpec, EventSpec, FingerChoice, FingerForceSpec,
    FingertipForceSpec, ForceAboveSpec, ForceSourceSpec, SignalChoice, SlipSpec, StressRateSpec,
    StripChoice, TactileSumSpec, TargetSpec, TransitionSpec, WristForceSpec,
};
pub use expect::{
    BandSpec, ChannelSpec, EventKindSpec, Expectation, FinalGraspForceSpec, LocalizationSpec,
    MethodSpec, MetricBandSpec, MetricSpec, RestWindowSpec, SaturationSpec, SignalWindowSpec,
    SlipLeadSpec, StatisticSpec, StripPeakSpec, ThesisRowSpec,
};
pub use node::NodeSpec;
pub use phases::{PhaseSpec, PhasesSpec};
pub use plant::{BoxSpec, IntegratorSpec, ObjectSpec, PlantChoice};
pub use primitives::{
    IncreaseGraspForceSpec, MakeContactSpec, MakeTwoFingerContactSpec, MoveToSpec, StayOnLineSpec,
    TurnToSpec,
};
pub use rig::{
    BoxRollSpec, DriveSpec, FingerRigSpec, FingertipSpec, FixtureSpec, HeldBoxSpec, PinMotionSpec,
    PinSpec, PlateSpec, RollProfileSpec, RollSpec, RotateSpec, SlideSpec,
};
pub use scenario::{ScenarioSpec, TaskSource};
pub use task::TaskSpec;
