//! The chapter-6 campaign behind `skillopt experiments` (issue 6, docs/experiments.md).
//!
//! A plan is a list of runs, each a `skillopt optimize` run (the driver's [`Run`]) in its own
//! directory `OUT/<plan>/<Skill>/<algo>-seed<S>/`:
//! 1. every algorithm x skill at one equal budget of trials, seed 1;
//! 2. seeds 2 and 3 for the two best algorithms of each skill (by stage 1's best score);
//! 3. (equal plan) GetUpBack with HC at the thesis's full budget, once;
//! 4. validation of the original and of every run's best skill on fresh seeds;
//! 5. `summary.json` and `report.md`.
//!
//! Resumable: a run whose directory holds `complete.json` is skipped; one with a
//! `checkpoint.json` is continued by the driver's resume (same result as uninterrupted);
//! validations are skipped when their `validation.json` exists. Stopping (Ctrl-C) ends the
//! whole plan after the current run's last checkpoint.

pub mod pick;
pub mod report;
pub mod validate;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use skillopt_optimizer::AlgorithmName;
use skillopt_optimizer::config::Config;
use skillopt_skills::Behavior;

use skillopt_driver::session::{SessionOptions, run_session};
use skillopt_driver::{self as driver, BehaviorSource, EndReason, Observer, Run, RunSetup};
use skillopt_net::{CoordinatorOptions, Token, TrialExecutor};
use skillopt_trial::Scenario;
pub use validate::{ValidationReport, validate};

/// The four skills of chapter 6.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Skill {
    GetUpBack,
    GetUpFront,
    SideLeft,
    RotAroundLeft40,
}

impl Skill {
    pub const ALL: [Skill; 4] = [
        Skill::GetUpBack,
        Skill::GetUpFront,
        Skill::SideLeft,
        Skill::RotAroundLeft40,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Skill::GetUpBack => "GetUpBack",
            Skill::GetUpFront => "GetUpFront",
            Skill::SideLeft => "SideLeft",
            Skill::RotAroundLeft40 => "RotAroundLeft40",
        }
    }

    /// The campaign's config, relative to the repository root.
    pub fn config_file(self) -> &'static str {
        match self {
            Skill::GetUpBack => "configs/experiments/getupback.toml",
            Skill::GetUpFront => "configs/experiments/getupfront.toml",
            Skill::SideLeft => "configs/experiments/sideleft.toml",
            Skill::RotAroundLeft40 => "configs/experiments/rotate40.toml",
        }
    }

    pub fn scenario(self) -> Scenario {
        match self {
            Skill::GetUpBack => Scenario::GetUpBack,
            Skill::GetUpFront => Scenario::GetUpFront,
            Skill::SideLeft => Scenario::SideLeft,
            Skill::RotAroundLeft40 => Scenario::RotateLeft40,
        }
    }

    pub fn from_name(s: &str) -> Option<Skill> {
        Skill::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
    }
}

/// How many trials a run may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Budget {
    /// About this many trials (candidates x experiments), whole iterations, at least one
    /// iteration past the start point.
    Trials(u64),
    /// The thesis's budget of the skill (its config's n_max for the neighbourhood
    /// searches; the same number of trials for the population methods).
    Thesis,
}

/// One optimization of a plan.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunKey {
    pub skill: Skill,
    pub algorithm: AlgorithmName,
    pub seed: u64,
    pub budget: Budget,
    /// Sub-directory tag: "" for the comparison runs, "thesis" for the full-budget one.
    pub tag: String,
    /// Robust scoring's confirmation experiments replacing the config's (`--confirm-experiments`;
    /// `None`: the config's, which the thesis's experiment configs leave off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confirm_experiments: Option<usize>,
}

impl RunKey {
    pub fn dir_name(&self) -> String {
        let mut tags = String::new();
        if !self.tag.is_empty() {
            tags = format!("-{}", self.tag);
        }
        if let Some(k) = self.confirm_experiments {
            tags.push_str(&format!("-confirm{k}"));
        }
        format!("{}{tags}-seed{}", self.algorithm, self.seed)
    }
}

