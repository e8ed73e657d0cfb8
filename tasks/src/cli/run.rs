//! `deft run`.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use deft_framework::Trace;

use super::{Exit, summary};
use crate::evaluate;
use crate::mcap_trace::write_mcap;
use crate::scenario::load_scenario;

/// How a trace file is written, from its extension.
#[derive(Clone, Copy)]
enum TraceFormat {
    Csv,
    JsonLines,
    Mcap,
}

fn trace_format(path: &Path) -> Option<TraceFormat> {
    match path.extension()?.to_str()? {
        "csv" => Some(TraceFormat::Csv),
        "jsonl" => Some(TraceFormat::JsonLines),
        "mcap" => Some(TraceFormat::Mcap),
        _ => None,
    }
}

/// Runs one scenario and prints its summary.
pub fn run(path: &Path, trace: Option<&Path>, json: bool, seed: Option<u64>) -> Exit {
    let format = match trace.map(|t| (t, trace_format(t))) {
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
    let mut scenario = match load_scenario(path) {
        Ok(s) => s,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    for w in &scenario.warnings {
        errln!("{w}");
    }
    let report = evaluate::run(&mut scenario, seed);
    if let (Some(t), Some(format)) = (trace, format)
        && let Err(e) = write_trace(&report.trace, format, t)
    {
        errln!("error: cannot write the trace to `{}`: {e}", t.display());
        return Exit::BadInput;
    }
    if json {
        outln!("{:#}", summary::json(path, &report));
    } else {
        super::output::out(&summary::text(path, &report));
        if let Some(t) = trace {
            outln!(
                "trace      {} ({} rows)",
                t.display(),
                report.trace.rows().len()
            );
        }
    }
    if report.passed() {
        Exit::Ok
    } else {
        Exit::Failed
    }
}

/// Writes `trace` to the file `path` in `format`, flushing it so that no write error is
/// lost when the buffer is dropped.
fn write_trace(trace: &Trace, format: TraceFormat, path: &Path) -> Result<(), String> {
    let mut out = BufWriter::new(File::create(path).map_err(|e| e.to_string())?);
    let written = match format {
        TraceFormat::Csv => trace.write_csv(&mut out),
        TraceFormat::JsonLines => trace.write_jsonl(&mut out),
        TraceFormat::Mcap => return write_mcap(trace, out).map_err(|e| e.to_string()),
    };
    written
        .and_then(|()| out.flush())
        .map_err(|e| e.to_string())
}

/// Runs one node test, prints each expectation's result, and writes its tick-by-tick
/// trace (CSV) if asked.
fn run_node_test(path: &Path, trace: Option<&Path>) -> Exit {
    let report = match super::node_test::load_and_evaluate(path) {
        Ok(r) => r,
        Err(d) => {
            errln!("{d}");
            return Exit::BadInput;
        }
    };
    if let Some(t) = trace {
        let written = File::create(t)
            .and_then(|f| super::node_test::write_trace_csv(&report.records, BufWriter::new(f)));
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
