//! What `deft list` prints: every item a task or scenario file may name, with its
//! fields and docs, in sections. Nodes, events and plants come from the registry's lists
//! (each item's docs are declared with its form); the rest are tasks' own formats.

use deft_framework::form::{Documented, ItemDoc};
use deft_primitives::detect;

use crate::registry::{EventKindName, EventSpec, NodeSpec, PlantChoice};
use crate::spec::*;

/// One section of `deft list`.
pub struct Section {
    /// Heading.
    pub title: &'static str,
    /// What the items are and where they are written.
    pub intro: &'static str,
    /// The items.
    pub items: Vec<ItemDoc>,
}

/// Where a transition can lead.
pub fn targets() -> Vec<ItemDoc> {
    vec![
        ItemDoc::positional(
            "\"phase\"",
            "\"name\"",
            "Enter the phase of that name (in quotes).",
        ),
        ItemDoc::positional(
            "Succeed",
            "Succeed",
            "End the phase machine: the task succeeded.",
        ),
        ItemDoc::positional("Fail", "Fail", "End the phase machine: the task failed."),
    ]
}

/// Every expectation a scenario can check.
pub fn expectations() -> Vec<ItemDoc> {
    vec![
        ItemDoc::positional("Succeeded", "Succeeded", "The task succeeded."),
        ItemDoc::positional("Failed", "Failed", "The task failed."),
        ItemDoc::positional(
            "TimedOut",
            "TimedOut",
            "The task was still running when the duration ran out.",
        ),
        ItemDoc::positional(
            "PhaseReached",
            "PhaseReached(\"name\")",
            "The named phase was entered.",
        ),
        ItemDoc::positional(
            "FinishedWithin",
            "FinishedWithin(seconds)",
            "The run ended within this simulated time, s.",
        ),
        ItemDoc::positional(
            "PeakObjectForceBelow",
            "PeakObjectForceBelow(newtons)",
            "The net force the hand applied to the object stayed at or below this, N.",
        ),
        ItemDoc::positional(
            "PeakObjectTorqueBelow",
            "PeakObjectTorqueBelow(newton_metres)",
            "The net torque the hand applied to the object stayed at or below this, N·m.",
        ),
        ItemDoc::positional(
            "PeakGraspForceBelow",
            "PeakGraspForceBelow(newtons)",
            "The grasp force (mean of both fingers) stayed at or below this, N.",
        ),
        FinalGraspForceSpec::DOC,
        ItemDoc::positional(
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
        ItemDoc::positional("EndTime", "EndTime", "Simulated time of the last tick, s."),
        ItemDoc::positional(
            "PhaseEntered",
            "PhaseEntered(\"name\")",
            "When the named phase was first entered, s.",
        ),
        ItemDoc::positional(
            "PeakObjectForce",
            "PeakObjectForce",
            "Peak net force the hand applied to the object, N.",
        ),
        ItemDoc::positional(
            "PeakObjectTorque",
            "PeakObjectTorque",
            "Peak net torque the hand applied to the object, N·m.",
        ),
        ItemDoc::positional(
            "PeakGraspForce",
            "PeakGraspForce",
            "Peak grasp force (mean of both fingers), N.",
        ),
        ItemDoc::positional(
            "FinalGraspForce",
            "FinalGraspForce",
            "Grasp force at the last tick, N.",
        ),
        ItemDoc::positional(
            "FinalSensedGraspForce",
            "FinalSensedGraspForce",
            "Sensed grasp force at the last tick (mean of both fingers' array sums), N.",
        ),
        ItemDoc::positional(
            "ObjectLift",
            "ObjectLift",
            "Height the object rose over the run, m.",
        ),
        ItemDoc::positional(
            "FinalObjectYaw",
            "FinalObjectYaw",
            "Object yaw at the last tick, degrees.",
        ),
        ItemDoc::positional(
            "TrueForceAtEvent",
            "TrueForceAtEvent(event kind)",
            "The true normal contact force on the tick the event first fired, N (Fig 2.8: \
             force at detection).",
        ),
        ItemDoc::positional(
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
        ItemDoc::positional(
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
        ProbeLoopSpec::DOC,
        ItemDoc {
            name: "PeakEnvironmentForce",
            syntax: Some("PeakEnvironmentForce(after: 0.0, from_phase: \"\", until_phase: \"\")"),
            doc: "Peak magnitude of the force the surroundings (table, slot) put on the \
                  object in the window, N (a peg's insertion force, Fig 5.16-5.17).",
            ..PeakAfterSpec::DOC
        },
        ItemDoc {
            name: "PeakObjectYaw",
            syntax: Some("PeakObjectYaw(after: 0.0, from_phase: \"\", until_phase: \"\")"),
            doc: "Peak |yaw| of the object in the window, degrees (a peg tipped by the \
                  first finger to touch it, Fig 5.12).",
            ..PeakAfterSpec::DOC
        },
        ItemDoc::positional(
            "ObjectYawAtPhase",
            "ObjectYawAtPhase(\"name\")",
            "|Yaw| of the object when the named phase was first entered, degrees (where a \
             tipped peg settled once grasped, Fig 5.12).",
        ),
        ItemDoc {
            name: "PeakMountForce",
            syntax: Some("PeakMountForce(after: 0.0, from_phase: \"\", until_phase: \"\")"),
            doc: "Peak magnitude of the force the object passes to the force/torque sensor \
                  it is mounted on, in the window, N (the instrumented rod, Fig 4.8).",
            ..PeakAfterSpec::DOC
        },
        ItemDoc {
            name: "PeakMountTorque",
            syntax: Some("PeakMountTorque(after: 0.0, from_phase: \"\", until_phase: \"\")"),
            doc: "Peak magnitude of the torque the object passes to its force/torque \
                  sensor, about the sensor's origin, in the window, N·m (Fig 4.8).",
            ..PeakAfterSpec::DOC
        },
        ItemDoc::positional(
            "FinalToolToObjectAngle",
            "FinalToolToObjectAngle",
            "The gripper's orientation with respect to the object at the last tick, degrees \
             (Fig 4.4): the turn about the tool's x axis (the fingertips' axis) from the \
             object's face normal (its y) to the jaw axis, folded into ±90°.",
        ),
        AngleAtPhaseSpec::DOC,
        AngleCalibrationSpec::DOC,
        ItemDoc::positional(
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
        ItemDoc::positional("Between", "Between(min, max)", "Band: min ≤ value ≤ max."),
        ItemDoc::positional("AtMost", "AtMost(max)", "Band: value ≤ max."),
        ItemDoc::positional("AtLeast", "AtLeast(min)", "Band: value ≥ min."),
    ]
}

/// The recorded signals metrics read.
pub fn channels() -> Vec<ItemDoc> {
    vec![
        ItemDoc::positional("ForceSensor", "ForceSensor", "The finger force sensor, N."),
        ItemDoc::positional(
            "Accelerometer",
            "Accelerometer",
            "The skin accelerometer, m/s².",
        ),
        ItemDoc::positional(
            "AccelerometerFiltered",
            "AccelerometerFiltered(corner_hz)",
            "The skin accelerometer through a 2-pole low pass, Hz.",
        ),
        ItemDoc::positional(
            "StressRate",
            "StressRate",
            "The largest |output| of the stress-rate strips, V.",
        ),
        ItemDoc::positional(
            "TrueForce",
            "TrueForce",
            "The true normal contact force, N.",
        ),
    ]
}

/// Event kinds, localisation methods and statistics, as metrics name them.
pub fn metric_words() -> Vec<ItemDoc> {
    vec![
        ItemDoc::positional(
            // Leaked once per `deft list`: the names come from the registry's list.
            Box::leak(EventKindName::NAMES.join(" | ").into_boxed_str()),
            "event kind",
            "An event, by kind.",
        ),
        ItemDoc::positional(
            "Centroid",
            "Centroid",
            "Localisation: pressure centroid of the whole array (eq 3.2).",
        ),
        ItemDoc::positional(
            "Thresholded",
            "Thresholded",
            "Localisation: centroid of the elements at ≥ 50 % of the maximum.",
        ),
        ItemDoc::positional(
            "Peak",
            "Peak",
            "Localisation: quadratic peak interpolation (rows averaged across a line).",
        ),
        ItemDoc::positional(
            "Ics",
            "Ics",
            "Localisation: intrinsic contact sensing from the fingertip force/torque (eq 3.7).",
        ),
        ItemDoc::positional(
            "Stiffness | DeadBandStiffness | Friction",
            "loop quantity",
            "Of a probe's force-displacement loop: the slope beyond the friction dead band, \
             the slope inside it (N/m), or half the loop's width (N).",
        ),
        ItemDoc::positional(
            "Rms | Peak",
            "statistic",
            "Root-mean-square or largest error.",
        ),
    ]
}

/// Every signal contact can be sensed by: `by:` of `Contact` and `BreakContact`,
/// `contact:` of `Slip`.
pub fn contact_signals() -> Vec<ItemDoc> {
    detect::SignalChoice::docs()
}

/// Every sensor kind, with the components a fault perturbs.
pub fn sensors() -> Vec<ItemDoc> {
    use deft_framework::SensorKind::*;
    [
        (ToolPose, "The tool frame's pose and the jaw opening; components: x, y, z of the tool origin and the opening, m."),
        (WristForce, "The wrist force/torque sensor; components: the force's x, y, z, N."),
        (FingerForce, "Each finger's normal force; components: the force, N."),
        (TactileArray, "Each finger's 8×8 tactile array; components: each taxel's pressure, Pa."),
        (FingertipForceTorque, "Each fingertip's force/torque sensor; components: fx and fy, N."),
        (StressRate, "Each finger's four stress-rate strips; components: each strip's output, V."),
        (Accelerometer, "Each finger's skin accelerometer; components: the acceleration, m/s²."),
        (StereoCamera, "Calibrated stereo cameras (no plant has them yet)."),
    ]
    .into_iter()
    .map(|(kind, doc)| ItemDoc::positional(kind.name(), kind.name(), doc))
    .collect()
}

/// The file formats themselves.
pub fn files() -> Vec<ItemDoc> {
    vec![
        TaskSpec::DOC,
        ScenarioSpec::DOC,
        deft_framework::LimitsForm::DOC,
        deft_framework::PhaseForm::<NodeSpec, EventSpec>::DOC,
        ThesisRowSpec::DOC,
        crate::spec::PlotSpec::DOC,
        crate::spec::NodeTestSpec::DOC,
        crate::spec::SamplingSpec::DOC,
        crate::spec::RigSpec::DOC,
        crate::spec::TrackSpec::DOC,
        crate::spec::WindowSpec::DOC,
        crate::analysis::AnalysisSpec::DOC,
        crate::analysis::AnalysisRowSpec::DOC,
        crate::comparison::ComparisonSpec::DOC,
        crate::comparison::RunsSpec::DOC,
        crate::comparison::ComparisonRowSpec::DOC,
    ]
}

/// Every value a comparison file's row can hold: a statistic of a run metric over a run
/// set's seeds, or two such values combined.
pub fn comparison_metrics() -> Vec<ItemDoc> {
    use crate::comparison::OverRunsSpec;
    let statistic = |name, syntax, doc| ItemDoc {
        name,
        syntax: Some(syntax),
        doc,
        ..OverRunsSpec::DOC
    };
    vec![
        statistic(
            "Mean",
            "Mean(run: \"name\", of: metric)",
            "The mean of the metric over the run set's seeds.",
        ),
        statistic(
            "Sd",
            "Sd(run: \"name\", of: metric)",
            "The sample standard deviation (n − 1) over the seeds; the run set needs at least two.",
        ),
        statistic(
            "Min",
            "Min(run: \"name\", of: metric)",
            "The smallest value over the seeds.",
        ),
        statistic(
            "Max",
            "Max(run: \"name\", of: metric)",
            "The largest value over the seeds.",
        ),
        statistic(
            "MeanAbs",
            "MeanAbs(run: \"name\", of: metric)",
            "The mean of |value| over the seeds.",
        ),
        ItemDoc::positional(
            "Ratio",
            "Ratio(comparison metric, comparison metric)",
            "The first value over the second; NaN (so the row fails) when the second is 0 \
             (\"peak force with touch ≤ 0.6 × with force-float\": `band: AtMost(0.6)`).",
        ),
        ItemDoc::positional(
            "Difference",
            "Difference(comparison metric, comparison metric)",
            "The first value minus the second (an ordering between controllers: \
             `band: AtLeast(0.0)`).",
        ),
    ]
}

/// What a plot's axes and series show, and the instants it marks.
pub fn plot_parts() -> Vec<ItemDoc> {
    vec![
        crate::spec::SeriesSpec::DOC,
        ItemDoc::positional("Time", "Time", "Source: simulated time, s."),
        ItemDoc::positional(
            "Column",
            "Column(\"name\")",
            "Source: a numeric column of the trace, as `deft run --trace t.csv` names it (`probe_fx`, `tracked_x`, `finger0_sr1`, ...).",
        ),
        ItemDoc::positional(
            "Signal",
            "Signal(signal)",
            "Source: a recorded signal as metrics read it (see Signals), finger 0.",
        ),
        ItemDoc::positional(
            "Localized",
            "Localized(method)",
            "Source: a localisation method's estimate of finger 0's contact along its surface, m (fresh samples at 0.05 N or more).",
        ),
        ItemDoc::positional(
            "TrueContact",
            "TrueContact",
            "Source: where finger 0 truly touches, along its surface, m.",
        ),
        ItemDoc::positional(
            "Event",
            "Event(\"kind\")",
            "Marker: each tick an event of this kind began firing.",
        ),
        ItemDoc::positional(
            "Phase",
            "Phase(\"name\")",
            "Marker: when the named phase was first entered.",
        ),
        ItemDoc::positional(
            "At",
            "At(t, \"label\")",
            "Marker: a time, s, and its label.",
        ),
        ItemDoc::positional(
            "Lines",
            "Lines",
            "Style: lines through the samples, broken where a value is missing.",
        ),
        ItemDoc::positional("Points", "Points", "Style: a dot per sample (a scatter)."),
    ]
}

/// How a node test's signals are written.
pub fn node_test_signals() -> Vec<ItemDoc> {
    vec![
        ItemDoc::positional("Constant", "Constant(x)", "The same value throughout."),
        crate::spec::StepSpec::DOC,
        crate::spec::RampSpec::DOC,
        ItemDoc::positional(
            "Points",
            "Points([(t, x), ...])",
            "Piecewise linear through (time, value) points, held before the first and after the last.",
        ),
    ]
}

/// Everything `deft list` prints, in order.
pub fn sections() -> Vec<Section> {
    vec![
        Section {
            title: "Files",
            intro: "A task file holds one Task(...); a scenario file one Scenario(...); a node-test file (`*.test.ron`) one NodeTest(...); an analysis file (`*.analysis.ron`) one Analysis(...); a comparison file (`*.comparison.ron`) one Comparison(...), rows over several seeded runs; a sweep file (`*.sweep.ron`) one Sweep(...), in the Sweeps section.",
            items: files(),
        },
        Section {
            title: "Nodes",
            intro: "What a task's `root`, a phase's `run`, and a combinator's children can be.",
            items: NodeSpec::docs(),
        },
        Section {
            title: "Node parts",
            intro: "Values nodes take: the object-stiffness primitives' `stiffness:` and its `model:`.",
            items: [
                vec![<deft_primitives::StiffnessForm as Documented>::DOC],
                deft_primitives::stiffness::GraspModelForm::docs(),
            ]
            .concat(),
        },
        Section {
            title: "Events",
            intro: "The first element of a transition `(event, target)` in `on:` and `guards:`.",
            items: EventSpec::docs(),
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
            items: PlantChoice::docs(),
        },
        Section {
            title: "Objects and fixtures",
            intro: "The integrator plant's `object:`; the finger rig's `fixture:` and its motion programs; the planar hand's `object:`, `start:`, `table:`, `slot:`, `probe:` and `human:`.",
            items: PlantChoice::parts(),
        },
        Section {
            title: "Faults",
            intro: "A scenario's `faults: [...]`: sensor faults act on what the task senses (the trace keeps what the plant delivered), actuator faults on the command, a disturbance on the object; all deterministic from the seed. `deft faults` runs a scenario under each.",
            items: deft_framework::fault::FaultSpec::docs(),
        },
        Section {
            title: "Sensors",
            intro: "What a sensor fault's `sensor:` and `Stale`'s `sensor:` name, and the components a fault perturbs, in their units.",
            items: sensors(),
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
            title: "Analysis metrics",
            intro: "The `metric:` of an analysis file's `Thesis(...)` rows (`*.analysis.ron`): chapter-5 formulas, and studies that run a plant.",
            items: crate::analysis::AnalysisMetric::docs(),
        },
        Section {
            title: "Comparison metrics",
            intro: "The `metric:` of a comparison file's `Thesis(...)` rows (`*.comparison.ron`): a statistic of a run metric (see Metrics) over the seeds of one of the file's `runs:`, or two such values combined. A NaN in any run makes the value NaN, so the row fails.",
            items: comparison_metrics(),
        },
        Section {
            title: "Plots",
            intro: "A `Plot(...)`'s series, their sources, its markers and styles: what `deft report` draws for a scenario's thesis rows.",
            items: plot_parts(),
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
            title: "Node-test channels",
            intro: "A node test's `percepts: [...]`: each scripted channel (a channel not listed is absent).",
            items: crate::spec::ChannelSpec::docs(),
        },
        Section {
            title: "Node-test signals",
            intro: "A channel's value over time.",
            items: node_test_signals(),
        },
        Section {
            title: "Node-test expectations",
            intro: "A node test's `expect: [...]`; each names the file, line and column when it fails.",
            items: crate::spec::NodeExpectation::docs(),
        },
        Section {
            title: "Sweeps",
            intro: "A sweep file (`*.sweep.ron`, run by `deft sweep FILE [--shard K/N]`) and what its `vary: [...]` can hold: each names a number the base scenario writes, by its path (`plant.object.friction`, `plant.tool_position[2]`). The CSV has one row per trial (trial, seed, group, the varied values, outcome, passed, every metric, thesis row and `report:` metric); the summary, per group, the success and pass rates and each column's mean ± sd, min, median and max.",
            items: [
                vec![crate::study::SweepSpec::DOC, crate::study::SeedsSpec::DOC],
                crate::study::VarySpec::docs(),
            ]
            .concat(),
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

    /// Each form's own name (its `DOC`) is the name the registry lists it under, so a
    /// file and `deft list` say the same word.
    #[test]
    fn every_variant_of_every_format_enum_is_documented_under_its_own_name() {
        assert_eq!(variants::<NodeSpec>(), names(&NodeSpec::docs()));
        assert_eq!(variants::<EventSpec>(), names(&EventSpec::docs()));
        assert_eq!(variants::<EventKindName>(), EventKindName::NAMES);
        assert_eq!(variants::<PlantChoice>(), names(&PlantChoice::docs()));
        assert_eq!(PlantChoice::NAMES, names(&PlantChoice::docs()));
        assert_eq!(variants::<Expectation>(), names(&expectations()));
        assert_eq!(variants::<MetricSpec>(), names(&metrics()));
        assert_eq!(variants::<BandSpec>(), names(&bands()));
        assert_eq!(
            variants::<crate::comparison::ComparisonMetric>(),
            names(&comparison_metrics())
        );
        let plot_words = names(&plot_parts());
        for v in [
            variants::<crate::spec::Source>(),
            variants::<crate::spec::MarkerSpec>(),
            variants::<crate::spec::PlotStyle>(),
        ]
        .concat()
        {
            assert!(plot_words.contains(&v), "{v} is not documented");
        }
        assert_eq!(
            variants::<crate::measure::signals::Channel>(),
            names(&channels())
        );
        assert_eq!(
            variants::<detect::SignalChoice>(),
            names(&contact_signals())
        );
        use deft_framework::form::PlantForm;
        use deft_plants::integrator::{IntegratorForm, ObjectForm};
        assert_eq!(variants::<ObjectForm>(), names(IntegratorForm::PARTS));
    }

    /// The name an enum gives ron is the word a message uses for it.
    fn word<T: DeserializeOwned + std::fmt::Debug>() -> String {
        let err = crate::load::ron_options().from_str::<T>("Zzz").unwrap_err();
        match err.code {
            ron::Error::NoSuchEnumVariant { outer, .. } => outer.unwrap_or_default().to_string(),
            other => panic!("expected an unknown-variant error, got {other:?}"),
        }
    }

    /// Every enum a file writes is named by the word a message uses ("unknown contact
    /// signal `X`"), declared with the enum.
    #[test]
    fn every_format_enum_has_a_user_word() {
        use deft_plants::rig::{BoxRollForm, DriveChoice, FingertipChoice, FixtureForm};
        use deft_plants::rig::{PinMotionForm, RollProfileChoice};
        let words = [
            word::<NodeSpec>(),
            word::<EventSpec>(),
            word::<EventKindName>(),
            word::<PlantChoice>(),
            word::<detect::SignalChoice>(),
            word::<detect::FingerChoice>(),
            word::<detect::StripChoice>(),
            word::<deft_framework::ForceSourceForm>(),
            word::<deft_plants::integrator::ObjectForm>(),
            word::<FixtureForm>(),
            word::<FingertipChoice>(),
            word::<DriveChoice>(),
            word::<PinMotionForm>(),
            word::<BoxRollForm>(),
            word::<RollProfileChoice>(),
            word::<Expectation>(),
            word::<MetricSpec>(),
            word::<BandSpec>(),
            word::<crate::comparison::ComparisonMetric>(),
            word::<crate::measure::signals::Channel>(),
            word::<crate::measure::localization::Method>(),
            word::<crate::measure::localization::Statistic>(),
            word::<crate::spec::Source>(),
            word::<crate::spec::MarkerSpec>(),
            word::<crate::spec::PlotStyle>(),
        ];
        for w in words {
            assert!(w.starts_with(char::is_lowercase), "{w}");
        }
    }

    /// Every event kind a metric names is the kind its detector raises.
    #[test]
    fn event_kinds_are_named_as_their_events() {
        for name in EventKindName::NAMES {
            let kind: EventKindName = crate::load::ron_options().from_str(name).unwrap();
            assert_eq!(kind.kind().name(), *name);
        }
    }
}
