//! `skillopt experiments [--plan quick|equal|full] [--only SKILL/ALGO]... [--out DIR]
//! [--resume]`: the chapter-6 campaign (`skillopt_campaign`,
//! docs/experiments.md). Every run is resumable; running the same command again skips
//! what is complete and continues what was interrupted.

use std::path::PathBuf;

use anyhow::{anyhow, bail};
use skillopt_campaign::{Plan, PlanEnd, Runner};
use skillopt_driver::{IterationEvent, Observer};

#[derive(clap::Args)]
pub struct Args {
    /// quick: ~300 trials per run (proves the pipeline); equal: 2,000 trials per run plus
    /// the thesis budget once (GetUpBack, hc); full: the thesis's budget for every run.
    #[arg(long, default_value = "equal")]
    plan: String,
    /// Only these SKILL/ALGO pairs (repeatable; `*` matches all), e.g. GetUpBack/hc.
    #[arg(long, value_name = "SKILL/ALGO")]
    only: Vec<String>,
    /// Continue a campaign whose OUT/PLAN already exists (skips complete runs, resumes
    /// interrupted ones). Without it, an existing OUT/PLAN is an error.
    #[arg(long)]
    resume: bool,
    /// Where the plan's directory goes (OUT/PLAN/).
    #[arg(long, default_value = "experiments")]
    out: PathBuf,
    /// Repository root (where configs/experiments/ is).
    #[arg(long, default_value = ".")]
    root: PathBuf,
    /// Trials at once [default: the cores this process may use].
    #[arg(long)]
    threads: Option<u32>,
    /// Replace the plan's trial budget per run (quick 300, equal 2,000).
    #[arg(long, value_name = "TRIALS")]
    budget_trials: Option<u64>,
    /// Replace the plan's number of validation seeds (quick 20, equal/full 100).
    #[arg(long, value_name = "N")]
    validation_seeds: Option<u32>,
    /// Also re-run the original and each new best with motion recording into trials.mcap.
    #[arg(long)]
    motion: bool,
    /// Robust scoring for every run: a would-be new best is re-run on K fresh experiments
    /// (0 = off) [default: each config's `[robust]`, off in configs/experiments/]. The
    /// confirmation trials count against the budget; run directories get `-confirmK`.
    #[arg(long, value_name = "K")]
    confirm_experiments: Option<usize>,
}

struct Lines {
    every: u64,
}

impl Observer for Lines {
    fn on_iteration(&mut self, e: &IterationEvent) {
        if e.iterations_done.is_multiple_of(self.every) {
            eprintln!(
                "  iteration {}: best score {:.4}, {} trials this session",
                e.iterations_done,
                e.best.as_ref().map_or(f64::NAN, |b| b.score),
                e.session_trials
            );
        }
    }
    fn message(&mut self, text: &str) {
        eprintln!("  {text}");
    }
}

pub fn run(args: Args, hooks: &crate::Hooks) -> anyhow::Result<()> {
    let mut plan = Plan::named(&args.plan)
        .ok_or_else(|| anyhow!("--plan {:?}: expected quick, equal or full", args.plan))?;
    plan.restrict(&args.only).map_err(|e| anyhow!(e))?;
    if let Some(t) = args.budget_trials {
        if t == 0 {
            bail!("--budget-trials 0: expected at least 1 trial per run");
        }
        plan.budget = skillopt_campaign::Budget::Trials(t);
    }
    plan.confirm_experiments = args.confirm_experiments;
    if let Some(n) = args.validation_seeds {
        if n == 0 {
            bail!("--validation-seeds 0: expected at least 1");
        }
        plan.validation_seeds = n;
    }
    if !args.root.join("configs/experiments").is_dir() {
        bail!(
            "{}: no configs/experiments/ here; run from the repository root or pass --root",
            args.root.display()
        );
    }
    let out = args.out.join(&plan.name);
    if out.join("plan.json").exists() && !args.resume {
        bail!(
            "{} holds a campaign already; continue it with --resume (complete runs are skipped)",
            out.display()
        );
    }
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get() as u32));
    let runner = Runner {
        root: args.root.clone(),
        out: out.clone(),
        executor: match &hooks.executor {
            Some(e) => e.clone(),
            None => std::sync::Arc::new(skillopt_trial::SimExecutor::new()),
        },
        threads,
        motion: if args.motion {
            skillopt_driver::motion::default_recorder()
        } else {
            None
        },
        thesis_motion: if hooks.executor.is_some() {
            None
        } else {
            skillopt_driver::motion::default_recorder()
        },
        stop_after_iterations: None,
        handle_ctrl_c: true,
    };
    eprintln!(
        "skillopt experiments: plan {} ({} skills x {} algorithms), {} trials at once, output {}",
        plan.name,
        plan.skills.len(),
        plan.algorithms.len(),
        threads,
        out.display()
    );
    let mut obs = Lines { every: 10 };
    let end = runner.run_plan(&plan, &mut obs, &mut |m| eprintln!("{m}"))?;
    match end {
        PlanEnd::Complete => {
            eprintln!(
                "plan {} complete: {}",
                plan.name,
                out.join("report.md").display()
            );
            Ok(())
        }
        PlanEnd::Stopped(key) => {
            eprintln!(
                "stopped in {}/{}; continue with the same command and --resume",
                key.skill.name(),
                key.dir_name()
            );
            std::process::exit(130);
        }
    }
}