/// A campaign.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    pub name: String,
    pub budget: Budget,
    pub skills: Vec<Skill>,
    pub algorithms: Vec<AlgorithmName>,
    /// Seed of stage 1.
    pub first_seed: u64,
    /// Seeds of stage 2 ...
    pub extra_seeds: Vec<u64>,
    /// ... for this many best algorithms per skill.
    pub top_algorithms: usize,
    /// Stage 3: (skill, algorithm) at the thesis's budget.
    pub thesis_run: Option<(Skill, AlgorithmName)>,
    pub validation_seeds: u32,
    pub validation_seed_base: u64,
    /// Every run's robust scoring (`--confirm-experiments K`; 0 = off); `None` keeps each
    /// config's own setting. Campaigns with and without it at the same budget compare
    /// robust scoring (docs/experiments.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confirm_experiments: Option<usize>,
}

impl Plan {
    pub fn named(name: &str) -> Option<Plan> {
        let algorithms = AlgorithmName::ALL.to_vec();
        let base = Plan {
            name: name.to_string(),
            budget: Budget::Trials(2_000),
            skills: Skill::ALL.to_vec(),
            algorithms,
            first_seed: 1,
            extra_seeds: vec![2, 3],
            top_algorithms: 2,
            thesis_run: Some((Skill::GetUpBack, AlgorithmName::Hc)),
            validation_seeds: 100,
            validation_seed_base: validate::VALIDATION_SEED_BASE,
            confirm_experiments: None,
        };
        Some(match name {
            // A few hundred trials per run, 20 validation seeds: proves the pipeline.
            "quick" => Plan {
                budget: Budget::Trials(300),
                thesis_run: None,
                validation_seeds: 20,
                ..base
            },
            "equal" => base,
            // Every run at the thesis's budget (many hours on 2 cores).
            "full" => Plan {
                budget: Budget::Thesis,
                thesis_run: None,
                ..base
            },
            _ => return None,
        })
    }

    /// Keeps only `SKILL/ALGO` pairs (either side may be `*`), e.g. "GetUpBack/hc".
    pub fn restrict(&mut self, only: &[String]) -> Result<(), String> {
        if only.is_empty() {
            return Ok(());
        }
        let mut skills = Vec::new();
        let mut algos = Vec::new();
        for o in only {
            let (s, a) = o
                .split_once('/')
                .ok_or_else(|| format!("--only {o:?}: expected SKILL/ALGO, e.g. GetUpBack/hc"))?;
            if s != "*" {
                let k = Skill::from_name(s).ok_or_else(|| {
                    format!(
                        "--only {o:?}: unknown skill {s:?}; expected one of GetUpBack, GetUpFront, SideLeft, RotAroundLeft40 or *"
                    )
                })?;
                if !skills.contains(&k) {
                    skills.push(k);
                }
            }
            if a != "*" {
                let known = a
                    .parse::<AlgorithmName>()
                    .ok()
                    .filter(|x| self.algorithms.contains(x));
                let Some(a) = known else {
                    let names: Vec<&str> = self.algorithms.iter().map(|x| x.as_str()).collect();
                    return Err(format!(
                        "--only {o:?}: unknown algorithm {a:?}; expected one of {} or *",
                        names.join(", ")
                    ));
                };
                if !algos.contains(&a) {
                    algos.push(a);
                }
            }
        }
        if !skills.is_empty() {
            self.skills.retain(|k| skills.contains(k));
        }
        if !algos.is_empty() {
            self.algorithms.retain(|a| algos.contains(a));
        }
        if let Some((k, a)) = &self.thesis_run
            && (!self.skills.contains(k) || !self.algorithms.contains(a))
        {
            self.thesis_run = None;
        }
        Ok(())
    }

    /// Stage 1's runs.
    pub fn stage1(&self) -> Vec<RunKey> {
        let mut v = Vec::new();
        for &skill in &self.skills {
            for &a in &self.algorithms {
                v.push(RunKey {
                    skill,
                    algorithm: a,
                    seed: self.first_seed,
                    budget: self.budget,
                    tag: String::new(),
                    confirm_experiments: self.confirm_experiments,
                });
            }
        }
        v
    }
}

