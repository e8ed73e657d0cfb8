//! `Serial`: children in turn, each until it succeeds ("vision then touch", §4.2.4).

use crate::effort::Effort;
use crate::form::{Builder, Documented, FormValue, ItemDoc, NodeForm, Vocabulary};
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Runs its children one after another. When the active child reports `Done`, it is
/// halted and the next child is started and ticked in the same tick (so a child that is
/// done at once costs no idle tick). When the last child is done the `Serial` is done;
/// the last child stays active and keeps holding its goal until the `Serial` is halted.
/// A failed child fails the `Serial`.
pub struct Serial {
    children: Vec<Box<dyn Node>>,
    active: usize,
}

impl Serial {
    /// A serial combination of `children` (an empty one is done at once).
    pub fn new(children: Vec<Box<dyn Node>>) -> Self {
        Serial {
            children,
            active: 0,
        }
    }

    /// Index of the active child.
    pub fn active(&self) -> usize {
        self.active
    }
}

impl Node for Serial {
    fn name(&self) -> &'static str {
        "Serial"
    }

    fn needs(&self) -> Needs {
        super::union_needs(&self.children)
    }

    fn start(&mut self, ctx: &TickContext) {
        self.active = 0;
        if let Some(first) = self.children.first_mut() {
            first.start(ctx);
        }
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        let last = match self.children.len() {
            0 => return Status::Done,
            n => n - 1,
        };
        let mark = effort.mark();
        loop {
            let status = self.children[self.active].tick(ctx, effort);
            if status != Status::Done || self.active == last {
                return status;
            }
            effort.rewind(mark);
            self.children[self.active].halt(ctx);
            self.active += 1;
            self.children[self.active].start(ctx);
        }
    }

    fn halt(&mut self, ctx: &TickContext) {
        if let Some(active) = self.children.get_mut(self.active) {
            active.halt(ctx);
        }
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

impl<N> FormValue for SerialForm<N> {}

impl<V: Vocabulary> NodeForm<V> for SerialForm<V::Node> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let children = super::build_children("Serial", &self.0, b)?;
        Some(Box::new(Serial::new(children)))
    }
}
