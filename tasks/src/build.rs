//! Turning checked specs into framework nodes, with the checks that need the whole
//! task: phase names and targets, reachability, orthogonal overlap, nesting depth, and
//! what the plant can do. Every error is located at the offending value.

use std::collections::{HashMap, VecDeque};

use deft_framework::{
    After, Detector, ForceAbove, ForceSource, Needs, Node, NodeDone, NodeFailed, Orthogonal, Phase,
    Phases, PlantSpec, Prioritized, SensorKind, Serial, Target, Transition, seconds_to_nanos,
};
use deft_primitives as prim;
use deft_primitives::detect::{self, ContactSignal, Debounce, Fingers};
use nalgebra::Vector3;

use crate::check::Checker;
use crate::source::did_you_mean;
use crate::spec::{
    EventSpec, FingerChoice, ForceSourceSpec, NodeSpec, PhasesSpec, SignalChoice, StripChoice,
    TargetSpec, TaskSpec, TransitionSpec,
};

/// Deepest nesting of nodes a task may have (combinators and phase machines count).
pub const MAX_NODE_DEPTH: usize = 24;

/// Builds a task's root node. `plant`, when given, is checked against what every node
/// and detector needs. Errors go to `c`, at the path `c` is at (the task's position in
/// its file); returns `None` if there were any.
pub fn build_task(
    task: &TaskSpec,
    c: &mut Checker,
    plant: Option<&PlantSpec>,
) -> Option<Box<dyn Node>> {
    let before = c.errors.len();
    let root = c.field("root", |c| Builder { plant }.node(&task.root, c, 1));
    if c.errors.len() > before { None } else { root }
}

struct Builder<'p> {
    plant: Option<&'p PlantSpec>,
}

fn vec3(v: (f64, f64, f64)) -> Vector3<f64> {
    Vector3::new(v.0, v.1, v.2)
}

