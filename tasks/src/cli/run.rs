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
