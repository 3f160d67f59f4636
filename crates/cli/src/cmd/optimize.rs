//! `skillopt optimize [CONFIG]`: the main job. Starts the coordinator (loopback unless
//! `--listen`), one local worker with a slot per core (`--local-workers`), and drives
//! the optimizer (`skillopt_driver`); remote `skillopt-worker`s may join.
//! Without CONFIG it runs the built-in demonstration, `configs/demo.toml`.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, bail};
use skillopt_driver::session::{SessionOptions, run_session};
use skillopt_driver::{
    self as driver, BehaviorSource, EndReason, IterationEvent, Observer, Run, RunSetup,
};
use skillopt_net::{CoordinatorOptions, Token, TrialExecutor};
use skillopt_output::{Progress, ProgressMode, RunSummary, progress::ProgressUpdate};

/// The demonstration's config and skill, embedded so `skillopt optimize` works from any
/// directory.
const DEMO_CONFIG: &str = include_str!("../../../../configs/demo.toml");
const DEMO_CONFIG_NAME: &str = "configs/demo.toml";
const DEMO_BEHAVIOR: &str = include_str!("../../../../behaviors/thesis/original/GetUpBack.xml");
const DEMO_BEHAVIOR_NAME: &str = "behaviors/thesis/original/GetUpBack.xml";

#[derive(clap::Args)]
pub struct Args {
    /// Optimizer config (TOML, docs/optimizers.md). Without it: a short demonstration
    /// (the built-in configs/demo.toml).
    #[arg(value_name = "CONFIG")]
    config: Option<PathBuf>,
    /// Run seed (replaces the config's `seed`); trials' seeds derive from it.
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// The robot the skill is for (nao or t1). The behaviour's dialect decides (a
    /// robot="T1" file is the T1's); given, it must agree.
    #[arg(long, value_enum)]
    robot: Option<super::model::RobotArg>,
    /// Algorithm (replaces the config's): hc, hcr, sa, tabu, ga, pso, cmaes.
    #[arg(long, value_name = "A")]
    algorithm: Option<String>,
    /// Iterations (replaces the config's `n_max`; generations for ga/pso/cmaes).
    #[arg(long, value_name = "N")]
    iterations: Option<u64>,
    /// Robust scoring: fresh experiments a would-be new best is re-run on before it is
    /// accepted (replaces the config's `[robust] confirm_experiments`; 0 turns it off).
    #[arg(long, value_name = "K")]
    confirm_experiments: Option<usize>,
    /// End the run after the first iteration that brings its trials (confirmation trials
    /// included) to at least N: equal trial budgets with and without robust scoring.
    #[arg(long, value_name = "N")]
    max_trials: Option<u64>,
    /// Trials run at once in this process [default: the cores this process may use].
    /// 0: only remote workers (`skillopt-worker --connect`) run trials.
    #[arg(long, value_name = "N")]
    local_workers: Option<u32>,
    /// Where the coordinator listens for workers. The default is loopback only; use e.g.
    /// 0.0.0.0:7878 to take workers from other machines (the token keeps strangers out).
    #[arg(long, value_name = "ADDR", default_value = "127.0.0.1:0")]
    listen: String,
    /// File holding the shared secret workers must prove they hold (its first line).
    /// Or the environment variable SKILLOPT_TOKEN. Neither given: one is generated and
    /// written to RUN_DIR/token (mode 0600); workers are told that file's path.
    #[arg(long, env = "SKILLOPT_TOKEN_FILE", value_name = "FILE")]
    token_file: Option<PathBuf>,
    /// Run directory [default: runs/CONFIG_NAME-UTC_TIME].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Continue an interrupted run from its directory's checkpoint (same result as if it
    /// had never stopped). Takes no CONFIG, --seed, --algorithm, --iterations or --out.
    #[arg(long, value_name = "RUN_DIR", conflicts_with_all = ["config", "seed", "algorithm", "iterations", "out", "confirm_experiments", "max_trials"])]
    resume: Option<PathBuf>,
    /// Do not re-run the original and each new best with motion recording for trials.mcap.
    #[arg(long)]
    no_motion: bool,
    /// Play the experiments of the physics variant `server` (`[robust] physics`) on N local
    /// official servers this process starts (loopback): RCSSServerMJ for the T1 (rcsssmj
    /// 0.2.1 installed), SimSpark for the Nao (rcssserver3d built, ../shared/simspark/); the
    /// other experiments stay on skillopt's simulator. docs/optimizers.md, "Physics-robust
    /// scoring".
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=64))]
    servers: Option<u32>,
    /// With --servers, the T1's: the first server's agent port; its monitor is the next, the
    /// second server's agent the one after, and so on (SimSpark picks free ports itself).
    #[arg(
        long,
        value_name = "PORT",
        default_value_t = 36700,
        requires = "servers"
    )]
    server_base_port: u16,
    /// With --servers: a fresh server after this many trials [default: 100 for the T1's
    /// RCSSServerMJ, which grows over a session's life (docs/t1.md); 5 for the Nao's SimSpark,
    /// whose 0.7.3 aborts after about seven agent reconnects].
    #[arg(long, value_name = "N", requires = "servers")]
    server_batch: Option<u32>,
    /// Log level of the network layer: error, warn, info, debug or trace.
    #[arg(long, env = "SKILLOPT_LOG", default_value = "warn")]
    log: tracing::Level,
}

