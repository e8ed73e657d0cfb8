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
    name: &'static str,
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

    /// Starts recording a new child of the current node (a node or a detector called
    /// `name`); returns what to pass to [`leave`](Self::leave) when it is built.
    pub fn enter(&mut self, name: &'static str) -> usize {
        let id = self.nodes.len();
        self.nodes.push(FlowNode {
            name,
            ..FlowNode::default()
        });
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

    /// What is definitely written once node `n` is done, when `avail` is written as it
    /// starts; reads that may come first go to `early` (when given).
    fn analyse(&self, n: usize, avail: SlotSet, early: &mut Option<&mut Vec<Early>>) -> SlotSet {
        let node = &self.nodes[n];
        if let Some(early) = early.as_deref_mut() {
            for &r in &node.reads {
                if !avail.contains(self.reads[r].slot) {
                    early.push(Early {
                        read: r,
                        path: None,
                        local: false,
                    });
                }
            }
        }
        let children = &node.children;
        let done = match &node.seq {
            Sequencing::Together => children
                .iter()
                .fold(avail, |w, &c| w.union(self.analyse(c, avail, early))),
            Sequencing::InOrder => children
                .iter()
                .fold(avail, |w, &c| self.analyse(c, w, early)),
            Sequencing::Alternatives => {
                let all = children.iter().fold(SlotSet::ALL, |w, &c| {
                    w.intersection(self.analyse(c, avail, early))
                });
                if children.is_empty() {
                    avail
                } else {
                    all.union(avail)
                }
            }
            Sequencing::Phases(flow) => self.analyse_phases(node, flow, avail, early),
        };
        done.union(node.writes)
    }

    /// What a transition out of a phase guarantees: what held on entering it, what its
    /// detector writes, and the phase node's writes if the event means it is done.
    fn edge_writes(&self, node: &FlowNode, edge: &Edge, entry: SlotSet, done: SlotSet) -> SlotSet {
        let d = &self.nodes[node.children[edge.detector]];
        let w = entry.union(d.writes);
        if d.implies_done { w.union(done) } else { w }
    }

    /// The fixed point of a phase machine: per phase, what is written on every path
    /// into it (`None`: not reached), and what its node guarantees when done.
    fn phase_entries(
        &self,
        node: &FlowNode,
        flow: &PhaseFlow,
        avail: SlotSet,
    ) -> (Vec<Option<SlotSet>>, Vec<SlotSet>) {
        let n = flow.phases.len();
        let mut entry: Vec<Option<SlotSet>> = vec![None; n];
        let mut done = vec![SlotSet::EMPTY; n];
        if flow.start >= n {
            return (entry, done);
        }
        entry[flow.start] = Some(avail);
        // Each pass can only shrink an entry set or reach a new phase, so this ends
        // within (phases × 64 + phases) passes.
        loop {
            let mut changed = false;
            for p in 0..n {
                let Some(e) = entry[p] else { continue };
                done[p] = self.analyse(node.children[flow.phases[p].run], e, &mut None);
                for edge in flow.phases[p].on.iter().chain(&flow.guards) {
                    let Target::Phase(q) = edge.target else {
                        continue;
                    };
                    let w = self.edge_writes(node, edge, e, done[p]);
                    let meet = entry[q].map_or(w, |old| old.intersection(w));
                    if entry[q] != Some(meet) {
                        entry[q] = Some(meet);
                        changed = true;
                    }
                }
            }
            if !changed {
                return (entry, done);
            }
        }
    }

    fn analyse_phases(
        &self,
        node: &FlowNode,
        flow: &PhaseFlow,
        avail: SlotSet,
        early: &mut Option<&mut Vec<Early>>,
    ) -> SlotSet {
        let (entry, done) = self.phase_entries(node, flow, avail);
        if let Some(early) = early.as_deref_mut() {
            for edge in &flow.guards {
                self.analyse(node.children[edge.detector], avail, &mut Some(&mut *early));
            }
            for (p, phase) in flow.phases.iter().enumerate() {
                let Some(e) = entry[p] else { continue };
                let first = early.len();
                self.analyse(node.children[phase.run], e, &mut Some(&mut *early));
                for edge in &phase.on {
                    self.analyse(node.children[edge.detector], e, &mut Some(&mut *early));
                }
                for found in &mut early[first..] {
                    if found.path.is_some() || found.local {
                        continue;
                    }
                    let slot = self.reads[found.read].slot;
                    // A writer inside the phase's own node: the order within the phase
                    // is the cause (a sibling running alongside), not the way into it.
                    if self.writes_below(node.children[phase.run], slot) {
                        found.local = true;
                    } else {
                        found.path = Some(self.path_without(node, flow, &entry, &done, p, slot));
                    }
                }
            }
        }
        let mut succeed: Option<SlotSet> = None;
        for (p, phase) in flow.phases.iter().enumerate() {
            let Some(e) = entry[p] else { continue };
            for edge in phase.on.iter().chain(&flow.guards) {
                if edge.target == Target::Succeed {
                    let w = self.edge_writes(node, edge, e, done[p]);
                    succeed = Some(succeed.map_or(w, |s| s.intersection(w)));
                }
            }
        }
        succeed.unwrap_or(avail)
    }

    /// Whether node `n` or anything below it stores `slot`.
    fn writes_below(&self, n: usize, slot: SlotId) -> bool {
        let node = &self.nodes[n];
        node.writes.contains(slot) || node.children.iter().any(|&c| self.writes_below(c, slot))
    }

    /// The shortest path from the start to phase `to` on which nothing writes `slot`,
    /// as `start → a → to`.
    fn path_without(
        &self,
        node: &FlowNode,
        flow: &PhaseFlow,
        entry: &[Option<SlotSet>],
        done: &[SlotSet],
        to: usize,
        slot: SlotId,
    ) -> String {
        let n = flow.phases.len();
        let mut came_from: Vec<Option<usize>> = vec![None; n];
        let mut seen = vec![false; n];
        let mut queue = std::collections::VecDeque::from([flow.start]);
        seen[flow.start] = true;
        while let Some(p) = queue.pop_front() {
            if p == to {
                break;
            }
            let Some(e) = entry[p] else { continue };
            for edge in flow.phases[p].on.iter().chain(&flow.guards) {
                let Target::Phase(q) = edge.target else {
                    continue;
                };
                let writes = self.edge_writes(node, edge, e, done[p]);
                if !seen[q] && !writes.contains(slot) {
                    seen[q] = true;
                    came_from[q] = Some(p);
                    queue.push_back(q);
                }
            }
        }
        let mut path = vec![to];
        while let Some(p) = came_from[*path.last().unwrap_or(&to)] {
            path.push(p);
        }
        let names: Vec<String> = (path.iter().rev())
            .map(|&p| format!("`{}`", flow.names[p]))
            .collect();
        names.join(" → ")
    }

    fn early_error(&self, early: &Early) -> FormError {
        let read = &self.reads[early.read];
        let slot = &self.slots[usize::from(read.slot.0)];
        let how = match &early.path {
            Some(path) => format!("the phases {path} reach it without storing it"),
            None => "it is read as its node starts, and nothing that is done by then stores it \
                     (a node running alongside its writer, or before it)"
                .to_owned(),
        };
        let mut e = FormError::new(format!(
            "`{}` may be read before it is stored: {how}",
            slot.name
        ))
        .with_help(
            "store it in an earlier phase or an earlier child of a Serial, or move to this \
             phase only on the event that stores it",
        )
        .at(&read.at);
        for (at, _) in &slot.writers {
            e = e.also_at(at, "stored here");
        }
        e
    }

    /// The names of the nodes recorded, depth first (for tests).
    #[doc(hidden)]
    pub fn node_names(&self) -> Vec<&'static str> {
        self.nodes.iter().map(|n| n.name).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::Quantity;

    const FORCE: ValueType = ValueType::Scalar(Quantity::Force);

    fn no_help(_: &str, _: &[&str]) -> Option<String> {
        None
    }

    /// A leaf that writes `w` and reads `r` (either may be empty).
    fn leaf(f: &mut FlowRecorder, name: &'static str, w: &str, r: &str) {
        let parent = f.enter(name);
        if !w.is_empty() {
            f.write(&[Seg::Field("into")], w, FORCE).unwrap();
        }
        if !r.is_empty() {
            f.read(&[Seg::Field("from")], r, FORCE).unwrap();
        }
        f.leave(parent);
    }

    fn errors(f: FlowRecorder) -> Vec<String> {
        f.finish(&no_help)
            .errors
            .into_iter()
            .map(|e| e.message)
            .collect()
    }

    #[test]
    fn a_detector_with_into_stores_on_the_edge_it_fires() {
        // Phases: wait --(ForceAbove into "f")--> hold (reads "f"); wait --(After)--> hold.
        let build = |second_edge_writes: bool| {
            let mut f = FlowRecorder::new();
            let phases = f.enter("Phases");
            leaf(&mut f, "Wait", "", "");
            leaf(&mut f, "ForceAbove", "f", "");
            leaf(
                &mut f,
                "After",
                if second_edge_writes { "f" } else { "" },
                "",
            );
            leaf(&mut f, "Hold", "", "f");
            let edge = |detector, target| Edge { detector, target };
            f.sequence(Sequencing::Phases(PhaseFlow {
                names: vec!["wait".into(), "hold".into()],
                start: 0,
                phases: vec![
                    PhaseEdges {
                        run: 0,
                        on: vec![edge(1, Target::Phase(1)), edge(2, Target::Phase(1))],
                    },
                    PhaseEdges { run: 3, on: vec![] },
                ],
                guards: vec![],
            }));
            f.leave(phases);
            errors(f)
        };
        assert_eq!(build(true), Vec::<String>::new());
        assert_eq!(
            build(false),
            [
                "`f` may be read before it is stored: the phases `wait` → `hold` reach it without storing it"
            ]
        );
    }

    #[test]
    fn serial_children_see_earlier_writes_and_fallbacks_only_common_ones() {
        let mut f = FlowRecorder::new();
        let serial = f.enter("Serial");
        f.sequence(Sequencing::InOrder);
        let fallback = f.enter("Fallback");
        f.sequence(Sequencing::Alternatives);
        leaf(&mut f, "A", "both", "");
        let b = f.enter("Serial");
        f.sequence(Sequencing::InOrder);
        leaf(&mut f, "B", "both", "");
        leaf(&mut f, "B2", "one", "");
        f.leave(b);
        f.leave(fallback);
        leaf(&mut f, "ReadsBoth", "", "both");
        leaf(&mut f, "ReadsOne", "", "one");
        f.leave(serial);
        let found = errors(f);
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(
            found[0].starts_with("`one` may be read before it is stored"),
            "{found:?}"
        );
    }

    #[test]
    fn two_types_for_one_name_are_an_error_at_the_second_writer() {
        let mut f = FlowRecorder::new();
        let parent = f.enter("Serial");
        f.write(&[Seg::Index(0)], "x", FORCE).unwrap();
        f.write(&[Seg::Index(1)], "x", ValueType::Angle).unwrap();
        f.read(&[Seg::Index(2)], "x", FORCE).unwrap();
        f.leave(parent);
        let report = f.finish(&no_help);
        assert_eq!(report.errors.len(), 1, "{:?}", report.errors);
        assert_eq!(report.errors[0].at, [Seg::Index(1)]);
    }
}
