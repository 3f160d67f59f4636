//! The real [`TrialExecutor`]: decodes a trial's wire string against the job's base
//! behaviour and runs it on the simulator.
//!
//! Each worker thread keeps its own [`TrialRunner`] (worlds are not shared between threads),
//! and every process caches the parsed base behaviour per job, so a trial costs one world
//! reset, not a model or XML parse.

use super::physics::{
    SERVER_VARIANT, job_physics, parse_t1_variant, parse_variant, variant_of_experiment,
};
use super::t1::{T1PreparedCache, T1TrialRunner};
use super::{PreparedCache, Robot, Scenario, ScenarioSpec, TrialInput, TrialRunner};
use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};
use skillopt_skills::{Behavior, ExperimentData, LoadOptions, wire};
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Job extension keys understood by [`SimExecutor`] (inside `JobSpec::extension`).
pub const EXT_NOISE: &str = "noise";
/// The robot (`"nao"` or `"t1"`; absent: the Nao, of `JobSpec::robot_type`).
pub const EXT_ROBOT: &str = "robot";

/// Runs trials on the simulator.
#[derive(Default)]
pub struct SimExecutor {
    bases: Mutex<HashMap<String, Arc<Behavior>>>,
    /// One prepared-state cache per (robot type, noise, physics variant), shared by this
    /// executor's thread-local runners: the threads play each seed's fall once between them.
    prepared: Mutex<HashMap<RunnerKey, PreparedCache>>,
    /// The T1's, per noise setting.
    t1_prepared: Mutex<HashMap<(bool, Option<String>), T1PreparedCache>>,
}

/// What a Nao runner is built for: robot type, noise, physics variant text (None: default).
type RunnerKey = (u8, bool, Option<String>);

thread_local! {
    static RUNNERS: RefCell<HashMap<RunnerKey, TrialRunner>> = RefCell::new(HashMap::new());
    static T1_RUNNERS: RefCell<HashMap<(bool, Option<String>), T1TrialRunner>> =
        RefCell::new(HashMap::new());
}

/// The robot a job asks for ([`EXT_ROBOT`]; the Nao when absent).
pub fn job_robot(job: &JobSpec) -> Result<Robot, String> {
    match job.extension.get(EXT_ROBOT) {
        None => Ok(Robot::Nao),
        Some(v) => v
            .as_str()
            .ok_or_else(|| format!("job extension `{EXT_ROBOT}`: expected a string, found {v}"))?
            .parse(),
    }
}

impl SimExecutor {
    pub fn new() -> Self {
        Self::default()
    }

    fn base(&self, job: &JobSpec) -> Result<Arc<Behavior>, String> {
        // Keyed by the whole XML text: two jobs with one id but different skills must not
        // share a base.
        let key = format!("{}\u{0}{}", job.job_id, job.behavior_xml);
        let mut bases = self.bases.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(b) = bases.get(&key) {
            return Ok(b.clone());
        }
        // XML from the network: a ParamBehavior's `directory` must not make this worker
        // read its own local files.
        let from_network = LoadOptions {
            param_directories: false,
            ..LoadOptions::default()
        };
        let b = Behavior::from_str_with(
            &job.behavior_xml,
            &format!("job {} behaviour", job.job_id),
            &from_network,
        )
        .map_err(|e| e.to_string())?;
        let b = Arc::new(b);
        if bases.len() >= 16 {
            // A long-lived worker sees few jobs; forget old ones rather than grow forever.
            bases.clear();
        }
        bases.insert(key, b.clone());
        Ok(b)
    }
}

/// Whether a job asks for noise (on unless `extension.noise == false`).
pub fn job_noise(job: &JobSpec) -> bool {
    job.extension
        .get(EXT_NOISE)
        .and_then(|v| v.as_bool())
        .unwrap_or(true)
}

/// The scenario of a job with the job's options applied (`max_sim_time_s` bounds the skill's
/// run, `wait_after_s` replaces the scenario's wait).
pub fn job_spec(job: &JobSpec) -> Result<ScenarioSpec, String> {
    let scenario: Scenario = job.scenario.parse().map_err(|e| format!("{e}"))?;
    let mut spec = scenario.spec();
    if let Some(t) = job.options.max_sim_time_s {
        spec.run_timeout_s = t;
    }
    if let Some(w) = job.options.wait_after_s {
        spec.wait_after_s = w;
    }
    Ok(spec)
}

/// A trial decoded against its job: what a simulator or a server plays.
pub struct DecodedTrial {
    pub behavior: Behavior,
    pub spec: ScenarioSpec,
    /// The job's noise setting ([`job_noise`]).
    pub noise: bool,
    pub robot: Robot,
    /// The Nao's type, 0-4 (`JobSpec::robot_type`).
    pub robot_type: u8,
    /// The experiment's physics variant ([`variant_of_experiment`]; None: the default).
    pub variant: Option<String>,
}

