//! `Orthogonal`: children that own disjoint axes, all active at once (§4.2.4: "tactile
//! and visual feedback control independent degrees of freedom").

use crate::axes::AxisSet;
use crate::effort::Effort;
use crate::form::{Builder, Documented, FormError, FormValue, ItemDoc, NodeForm, Seg, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Two children of an [`Orthogonal`] claim the same axes.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("children {first} and {second} of Orthogonal both command {}", .axes.names())]
pub struct OverlapError {
    /// Index of the earlier child.
    pub first: usize,
    /// Index of the later child.
    pub second: usize,
    /// The axes both claim.
    pub axes: AxisSet,
}

/// Ticks every child each tick and stacks their task rows. Children own disjoint axes
/// (checked when built), so no child's rows can disturb another's. Done when all
/// children are done; failed as soon as one fails.
pub struct Orthogonal {
    children: Vec<Box<dyn Node>>,
}

impl Orthogonal {
    /// An orthogonal combination; fails if two children declare a common axis.
    pub fn new(children: Vec<Box<dyn Node>>) -> Result<Self, OverlapError> {
        let axes: Vec<AxisSet> = children.iter().map(|c| c.needs().axes).collect();
        for (second, b) in axes.iter().enumerate() {
            for (first, a) in axes[..second].iter().enumerate() {
                let common = a.intersection(*b);
                if !common.is_empty() {
                    return Err(OverlapError {
                        first,
                        second,
                        axes: common,
                    });
                }
            }
        }
        Ok(Orthogonal { children })
    }
}

impl Node for Orthogonal {
    fn name(&self) -> &'static str {
        "Orthogonal"
    }

    fn needs(&self) -> Needs {
        super::union_needs(&self.children)
    }

    fn start(&mut self, ctx: &TickContext) {
        super::start_all(&mut self.children, ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        super::all_done(self.children.iter_mut().map(|c| c.tick(ctx, effort)))
    }

    fn halt(&mut self, ctx: &TickContext) {
        super::halt_all(&mut self.children, ctx);
    }
}

/// The file form of [`Orthogonal`]: `Orthogonal([node, ...])`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(transparent)]
pub struct OrthogonalForm<N>(pub Vec<N>);

impl<N> Documented for OrthogonalForm<N> {
    const DOC: ItemDoc = ItemDoc::positional(
        "Orthogonal",
        "Orthogonal([node, ...])",
        "Children on disjoint axes, all active at once; overlapping axes are an error at load. \
         Done when all children are done.",
    );
}

impl<N> FormValue for OrthogonalForm<N> {
    fn syntax() -> String {
        "Orthogonal([...])".into()
    }
}

impl<V: Vocabulary> NodeForm<V> for OrthogonalForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let children = super::build_children("Orthogonal", &self.0, b)?;
        match Orthogonal::new(children) {
            Ok(node) => Some(Box::new(node)),
            Err(overlap) => {
                b.error(overlap_error(&overlap));
                None
            }
        }
    }
}

/// The overlap as a form error: at the later child, pointing back at the earlier one.
fn overlap_error(o: &OverlapError) -> FormError {
    let child = |i| [Seg::Index(0), Seg::Index(i)];
    let axes = o.axes.names();
    FormError::new(format!(
        "orthogonal overlap: children {} and {} of Orthogonal both command {axes}",
        o.first, o.second
    ))
    .with_help(
        "Orthogonal children must own disjoint axes; to let one act only where the other \
         does not, use Prioritized",
    )
    .at(&child(o.second))
    .also_at(&child(o.first), format!("this child commands {axes}"))
    .also_at(&child(o.second), "and so does this one")
}
