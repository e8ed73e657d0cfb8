//! Where a run's rows go as they happen: a [`TraceSink`] sees each row the moment the
//! runner records it, so a trace file or a metric can be written or computed while the
//! run goes, in memory that does not grow with the run's length.

use crate::trace::{Trace, TraceRow};

/// Receives every row of a run as it is recorded.
///
/// `trace` is the run's trace at that moment: its names (phases, stored values), its
/// `up_in_base` and its safety stop are set; its rows are whatever the run keeps (often
/// none: see [`Trace::keeping_no_rows`]).
pub trait TraceSink {
    /// One row, just recorded.
    fn record(&mut self, trace: &Trace, row: &TraceRow);
}

/// A sink that drops every row.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoSink;

impl TraceSink for NoSink {
    fn record(&mut self, _: &Trace, _: &TraceRow) {}
}

/// Two sinks, each given every row (the first first).
pub struct Tee<'a>(pub &'a mut dyn TraceSink, pub &'a mut dyn TraceSink);

impl TraceSink for Tee<'_> {
    fn record(&mut self, trace: &Trace, row: &TraceRow) {
        self.0.record(trace, row);
        self.1.record(trace, row);
    }
}
