//! Node tests in the `deft` program: one run's report (`deft run X.test.ron`), its
//! tick-by-tick trace, and the lines `deft test` prints.

use std::io::Write;
use std::path::Path;

use deft_framework::{Axis, Column, nanos_to_seconds};

use crate::node_test::{
    Failure, LoadedNodeTest, TickRecord, judge, load_node_test, percepts_at_ticks, run,
};
use crate::spec::NodeTestSpec;

/// A node test's result.
pub struct NodeTestReport {
    /// The test's name.
    pub name: String,
    /// Every tick.
    pub records: Vec<TickRecord>,
    /// The expectations that failed, each with where it is written (`path:line:col`).
    pub failures: Vec<(String, Failure)>,
    /// How many expectations there were.
    pub expectations: usize,
}

/// Runs a loaded node test and judges it.
pub fn evaluate(test: &mut LoadedNodeTest) -> NodeTestReport {
    let records = run(test);
    let stored = match &test.subject {
        crate::node_test::Subject::Node(n) => n.stored(),
        crate::node_test::Subject::Event(_) => Vec::new(),
    };
    let failures = judge(&test.spec.expect, &records, &stored)
        .into_iter()
        .map(|f| {
            let at = format!("{}:{}", test.path.display(), test.expectation_at[f.index]);
            (at, f)
        })
        .collect();
    NodeTestReport {
        name: test.spec.name.clone(),
        records,
        failures,
        expectations: test.spec.expect.len(),
    }
}

/// Loads, runs and judges the node test at `path`.
pub fn load_and_evaluate(path: &Path) -> Result<NodeTestReport, crate::load::Diagnostics> {
    let mut test = load_node_test(path)?;
    Ok(evaluate(&mut test))
}

/// One failure as `deft test` prints it: place, time, expected and actual.
pub fn failure_line(at: &str, f: &Failure) -> String {
    let when = f
        .time_s
        .map_or("in its window".to_owned(), |t| format!("at t = {t:.3} s"));
    format!("{at}: {when}: expected {}, got {}", f.expected, f.actual)
}

/// Writes the ticks of the node test `spec` as CSV: time, status, the command per axis,
/// the mode, whether the event fired, and every percept column (as a scenario trace
/// names them).
pub fn write_trace_csv(
    spec: &NodeTestSpec,
    records: &[TickRecord],
    mut out: impl Write,
) -> std::io::Result<()> {
    let mut header = vec!["t_s".to_owned(), "status".to_owned()];
    header.extend(Axis::ALL.iter().map(|a| format!("cmd_{}", a.name())));
    header.extend(["mode".to_owned(), "fired".to_owned()]);
    deft_framework::Percepts::default().columns(&mut |c: Column, _| header.push(c.to_string()));
    writeln!(out, "{}", header.join(","))?;
    percepts_at_ticks(spec, records, |r, percepts| {
        let mut line = vec![
            format!("{}", nanos_to_seconds(r.time_ns)),
            r.status.name().to_owned(),
        ];
        line.extend(r.command.iter().map(|x| format!("{x}")));
        line.push(r.mode.map_or("Velocity", |m| m.name()).to_owned());
        line.push(if r.fired { "1" } else { "0" }.to_owned());
        percepts.columns(&mut |_, x| {
            line.push(if x.is_finite() {
                format!("{x}")
            } else {
                String::new()
            })
        });
        writeln!(out, "{}", line.join(","))
    })
}
