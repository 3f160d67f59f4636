//! The optimization driver behind `skillopt optimize` (issue 5): the optimizer's
//! ask/tell loop, with every candidate's experiments run as trials on the coordinator's
//! workers, a checkpoint after every iteration, and the run directory's outputs.
//!
//! One iteration: `ask` -> for each candidate and each of `num_exp` experiments a
//! [`TrialSpec`] (id and seed from [`seeds`]) -> [`Coordinator::evaluate`] -> each data
//! line parsed (a failed trial or a bad line scores as [`ExperimentData::failed`]) ->
//! the objective's score per candidate (mean cost without the worst) -> `tell` -> the
//! iteration's record (best and mean score, the main measure) -> journal, MCAP,
//! checkpoint.
//!
//! Determinism: a trial's inputs are a function of (run seed, iteration, candidate,
//! experiment) and the coordinator returns outcomes in input order, so the same setup
//! gives the same candidates, scores and best skill whatever the number of workers, which
//! worker ran which trial, and whether the run was interrupted and resumed.
//!
//! Run directory (see [`RunDir`]): `checkpoint.json`, `journal.jsonl`, `results.json`,
//! `best-<skill>.xml`, `score.{png,svg}`, `measure.{png,svg}`, `trials.mcap`.

pub mod codec;
pub mod cpu;
pub mod motion;
pub mod problem;
pub mod seeds;
pub mod session;
pub mod store;

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use serde_json::json;
use skillopt_optimizer::config::{Config, ConfigError};
use skillopt_optimizer::decision::round_score;
use skillopt_optimizer::{Algorithm, AlgorithmName, AlgorithmState, Objective};
use skillopt_skills::{Behavior, ExperimentData};
use skillopt_trial::Scenario;
use tokio::sync::watch;
use tokio::task::JoinHandle;

use skillopt_net::{Coordinator, JobSpec, TrialOutcome, TrialSpec};
use skillopt_output::{self as output, IterationRecord, McapLog, OutputError, RunResults};

pub use codec::{AllValues, SkillCodec};
pub use motion::{MotionRecorder, RecordedMotion};
pub use store::{BestSoFar, Checkpoint, Journal, JournalEntry};

use store::{JournalCandidate, JournalTrial};

/// File names inside a run directory.
pub struct RunDir;

impl RunDir {
    pub const CHECKPOINT: &'static str = store::CHECKPOINT_FILE;
    pub const JOURNAL: &'static str = store::JOURNAL_FILE;
    pub const RESULTS: &'static str = "results.json";
    pub const MCAP: &'static str = "trials.mcap";

    /// `best-<skill file stem>.xml`.
    pub fn best_skill_file(behavior_file: &str) -> String {
        let stem = Path::new(behavior_file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "skill".into());
        format!("best-{stem}.xml")
    }
}

#[derive(Debug, thiserror::Error)]
pub enum DriverError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("{file}: {message}")]
    Behavior { file: String, message: String },
    #[error("{}: {err}", path.display())]
    Io { path: PathBuf, err: std::io::Error },
    #[error("{}: {message}", path.display())]
    Checkpoint { path: PathBuf, message: String },
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error("{0}")]
    Invalid(String),
}

/// Where the base behaviour comes from.
#[derive(Debug, Clone)]
pub enum BehaviorSource {
    /// The config's `behavior` path (relative to the config file).
    FromConfig,
    /// Given text (e.g. the embedded demonstration's skill), named for errors.
    Text { name: String, xml: String },
}

/// Everything that determines a run's result; stored in its checkpoint so that a resume
/// does not depend on files that may have changed since.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSetup {
    /// Short name (the config file's stem): run directory prefix and plot title.
    pub name: String,
    pub config_file: String,
    pub config_text: String,
    /// `--algorithm`, replacing the config's.
    pub algorithm: Option<AlgorithmName>,
    /// `--iterations`, replacing the config's `n_max`.
    pub iterations: Option<u64>,
    /// Replaces the GA's `final_hc_iterations` (the campaign sizes the GA's final hill
    /// climbing to its trial budget); ignored by the other algorithms.
    #[serde(default)]
    pub ga_final_hc_iterations: Option<u64>,
    /// `--confirm-experiments`, replacing the config's `[robust] confirm_experiments`
    /// (0 turns robust scoring off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confirm_experiments: Option<usize>,
    /// `--max-trials`: the run ends (finished, as at `n_max`) after the first iteration that
    /// brings its trials, confirmation trials included, to at least this many. Runs with
    /// and without robust scoring are compared at equal trial budgets this way.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_trials: Option<u64>,
    /// The run seed (`--seed`, else the config's `seed`).
    pub seed: u64,
    pub behavior_file: String,
    /// The base behaviour as self-contained XML in its dialect (what workers decode the
    /// candidates' wire strings against).
    pub behavior_xml: String,
    /// What every trial runs (from the objective and the skill file's name).
    pub scenario: Scenario,
    pub robot_type: u8,
    /// The robot: the T1 for a T1-dialect behaviour, else the Nao (of `robot_type`). Not
    /// written for the Nao, so a Nao run's checkpoint is as before.
    #[serde(default, skip_serializing_if = "is_nao")]
    pub robot: skillopt_trial::Robot,
    /// SimSpark-like noise in the trials (seeded per trial).
    pub noise: bool,
}

fn is_nao(r: &skillopt_trial::Robot) -> bool {
    *r == skillopt_trial::Robot::Nao
}

