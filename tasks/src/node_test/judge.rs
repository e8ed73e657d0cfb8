//! Judging a node test's expectations against its ticks.

use deft_framework::{ModeKind, Status, nanos_to_seconds};

use super::{TickRecord, window};
use crate::format::number;
use crate::spec::NodeExpectation;

/// An expectation that did not hold: which, when, what was expected and what came.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// Index of the expectation in `expect`.
    pub index: usize,
    /// The first tick where it failed, s (`None`: the window holds no tick).
    pub time_s: Option<f64>,
    /// What was expected.
    pub expected: String,
    /// What happened.
    pub actual: String,
}

fn status_name(s: Status) -> &'static str {
    match s {
        Status::Running => "Running",
        Status::Done => "Done",
        Status::Failed => "Failed",
    }
}

/// How a `Fires`/`Quiet` reads a tick: the event under test, or the named kind a
/// node's phase machines raised.
fn fired_by(event: &Option<String>) -> impl Fn(&TickRecord) -> bool {
    let kind = event.as_ref().and_then(|name| {
        (crate::spec::EventSpec::docs().into_iter())
            .find(|d| d.name == name)
            .map(|d| deft_framework::EventKind::new(d.name))
    });
    move |r| match kind {
        Some(kind) => r.events.contains(kind),
        None => r.fired,
    }
}

fn event_name(event: &Option<String>) -> String {
    event
        .as_ref()
        .map_or("the event".to_owned(), |e| format!("`{e}`"))
}

/// What the node stored by the end, by name.
pub type Stored = [(String, Option<deft_framework::store::StoredValue>)];

/// Every expectation that failed, in the order written.
pub fn judge(expect: &[NodeExpectation], records: &[TickRecord], stored: &Stored) -> Vec<Failure> {
    expect
        .iter()
        .enumerate()
        .filter_map(|(index, e)| {
            judge_one(e, records, stored).map(|(time_s, expected, actual)| Failure {
                index,
                time_s,
                expected,
                actual,
            })
        })
        .collect()
}

/// `None` if `e` holds; else when, expected, actual.
fn judge_one(
    e: &NodeExpectation,
    records: &[TickRecord],
    stored: &Stored,
) -> Option<(Option<f64>, String, String)> {
    let t = |r: &TickRecord| Some(nanos_to_seconds(r.time_ns));
    // Every tick of the window must pass `ok`; the first that does not is reported.
    let every =
        |ticks: &[TickRecord], expected: String, ok: &dyn Fn(&TickRecord) -> Result<(), String>| {
            if ticks.is_empty() {
                return Some((None, expected, "no tick in the window".to_owned()));
            }
            ticks
                .iter()
                .find_map(|r| ok(r).err().map(|actual| (t(r), expected.clone(), actual)))
        };
    match e {
        NodeExpectation::Status(x) => {
            let want = x.is;
            every(
                window(records, &x.when),
                format!("status {}", status_name(want)),
                &|r| {
                    (r.status == want)
                        .then_some(())
                        .ok_or_else(|| format!("status {}", status_name(r.status)))
                },
            )
        }
        NodeExpectation::Command(x) => {
            let axis = x.axis;
            let expected = format!(
                "{} = {} ± {}",
                axis.name(),
                number(x.value),
                number(x.tolerance)
            );
            every(window(records, &x.when), expected, &|r| {
                let v = r.command[axis.index()];
                ((v - x.value).abs() <= x.tolerance)
                    .then_some(())
                    .ok_or_else(|| format!("{} = {}", axis.name(), number(v)))
            })
        }
        NodeExpectation::CommandWithin(x) => {
            let axis = x.axis;
            let expected = format!(
                "{} within [{}, {}]",
                axis.name(),
                number(x.min),
                number(x.max)
            );
            every(window(records, &x.when), expected, &|r| {
                let v = r.command[axis.index()];
                (v >= x.min && v <= x.max)
                    .then_some(())
                    .ok_or_else(|| format!("{} = {}", axis.name(), number(v)))
            })
        }
        NodeExpectation::SpeedBelow(x) => {
            let expected = format!("linear speed ≤ {} m/s", number(x.limit));
            every(window(records, &x.when), expected, &|r| {
                let speed = r.command.fixed_rows::<3>(0).norm();
                (speed <= x.limit)
                    .then_some(())
                    .ok_or_else(|| format!("linear speed {} m/s", number(speed)))
            })
        }
        NodeExpectation::Mode(x) => {
            let want = x.is;
            every(
                window(records, &x.when),
                format!("mode {}", want.name()),
                &|r| {
                    let got = r.mode.unwrap_or(ModeKind::Velocity);
                    (got == want)
                        .then_some(())
                        .ok_or_else(|| format!("mode {}", got.name()))
                },
            )
        }
        NodeExpectation::Fires(x) => {
            let ticks = window(records, &x.when);
            let fired = fired_by(&x.event);
            match ticks.iter().any(&fired) {
                true => None,
                false => Some((
                    ticks.first().and_then(t),
                    format!("{} fires", event_name(&x.event)),
                    "it never fired in the window".into(),
                )),
            }
        }
        NodeExpectation::Stored(x) => {
            let end = records.last().and_then(t);
            let want: Vec<String> = x.value.iter().map(|v| number(*v)).collect();
            let expected = format!(
                "`{}` = ({}) ± {}",
                x.name,
                want.join(", "),
                number(x.tolerance)
            );
            let value = stored
                .iter()
                .find(|(n, _)| *n == x.name)
                .and_then(|(_, v)| *v);
            let numbers: Option<Vec<f64>> = value.map(|v| match v {
                deft_framework::store::StoredValue::Scalar(a)
                | deft_framework::store::StoredValue::Angle(a) => vec![a],
                v => v
                    .point()
                    .map_or(Vec::new(), |p| p.iter().copied().collect()),
            });
            match numbers {
                None => Some((end, expected, "nothing stored".into())),
                Some(got)
                    if got.len() == x.value.len()
                        && got
                            .iter()
                            .zip(&x.value)
                            .all(|(g, w)| (g - w).abs() <= x.tolerance) =>
                {
                    None
                }
                Some(got) => {
                    let got: Vec<String> = got.iter().map(|v| number(*v)).collect();
                    Some((end, expected, format!("({})", got.join(", "))))
                }
            }
        }
        NodeExpectation::Quiet(x) => {
            let fired = fired_by(&x.event);
            let quiet = format!("{} stays quiet", event_name(&x.event));
            (window(records, &x.when).iter())
                .find(|r| fired(r))
                .map(|r| (t(r), quiet, "it fired".into()))
        }
    }
}
