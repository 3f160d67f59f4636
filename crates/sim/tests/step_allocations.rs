//! How many heap allocations a 20 ms step makes after the warm-up (the project's standard:
//! no allocation in the per-step physics loop). A counting global allocator in its own test
//! binary, so no other test's allocations are counted.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use skillopt_sim::bench::{Driver, Scenario, bench_world};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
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

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations per cycle over `cycles` cycles of `scenario`, after a 100-cycle warm-up.
fn allocations_per_cycle(scenario: Scenario, cycles: usize) -> f64 {
    let mut w = bench_world().unwrap();
    w.reset(scenario.start(), 1);
    let mut d = Driver::new(scenario, &w);
    let mut angles = w.perception().joint_deg.clone();
    for _ in 0..100 {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
    }
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for _ in 0..cycles {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
    }
    (ALLOCATIONS.load(Ordering::Relaxed) - before) as f64 / cycles as f64
}

/// Not yet zero: measured 4.0 per cycle standing and 11.1 in getup-back with `cargo test`
/// (the release profile: 1.0 and 6.9), session 4, after vendored rapier patch 7 made
/// the multibody's per-step buffers reused (session 3: 6.0 and 22.1). What remains is outside
/// the multibody code: rapier's solver contact graph (`maintain_solver_contact_graph`), parry's
/// box-box manifolds while boxes touch, and the CCD pass. The bounds catch a regression.
#[test]
fn steps_allocate_little_after_the_warm_up() {
    for (scenario, bound) in [(Scenario::Standing, 8.0), (Scenario::GetupBack, 30.0)] {
        let per_cycle = allocations_per_cycle(scenario, 200);
        eprintln!("{}: {per_cycle:.2} allocations per cycle", scenario.name());
        assert!(
            per_cycle <= bound,
            "{}: {per_cycle:.2} allocations per cycle, expected at most {bound}",
            scenario.name()
        );
    }
}