impl RunSetup {
    /// Validates `config_text` (`file` names it in errors; relative behaviour paths are
    /// relative to it) and loads the base behaviour.
    pub fn new(
        config_text: &str,
        config_file: &str,
        behavior: BehaviorSource,
        seed: Option<u64>,
        algorithm: Option<&str>,
        iterations: Option<u64>,
    ) -> Result<RunSetup, DriverError> {
        let algorithm: Option<AlgorithmName> = algorithm
            .map(|a| {
                a.parse()
                    .map_err(|e| DriverError::Invalid(format!("--algorithm: {e}")))
            })
            .transpose()?;
        if iterations == Some(0) {
            return Err(DriverError::Invalid(
                "--iterations 0: expected at least 1 iteration".into(),
            ));
        }
        let config =
            Config::parse_with_algorithm(config_text, config_file, algorithm.map(|a| a.as_str()))?;
        let (behavior_file, loaded) = match behavior {
            BehaviorSource::FromConfig => {
                let path = config.behavior_path(Path::new(config_file));
                let file = path.display().to_string();
                let b = Behavior::load(&path).map_err(|e| DriverError::Behavior {
                    file: format!(
                        "{config_file}:{}:{}: behavior = {:?}",
                        config.behavior.line, config.behavior.column, config.behavior.value
                    ),
                    message: e.to_string(),
                })?;
                (file, b)
            }
            BehaviorSource::Text { name, xml } => {
                let b = Behavior::from_str(&xml, &name).map_err(|e| DriverError::Behavior {
                    file: name.clone(),
                    message: e.to_string(),
                })?;
                (name, b)
            }
        };
        let behavior_xml = loaded.to_xml();
        let name = Path::new(config_file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "run".into());
        let setup = RunSetup {
            name,
            config_file: config_file.to_string(),
            config_text: config_text.to_string(),
            algorithm,
            iterations,
            ga_final_hc_iterations: None,
            confirm_experiments: None,
            max_trials: None,
            seed: seed.unwrap_or(config.run.seed),
            scenario: problem::scenario_for(&config.objective, &behavior_file),
            behavior_file,
            behavior_xml,
            robot_type: 0,
            robot: skillopt_trial::Robot::of(&loaded),
            noise: true,
        };
        // Prove now that the stored form reproduces the run (also checks the writer).
        setup.prepare()?;
        Ok(setup)
    }

    /// The config with every override of this setup applied (algorithm, seed,
    /// iterations, the GA's final hill climbing).
    pub fn config(&self) -> Result<Config, DriverError> {
        let mut config = Config::parse_with_algorithm(
            &self.config_text,
            &self.config_file,
            self.algorithm.map(|a| a.as_str()),
        )?;
        config.run.seed = self.seed;
        if let Some(n) = self.iterations {
            config.run.n_max = Some(n);
        }
        if let Some(k) = self.confirm_experiments {
            config.robust.confirm_experiments = k;
        }
        if let (Some(k), skillopt_optimizer::AlgorithmSpec::Ga(p)) =
            (self.ga_final_hc_iterations, &mut config.algorithm)
        {
            p.final_hc_iterations = k;
        }
        Ok(config)
    }

    /// The config with the overrides applied, and the base behaviour parsed from
    /// `behavior_xml`.
    fn prepare(&self) -> Result<(Config, Behavior), DriverError> {
        let config = self.config()?;
        if config.num_exp == 0 {
            return Err(DriverError::Invalid(format!(
                "{}: num_exp must be at least 1",
                self.config_file
            )));
        }
        let base = Behavior::from_str(&self.behavior_xml, &self.behavior_file).map_err(|e| {
            DriverError::Behavior {
                file: self.behavior_file.clone(),
                message: format!("the skill does not survive being written as XML: {e}"),
            }
        })?;
        Ok((config, base))
    }

    /// The job every trial of this run shares.
    pub fn job(&self) -> JobSpec {
        JobSpec {
            job_id: self.name.clone(),
            behavior_xml: self.behavior_xml.clone(),
            robot_type: self.robot_type,
            scenario: self.scenario.to_string(),
            options: Default::default(),
            extension: {
                let mut ext = serde_json::Map::new();
                ext.insert(EXT_NOISE.into(), self.noise.into());
                if self.robot != skillopt_trial::Robot::Nao {
                    ext.insert(
                        skillopt_trial::executor::EXT_ROBOT.into(),
                        self.robot.name().into(),
                    );
                }
                // Physics-robust scoring: only when the config asks for it, so the job of
                // every other run (and what its workers see) is as before. The config was
                // checked when the setup was made (`prepare`), so it parses here.
                let physics = self.config().map(|c| c.robust.physics).unwrap_or_default();
                if !physics.is_empty() {
                    ext.insert(skillopt_trial::physics::EXT_PHYSICS.into(), physics.into());
                }
                serde_json::Value::Object(ext)
            },
        }
    }
}

/// `JobSpec::extension` key of the trial noise switch: the trial executor's own constant.
pub use skillopt_trial::executor::EXT_NOISE;

/// The least default trial timeout, s (a scenario of a few simulated seconds still gets
/// this much wall time).
pub const MIN_TRIAL_TIMEOUT_S: f64 = 30.0;
/// Default trial timeout per simulated second of the scenario's longest trial, wall s:
/// the simulator runs about 100 times faster than real time on one idle core
/// (docs/performance.md), so a trial only times out if it runs 100 times slower than that.
pub const TRIAL_TIMEOUT_PER_SIM_S: f64 = 1.0;

