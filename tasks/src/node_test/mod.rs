//! Node tests (`*.test.ron`): load one ([`load_node_test`]), checking what it expects
//! against what its node can do, run it over its scripted percepts ([`run`]), and judge
//! every expectation, each failure with the expectation's place in the file, the time,
//! and the expected and actual values.

mod judge;
mod percepts;
mod vision;

pub use judge::{Failure, judge};

use std::path::{Path, PathBuf};

use deft_framework::form::{Builder, FormError, Seg};
use deft_framework::{
    AxisVector, Detector, Effort, EventSet, ModeKind, Nanos, Node, Percepts, Status, TickContext,
    TickLog, seconds_to_nanos,
};

use crate::build::TaskBuilder;
use crate::check::Checker;
use crate::load::{Diagnostics, Parsed, load};
use crate::registry::TaskVocabulary;
use crate::source::Location;
use crate::spec::{EventSpec, NodeExpectation, NodeTestSpec, WindowSpec};

/// Most ticks a node test runs. Its records are kept in memory for the expectations'
/// windows, about 330 bytes a tick (the events raised take 264 of them), so a test holds
/// at most 165 MB; the fuzzer found million-tick tests holding 330 MB. A node test is a
/// unit test: this is over eight minutes at 1 kHz.
pub const MAX_TICKS: usize = 500_000;

/// What is under test.
pub enum Subject {
    /// A node (any subtree).
    Node(Box<dyn Node>),
    /// An event's detector.
    Event(Box<dyn Detector>),
}

/// A node test, loaded and checked.
pub struct LoadedNodeTest {
    /// The file.
    pub path: PathBuf,
    /// What it says.
    pub spec: NodeTestSpec,
    /// The node or detector, built.
    pub subject: Subject,
    /// Where each expectation is written, for messages.
    pub expectation_at: Vec<Location>,
}

/// One tick of a node test.
#[derive(Clone, Copy, Debug)]
pub struct TickRecord {
    /// Time, ns.
    pub time_ns: Nanos,
    /// The node's status (`Running` for an event test).
    pub status: Status,
    /// The command its effort solves to.
    pub command: AxisVector,
    /// The mode it requested.
    pub mode: Option<ModeKind>,
    /// Whether the event under test fired.
    pub fired: bool,
    /// The events the node's phase machines raised.
    pub events: EventSet,
}

/// Loads a node test and checks it.
pub fn load_node_test(path: &Path) -> Result<LoadedNodeTest, Diagnostics> {
    let parsed: Parsed<NodeTestSpec> = load(path)?;
    let mut c = parsed.checker();
    // Counted in nanoseconds as `run` counts them: a period too long to be one (found by
    // the fuzzer: `period: 18446744073709551615`) would otherwise be run as 1 ns.
    let ticks = match (
        seconds_to_nanos(parsed.spec.period).filter(|&n| n > 0),
        seconds_to_nanos(parsed.spec.duration),
    ) {
        (Some(period_ns), Some(end_ns)) => (end_ns / period_ns) as f64,
        _ => f64::INFINITY,
    };
    if ticks > MAX_TICKS as f64 {
        c.report(
            FormError::new(format!(
                "{ticks:.0} ticks ({} s every {} s) is more than a node test runs ({MAX_TICKS})",
                parsed.spec.duration, parsed.spec.period
            ))
            .with_help("a node test is a unit test: shorten `duration` or lengthen `period`")
            .at(&[Seg::Field("duration")]),
        );
        return Err(Diagnostics(c.errors));
    }
    let subject = build_subject(&parsed.spec, &mut c);
    if let Some(subject) = &subject {
        check_expectations(&parsed.spec, subject, &mut c);
    }
    let expectation_at = (0..parsed.spec.expect.len())
        .map(|i| c.location_of(&[Seg::Field("expect"), Seg::Index(i)]))
        .collect();
    match subject {
        Some(subject) if c.errors.is_empty() => Ok(LoadedNodeTest {
            path: path.to_owned(),
            spec: parsed.spec,
            subject,
            expectation_at,
        }),
        _ => Err(Diagnostics(c.errors)),
    }
}

