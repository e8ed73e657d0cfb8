//! What a diagram shows, drawn from a [`TaskSpec`]: the node tree with each node's kind
//! and written parameters, and each phase machine's phases and transitions.
//!
//! Everything is read from the spec's [`Value`] (its derived `Debug`), so the only names
//! this file knows are the phase machine's own fields (`start`, `phases`, `guards`; a
//! phase's `name`, `run`, `on`): a node or event added to the registry is drawn without
//! new code here.

use deft_framework::form::{ItemDoc, Seg};

use super::params;
use super::value::{self, Body, Value};
use crate::check::Checker;
use crate::spec::{EventSpec, NodeSpec, TaskSpec};

/// The name a file writes for the phase machine.
const PHASES: &str = "Phases";

/// A task's tree, ready to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagram {
    /// The task's name.
    pub name: String,
    /// The root node.
    pub root: Node,
}

/// How a node is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A node with child nodes (`Serial`, `Prioritized`, `Retry`, …).
    Combinator,
    /// A node without children: a primitive.
    Primitive,
    /// A phase machine: its phases, not children, hold its nodes.
    Machine,
}

/// One node of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Its kind as the file writes it (`MoveTo`).
    pub kind: String,
    /// How it is drawn.
    pub role: Role,
    /// Its written parameters, one `name: value` per line.
    pub params: Vec<String>,
    /// Its child nodes, in order.
    pub children: Vec<Node>,
    /// Its phases and guards, for a phase machine.
    pub machine: Option<Machine>,
}

/// A phase machine's phases and the transitions between them.
#[derive(Clone, Debug, PartialEq)]
pub struct Machine {
    /// The phases, in the file's order.
    pub phases: Vec<Phase>,
    /// Transitions watched in every phase.
    pub guards: Vec<Transition>,
}

/// One phase.
#[derive(Clone, Debug, PartialEq)]
pub struct Phase {
    /// Its name.
    pub name: String,
    /// Whether the machine starts here.
    pub start: bool,
    /// The node it runs.
    pub run: Node,
    /// Its transitions, first match wins.
    pub on: Vec<Transition>,
}

/// A transition: an event and where it leads.
#[derive(Clone, Debug, PartialEq)]
pub struct Transition {
    /// The event, with its written parameters (`ForceAbove(limit: 0.05)`).
    pub event: String,
    /// Where it leads.
    pub target: Target,
}

/// Where a transition leads.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// A phase of the same machine, by name.
    Phase(String),
    /// The machine ends: `Succeed` or `Fail`. Drawn from a spec alone this is
    /// [`UNKNOWN_OUTCOME`]: the spec keeps no trace of which word the file wrote.
    Outcome(String),
}

/// The bare words a transition target may be.
const OUTCOMES: [&str; 2] = ["Succeed", "Fail"];

/// The outcome a bare-word target is drawn with when the file's text is not at hand.
pub const UNKNOWN_OUTCOME: &str = "Succeed/Fail";

impl Diagram {
    /// The diagram of `task`, from the spec alone: an outcome target is drawn as
    /// [`UNKNOWN_OUTCOME`].
    pub fn of(task: &TaskSpec) -> Diagram {
        Reader { text: None }.diagram(task)
    }

    /// The diagram of `task` as read through `text`, a checker of the file standing at
    /// the task's value (a task file's top, or a scenario's `task` field), which names
    /// each outcome target as written.
    pub fn read(task: &TaskSpec, text: &Checker) -> Diagram {
        Reader { text: Some(text) }.diagram(task)
    }

    /// How many nodes the tree has (phase machines included, phases not).
    pub fn node_count(&self) -> usize {
        self.root.count()
    }
}

impl Node {
    fn count(&self) -> usize {
        let phases = self.machine.iter().flat_map(|m| &m.phases);
        1 + self.children.iter().map(Node::count).sum::<usize>()
            + phases.map(|p| p.run.count()).sum::<usize>()
    }
}

/// The documentation of the node or event named `name`.
fn doc_of(docs: &[ItemDoc], name: &str) -> Option<ItemDoc> {
    docs.iter().find(|d| d.name == name).copied()
}

/// Whether `v` is a node: a variant of [`NodeSpec`] holding its form.
fn is_node(v: &Value) -> bool {
    node_form(v).is_some()
}

/// The kind and form of a node value.
fn node_form(v: &Value) -> Option<(&str, &Value)> {
    match v {
        Value::Named(kind, Body::Items(items))
            if items.len() == 1
                && matches!(items[0], Value::Named(..))
                && NodeSpec::docs().iter().any(|d| d.name == kind) =>
        {
            Some((kind, &items[0]))
        }
        _ => None,
    }
}

/// The named field `name` of a form value.
fn field<'v>(form: &'v Value, name: &str) -> Option<&'v Value> {
    match form {
        Value::Named(_, Body::Fields(fields)) => {
            fields.iter().find(|(f, _)| f == name).map(|(_, v)| v)
        }
        _ => None,
    }
}

/// Reads a spec's value into a [`Diagram`], with the file's text when there is one.
struct Reader<'t, 'a> {
    text: Option<&'t Checker<'a>>,
}

impl Reader<'_, '_> {
    fn diagram(&self, task: &TaskSpec) -> Diagram {
        let root = value::of_debug(&task.root)
            .map(|v| self.node(&v, Some(vec![Seg::Field("root")])))
            .unwrap_or_else(|| Node {
                kind: task.root.name().to_owned(),
                role: Role::Primitive,
                params: Vec::new(),
                children: Vec::new(),
                machine: None,
            });
        Diagram {
            name: task.name.clone(),
            root,
        }
    }

