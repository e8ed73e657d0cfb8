//! What a task or scenario file can name, with its documentation, for `deft list` and
//! for tests that keep the lists complete.

use crate::docs::{Documented, FieldDoc, ItemDoc};
use crate::spec::*;

const NO_FIELDS: &[FieldDoc] = &[];

const fn positional(name: &'static str, syntax: &'static str, doc: &'static str) -> ItemDoc {
    ItemDoc {
        name,
        doc,
        syntax: Some(syntax),
        fields: NO_FIELDS,
    }
}

/// One section of `deft list`.
pub struct Section {
    /// Heading.
    pub title: &'static str,
    /// What the items are and where they are written.
    pub intro: &'static str,
    /// The items.
    pub items: Vec<ItemDoc>,
}

/// Every node a task can name.
pub fn nodes() -> Vec<ItemDoc> {
    vec![
        positional(
            "Serial",
            "Serial([node, ...])",
            "Runs its children one after another, each until it is done (\"vision then touch\", §4.2.4). \
             A child that is done hands over in the same tick; the last one keeps holding its goal.",
        ),
        positional(
            "Prioritized",
            "Prioritized([highest, ..., lowest])",
            "Strict priority (eq 4.7): each child acts only in the null space of all children above it, \
             with a damped pseudo-inverse near singularities. Done when all children are done.",
        ),
        positional(
            "Orthogonal",
            "Orthogonal([node, ...])",
            "Children on disjoint axes, all active at once; overlapping axes are an error at load. \
             Done when all children are done.",
        ),
        PhasesSpec::DOC,
        MoveToSpec::DOC,
        StayOnLineSpec::DOC,
        TurnToSpec::DOC,
        MakeContactSpec::DOC,
        MakeTwoFingerContactSpec::DOC,
        IncreaseGraspForceSpec::DOC,
    ]
}

/// Every event a transition or guard can wait for.
pub fn events() -> Vec<ItemDoc> {
    vec![
        positional("Done", "Done", "The phase's node reported done."),
        positional("Failed", "Failed", "The phase's node reported failed."),
        AfterSpec::DOC,
        ForceAboveSpec::DOC,
        ContactSpec::DOC,
        BreakContactSpec::DOC,
        SlipSpec::DOC,
    ]
}

/// Every signal contact can be sensed by: `by:` of `Contact` and `BreakContact`,
/// `contact:` of `Slip`.
pub fn contact_signals() -> Vec<ItemDoc> {
    vec![
        TactileSumSpec::DOC,
        StressRateSpec::DOC,
        FingerForceSpec::DOC,
        FingertipForceSpec::DOC,
        WristForceSpec::DOC,
    ]
}

/// Where a transition can lead.
pub fn targets() -> Vec<ItemDoc> {
    vec![
        positional(
            "\"phase\"",
            "\"name\"",
            "Enter the phase of that name (in quotes).",
        ),
        positional(
            "Succeed",
            "Succeed",
            "End the phase machine: the task succeeded.",
        ),
        positional("Fail", "Fail", "End the phase machine: the task failed."),
    ]
}

/// Every plant a scenario can use.
pub fn plants() -> Vec<ItemDoc> {
    vec![IntegratorSpec::DOC, FingerRigSpec::DOC]
}

/// The objects of the integrator plant's world.
pub fn objects() -> Vec<ItemDoc> {
    vec![BoxSpec::DOC]
}

/// What the finger rig's fingertip can meet, and the fixtures' motion programs.
pub fn fixtures() -> Vec<ItemDoc> {
    vec![
        positional("Free", "Free", "Nothing to touch: free motion."),
        PlateSpec::DOC,
        SlideSpec::DOC,
        PinSpec::DOC,
        HeldBoxSpec::DOC,
        RotateSpec::DOC,
        RollSpec::DOC,
    ]
}

/// Every expectation a scenario can check.
pub fn expectations() -> Vec<ItemDoc> {
    vec![
        positional("Succeeded", "Succeeded", "The task succeeded."),
        positional("Failed", "Failed", "The task failed."),
        positional(
            "TimedOut",
            "TimedOut",
            "The task was still running when the duration ran out.",
        ),
        positional(
            "PhaseReached",
            "PhaseReached(\"name\")",
            "The named phase was entered.",
        ),
        positional(
            "FinishedWithin",
            "FinishedWithin(seconds)",
            "The run ended within this simulated time, s.",
        ),
        positional(
            "PeakObjectForceBelow",
            "PeakObjectForceBelow(newtons)",
            "The net force the hand applied to the object stayed at or below this, N.",
        ),
        positional(
            "PeakObjectTorqueBelow",
            "PeakObjectTorqueBelow(newton_metres)",
            "The net torque the hand applied to the object stayed at or below this, N·m.",
        ),
        positional(
            "PeakGraspForceBelow",
            "PeakGraspForceBelow(newtons)",
            "The grasp force (mean of both fingers) stayed at or below this, N.",
        ),
        FinalGraspForceSpec::DOC,
        positional(
            "ObjectLiftedAbove",
            "ObjectLiftedAbove(metres)",
            "The object rose at least this far, m.",
        ),
        MetricBandSpec::DOC,
    ]
}

