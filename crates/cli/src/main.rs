//! `skillopt`: the thin command-line front end. Each subcommand lives in its own
//! module under `cmd/` so the crates' owners can work on them independently.

use clap::{Parser, Subcommand};

mod cmd;

#[derive(Parser)]
#[command(
    name = "skillopt",
    version,
    about = "Simulate the RoboCup 3D Nao and optimize its skills"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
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
    /// The chapter-6 campaign: every algorithm x skill, validation, tables (resumable).
    Experiments(cmd::experiments::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Model(a) => cmd::model::run(a),
        Command::Bench(a) => cmd::bench_sim::run(a),
        Command::Run(a) => cmd::run::run(a),
        Command::BenchOpt(a) => cmd::bench_opt::run(a),
        Command::ConvertConfig(a) => cmd::convert_config::run(a),
        Command::Optimize(a) => cmd::optimize::run(a),
        Command::Validate(a) => cmd::validate::run(a),
        Command::Experiments(a) => cmd::experiments::run(a),
    };
    if let Err(e) = result {
        eprintln!("skillopt: error: {e:#}");
        std::process::exit(1);
    }
}
