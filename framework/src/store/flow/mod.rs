//! [`FlowRecorder`]: what a task's nodes store and read, recorded while the task is
//! built, and the checks made before it runs: every read names something written, with
//! the type it was written with, and no path through the task reaches a read before a
//! write.
//!
//! The analysis is a "definitely written" data flow over the node tree. A writing node
//! guarantees its value once it is `Done`; a detector with `into:` once it fires. A
//! `Serial` child starts after the previous ones are done, so it may read what they
//! write; children that run together (`Orthogonal`, `Prioritized`) may not read each
//! other's values; a `Fallback` guarantees only what every alternative writes. In a phase
//! machine a value is written on entering a phase when it is written on *every* path
//! there: the meet over incoming transitions, each adding what its event guarantees
//! (`Done` the phase node's writes, a detector with `into:` its own), solved to a fixed
//! point over the phase graph.

use std::sync::Arc;

use super::cells::{MAX_STORED, SlotId, SlotSet, Store, StoreReader, StoreWriter};
use super::value::ValueType;
use crate::form::{FormError, Seg};
use crate::phases::Target;

/// How a combinator runs the children it built (in the order it built them).
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Sequencing {
    /// All start together, done when all are done (`Orthogonal`, `Prioritized`, and any
    /// node that says nothing).
    #[default]
    Together,
    /// Each starts when the one before is done (`Serial`).
    InOrder,
    /// Each starts when the one before failed; done when one is done (`Fallback`).
    Alternatives,
    /// A phase machine.
    Phases(PhaseFlow),
}

/// A phase machine's graph in terms of the children its form built.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseFlow {
    /// The phases' names, for messages.
    pub names: Vec<String>,
    /// The start phase.
    pub start: usize,
    /// Per phase: the child index of its node and its transitions.
    pub phases: Vec<PhaseEdges>,
    /// Guards, watched in every phase.
    pub guards: Vec<Edge>,
}

/// One phase of a [`PhaseFlow`].
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseEdges {
    /// Child index of the phase's node.
    pub run: usize,
    /// Its transitions.
    pub on: Vec<Edge>,
}

/// A transition: the child index of its detector and where it leads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// Child index of the detector.
    pub detector: usize,
    /// Where it leads.
    pub target: Target,
}

/// One node or detector of the tree, as the flow sees it.
#[derive(Debug, Default)]
struct FlowNode {
    children: Vec<usize>,
    reads: Vec<usize>,
    writes: SlotSet,
    /// A detector that fires only when its phase's node is done (`Done`).
    implies_done: bool,
    seq: Sequencing,
}

/// A read of a stored value.
#[derive(Debug)]
struct Read {
    slot: SlotId,
    ty: ValueType,
    at: Vec<Seg>,
}

/// A name and who writes and reads it.
#[derive(Debug)]
struct Slot {
    name: String,
    writers: Vec<(Vec<Seg>, ValueType)>,
    read: bool,
}

/// Records stores and reads while a task is built, then checks them.
pub struct FlowRecorder {
    nodes: Vec<FlowNode>,
    current: usize,
    slots: Vec<Slot>,
    reads: Vec<Read>,
    store: Arc<Store>,
}

/// What the checks found.
#[derive(Debug, Default)]
pub struct FlowReport {
    /// Errors, each at its reader or writer (paths from where recording began).
    pub errors: Vec<FormError>,
    /// Warnings (a value nothing reads).
    pub warnings: Vec<FormError>,
    /// The stored names, by slot.
    pub names: Vec<String>,
}

/// A read that may come before its write.
struct Early {
    read: usize,
    path: Option<String>,
    /// The cause is inside the node being started (a sibling running alongside), not
    /// the way into its phase: no phase path is named.
    local: bool,
}

impl Default for FlowRecorder {
    fn default() -> Self {
        Self::new()
    }
}

impl FlowRecorder {
    /// A recorder whose current node is the scope the task's root is built in.
    pub fn new() -> Self {
        FlowRecorder {
            nodes: vec![FlowNode::default()],
            current: 0,
            slots: Vec::new(),
            reads: Vec::new(),
            store: Store::new(),
        }
    }

    /// The store the task's handles point into.
    pub fn store(&self) -> &Arc<Store> {
        &self.store
    }

    /// Starts recording a new child of the current node (a node or a detector); returns
    /// what to pass to [`leave`](Self::leave) when it is built.
    pub fn enter(&mut self) -> usize {
        let id = self.nodes.len();
        self.nodes.push(FlowNode::default());
        self.nodes[self.current].children.push(id);
        std::mem::replace(&mut self.current, id)
    }

    /// Goes back to the node that was current before the matching [`enter`](Self::enter).
    pub fn leave(&mut self, parent: usize) {
        self.current = parent;
    }

