//! `deft run`.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use deft_framework::{Outcome, TraceSink, seconds_to_nanos};

use super::{Exit, summary};
use crate::evaluate::{self, Rows};
use crate::interrupt;
use crate::scenario::load_scenario;
use crate::trace_file::{TraceFile, TraceFormat};

/// Runs one scenario and prints its summary. The trace file is written as the run goes;
/// SIGINT or SIGTERM (or a panic) ends the run early with a valid trace up to its last
/// tick, an "interrupted" summary and exit status 128 + the signal (130 for SIGINT).
/// `duration_s` replaces the scenario's duration.
pub fn run(
    path: &Path,
    trace: Option<&Path>,
    json: bool,
    seed: Option<u64>,
    duration_s: Option<f64>,
) -> Exit {
    let format = match trace.map(|t| (t, TraceFormat::of(t))) {
        Some((t, None)) => {
            errln!(
                "error: cannot tell the trace format of `{}`: name it *.mcap, *.csv or *.jsonl",
                t.display()
            );
            return Exit::BadInput;
        }
        Some((_, f)) => f,
        None => None,
    };
    if path.to_string_lossy().ends_with(".test.ron") {
        if matches!(format, Some(TraceFormat::JsonLines | TraceFormat::Mcap)) {
            errln!("error: a node test's trace is CSV: name it *.csv");
            return Exit::BadInput;
        }
        return run_node_test(path, trace);
    }
    if let Some(d) = duration_s
        && !(d.is_finite() && d > 0.0 && seconds_to_nanos(d).is_some())
    {
        errln!("error: --duration {d} is not a duration: give a positive number of seconds");
        return Exit::BadInput;
    }
    let mut scenario = match load_scenario(path) {
        Ok(s) => s,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    if let Some(d) = duration_s {
        scenario.spec.duration = d;
    }
    for w in &scenario.warnings {
        errln!("{w}");
    }
    let mut file = match (trace, format) {
        (Some(t), Some(format)) => match TraceFile::create(t, format) {
            Ok(f) => Some(f),
            Err(e) => {
                errln!("error: cannot write the trace to `{}`: {e}", t.display());
                return Exit::BadInput;
            }
        },
        _ => None,
    };
    interrupt::install();
    let stop = || interrupt::received().is_some();
    let sink = file.as_mut().map(|f| f as &mut dyn TraceSink);
    let report = evaluate::run_with(&mut scenario, seed, Rows::Streamed, &[], sink, &stop);
    if let (Some(t), Some(file)) = (trace, file)
        && let Err(e) = file.finish(&report.trace)
    {
        errln!("error: cannot write the trace to `{}`: {e}", t.display());
        return Exit::BadInput;
    }
    if json {
        outln!("{:#}", summary::json(path, &report));
    } else {
        super::output::out(&summary::text(path, &report));
        if let Some(t) = trace {
            outln!("trace      {} ({} rows)", t.display(), report.trace.ticks());
        }
    }
    match (report.outcome, interrupt::received()) {
        (Outcome::Interrupted, Some(signal)) => Exit::Signal(signal),
        (Outcome::Interrupted, None) => Exit::Failed,
        _ if report.passed() => Exit::Ok,
        _ => Exit::Failed,
    }
}

/// Runs one node test, prints each expectation's result, and writes its tick-by-tick
/// trace (CSV) if asked.
fn run_node_test(path: &Path, trace: Option<&Path>) -> Exit {
    let (test, report) = match crate::node_test::load_node_test(path) {
        Ok(mut test) => {
            let report = super::node_test::evaluate(&mut test);
            (test, report)
        }
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    if let Some(t) = trace {
        let written = File::create(t).and_then(|f| {
            super::node_test::write_trace_csv(&test.spec, &report.records, BufWriter::new(f))
        });
        if let Err(e) = written {
            errln!("error: cannot write the trace to `{}`: {e}", t.display());
            return Exit::BadInput;
        }
    }
    outln!("node test  {} ({})", report.name, path.display());
    outln!(
        "result     {} of {} expectations held over {} ticks",
        report.expectations - report.failures.len(),
        report.expectations,
        report.records.len()
    );
    for (at, f) in &report.failures {
        outln!("FAIL       {}", super::node_test::failure_line(at, f));
    }
    if let Some(t) = trace {
        outln!("trace      {} ({} rows)", t.display(), report.records.len());
    }
    if report.failures.is_empty() {
        Exit::Ok
    } else {
        Exit::Failed
    }
}
