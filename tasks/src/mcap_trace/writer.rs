//! [`write_mcap`]: the whole trace as one MCAP file, tick by tick.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::records::{MessageHeader, Metadata};
use mcap::{WriteOptions, Writer};

use deft_framework::trace::Trace;

use super::McapTraceError;
use super::channels::Channel;

/// Writes `trace` to `out` as MCAP: one JSON-encoded channel per signal group that the
/// trace carries ([`Channel`]), with each message logged and published at its tick's
/// simulated time in nanoseconds, and the file's `deft.trace` metadata record giving the
/// plant's up direction in its base frame. The file is chunked and indexed (so Foxglove
/// can seek it) but uncompressed: the crate is built without its C compression libraries.
pub fn write_mcap(trace: &Trace, out: impl Write + Seek) -> Result<(), McapTraceError> {
    let options = WriteOptions::new()
        .compression(None)
        .library(concat!("deft ", env!("CARGO_PKG_VERSION")));
    let mut writer = Writer::with_options(out, options)?;
    let mut channels = Vec::new();
    for channel in Channel::ALL.into_iter().filter(|c| c.carried_by(trace)) {
        let schema = serde_json::to_vec(&channel.schema())?;
        let schema_id = writer.add_schema(channel.schema_name(), "jsonschema", &schema)?;
        let metadata = channel.metadata(trace);
        let id = writer.add_channel(schema_id, channel.topic(), "json", &metadata)?;
        channels.push((channel, id, 0u32));
    }
    let up = trace.up_in_base;
    writer.write_metadata(&Metadata {
        name: "deft.trace".to_owned(),
        metadata: BTreeMap::from([(
            "up_in_base".to_owned(),
            serde_json::json!([up.x, up.y, up.z]).to_string(),
        )]),
    })?;
    let mut data = Vec::new();
    for (i, row) in trace.rows().iter().enumerate() {
        for (channel, id, sequence) in &mut channels {
            if channel.encode(trace, i, &mut data)? {
                let header = MessageHeader {
                    channel_id: *id,
                    sequence: *sequence,
                    log_time: row.time_ns,
                    publish_time: row.time_ns,
                };
                writer.write_to_known_channel(&header, &data)?;
                *sequence += 1;
            }
        }
    }
    writer.finish()?;
    // The writer buffers nothing of its own after `finish`, but `out` may (a
    // `BufWriter`): flush it here so that its error is reported, not lost on drop.
    writer.into_inner().flush()?;
    Ok(())
}
