//! Test support shared by every crate's zero-allocation tests: one counting allocator,
//! so that the claim "the control tick allocates nothing" is checked the same way
//! everywhere.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    // Per thread, so that a test counts its own calls while other test threads run.
    // A `const` initialiser with no destructor: safe to touch from inside the allocator,
    // even while a thread is being torn down.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// A global allocator that forwards to the system allocator and counts, per thread,
/// every allocation and reallocation (frees are not counted: freeing is not what the
/// control path must avoid, taking memory is). Install it in a test or bench crate:
///
/// ```ignore
/// #[global_allocator]
/// static ALLOC: deft_framework::testing::CountingAllocator =
///     deft_framework::testing::CountingAllocator;
/// ```
///
/// then read [`allocations`] before and after, or wrap the code in
/// [`count_allocations`].
#[derive(Clone, Copy, Debug, Default)]
pub struct CountingAllocator;

fn count() {
    ALLOCATIONS.with(|n| n.set(n.get() + 1));
}

// SAFETY: every call is forwarded unchanged to the system allocator; counting touches
// only a thread-local integer and never allocates.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller upholds `alloc`'s contract, which `System` shares.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` through this allocator, with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: `ptr` came from `System` through this allocator, with `layout`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocations (and reallocations) this thread has made so far through a
/// [`CountingAllocator`] (always 0 if it is not the global allocator).
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Runs `f` and returns its result with the allocations this thread made during it.
pub fn count_allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let before = allocations();
    let r = f();
    (r, allocations() - before)
}