/// Every metric, and every band a metric can be held to.
pub fn metrics() -> Vec<ItemDoc> {
    vec![
        positional("EndTime", "EndTime", "Simulated time of the last tick, s."),
        positional(
            "PhaseEntered",
            "PhaseEntered(\"name\")",
            "When the named phase was first entered, s.",
        ),
        positional(
            "PeakObjectForce",
            "PeakObjectForce",
            "Peak net force the hand applied to the object, N.",
        ),
        positional(
            "PeakObjectTorque",
            "PeakObjectTorque",
            "Peak net torque the hand applied to the object, N·m.",
        ),
        positional(
            "PeakGraspForce",
            "PeakGraspForce",
            "Peak grasp force (mean of both fingers), N.",
        ),
        positional(
            "FinalGraspForce",
            "FinalGraspForce",
            "Grasp force at the last tick, N.",
        ),
        positional(
            "ObjectLift",
            "ObjectLift",
            "Height the object rose over the run, m.",
        ),
        positional(
            "FinalObjectYaw",
            "FinalObjectYaw",
            "Object yaw at the last tick, degrees.",
        ),
        positional(
            "TrueForceAtEvent",
            "TrueForceAtEvent(event kind)",
            "The true normal contact force on the tick the event first fired, N (Fig 2.8: \
             force at detection).",
        ),
        positional(
            "PeakTrueForce",
            "PeakTrueForce",
            "Peak true normal contact force, N.",
        ),
        ItemDoc {
            name: "FreeMotionPeak",
            syntax: Some("FreeMotionPeak(channel: signal, settle: 0.0)"),
            ..SignalWindowSpec::DOC
        },
        ItemDoc {
            name: "FreeMotionRms",
            syntax: Some("FreeMotionRms(channel: signal, settle: 0.0)"),
            doc: "RMS of a signal while nothing is touched: its noise in motion.",
            ..SignalWindowSpec::DOC
        },
        ItemDoc {
            name: "RestRms",
            syntax: Some("RestRms(channel: signal, until: 0.05)"),
            ..RestWindowSpec::DOC
        },
        positional(
            "ContactPeak",
            "ContactPeak(signal)",
            "Peak |signal| while in contact.",
        ),
        ItemDoc {
            name: "SignalToNoise",
            syntax: Some("SignalToNoise(channel: signal, settle: 0.0)"),
            doc: "Peak |signal| in contact over its RMS in free motion (Fig 2.10-2.11).",
            ..SignalWindowSpec::DOC
        },
        SaturationSpec::DOC,
        SlipLeadSpec::DOC,
        StripPeakSpec::DOC,
        LocalizationSpec::DOC,
        positional(
            "Ratio",
            "Ratio(metric, metric)",
            "The first metric over the second (orderings such as \"centroid error at least 2× \
             the thresholded one\").",
        ),
    ]
}

/// Every band a metric can be held to.
pub fn bands() -> Vec<ItemDoc> {
    vec![
        positional("Between", "Between(min, max)", "Band: min ≤ value ≤ max."),
        positional("AtMost", "AtMost(max)", "Band: value ≤ max."),
        positional("AtLeast", "AtLeast(min)", "Band: value ≥ min."),
    ]
}

/// The recorded signals metrics read.
pub fn channels() -> Vec<ItemDoc> {
    vec![
        positional("ForceSensor", "ForceSensor", "The finger force sensor, N."),
        positional(
            "Accelerometer",
            "Accelerometer",
            "The skin accelerometer, m/s².",
        ),
        positional(
            "AccelerometerFiltered",
            "AccelerometerFiltered(corner_hz)",
            "The skin accelerometer through a 2-pole low pass, Hz.",
        ),
        positional(
            "StressRate",
            "StressRate",
            "The largest |output| of the stress-rate strips, V.",
        ),
        positional(
            "TrueForce",
            "TrueForce",
            "The true normal contact force, N.",
        ),
    ]
}