/// What a finished run left (`complete.json` in its directory).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub key: RunKey,
    pub dir: PathBuf,
    /// The `--iterations` the budget gave (n_max).
    pub n_max: u64,
    pub iterations: u64,
    pub trials: u64,
    pub wall_time_s: f64,
    pub trials_per_s: f64,
    pub best_score: Option<f64>,
    pub best_measure: Option<f64>,
    pub best_iteration: Option<u64>,
    pub best_skill: Option<PathBuf>,
    pub num_exp: usize,
    /// Robust scoring's confirmation experiments per confirmed candidate (experiment numbers
    /// `num_exp..num_exp + confirm_experiments`, seeds the validation range must miss too).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub confirm_experiments: usize,
    pub candidates_per_iteration: f64,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

pub const COMPLETE_FILE: &str = "complete.json";
pub const VALIDATION_FILE: &str = "validation.json";

/// How the campaign runs its trials.
pub struct Runner {
    /// Repository root (configs are found relative to it).
    pub root: PathBuf,
    /// `OUT/<plan>` is where everything goes.
    pub out: PathBuf,
    pub executor: Arc<dyn TrialExecutor>,
    pub threads: u32,
    pub motion: Option<Arc<dyn driver::MotionRecorder>>,
    /// Motion recording for the thesis-budget run even without `motion` (its `trials.mcap`
    /// with the original's and each new best's motion is issue 5's thesis-scale size check;
    /// a few dozen re-runs against 42,000 trials).
    pub thesis_motion: Option<Arc<dyn driver::MotionRecorder>>,
    /// Tests: stop a run after this many iterations of its session (as Ctrl-C would).
    pub stop_after_iterations: Option<u64>,
    pub handle_ctrl_c: bool,
}

/// How the plan ended.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanEnd {
    Complete,
    /// Stopped inside this run (resumable with the same command).
    Stopped(RunKey),
}

/// What happened to one run in this session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunAction {
    Skipped,
    Created,
    Resumed,
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Option<T> {
    let text = std::fs::read_to_string(path).ok()?;
    serde_json::from_str(&text).ok()
}

fn write_json<T: Serialize>(path: &Path, v: &T) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(v)?;
    skillopt_output::write_atomic(path, text.as_bytes())
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// The iterations (`n_max`) that spend about `budget_trials` trials with `algorithm` on
/// `setup`'s skill: for each candidate `n_max` the algorithm is run to its end (`should_stop`)
/// with stand-in scores (no trials) and its trials counted, everything included (a
/// neighbourhood search's start point, the GA's final hill climbing of its elite); the
/// `n_max` whose run comes closest to the budget wins. Returns (n_max, trials the run will
/// make).
pub fn iterations_for_budget(
    setup: &RunSetup,
    algorithm: AlgorithmName,
    budget_trials: u64,
) -> anyhow::Result<(u64, u64)> {
    let mut setup = setup.clone();
    setup.algorithm = Some(algorithm);
    let setup = &setup;
    // The setup's algorithm override (the GA's final hill climbing) counts; its run
    // parameters are the config file's (n_max is varied below).
    let mut config = setup.config()?;
    config.run = Config::parse_with_algorithm(
        &setup.config_text,
        &setup.config_file,
        Some(algorithm.as_str()),
    )?
    .run;
    let base = Behavior::from_str(&setup.behavior_xml, &setup.behavior_file)
        .map_err(|e| anyhow::anyhow!("{}: {e}", setup.behavior_file))?;
    let codec = driver::default_codec(setup, &config, &base)?;
    let num_exp = config.num_exp as u64;
    // Bounded: an algorithm that never stops is counted up to well past any budget.
    let cap = budget_trials.saturating_mul(4).max(10_000);
    let total = |n_max: u64| -> u64 {
        let mut run = config.run;
        run.n_max = Some(n_max);
        let mut alg = config
            .algorithm
            .build(codec.search_space(), codec.x0(), run);
        let (mut trials, mut z) = (0u64, 0x1234_5678u64);
        while !alg.should_stop() && trials <= cap {
            let xs = alg.ask(0);
            if xs.is_empty() {
                break;
            }
            trials += xs.len() as u64 * num_exp;
            let scores: Vec<f64> = xs
                .iter()
                .map(|_| {
                    z = skillopt_driver::seeds::mix64(z);
                    (z >> 11) as f64 / (1u64 << 53) as f64
                })
                .collect();
            alg.tell(&scores);
        }
        trials
    };
    let mut best = (1u64, total(1));
    let mut n = 1u64;
    while best.1 < budget_trials && n < 100_000 {
        n += 1;
        let t = total(n);
        if t <= best.1 {
            break; // n_max no longer changes the run
        }
        if t >= budget_trials {
            if t - budget_trials < budget_trials - best.1 {
                best = (n, t);
            }
            break;
        }
        best = (n, t);
    }
    Ok(best)
}