    /// How many children the current node has built so far (the index the next one
    /// gets in its [`Sequencing`]).
    pub fn children_so_far(&self) -> usize {
        self.nodes[self.current].children.len()
    }

    /// Says how the current node runs its children.
    pub fn sequence(&mut self, seq: Sequencing) {
        self.nodes[self.current].seq = seq;
    }

    /// Says that the current detector fires only when its phase's node is done.
    pub fn implies_done(&mut self) {
        self.nodes[self.current].implies_done = true;
    }

    fn slot(&mut self, name: &str, at: &[Seg]) -> Result<SlotId, FormError> {
        if let Some(i) = self.slots.iter().position(|s| s.name == name) {
            return Ok(SlotId(i as u8));
        }
        if self.slots.len() >= MAX_STORED {
            return Err(FormError::new(format!(
                "a task can store at most {MAX_STORED} names; `{name}` is one too many"
            ))
            .at(at));
        }
        self.slots.push(Slot {
            name: name.to_owned(),
            writers: Vec::new(),
            read: false,
        });
        Ok(SlotId((self.slots.len() - 1) as u8))
    }

    /// The current node writes `name` as a `ty` (declared at `at`) once it is done, or
    /// once it fires for a detector.
    pub fn write(
        &mut self,
        at: &[Seg],
        name: &str,
        ty: ValueType,
    ) -> Result<StoreWriter, FormError> {
        let slot = self.slot(name, at)?;
        self.slots[usize::from(slot.0)]
            .writers
            .push((at.to_vec(), ty));
        let node = &mut self.nodes[self.current];
        node.writes = node.writes.with(slot);
        Ok(StoreWriter::new(self.store.clone(), slot))
    }

    /// The current node reads `name` as a `ty` (at `at`) when it starts.
    pub fn read(
        &mut self,
        at: &[Seg],
        name: &str,
        ty: ValueType,
    ) -> Result<StoreReader, FormError> {
        let slot = self.slot(name, at)?;
        self.slots[usize::from(slot.0)].read = true;
        self.nodes[self.current].reads.push(self.reads.len());
        self.reads.push(Read {
            slot,
            ty,
            at: at.to_vec(),
        });
        Ok(StoreReader::new(self.store.clone(), slot))
    }

    /// Checks everything recorded: names, types, and reads before writes.
    /// `did_you_mean` gives the help for a name nothing stores, from the stored names.
    pub fn finish(self, did_you_mean: &dyn Fn(&str, &[&str]) -> Option<String>) -> FlowReport {
        let mut report = FlowReport {
            names: self.slots.iter().map(|s| s.name.clone()).collect(),
            ..FlowReport::default()
        };
        self.check_names_and_types(&mut report, did_you_mean);
        if report.errors.is_empty() {
            let mut early = Vec::new();
            self.analyse(0, SlotSet::EMPTY, &mut Some(&mut early));
            for e in early {
                report.errors.push(self.early_error(&e));
            }
        }
        report
    }

    fn check_names_and_types(
        &self,
        report: &mut FlowReport,
        did_you_mean: &dyn Fn(&str, &[&str]) -> Option<String>,
    ) {
        let written: Vec<&str> = (self.slots.iter())
            .filter(|s| !s.writers.is_empty())
            .map(|s| s.name.as_str())
            .collect();
        for slot in &self.slots {
            let Some((first_at, first_ty)) = slot.writers.first() else {
                continue;
            };
            for (at, ty) in &slot.writers[1..] {
                if ty != first_ty {
                    report.errors.push(
                        FormError::new(format!(
                            "`{}` is stored here as {} but elsewhere as {}",
                            slot.name,
                            ty.describe(),
                            first_ty.describe()
                        ))
                        .with_help("store different quantities under different names")
                        .at(at)
                        .also_at(first_at, "stored here first"),
                    );
                }
            }
            if !slot.read {
                report.warnings.push(
                    FormError::new(format!("`{}` is stored but nothing reads it", slot.name))
                        .at(first_at),
                );
            }
        }
        for read in &self.reads {
            let slot = &self.slots[usize::from(read.slot.0)];
            match slot.writers.first() {
                None => {
                    let mut e = FormError::new(format!(
                        "nothing stores `{}`: no node or event of the task has `into: \"{}\"`",
                        slot.name, slot.name
                    ))
                    .at(&read.at);
                    e.help = did_you_mean(&slot.name, &written);
                    report.errors.push(e);
                }
                Some((at, ty)) if *ty != read.ty => report.errors.push(
                    FormError::new(format!(
                        "`{}` is {} but this field takes {}",
                        slot.name,
                        ty.describe(),
                        read.ty.describe()
                    ))
                    .at(&read.at)
                    .also_at(at, "stored here"),
                ),
                Some(_) => {}
            }
        }
    }
}

mod analysis;
#[cfg(test)]
mod tests;
