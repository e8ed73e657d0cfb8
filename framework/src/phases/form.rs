//! The file form of [`Phases`]: `Phases(start: "…", phases: [Phase(…), …], guards: […])`,
//! with the checks that need the whole machine (names, targets, reachability, transitions
//! that can never fire), each placed at the value it is about.

use std::collections::HashMap;

use serde::{Deserialize, Deserializer};

use crate::form::check::non_empty;
use crate::form::{Builder, FormError, FormValue, NodeForm, Seg, Vocabulary};
use crate::node::Node;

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

impl<V: Vocabulary> NodeForm<V> for PhasesForm<V::Node, V::Event> {
    fn build(&self, b: &mut dyn Builder<V>) -> Option<Box<dyn Node>> {
        // Problems of the machine itself, reported before its nodes are built.
        let mut problems: Vec<FormError> = Vec::new();
        let names: Vec<&str> = self.phases.iter().map(|p| p.name.as_str()).collect();
        let mut index: HashMap<&str, usize> = HashMap::new();
        for (i, name) in names.iter().enumerate() {
            if let Some(first) = index.insert(name, i) {
                index.insert(name, first);
                let at = [Seg::Field("phases"), Seg::Index(i), Seg::Field("name")];
                let first_at = [Seg::Field("phases"), Seg::Index(first), Seg::Field("name")];
                problems.push(
                    FormError::new(format!("two phases are named `{name}`"))
                        .at(&at)
                        .also_at(&first_at, "first used here"),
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
        if start.is_none() && !self.phases.is_empty() {
            let mut e = FormError::new(format!("there is no phase `{}`", self.start))
                .at(&[Seg::Field("start")]);
            e.help = b.did_you_mean(&self.start, &names);
            problems.push(e);
        }

        // Targets first: the graph checks need every target resolved.
        let targets =
            |b: &mut dyn Builder<V>, phase: Option<usize>, on: &[(V::Event, TargetForm)]| {
                on.iter()
                    .enumerate()
                    .map(|(j, (_, target))| {
                        resolve_target(
                            b,
                            &below(&transition_path(phase, j), Seg::Index(1)),
                            target,
                            &index,
                            &names,
                        )
                    })
                    .collect::<Vec<_>>()
            };
        let guard_targets = targets(b, None, &self.guards);
        let phase_targets: Vec<Vec<Option<Target>>> = self
            .phases
            .iter()
            .enumerate()
            .map(|(i, p)| targets(b, Some(i), &p.on))
            .collect();
        let unresolved = guard_targets
            .iter()
            .chain(phase_targets.iter().flatten())
            .any(Option::is_none);

        if let Some(start) = start.filter(|_| !unresolved && problems.is_empty()) {
            let phase_of = |t: &Option<Target>| match t {
                Some(Target::Phase(p)) => Some(*p),
                _ => None,
            };
            let edges: Vec<Vec<usize>> = phase_targets
                .iter()
                .map(|ts| ts.iter().filter_map(phase_of).collect())
                .collect();
            let guard_phases: Vec<usize> = guard_targets.iter().filter_map(phase_of).collect();
            for (i, reached) in reachable(start, &edges, &guard_phases)
                .into_iter()
                .enumerate()
            {
                if !reached {
                    problems.push(
                        FormError::new(format!(
                            "phase `{}` is unreachable: no transition from `{}` leads to it",
                            self.phases[i].name, self.start
                        ))
                        .with_help("add a transition to it, or remove it")
                        .at(&[
                            Seg::Field("phases"),
                            Seg::Index(i),
                            Seg::Field("name"),
                        ]),
                    );
                }
            }
        }
        let guard_events: Vec<&V::Event> = self.guards.iter().map(|(e, _)| e).collect();
        for (i, p) in self.phases.iter().enumerate() {
            let events: Vec<&V::Event> = p.on.iter().map(|(e, _)| e).collect();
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
                        "transition {j} of phase `{}` can never fire: {what} waits on the same event and is taken first",
                        p.name
                    ))
                    .with_help("remove it, or wait on a different event")
                    .at(&below(&transition_path(Some(i), j), Seg::Index(0)))
                    .also_at(&below(&by, Seg::Index(0)), "the same event, taken first"),
                );
            }
        }

        let mut failed = unresolved || !problems.is_empty();
        problems.into_iter().for_each(|e| b.error(e));

        // Nodes and detectors, every one, so that all their errors are reported.
        let mut built = true;
        let mut transitions = |b: &mut dyn Builder<V>,
                               phase: Option<usize>,
                               on: &[(V::Event, TargetForm)],
                               targets: &[Option<Target>]| {
            let mut out = Vec::with_capacity(on.len());
            for (j, ((event, _), target)) in on.iter().zip(targets).enumerate() {
                let detector = b.detector(&below(&transition_path(phase, j), Seg::Index(0)), event);
                match (detector, target) {
                    (Some(detector), Some(target)) => out.push(Transition {
                        detector,
                        target: *target,
                    }),
                    _ => built = false,
                }
            }
            out
        };
        let guards = transitions(b, None, &self.guards, &guard_targets);
        let mut phases = Vec::with_capacity(self.phases.len());
        for (i, p) in self.phases.iter().enumerate() {
            let node = b.node(
                &[Seg::Field("phases"), Seg::Index(i), Seg::Field("run")],
                &p.run,
            );
            let on = transitions(b, Some(i), &p.on, &phase_targets[i]);
            match node {
                Some(node) => phases.push(Phase {
                    name: p.name.clone(),
                    node,
                    on,
                }),
                None => failed = true,
            }
        }
        if failed || !built {
            return None;
        }
        match Phases::new(phases, start?, guards) {
            Ok(machine) => Some(Box::new(machine)),
            Err(e) => {
                b.error(FormError::new(e.to_string()));
                None
            }
        }
    }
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
