//! `skillopt-worker --connect host:port`: joins a running `skillopt optimize` (or any
//! `skillopt_net::Coordinator`), proves it holds the shared token, and runs
//! the trials it is given until the coordinator ends the run. See docs/distributed.md.

use std::process::ExitCode;
use std::time::Duration;

use clap::Parser;
use skillopt_net::{WorkerOptions, run_worker_blocking};

#[derive(Parser)]
#[command(
    name = "skillopt-worker",
    version,
    about = "Run skill trials for a skillopt coordinator"
)]
struct Args {
    /// The coordinator's address, as `skillopt optimize` prints it.
    #[arg(long, value_name = "HOST:PORT")]
    connect: String,
    /// The shared token. Prefer the environment variable or --token-file: a command
    /// line is visible to every user of the machine (`ps`).
    #[arg(
        long,
        env = "SKILLOPT_TOKEN",
        hide_env_values = true,
        required_unless_present = "token_file"
    )]
    token: Option<String>,
    /// File holding the shared token (its first line), e.g. the RUN_DIR/token that
    /// `skillopt optimize` writes; wins over SKILLOPT_TOKEN.
    #[arg(long, env = "SKILLOPT_TOKEN_FILE", value_name = "FILE")]
    token_file: Option<std::path::PathBuf>,
    /// Trials run at once [default: the cores this process may use].
    #[arg(long, value_name = "N")]
    threads: Option<u32>,
    /// Give up after this many seconds without reaching the coordinator (0: never).
    #[arg(long, value_name = "SECONDS", default_value_t = 120)]
    give_up_after: u64,
    /// Name shown in the coordinator's log [default: host:pid].
    #[arg(long)]
    name: Option<String>,
    /// Log level: error, warn, info, debug or trace.
    #[arg(long, env = "SKILLOPT_LOG", default_value = "info")]
    log: tracing::Level,
}

fn main() -> ExitCode {
    skillopt_cli::restore_sigpipe();
    let args = Args::parse();
    use std::io::IsTerminal;
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .with_max_level(args.log)
        .with_target(false)
        .init();
    let token =
        match skillopt_cli::token::given_token(args.token_file.as_deref(), args.token.as_deref()) {
            Ok(Some(t)) => t,
            Ok(None) => return fail(&"no token: set SKILLOPT_TOKEN or give --token-file FILE"),
            Err(e) => return fail(&format!("{e:#}")),
        };
    // available_parallelism honours CPU affinity and cgroup quotas, so under Slurm,
    // Kubernetes or HTCondor it is the CPUs granted to this job.
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get() as u32));
    let mut options = WorkerOptions::new(args.connect, token, threads);
    options.give_up_after =
        (args.give_up_after > 0).then(|| Duration::from_secs(args.give_up_after));
    if let Some(name) = args.name {
        options.name = name;
    }
    match run_worker_blocking(
        options,
        std::sync::Arc::new(skillopt_trial::SimExecutor::new()),
    ) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail(&e),
    }
}

fn fail(e: &dyn std::fmt::Display) -> ExitCode {
    eprintln!("skillopt-worker: error: {e}");
    ExitCode::FAILURE
}
