//! How many heap allocations a 20 ms step makes after the warm-up (the project's standard:
//! no allocation in the per-step physics loop). A counting global allocator in its own test
//! binary, so no other test's allocations are counted.

use skillopt_sim::bench::{Driver, Scenario, bench_world};

use skillopt_testkit::alloc::{CountingAllocator, allocations};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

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
    let before = allocations();
    for _ in 0..cycles {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
    }
    (allocations() - before) as f64 / cycles as f64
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
