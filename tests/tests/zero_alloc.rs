//! The control tick allocates nothing after start-up: a counting global allocator
//! watches every `Runner::step` of shipped scenarios (sensing, detectors, phases,
//! combinators, contact physics, trace recording).

use deft_framework::testing::{CountingAllocator, count_allocations};
use deft_framework::{RunConfig, Runner, seconds_to_nanos};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

/// Allocations over every tick of a shipped scenario after start-up, and the ticks run.
fn allocations_per_run(file: &str) -> (usize, usize, deft_framework::Outcome) {
    let mut s = deft_tests::scenario(file);
    let duration_ns = seconds_to_nanos(s.spec.duration).unwrap();
    let mut runner = Runner::new(
        s.plant.as_mut(),
        s.root.as_mut(),
        RunConfig {
            duration_ns,
            seed: 3,
        },
    );
    // Counted on this thread only, from the first tick: building the runner and the
    // plant may allocate.
    let ((outcome, ticks), allocations) = count_allocations(|| {
        let mut ticks = 0;
        loop {
            ticks += 1;
            if let Some(outcome) = runner.step() {
                break (outcome, ticks);
            }
        }
    });
    (allocations, ticks, outcome)
}

#[test]
fn a_control_tick_allocates_nothing_after_start_up() {
    // The integrator example (phases, serial hand-overs, prioritised and orthogonal
    // combination, contact physics); the finger rig with the stress-rate tip and a
    // stress-rate Contact detector; the rig with the tactile tip and F/T sensor; a task
    // that stores values and reads them.
    for file in [
        "reach_and_grasp.scenario.ron",
        "sensing/contact_detection.scenario.ron",
        "sensing/pin_translation.scenario.ron",
        // Stored values: measured, written, read at a phase's start, traced.
        "touch_yaw_and_grasp.scenario.ron",
        // The planar hand: its servo, the world's contact solve, the probe, the human
        // hand; then tactile arrays and object stiffness with a touch grasp model.
        "hand/min_stiffness.scenario.ron",
        "hand/peg_tip_touch.scenario.ron",
    ] {
        let (allocations, ticks, outcome) = allocations_per_run(file);
        assert_eq!(outcome, deft_framework::Outcome::Succeeded, "{file}");
        assert!(ticks > 250, "{file}: a real run, {ticks} ticks");
        assert_eq!(
            allocations, 0,
            "{file}: {allocations} allocations in {ticks} ticks"
        );
    }
}