/// The trial timeout a run uses unless told otherwise (`CoordinatorOptions::trial_timeout`):
/// `max(MIN_TRIAL_TIMEOUT_S, TRIAL_TIMEOUT_PER_SIM_S x ScenarioSpec::longest_sim_s)`, e.g.
/// 45 s for getup-back (20 s fall + 3 s settle + 20 s skill + 2 s wait). A worker that
/// keeps sending heartbeats but holds a trial longer than this has it given to another
/// worker too (the first result wins), so a hung trial cannot stall the run.
pub fn default_trial_timeout(scenario: Scenario) -> Duration {
    let s = (TRIAL_TIMEOUT_PER_SIM_S * scenario.spec().longest_sim_s()).max(MIN_TRIAL_TIMEOUT_S);
    Duration::from_secs_f64(s)
}

/// Builds the decision-vector mapping for a config and base behaviour. The same
/// function must be used for a run and its resumes.
pub type CodecFactory =
    fn(&RunSetup, &Config, &Behavior) -> Result<Box<dyn SkillCodec>, DriverError>;

/// The default mapping: the optimizer's `DecisionSpace` (the config's selection,
/// equalities, symmetries; bounds from the robot type's joint limits).
pub fn default_codec(
    setup: &RunSetup,
    config: &Config,
    base: &Behavior,
) -> Result<Box<dyn SkillCodec>, DriverError> {
    let limits = match setup.robot {
        skillopt_trial::Robot::T1 => skillopt_skills::t1::t1_joint_limits(),
        skillopt_trial::Robot::Nao => {
            codec::joint_limits(setup.robot_type).map_err(DriverError::Invalid)?
        }
    };
    let space = skillopt_optimizer::DecisionSpace::new(base, config, &limits)?;
    for note in &space.notes {
        tracing::info!("decision space: {note}");
    }
    Ok(Box::new(codec::Decision::new(base.clone(), space)))
}

/// Every decision value of the skill free ([`AllValues`]), ignoring the config's
/// selection: for tests and skills without a selection.
pub fn all_values_codec(
    _setup: &RunSetup,
    config: &Config,
    base: &Behavior,
) -> Result<Box<dyn SkillCodec>, DriverError> {
    Ok(Box::new(AllValues::new(base.clone(), config.change)))
}

/// What an observer (progress display, tests) hears.
#[derive(Debug, Clone)]
pub struct IterationEvent {
    pub record: IterationRecord,
    /// Iterations completed, including those of earlier sessions.
    pub iterations_done: u64,
    /// Trials run by this session.
    pub session_trials: u64,
    pub best: Option<BestSoFar>,
}

pub trait Observer: Send {
    /// After every completed (and checkpointed) iteration.
    fn on_iteration(&mut self, _event: &IterationEvent) {}
    /// A line for the log (new best, outputs written, ...).
    fn message(&mut self, _text: &str) {}
}

/// An observer that ignores everything.
pub struct Silent;
impl Observer for Silent {}

/// How one session runs.
pub struct DriveOptions {
    /// Set to true to stop (Ctrl-C): the iteration in flight is abandoned, the last
    /// checkpoint stays, the outputs are written for the completed iterations.
    pub stop: watch::Receiver<bool>,
    /// Stop as if asked once this many iterations are complete (tests, `--iterations`
    /// of a session).
    pub stop_at_iteration: Option<u64>,
    /// Re-runs the original and each new best with motion recording for `trials.mcap`.
    pub motion: Option<std::sync::Arc<dyn MotionRecorder>>,
    /// Rewrite plots and results.json at most this often during the run.
    pub report_interval: Duration,
}

impl DriveOptions {
    pub fn new(stop: watch::Receiver<bool>) -> Self {
        Self {
            stop,
            stop_at_iteration: None,
            motion: None,
            // Plots cost ~0.1 s of CPU each time: often enough to watch, rarely
            // enough to stay far below the trials' CPU.
            report_interval: Duration::from_secs(60),
        }
    }
}

/// How a session ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndReason {
    /// The algorithm finished (`n_max`).
    Finished,
    /// Stopped (Ctrl-C or `stop_at_iteration`); resumable.
    Stopped,
}

#[derive(Debug, Clone)]
pub struct DriveEnd {
    pub reason: EndReason,
    pub results: RunResults,
    pub best: Option<BestSoFar>,
    pub dir: PathBuf,
    pub best_skill: Option<PathBuf>,
    /// Trials this session ran (completed iterations only).
    pub session_trials: u64,
    pub session_wall_s: f64,
}

/// A run: its setup, its algorithm, what it has found, and its directory.
pub struct Run {
    setup: RunSetup,
    config: Config,
    codec: Box<dyn SkillCodec>,
    objective: Objective,
    algorithm: Box<dyn Algorithm>,
    dir: PathBuf,
    next_iteration: u64,
    records: Vec<IterationRecord>,
    best: Option<BestSoFar>,
    improvements: Vec<BestSoFar>,
    trials_run: u64,
    candidates_evaluated: u64,
    wall_time_before_s: f64,
    journal: Journal,
    mcap: Option<McapLog>,
    /// Journal entries of earlier sessions, replayed into the new trials.mcap.
    replay: Vec<JournalEntry>,
    /// The last checkpoint written (rewritten with the session's final wall time at the
    /// end; never re-made after an abandoned `ask`, whose batch must not be saved).
    last_checkpoint: Option<Checkpoint>,
    /// CPU spent in motion re-runs, ns (reported apart from the coordinator's own).
    motion_cpu_ns: std::sync::Arc<std::sync::atomic::AtomicU64>,
}

