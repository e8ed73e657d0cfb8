//! The trace as an MCAP file for Foxglove (`deft run SCENARIO --trace run.mcap`).
//!
//! Each signal group of a [`deft_framework::trace::TraceRow`] is one channel
//! ([`Channel`]) with JSON messages and a JSON Schema: the tool pose and the object's
//! true pose as Foxglove's `foxglove.PoseInFrame` (frame `base`) and both as
//! `foxglove.FrameTransforms` on `/tf` (base → tool, base → object), so the 3D panel
//! shows them; the command, finger forces, tactile frames, stress-rate strips, wrist
//! wrench, events, phase changes, stored values and ground truth as `deft.*` messages
//! whose fields carry their units. Every message is logged and published at its tick's
//! simulated time, ns. [`McapStream`] writes the file as the run goes (a channel is added
//! on the first tick that carries it); the file is valid once it is finished, which
//! `deft run` does when the run ends, is interrupted, or panics.

mod channels;
mod foxglove;
mod messages;
mod schemas;
mod writer;

pub use channels::Channel;
pub use writer::{McapStream, write_mcap};

/// Why an MCAP trace could not be written.
#[derive(Debug, thiserror::Error)]
pub enum McapTraceError {
    /// The MCAP writer (or the file under it) failed.
    #[error("{0}")]
    Mcap(#[from] mcap::McapError),
    /// A message or schema could not be encoded as JSON.
    #[error("cannot encode as JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// Flushing the file failed.
    #[error("{0}")]
    Io(#[from] std::io::Error),
}