impl Builder<'_> {
    fn node(&self, spec: &NodeSpec, c: &mut Checker, depth: usize) -> Option<Box<dyn Node>> {
        if depth > MAX_NODE_DEPTH {
            c.error(
                format!("nodes are nested more than {MAX_NODE_DEPTH} deep"),
                Some("flatten the tree: Serial, Prioritized and Orthogonal take any number of children".into()),
            );
            return None;
        }
        let leaf: Box<dyn Node> = match spec {
            NodeSpec::Serial(children) => {
                return Some(Box::new(Serial::new(self.children(children, c, depth)?)));
            }
            NodeSpec::Prioritized(children) => {
                return Some(Box::new(Prioritized::new(
                    self.children(children, c, depth)?,
                )));
            }
            NodeSpec::Orthogonal(children) => return self.orthogonal(children, c, depth),
            NodeSpec::Phases(s) => return self.phases(s, c, depth),
            NodeSpec::MoveTo(s) => Box::new(prim::MoveTo {
                target_in_base: vec3(s.target),
                gain: s.gain,
                tolerance_m: s.tolerance,
                max_speed_m_s: s.speed,
                planar: s.planar,
            }),
            NodeSpec::StayOnLine(s) => Box::new(prim::StayOnLine {
                point_in_base: vec3(s.point),
                direction_in_base: vec3(s.direction),
                gain: s.gain,
                tolerance_m: s.tolerance,
            }),
            NodeSpec::TurnTo(s) => Box::new(prim::TurnTo {
                yaw_rad: s.yaw_deg.to_radians(),
                gain: s.gain,
                tolerance_rad: s.tolerance_deg.to_radians(),
            }),
            NodeSpec::MakeContact(s) => Box::new(prim::MakeContact::new(s.speed, s.threshold)),
            NodeSpec::MakeTwoFingerContact(s) => Box::new(prim::MakeTwoFingerContact {
                force_n: s.force,
                gain: s.gain,
                tolerance_n: s.tolerance,
            }),
            NodeSpec::IncreaseGraspForce(s) => Box::new(prim::IncreaseGraspForce {
                force_n: s.force,
                gain: s.gain,
                tolerance_n: s.tolerance,
            }),
        };
        self.check_plant(leaf.name(), leaf.needs(), c);
        Some(leaf)
    }

    /// Builds every child (reporting all their errors), `None` if any failed.
    fn children(
        &self,
        specs: &[NodeSpec],
        c: &mut Checker,
        depth: usize,
    ) -> Option<Vec<Box<dyn Node>>> {
        let built: Vec<_> = c.index(0, |c| {
            specs
                .iter()
                .enumerate()
                .map(|(i, s)| c.index(i, |c| self.node(s, c, depth + 1)))
                .collect()
        });
        built.into_iter().collect()
    }

    fn orthogonal(
        &self,
        specs: &[NodeSpec],
        c: &mut Checker,
        depth: usize,
    ) -> Option<Box<dyn Node>> {
        match Orthogonal::new(self.children(specs, c, depth)?) {
            Ok(node) => Some(Box::new(node)),
            Err(overlap) => {
                c.index(0, |c| {
                    c.index(overlap.second, |c| {
                        c.error(
                            format!(
                                "orthogonal overlap: children {} and {} of Orthogonal both command {}",
                                overlap.first,
                                overlap.second,
                                overlap.axes.names()
                            ),
                            Some(
                                "Orthogonal children must own disjoint axes; to let one act only where \
                                 the other does not, use Prioritized"
                                    .into(),
                            ),
                        )
                    })
                });
                None
            }
        }
    }

    fn check_plant(&self, what: &str, needs: Needs, c: &mut Checker) {
        let Some(plant) = self.plant else { return };
        let missing = plant.missing(needs);
        let mut lacks = Vec::new();
        if !missing.axes.is_empty() {
            lacks.push(format!("the axes {}", missing.axes.names()));
        }
        for s in missing.sensors.iter() {
            lacks.push(format!("a {} sensor", s.name()));
        }
        for m in missing.modes.iter() {
            lacks.push(format!("the {} mode", m.name()));
        }
        if !lacks.is_empty() {
            c.error(
                format!(
                    "`{what}` needs {}, which plant `{}` does not have",
                    lacks.join(", "),
                    plant.name
                ),
                None,
            );
        }
    }

    fn phases(&self, spec: &PhasesSpec, c: &mut Checker, depth: usize) -> Option<Box<dyn Node>> {
        let before = c.errors.len();
        let mut index: HashMap<&str, usize> = HashMap::new();
        c.field("phases", |c| {
            for (i, p) in spec.phases.iter().enumerate() {
                if index.insert(p.name.as_str(), i).is_some() {
                    c.index(i, |c| {
                        c.field("name", |c| {
                            c.error(format!("two phases are named `{}`", p.name), None)
                        })
                    });
                }
            }
            if spec.phases.is_empty() {
                c.error("a phase machine needs at least one phase", None);
            }
        });
        let names: Vec<&str> = spec.phases.iter().map(|p| p.name.as_str()).collect();
        let start = index.get(spec.start.as_str()).copied();
        if start.is_none() && !spec.phases.is_empty() {
            c.field("start", |c| {
                c.error(
                    format!("there is no phase `{}`", spec.start),
                    did_you_mean(&spec.start, &names),
                )
            });
        }
        let mut phases = Vec::with_capacity(spec.phases.len());
        let mut edges: Vec<Vec<usize>> = vec![Vec::new(); spec.phases.len()];
        c.field("phases", |c| {
            for (i, p) in spec.phases.iter().enumerate() {
                c.index(i, |c| {
                    let node = c.field("run", |c| self.node(&p.run, c, depth + 1));
                    let on = c.field("on", |c| self.transitions(&p.on, &index, &names, c));
                    edges[i] = on.iter().filter_map(|t| phase_target(t.target)).collect();
                    if let Some(node) = node {
                        phases.push(Phase {
                            name: p.name.clone(),
                            node,
                            on,
                        });
                    }
                });
            }
        });
        let guards = c.field("guards", |c| {
            self.transitions(&spec.guards, &index, &names, c)
        });
        let guard_targets: Vec<usize> = guards
            .iter()
            .filter_map(|t| phase_target(t.target))
            .collect();
        // Reachability is only meaningful once every target resolved.
        if let Some(start) = start.filter(|_| c.errors.len() == before) {
            let reached = reachable(start, &edges, &guard_targets);
            c.field("phases", |c| {
                for (i, p) in spec.phases.iter().enumerate() {
                    if !reached[i] {
                        c.index(i, |c| {
                            c.field("name", |c| {
                                c.error(
                                    format!("phase `{}` is unreachable: no transition from `{}` leads to it", p.name, spec.start),
                                    Some("add a transition to it, or remove it".into()),
                                )
                            })
                        });
                    }
                }
            });
        }
        if c.errors.len() > before {
            return None;
        }
        Phases::new(phases, start?, guards)
            .ok()
            .map(|p| Box::new(p) as Box<dyn Node>)
    }

    fn transitions(
        &self,
        specs: &[TransitionSpec],
        index: &HashMap<&str, usize>,
        names: &[&str],
        c: &mut Checker,
    ) -> Vec<Transition> {
        let mut out = Vec::with_capacity(specs.len());
        for (i, (event, target)) in specs.iter().enumerate() {
            c.index(i, |c| {
                let detector = c.index(0, |c| self.detector(event, c));
                let target = c.index(1, |c| resolve_target(target, index, names, c));
                if let (Some(detector), Some(target)) = (detector, target) {
                    out.push(Transition { detector, target });
                }
            });
        }
        out
    }

    fn detector(&self, spec: &EventSpec, c: &mut Checker) -> Option<Box<dyn Detector>> {
        let detector: Box<dyn Detector> = match spec {
            EventSpec::Done => Box::new(NodeDone),
            EventSpec::Failed => Box::new(NodeFailed),
            EventSpec::After(s) => Box::new(After::new(nanos("seconds", s.seconds, c)?)),
            EventSpec::ForceAbove(s) => {
                let source = match s.source {
                    ForceSourceSpec::Any => ForceSource::Any,
                    ForceSourceSpec::Wrist => ForceSource::Wrist,
                    ForceSourceSpec::AnyFinger => ForceSource::AnyFinger,
                    ForceSourceSpec::Finger(i) => ForceSource::Finger(usize::from(i)),
                };
                if source == ForceSource::Any
                    && let Some(plant) = self.plant
                {
                    let sensors = plant.sensor_set();
                    if !sensors.contains(SensorKind::WristForce)
                        && !sensors.contains(SensorKind::FingerForce)
                    {
                        c.error(
                            format!(
                                "`ForceAbove` watches force sensors, and plant `{}` has none",
                                plant.name
                            ),
                            None,
                        );
                    }
                }
                Box::new(ForceAbove {
                    limit_n: s.limit,
                    source,
                })
            }
            EventSpec::Contact(s) => Box::new(detect::Contact::new(
                fingers(s.finger),
                contact_signal(&s.by),
                debounce(s.debounce, s.hold, c)?,
            )),
            EventSpec::BreakContact(s) => Box::new(
                detect::BreakContact::new(
                    fingers(s.finger),
                    contact_signal(&s.by),
                    debounce(s.debounce, s.hold, c)?,
                )
                .assuming_contact(s.assume_contact),
            ),
            EventSpec::Slip(s) => Box::new(
                detect::Slip::new(
                    fingers(s.finger),
                    s.threshold,
                    contact_signal(&s.contact),
                    debounce(s.debounce, s.hold, c)?,
                )
                .with_strips(strips(&s.strips))
                .with_settle_ns(nanos("settle", s.settle, c)?)
                .with_transient_v(s.transient)
                .assuming_contact(s.assume_contact),
            ),
        };
        self.check_plant(detector.kind().name(), detector.needs(), c);
        Some(detector)
    }
}

