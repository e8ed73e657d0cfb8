//! The command space: tool-frame velocities and the grip (§4.2.2 eq 4.4).

use serde::{Deserialize, Serialize};

/// Number of axes of the command space.
pub const N_AXES: usize = 7;

/// One axis of the command space `vx vy vz wx wy wz grip`, expressed in the tool frame
/// (the frame between the fingertips). Linear axes are m/s, angular rad/s, and `Grip` is
/// the rate of change of the jaw opening in m/s (positive opens).
/// Files write it as traces name it (`vx` … `grip`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename = "axis", rename_all = "lowercase")]
pub enum Axis {
    /// Linear velocity along the tool x axis, m/s.
    Vx,
    /// Linear velocity along the tool y axis (the jaw axis), m/s.
    Vy,
    /// Linear velocity along the tool z axis (the approach axis), m/s.
    Vz,
    /// Angular velocity about the tool x axis, rad/s.
    Wx,
    /// Angular velocity about the tool y axis, rad/s.
    Wy,
    /// Angular velocity about the tool z axis, rad/s.
    Wz,
    /// Opening rate of the gripper, m/s (positive opens).
    Grip,
}

impl Axis {
    /// All axes in command-vector order.
    pub const ALL: [Axis; N_AXES] = [
        Axis::Vx,
        Axis::Vy,
        Axis::Vz,
        Axis::Wx,
        Axis::Wy,
        Axis::Wz,
        Axis::Grip,
    ];

    /// Index of the axis in the command vector.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The name used in files and traces (`vx` … `grip`).
    pub const fn name(self) -> &'static str {
        match self {
            Axis::Vx => "vx",
            Axis::Vy => "vy",
            Axis::Vz => "vz",
            Axis::Wx => "wx",
            Axis::Wy => "wy",
            Axis::Wz => "wz",
            Axis::Grip => "grip",
        }
    }
}

crate::form_value!(Axis => "vx | vy | vz | wx | wy | wz | grip");

/// A set of axes, as a bit mask over [`Axis::index`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct AxisSet(u8);

impl AxisSet {
    /// No axes.
    pub const EMPTY: AxisSet = AxisSet(0);
    /// Every axis of the command space.
    pub const ALL: AxisSet = AxisSet((1 << N_AXES) - 1);
    /// The three tool-frame translations.
    pub const TRANSLATION: AxisSet = AxisSet(0b000_0111);
    /// The three tool-frame rotations.
    pub const ROTATION: AxisSet = AxisSet(0b011_1000);
    /// The planar subset `vx vy wz grip` that the planar hand actuates.
    pub const PLANAR: AxisSet = AxisSet(0b110_0011);

    /// The set holding the given axes.
    pub fn of(axes: &[Axis]) -> AxisSet {
        axes.iter().fold(AxisSet::EMPTY, |s, &a| s.with(a))
    }

    /// This set plus `axis`.
    pub const fn with(self, axis: Axis) -> AxisSet {
        AxisSet(self.0 | 1 << axis.index())
    }

    /// Whether `axis` is in the set.
    pub const fn contains(self, axis: Axis) -> bool {
        self.0 & (1 << axis.index()) != 0
    }

    /// Union of two sets.
    pub const fn union(self, other: AxisSet) -> AxisSet {
        AxisSet(self.0 | other.0)
    }

    /// Intersection of two sets.
    pub const fn intersection(self, other: AxisSet) -> AxisSet {
        AxisSet(self.0 & other.0)
    }

    /// Axes of `self` that are not in `other`.
    pub const fn difference(self, other: AxisSet) -> AxisSet {
        AxisSet(self.0 & !other.0)
    }

    /// Whether the set is empty.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The axes in command-vector order.
    pub fn iter(self) -> impl Iterator<Item = Axis> {
        Axis::ALL.into_iter().filter(move |&a| self.contains(a))
    }

    /// The axes' names joined with spaces, e.g. `vx vy grip`.
    pub fn names(self) -> String {
        self.iter().map(Axis::name).collect::<Vec<_>>().join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_algebra() {
        let s = AxisSet::of(&[Axis::Vx, Axis::Grip]);
        assert!(s.contains(Axis::Grip) && !s.contains(Axis::Vy));
        assert_eq!(s.intersection(AxisSet::PLANAR), s);
        assert_eq!(
            AxisSet::TRANSLATION
                .union(AxisSet::ROTATION)
                .with(Axis::Grip),
            AxisSet::ALL
        );
        assert_eq!(AxisSet::PLANAR.names(), "vx vy wz grip");
        assert!(AxisSet::ALL.difference(AxisSet::ALL).is_empty());
    }
}
