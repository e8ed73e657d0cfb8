//! `deft run`.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use super::{Exit, summary};
use crate::evaluate;
use crate::scenario::load_scenario;

/// How a trace file is written, from its extension.
#[derive(Clone, Copy)]
enum TraceFormat {
    Csv,
    JsonLines,
}

fn trace_format(path: &Path) -> Option<TraceFormat> {
    match path.extension()?.to_str()? {
        "csv" => Some(TraceFormat::Csv),
        "jsonl" => Some(TraceFormat::JsonLines),
        _ => None,
    }
}

/// Runs one scenario and prints its summary.
pub fn run(path: &Path, trace: Option<&Path>, json: bool, seed: Option<u64>) -> Exit {
    let format = match trace.map(|t| (t, trace_format(t))) {
        Some((t, None)) => {
            errln!(
                "error: cannot tell the trace format of `{}`: name it *.csv or *.jsonl",
                t.display()
            );
            return Exit::BadInput;
        }
        Some((_, f)) => f,
        None => None,
    };
    if path.to_string_lossy().ends_with(".test.ron") {
        if matches!(format, Some(TraceFormat::JsonLines)) {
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
    if let (Some(t), Some(format)) = (trace, format) {
        let written = File::create(t).and_then(|f| {
            let out = BufWriter::new(f);
            match format {
                TraceFormat::Csv => report.trace.write_csv(out),
                TraceFormat::JsonLines => report.trace.write_jsonl(out),
            }
        });
        if let Err(e) = written {
            errln!("error: cannot write the trace to `{}`: {e}", t.display());
            return Exit::BadInput;
        }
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
