//! `skillopt validate BEHAVIOR.xml --scenario S [--seeds 100] [--seed-base B] [--threads N]
//! [--noise on|off] [--json]`: the skill on N fresh seeds (noise on), in parallel, with its
//! success rate (no fall) and the mean and spread of its measure
//! (`skillopt_campaign::validate`; seed scheme in docs/experiments.md).
//!
//! `--robot t1 --server HOST:PORT --protocol rcssservermj [--monitor HOST:PORT]`: the same
//! validation of a T1 behaviour on a running RCSSServerMJ, the seeds one after another
//! through one session (`run_mj::server_trial`: the local T1 trial's flow on the server;
//! each trial starts with a beam, which resets the robot). `--start-server` starts rcsssmj
//! itself on those (loopback) ports, and with `--server-batch N` a fresh server every N
//! seeds, `--servers N` N of them side by side (`server_pool`). Reconnecting to one server
//! is not offered: rcsssmj 0.2.1 degrades over rejoins
//! (its memory grows ~30 MB per join, and a monitor that disconnects while the server
//! sends kills its simulation thread; docs/t1.md). A server that fails is an error, not a
//! failed trial.

use std::path::PathBuf;
use std::sync::Arc;

use skillopt_campaign::validate::{VALIDATION_SEED_BASE, validate};
use skillopt_skills::Behavior;
use skillopt_trial::{Scenario, SimExecutor};

use super::run::OnOff;

#[derive(clap::Args)]
pub struct Args {
    /// The behaviour file (2010 or 2023 dialect).
    pub behavior: PathBuf,
    /// Experiment set-up: getup-back, getup-front, side-left, side-right, rotate-left-40, ...
    #[arg(long, value_parser = parse_scenario)]
    pub scenario: Scenario,
    /// Number of experiments (seeds seed-base .. seed-base + N - 1).
    #[arg(long, default_value_t = 100)]
    pub seeds: u32,
    /// First seed; the default 2^40 lies outside every optimizer run's training seeds
    /// (docs/experiments.md).
    #[arg(long, default_value_t = VALIDATION_SEED_BASE)]
    pub seed_base: u64,
    /// Trials at once [default: the cores this process may use].
    #[arg(long)]
    pub threads: Option<usize>,
    /// SimSpark-like noise.
    #[arg(long, value_enum, default_value_t = OnOff::On)]
    pub noise: OnOff,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Play every seed on this physics variant of skillopt's sim (docs/optimizers.md,
    /// "Physics-robust scoring"), e.g. `rapier` (rapier's own settings, the Nao's default up
    /// to session 11; the default is SimSpark-like: docs/fidelity.md) or `armature_0.001`;
    /// repeat to spread the seeds over several.
    #[arg(long, value_name = "VARIANT", conflicts_with = "server")]
    pub physics: Vec<String>,
    /// The robot (a T1-dialect behaviour plays the T1 either way; checked against the file).
    #[arg(long, value_enum)]
    pub robot: Option<super::model::RobotArg>,
    /// Validate on a running server at this agent address instead of skillopt's sim
    /// (with --protocol rcssservermj and --robot t1).
    #[arg(long, value_name = "HOST:PORT")]
    pub server: Option<String>,
    /// The server's monitor (default: the agent port + 1).
    #[arg(long, value_name = "HOST:PORT", requires = "server")]
    pub monitor: Option<String>,
    /// The server's protocol with --server (only rcssservermj here).
    #[arg(long, value_enum, requires = "server")]
    pub protocol: Option<super::run::Protocol>,
    /// With --server: start rcsssmj (`python3 -m rcsssmj`, or $RCSSSMJ_PYTHON) on its
    /// loopback ports for this validation, stopped at the end.
    #[arg(long, requires = "server")]
    pub start_server: bool,
    /// With --start-server: a fresh server every N seeds [default: one for all].
    #[arg(long, value_name = "N", requires = "start_server")]
    pub server_batch: Option<u32>,
    /// With --start-server: N servers side by side (agent and monitor ports counted up by 2
    /// from the given ones), a seed on each at once [default: 1].
    #[arg(long, value_name = "N", requires = "start_server", value_parser = clap::value_parser!(u32).range(1..=64))]
    pub servers: Option<u32>,
}

fn parse_scenario(s: &str) -> Result<Scenario, String> {
    s.parse()
        .map_err(|e: skillopt_trial::UnknownScenario| e.to_string())
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if args.seeds == 0 {
        anyhow::bail!("--seeds 0: expected at least 1 experiment");
    }
    let behavior = Behavior::load(&args.behavior)?;
    let is_t1 = behavior.dialect == skillopt_skills::Dialect::T1;
    if let Some(r) = args.robot
        && is_t1 != (r == super::model::RobotArg::T1)
    {
        anyhow::bail!(
            "{}: a {} behaviour, but --robot {}",
            args.behavior.display(),
            if is_t1 { "T1" } else { "Nao" },
            if is_t1 { "nao" } else { "t1" }
        );
    }
    for v in &args.physics {
        if is_t1 {
            super::physics_arg(Some(v), skillopt_trial::physics::parse_t1_variant)?;
        } else {
            super::physics_arg(Some(v), skillopt_trial::physics::parse_variant)?;
        }
    }
    let report = if let Some(server) = &args.server {
        if args.protocol != Some(super::run::Protocol::Rcssservermj) || !is_t1 {
            anyhow::bail!(
                "validate --server plays a T1 behaviour on RCSSServerMJ: give --robot t1 --protocol rcssservermj and a T1 file"
            );
        }
        validate_on_server(&args, &behavior, server)?
    } else {
        validate_on_sim(&args, &behavior)
    };
    print_report(&args, &report)
}

