//! The control tick allocates nothing after start-up: a counting global allocator
//! watches every `Runner::step` of the shipped reach-and-grasp scenario (phases,
//! serial hand-overs, prioritised and orthogonal combination, sensing, contact physics,
//! trace recording).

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

#[test]
fn a_control_tick_allocates_nothing_after_start_up() {
    let mut s = deft_tests::scenario("reach_and_grasp.scenario.ron");
    let duration_ns = seconds_to_nanos(s.spec.duration).unwrap();
    let mut runner = Runner::new(
        s.plant.as_mut(),
        s.root.as_mut(),
        RunConfig {
            duration_ns,
            seed: 3,
        },
    );
    COUNTING.with(|c| c.set(true));
    let mut ticks = 0;
    let outcome = loop {
        ticks += 1;
        if let Some(outcome) = runner.step() {
            break outcome;
        }
    };
    COUNTING.with(|c| c.set(false));
    let allocations = ALLOCATIONS.with(Cell::get);
    assert_eq!(outcome, deft_framework::Outcome::Succeeded);
    let phases: Vec<_> = runner
        .trace()
        .rows()
        .iter()
        .filter_map(|r| r.phase)
        .collect();
    assert!(phases.contains(&2), "the run went through every phase");
    assert!(ticks > 300, "a real run: {ticks} ticks");
    assert_eq!(allocations, 0, "{allocations} allocations in {ticks} ticks");
}
