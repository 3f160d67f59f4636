//! Trial ids and experiment seeds: pure functions of (run seed, iteration, candidate,
//! experiment), so a trial's inputs never depend on which worker runs it, how many
//! workers there are, or whether the run was resumed.
//!
//! # Scheme
//! * **Experiment seed** = `mix(mix(mix(run_seed) ^ iteration) ^ experiment)` with
//!   splitmix64's finalizer as `mix`. It does not depend on the candidate: every
//!   candidate of one iteration meets the same noise in experiment `e` (common random
//!   numbers), so within an iteration candidates are compared on equal terms and a
//!   difference in score comes from the skill, not the draw. Different iterations and
//!   experiments get unrelated seeds.
//! * **Trial id** = `iteration << 40 | candidate << 20 | experiment` (up to 2^24
//!   iterations, 2^20 candidates per iteration and 2^20 experiments): unique within a
//!   run and readable in logs.
//! * **Motion re-runs** (the original skill and each new best, recorded for MCAP) use
//!   experiment 0's seed of the iteration that found them (iteration 0 for the original),
//!   so the recorded motion is one of the very trials that were scored.

/// The workspace's one mixer (splitmix64's finalizer), from the lowest crate that needs it.
pub use skillopt_net::mix64;

/// Seed of experiment `experiment` in iteration `iteration` (shared by its candidates).
pub fn experiment_seed(run_seed: u64, iteration: u64, experiment: u32) -> u64 {
    mix64(mix64(mix64(run_seed) ^ iteration) ^ u64::from(experiment))
}

pub const MAX_CANDIDATES_PER_ITERATION: usize = 1 << 20;
pub const MAX_EXPERIMENTS: usize = 1 << 20;

/// Most iterations whose trial ids stay unique (24 bits).
pub const MAX_ITERATIONS: u64 = 1 << 24;

/// Unique id of one trial of a run, or an error naming the part out of range (ids of
/// out-of-range parts would collide, and the driver matches outcomes by id).
pub fn trial_id(iteration: u64, candidate: usize, experiment: u32) -> Result<u64, String> {
    if iteration >= MAX_ITERATIONS {
        return Err(format!(
            "iteration {iteration}: trial ids are unique for at most {MAX_ITERATIONS} iterations"
        ));
    }
    if candidate >= MAX_CANDIDATES_PER_ITERATION {
        return Err(format!(
            "{} candidates in one iteration: trial ids are unique for at most {MAX_CANDIDATES_PER_ITERATION}",
            candidate + 1
        ));
    }
    if experiment as usize >= MAX_EXPERIMENTS {
        return Err(format!(
            "{} experiments per candidate: trial ids are unique for at most {MAX_EXPERIMENTS}",
            u64::from(experiment) + 1
        ));
    }
    Ok((iteration << 40) | ((candidate as u64) << 20) | u64::from(experiment))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_shared_within_an_iteration_and_differ_across() {
        let a = experiment_seed(7, 3, 0);
        assert_eq!(a, experiment_seed(7, 3, 0));
        assert_ne!(a, experiment_seed(7, 3, 1));
        assert_ne!(a, experiment_seed(7, 4, 0));
        assert_ne!(a, experiment_seed(8, 3, 0));
        // iteration and experiment are not interchangeable
        assert_ne!(experiment_seed(7, 1, 2), experiment_seed(7, 2, 1));
    }

    #[test]
    fn trial_ids_are_unique_and_decodable() {
        let mut seen = std::collections::HashSet::new();
        for it in 0..20u64 {
            for c in 0..6 {
                for e in 0..14u32 {
                    let id = trial_id(it, c, e).unwrap();
                    assert!(seen.insert(id));
                    assert_eq!(id >> 40, it);
                    assert_eq!(((id >> 20) & 0xfffff) as usize, c);
                    assert_eq!((id & 0xfffff) as u32, e);
                }
            }
        }
        // Out of range would collide with another trial's id: an error, in release too.
        assert!(trial_id(MAX_ITERATIONS, 0, 0).is_err());
        let e = trial_id(0, MAX_CANDIDATES_PER_ITERATION, 0).unwrap_err();
        assert!(e.contains("candidates in one iteration"), "{e}");
        assert!(trial_id(0, 0, MAX_EXPERIMENTS as u32).is_err());
        assert!(trial_id(MAX_ITERATIONS - 1, MAX_CANDIDATES_PER_ITERATION - 1, 0).is_ok());
    }
}