/// For a trial budget, the GA's final hill climbing of each elite member gets
/// `final_hc_iterations` so that it uses about a quarter of the budget (at least one
/// iteration), unless the config sets it (`None`): with the default 20 iterations it alone
/// would spend 6 x 20 x 6 x 14 = 10,080 GetUpBack trials, five times the whole budget.
/// The driver applies it as [`RunSetup::ga_final_hc_iterations`].
fn ga_final_hc_iterations(
    text: &str,
    file: &str,
    budget_trials: u64,
) -> anyhow::Result<Option<u64>> {
    if text
        .lines()
        .any(|l| l.trim_start().starts_with("final_hc_iterations"))
    {
        return Ok(None);
    }
    let c = Config::parse_with_algorithm(text, file, Some(AlgorithmName::Ga.as_str()))?;
    let n_elite = match &c.algorithm {
        skillopt_optimizer::AlgorithmSpec::Ga(p) => p.n_elite.max(1) as u64,
        _ => 1,
    };
    let per_iteration = n_elite * c.run.num_thread.max(1) as u64 * c.num_exp as u64;
    let k = ((budget_trials as f64 / 4.0) / per_iteration as f64)
        .round()
        .max(1.0) as u64;
    Ok(Some(k))
}

impl Runner {
    fn setup_for(&self, key: &RunKey) -> anyhow::Result<(RunSetup, u64)> {
        let file = self.root.join(key.skill.config_file());
        let text = std::fs::read_to_string(&file)
            .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", file.display()))?;
        let file_s = file.display().to_string();
        let algorithm = key.algorithm;
        let ga_final_hc_iterations = match key.budget {
            Budget::Trials(t) if algorithm == AlgorithmName::Ga => {
                ga_final_hc_iterations(&text, &file_s, t)?
            }
            _ => None,
        };
        let mut probe = RunSetup::new(
            &text,
            &file_s,
            BehaviorSource::FromConfig,
            Some(key.seed),
            Some(algorithm.as_str()),
            None,
        )?;
        probe.ga_final_hc_iterations = ga_final_hc_iterations;
        probe.confirm_experiments = key.confirm_experiments;
        let n_max = match key.budget {
            Budget::Trials(t) => iterations_for_budget(&probe, algorithm, t)?.0,
            Budget::Thesis => {
                let c = Config::parse_with_algorithm(&text, &file_s, Some(algorithm.as_str()))?;
                let n = c.run.n_max.unwrap_or(500);
                if algorithm.is_local_search() {
                    n
                } else {
                    let hc_trials = (1 + n * c.run.num_thread as u64) * c.num_exp as u64;
                    iterations_for_budget(&probe, algorithm, hc_trials)?.0
                }
            }
        };
        let mut setup = RunSetup::new(
            &text,
            &file_s,
            BehaviorSource::FromConfig,
            Some(key.seed),
            Some(algorithm.as_str()),
            Some(n_max),
        )?;
        setup.ga_final_hc_iterations = ga_final_hc_iterations;
        setup.confirm_experiments = key.confirm_experiments;
        // Robust scoring's confirmation trials depend on the scores (a confirmation runs
        // only for a would-be new best), so `n_max` cannot count them: the driver's trial
        // cap does, and a budget run with confirmations ends at the budget, not later.
        if let Budget::Trials(t) = key.budget
            && setup.config()?.robust.enabled()
        {
            setup.max_trials = Some(t);
        }
        Ok((setup, n_max))
    }

