//! The file form of [`Phases`]: `Phases(start: "…", phases: [Phase(…), …], guards: […])`,
//! with the checks that need the whole machine (names, targets, reachability, transitions
//! that can never fire), each placed at the value it is about.

use std::collections::HashMap;

use serde::{Deserialize, Deserializer};

use crate::form::check::non_empty;
use crate::form::{Builder, FormError, FormValue, NodeForm, Seg, Vocabulary};
use crate::node::Node;
use crate::store::{Edge, PhaseEdges, PhaseFlow, Sequencing};

use super::graph::{Shadow, reachable, shadowed};
use super::{Phase, Phases, Target, Transition};

crate::form! {
    /// An event-driven phase machine (§1.2): runs one phase's node at a time and moves
    /// between phases on events. Guards are watched in every phase and win over the
    /// phase's own transitions. Leaving a phase halts its node before the next starts.
    /// A node failing in a phase with no `Failed` transition fails the task.
    PhasesForm<N, E> as "Phases" {
        /// Name of the phase to start in.
        start: String,
        /// The phases.
        phases: Vec<PhaseForm<N, E>>,
        /// `(event, target)` pairs watched in every phase; target is a phase name in
        /// quotes, `Succeed` or `Fail`.
        guards: Vec<(E, TargetForm)> = Vec::new(),
    }
}

crate::form! {
    /// One phase: a node to run and the transitions out of it, first match wins.
    PhaseForm<N, E> as "Phase" {
        /// The phase's name, unique in its machine.
        #[check(non_empty)]
        name: String,
        /// The node run while the phase is active.
        run: N,
        /// `(event, target)` pairs; target is a phase name in quotes, `Succeed` or `Fail`.
        on: Vec<(E, TargetForm)> = Vec::new(),
    }
}

/// Where a transition leads, as written: a phase name in quotes, or a bare identifier
/// (`Succeed` or `Fail`) whose spelling is checked when the machine is built (ron hands
/// a bare identifier over without its text).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TargetForm {
    /// `"name"`: a phase of the same machine.
    Phase(String),
    /// A bare identifier; see [`Builder::word_at`].
    Identifier,
}

impl FormValue for TargetForm {
    fn syntax() -> String {
        "target".into()
    }
}

impl<'de> Deserialize<'de> for TargetForm {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = TargetForm;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a phase name in quotes, `Succeed` or `Fail`")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<TargetForm, E> {
                Ok(TargetForm::Phase(s.to_owned()))
            }
            fn visit_unit<E: serde::de::Error>(self) -> Result<TargetForm, E> {
                Ok(TargetForm::Identifier)
            }
        }
        d.deserialize_any(V)
    }
}

/// The path of transition `j` of phase `i` (`None`: guard `j`), and of its parts.
fn transition_path(phase: Option<usize>, j: usize) -> Vec<Seg> {
    match phase {
        Some(i) => vec![
            Seg::Field("phases"),
            Seg::Index(i),
            Seg::Field("on"),
            Seg::Index(j),
        ],
        None => vec![Seg::Field("guards"), Seg::Index(j)],
    }
}

fn below(path: &[Seg], seg: Seg) -> Vec<Seg> {
    let mut p = path.to_vec();
    p.push(seg);
    p
}

/// The path of phase `i`'s name.
fn name_path(i: usize) -> [Seg; 3] {
    [Seg::Field("phases"), Seg::Index(i), Seg::Field("name")]
}

/// Transitions as written: `(event, target)` pairs.
type Written<E> = [(E, TargetForm)];

impl<N, E: PartialEq> PhasesForm<N, E> {
    /// Each phase's index by name, the start phase, and what is wrong with the names.
    fn names(&self) -> (HashMap<&str, usize>, Option<usize>, Vec<FormError>) {
        let mut problems = Vec::new();
        let mut index: HashMap<&str, usize> = HashMap::new();
        for (i, p) in self.phases.iter().enumerate() {
            if let Some(first) = index.insert(&p.name, i) {
                index.insert(&p.name, first);
                problems.push(
                    FormError::new(format!("two phases are named `{}`", p.name))
                        .at(&name_path(i))
                        .also_at(&name_path(first), "first used here"),
                );
            }
        }
        if self.phases.is_empty() {
            problems.push(
                FormError::new("a phase machine needs at least one phase")
                    .at(&[Seg::Field("phases")]),
            );
        }
        let start = index.get(self.start.as_str()).copied();
        (index, start, problems)
    }

