//! How many heap allocations a T1 team's 20 ms step makes after the warm-up, against one
//! T1's (the project's standard: no allocation in the per-step physics loop). A counting global
//! allocator in its own test binary with a single test, so no other test's allocations are
//! counted (`step_allocations.rs` is the Nao's).

use skillopt_testkit::alloc::{CountingAllocator, allocations};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Allocations per cycle of a T1 world of `n` robots standing side by side 1 m apart
/// (`T1World::with_robots`), after a 100-cycle warm-up.
fn t1_allocations_per_cycle(n: usize, cycles: usize) -> f64 {
    use skillopt_sim::t1::prepare_stand_commands;
    use skillopt_sim::{T1Config, T1Model, T1World};
    let mut w = T1World::with_robots(T1Model::builtin().unwrap(), &T1Config::default(), n).unwrap();
    w.add_ball();
    let stand = prepare_stand_commands();
    for r in 0..n {
        w.set_robot_commands(r, &stand).unwrap();
    }
    for _ in 0..100 {
        w.step_team().unwrap();
    }
    let before = allocations();
    for _ in 0..cycles {
        w.step_team().unwrap();
    }
    (allocations() - before) as f64 / cycles as f64
}

/// A team's step allocates no more per robot than one robot's: the per-robot loops of
/// `T1World::step_team` reuse each robot's buffers, what allocates is rapier's own (its solver
/// contact graph and manifolds, as for the Nao). Measured session 8 with `cargo test`: 40.0 per
/// cycle for one T1 standing with the ball, 52.0 for two, 56.0 for three.
#[test]
fn t1_team_steps_allocate_no_more_than_one_robots() {
    let one = t1_allocations_per_cycle(1, 200);
    for n in [2, 3] {
        let team = t1_allocations_per_cycle(n, 200);
        eprintln!("T1 x{n}: {team:.2} allocations per cycle (one T1: {one:.2})");
        assert!(
            team <= n as f64 * one + 1.0,
            "T1 x{n}: {team:.2} allocations per cycle, one T1 {one:.2}"
        );
    }
}