/// Progress display + log lines, fed by the driver.
struct Display {
    progress: Option<Progress>,
}

impl Observer for Display {
    fn on_iteration(&mut self, e: &IterationEvent) {
        if let Some(p) = self.progress.as_mut() {
            p.update(&ProgressUpdate {
                iterations_done: e.iterations_done,
                best_score: e.best.as_ref().map(|b| b.score),
                trials_done: e.session_trials,
            });
        }
    }

    fn message(&mut self, text: &str) {
        match self.progress.as_mut() {
            Some(p) => p.println(text),
            None => eprintln!("{text}"),
        }
    }
}

pub fn run(args: Args, hooks: &crate::Hooks) -> anyhow::Result<()> {
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_max_level(args.log)
        .with_target(false)
        .init();

    let mut run = open_run(&args)?;
    if run.algorithm_finished() {
        eprintln!(
            "{}: the run is already complete ({} iterations); results are in {}",
            run.dir().display(),
            run.iterations_done(),
            run.dir().join(driver::RunDir::RESULTS).display()
        );
        return Ok(());
    }
    let (token, join_token) = token_and_join_hint(&args, &run)?;
    let local_threads = match args.local_workers {
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get() as u32),
    };
    let on_server = run
        .config()
        .robust
        .physics
        .iter()
        .any(|v| v == skillopt_trial::physics::SERVER_VARIANT);
    match (on_server, args.servers) {
        (true, None) => bail!(
            "{}: `[robust] physics` has `server` (experiments on the official server): give --servers N to start N local {} servers for them",
            run.setup().config_file,
            super::server_pool::server_name(run.setup().robot)
        ),
        (false, Some(n)) => bail!(
            "--servers {n}: {} plays no experiment on the server (add `server` to `[robust] physics`)",
            run.setup().config_file
        ),
        _ => {}
    }
    let pool = match args.servers {
        Some(n) => Some(Arc::new(
            super::server_pool::ServerPool::local(
                run.setup().robot,
                n,
                args.server_base_port,
                args.server_batch
                    .unwrap_or(super::server_pool::ServerPool::default_batch(
                        run.setup().robot,
                    )),
                super::server_pool::OnServerError::FailTrial,
                "optimize",
            )
            .with_context(|| format!("--servers {n}: the first server did not start"))?,
        )),
        None => None,
    };
    let inner: Arc<dyn TrialExecutor> = match (&hooks.executor, &pool) {
        (Some(e), _) => e.clone(),
        (None, Some(p)) => Arc::new(super::server_pool::Routed {
            sim: skillopt_trial::SimExecutor::new(),
            pool: p.clone(),
        }),
        (None, None) => Arc::new(skillopt_trial::SimExecutor::new()),
    };
    let motion = if args.no_motion || hooks.executor.is_some() {
        None
    } else {
        driver::motion::default_recorder()
    };
    let total = run.total_iterations();
    let mut display = Display {
        progress: Some(progress_for(total)),
    };
    print_start(&run, total);
    let options = SessionOptions {
        listen: args.listen.clone(),
        token,
        local_threads,
        executor: inner,
        motion,
        coordinator: CoordinatorOptions::default(),
        handle_ctrl_c: true,
    };
    let report = run_session(
        &mut run,
        options,
        |addr| print_listening(addr, &join_token, local_threads),
        &mut display,
    )?;
    let end = &report.end;
    let summary = RunSummary::from_results(&end.results, Some(end.dir.clone()));
    let progress = display.progress.take().expect("still there");
    progress.finish(&summary);
    print_end(&run, &report);
    match end.reason {
        EndReason::Finished => Ok(()),
        EndReason::Stopped => {
            eprintln!(
                "stopped after {} of {total} iterations; continue with: skillopt optimize --resume {}",
                run.iterations_done(),
                end.dir.display()
            );
            std::process::exit(130);
        }
    }
}

/// The run: new (config + overrides, or the built-in demonstration) or resumed
/// (everything from the checkpoint).
fn open_run(args: &Args) -> anyhow::Result<Run> {
    if let Some(dir) = &args.resume {
        if !dir.is_dir() {
            bail!("--resume {}: no such run directory", dir.display());
        }
        return Ok(Run::resume(dir, driver::default_codec)?);
    }
    let (text, file, behavior) = match &args.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read config {}", path.display()))?;
            (text, path.display().to_string(), BehaviorSource::FromConfig)
        }
        None => (
            DEMO_CONFIG.to_string(),
            DEMO_CONFIG_NAME.to_string(),
            BehaviorSource::Text {
                name: DEMO_BEHAVIOR_NAME.into(),
                xml: DEMO_BEHAVIOR.into(),
            },
        ),
    };
    let mut setup = RunSetup::new(
        &text,
        &file,
        behavior,
        args.seed,
        args.algorithm.as_deref(),
        args.iterations,
    )?;
    if let Some(r) = args.robot {
        let want = match r {
            super::model::RobotArg::Nao => skillopt_trial::Robot::Nao,
            super::model::RobotArg::T1 => skillopt_trial::Robot::T1,
        };
        if want != setup.robot {
            bail!(
                "--robot {want}: the behaviour {} is written for the {} (a T1 behaviour has robot=\"T1\")",
                setup.behavior_file,
                setup.robot
            );
        }
    }
    setup.confirm_experiments = args.confirm_experiments;
    if args.max_trials == Some(0) {
        bail!("--max-trials 0: expected at least 1 trial");
    }
    setup.max_trials = args.max_trials;
    let dir = match &args.out {
        Some(d) => d.clone(),
        None => driver::new_run_dir(Path::new("runs"), &setup.name)?,
    };
    Ok(Run::create(setup, &dir, driver::default_codec)?)
}

