//! The classes of fault `deft faults` sweeps, as `fails_under:` names them.

use serde::{Deserialize, Serialize};

/// A class of fault, as `deft faults` sweeps it and `fails_under:` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename = "fault class")]
pub enum FaultClass {
    /// A sensor stops updating (`Dropout`).
    Dropout,
    /// A sensor's value freezes (`Stuck`).
    Stuck,
    /// Spikes on a sensor (`Spikes`).
    Spikes,
    /// Extra noise on a sensor (`Noise`).
    Noise,
    /// Extra latency on a sensor (`Latency`).
    Latency,
    /// NaN samples from a sensor (`NanSamples`).
    NanSamples,
    /// A command axis carries out nothing (`DeadAxis`).
    DeadAxis,
    /// A command axis is clamped (`SaturatedAxis`).
    SaturatedAxis,
    /// The gripper stalls (`GripperStall`).
    GripperStall,
    /// A force pushes the object (`Disturbance`).
    Disturbance,
}

deft_framework::form_value!(FaultClass => "Dropout | Stuck | Spikes | Noise | Latency | NanSamples | DeadAxis | SaturatedAxis | GripperStall | Disturbance");

impl FaultClass {
    /// Every class, in the order tables list them.
    pub const ALL: [FaultClass; 10] = [
        FaultClass::Dropout,
        FaultClass::Stuck,
        FaultClass::Spikes,
        FaultClass::Noise,
        FaultClass::Latency,
        FaultClass::NanSamples,
        FaultClass::DeadAxis,
        FaultClass::SaturatedAxis,
        FaultClass::GripperStall,
        FaultClass::Disturbance,
    ];

    /// The name files and tables use.
    pub fn name(self) -> &'static str {
        match self {
            FaultClass::Dropout => "Dropout",
            FaultClass::Stuck => "Stuck",
            FaultClass::Spikes => "Spikes",
            FaultClass::Noise => "Noise",
            FaultClass::Latency => "Latency",
            FaultClass::NanSamples => "NanSamples",
            FaultClass::DeadAxis => "DeadAxis",
            FaultClass::SaturatedAxis => "SaturatedAxis",
            FaultClass::GripperStall => "GripperStall",
            FaultClass::Disturbance => "Disturbance",
        }
    }
}
