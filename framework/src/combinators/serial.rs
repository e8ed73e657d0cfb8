//! `Serial`: children in turn, each until it succeeds ("vision then touch", §4.2.4).

use crate::effort::Effort;
use crate::form::{Builder, Documented, FormValue, ItemDoc, NodeForm, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

use super::in_turn::InTurn;

/// Runs its children one after another. When the active child reports `Done`, it is
/// halted and the next child is started and ticked in the same tick (so a child that is
/// done at once costs no idle tick). When the last child is done the `Serial` is done;
/// the last child stays active and keeps holding its goal until the `Serial` is halted.
/// A failed child fails the `Serial`.
pub struct Serial(InTurn);

impl Serial {
    /// A serial combination of `children` (an empty one is done at once).
    pub fn new(children: Vec<Box<dyn Node>>) -> Self {
        Serial(InTurn::new(children, Status::Done, Status::Done))
    }

    /// Index of the active child.
    pub fn active(&self) -> usize {
        self.0.active()
    }
}

impl Node for Serial {
    fn name(&self) -> &'static str {
        "Serial"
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

/// The file form of [`Serial`]: `Serial([node, ...])`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(transparent)]
pub struct SerialForm<N>(pub Vec<N>);

impl<N> Documented for SerialForm<N> {
    const DOC: ItemDoc = ItemDoc::positional(
        "Serial",
        "Serial([node, ...])",
        "Runs its children one after another, each until it is done (\"vision then touch\", §4.2.4). \
         A child that is done hands over in the same tick; the last one keeps holding its goal.",
    );
}

impl<N> FormValue for SerialForm<N> {
    fn syntax() -> String {
        "Serial([...])".into()
    }
}

impl<V: Vocabulary> NodeForm<V> for SerialForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        b.flow().sequence(crate::store::Sequencing::InOrder);
        let children = super::build_children("Serial", &self.0, b)?;
        Some(Box::new(Serial::new(children)))
    }
}
