//! What a node or detector needs from a plant, so a task is checked against a plant
//! before it runs.

use serde::{Deserialize, Serialize};

use crate::axes::AxisSet;
use crate::command::{ModeKind, ModeSet};

/// The kinds of sensor a plant can carry (the vocabulary; physics lives in plants).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SensorKind {
    /// Tool-frame pose and jaw opening (joint encoders and kinematics).
    ToolPose,
    /// Wrist force/torque sensor.
    WristForce,
    /// A normal-force reading per finger.
    FingerForce,
    /// 8×8 tactile array per finger (§3.2).
    TactileArray,
    /// Fingertip 3-axis force/torque sensor (§3.3).
    FingertipForceTorque,
    /// PVDF stress-rate strips (§2.2.3).
    StressRate,
    /// Skin accelerometer (§2.2.2).
    Accelerometer,
    /// Calibrated stereo cameras with feature tracking (§4.3.1).
    StereoCamera,
}

impl SensorKind {
    /// Every sensor kind.
    pub const ALL: [SensorKind; 8] = [
        SensorKind::ToolPose,
        SensorKind::WristForce,
        SensorKind::FingerForce,
        SensorKind::TactileArray,
        SensorKind::FingertipForceTorque,
        SensorKind::StressRate,
        SensorKind::Accelerometer,
        SensorKind::StereoCamera,
    ];

    /// The name used in files and messages.
    pub fn name(self) -> &'static str {
        match self {
            SensorKind::ToolPose => "ToolPose",
            SensorKind::WristForce => "WristForce",
            SensorKind::FingerForce => "FingerForce",
            SensorKind::TactileArray => "TactileArray",
            SensorKind::FingertipForceTorque => "FingertipForceTorque",
            SensorKind::StressRate => "StressRate",
            SensorKind::Accelerometer => "Accelerometer",
            SensorKind::StereoCamera => "StereoCamera",
        }
    }
}

/// A set of sensor kinds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SensorSet(u16);

impl SensorSet {
    /// No sensors.
    pub const EMPTY: SensorSet = SensorSet(0);

    /// The set holding the given kinds.
    pub fn of(kinds: &[SensorKind]) -> SensorSet {
        SensorSet(kinds.iter().fold(0, |m, &k| m | 1 << k as u16))
    }

    /// Whether `kind` is in the set.
    pub const fn contains(self, kind: SensorKind) -> bool {
        self.0 & (1 << kind as u16) != 0
    }

    /// Union of two sets.
    pub const fn union(self, other: SensorSet) -> SensorSet {
        SensorSet(self.0 | other.0)
    }

    /// Kinds of `self` not in `other`.
    pub const fn difference(self, other: SensorSet) -> SensorSet {
        SensorSet(self.0 & !other.0)
    }

    /// Whether the set is empty.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The kinds in the set.
    pub fn iter(self) -> impl Iterator<Item = SensorKind> {
        SensorKind::ALL
            .into_iter()
            .filter(move |&k| self.contains(k))
    }
}

/// What a node (with all its descendants) or a detector needs from the plant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    /// Command axes the node commands.
    pub axes: AxisSet,
    /// Sensors it reads.
    pub sensors: SensorSet,
    /// Control modes it may request (velocity is always available and not listed).
    pub modes: ModeSet,
}

impl Needs {
    /// Needs nothing.
    pub const NONE: Needs = Needs {
        axes: AxisSet::EMPTY,
        sensors: SensorSet::EMPTY,
        modes: ModeSet::EMPTY,
    };

    /// Commands `axes` and reads `sensors`, in velocity mode.
    pub fn new(axes: AxisSet, sensors: &[SensorKind]) -> Needs {
        Needs {
            axes,
            sensors: SensorSet::of(sensors),
            modes: ModeSet::EMPTY,
        }
    }

    /// These needs plus the mode `kind`.
    pub fn with_mode(mut self, kind: ModeKind) -> Needs {
        self.modes = self.modes.union(ModeSet::of(&[kind]));
        self
    }

    /// Both sets of needs.
    pub fn union(self, other: Needs) -> Needs {
        Needs {
            axes: self.axes.union(other.axes),
            sensors: self.sensors.union(other.sensors),
            modes: self.modes.union(other.modes),
        }
    }
}
