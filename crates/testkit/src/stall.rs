//! A worker that heartbeats but never finishes a trial: [`StallingExecutor`] holds every
//! trial it is given until released (or a bound passes), for tests of trial timeouts.

use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};

/// Holds each trial until [`StallingExecutor::release`] (at most `bound`, so a test that
/// fails cannot hang its process), then fails it. Counts the trials it was given.
#[derive(Clone)]
pub struct StallingExecutor {
    state: Arc<(Mutex<(bool, u64)>, Condvar)>,
    bound: Duration,
}

impl StallingExecutor {
    pub fn new(bound: Duration) -> Self {
        Self {
            state: Arc::new((Mutex::new((false, 0)), Condvar::new())),
            bound,
        }
    }

    /// Lets every held trial (and any later one) return at once.
    pub fn release(&self) {
        let (lock, cv) = &*self.state;
        lock.lock().unwrap_or_else(|p| p.into_inner()).0 = true;
        cv.notify_all();
    }

    /// Trials this executor was given.
    pub fn trials_taken(&self) -> u64 {
        self.state.0.lock().unwrap_or_else(|p| p.into_inner()).1
    }
}

impl TrialExecutor for StallingExecutor {
    fn run(&self, _job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let (lock, cv) = &*self.state;
        let deadline = Instant::now() + self.bound;
        let mut g = lock.lock().unwrap_or_else(|p| p.into_inner());
        g.1 += 1;
        while !g.0 {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            g = cv
                .wait_timeout(g, left)
                .unwrap_or_else(|p| p.into_inner())
                .0;
        }
        TrialOutcome::failure(trial.trial_id, "stalled (test executor)")
    }
}
