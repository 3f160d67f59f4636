//! The coordinator/worker network (issue 5, thesis 5.5 and 5.7).
//!
//! An optimization server (`Coordinator`) hands out trials — one candidate skill, one
//! experiment, one seed — to workers that pull them when they have a free slot, run
//! them with a [`TrialExecutor`] and send back the thesis's experiment-data line.
//! The skill travels as its space-delimited wire string (thesis 5.5.2) and the
//! result as `time fall xdist ydist direction bdistx bdisty` (thesis 5.7), wrapped
//! in length-prefixed JSON frames after an HMAC challenge on a shared token.
//! See docs/distributed.md for the protocol and the security model.

pub mod auth;
pub mod coordinator;
pub mod frame;
pub mod local;
pub mod proto;
pub mod throughput;
pub mod worker;

pub use auth::Token;
pub use coordinator::{Coordinator, CoordinatorOptions, CoordinatorStats};
pub use frame::{DEFAULT_MAX_FRAME_BYTES, FrameError};
pub use local::{LocalWorkers, spawn_local_workers};
pub use proto::PROTOCOL_VERSION;
pub use worker::{WorkerError, WorkerOptions, run_worker, run_worker_blocking, run_worker_with};

use serde::{Deserialize, Serialize};

/// splitmix64's finalizer: the workspace's one seed/hash mixer (seeds, test executors): a cheap bijective mixer with good avalanche.
pub fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// What every trial of one run shares; sent once per connection (and again only if
/// the coordinator's job changes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobSpec {
    /// Opaque id of the run (e.g. the run directory's name), for logs.
    pub job_id: String,
    /// The base behaviour's XML text; each trial's wire string overrides its values.
    pub behavior_xml: String,
    /// Nao type 0-4.
    pub robot_type: u8,
    /// Scenario (experiment preparation) name, e.g. "rotate".
    pub scenario: String,
    #[serde(default)]
    pub options: JobOptions,
    /// Anything newer modules need before the protocol grows a field for it.
    #[serde(default)]
    pub extension: serde_json::Value,
}

/// Trial options that the coordinator decides for every worker alike.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JobOptions {
    /// Upper bound on simulated time per experiment, s (None: the scenario's default).
    #[serde(default)]
    pub max_sim_time_s: Option<f64>,
    /// Waiting time after the skill before measuring, s (thesis 5.7 step 6).
    #[serde(default)]
    pub wait_after_s: Option<f64>,
}

/// One experiment of one candidate: a pure function of (job, this spec).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct TrialSpec {
    pub trial_id: u64,
    pub candidate: u64,
    pub experiment: u32,
    pub seed: u64,
    /// The candidate skill as its thesis 5.5.2 wire string.
    pub skill_wire: String,
}

/// What a worker sends back for one trial.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TrialOutcome {
    pub trial_id: u64,
    /// `skillopt_skills::ExperimentData::to_line` (thesis 5.7).
    pub data_line: String,
    /// Why the trial could not produce real data (panic, diverged sim, ...); such a
    /// trial scores as the thesis's timeout.
    pub failed: Option<String>,
}

impl TrialOutcome {
    /// A failed outcome with an empty data line.
    pub fn failure(trial_id: u64, why: impl Into<String>) -> Self {
        Self {
            trial_id,
            data_line: String::new(),
            failed: Some(why.into()),
        }
    }
}

/// Runs one trial, blocking. Workers call it on tokio's blocking pool, at most
/// `threads` at once. It must be a pure function of its inputs (ARCHITECTURE.md):
/// that is what makes results independent of which worker ran them. A panic is
/// caught and reported as a failed trial.
pub trait TrialExecutor: Send + Sync + 'static {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome;
}

impl<F> TrialExecutor for F
where
    F: Fn(&JobSpec, &TrialSpec) -> TrialOutcome + Send + Sync + 'static,
{
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        self(job, trial)
    }
}

/// Runs `executor` with the panic caught: a panicking trial becomes a failed outcome.
/// The returned outcome always carries `trial.trial_id`.
pub fn run_trial_caught(
    executor: &dyn TrialExecutor,
    job: &JobSpec,
    trial: &TrialSpec,
) -> TrialOutcome {
    let result =
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| executor.run(job, trial)));
    let mut outcome = match result {
        Ok(outcome) => outcome,
        Err(payload) => {
            let msg = panic_message(&*payload);
            TrialOutcome::failure(trial.trial_id, format!("trial panicked: {msg}"))
        }
    };
    outcome.trial_id = trial.trial_id;
    outcome
}

/// The text of a caught panic's payload (`panic!` with a literal or a formatted message).
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}
