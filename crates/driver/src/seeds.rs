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
//! * **Confirmation experiments** (robust scoring, issue 14): the `k`-th fresh experiment
//!   of a candidate that would become the new best is experiment `num_exp + k` of its
//!   iteration ([`confirm_experiment`]), seed and trial id as above. Training only ever draws
//!   experiments `0..num_exp`, and for one iteration the seed is a bijection of the
//!   experiment number (xor, then the bijective mixer), so a confirmation seed is never one
//!   of its iteration's training seeds; against other iterations' seeds and the validation
//!   range (2^40 + i) it is a 64-bit hash (`skillopt experiments` checks the validation
//!   range against training and confirmation seeds alike).
//! * **Motion re-runs** (the original skill and each new best, recorded for MCAP) use
//!   experiment 0's seed of the iteration that found them (iteration 0 for the original),
//!   so the recorded motion is one of the very trials that were scored.

/// The workspace's one mixer (splitmix64's finalizer), from the lowest crate that needs it.
pub use skillopt_net::mix64;

/// Seed of experiment `experiment` in iteration `iteration` (shared by its candidates).
pub fn experiment_seed(run_seed: u64, iteration: u64, experiment: u32) -> u64 {
    mix64(mix64(mix64(run_seed) ^ iteration) ^ u64::from(experiment))
}

/// The experiment number of confirmation experiment `k` of a run with `num_exp` training
/// experiments per candidate (see the module docs), or an error when it would be out of the
/// trial ids' range.
pub fn confirm_experiment(num_exp: usize, k: usize) -> Result<u32, String> {
    let e = num_exp.saturating_add(k);
    if e >= MAX_EXPERIMENTS {
        return Err(format!(
            "{num_exp} experiments + {} confirmation experiments per candidate: trial ids are unique for at most {MAX_EXPERIMENTS}",
            k + 1
        ));
    }
    Ok(e as u32)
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
    fn confirmation_seeds_are_none_of_the_training_or_validation_seeds() {
        // A thesis-scale GetUpBack run: 501 iterations, 14 training experiments, 14
        // confirmation ones; the campaign's validation range is 2^40 .. 2^40 + 100.
        let (iterations, num_exp, confirm) = (501u64, 14usize, 14usize);
        let training: std::collections::HashSet<u64> = (0..iterations)
            .flat_map(|it| (0..num_exp as u32).map(move |e| experiment_seed(1, it, e)))
            .collect();
        let mut confirmation = std::collections::HashSet::new();
        for it in 0..iterations {
            for k in 0..confirm {
                let e = confirm_experiment(num_exp, k).unwrap();
                assert!(e as usize >= num_exp);
                let s = experiment_seed(1, it, e);
                assert!(!training.contains(&s), "iteration {it}, k {k}");
                assert!(!(1u64 << 40..(1u64 << 40) + 100).contains(&s));
                assert!(
                    confirmation.insert(s),
                    "iteration {it}, k {k} repeats a seed"
                );
                // ... and its trial id is no training trial's id.
                assert!(trial_id(it, 0, e).unwrap() & 0xfffff >= num_exp as u64);
            }
        }
        assert_eq!(confirmation.len(), iterations as usize * confirm);
        // Deterministic, and out of range is an error, not a wrapped id.
        assert_eq!(confirm_experiment(14, 3), Ok(17));
        let e = confirm_experiment(MAX_EXPERIMENTS - 2, 2).unwrap_err();
        assert!(e.contains("confirmation experiments"), "{e}");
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
