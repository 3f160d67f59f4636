//! A counting global allocator for the allocation tests (the project's standard: no allocation
//! in a per-step loop). Install it in a test binary of its own, so that no other test's
//! allocations are counted:
//!
//! ```ignore
//! #[global_allocator]
//! static GLOBAL: skillopt_testkit::alloc::CountingAllocator = skillopt_testkit::alloc::CountingAllocator;
//! ```
//!
//! then take [`allocations`] before and after the code measured.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting allocations and reallocations.
pub struct CountingAllocator;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Allocations and reallocations so far in this process (while [`CountingAllocator`] is the
/// global allocator; 0 otherwise).
pub fn allocations() -> usize {
    ALLOCATIONS.load(Ordering::Relaxed)
}