/// Makes `runs/<name>-<UTC timestamp>` (with `-2`, `-3`, ... if taken) under `parent`.
pub fn new_run_dir(parent: &Path, name: &str) -> Result<PathBuf, DriverError> {
    std::fs::create_dir_all(parent).map_err(|err| DriverError::Io {
        path: parent.to_path_buf(),
        err,
    })?;
    let stamp = utc_stamp(std::time::SystemTime::now());
    for n in 1.. {
        let dir = if n == 1 {
            parent.join(format!("{name}-{stamp}"))
        } else {
            parent.join(format!("{name}-{stamp}-{n}"))
        };
        match std::fs::create_dir(&dir) {
            Ok(()) => return Ok(dir),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(err) => return Err(DriverError::Io { path: dir, err }),
        }
    }
    unreachable!()
}

/// `YYYYMMDDTHHMMSSZ` (UTC), from the civil-from-days algorithm (no time-zone crate).
pub fn utc_stamp(t: std::time::SystemTime) -> String {
    let secs = t
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let (days, rem) = (secs / 86_400, secs % 86_400);
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}{m:02}{d:02}T{:02}{:02}{:02}Z",
        rem / 3600,
        (rem / 60) % 60,
        rem % 60
    )
}

impl Run {
    /// A new run in `dir` (created if missing; must not hold a checkpoint already).
    pub fn create(setup: RunSetup, dir: &Path, codec: CodecFactory) -> Result<Run, DriverError> {
        std::fs::create_dir_all(dir).map_err(|err| DriverError::Io {
            path: dir.to_path_buf(),
            err,
        })?;
        if dir.join(RunDir::CHECKPOINT).exists() {
            return Err(DriverError::Invalid(format!(
                "{} already holds a run (checkpoint.json); continue it with --resume {0} or choose another --out",
                dir.display()
            )));
        }
        let (config, base) = setup.prepare()?;
        let codec = codec(&setup, &config, &base)?;
        let space = codec.search_space();
        let x0 = codec.x0();
        if x0.is_empty() {
            return Err(DriverError::Invalid(format!(
                "{}: the skill has no decision values to optimize",
                setup.behavior_file
            )));
        }
        let algorithm = config.algorithm.build(space, x0, config.run);
        let journal = Journal::create(dir)?;
        Ok(Run {
            objective: config.objective,
            setup,
            config,
            codec,
            algorithm,
            dir: dir.to_path_buf(),
            next_iteration: 0,
            records: Vec::new(),
            best: None,
            improvements: Vec::new(),
            trials_run: 0,
            candidates_evaluated: 0,
            wall_time_before_s: 0.0,
            journal,
            mcap: None,
            replay: Vec::new(),
            last_checkpoint: None,
            motion_cpu_ns: Default::default(),
        })
    }

    /// Continues the run in `dir` from its checkpoint.
    pub fn resume(dir: &Path, codec: CodecFactory) -> Result<Run, DriverError> {
        let cp = Checkpoint::read(dir)?;
        let cp_keep = cp.clone();
        let (config, base) = cp.setup.prepare()?;
        let codec = codec(&cp.setup, &config, &base)?;
        let state = AlgorithmState::from_json(cp.algorithm.clone()).map_err(|e| {
            DriverError::Checkpoint {
                path: dir.join(RunDir::CHECKPOINT),
                message: format!("algorithm state: {e}"),
            }
        })?;
        let algorithm = state.into_algorithm();
        let (journal, replay) = Journal::reopen(dir, cp.journal_bytes)?;
        if replay.len() as u64 != cp.next_iteration {
            return Err(DriverError::Checkpoint {
                path: dir.join(RunDir::JOURNAL),
                message: format!(
                    "holds {} iterations, the checkpoint {}: the run directory is damaged",
                    replay.len(),
                    cp.next_iteration
                ),
            });
        }
        Ok(Run {
            objective: config.objective,
            setup: cp.setup,
            config,
            codec,
            algorithm,
            dir: dir.to_path_buf(),
            next_iteration: cp.next_iteration,
            records: cp.records,
            best: cp.best,
            improvements: cp.improvements,
            trials_run: cp.trials_run,
            candidates_evaluated: cp.candidates_evaluated,
            wall_time_before_s: cp.wall_time_s,
            journal,
            mcap: None,
            replay,
            last_checkpoint: Some(cp_keep),
            motion_cpu_ns: Default::default(),
        })
    }

    pub fn setup(&self) -> &RunSetup {
        &self.setup
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    pub fn codec(&self) -> &dyn SkillCodec {
        self.codec.as_ref()
    }

    /// CPU the motion re-runs have taken so far, s.
    pub fn motion_cpu_s(&self) -> f64 {
        self.motion_cpu_ns
            .load(std::sync::atomic::Ordering::Relaxed) as f64
            * 1e-9
    }

    pub fn iterations_done(&self) -> u64 {
        self.next_iteration
    }

    pub fn algorithm_finished(&self) -> bool {
        self.algorithm.should_stop()
    }

    /// Iterations a whole run makes: `n_max`, plus the start point's own iteration for
    /// the neighbourhood searches (their first batch is the original skill alone).
    pub fn total_iterations(&self) -> u64 {
        let n = self.config.run.n_max.unwrap_or(0);
        if self.config.algorithm.kind().is_local_search() {
            n + 1
        } else {
            n
        }
    }

    pub fn measure_name(&self) -> &'static str {
        problem::measure_name(&self.objective)
    }

    fn checkpoint(&self, wall_time_s: f64) -> Checkpoint {
        Checkpoint {
            format_version: store::CHECKPOINT_FORMAT_VERSION,
            setup: self.setup.clone(),
            next_iteration: self.next_iteration,
            algorithm: self.algorithm.save().to_json(),
            records: self.records.clone(),
            best: self.best.clone(),
            improvements: self.improvements.clone(),
            trials_run: self.trials_run,
            candidates_evaluated: self.candidates_evaluated,
            wall_time_s,
            journal_bytes: self.journal.bytes(),
        }
    }

