//! [`TaskBuilder`]: the framework's [`Builder`] over a file, through a [`Checker`].

use deft_framework::form::{Builder, FormError, Seg};
use deft_framework::store::{FlowRecorder, StoreReader, StoreScope, StoreWriter, ValueType};
use deft_framework::{Detector, Node, PlantSpec};

use super::plant_check::lacks;
use crate::check::Checker;
use crate::registry::{EventSpec, NodeSpec, TaskVocabulary};
use crate::source::did_you_mean;

/// Deepest nesting of nodes a task may have (combinators and phase machines count).
pub const MAX_NODE_DEPTH: usize = 24;

/// Builds nodes and detectors of one file, placing every error at its value.
pub struct TaskBuilder<'c, 'f> {
    c: &'c mut Checker<'f>,
    plant: Option<&'c PlantSpec>,
    depth: usize,
    nodes: usize,
    /// Length of the checker's path where the builder began: flow paths are relative to it.
    base: usize,
    flow: FlowRecorder,
}

impl<'c, 'f> TaskBuilder<'c, 'f> {
    /// A builder reporting to `c` (at the path `c` is at), checking against `plant`.
    pub fn new(c: &'c mut Checker<'f>, plant: Option<&'c PlantSpec>) -> Self {
        let base = c.path().len();
        TaskBuilder {
            c,
            plant,
            depth: 0,
            nodes: 0,
            base,
            flow: FlowRecorder::new(),
        }
    }

    /// How many nodes were built so far.
    pub fn nodes_built(&self) -> usize {
        self.nodes
    }

    /// Checks the stored values of everything built (errors and warnings reported at
    /// their values) and returns `root` ready to run: the root of a tree that stores
    /// values gets the scope that empties its store as each run starts.
    pub fn finish(self, root: Option<Box<dyn Node>>) -> Option<Box<dyn Node>> {
        if !self.c.errors.is_empty() {
            // A tree that did not build is not analysed: its flow may lack children.
            return root;
        }
        let store = self.flow.store().clone();
        let report = self.flow.finish(&did_you_mean);
        for e in report.errors {
            self.c.report(e);
        }
        for w in report.warnings {
            self.c.warn(w);
        }
        root.map(|root| match report.names.is_empty() {
            true => root,
            false => Box::new(StoreScope::new(root, store, report.names)) as Box<dyn Node>,
        })
    }

    /// Runs `f` with the checker at `at` below where it is.
    fn under<R>(&mut self, at: &[Seg], f: impl FnOnce(&mut Self) -> R) -> R {
        at.iter().for_each(|&s| self.c.push(s));
        let r = f(self);
        at.iter().for_each(|_| self.c.pop());
        r
    }

    /// The path of `at` below the current value, from where the builder began.
    fn flow_path(&self, at: &[Seg]) -> Vec<Seg> {
        self.c.path()[self.base..]
            .iter()
            .chain(at)
            .copied()
            .collect()
    }

    /// Reports `needs` the plant lacks, at the current value.
    fn check_plant(&mut self, what: &str, needs: deft_framework::Needs) {
        if let Some(plant) = self.plant
            && let Some(e) = lacks(what, needs, plant)
        {
            self.error(e);
        }
    }
}

impl Builder<TaskVocabulary> for TaskBuilder<'_, '_> {
    fn node(&mut self, at: &[Seg], spec: &NodeSpec) -> Option<Box<dyn Node>> {
        self.under(at, |b| {
            if b.depth >= MAX_NODE_DEPTH {
                b.error(FormError::new(format!("nodes are nested more than {MAX_NODE_DEPTH} deep")).with_help(
                    "flatten the tree: Serial, Prioritized and Orthogonal take any number of children",
                ));
                return None;
            }
            b.depth += 1;
            b.nodes += 1;
            let before = b.c.errors.len();
            let parent = b.flow.enter();
            let node = spec.build(b);
            b.flow.leave(parent);
            b.depth -= 1;
            // A need the plant lacks is reported at the deepest node that has it: a
            // combinator whose children all passed needs nothing they do not.
            if let Some(node) = &node
                && b.c.errors.len() == before
            {
                b.check_plant(node.name(), node.needs());
            }
            node.filter(|_| b.c.errors.len() == before)
        })
    }

    fn detector(&mut self, at: &[Seg], spec: &EventSpec) -> Option<Box<dyn Detector>> {
        self.under(at, |b| {
            let before = b.c.errors.len();
            let parent = b.flow.enter();
            let detector = spec.build(b);
            b.flow.leave(parent);
            let detector = detector?;
            b.check_plant(detector.kind().name(), detector.needs());
            (b.c.errors.len() == before).then_some(detector)
        })
    }

    fn error(&mut self, error: FormError) {
        self.c.report(error);
    }

    fn plant(&self) -> Option<&PlantSpec> {
        self.plant
    }

    fn word_at(&self, at: &[Seg]) -> String {
        self.c.identifier_at(at)
    }

    fn did_you_mean(&self, found: &str, candidates: &[&str]) -> Option<String> {
        did_you_mean(found, candidates)
    }

    fn store_write(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreWriter> {
        let path = self.flow_path(at);
        self.flow
            .write(&path, name, ty)
            .map_err(|e| self.c.report(e.at(at)))
            .ok()
    }

    fn store_read(&mut self, at: &[Seg], name: &str, ty: ValueType) -> Option<StoreReader> {
        let path = self.flow_path(at);
        self.flow
            .read(&path, name, ty)
            .map_err(|e| self.c.report(e.at(at)))
            .ok()
    }

    fn flow(&mut self) -> &mut FlowRecorder {
        &mut self.flow
    }
}
