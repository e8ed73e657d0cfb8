//! The framework's counting allocator installed as this test (or bench) crate's global
//! allocator, so a control-path call can be checked to allocate nothing while other
//! test threads run (it counts per thread). Shared by the plant tests and the tactile
//! bench (`#[path]` there).

#[global_allocator]
static ALLOC: deft_framework::testing::CountingAllocator =
    deft_framework::testing::CountingAllocator;

pub use deft_framework::testing::allocations;