/// The shared token (from `--token-file`/`SKILLOPT_TOKEN_FILE` or `SKILLOPT_TOKEN`, never a
/// command line, which `ps` shows to every user; else generated and written to
/// RUN_DIR/token, mode 0600) and how workers get it, for the join hint: never the token.
fn token_and_join_hint(args: &Args, run: &Run) -> anyhow::Result<(Token, String)> {
    let env_token = std::env::var("SKILLOPT_TOKEN").ok();
    let given = crate::token::given_token(args.token_file.as_deref(), env_token.as_deref())?;
    Ok(match (given, &args.token_file) {
        (Some(t), Some(f)) => (t, format!("SKILLOPT_TOKEN_FILE={}", f.display())),
        (Some(t), None) => (t, "SKILLOPT_TOKEN=<the token>".to_string()),
        (None, _) => {
            let t = Token::generate();
            let f = crate::token::write_token_file(run.dir(), &t)?;
            (t, format!("SKILLOPT_TOKEN_FILE={}", f.display()))
        }
    })
}

/// A progress bar on a terminal, else a line every 5 % of the iterations.
fn progress_for(total: u64) -> Progress {
    if std::io::stderr().is_terminal() {
        Progress::new(total)
    } else {
        Progress::with_mode(
            total,
            ProgressMode::Lines {
                every_iterations: (total / 20).clamp(1, 50),
                out: Box::new(std::io::stderr()),
            },
        )
    }
}

fn print_start(run: &Run, total: u64) {
    let setup = run.setup();
    eprintln!(
        "skillopt optimize: {} ({} on {}, scenario {}, seed {}, {}), run directory {}",
        setup.config_file,
        run.config().algorithm.name(),
        setup.behavior_file,
        setup.scenario,
        setup.seed,
        run.codec().describe(),
        run.dir().display()
    );
    if run.iterations_done() > 0 {
        eprintln!(
            "resuming after iteration {} of {total}",
            run.iterations_done() - 1
        );
    }
}

fn print_listening(addr: std::net::SocketAddr, join_token: &str, local_threads: u32) {
    eprintln!("coordinator listening on {addr}");
    // The token itself is never printed: where it is, or that the environment has it.
    eprintln!("workers join with: {join_token} skillopt-worker --connect {addr}");
    if !addr.ip().is_loopback() {
        eprintln!(
            "(reachable from other machines: they connect to this host's address, port {})",
            addr.port()
        );
    }
    if local_threads == 0 {
        eprintln!("no local workers (--local-workers 0): waiting for remote workers");
    }
}

/// The session's result: best, throughput, CPU shares, where the outputs are.
fn print_end(run: &Run, report: &skillopt_driver::session::SessionReport) {
    let end = &report.end;
    if let Some(b) = &end.best {
        eprintln!(
            "best: score {:.6} at iteration {} (candidate {}), {} {}",
            b.score,
            b.iteration,
            b.candidate,
            run.measure_name(),
            b.measure.map_or("-".into(), |m| format!("{m:.4}"))
        );
    }
    if let Some(p) = &end.best_skill {
        eprintln!("best skill: {}", p.display());
    }
    eprintln!(
        "this session: {} trials in {:.1} s ({:.2} trials/s)",
        end.session_trials,
        report.wall_s,
        end.session_trials as f64 / report.wall_s.max(1e-9)
    );
    if let Some(own) = report.coordinator_cpu_s() {
        let mut line = format!(
            "CPU: local trials {:.2} s, motion re-runs {:.2} s, coordinator and networking {own:.2} s",
            report.trial_cpu_s, report.motion_cpu_s
        );
        // A share of a near-zero trial time (remote workers only, stand-in trials) says nothing.
        if report.trial_cpu_s >= 1.0 {
            line.push_str(&format!(
                " ({:.2} % of the trials')",
                100.0 * own / report.trial_cpu_s
            ));
        }
        if let Some(rss) = report.peak_rss_bytes {
            line.push_str(&format!("; peak memory {:.1} MB", rss as f64 / 1e6));
        }
        eprintln!("{line}");
    }
    eprintln!(
        "outputs in {}: results.json, {}, score.png/svg, measure.png/svg, trials.mcap, checkpoint.json",
        end.dir.display(),
        driver::RunDir::best_skill_file(&run.setup().behavior_file)
    );
}
