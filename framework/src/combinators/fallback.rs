//! `Fallback`: alternatives in turn, each until one is done (a behaviour tree's
//! selector: "try the grasp; if it fails, try the other one").

use crate::effort::Effort;
use crate::form::{Builder, Documented, FormValue, ItemDoc, NodeForm, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

use super::in_turn::InTurn;

/// Tries its children in order until one is done. The active child is ticked; when it
/// reports `Failed`, the rows and mode request it made this tick are taken back, it is
/// halted, and the next child is started and ticked in the same tick (so a child that
/// fails at once costs no idle tick, and a failed child's effort never reaches the
/// plant). A child that is done makes the `Fallback` done; it stays active and keeps
/// holding its goal until the `Fallback` is halted, as the last child of a `Serial`
/// does. When the last child fails the `Fallback` fails (that child's rows stay, as a
/// failing child's do everywhere). Each child is halted before the next is started;
/// a restarted `Fallback` begins again with its first child.
pub struct Fallback(InTurn);

impl Fallback {
    /// A fallback over `children`, first tried first (an empty one fails at once: no
    /// alternative can succeed).
    pub fn new(children: Vec<Box<dyn Node>>) -> Self {
        Fallback(InTurn::new(children, Status::Failed, Status::Failed))
    }

    /// Index of the active child.
    pub fn active(&self) -> usize {
        self.0.active()
    }
}

impl Node for Fallback {
    fn name(&self) -> &'static str {
        "Fallback"
    }

    fn needs(&self) -> Needs {
        self.0.needs()
    }

    fn start(&mut self, ctx: &TickContext) {
        self.0.start(ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.0.tick(ctx, effort)
    }

    fn halt(&mut self, ctx: &TickContext) {
        self.0.halt(ctx);
    }
}

/// The file form of [`Fallback`]: `Fallback([node, ...])`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(transparent)]
pub struct FallbackForm<N>(pub Vec<N>);

impl<N> Documented for FallbackForm<N> {
    const DOC: ItemDoc = ItemDoc::positional(
        "Fallback",
        "Fallback([first choice, ..., last resort])",
        "Tries its children in order until one is done: a child that fails is halted, its \
         effort taken back, and the next one started in the same tick. Done when a child is \
         done (that child keeps holding its goal); failed when the last child fails.",
    );
}

impl<N> FormValue for FallbackForm<N> {
    fn syntax() -> String {
        "Fallback([...])".into()
    }
}

impl<V: Vocabulary> NodeForm<V> for FallbackForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        b.flow().sequence(crate::store::Sequencing::Alternatives);
        let children = super::build_children("Fallback", &self.0, b)?;
        Some(Box::new(Fallback::new(children)))
    }
}
