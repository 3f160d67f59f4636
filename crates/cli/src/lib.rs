//! `skillopt`: the thin command-line front end. Each subcommand lives in its own
//! module under `cmd/` so the crates' owners can work on them independently.
//!
//! A library so that tests can run the very commands of the binary in-process with
//! [`Hooks`] (e.g. a stand-in trial executor from the test kit); the production binary
//! passes [`Hooks::default`], so no test executor is reachable from its command line.

use std::sync::Arc;

use clap::{Parser, Subcommand};
use skillopt_net::TrialExecutor;

pub mod cmd;
pub mod token;

/// What a caller of [`run`] may replace (tests only; the binary uses the defaults).
#[derive(Clone, Default)]
pub struct Hooks {
    /// Run every trial with this executor instead of the simulator; motion re-runs for
    /// trials.mcap are then off (they need the simulator).
    pub executor: Option<Arc<dyn TrialExecutor>>,
}

#[derive(Parser)]
#[command(
    name = "skillopt",
    version,
    about = "Simulate the RoboCup 3D Nao and optimize its skills"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Print the loaded robot model (masses, joints, limits).
    Model(cmd::model::Args),
    /// Benchmarks: `bench sim` measures the simulator's speed.
    Bench(cmd::bench_sim::Args),
    /// Run one skill on the simulator and print the experiment data.
    Run(cmd::run::Args),
    /// Run an optimizer on a standard test function (sphere, rosenbrock, ...).
    BenchOpt(cmd::bench_opt::Args),
    /// Convert a thesis-style `key = value;` optimizer config into TOML.
    ConvertConfig(cmd::convert_config::Args),
    /// Optimize a skill (the main job). Without a config: a short demonstration.
    Optimize(cmd::optimize::Args),
    /// Run a skill on N fresh seeds: success rate and the spread of its measure.
    Validate(cmd::validate::Args),
    /// Re-play a run's best confirmed candidates on fresh seeds and keep the best there.
    Pick(cmd::pick::Args),
    /// The chapter-6 campaign: every algorithm x skill, validation, tables (resumable).
    Experiments(cmd::experiments::Args),
    /// skillopt's Nao against SimSpark's golden traces: tables and side-by-side plots.
    Fidelity(cmd::fidelity::Args),
    /// Serve skillopt's simulator behind SimSpark's protocol (agents train on it unchanged).
    Serve(cmd::serve::Args),
}

/// Runs one parsed command line.
pub fn run(cli: Cli, hooks: &Hooks) -> anyhow::Result<()> {
    match cli.command {
        Command::Model(a) => cmd::model::run(a),
        Command::Bench(a) => cmd::bench_sim::run(a),
        Command::Run(a) => cmd::run::run(a),
        Command::BenchOpt(a) => cmd::bench_opt::run(a),
        Command::ConvertConfig(a) => cmd::convert_config::run(a),
        Command::Optimize(a) => cmd::optimize::run(a, hooks),
        Command::Validate(a) => cmd::validate::run(a),
        Command::Pick(a) => cmd::pick::run(a),
        Command::Experiments(a) => cmd::experiments::run(a, hooks),
        Command::Fidelity(a) => cmd::fidelity::run(a),
        Command::Serve(a) => cmd::serve::run(a),
    }
}

/// The binary's `main`: parses the process's arguments, runs the command, prints an error
/// as one line and exits 1.
pub fn main_with(hooks: &Hooks) {
    restore_sigpipe();
    let cli = Cli::parse();
    if let Err(e) = run(cli, hooks) {
        eprintln!("skillopt: error: {e:#}");
        std::process::exit(1);
    }
}

/// Lets a closed pipe end the process quietly (`skillopt model --json | head`), as it
/// does for other command-line tools: Rust ignores SIGPIPE, which turns the next write
/// into an error and `println!` into a panic with a backtrace.
pub fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to the default at the start of `main`,
    // before any thread is started; no handler is installed.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