/// A failed outcome that carries the thesis's timeout data, so that it scores as one even
/// where the caller reads only the data line.
pub fn failed_outcome(trial_id: u64, why: impl Into<String>) -> TrialOutcome {
    TrialOutcome {
        trial_id,
        data_line: ExperimentData::failed().to_line(),
        failed: Some(why.into()),
    }
}

impl SimExecutor {
    /// Decodes `trial` against `job`: the candidate behaviour (the job's base with the wire
    /// string's values), the scenario with the job's options, noise, robot and the
    /// experiment's physics variant; the error says what is wrong.
    pub fn decode(&self, job: &JobSpec, trial: &TrialSpec) -> Result<DecodedTrial, String> {
        let base = self.base(job)?;
        let spec = job_spec(job)?;
        let behavior =
            wire::decode(&base, &trial.skill_wire).map_err(|e| format!("wire string: {e}"))?;
        let noise = job_noise(job);
        let robot = job_robot(job)?;
        if Robot::of(&behavior) != robot {
            return Err(format!(
                "the job's robot is the {robot}, but its behaviour `{}` is written for the {}",
                behavior.name,
                Robot::of(&behavior)
            ));
        }
        let variants = job_physics(job)?;
        let variant = variant_of_experiment(&variants, trial.experiment).map(str::to_string);
        Ok(DecodedTrial {
            behavior,
            spec,
            noise,
            robot,
            robot_type: job.robot_type,
            variant,
        })
    }
}

impl TrialExecutor for SimExecutor {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        match self.decode(job, trial) {
            Ok(d) => self.run_decoded(trial, d),
            Err(e) => failed_outcome(trial.trial_id, e),
        }
    }
}

impl SimExecutor {
    /// Plays a trial [`SimExecutor::decode`] decoded (a router that looked at the variant
    /// first decodes only once).
    pub fn run_decoded(&self, trial: &TrialSpec, d: DecodedTrial) -> TrialOutcome {
        let fail = |why: String| failed_outcome(trial.trial_id, why);
        let DecodedTrial {
            behavior,
            spec,
            noise,
            robot,
            robot_type,
            variant,
        } = d;
        if variant.as_deref() == Some(SERVER_VARIANT) {
            return fail(format!(
                "experiment {} plays on the official server (physics variant `{SERVER_VARIANT}`), and this worker runs skillopt's simulator only: run the optimization with `skillopt optimize --servers N` (local RCSSServerMJ servers for the T1, SimSpark for the Nao), or drop `{SERVER_VARIANT}` from `[robust] physics`",
                trial.experiment
            ));
        }
        if robot == Robot::T1 {
            return T1_RUNNERS.with(|cell| {
                let mut runners = cell.borrow_mut();
                let key = (noise, variant);
                let runner = match runners.entry(key.clone()) {
                    std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
                    std::collections::hash_map::Entry::Vacant(e) => {
                        let physics = match key.1.as_deref().map(parse_t1_variant).transpose() {
                            Ok(p) => p.unwrap_or_default(),
                            Err(err) => return fail(err),
                        };
                        let cache = self
                            .t1_prepared
                            .lock()
                            .unwrap_or_else(|p| p.into_inner())
                            .entry(key.clone())
                            .or_default()
                            .clone();
                        let config = skillopt_sim::T1Config {
                            physics,
                            ..Default::default()
                        };
                        match T1TrialRunner::with_prepared_cache(noise, config, cache) {
                            Ok(r) => e.insert(r),
                            Err(err) => return fail(err.to_string()),
                        }
                    }
                };
                let report = runner.run(&TrialInput {
                    behavior: &behavior,
                    spec,
                    seed: trial.seed,
                    prepare: None,
                });
                TrialOutcome {
                    trial_id: trial.trial_id,
                    data_line: report.data.to_line(),
                    failed: report.failed,
                }
            });
        }
        RUNNERS.with(|cell| {
            let mut runners = cell.borrow_mut();
            let key = (robot_type, noise, variant);
            let runner = match runners.entry(key.clone()) {
                std::collections::hash_map::Entry::Occupied(e) => e.into_mut(),
                std::collections::hash_map::Entry::Vacant(e) => {
                    let cache = self
                        .prepared
                        .lock()
                        .unwrap_or_else(|p| p.into_inner())
                        .entry(key.clone())
                        .or_default()
                        .clone();
                    let physics = match key.2.as_deref().map(parse_variant).transpose() {
                        Ok(p) => p.unwrap_or_default(),
                        Err(err) => return fail(err),
                    };
                    match TrialRunner::with_physics(robot_type, noise, physics) {
                        Ok(mut r) => {
                            r.prepared = cache;
                            e.insert(r)
                        }
                        Err(err) => return fail(err.to_string()),
                    }
                }
            };
            let report = runner.run(&TrialInput {
                behavior: &behavior,
                spec,
                seed: trial.seed,
                prepare: None,
            });
            TrialOutcome {
                trial_id: trial.trial_id,
                data_line: report.data.to_line(),
                failed: report.failed,
            }
        })
    }
}