fn build_subject(spec: &NodeTestSpec, c: &mut Checker) -> Option<Subject> {
    match (&spec.node, &spec.event) {
        (Some(node), None) => c.field("node", |c| {
            let mut b = TaskBuilder::new(c, None);
            let node = Builder::<TaskVocabulary>::node(&mut b, &[], node);
            b.finish(node).map(Subject::Node)
        }),
        (None, Some(event)) => c.field("event", |c| {
            let mut b = TaskBuilder::new(c, None);
            let detector = Builder::<TaskVocabulary>::detector(&mut b, &[], event);
            b.finish(None);
            detector.map(Subject::Event)
        }),
        (Some(_), Some(_)) => {
            c.report(
                FormError::new("a node test has a `node` or an `event`, not both")
                    .at(&[Seg::Field("event")]),
            );
            None
        }
        (None, None) => {
            c.error(
                "a node test needs the `node` (or `event`) under test",
                Some("write `node: MoveTo(...)`, or `event: Contact(...)`".into()),
            );
            None
        }
    }
}

/// What an expectation is about.
enum About<'e> {
    /// The node under test (status, command, mode).
    Node,
    /// An event: the one under test, or (for a node) the named kind it raises.
    Event(&'e Option<String>),
    /// A value the node stored.
    Stored(&'e str),
}

/// What cannot be expected of the subject: an axis the node cannot command, an event
/// expectation of a node that names no event (or of an event that names one), a node
/// expectation of an event, a stored name the node does not store, a window both `at`
/// and `from`/`until` or ending before it starts. Each at its expectation.
fn check_expectations(spec: &NodeTestSpec, subject: &Subject, c: &mut Checker) {
    let events: Vec<&str> = EventSpec::docs().iter().map(|d| d.name).collect();
    for (i, e) in spec.expect.iter().enumerate() {
        let at = |field: &'static str| vec![Seg::Field("expect"), Seg::Index(i), Seg::Field(field)];
        let here = vec![Seg::Field("expect"), Seg::Index(i)];
        let (about, axis, window) = match e {
            NodeExpectation::Status(x) => (About::Node, None, Some(&x.when)),
            NodeExpectation::Command(x) => (About::Node, Some(x.axis), Some(&x.when)),
            NodeExpectation::CommandWithin(x) => (About::Node, Some(x.axis), Some(&x.when)),
            NodeExpectation::SpeedBelow(x) => (About::Node, None, Some(&x.when)),
            NodeExpectation::Mode(x) => (About::Node, None, Some(&x.when)),
            NodeExpectation::Fires(x) => (About::Event(&x.event), None, Some(&x.when)),
            NodeExpectation::Quiet(x) => (About::Event(&x.event), None, Some(&x.when)),
            NodeExpectation::Stored(x) => (About::Stored(&x.name), None, None),
        };
        match (about, subject) {
            (About::Node, Subject::Event(_)) => c.report(
                FormError::new("this expectation is about a node; this test has an `event` (use `Fires` or `Quiet`)")
                    .at(&here),
            ),
            (About::Event(None), Subject::Node(_)) => c.report(
                FormError::new(
                    "for a node under test, name the event: `Fires(event: \"Contact\", ...)`",
                )
                .at(&here),
            ),
            (About::Event(Some(_)), Subject::Event(_)) => c.report(
                FormError::new("the event under test is the one checked: leave `event` out")
                    .at(&at("event")),
            ),
            (About::Event(Some(name)), Subject::Node(_)) if !events.contains(&name.as_str()) => {
                let mut err = FormError::new(format!("unknown event `{name}`")).at(&at("event"));
                err.help = crate::source::did_you_mean(name, &events);
                c.report(err);
            }
            (About::Stored(name), _) => {
                let stored: Vec<String> = match subject {
                    Subject::Node(n) => n.stored().into_iter().map(|(name, _)| name).collect(),
                    Subject::Event(_) => Vec::new(),
                };
                if !stored.iter().any(|s| s == name) {
                    let list: Vec<&str> = stored.iter().map(String::as_str).collect();
                    let mut err =
                        FormError::new(format!("the node stores nothing under `{name}`")).at(&at("name"));
                    err.help = crate::source::did_you_mean(name, &list);
                    c.report(err);
                }
            }
            _ => {}
        }
        if let (Subject::Node(n), Some(axis)) = (subject, axis) {
            let axes = n.needs().axes;
            if !axes.contains(axis) {
                let drives = if axes.names().is_empty() {
                    "no axis".to_owned()
                } else {
                    axes.names()
                };
                c.report(
                    FormError::new(format!(
                        "the node commands {drives}, not `{}`: this expectation could never fail",
                        axis.name()
                    ))
                    .at(&at("axis")),
                );
            }
        }
        if let Some(w) = window {
            check_window(w, &at("when"), c);
        }
    }
}

/// A window is one instant or a span that does not end before it starts.
fn check_window(w: &WindowSpec, at: &[Seg], c: &mut Checker) {
    if w.at.is_some() && (w.from.is_some() || w.until.is_some()) {
        c.report(
            FormError::new("a window is one instant (`at`) or a span (`from`, `until`), not both")
                .at(at),
        );
    }
    if let (Some(from), Some(until)) = (w.from, w.until)
        && until < from
    {
        c.report(
            FormError::new(format!(
                "the window ends ({until} s) before it starts ({from} s)"
            ))
            .at(at),
        );
    }
}

/// Runs a loaded node test: every tick from 0 to its duration. The records leave out
/// the percepts each tick saw (a kilobyte and more, against a hundred bytes for the
/// rest: a million-tick test held 1.9 GB, found by the fuzzer); [`percepts_at_ticks`]
/// plays the script again for a trace.
pub fn run(test: &mut LoadedNodeTest) -> Vec<TickRecord> {
    let period_ns = seconds_to_nanos(test.spec.period).unwrap_or(1).max(1);
    let end_ns = seconds_to_nanos(test.spec.duration).unwrap_or(0);
    let mut script = percepts::Script::new(&test.spec.percepts, test.spec.seed);
    let log = TickLog::default();
    let mut records = Vec::with_capacity((end_ns / period_ns) as usize + 1);
    let mut now_ns = 0;
    while now_ns <= end_ns {
        log.clear();
        let percepts = *script.at(now_ns);
        let ctx = TickContext {
            now_ns,
            period_ns,
            percepts: &percepts,
            log: &log,
        };
        let mut effort = Effort::new();
        let (status, fired) = match &mut test.subject {
            Subject::Node(node) => {
                if now_ns == 0 {
                    node.start(&ctx);
                }
                (node.tick(&ctx, &mut effort), false)
            }
            Subject::Event(detector) => {
                if now_ns == 0 {
                    detector.reset(&ctx);
                }
                let t_s = deft_framework::nanos_to_seconds(now_ns);
                let node = (test.spec.node_status.iter())
                    .rfind(|(from, _)| *from <= t_s + 1e-9)
                    .map_or(Status::Running, |&(_, s)| s);
                (Status::Running, detector.detect(&ctx, node))
            }
        };
        records.push(TickRecord {
            time_ns: now_ns,
            status,
            command: effort.solve(),
            mode: effort.mode().map(|m| m.kind()),
            fired,
            events: log.events(),
        });
        now_ns += period_ns;
    }
    records
}

/// Calls `each` with the percepts of each of `records`' ticks, in order: the test's
/// script played again from the start (it is deterministic from the test's seed, so
/// these are the percepts the ticks saw).
pub fn percepts_at_ticks(
    spec: &NodeTestSpec,
    records: &[TickRecord],
    mut each: impl FnMut(&TickRecord, &Percepts) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut script = percepts::Script::new(&spec.percepts, spec.seed);
    for r in records {
        each(r, script.at(r.time_ns))?;
    }
    Ok(())
}

/// The ticks an expectation's window covers (the first at or after `at`, or every tick
/// in `[from, until]`).
fn window<'r>(records: &'r [TickRecord], w: &WindowSpec) -> &'r [TickRecord] {
    let t = |r: &TickRecord| deft_framework::nanos_to_seconds(r.time_ns);
    let eps = 1e-9;
    if let Some(at) = w.at {
        let i = records.partition_point(|r| t(r) < at - eps);
        return &records[i.min(records.len())..(i + 1).min(records.len())];
    }
    let start = w
        .from
        .map_or(0, |f| records.partition_point(|r| t(r) < f - eps));
    let end = w.until.map_or(records.len(), |u| {
        records.partition_point(|r| t(r) <= u + eps)
    });
    &records[start.min(end)..end]
}
