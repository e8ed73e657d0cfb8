//! The channel table: one MCAP channel per signal group of a [`TraceRow`], with its
//! topic, schema, and on which ticks it has a message.
//!
//! A channel is written only if the trace carries its signal group on some tick (a plant
//! without a wrist sensor gets no `/deft/wrist`, a task that stores nothing no
//! `/deft/stored`): the channel is added to the file on the first tick that carries it,
//! as the run goes, and Foxglove then lists only topics with something in them. A
//! per-tick channel, once written, has a message on every tick from then on, with `null`
//! for a value not sensed on that tick (a plant's channels are carried from the first
//! tick, so its message count is the trace's row count).

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use deft_framework::percepts::{SensorKind, SensorSet};
use deft_framework::trace::{Trace, TraceRow};

use super::foxglove::{
    self, BASE_FRAME, FrameTransform, FrameTransforms, OBJECT_FRAME, PoseInFrame, TOOL_FRAME, Time,
};
use super::messages::{
    CommandMessage, EventsMessage, FingerForcesMessage, GroundTruthMessage, PhaseMessage,
    StoredMessage, StressRateMessage, TactileMessage, ToolStateMessage, WristMessage,
};
use super::schemas;

/// One channel of the MCAP trace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// `/deft/tool_pose` (`foxglove.PoseInFrame`): the sensed tool pose, base frame.
    ToolPose,
    /// `/deft/tool_state` (`deft.ToolState`): the tool's yaw and the jaw opening.
    ToolState,
    /// `/tf` (`foxglove.FrameTransforms`): base → tool (sensed) and base → object (true).
    Transforms,
    /// `/deft/command` (`deft.Command`): command axes, mode and the root's status.
    Command,
    /// `/deft/finger_forces` (`deft.FingerForces`): normal, tactile and tip forces.
    FingerForces,
    /// `/deft/tactile` (`deft.TactileFrames`): each finger's 8×8 frame, when one arrives.
    Tactile,
    /// `/deft/stress_rate` (`deft.StressRate`): the strips and the skin accelerometer.
    StressRate,
    /// `/deft/wrist` (`deft.WristWrench`): the wrist force/torque sensor.
    Wrist,
    /// `/deft/events` (`deft.Events`): the events of each tick on which some fired.
    Events,
    /// `/deft/phase` (`deft.Phase`): the phase, on the first tick and on every change.
    Phase,
    /// `/deft/stored` (`deft.StoredValues`): values stored, on the ticks they were.
    Stored,
    /// `/deft/object_pose` (`foxglove.PoseInFrame`): the object's true pose, base frame.
    ObjectPose,
    /// `/deft/ground_truth` (`deft.GroundTruth`): the simulation's truth.
    GroundTruth,
}

impl Channel {
    /// Every channel, in the order their messages are written within a tick.
    pub const ALL: [Channel; 13] = [
        Channel::ToolPose,
        Channel::ToolState,
        Channel::Transforms,
        Channel::Command,
        Channel::FingerForces,
        Channel::Tactile,
        Channel::StressRate,
        Channel::Wrist,
        Channel::Events,
        Channel::Phase,
        Channel::Stored,
        Channel::ObjectPose,
        Channel::GroundTruth,
    ];