    /// The config part of results.json.
    fn config_json(&self) -> serde_json::Value {
        let mut v = json!({
            "file": self.setup.config_file,
            "text": self.setup.config_text,
            "behavior": self.setup.behavior_file,
            "scenario": self.setup.scenario,
            "robot_type": self.setup.robot_type,
            "noise": self.setup.noise,
            "num_exp": self.config.num_exp,
            "algorithm": self.config.algorithm,
            "run": self.config.run,
            "objective": self.config.objective,
            "codec": self.codec.describe(),
        });
        // Only when on: the thesis's runs keep their results.json as it was.
        if self.config.robust.enabled() || self.config.robust.physics_enabled() {
            v["robust"] = json!(self.config.robust);
        }
        if let Some(m) = self.setup.max_trials {
            v["max_trials"] = json!(m);
        }
        v
    }

    fn results(&self, wall_time_s: f64) -> RunResults {
        RunResults::new(
            self.config_json(),
            vec![self.setup.seed],
            Some(self.measure_name().to_string()),
            self.records.clone(),
            wall_time_s,
            self.trials_run,
        )
    }

    fn write_reports(&self, wall_time_s: f64) -> Result<(), DriverError> {
        self.results(wall_time_s)
            .write(&self.dir.join(RunDir::RESULTS))?;
        if !self.records.is_empty() {
            let title = format!(
                "{} ({}, seed {})",
                self.setup.name,
                self.algorithm.name(),
                self.setup.seed
            );
            output::write_progress_plots(&self.dir, &title, &self.records, self.measure_name())?;
        }
        Ok(())
    }

    fn write_best_skill(&self, best: &BestSoFar) -> Result<PathBuf, DriverError> {
        let b = self.codec.behavior(&best.x).map_err(|e| {
            DriverError::Invalid(format!(
                "best candidate of iteration {}: {e}",
                best.iteration
            ))
        })?;
        let comment = format!(
            "Optimized by skillopt: {} on {} (seed {}), iteration {} candidate {}, score {} (lower is better), {} {}",
            self.algorithm.name(),
            self.setup.config_file,
            self.setup.seed,
            best.iteration,
            best.candidate,
            best.score,
            self.measure_name(),
            best.measure.map_or("-".to_string(), |m| m.to_string()),
        );
        let path = self
            .dir
            .join(RunDir::best_skill_file(&self.setup.behavior_file));
        store::write_atomic(&path, b.to_xml_with_comment(&comment).as_bytes())?;
        Ok(path)
    }

    /// The motion re-run of `best` (or the original when `None`).
    fn spawn_motion(
        &self,
        recorder: &std::sync::Arc<dyn MotionRecorder>,
        best: Option<&BestSoFar>,
    ) -> Option<PendingMotion> {
        let (label, x, iteration) = match best {
            None => ("original".to_string(), self.codec.x0(), 0),
            Some(b) => (
                format!("best-iter-{}", b.iteration),
                b.x.clone(),
                b.iteration,
            ),
        };
        let behavior = self.codec.behavior(&x).ok()?;
        let seed = seeds::experiment_seed(self.setup.seed, iteration, 0);
        let job = self.setup.job();
        let recorder = recorder.clone();
        let handle = tokio::task::spawn_blocking(move || recorder.record(&job, &behavior, seed));
        Some(PendingMotion { label, handle })
    }

    /// Runs iterations until the algorithm finishes or `options.stop` says so.
    pub async fn drive(
        &mut self,
        coordinator: &Coordinator,
        options: DriveOptions,
        observer: &mut dyn Observer,
    ) -> Result<DriveEnd, DriverError> {
        let DriveOptions {
            mut stop,
            stop_at_iteration,
            motion,
            report_interval,
        } = options;
        let started = Instant::now();
        let wall = |before: f64| before + started.elapsed().as_secs_f64();
        coordinator.set_job(self.setup.job());
        self.open_mcap()?;
        let mut motions: VecDeque<PendingMotion> = VecDeque::new();
        if let Some(rec) = &motion {
            motions.extend(self.spawn_motion(rec, None));
            for b in self.improvements.clone() {
                motions.extend(self.spawn_motion(rec, Some(&b)));
            }
        }

        let mut session_trials = 0u64;
        let mut last_report = Instant::now();
        let reason = loop {
            if self.algorithm.should_stop() {
                break EndReason::Finished;
            }
            if self.setup.max_trials.is_some_and(|m| self.trials_run >= m) {
                break EndReason::Finished;
            }
            if *stop.borrow() || stop_at_iteration.is_some_and(|k| self.next_iteration >= k) {
                break EndReason::Stopped;
            }
            let iteration = self.next_iteration;
            let xs = self.algorithm.ask(0);
            let wires: Vec<Result<String, String>> =
                xs.iter().map(|x| self.codec.wire(x)).collect();
            let specs = self.trial_specs(iteration, &wires)?;
            let n_specs = specs.len() as u64;
            let outcomes = tokio::select! {
                o = coordinator.evaluate(specs) => o,
                _ = wait_stop(&mut stop) => {
                    // The batch is withdrawn when the evaluate future drops here.
                    observer.message(&format!(
                        "stopping: iteration {iteration} abandoned; the checkpoint after iteration {} is kept",
                        iteration.saturating_sub(1)
                    ));
                    break EndReason::Stopped;
                }
            };
            let mut scored = self.score_candidates(iteration, &wires, outcomes)?;
            let Some(confirm_trials) = self
                .confirm_contenders(coordinator, iteration, &wires, &mut scored, &mut stop)
                .await?
            else {
                observer.message(&format!(
                    "stopping: iteration {iteration} abandoned in its confirmation trials; the checkpoint after iteration {} is kept",
                    iteration.saturating_sub(1)
                ));
                break EndReason::Stopped;
            };
            self.algorithm.tell(&scored.scores);
            let (improved, new_best) = self.update_best(iteration, &xs, &scored);
            let record = self.log_iteration(iteration, scored, improved)?;
            if let Some(b) = &new_best {
                let x0_is_best = b.x == self.codec.x0();
                if improved || !x0_is_best {
                    self.improvements.push(b.clone());
                    if let Some(rec) = &motion {
                        motions.extend(self.spawn_motion(rec, Some(b)));
                    }
                }
                self.write_best_skill(b)?;
                if improved {
                    observer.message(&format!(
                        "iteration {iteration}: new best score {:.6} ({} {})",
                        b.score,
                        self.measure_name(),
                        b.measure.map_or("-".into(), |m| format!("{m:.4}"))
                    ));
                }
            }
            self.records.push(record.clone());
            self.next_iteration += 1;
            self.trials_run += (xs.len() * self.config.num_exp) as u64 + confirm_trials;
            self.candidates_evaluated += xs.len() as u64;
            session_trials += n_specs + confirm_trials;
            self.write_checkpoint(wall(self.wall_time_before_s))?;
            self.flush_motions(&mut motions, false).await?;
            if last_report.elapsed() >= report_interval {
                self.write_reports(wall(self.wall_time_before_s))?;
                last_report = Instant::now();
            }
            observer.on_iteration(&IterationEvent {
                record,
                iterations_done: self.next_iteration,
                session_trials,
                best: self.best.clone(),
            });
        };
        // A finished run ends with its best skill's motion under the label "best", the one
        // a newcomer looks for in Foxglove (the same skill as the last `best-iter-N`, or the
        // original if nothing beat it).
        if reason == EndReason::Finished
            && let (Some(rec), Some(b)) = (&motion, self.best.clone())
        {
            motions.extend(self.spawn_motion(rec, Some(&b)).map(|mut p| {
                p.label = "best".into();
                p
            }));
        }
        self.end_session(
            reason,
            started,
            wall(self.wall_time_before_s),
            session_trials,
            &mut motions,
        )
        .await
    }

