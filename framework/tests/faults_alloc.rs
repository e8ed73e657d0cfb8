//! A control tick with every kind of fault injected allocates nothing: the fault
//! wrapper's snapshots and delay line, and the loop's withholding of bad channels, are
//! all sized at start-up.

mod common;

use common::*;
use deft_framework::fault::{Fault, FaultAction, FaultyPlant, Window};
use deft_framework::testing::{CountingAllocator, count_allocations};
use deft_framework::{Axis, RunConfig, Runner, SensorKind};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

#[test]
fn a_tick_with_every_fault_allocates_nothing() {
    let window = Window {
        from_ns: 50 * MS,
        until_ns: 1_500 * MS,
    };
    let sensor = SensorKind::FingerForce;
    let actions = [
        FaultAction::Dropout(SensorKind::WristForce),
        FaultAction::Stuck(SensorKind::ToolPose),
        FaultAction::Spikes {
            sensor,
            size: 0.1,
            probability: 0.5,
        },
        FaultAction::Noise { sensor, sd: 0.01 },
        FaultAction::Latency {
            sensor,
            extra_ns: 120 * MS,
        },
        FaultAction::NanSamples {
            sensor,
            probability: 0.3,
        },
        FaultAction::DeadAxis(Axis::Vx),
        FaultAction::SaturatedAxis {
            axis: Axis::Vx,
            limit: 0.01,
        },
    ];
    let faults = actions.map(|action| Fault { window, action }).to_vec();
    let inner = NoisyIntegrator::new(1e-4).with_finger_force(|t| (t as f64 * 1e-9).sin());
    let mut plant = FaultyPlant::new(Box::new(inner), faults);
    let mut node = MoveTo {
        target_m: 1.0,
        gain: 1.0,
        tolerance_m: 1e-6,
    };
    let config = RunConfig {
        duration_ns: 3_000 * MS,
        seed: 5,
    };
    let mut runner = Runner::new(&mut plant, &mut node, config);
    for _ in 0..3 {
        runner.step();
    }
    // Through the window's opening, its whole length and its end.
    let (outcome, n) = count_allocations(|| (0..200).find_map(|_| runner.step()));
    assert_eq!(outcome, None, "still running");
    assert_eq!(n, 0, "{n} allocations in 200 ticks");
}