    /// The channel's topic.
    pub const fn topic(self) -> &'static str {
        match self {
            Channel::ToolPose => "/deft/tool_pose",
            Channel::ToolState => "/deft/tool_state",
            Channel::Transforms => "/tf",
            Channel::Command => "/deft/command",
            Channel::FingerForces => "/deft/finger_forces",
            Channel::Tactile => "/deft/tactile",
            Channel::StressRate => "/deft/stress_rate",
            Channel::Wrist => "/deft/wrist",
            Channel::Events => "/deft/events",
            Channel::Phase => "/deft/phase",
            Channel::Stored => "/deft/stored",
            Channel::ObjectPose => "/deft/object_pose",
            Channel::GroundTruth => "/deft/ground_truth",
        }
    }

    /// The name of its messages' schema.
    pub const fn schema_name(self) -> &'static str {
        match self {
            Channel::ToolPose | Channel::ObjectPose => "foxglove.PoseInFrame",
            Channel::ToolState => "deft.ToolState",
            Channel::Transforms => "foxglove.FrameTransforms",
            Channel::Command => "deft.Command",
            Channel::FingerForces => "deft.FingerForces",
            Channel::Tactile => "deft.TactileFrames",
            Channel::StressRate => "deft.StressRate",
            Channel::Wrist => "deft.WristWrench",
            Channel::Events => "deft.Events",
            Channel::Phase => "deft.Phase",
            Channel::Stored => "deft.StoredValues",
            Channel::GroundTruth => "deft.GroundTruth",
        }
    }

    /// Its messages' JSON Schema.
    pub fn schema(self) -> Value {
        match self {
            Channel::ToolPose | Channel::ObjectPose => foxglove::pose_in_frame_schema(),
            Channel::ToolState => schemas::tool_state(),
            Channel::Transforms => foxglove::frame_transforms_schema(),
            Channel::Command => schemas::command(),
            Channel::FingerForces => schemas::finger_forces(),
            Channel::Tactile => schemas::tactile(),
            Channel::StressRate => schemas::stress_rate(),
            Channel::Wrist => schemas::wrist(),
            Channel::Events => schemas::events(),
            Channel::Phase => schemas::phase(),
            Channel::Stored => schemas::stored(),
            Channel::GroundTruth => schemas::ground_truth(),
        }
    }

    /// On which ticks it has a message, as its channel metadata says.
    pub const fn written_on(self) -> &'static str {
        match self {
            Channel::ToolPose | Channel::ToolState => "every tick with a tool sample",
            Channel::Transforms => "every tick with a tool sample or an object",
            Channel::ObjectPose => "every tick with an object",
            Channel::Tactile => "every tick on which a finger's tactile frame arrived",
            Channel::Events => "every tick on which events fired",
            Channel::Phase => "the first tick and every tick on which the phase changed",
            Channel::Stored => "every tick on which values were stored",
            Channel::Command
            | Channel::FingerForces
            | Channel::StressRate
            | Channel::Wrist
            | Channel::GroundTruth => "every tick",
        }
    }

    /// The channel's metadata: when it is written, and for the phase and stored-value
    /// channels the names their messages index (as a JSON array).
    pub fn metadata(self, trace: &Trace) -> BTreeMap<String, String> {
        let mut metadata =
            BTreeMap::from([("written_on".to_owned(), self.written_on().to_owned())]);
        let names = match self {
            Channel::Phase => Some(("phase_names", &trace.phase_names)),
            Channel::Stored => Some(("stored_names", &trace.stored_names)),
            _ => None,
        };
        if let Some((key, names)) = names {
            metadata.insert(key.to_owned(), Value::from(names.clone()).to_string());
        }
        metadata
    }

    /// Whether some row of `trace` carries this channel's signal group.
    pub fn carried_by(self, trace: &Trace) -> bool {
        trace.rows().iter().any(|row| self.carried_on(row))
    }

    /// Whether a plant with `sensors` carries this channel's signal group on every tick
    /// (a per-tick sensor channel is then written from the first tick, before the
    /// sensor's first sample arrives).
    pub fn declared_by(self, sensors: SensorSet) -> bool {
        let any = |kinds: &[SensorKind]| kinds.iter().any(|&k| sensors.contains(k));
        match self {
            Channel::FingerForces => any(&[
                SensorKind::FingerForce,
                SensorKind::TactileArray,
                SensorKind::FingertipForceTorque,
            ]),
            Channel::StressRate => any(&[SensorKind::StressRate, SensorKind::Accelerometer]),
            Channel::Wrist => any(&[SensorKind::WristForce]),
            _ => false,
        }
    }

    /// Whether `row` carries this channel's signal group.
    pub fn carried_on(self, row: &TraceRow) -> bool {
        let fingers = |has: fn(&deft_framework::percepts::FingerPercepts) -> bool| {
            row.percepts.fingers.iter().any(has)
        };
        match self {
            Channel::ToolPose | Channel::ToolState => row.percepts.tool.is_some(),
            Channel::Transforms => {
                row.percepts.tool.is_some() || row.truth.object_pose_in_base.is_some()
            }
            Channel::Command | Channel::GroundTruth => true,
            Channel::FingerForces => fingers(|f| {
                f.contact_force_n.is_some() || f.tactile.is_some() || f.tip_wrench.is_some()
            }),
            Channel::Tactile => fingers(|f| f.tactile.is_some()),
            Channel::StressRate => {
                fingers(|f| f.stress_rate_v.is_some() || f.skin_acceleration_m_s2.is_some())
            }
            Channel::Wrist => row.percepts.wrist.is_some(),
            Channel::Events => !row.events.is_empty(),
            Channel::Phase => row.phase.is_some(),
            Channel::Stored => !row.writes.is_empty(),
            Channel::ObjectPose => row.truth.object_pose_in_base.is_some(),
        }
    }

    /// Writes `row`'s message on this channel as JSON into `out` (cleared first);
    /// `false` if the channel has no message on that tick. `before` is the phase of the
    /// row before (`None` for the first row).
    pub fn encode(
        self,
        trace: &Trace,
        row: &TraceRow,
        before: Option<Option<u16>>,
        out: &mut Vec<u8>,
    ) -> serde_json::Result<bool> {
        fn put(out: &mut Vec<u8>, message: Option<impl Serialize>) -> serde_json::Result<bool> {
            out.clear();
            match message {
                Some(m) => serde_json::to_writer(out, &m).map(|()| true),
                None => Ok(false),
            }
        }
        let pose_in_base = |pose: Option<nalgebra::Isometry3<f64>>| {
            pose.map(|pose| PoseInFrame {
                timestamp: Time::from_nanos(row.time_ns),
                frame_id: BASE_FRAME,
                pose: pose.into(),
            })
        };
        let tool_pose = row.percepts.tool.map(|t| t.value.pose_in_base);
        let object_pose = row.truth.object_pose_in_base;
        match self {
            Channel::ToolPose => put(out, pose_in_base(tool_pose)),
            Channel::ToolState => put(out, ToolStateMessage::from_row(row)),
            Channel::Transforms => {
                let transforms: Vec<FrameTransform> =
                    [(TOOL_FRAME, tool_pose), (OBJECT_FRAME, object_pose)]
                        .into_iter()
                        .filter_map(|(child, pose)| {
                            pose.map(|p| FrameTransform::new(row.time_ns, BASE_FRAME, child, p))
                        })
                        .collect();
                put(
                    out,
                    (!transforms.is_empty()).then_some(FrameTransforms { transforms }),
                )
            }
            Channel::Command => put(out, Some(CommandMessage::from_row(row))),
            Channel::FingerForces => put(out, Some(FingerForcesMessage::from_row(row))),
            Channel::Tactile => put(out, TactileMessage::from_row(row)),
            Channel::StressRate => put(out, Some(StressRateMessage::from_row(row))),
            Channel::Wrist => put(out, Some(WristMessage::from_row(row))),
            Channel::Events => put(out, EventsMessage::from_row(row)),
            Channel::Phase => put(out, PhaseMessage::from_row(trace, row, before)),
            Channel::Stored => put(out, StoredMessage::from_row(trace, row)),
            Channel::ObjectPose => put(out, pose_in_base(object_pose)),
            Channel::GroundTruth => put(out, Some(GroundTruthMessage::from_row(row))),
        }
    }
}