    /// trials.mcap: a fresh file per session; earlier sessions' trials come back from the
    /// journal, their motions are re-recorded (trials are deterministic).
    fn open_mcap(&mut self) -> Result<(), DriverError> {
        let mcap_path = self.dir.join(RunDir::MCAP);
        let mut mcap = McapLog::create(&mcap_path)?;
        for entry in &self.replay {
            for r in entry.trial_records() {
                mcap.log_trial_record(&r)?;
            }
            mcap.log_iteration(&entry.record)?;
        }
        self.replay.clear();
        self.mcap = Some(mcap);
        Ok(())
    }

    /// One trial per encodable candidate and experiment; ids and seeds from [`seeds`]
    /// (an id out of range is an error, not a collision).
    fn trial_specs(
        &self,
        iteration: u64,
        wires: &[Result<String, String>],
    ) -> Result<Vec<TrialSpec>, DriverError> {
        let num_exp = self.config.num_exp;
        let mut specs = Vec::with_capacity(wires.len() * num_exp);
        for (c, w) in wires.iter().enumerate() {
            if let Ok(wire) = w {
                for e in 0..num_exp as u32 {
                    specs.push(TrialSpec {
                        trial_id: seeds::trial_id(iteration, c, e).map_err(DriverError::Invalid)?,
                        candidate: c as u64,
                        experiment: e,
                        seed: seeds::experiment_seed(self.setup.seed, iteration, e),
                        skill_wire: wire.clone(),
                    });
                }
            }
        }
        Ok(specs)
    }

    /// Each candidate's experiments (a failed trial, a missing outcome or a candidate that
    /// could not be encoded scores as [`ExperimentData::failed`]) and its score and measure.
    fn score_candidates(
        &self,
        iteration: u64,
        wires: &[Result<String, String>],
        outcomes: Vec<TrialOutcome>,
    ) -> Result<Scored, DriverError> {
        let num_exp = self.config.num_exp;
        let mut by_id: std::collections::HashMap<u64, TrialOutcome> =
            outcomes.into_iter().map(|o| (o.trial_id, o)).collect();
        let mut scored = Scored {
            candidates: Vec::with_capacity(wires.len()),
            scores: Vec::with_capacity(wires.len()),
            measures: Vec::with_capacity(wires.len()),
            data: Vec::with_capacity(wires.len()),
        };
        for (c, w) in wires.iter().enumerate() {
            let mut trials = Vec::with_capacity(num_exp);
            let mut data = Vec::with_capacity(num_exp);
            for e in 0..num_exp as u32 {
                let seed = seeds::experiment_seed(self.setup.seed, iteration, e);
                let (d, t) = match w {
                    Err(why) => (
                        ExperimentData::failed(),
                        JournalTrial {
                            seed,
                            data_line: String::new(),
                            failed: Some(format!("candidate not encodable: {why}")),
                        },
                    ),
                    Ok(_) => {
                        let id = seeds::trial_id(iteration, c, e).map_err(DriverError::Invalid)?;
                        let o = by_id
                            .remove(&id)
                            .unwrap_or_else(|| TrialOutcome::failure(id, "no outcome returned"));
                        parse_outcome(o, seed)
                    }
                };
                data.push(d);
                trials.push(t);
            }
            let mut score = self.objective.score(&data);
            if !score.is_finite() {
                score = f64::MAX;
            }
            scored.scores.push(score);
            scored
                .measures
                .push(problem::measure(&self.objective, &data));
            scored.candidates.push(JournalCandidate {
                wire: w.clone().unwrap_or_default(),
                score,
                trials,
                training_score: None,
                confirm: Vec::new(),
            });
            scored.data.push(data);
        }
        Ok(scored)
    }

