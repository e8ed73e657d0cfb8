//! The file form of [`Prioritized`]: `Prioritized([highest, ..., lowest])`, or with a
//! law, `Prioritized(form: Exact, levels: [highest, ..., lowest])`.
//!
//! Why two shapes rather than one struct: every task file writes the list alone, which
//! must keep its meaning, and ron cannot mix a named field with a positional list in
//! one struct. The deserialiser asks ron for "any" value, which under deft's
//! `UNWRAP_VARIANT_NEWTYPES` is the list (a sequence) or the named fields (a map), each
//! read at its own position, so errors keep their line and column.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

use super::{Prioritized, PriorityLaw};
use crate::form::{
    Builder, Documented, FieldDoc, FieldKey, FormValue, ItemDoc, NodeForm, Seg, Vocabulary,
};
use crate::node::Node;

/// The file form of [`Prioritized`].
#[derive(Clone, Debug, PartialEq)]
pub struct PrioritizedForm<N> {
    /// The law combining the levels (`Projected` unless written).
    pub form: PriorityLaw,
    /// The levels, highest first.
    pub levels: Vec<N>,
    /// Whether the file wrote the named shape, so that a level's errors are placed
    /// inside `levels: [...]` rather than in a bare list.
    pub named: bool,
}

const FIELDS: &[&str] = &["form", "levels"];
const SYNTAX: &str = "Prioritized([highest, ..., lowest]) or \
                      Prioritized(form: Projected | Exact, levels: [highest, ..., lowest])";

impl<N: FormValue> Documented for PrioritizedForm<N> {
    const DOC: ItemDoc = ItemDoc {
        name: "Prioritized",
        doc: "Strict priority: each child acts only in the null space of all children above \
              it, with damped pseudo-inverses near singularities. Done when all children are \
              done. Two laws: `Projected` (eq 4.7, the default: each level solved alone and \
              projected, which keeps the command small near singular configurations) and \
              `Exact` (the task-priority solution: each level solved for what is left of it in \
              the null space above, which meets every feasible level). They agree on axis \
              rows. They differ when rows couple: for `J1 = vx, x1 = 1` over \
              `J2 = vx + vy, x2 = 0`, Projected gives s = vx (J2 s = 1) and Exact \
              s = vx - vy (J2 s = 0, as asked).",
        syntax: Some(SYNTAX),
        fields: &[
            FieldDoc {
                name: "form",
                syntax: <PriorityLaw as FormValue>::syntax,
                default: Some("Projected"),
                doc: "Which law: `Projected` (eq 4.7) or `Exact` (task-priority). In the \
                      named shape only; `Prioritized([...])` is `Projected`.",
            },
            FieldDoc {
                name: "levels",
                syntax: <Vec<N> as FormValue>::syntax,
                default: None,
                doc: "The children, highest priority first (the whole list in the bare shape).",
            },
        ],
    };
}

impl<N> FormValue for PrioritizedForm<N> {
    fn syntax() -> String {
        "Prioritized([...])".into()
    }
}

impl<'de, N: Deserialize<'de>> Deserialize<'de> for PrioritizedForm<N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(FormVisitor(std::marker::PhantomData))
    }
}

struct FormVisitor<N>(std::marker::PhantomData<N>);

impl<'de, N: Deserialize<'de>> Visitor<'de> for FormVisitor<N> {
    type Value = PrioritizedForm<N>;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(SYNTAX)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        let levels = Vec::deserialize(de::value::SeqAccessDeserializer::new(seq))?;
        Ok(PrioritizedForm {
            form: PriorityLaw::default(),
            levels,
            named: false,
        })
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let (mut form, mut levels) = (None, None);
        while let Some(FieldKey(key)) = map.next_key()? {
            match key.as_str() {
                "form" if form.is_some() => return Err(de::Error::duplicate_field("form")),
                "form" => form = Some(map.next_value()?),
                "levels" if levels.is_some() => {
                    return Err(de::Error::duplicate_field("levels"));
                }
                "levels" => levels = Some(map.next_value()?),
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        Ok(PrioritizedForm {
            form: form.unwrap_or_default(),
            levels: levels.ok_or_else(|| de::Error::missing_field("levels"))?,
            named: true,
        })
    }
}

impl<V: Vocabulary> NodeForm<V> for PrioritizedForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let list = if self.named {
            Seg::Field("levels")
        } else {
            Seg::Index(0)
        };
        let children = super::super::build_children_at("Prioritized", list, &self.levels, b)?;
        Some(Box::new(Prioritized::with_law(self.form, children)))
    }
}
