//! A point field that takes a literal or a stored point: [`PointForm`] as the file writes
//! it, [`Point`] as the node holds it.

use nalgebra::Vector3;
use serde::{Deserialize, Deserializer};

use super::cells::StoreReader;
use super::value::ValueType;
use crate::form::{Builder, FieldKey, FormError, FormValue, Seg, Vocabulary, check};

/// A point as a file writes it: `(x, y, z)`, or `Stored("name")`, or
/// `Stored(name: "name", offset: (dx, dy, dz))`, all in the base frame, m.
#[derive(Clone, Debug, PartialEq)]
pub enum PointForm {
    /// A point, m.
    Literal((f64, f64, f64)),
    /// A point (or a pose's position) another node stored under `name`, read when the
    /// node starts, plus `offset`.
    Stored {
        /// The name it was stored under.
        name: String,
        /// Added to the stored point, m.
        offset: (f64, f64, f64),
    },
}

impl PointForm {
    /// The node's point, or a reader declared to the builder at `at`.
    pub fn build<V: Vocabulary>(&self, b: &mut dyn Builder<V>, at: &[Seg]) -> Option<Point> {
        match self {
            PointForm::Literal(p) => Some(Point::Literal(Vector3::new(p.0, p.1, p.2))),
            PointForm::Stored { name, offset } => {
                if !super::number::written_as_stored(b, at, "a point `(x, y, z)`") {
                    return None;
                }
                let reader = b.store_read(at, name, ValueType::Point)?;
                Some(Point::Stored {
                    reader,
                    offset: Vector3::new(offset.0, offset.1, offset.2),
                    value: Vector3::repeat(f64::NAN),
                })
            }
        }
    }
}

impl FormValue for PointForm {
    fn check_value(&self, name: &'static str) -> Result<(), FormError> {
        let (p, stored) = match self {
            PointForm::Literal(p) => (p, None),
            PointForm::Stored { name, offset } => (offset, Some(name)),
        };
        if let Some(stored) = stored {
            check::non_empty(name, stored)?;
        }
        [p.0, p.1, p.2]
            .iter()
            .try_for_each(|x| check::finite(name, x))
    }

    fn syntax() -> String {
        "(x, y, z) | Stored(\"name\") | Stored(name: \"name\", offset: (x, y, z))".into()
    }
}

/// One item of a parenthesised list: a coordinate, or the stored name.
enum Item {
    Number(f64),
    Name(String),
}

impl<'de> Deserialize<'de> for Item {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Item;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or a name in quotes")
            }
            fn visit_f64<E: serde::de::Error>(self, x: f64) -> Result<Item, E> {
                Ok(Item::Number(x))
            }
            fn visit_i64<E: serde::de::Error>(self, x: i64) -> Result<Item, E> {
                Ok(Item::Number(x as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, x: u64) -> Result<Item, E> {
                Ok(Item::Number(x as f64))
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Item, E> {
                Ok(Item::Name(s.to_owned()))
            }
        }
        d.deserialize_any(V)
    }
}

impl<'de> Deserialize<'de> for PointForm {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = PointForm;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a point `(x, y, z)` or `Stored(\"name\")`")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<PointForm, A::Error> {
                use serde::de::Error;
                let mut xyz = Vec::with_capacity(3);
                while let Some(item) = seq.next_element::<Item>()? {
                    match item {
                        Item::Name(name) if xyz.is_empty() => {
                            if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                                return Err(A::Error::custom(
                                    "write `Stored(\"name\")`, or name the fields: `Stored(name: \"name\", offset: (0.0, 0.0, 0.0))`",
                                ));
                            }
                            let offset = (0.0, 0.0, 0.0);
                            return Ok(PointForm::Stored { name, offset });
                        }
                        Item::Name(_) => {
                            return Err(A::Error::custom("a coordinate must be a number"));
                        }
                        Item::Number(x) => xyz.push(x),
                    }
                }
                match xyz[..] {
                    [x, y, z] => Ok(PointForm::Literal((x, y, z))),
                    _ => Err(A::Error::custom(format!(
                        "a point has three coordinates `(x, y, z)`, got {}",
                        xyz.len()
                    ))),
                }
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<PointForm, A::Error> {
                let (mut name, mut offset) = (None, (0.0, 0.0, 0.0));
                while let Some(FieldKey(key)) = map.next_key()? {
                    match key.as_str() {
                        "name" => name = Some(map.next_value::<String>()?),
                        "offset" => offset = map.next_value()?,
                        other => {
                            return Err(serde::de::Error::unknown_field(
                                other,
                                &["name", "offset"],
                            ));
                        }
                    }
                }
                let name = name.ok_or_else(|| serde::de::Error::missing_field("name"))?;
                Ok(PointForm::Stored { name, offset })
            }
        }
        d.deserialize_any(V)
    }
}

/// A node's point, base frame, m: a literal, or a stored point read when it starts.
#[derive(Clone, Debug)]
pub enum Point {
    /// A fixed point.
    Literal(Vector3<f64>),
    /// The stored point plus `offset`, read at [`start`](Self::start).
    Stored {
        /// Where it comes from.
        reader: StoreReader,
        /// Added to it, m.
        offset: Vector3<f64>,
        /// The point read at the last start (NaN before, or when nothing was stored).
        value: Vector3<f64>,
    },
}

impl Point {
    /// Reads the stored point, if this is one; false if nothing is stored yet.
    pub fn start(&mut self) -> bool {
        match self {
            Point::Literal(_) => true,
            Point::Stored {
                reader,
                offset,
                value,
            } => {
                *value = reader
                    .read()
                    .and_then(|v| v.point())
                    .map_or(Vector3::repeat(f64::NAN), |p| p + *offset);
                value.iter().all(|x| x.is_finite())
            }
        }
    }

    /// The point (a stored one as read at the last start).
    pub fn get(&self) -> Vector3<f64> {
        match self {
            Point::Literal(p) => *p,
            Point::Stored { value, .. } => *value,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<PointForm, ron::error::SpannedError> {
        ron::Options::default().from_str(text)
    }

    #[test]
    fn a_point_field_reads_literals_and_stored_points() {
        assert_eq!(
            read("(0.1, -2, 0.3)").unwrap(),
            PointForm::Literal((0.1, -2.0, 0.3))
        );
        let stored = |offset| PointForm::Stored {
            name: "touch_a".into(),
            offset,
        };
        assert_eq!(
            read("Stored(\"touch_a\")").unwrap(),
            stored((0.0, 0.0, 0.0))
        );
        assert_eq!(
            read("Stored(name: \"touch_a\", offset: (0.0, 0.0, 0.01))").unwrap(),
            stored((0.0, 0.0, 0.01))
        );
        assert!(read("(0.1, 0.2)").is_err());
        assert!(read("(0.1, \"a\", 0.2)").is_err());
        assert!(read("Stored(\"a\", 0.1)").is_err());
    }
}