    /// Robust scoring ([`skillopt_optimizer::config::Robust`]): every candidate whose score
    /// would beat the best so far (the run's, or one confirmed earlier in this iteration) is
    /// re-evaluated on `confirm_experiments` fresh experiments before the algorithm hears of
    /// it, and its score becomes the mean cost over all its experiments, training and
    /// confirmation, none dropped ([`Objective::mean_cost`]). In rounds of
    /// `per_round` candidates, best training score first (ties: lower index), until no
    /// unconfirmed candidate beats the best confirmed one; so a new best is always a
    /// confirmed candidate, and a candidate that was only lucky on the iteration's training
    /// seeds is told its corrected score instead. The fresh experiments are numbers
    /// `num_exp..num_exp + K` of the iteration ([`seeds::confirm_experiment`]): seeds and
    /// trial ids that training never uses, shared by the iteration's contenders (common random
    /// numbers), pure functions of (run seed, iteration), so a resumed run confirms exactly
    /// what the uninterrupted one did. Returns the confirmation trials run, or `None` when
    /// stopped (the iteration is abandoned as a stop during training is).
    async fn confirm_contenders(
        &self,
        coordinator: &Coordinator,
        iteration: u64,
        wires: &[Result<String, String>],
        scored: &mut Scored,
        stop: &mut watch::Receiver<bool>,
    ) -> Result<Option<u64>, DriverError> {
        let robust = self.config.robust.clone();
        if !robust.enabled() {
            return Ok(Some(0));
        }
        let num_exp = self.config.num_exp;
        let mut best = self.best.as_ref().map(|b| b.score);
        let mut confirmed = vec![false; wires.len()];
        let mut trials = 0u64;
        loop {
            // Unencodable candidates have nothing to re-run (they score as failed).
            let mut round: Vec<usize> = (0..wires.len())
                .filter(|&c| {
                    !confirmed[c] && wires[c].is_ok() && best.is_none_or(|b| scored.scores[c] < b)
                })
                .collect();
            round.sort_by(|&a, &b| {
                scored.scores[a]
                    .total_cmp(&scored.scores[b])
                    .then(a.cmp(&b))
            });
            round.truncate(robust.per_round);
            if round.is_empty() {
                return Ok(Some(trials));
            }
            let mut specs = Vec::with_capacity(round.len() * robust.confirm_experiments);
            for &c in &round {
                let wire = wires[c].as_ref().expect("filtered to encodable");
                for k in 0..robust.confirm_experiments {
                    let e = seeds::confirm_experiment(num_exp, k).map_err(DriverError::Invalid)?;
                    specs.push(TrialSpec {
                        trial_id: seeds::trial_id(iteration, c, e).map_err(DriverError::Invalid)?,
                        candidate: c as u64,
                        experiment: e,
                        seed: seeds::experiment_seed(self.setup.seed, iteration, e),
                        skill_wire: wire.clone(),
                    });
                }
            }
            trials += specs.len() as u64;
            let outcomes = tokio::select! {
                o = coordinator.evaluate(specs) => o,
                _ = wait_stop(stop) => return Ok(None),
            };
            let mut by_id: std::collections::HashMap<u64, TrialOutcome> =
                outcomes.into_iter().map(|o| (o.trial_id, o)).collect();
            for &c in &round {
                let mut data = scored.data[c].clone();
                let mut journal = Vec::with_capacity(robust.confirm_experiments);
                for k in 0..robust.confirm_experiments {
                    let e = seeds::confirm_experiment(num_exp, k).map_err(DriverError::Invalid)?;
                    let id = seeds::trial_id(iteration, c, e).map_err(DriverError::Invalid)?;
                    let o = by_id
                        .remove(&id)
                        .unwrap_or_else(|| TrialOutcome::failure(id, "no outcome returned"));
                    let (d, t) =
                        parse_outcome(o, seeds::experiment_seed(self.setup.seed, iteration, e));
                    data.push(d);
                    journal.push(t);
                }
                // The plain mean: the thesis's "without the worst" is what lets a skill that
                // falls once in 10 pass 14 experiments; a would-be best must hold on all.
                let mut score = self.objective.mean_cost(&data);
                if !score.is_finite() {
                    score = f64::MAX;
                }
                let cand = &mut scored.candidates[c];
                cand.training_score = Some(cand.score);
                cand.score = score;
                cand.confirm = journal;
                scored.scores[c] = score;
                scored.measures[c] = problem::measure(&self.objective, &data);
                scored.data[c] = data;
                confirmed[c] = true;
                best = Some(best.map_or(score, |b| b.min(score)));
            }
        }
    }

    /// The driver's own best: the lowest score ever seen (the algorithm's current solution
    /// may be worse, e.g. simulated annealing). Returns whether an earlier best was beaten
    /// and the best if this iteration found it.
    fn update_best(
        &mut self,
        iteration: u64,
        xs: &[Vec<f64>],
        scored: &Scored,
    ) -> (bool, Option<BestSoFar>) {
        let had_best = self.best.is_some();
        let mut improved = false;
        for (c, &s) in scored.scores.iter().enumerate() {
            if self.best.as_ref().is_none_or(|b| s < b.score) {
                improved = had_best;
                self.best = Some(BestSoFar {
                    iteration,
                    candidate: c as u32,
                    score: s,
                    measure: scored.measures[c],
                    x: xs[c].clone(),
                    wire: scored.candidates[c].wire.clone(),
                });
            }
        }
        let new_best = self
            .best
            .as_ref()
            .filter(|b| b.iteration == iteration)
            .cloned();
        (improved, new_best)
    }