    pub fn run_dir(&self, key: &RunKey) -> PathBuf {
        self.out.join(key.skill.name()).join(key.dir_name())
    }

    /// Runs (or resumes, or skips) one optimization. `Ok(None)`: stopped before the end.
    pub fn run_one(
        &self,
        key: &RunKey,
        observer: &mut dyn Observer,
    ) -> anyhow::Result<(RunAction, Option<RunRecord>)> {
        let dir = self.run_dir(key);
        if let Some(r) = read_json::<RunRecord>(&dir.join(COMPLETE_FILE)) {
            return Ok((RunAction::Skipped, Some(r)));
        }
        let (mut run, action, n_max) = if dir.join(driver::RunDir::CHECKPOINT).exists() {
            let run = Run::resume(&dir, driver::default_codec)?;
            let n = run.setup().iterations.unwrap_or(0);
            (run, RunAction::Resumed, n)
        } else {
            let (setup, n_max) = self.setup_for(key)?;
            (
                Run::create(setup, &dir, driver::default_codec)?,
                RunAction::Created,
                n_max,
            )
        };
        let num_exp = run.config().num_exp;
        let confirm_experiments = run.config().robust.confirm_experiments;
        let options = SessionOptions {
            listen: "127.0.0.1:0".into(),
            token: Token::generate(),
            local_threads: self.threads,
            executor: self.executor.clone(),
            motion: if key.budget == Budget::Thesis && !key.tag.is_empty() {
                self.motion.clone().or_else(|| self.thesis_motion.clone())
            } else {
                self.motion.clone()
            },
            coordinator: CoordinatorOptions::default(),
            handle_ctrl_c: self.handle_ctrl_c,
        };
        let end = match self.stop_after_iterations {
            None => run_session(&mut run, options, |_| {}, observer)?.end,
            Some(k) => {
                // Tests: stop like Ctrl-C once this session has made k iterations.
                let stop_at = run.iterations_done() + k;
                run_session_stopping(&mut run, options, stop_at, observer)?
            }
        };
        if end.reason == EndReason::Stopped {
            return Ok((action, None));
        }
        let r = &end.results;
        let iterations = run.iterations_done();
        let record = RunRecord {
            key: key.clone(),
            dir: dir.clone(),
            n_max,
            iterations,
            trials: r.trials_run,
            wall_time_s: r.wall_time_s,
            trials_per_s: r.trials_run as f64 / r.wall_time_s.max(1e-9),
            best_score: end.best.as_ref().map(|b| b.score),
            best_measure: end.best.as_ref().and_then(|b| b.measure),
            best_iteration: end.best.as_ref().map(|b| b.iteration),
            best_skill: end.best_skill.clone(),
            num_exp,
            confirm_experiments,
            candidates_per_iteration: r.trials_run as f64
                / (iterations.max(1) as f64 * num_exp.max(1) as f64),
        };
        write_json(&dir.join(COMPLETE_FILE), &record)?;
        Ok((action, Some(record)))
    }

    /// Validates `behavior_file` (or skips when `out_file` exists with the same range).
    pub fn validate_file(
        &self,
        behavior_file: &Path,
        scenario: Scenario,
        out_file: &Path,
        plan: &Plan,
        training: Option<(u64, u64, usize)>,
    ) -> anyhow::Result<ValidationReport> {
        if let Some(v) = read_json::<ValidationReport>(out_file)
            && v.seeds == plan.validation_seeds
            && v.seed_base == plan.validation_seed_base
        {
            return Ok(v);
        }
        if let Some((seed, iterations, num_exp)) = training
            && validate::training_seeds_overlap(
                seed,
                iterations,
                num_exp,
                plan.validation_seed_base,
                plan.validation_seeds,
            )
        {
            anyhow::bail!(
                "validation seeds {}..+{} meet the training seeds of {}; choose another seed base",
                plan.validation_seed_base,
                plan.validation_seeds,
                behavior_file.display()
            );
        }
        let b = Behavior::load(behavior_file)
            .map_err(|e| anyhow::anyhow!("{}: {e}", behavior_file.display()))?;
        let v = validate(
            self.executor.clone(),
            &b,
            &behavior_file.display().to_string(),
            scenario,
            plan.validation_seeds,
            plan.validation_seed_base,
            true,
            self.threads.max(1) as usize,
            &[],
        );
        if let Some(p) = out_file.parent() {
            std::fs::create_dir_all(p)?;
        }
        write_json(out_file, &v)?;
        Ok(v)
    }