    /// The phases no transition leads to from `start` (targets all resolved).
    fn unreachable(
        &self,
        start: usize,
        phase_targets: &[Vec<Option<Target>>],
        guard_targets: &[Option<Target>],
    ) -> Vec<FormError> {
        let phase_of = |t: &Option<Target>| match t {
            Some(Target::Phase(p)) => Some(*p),
            _ => None,
        };
        let edges: Vec<Vec<usize>> = phase_targets
            .iter()
            .map(|ts| ts.iter().filter_map(phase_of).collect())
            .collect();
        let guard_phases: Vec<usize> = guard_targets.iter().filter_map(phase_of).collect();
        reachable(start, &edges, &guard_phases)
            .into_iter()
            .enumerate()
            .filter(|&(_, reached)| !reached)
            .map(|(i, _)| {
                FormError::new(format!(
                    "phase `{}` is unreachable: no transition from `{}` leads to it",
                    self.phases[i].name, self.start
                ))
                .with_help("add a transition to it, or remove it")
                .at(&name_path(i))
            })
            .collect()
    }

    /// The transitions that can never fire: an earlier one of their phase, or a guard,
    /// waits on the same event and is taken first.
    fn never_firing(&self) -> Vec<FormError> {
        let guard_events: Vec<&E> = self.guards.iter().map(|(e, _)| e).collect();
        let mut problems = Vec::new();
        for (i, p) in self.phases.iter().enumerate() {
            let events: Vec<&E> = p.on.iter().map(|(e, _)| e).collect();
            for (j, shadow) in shadowed(&events, &guard_events).into_iter().enumerate() {
                let Some(shadow) = shadow else { continue };
                let (by, what) = match shadow {
                    Shadow::Earlier(k) => (
                        transition_path(Some(i), k),
                        format!("transition {k} of phase `{}`", p.name),
                    ),
                    Shadow::Guard(k) => (transition_path(None, k), format!("guard {k}")),
                };
                problems.push(
                    FormError::new(format!(
                        "transition {j} of phase `{}` can never fire: {what} waits on the same \
                         event and is taken first",
                        p.name
                    ))
                    .with_help("remove it, or wait on a different event")
                    .at(&below(&transition_path(Some(i), j), Seg::Index(0)))
                    .also_at(&below(&by, Seg::Index(0)), "the same event, taken first"),
                );
            }
        }
        problems
    }
}