/// Event kinds, localisation methods and statistics, as metrics name them.
pub fn metric_words() -> Vec<ItemDoc> {
    vec![
        positional(
            "Done | Contact | BreakContact | Slip | ForceAbove | After",
            "event kind",
            "An event, by kind.",
        ),
        positional(
            "Centroid",
            "Centroid",
            "Localisation: pressure centroid of the whole array (eq 3.2).",
        ),
        positional(
            "Thresholded",
            "Thresholded",
            "Localisation: centroid of the elements at ≥ 50 % of the maximum.",
        ),
        positional(
            "Peak",
            "Peak",
            "Localisation: quadratic peak interpolation (rows averaged across a line).",
        ),
        positional(
            "Ics",
            "Ics",
            "Localisation: intrinsic contact sensing from the fingertip force/torque (eq 3.7).",
        ),
        positional(
            "Rms | Peak",
            "statistic",
            "Root-mean-square or largest error.",
        ),
    ]
}

/// The file formats themselves.
pub fn files() -> Vec<ItemDoc> {
    vec![
        TaskSpec::DOC,
        ScenarioSpec::DOC,
        PhaseSpec::DOC,
        ThesisRowSpec::DOC,
    ]
}

/// Everything `deft list` prints, in order.
pub fn sections() -> Vec<Section> {
    vec![
        Section {
            title: "Files",
            intro: "A task file holds one Task(...); a scenario file one Scenario(...).",
            items: files(),
        },
        Section {
            title: "Nodes",
            intro: "What a task's `root`, a phase's `run`, and a combinator's children can be.",
            items: nodes(),
        },
        Section {
            title: "Events",
            intro: "The first element of a transition `(event, target)` in `on:` and `guards:`.",
            items: events(),
        },
        Section {
            title: "Contact signals",
            intro: "What `by:` of Contact and BreakContact, and `contact:` of Slip, can be.",
            items: contact_signals(),
        },
        Section {
            title: "Targets",
            intro: "The second element of a transition.",
            items: targets(),
        },
        Section {
            title: "Plants",
            intro: "A scenario's `plant:`.",
            items: plants(),
        },
        Section {
            title: "Objects and fixtures",
            intro: "The integrator plant's `object:`; the finger rig's `fixture:` and its motion programs.",
            items: [objects(), fixtures()].concat(),
        },
        Section {
            title: "Expectations",
            intro: "A scenario's `expect: [...]`, checked by `deft test`.",
            items: expectations(),
        },
        Section {
            title: "Metrics",
            intro: "Used by `Metric(...)` expectations and by `Thesis(...)` rows in `reproduces: [...]`.",
            items: metrics(),
        },
        Section {
            title: "Bands",
            intro: "Where a metric must land.",
            items: bands(),
        },
        Section {
            title: "Signals",
            intro: "The recorded signals metrics read (finger 0).",
            items: channels(),
        },
        Section {
            title: "Event kinds, localisation methods, statistics",
            intro: "Words metrics take.",
            items: metric_words(),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::de::DeserializeOwned;

    /// The variant names serde knows for an enum, from the error for an unknown one.
    fn variants<T: DeserializeOwned + std::fmt::Debug>() -> Vec<String> {
        let err = crate::load::ron_options().from_str::<T>("Zzz").unwrap_err();
        match err.code {
            ron::Error::NoSuchEnumVariant { expected, .. } => {
                expected.iter().map(|s| s.to_string()).collect()
            }
            other => panic!("expected an unknown-variant error, got {other:?}"),
        }
    }

    fn names(items: &[ItemDoc]) -> Vec<String> {
        items.iter().map(|i| i.name.to_owned()).collect()
    }

    #[test]
    fn every_variant_of_every_format_enum_is_documented() {
        assert_eq!(variants::<NodeSpec>(), names(&nodes()));
        assert_eq!(variants::<EventSpec>(), names(&events()));
        assert_eq!(variants::<Expectation>(), names(&expectations()));
        assert_eq!(variants::<MetricSpec>(), names(&metrics()));
        assert_eq!(variants::<BandSpec>(), names(&bands()));
        assert_eq!(variants::<ChannelSpec>(), names(&channels()));
        let words = metric_words()
            .iter()
            .map(|i| i.name)
            .collect::<Vec<_>>()
            .join(" | ");
        let expected: Vec<String> = [
            variants::<EventKindSpec>(),
            variants::<MethodSpec>(),
            variants::<StatisticSpec>(),
        ]
        .concat();
        assert_eq!(words.split(" | ").collect::<Vec<_>>(), expected);
        assert_eq!(variants::<PlantChoice>(), names(&plants()));
        assert_eq!(variants::<ObjectSpec>(), names(&objects()));
        assert_eq!(variants::<FixtureSpec>(), names(&fixtures())[..5]);
        assert_eq!(crate::plants::PLANT_NAMES, names(&plants()));
    }
}
