//! What a stored value is: its [`ValueType`] (checked at load) and the [`StoredValue`]
//! itself (SI units, base frame).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// What physical quantity a scalar is, so that a force is never read as a length.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// A length, m.
    Length,
    /// A force, N.
    Force,
    /// A speed, m/s.
    Speed,
    /// A time span, s.
    Duration,
    /// A pure number.
    Dimensionless,
}

impl Quantity {
    /// The quantity's name in messages.
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::Length => "length",
            Quantity::Force => "force",
            Quantity::Speed => "speed",
            Quantity::Duration => "duration",
            Quantity::Dimensionless => "dimensionless number",
        }
    }

    /// The SI unit values of this quantity are stored in.
    pub const fn unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Force => "N",
            Quantity::Speed => "m/s",
            Quantity::Duration => "s",
            Quantity::Dimensionless => "",
        }
    }
}

/// The type of a stored value: what a writer declares and a reader must ask for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ValueType {
    /// A number with a unit kind.
    Scalar(Quantity),
    /// An angle, rad (its own type: an angle is not a dimensionless scalar to a reader
    /// that converts degrees).
    Angle,
    /// A point in the base frame, m.
    Point,
    /// A pose (position and orientation) in the base frame.
    Pose,
}

impl ValueType {
    /// The type's name in messages (`a force`, `an angle`).
    pub fn describe(self) -> String {
        match self {
            ValueType::Scalar(q) => match q {
                Quantity::Dimensionless => "a dimensionless number".into(),
                q => format!("a {} ({})", q.name(), q.unit()),
            },
            ValueType::Angle => "an angle (rad)".into(),
            ValueType::Point => "a point (m, base frame)".into(),
            ValueType::Pose => "a pose (base frame)".into(),
        }
    }

    /// Whether a number field (a scalar or an angle) can take a value of this type.
    pub const fn is_number(self) -> bool {
        matches!(self, ValueType::Scalar(_) | ValueType::Angle)
    }
}

/// A value a node measured, in SI units and the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StoredValue {
    /// A number, in the SI unit of its [`Quantity`].
    Scalar(f64),
    /// An angle, rad.
    Angle(f64),
    /// A point in the base frame, m.
    Point(Vector3<f64>),
    /// A pose in the base frame.
    Pose(Isometry3<f64>),
}

/// How many `f64`s the largest value packs into (a pose: translation and quaternion).
pub(super) const PACKED_LEN: usize = 7;

impl StoredValue {
    /// The value as a number, if it is a scalar or an angle.
    pub fn number(self) -> Option<f64> {
        match self {
            StoredValue::Scalar(x) | StoredValue::Angle(x) => Some(x),
            _ => None,
        }
    }

    /// The value as a point: a point itself, or a pose's position.
    pub fn point(self) -> Option<Vector3<f64>> {
        match self {
            StoredValue::Point(p) => Some(p),
            StoredValue::Pose(pose) => Some(pose.translation.vector),
            _ => None,
        }
    }

    /// Whether every number in the value is finite.
    pub fn is_finite(self) -> bool {
        self.pack().1.iter().all(|x| x.is_finite())
    }

    /// The value as a tag (1–4) and its numbers, for the store's fixed-size cells.
    pub(super) fn pack(self) -> (u8, [f64; PACKED_LEN]) {
        let mut out = [0.0; PACKED_LEN];
        let tag = match self {
            StoredValue::Scalar(x) => {
                out[0] = x;
                1
            }
            StoredValue::Angle(x) => {
                out[0] = x;
                2
            }
            StoredValue::Point(p) => {
                out[..3].copy_from_slice(p.as_slice());
                3
            }
            StoredValue::Pose(pose) => {
                out[..3].copy_from_slice(pose.translation.vector.as_slice());
                out[3..].copy_from_slice(pose.rotation.coords.as_slice());
                4
            }
        };
        (tag, out)
    }

    /// The value [`pack`](Self::pack) gave `tag` and `x`; `None` for tag 0 (empty).
    pub(super) fn unpack(tag: u8, x: &[f64; PACKED_LEN]) -> Option<StoredValue> {
        let p = Vector3::new(x[0], x[1], x[2]);
        Some(match tag {
            1 => StoredValue::Scalar(x[0]),
            2 => StoredValue::Angle(x[0]),
            3 => StoredValue::Point(p),
            4 => StoredValue::Pose(Isometry3::from_parts(
                Translation3::from(p),
                UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(x[6], x[3], x[4], x[5])),
            )),
            _ => return None,
        })
    }
}

impl std::fmt::Display for StoredValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StoredValue::Scalar(x) => write!(f, "{x:.6}"),
            StoredValue::Angle(x) => write!(f, "{x:.6} rad ({:.3}°)", x.to_degrees()),
            StoredValue::Point(p) => write!(f, "({:.6}, {:.6}, {:.6}) m", p.x, p.y, p.z),
            StoredValue::Pose(pose) => {
                let t = pose.translation.vector;
                let (r, pch, y) = pose.rotation.euler_angles();
                write!(
                    f,
                    "({:.6}, {:.6}, {:.6}) m, rpy ({:.3}°, {:.3}°, {:.3}°)",
                    t.x,
                    t.y,
                    t.z,
                    r.to_degrees(),
                    pch.to_degrees(),
                    y.to_degrees()
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_survives_packing() {
        let pose = Isometry3::new(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.1, 0.2, -0.3));
        for v in [
            StoredValue::Scalar(2.5),
            StoredValue::Angle(-0.3),
            StoredValue::Point(Vector3::new(1.0, 2.0, 3.0)),
            StoredValue::Pose(pose),
        ] {
            let (tag, x) = v.pack();
            assert_eq!(StoredValue::unpack(tag, &x), Some(v));
        }
        assert_eq!(StoredValue::unpack(0, &[0.0; PACKED_LEN]), None);
    }
}