impl<V: Vocabulary> NodeForm<V> for PhasesForm<V::Node, V::Event> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        let (index, start, mut problems) = self.names();
        let names: Vec<&str> = self.phases.iter().map(|p| p.name.as_str()).collect();
        if start.is_none() && !self.phases.is_empty() {
            let mut e = FormError::new(format!("there is no phase `{}`", self.start))
                .at(&[Seg::Field("start")]);
            e.help = b.did_you_mean(&self.start, &names);
            problems.push(e);
        }
        // Targets first: the graph checks need every target resolved.
        let targets = |b: &mut dyn Builder<V>, phase, on: &Written<V::Event>| {
            let at = |j| below(&transition_path(phase, j), Seg::Index(1));
            on.iter()
                .enumerate()
                .map(|(j, (_, target))| resolve_target(b, &at(j), target, &index, &names))
                .collect::<Vec<_>>()
        };
        let guard_targets = targets(b, None, &self.guards);
        let phase_targets: Vec<Vec<Option<Target>>> = (self.phases.iter().enumerate())
            .map(|(i, p)| targets(b, Some(i), &p.on))
            .collect();
        let resolved = (guard_targets.iter())
            .chain(phase_targets.iter().flatten())
            .all(Option::is_some);
        if let Some(start) = start.filter(|_| resolved && problems.is_empty()) {
            problems.extend(self.unreachable(start, &phase_targets, &guard_targets));
        }
        problems.extend(self.never_firing());
        let mut ok = resolved && problems.is_empty();
        problems.into_iter().for_each(|e| b.error(e));

        // Nodes and detectors, every one, so that all their errors are reported; the
        // flow of stored values learns the graph in terms of the children built.
        let first = b.flow().children_so_far();
        let edges = |first: usize, targets: &[Option<Target>]| -> Vec<Edge> {
            (targets.iter().enumerate())
                .filter_map(|(j, t)| {
                    t.map(|target| Edge {
                        detector: first + j,
                        target,
                    })
                })
                .collect()
        };
        let mut flow = PhaseFlow {
            names: self.phases.iter().map(|p| p.name.clone()).collect(),
            start: start.unwrap_or(0),
            phases: Vec::with_capacity(self.phases.len()),
            guards: edges(first, &guard_targets),
        };
        let guards = transitions(b, None, &self.guards, &guard_targets, &mut ok);
        let mut phases = Vec::with_capacity(self.phases.len());
        for (i, p) in self.phases.iter().enumerate() {
            let run = [Seg::Field("phases"), Seg::Index(i), Seg::Field("run")];
            let run_child = b.flow().children_so_far();
            let node = b.node(&run, &p.run);
            let on = transitions(b, Some(i), &p.on, &phase_targets[i], &mut ok);
            flow.phases.push(PhaseEdges {
                run: run_child,
                on: edges(run_child + 1, &phase_targets[i]),
            });
            match node {
                Some(node) => phases.push(Phase {
                    name: p.name.clone(),
                    node,
                    on,
                }),
                None => ok = false,
            }
        }
        if !ok {
            return None;
        }
        b.flow().sequence(Sequencing::Phases(flow));
        match Phases::new(phases, start?, guards) {
            Ok(machine) => Some(Box::new(machine)),
            Err(e) => {
                b.error(FormError::new(e.to_string()));
                None
            }
        }
    }
}

/// The detectors of a phase's transitions (`phase` `None`: the guards) with their
/// resolved targets; `ok` becomes false if any could not be built.
fn transitions<V: Vocabulary>(
    b: &mut dyn Builder<V>,
    phase: Option<usize>,
    on: &Written<V::Event>,
    targets: &[Option<Target>],
    ok: &mut bool,
) -> Vec<Transition> {
    let mut out = Vec::with_capacity(on.len());
    for (j, ((event, _), target)) in on.iter().zip(targets).enumerate() {
        let detector = b.detector(&below(&transition_path(phase, j), Seg::Index(0)), event);
        match (detector, target) {
            (Some(detector), Some(target)) => out.push(Transition {
                detector,
                target: *target,
            }),
            _ => *ok = false,
        }
    }
    out
}

/// A transition's target as an index, or an error at `at`.
fn resolve_target<V: Vocabulary>(
    b: &mut dyn Builder<V>,
    at: &[Seg],
    target: &TargetForm,
    index: &HashMap<&str, usize>,
    names: &[&str],
) -> Option<Target> {
    match target {
        TargetForm::Phase(name) => match index.get(name.as_str()) {
            Some(&i) => Some(Target::Phase(i)),
            None => {
                let mut e = FormError::new(format!("there is no phase `{name}` to go to")).at(at);
                e.help = b.did_you_mean(name, names).or_else(|| {
                    matches!(name.as_str(), "Succeed" | "Fail")
                        .then(|| format!("to end the task write `{name}` without quotes"))
                });
                b.error(e);
                None
            }
        },
        TargetForm::Identifier => match b.word_at(at).as_str() {
            "Succeed" => Some(Target::Succeed),
            "Fail" => Some(Target::Fail),
            word => {
                let help = b
                    .did_you_mean(word, &["Succeed", "Fail"])
                    .unwrap_or_else(|| {
                        "a target is a phase name in quotes, `Succeed` or `Fail`".into()
                    });
                b.error(
                    FormError::new(format!("unknown target `{word}`"))
                        .with_help(help)
                        .at(at),
                );
                None
            }
        },
    }
}
