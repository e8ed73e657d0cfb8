//! What a node or detector needs from a plant, so a task is checked against a plant
//! before it runs.

use crate::axes::AxisSet;
use crate::command::{ModeKind, ModeSet};
use crate::percepts::{SensorKind, SensorSet};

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