fn fingers(spec: FingerChoice) -> Fingers {
    match spec {
        FingerChoice::Any => Fingers::Any,
        FingerChoice::Both => Fingers::Both,
        FingerChoice::Finger(i) => Fingers::Finger(usize::from(i)),
    }
}

fn contact_signal(spec: &SignalChoice) -> ContactSignal {
    match spec {
        SignalChoice::TactileSum(s) => ContactSignal::TactileSum {
            threshold_n: s.threshold,
        },
        SignalChoice::StressRate(s) => ContactSignal::StressRate {
            threshold_v: s.threshold,
        },
        SignalChoice::FingerForce(s) => ContactSignal::FingerForce {
            threshold_n: s.threshold,
        },
        SignalChoice::FingertipForce(s) => ContactSignal::FingertipForce {
            threshold_n: s.threshold,
        },
        SignalChoice::WristForce(s) => ContactSignal::WristForce {
            threshold_n: s.threshold,
        },
    }
}

fn strips(spec: &StripChoice) -> [bool; deft_framework::N_STRESS_STRIPS] {
    match spec {
        StripChoice::All => [true; deft_framework::N_STRESS_STRIPS],
        StripChoice::Edges => detect::EDGE_STRIPS,
        StripChoice::Only(list) => {
            let mut mask = [false; deft_framework::N_STRESS_STRIPS];
            for &i in list {
                if let Some(m) = mask.get_mut(usize::from(i)) {
                    *m = true;
                }
            }
            mask
        }
    }
}

