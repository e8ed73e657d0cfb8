//! The kinds of sensor a plant can carry: the vocabulary a node's needs and a plant's
//! sensor list are written in (the physics lives in plants).

use serde::{Deserialize, Serialize};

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

crate::form_value!(SensorKind => "ToolPose | WristForce | FingerForce | TactileArray | FingertipForceTorque | StressRate | Accelerometer | StereoCamera");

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
