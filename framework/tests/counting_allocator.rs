//! The shared counting allocator counts this thread's allocations, and only those.

use deft_framework::testing::{CountingAllocator, allocations, count_allocations};

#[global_allocator]
static ALLOC: CountingAllocator = CountingAllocator;

#[test]
fn counts_allocations_and_reallocations_on_this_thread_only() {
    let (v, n) = count_allocations(|| {
        let mut v: Vec<u64> = Vec::with_capacity(1);
        v.extend([1, 2, 3, 4]);
        v
    });
    assert!(n >= 2, "an allocation and a reallocation, got {n}");
    let ((), n) = count_allocations(|| {
        std::hint::black_box(v.iter().sum::<u64>());
    });
    assert_eq!(n, 0);
    // Another thread's allocations are not counted here (spawning itself allocates a
    // little on this thread).
    let before = allocations();
    std::thread::spawn(|| {
        for i in 0..1000 {
            std::hint::black_box(vec![i; 8]);
        }
    })
    .join()
    .unwrap();
    assert!(allocations() - before < 100);
}
