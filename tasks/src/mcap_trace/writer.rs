//! [`McapStream`]: the trace as one MCAP file, written tick by tick while the run goes;
//! [`write_mcap`]: a whole trace at once, through the same stream.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::records::{MessageHeader, Metadata};
use mcap::{WriteOptions, Writer};

use deft_framework::trace::{Trace, TraceRow};

use super::McapTraceError;
use super::channels::Channel;

/// An MCAP file being written as the run goes: one JSON-encoded channel per signal group
/// that the trace carries ([`Channel`]), added on the first tick that carries it, with
/// each message logged and published at its tick's simulated time in nanoseconds, and
/// the file's `deft.trace` metadata record giving the plant's up direction in its base
/// frame. The file is chunked and indexed (so Foxglove can seek it) but uncompressed: the
/// crate is built without its C compression libraries. The file is complete once
/// [`McapStream::finish`] has written its summary and footer; the writer keeps only the
/// open chunk and the index in memory.
pub struct McapStream<W: Write + Seek> {
    writer: Writer<W>,
    /// Per channel: its id once added, and its next sequence number.
    channels: [(Option<u16>, u32); Channel::ALL.len()],
    /// The phase of the row before (`None` before the first row).
    before: Option<Option<u16>>,
    data: Vec<u8>,
}

impl<W: Write + Seek> McapStream<W> {
    /// Starts the file: its header and the `deft.trace` metadata (`trace`'s
    /// `up_in_base`).
    pub fn new(trace: &Trace, out: W) -> Result<Self, McapTraceError> {
        let options = WriteOptions::new()
            .compression(None)
            .library(concat!("deft ", env!("CARGO_PKG_VERSION")));
        let mut writer = Writer::with_options(out, options)?;
        let up = trace.up_in_base;
        writer.write_metadata(&Metadata {
            name: "deft.trace".to_owned(),
            metadata: BTreeMap::from([(
                "up_in_base".to_owned(),
                serde_json::json!([up.x, up.y, up.z]).to_string(),
            )]),
        })?;
        Ok(McapStream {
            writer,
            channels: [(None, 0); Channel::ALL.len()],
            before: None,
            data: Vec::new(),
        })
    }

    /// Writes one tick's messages, adding the channels it is the first to carry.
    pub fn write_row(&mut self, trace: &Trace, row: &TraceRow) -> Result<(), McapTraceError> {
        for (channel, (id, sequence)) in Channel::ALL.into_iter().zip(&mut self.channels) {
            let first_row = self.before.is_none();
            let starts = channel.carried_on(row) || first_row && channel.declared_by(trace.sensors);
            if id.is_none() && starts {
                let schema = serde_json::to_vec(&channel.schema())?;
                let schema_id =
                    (self.writer).add_schema(channel.schema_name(), "jsonschema", &schema)?;
                let metadata = channel.metadata(trace);
                *id =
                    Some(
                        self.writer
                            .add_channel(schema_id, channel.topic(), "json", &metadata)?,
                    );
            }
            let Some(channel_id) = *id else { continue };
            if channel.encode(trace, row, self.before, &mut self.data)? {
                let header = MessageHeader {
                    channel_id,
                    sequence: *sequence,
                    log_time: row.time_ns,
                    publish_time: row.time_ns,
                };
                self.writer.write_to_known_channel(&header, &self.data)?;
                *sequence += 1;
            }
        }
        self.before = Some(row.phase);
        Ok(())
    }

    /// Writes the summary and footer and flushes the file.
    pub fn finish(mut self) -> Result<(), McapTraceError> {
        self.writer.finish()?;
        // The writer buffers nothing of its own after `finish`, but `out` may (a
        // `BufWriter`): flush it here so that its error is reported, not lost on drop.
        self.writer.into_inner().flush()?;
        Ok(())
    }
}

/// Writes the rows of `trace` to `out` as MCAP (see [`McapStream`]).
pub fn write_mcap(trace: &Trace, out: impl Write + Seek) -> Result<(), McapTraceError> {
    let mut stream = McapStream::new(trace, out)?;
    for row in trace.rows() {
        stream.write_row(trace, row)?;
    }
    stream.finish()
}
