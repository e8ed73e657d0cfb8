//! A streaming run: every row goes to the sink as it is recorded, none is kept, the tick
//! allocates nothing, the metrics measured as the run goes equal those of the whole
//! trace, and an interrupted run ends as `Interrupted` with the ticks run so far.

mod common;

use common::{MS, MoveTo, NoisyIntegrator};
use deft_framework::testing::{CountingAllocator, count_allocations};
use deft_framework::{
    Metrics, MetricsMeter, NoSink, Outcome, Plant, RunConfig, Runner, Trace, TraceRow, TraceSink,
};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

fn move_to() -> MoveTo {
    MoveTo {
        target_m: 0.05,
        gain: 2.0,
        tolerance_m: 5e-4,
    }
}

const CONFIG: RunConfig = RunConfig {
    duration_ns: 10_000 * MS,
    seed: 7,
};

/// Keeps a copy of each row it is given.
#[derive(Default)]
struct Keep(Vec<TraceRow>);

impl TraceSink for Keep {
    fn record(&mut self, _: &Trace, row: &TraceRow) {
        self.0.push(*row);
    }
}

#[test]
fn a_streaming_run_gives_the_sink_every_row_the_kept_trace_has_and_keeps_none() {
    let mut plant = NoisyIntegrator::new(1e-4);
    let limits = plant.spec().safety;
    let (outcome, kept) = Runner::new(&mut plant, &mut move_to(), CONFIG).run();
    let mut sink = Keep::default();
    let mut node = move_to();
    let runner = Runner::streaming(&mut plant, &mut node, CONFIG, limits, &mut sink);
    let (streamed_outcome, streamed) = runner.run();
    assert_eq!(outcome, streamed_outcome);
    assert_eq!(sink.0, kept.rows(), "the sink saw every row, in order");
    assert!(streamed.rows().is_empty(), "a streaming trace keeps no row");
    assert_eq!(streamed.ticks(), kept.rows().len());
    assert_eq!(streamed.phase_names, kept.phase_names);
}

#[test]
fn metrics_measured_as_the_run_goes_equal_those_of_the_whole_trace() {
    let mut plant = NoisyIntegrator::new(1e-4);
    let limits = plant.spec().safety;
    let (_, kept) = Runner::new(&mut plant, &mut move_to(), CONFIG).run();
    let mut meter = MetricsMeter::default();
    let mut node = move_to();
    let (_, streamed) = Runner::streaming(&mut plant, &mut node, CONFIG, limits, &mut meter).run();
    assert_eq!(meter.finish(&streamed), Metrics::of(&kept));
    assert!(Metrics::of(&kept).end_time_s > 1.0, "a real run");
}

#[test]
fn a_streaming_tick_allocates_nothing_however_long_the_run() {
    let mut plant = NoisyIntegrator::new(1e-4);
    let limits = plant.spec().safety;
    let long = RunConfig {
        duration_ns: 3_600_000 * MS,
        seed: 7,
    };
    let mut sink = NoSink;
    let mut node = move_to();
    let mut runner = Runner::streaming(&mut plant, &mut node, long, limits, &mut sink);
    let (outcome, allocations) = count_allocations(|| {
        for _ in 0..100 {
            if let Some(o) = runner.step() {
                return Some(o);
            }
        }
        None
    });
    assert_eq!(outcome, None, "still running");
    assert_eq!(allocations, 0);
}

#[test]
fn an_interrupted_run_ends_interrupted_with_the_ticks_run_so_far() {
    let mut plant = NoisyIntegrator::new(1e-4);
    let limits = plant.spec().safety;
    let mut sink = NoSink;
    let mut node = move_to();
    let mut runner = Runner::streaming(&mut plant, &mut node, CONFIG, limits, &mut sink);
    for _ in 0..10 {
        assert_eq!(runner.step(), None);
    }
    assert_eq!(runner.interrupt(), Outcome::Interrupted);
    assert_eq!(runner.step(), Some(Outcome::Interrupted), "it stays ended");
    assert_eq!(runner.into_trace().ticks(), 10);
    assert_eq!(Outcome::Interrupted.to_string(), "interrupted");
}
