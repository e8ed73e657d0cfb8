//! The "definitely written" analysis of a recorded flow (see the parent module).

use super::{Early, Edge, FlowNode, FlowRecorder, PhaseFlow, Sequencing};
use crate::form::FormError;
use crate::phases::Target;
use crate::store::cells::{SlotId, SlotSet};

impl FlowRecorder {
    /// What is definitely written once node `n` is done, when `avail` is written as it
    /// starts; reads that may come first go to `early` (when given).
    pub(super) fn analyse(
        &self,
        n: usize,
        avail: SlotSet,
        early: &mut Option<&mut Vec<Early>>,
    ) -> SlotSet {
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

    pub(super) fn early_error(&self, early: &Early) -> FormError {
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
}