fn validate_on_sim(
    args: &Args,
    behavior: &Behavior,
) -> skillopt_campaign::validate::ValidationReport {
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    validate(
        Arc::new(SimExecutor::new()),
        behavior,
        &args.behavior.display().to_string(),
        args.scenario,
        args.seeds,
        args.seed_base,
        args.noise == OnOff::On,
        threads,
        &args.physics,
    )
}

/// The seeds on the server(s), through `validate`'s own bookkeeping: one thread per server
/// (`server_pool`: each its own session; a server that fails stops the validation with its
/// error).
fn validate_on_server(
    args: &Args,
    behavior: &Behavior,
    server: &str,
) -> anyhow::Result<skillopt_campaign::validate::ValidationReport> {
    use super::server_pool::{OnServerError, ServerPool, SlotServer};
    let monitor = match &args.monitor {
        Some(m) => m.clone(),
        None => super::run_mj::monitor_next_to(server)?,
    };
    let n = args.servers.unwrap_or(1);
    // clap: --servers requires --start-server, so a running server is always one slot.
    let servers = if args.start_server {
        super::server_pool::local_mj_slots(n, loopback_port(server)?, loopback_port(&monitor)?)?
    } else {
        vec![SlotServer::Remote {
            agent: server.to_string(),
            monitor: monitor.clone(),
        }]
    };
    let pool = Arc::new(ServerPool::new(
        skillopt_trial::Robot::T1,
        servers,
        args.server_batch.unwrap_or(0),
        OnServerError::Stop,
        "validate",
    )?);
    let report = validate(
        pool.clone(),
        behavior,
        &args.behavior.display().to_string(),
        args.scenario,
        args.seeds,
        args.seed_base,
        args.noise == OnOff::On,
        n as usize,
        // The server plays its own physics.
        &[],
    );
    pool.shutdown();
    if let Some(f) = pool.fatal() {
        anyhow::bail!("{f}");
    }
    Ok(report)
}

/// The port of a loopback `HOST:PORT` (a server this process starts listens on loopback).
fn loopback_port(addr: &str) -> anyhow::Result<u16> {
    let (host, port) = addr
        .rsplit_once(':')
        .ok_or_else(|| anyhow::anyhow!("{addr}: expected HOST:PORT"))?;
    if !matches!(host, "127.0.0.1" | "localhost") {
        anyhow::bail!(
            "--start-server starts rcsssmj on loopback: give --server 127.0.0.1:PORT, not {addr}"
        );
    }
    port.parse()
        .map_err(|_| anyhow::anyhow!("{addr}: expected a port number after `:`"))
}

fn print_report(
    args: &Args,
    report: &skillopt_campaign::validate::ValidationReport,
) -> anyhow::Result<()> {
    if args.json {
        println!("{}", serde_json::to_string(report)?);
        return Ok(());
    }
    let s = |x: Option<skillopt_campaign::validate::Spread>| {
        x.map_or("-".to_string(), |s| {
            format!("{:.4} ± {:.4} (n = {})", s.mean, s.std, s.n)
        })
    };
    println!(
        "{} on {} ({} seeds from {}, noise {}):",
        report.behavior,
        report.scenario,
        report.seeds,
        report.seed_base,
        if report.noise { "on" } else { "off" }
    );
    if !report.physics.is_empty() {
        println!("  physics: {}", report.physics.join(", "));
    }
    println!(
        "  success (no fall, no timeout): {}/{} = {:.1} %  (falls {}, timeouts {}, failed trials {})",
        report.successes,
        report.seeds,
        100.0 * report.success_rate,
        report.falls,
        report.timeouts,
        report.failed
    );
    println!(
        "  {} over successes: {}",
        report.measure,
        s(report.measure_success)
    );
    println!(
        "  {} over all (no timeouts): {}",
        report.measure,
        s(report.measure_all)
    );
    if let Some(n) = &report.secondary_measure {
        // A get-up's up time exists only for the experiments that got up.
        let over = if n == "up_time_s" {
            "the experiments up"
        } else {
            "all (no timeouts)"
        };
        println!("  {n} over {over}: {}", s(report.secondary_all));
    }
    println!(
        "  {:.1} s wall, {:.2} trials/s",
        report.wall_s, report.trials_per_s
    );
    Ok(())
}
