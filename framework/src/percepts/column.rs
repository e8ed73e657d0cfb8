//! [`Column`]: the name of one trace column, as the CSV header and the JSON Lines keys
//! write it (`tool_x`, `finger0_tip_fx`, `true_finger1_arc`).

use std::fmt;

/// A trace column's name: `{prefix}finger{i}_{name}` for a per-finger channel, else
/// `{prefix}{name}`. Kept in parts, so a row's values are enumerated without building
/// names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Column {
    /// Written before the finger (`true_` for ground truth), or empty.
    pub prefix: &'static str,
    /// The finger, for a per-finger channel.
    pub finger: Option<usize>,
    /// The channel's name.
    pub name: &'static str,
}

impl Column {
    /// A column of the whole hand.
    pub const fn named(name: &'static str) -> Column {
        Column {
            prefix: "",
            finger: None,
            name,
        }
    }

    /// A per-finger column.
    pub const fn finger(prefix: &'static str, finger: usize, name: &'static str) -> Column {
        Column {
            prefix,
            finger: Some(finger),
            name,
        }
    }
}

impl fmt::Display for Column {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.finger {
            Some(i) => write!(f, "{}finger{i}_{}", self.prefix, self.name),
            None => write!(f, "{}{}", self.prefix, self.name),
        }
    }
}
