//! [`StoreScope`]: the root of a task that stores values: a new run starts with an empty
//! store, and traces can name the stored values.

use std::sync::Arc;

use super::cells::Store;
use crate::effort::Effort;
use crate::needs::Needs;
use crate::node::{Node, Status, TickContext};

/// Wraps a task's root: clears the task's store when the root starts (so a second run of
/// the same tree cannot read the first run's values) and names the stored values.
pub struct StoreScope {
    root: Box<dyn Node>,
    store: Arc<Store>,
    names: Vec<String>,
}

impl StoreScope {
    /// `root`, whose nodes use `store`, whose slots are `names`.
    pub fn new(root: Box<dyn Node>, store: Arc<Store>, names: Vec<String>) -> Self {
        StoreScope { root, store, names }
    }
}

impl Node for StoreScope {
    fn name(&self) -> &'static str {
        self.root.name()
    }

    fn needs(&self) -> Needs {
        self.root.needs()
    }

    fn start(&mut self, ctx: &TickContext) {
        self.store.clear();
        self.root.start(ctx);
    }

    fn tick(&mut self, ctx: &TickContext, effort: &mut Effort) -> Status {
        self.root.tick(ctx, effort)
    }

    fn halt(&mut self, ctx: &TickContext) {
        self.root.halt(ctx);
    }

    fn phase_names(&self) -> Vec<String> {
        self.root.phase_names()
    }

    fn stored(&self) -> Vec<(String, Option<crate::store::StoredValue>)> {
        (self.names.iter().enumerate())
            .map(|(i, name)| (name.clone(), self.store.get(super::SlotId(i as u8))))
            .collect()
    }
}