/// The field `name` (seconds) in nanoseconds, or an error at it.
fn nanos(name: &'static str, seconds: f64, c: &mut Checker) -> Option<u64> {
    let ns = seconds_to_nanos(seconds);
    if ns.is_none() {
        c.field(name, |c| {
            c.error(
                format!(
                    "`{name}` is out of range: {seconds:e} s does not fit the nanosecond clock"
                ),
                None,
            )
        });
    }
    ns
}

fn debounce(samples: u64, hold_s: f64, c: &mut Checker) -> Option<Debounce> {
    let Ok(samples) = u32::try_from(samples) else {
        c.field("debounce", |c| {
            c.error(format!("`debounce` is too large: {samples}"), None)
        });
        return None;
    };
    Some(Debounce {
        samples,
        hold_ns: nanos("hold", hold_s, c)?,
    })
}

fn phase_target(t: Target) -> Option<usize> {
    match t {
        Target::Phase(i) => Some(i),
        _ => None,
    }
}

fn resolve_target(
    spec: &TargetSpec,
    index: &HashMap<&str, usize>,
    names: &[&str],
    c: &mut Checker,
) -> Option<Target> {
    match spec {
        TargetSpec::Phase(name) => match index.get(name.as_str()) {
            Some(&i) => Some(Target::Phase(i)),
            None => {
                let help = did_you_mean(name, names).or_else(|| {
                    matches!(name.as_str(), "Succeed" | "Fail")
                        .then(|| format!("to end the task write `{name}` without quotes"))
                });
                c.error(format!("there is no phase `{name}` to go to"), help);
                None
            }
        },
        TargetSpec::Identifier => match c.identifier_here().as_str() {
            "Succeed" => Some(Target::Succeed),
            "Fail" => Some(Target::Fail),
            word => {
                let help = did_you_mean(word, &["Succeed", "Fail"]).unwrap_or_else(|| {
                    "a target is a phase name in quotes, `Succeed` or `Fail`".into()
                });
                c.error(format!("unknown target `{word}`"), Some(help));
                None
            }
        },
    }
}

/// Which phases can be entered from `start`, following phase transitions and, from
/// any entered phase, the guards.
fn reachable(start: usize, edges: &[Vec<usize>], guard_targets: &[usize]) -> Vec<bool> {
    let mut seen = vec![false; edges.len()];
    let mut queue = VecDeque::from([start]);
    seen[start] = true;
    for &g in guard_targets {
        if !seen[g] {
            seen[g] = true;
            queue.push_back(g);
        }
    }
    while let Some(p) = queue.pop_front() {
        for &n in &edges[p] {
            if !seen[n] {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    seen
}