    /// The node `v`, written at `path` below the task (`None`: not known).
    fn node(&self, v: &Value, path: Option<Vec<Seg>>) -> Node {
        let Some((kind, form)) = node_form(v) else {
            return Node {
                kind: params::show(v),
                role: Role::Primitive,
                params: Vec::new(),
                children: Vec::new(),
                machine: None,
            };
        };
        let doc = doc_of(&NodeSpec::docs(), kind);
        if kind == PHASES {
            return self.machine(form, path);
        }
        let mut children = Vec::new();
        self.children(form, doc.as_ref(), path, &mut children);
        Node {
            kind: kind.to_owned(),
            role: if children.is_empty() {
                Role::Primitive
            } else {
                Role::Combinator
            },
            params: params::lines(form, doc.as_ref(), &is_node),
            children,
            machine: None,
        }
    }

    /// Every node inside `v` (at `path`), outermost first, in order.
    fn children(
        &self,
        v: &Value,
        doc: Option<&ItemDoc>,
        path: Option<Vec<Seg>>,
        out: &mut Vec<Node>,
    ) {
        if is_node(v) {
            out.push(self.node(v, path));
            return;
        }
        let below = |seg: Option<Seg>| {
            path.clone().zip(seg).map(|(mut p, s)| {
                p.push(s);
                p
            })
        };
        match v {
            // Files write neither `Some` nor the boxes around a child.
            Value::Named(name, Body::Items(items)) if name == "Some" && items.len() == 1 => {
                self.children(&items[0], None, path, out);
            }
            Value::Seq(items, _) | Value::Named(_, Body::Items(items)) => {
                for (i, item) in items.iter().enumerate() {
                    self.children(item, None, below(Some(Seg::Index(i))), out);
                }
            }
            Value::Named(_, Body::Fields(fields)) => {
                for (name, item) in fields {
                    // A path needs the field's name as declared (`'static`).
                    let seg = doc
                        .and_then(|d| d.fields.iter().find(|f| f.name == name))
                        .map(|f| Seg::Field(f.name));
                    self.children(item, None, below(seg), out);
                }
            }
            _ => {}
        }
    }

    fn machine(&self, form: &Value, path: Option<Vec<Seg>>) -> Node {
        let at = |segs: &[Seg]| {
            path.clone().map(|mut p| {
                p.extend_from_slice(segs);
                p
            })
        };
        let start = match field(form, "start") {
            Some(Value::Text(s)) => s.clone(),
            _ => String::new(),
        };
        let list = |name| match field(form, name) {
            Some(Value::Seq(items, _)) => items.as_slice(),
            _ => &[],
        };
        let phases = list("phases")
            .iter()
            .enumerate()
            .map(|(i, phase)| {
                let name = match field(phase, "name") {
                    Some(Value::Text(s)) => s.clone(),
                    _ => String::new(),
                };
                let run = field(phase, "run").map_or_else(
                    || self.node(&Value::Word(String::new()), None),
                    |run| {
                        self.node(
                            run,
                            at(&[Seg::Field("phases"), Seg::Index(i), Seg::Field("run")]),
                        )
                    },
                );
                let on = match field(phase, "on") {
                    Some(Value::Seq(items, _)) => items
                        .iter()
                        .enumerate()
                        .map(|(j, t)| {
                            self.transition(
                                t,
                                at(&[
                                    Seg::Field("phases"),
                                    Seg::Index(i),
                                    Seg::Field("on"),
                                    Seg::Index(j),
                                ]),
                            )
                        })
                        .collect(),
                    _ => Vec::new(),
                };
                Phase {
                    start: name == start,
                    name,
                    run,
                    on,
                }
            })
            .collect();
        let guards = list("guards")
            .iter()
            .enumerate()
            .map(|(j, t)| self.transition(t, at(&[Seg::Field("guards"), Seg::Index(j)])))
            .collect();
        Node {
            kind: PHASES.to_owned(),
            role: Role::Machine,
            params: vec![format!("start: {start:?}")],
            children: Vec::new(),
            machine: Some(Machine { phases, guards }),
        }
    }

    /// An `(event, target)` pair written at `path`.
    fn transition(&self, v: &Value, path: Option<Vec<Seg>>) -> Transition {
        let (event, target) = match v {
            Value::Seq(pair, _) if pair.len() == 2 => (&pair[0], &pair[1]),
            other => {
                return Transition {
                    event: params::show(other),
                    target: Target::Outcome(UNKNOWN_OUTCOME.to_owned()),
                };
            }
        };
        let target = match target {
            Value::Named(name, Body::Items(items)) if name == "Phase" && items.len() == 1 => {
                match &items[0] {
                    Value::Text(phase) => Target::Phase(phase.clone()),
                    other => Target::Phase(params::show(other)),
                }
            }
            _ => {
                let word = self.text.zip(path).map(|(text, mut p)| {
                    p.push(Seg::Index(1));
                    text.identifier_at(&p)
                });
                // A checked task's outcomes are these words; anything else means the
                // path missed the target (a shape of the file this reading does not
                // follow), and a wrong word would be worse than none.
                Target::Outcome(
                    word.filter(|w| OUTCOMES.contains(&w.as_str()))
                        .unwrap_or_else(|| UNKNOWN_OUTCOME.to_owned()),
                )
            }
        };
        Transition {
            event: event_label(event),
            target,
        }
    }
}

/// An event as a file writes it, with its parameters that are not at their default.
fn event_label(v: &Value) -> String {
    match v {
        Value::Named(name, Body::Items(items)) if items.len() == 1 => {
            let doc = doc_of(&EventSpec::docs(), name);
            let lines = params::lines(&items[0], doc.as_ref(), &|_| false);
            if lines.is_empty() {
                name.clone()
            } else {
                format!("{name}({})", lines.join(", "))
            }
        }
        other => params::show(other),
    }
}
