//! The control tick allocates nothing after start-up: a counting global allocator
//! watches every `Runner::step` of shipped scenarios (sensing, detectors, phases,
//! combinators, contact physics, trace recording).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use deft_framework::{RunConfig, Runner, seconds_to_nanos};

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; only counts, on this thread, while enabled.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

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
    ALLOCATIONS.with(|a| a.set(0));
    COUNTING.with(|c| c.set(true));
    let mut ticks = 0;
    let outcome = loop {
        ticks += 1;
        if let Some(outcome) = runner.step() {
            break outcome;
        }
    };
    COUNTING.with(|c| c.set(false));
    (ALLOCATIONS.with(Cell::get), ticks, outcome)
}

#[test]
fn a_control_tick_allocates_nothing_after_start_up() {
    // The integrator example (phases, serial hand-overs, prioritised and orthogonal
    // combination, contact physics); the finger rig with the stress-rate tip and a
    // stress-rate Contact detector; the rig with the tactile tip and F/T sensor.
    for file in [
        "reach_and_grasp.scenario.ron",
        "sensing/contact_detection.scenario.ron",
        "sensing/pin_translation.scenario.ron",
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
