//! A deterministic stand-in for the simulator, for fast tests of the driver and the CLI
//! (`skillopt optimize --test-executor math[:MS]`): a trial's "get-up time" is a smooth
//! function of the candidate's numbers plus seeded noise, so optimizers make progress
//! and every result is a pure function of (wire string, seed).

use std::time::Duration;

use skillopt_skills::ExperimentData;

use skillopt_net::mix64;
use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};

/// `time_s = 1 + 1e-4 * mean(v_i^2) + noise * u(seed)` with `u` uniform in [0, 1) from
/// the seed; never falls. Optionally sleeps `delay` per trial (so a test can stop a run
/// in the middle) and fails trials whose seed's low bits hit `fail_one_in`.
#[derive(Debug, Clone)]
pub struct MathExecutor {
    pub noise: f64,
    pub delay: Duration,
    /// Fail (as a crashed trial would) about one trial in this many; 0: never.
    pub fail_one_in: u64,
}

impl Default for MathExecutor {
    fn default() -> Self {
        Self {
            noise: 0.05,
            delay: Duration::ZERO,
            fail_one_in: 0,
        }
    }
}

impl MathExecutor {
    pub fn with_delay(delay: Duration) -> Self {
        Self {
            delay,
            ..Self::default()
        }
    }

    /// The experiment data of one trial (without the delay).
    pub fn data(&self, wire: &str, seed: u64) -> Result<ExperimentData, String> {
        let mut n = 0usize;
        let mut sum = 0.0;
        for tok in wire.split_whitespace() {
            let v: f64 = tok
                .parse()
                .map_err(|_| format!("wire value {tok:?} is not a number"))?;
            sum += v * v;
            n += 1;
        }
        let u = (mix64(seed) >> 11) as f64 / (1u64 << 53) as f64;
        let mut d = ExperimentData::failed();
        d.fall = false;
        d.time_s = 1.0 + 1e-4 * sum / n.max(1) as f64 + self.noise * u;
        Ok(d)
    }
}

impl TrialExecutor for MathExecutor {
    fn run(&self, _job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        if !self.delay.is_zero() {
            std::thread::sleep(self.delay);
        }
        if self.fail_one_in > 0
            && mix64(trial.seed ^ trial.candidate).is_multiple_of(self.fail_one_in)
        {
            return TrialOutcome::failure(trial.trial_id, "math executor: injected failure");
        }
        match self.data(&trial.skill_wire, trial.seed) {
            Ok(d) => TrialOutcome {
                trial_id: trial.trial_id,
                data_line: d.to_line(),
                failed: None,
            },
            Err(e) => TrialOutcome::failure(trial.trial_id, e),
        }
    }
}