    /// The whole plan. Messages go to `log`.
    pub fn run_plan(
        &self,
        plan: &Plan,
        observer: &mut dyn Observer,
        log: &mut dyn FnMut(&str),
    ) -> anyhow::Result<PlanEnd> {
        std::fs::create_dir_all(&self.out)?;
        // A campaign continued across sittings must keep its budget and seeds (the skill
        // and algorithm selection may change: --only runs a part).
        if let Some(old) = read_json::<Plan>(&self.out.join("plan.json")) {
            let same = old.budget == plan.budget
                && old.first_seed == plan.first_seed
                && old.extra_seeds == plan.extra_seeds
                && old.top_algorithms == plan.top_algorithms
                && old.validation_seeds == plan.validation_seeds
                && old.validation_seed_base == plan.validation_seed_base
                && old.confirm_experiments == plan.confirm_experiments;
            if !same {
                anyhow::bail!(
                    "{}: this campaign was started with budget {:?}, seeds {}+{:?}, {} validation seeds from {}, confirmation experiments {}; continue it with the same settings or use another --out",
                    self.out.join("plan.json").display(),
                    old.budget,
                    old.first_seed,
                    old.extra_seeds,
                    old.validation_seeds,
                    old.validation_seed_base,
                    old.confirm_experiments
                        .map_or("as in the configs".to_string(), |k| k.to_string())
                );
            }
        }
        write_json(&self.out.join("plan.json"), plan)?;
        let mut records: Vec<RunRecord> = Vec::new();
        let do_run = |key: &RunKey,
                      records: &mut Vec<RunRecord>,
                      observer: &mut dyn Observer,
                      log: &mut dyn FnMut(&str)|
         -> anyhow::Result<bool> {
            let (action, rec) = self.run_one(key, observer)?;
            match (&action, &rec) {
                (RunAction::Skipped, Some(_)) => log(&format!(
                    "{}/{}: already complete, skipped",
                    key.skill.name(),
                    key.dir_name()
                )),
                (_, Some(r)) => log(&format!(
                    "{}/{}: {} iterations, {} trials in {:.1} s ({:.2} trials/s), best score {:?}",
                    key.skill.name(),
                    key.dir_name(),
                    r.iterations,
                    r.trials,
                    r.wall_time_s,
                    r.trials_per_s,
                    r.best_score
                )),
                (_, None) => {}
            }
            match rec {
                Some(r) => {
                    records.push(r);
                    Ok(true)
                }
                None => Ok(false),
            }
        };
        // Stage 1.
        for key in plan.stage1() {
            if !do_run(&key, &mut records, observer, log)? {
                return Ok(PlanEnd::Stopped(key));
            }
        }
        // Stage 2: more seeds for the best algorithms of each skill.
        for &skill in &plan.skills {
            for a in best_algorithms(&records, skill, plan.first_seed, plan.top_algorithms) {
                for &seed in &plan.extra_seeds {
                    let key = RunKey {
                        skill,
                        algorithm: a,
                        seed,
                        budget: plan.budget,
                        tag: String::new(),
                        confirm_experiments: plan.confirm_experiments,
                    };
                    if !do_run(&key, &mut records, observer, log)? {
                        return Ok(PlanEnd::Stopped(key));
                    }
                }
            }
        }
        // Stage 3: the thesis's budget once.
        if let Some((skill, a)) = plan.thesis_run {
            let key = RunKey {
                skill,
                algorithm: a,
                seed: plan.first_seed,
                budget: Budget::Thesis,
                tag: "thesis".into(),
                confirm_experiments: plan.confirm_experiments,
            };
            if !do_run(&key, &mut records, observer, log)? {
                return Ok(PlanEnd::Stopped(key));
            }
        }
        // Stage 4: validation of the originals and of every best skill.
        let mut validations: Vec<(String, ValidationReport)> = Vec::new();
        for &skill in &plan.skills {
            let setup = self.setup_for(&RunKey {
                skill,
                algorithm: AlgorithmName::Hc,
                seed: plan.first_seed,
                budget: Budget::Trials(1),
                tag: String::new(),
                confirm_experiments: plan.confirm_experiments,
            });
            let original = match setup {
                Ok((s, _)) => PathBuf::from(s.behavior_file),
                Err(e) => return Err(e),
            };
            let out = self.out.join(skill.name()).join("original-validation.json");
            if !out.exists() {
                log(&format!(
                    "{}: validating the original on {} seeds",
                    skill.name(),
                    plan.validation_seeds
                ));
            }
            let v = self.validate_file(&original, skill.scenario(), &out, plan, None)?;
            validations.push((format!("{}/original", skill.name()), v));
        }
        for r in &records {
            let Some(best) = &r.best_skill else { continue };
            if !r.dir.join(VALIDATION_FILE).exists() {
                log(&format!(
                    "{}/{}: validating the best skill on {} seeds",
                    r.key.skill.name(),
                    r.key.dir_name(),
                    plan.validation_seeds
                ));
            }
            let v = self.validate_file(
                best,
                r.key.skill.scenario(),
                &r.dir.join(VALIDATION_FILE),
                plan,
                Some((r.key.seed, r.iterations, r.num_exp + r.confirm_experiments)),
            )?;
            validations.push((format!("{}/{}", r.key.skill.name(), r.key.dir_name()), v));
        }
        // Stage 5: summary and report.
        let summary = report::Summary {
            plan: plan.clone(),
            runs: records,
            validations,
        };
        write_json(&self.out.join("summary.json"), &summary)?;
        std::fs::write(
            self.out.join("report.md"),
            report::markdown(&summary, &self.out),
        )?;
        log(&format!("report: {}", self.out.join("report.md").display()));
        Ok(PlanEnd::Complete)
    }
}

