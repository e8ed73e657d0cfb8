//! A trace file written as the run goes: CSV, JSON Lines or MCAP, chosen by the file's
//! extension. [`TraceFile`] is a [`TraceSink`]: each row is written the moment it is
//! recorded, so a run of any length needs memory only for the writer's buffer, and a run
//! that stops early (a signal, a panic) leaves a valid file up to its last tick once
//! [`TraceFile::finish`] has run.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use deft_framework::trace::{Trace, TraceRow, csv_header, write_csv_header};
use deft_framework::trace_sink::TraceSink;

use crate::mcap_trace::McapStream;

/// How a trace file is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceFormat {
    /// Comma-separated values with a header row (`*.csv`).
    Csv,
    /// One JSON object per tick (`*.jsonl`).
    JsonLines,
    /// MCAP for Foxglove (`*.mcap`).
    Mcap,
}

impl TraceFormat {
    /// The format a file's extension names (`None` for any other).
    pub fn of(path: &Path) -> Option<TraceFormat> {
        match path.extension()?.to_str()? {
            "csv" => Some(TraceFormat::Csv),
            "jsonl" => Some(TraceFormat::JsonLines),
            "mcap" => Some(TraceFormat::Mcap),
            _ => None,
        }
    }
}

/// Rows between flushes of a CSV or JSON Lines file: a run killed without warning
/// (SIGKILL) loses at most the rows since the last flush, and the last line may be cut.
const FLUSH_EVERY_ROWS: u64 = 1024;

enum Writer {
    Csv {
        out: BufWriter<File>,
        line: String,
    },
    JsonLines {
        out: BufWriter<File>,
        header: Vec<String>,
    },
    /// The stream starts on the first row, when the trace's `up_in_base` is known.
    Mcap {
        file: Option<BufWriter<File>>,
        stream: Option<Box<McapStream<BufWriter<File>>>>,
    },
}

/// A trace file being written (see the module's docs). A write error is kept, the rows
/// after it are dropped, and [`TraceFile::finish`] reports it.
pub struct TraceFile {
    writer: Writer,
    rows: u64,
    error: Option<String>,
}

impl TraceFile {
    /// Creates the file at `path` (CSV: with its header row).
    pub fn create(path: &Path, format: TraceFormat) -> Result<TraceFile, String> {
        let file = BufWriter::new(File::create(path).map_err(|e| e.to_string())?);
        let writer = match format {
            TraceFormat::Csv => {
                let mut out = file;
                write_csv_header(&mut out).map_err(|e| e.to_string())?;
                Writer::Csv {
                    out,
                    line: String::new(),
                }
            }
            TraceFormat::JsonLines => Writer::JsonLines {
                out: file,
                header: csv_header(),
            },
            TraceFormat::Mcap => Writer::Mcap {
                file: Some(file),
                stream: None,
            },
        };
        Ok(TraceFile {
            writer,
            rows: 0,
            error: None,
        })
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Writes what is buffered and, for MCAP, the summary and footer; `trace` gives the
    /// names for an MCAP file that got no row. The first write error, if any.
    pub fn finish(self, trace: &Trace) -> Result<(), String> {
        if let Some(e) = self.error {
            return Err(e);
        }
        match self.writer {
            Writer::Csv { mut out, .. } | Writer::JsonLines { mut out, .. } => {
                out.flush().map_err(|e| e.to_string())
            }
            Writer::Mcap { file, stream } => {
                let stream = match (stream, file) {
                    (Some(stream), _) => *stream,
                    (None, Some(file)) => {
                        McapStream::new(trace, file).map_err(|e| e.to_string())?
                    }
                    (None, None) => return Ok(()),
                };
                stream.finish().map_err(|e| e.to_string())
            }
        }
    }

    fn write(&mut self, trace: &Trace, row: &TraceRow) -> Result<(), String> {
        let flush = (self.rows + 1).is_multiple_of(FLUSH_EVERY_ROWS);
        match &mut self.writer {
            Writer::Csv { out, line } => {
                trace
                    .write_csv_row(row, line, &mut *out)
                    .map_err(|e| e.to_string())?;
                if flush {
                    out.flush().map_err(|e| e.to_string())?;
                }
            }
            Writer::JsonLines { out, header } => {
                (trace.write_jsonl_row(row, header, &mut *out)).map_err(|e| e.to_string())?;
                if flush {
                    out.flush().map_err(|e| e.to_string())?;
                }
            }
            Writer::Mcap { file, stream } => {
                if stream.is_none()
                    && let Some(file) = file.take()
                {
                    let started = McapStream::new(trace, file).map_err(|e| e.to_string())?;
                    *stream = Some(Box::new(started));
                }
                if let Some(stream) = stream {
                    stream.write_row(trace, row).map_err(|e| e.to_string())?;
                }
            }
        }
        self.rows += 1;
        Ok(())
    }
}

impl TraceSink for TraceFile {
    fn record(&mut self, trace: &Trace, row: &TraceRow) {
        if self.error.is_none()
            && let Err(e) = self.write(trace, row)
        {
            self.error = Some(e);
        }
    }
}