    /// The iteration's record, appended to the journal and logged to trials.mcap.
    fn log_iteration(
        &mut self,
        iteration: u64,
        scored: Scored,
        improved: bool,
    ) -> Result<IterationRecord, DriverError> {
        let best = self.best.clone().expect("at least one candidate scored");
        let n = scored.scores.len() as f64;
        // Records are for people and plots (journal, results.json, trials.mcap): scores
        // rounded to 10 significant digits; the algorithm and checkpoint keep exact ones.
        let record = IterationRecord {
            iteration: iteration as u32,
            best_score: round_score(best.score),
            mean_score: round_score(scored.scores.iter().map(|s| s / n).sum()),
            measure: best.measure.map(round_score),
            improved,
        };
        let entry = JournalEntry {
            iteration,
            candidates: scored.candidates,
            record: record.clone(),
        };
        self.journal.append(&entry)?;
        if let Some(m) = self.mcap.as_mut() {
            for r in entry.trial_records() {
                m.log_trial_record(&r)?;
            }
            m.log_iteration(&record)?;
        }
        Ok(record)
    }

    /// The checkpoint after an iteration, then trials.mcap flushed up to it (so a crash of
    /// this process loses nothing of the file that the checkpoint covers).
    fn write_checkpoint(&mut self, wall_time_s: f64) -> Result<(), DriverError> {
        let cp = self.checkpoint(wall_time_s);
        cp.write(&self.dir)?;
        self.last_checkpoint = Some(cp);
        if let Some(m) = self.mcap.as_mut() {
            m.flush()?;
        }
        Ok(())
    }

    /// After the loop: the last checkpoint carries the session's whole wall time, the
    /// motions are waited for, trials.mcap and the reports are written.
    async fn end_session(
        &mut self,
        reason: EndReason,
        started: Instant,
        wall_time_s: f64,
        session_trials: u64,
        motions: &mut VecDeque<PendingMotion>,
    ) -> Result<DriveEnd, DriverError> {
        // The checkpoint's wall time covers this session up to its last iteration; store
        // the session's whole time so the resumed run's trials/s stays honest.
        if let Some(cp) = self.last_checkpoint.as_mut() {
            cp.wall_time_s = wall_time_s;
            cp.write(&self.dir)?;
        }
        self.flush_motions(motions, true).await?;
        if let Some(m) = self.mcap.take() {
            m.finish()?;
        }
        self.write_reports(wall_time_s)?;
        let best_skill = self.best.as_ref().map(|_| {
            self.dir
                .join(RunDir::best_skill_file(&self.setup.behavior_file))
        });
        Ok(DriveEnd {
            reason,
            results: self.results(wall_time_s),
            best: self.best.clone(),
            dir: self.dir.clone(),
            best_skill,
            session_trials,
            session_wall_s: started.elapsed().as_secs_f64(),
        })
    }

    /// Writes finished motion re-runs to trials.mcap in the order they were started
    /// (`wait`: all of them, waiting as needed).
    async fn flush_motions(
        &mut self,
        motions: &mut VecDeque<PendingMotion>,
        wait: bool,
    ) -> Result<(), DriverError> {
        while let Some(front) = motions.front() {
            if !wait && !front.handle.is_finished() {
                break;
            }
            let p = motions.pop_front().expect("front exists");
            let result = p.handle.await;
            let Some(m) = self.mcap.as_mut() else {
                continue;
            };
            match result {
                Ok(Ok(rec)) => {
                    m.begin_motion(&p.label, &rec.shapes)?;
                    for (t, poses) in &rec.frames {
                        m.log_motion_frame(*t, poses)?;
                    }
                    m.end_motion()?;
                }
                Ok(Err(why)) => tracing::warn!("motion {} not recorded: {why}", p.label),
                Err(e) => tracing::warn!("motion {} not recorded: {e}", p.label),
            }
        }
        Ok(())
    }
}

/// One iteration's candidates as scored (journal entries, scores, measures).
struct Scored {
    candidates: Vec<JournalCandidate>,
    scores: Vec<f64>,
    measures: Vec<Option<f64>>,
    /// Each candidate's experiments (training, then any confirmation ones).
    data: Vec<Vec<ExperimentData>>,
}

struct PendingMotion {
    label: String,
    handle: JoinHandle<Result<RecordedMotion, String>>,
}

/// Resolves once `stop` is true (never if its sender is gone without saying so).
async fn wait_stop(stop: &mut watch::Receiver<bool>) {
    loop {
        if *stop.borrow_and_update() {
            return;
        }
        if stop.changed().await.is_err() {
            std::future::pending::<()>().await;
        }
    }
}

/// A trial's outcome as experiment data and its journal form.
fn parse_outcome(o: TrialOutcome, seed: u64) -> (ExperimentData, JournalTrial) {
    if o.failed.is_some() {
        let d = ExperimentData::failed();
        return (
            d,
            JournalTrial {
                seed,
                data_line: if o.data_line.is_empty() {
                    d.to_line()
                } else {
                    o.data_line
                },
                failed: o.failed,
            },
        );
    }
    match ExperimentData::from_line(&o.data_line) {
        Ok(d) => (
            d,
            JournalTrial {
                seed,
                data_line: o.data_line,
                failed: None,
            },
        ),
        Err(e) => (
            ExperimentData::failed(),
            JournalTrial {
                seed,
                data_line: o.data_line,
                failed: Some(format!("bad experiment-data line: {e}")),
            },
        ),
    }
}