/// The `top` algorithms of `skill` with the lowest best score among `records` of `seed`
/// (ties: name order).
pub fn best_algorithms(
    records: &[RunRecord],
    skill: Skill,
    seed: u64,
    top: usize,
) -> Vec<AlgorithmName> {
    let mut v: Vec<(f64, AlgorithmName)> = records
        .iter()
        .filter(|r| r.key.skill == skill && r.key.seed == seed && r.key.tag.is_empty())
        .map(|r| (r.best_score.unwrap_or(f64::MAX), r.key.algorithm))
        .collect();
    v.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then_with(|| a.1.as_str().cmp(b.1.as_str()))
    });
    v.into_iter().take(top).map(|(_, a)| a).collect()
}

/// A session like [`run_session`] that stops (as Ctrl-C would) once `stop_at`
/// iterations of the run are done (tests of interrupted plans).
fn run_session_stopping(
    run: &mut Run,
    options: SessionOptions,
    stop_at: u64,
    observer: &mut dyn Observer,
) -> anyhow::Result<driver::DriveEnd> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()?;
    rt.block_on(async move {
        let coordinator = skillopt_net::Coordinator::bind(
            "127.0.0.1:0",
            options.token.clone(),
            options.coordinator,
        )
        .await?;
        let local = skillopt_net::spawn_local_workers(
            &coordinator,
            1,
            options.local_threads.max(1),
            options.executor.clone(),
        );
        let (_tx, rx) = tokio::sync::watch::channel(false);
        let mut drive = driver::DriveOptions::new(rx);
        drive.stop_at_iteration = Some(stop_at);
        let end = run.drive(&coordinator, drive, observer).await;
        coordinator.shutdown();
        let _ = local.join().await;
        Ok(end?)
    })
}

#[cfg(test)]
mod tests;
