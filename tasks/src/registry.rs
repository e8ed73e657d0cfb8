//! The one list of what a task or scenario file may name. Adding a primitive, a
//! combinator, a detector or a plant to deft is its own file (its form, declared with
//! [`deft_framework::form!`] next to its code) plus one line here.

use deft_framework as fw;
use deft_plants::{hand, integrator, rig};
use deft_primitives as prim;
use deft_primitives::detect;

/// The vocabulary of task files: [`NodeSpec`] and [`EventSpec`].
#[derive(Clone, Copy, Debug)]
pub struct TaskVocabulary;

impl fw::form::Vocabulary for TaskVocabulary {
    type Node = NodeSpec;
    type Event = EventSpec;
}

node_vocabulary! {
    /// A node of a task tree, as written in a task file.
    TaskVocabulary, NodeSpec as "node" {
        Serial(fw::SerialForm<NodeSpec>),
        Prioritized(fw::PrioritizedForm<NodeSpec>),
        Orthogonal(fw::OrthogonalForm<NodeSpec>),
        Fallback(fw::FallbackForm<NodeSpec>),
        Retry(fw::RetryForm<NodeSpec>),
        Timeout(fw::TimeoutForm<NodeSpec>),
        Phases(fw::PhasesForm<NodeSpec, EventSpec>),
        MoveTo(prim::MoveToForm),
        StayOnLine(prim::StayOnLineForm),
        TurnTo(prim::TurnToForm),
        MakeContact(prim::MakeContactForm),
        MakeTwoFingerContact(prim::MakeTwoFingerContactForm),
        IncreaseGraspForce(prim::IncreaseGraspForceForm),
        Reorient(prim::ReorientForm),
        SensorSpace(prim::SensorSpaceForm),
        ServoFloat(prim::ServoFloatForm),
        RollAboutContact(prim::RollAboutContactForm),
        Measure(prim::MeasureForm),
        LineYaw(prim::LineYawForm),
        HoldObject(prim::HoldObjectForm),
        MoveObject(prim::MoveObjectForm),
        RotateObjectTo(prim::RotateObjectToForm),
        Release(prim::ReleaseForm),
        PointToPoint(prim::PointToPointForm),
        PointToLine(prim::PointToLineForm),
        LineToLine(prim::LineToLineForm),
    }
}

event_vocabulary! {
    /// An event a phase transition or guard waits for.
    TaskVocabulary, EventSpec as "event", EventKindName as "event kind" {
        units {
            Done = fw::DoneForm,
            Failed = fw::FailedForm,
        }
        forms {
            After(fw::AfterForm),
            ForceAbove(fw::ForceAboveForm),
            Stale(fw::StaleForm),
            Contact(detect::ContactForm),
            BreakContact(detect::BreakContactForm),
            Slip(detect::SlipForm),
            ForceSettled(detect::ForceSettledForm),
            VisionSettled(detect::VisionSettledForm),
            Occluded(detect::OccludedForm),
        }
    }
}

plant_vocabulary! {
    /// The plant of a scenario.
    PlantChoice as "plant" {
        Integrator(integrator::IntegratorForm),
        FingerRig(rig::FingerRigForm),
        PlanarHand(hand::PlanarHandForm),
        ZebraZero(deft_plants::zebra::ZebraZeroForm),
    }
}
