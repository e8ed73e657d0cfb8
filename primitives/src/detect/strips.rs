//! Which stress-rate strips a detector watches, and how a file chooses them.

use deft_framework::N_STRESS_STRIPS;
use deft_framework::form::FormError;
use serde::{Deserialize, Deserializer};

/// The outermost strips of the sensor (0 and the last): where the edge of a contact
/// centred on the fingertip lies, whose micro-slips precede gross slip (§2.4, Fig 2.15).
pub const EDGE_STRIPS: [bool; N_STRESS_STRIPS] = {
    let mut strips = [false; N_STRESS_STRIPS];
    strips[0] = true;
    strips[N_STRESS_STRIPS - 1] = true;
    strips
};

/// Which stress-rate strips `Slip` watches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StripChoice {
    /// Every strip.
    All,
    /// The outermost two (0 and 3), where the edge of a centred contact lies.
    Edges,
    /// The strips listed (0 to 3, strip 0 at the most negative arc).
    Only(Vec<u8>),
}

deft_framework::form_value!(StripChoice => "All | Edges | Only([i, ...])");

impl StripChoice {
    /// The strips chosen, as a mask over the strips.
    pub fn mask(&self) -> [bool; N_STRESS_STRIPS] {
        match self {
            StripChoice::All => [true; N_STRESS_STRIPS],
            StripChoice::Edges => EDGE_STRIPS,
            StripChoice::Only(list) => {
                let mut mask = [false; N_STRESS_STRIPS];
                for &i in list {
                    if let Some(m) = mask.get_mut(usize::from(i)) {
                        *m = true;
                    }
                }
                mask
            }
        }
    }
}

impl<'de> Deserialize<'de> for StripChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        /// The choice as written, named by its user word (ron's messages name the enum),
        /// with the list checked as it is read, so that an error points into it.
        #[derive(Deserialize)]
        #[serde(rename = "strip set")]
        enum Written {
            All,
            Edges,
            Only(StripList),
        }
        Ok(match Written::deserialize(d)? {
            Written::All => StripChoice::All,
            Written::Edges => StripChoice::Edges,
            Written::Only(StripList(list)) => StripChoice::Only(list),
        })
    }
}

/// A non-empty list of strips, each checked as it is read.
struct StripList(Vec<u8>);

impl<'de> Deserialize<'de> for StripList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        /// Reads the list itself, so that an empty one is reported before its `]` is
        /// read: ron places the error right after the `[`.
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = StripList;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a list of strips")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<StripList, A::Error> {
                let mut list = Vec::new();
                while let Some(StripIndex(i)) = seq.next_element()? {
                    list.push(i);
                }
                if list.is_empty() {
                    return Err(FormError::new("`Only` needs at least one strip")
                        .with_help("to watch every strip write `All`")
                        .into_de());
                }
                Ok(StripList(list))
            }
        }
        d.deserialize_seq(Visitor)
    }
}

/// A strip's index, checked to name a strip as it is read.
struct StripIndex(u8);

impl<'de> Deserialize<'de> for StripIndex {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let strip = u8::deserialize(d)?;
        if usize::from(strip) >= N_STRESS_STRIPS {
            return Err(FormError::new(format!(
                "there is no strip {strip}: strips are 0 to {}",
                N_STRESS_STRIPS - 1
            ))
            .into_de());
        }
        Ok(StripIndex(strip))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form_testing::{read, read_error};

    #[test]
    fn all_edges_or_a_list() {
        let mask = |text| read::<StripChoice>(text).unwrap().mask();
        assert_eq!(mask("All"), [true; 4]);
        assert_eq!(mask("Edges"), [true, false, false, true]);
        assert_eq!(mask("Only([2, 1, 2])"), [false, true, true, false]);
        assert_eq!(
            read::<StripChoice>("Only([3])").unwrap(),
            StripChoice::Only(vec![3])
        );
    }

    #[test]
    fn a_list_is_not_empty_and_names_strips_0_to_3() {
        let text = "Only([0, 4])";
        let (message, at) = read_error::<StripChoice>(text);
        assert_eq!(message, "there is no strip 4: strips are 0 to 3");
        assert_eq!(at, 10, "at the strip");
        let (message, at) = read_error::<StripChoice>("Only([])");
        assert_eq!(at, 7, "right after the `[`");
        assert_eq!(
            message,
            "`Only` needs at least one strip\n= help: to watch every strip write `All`"
        );
    }
}
