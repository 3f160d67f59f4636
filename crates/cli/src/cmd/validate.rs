//! `skillopt validate BEHAVIOR.xml --scenario S [--seeds 100] [--seed-base B] [--threads N]
//! [--noise on|off] [--json]`: the skill on N fresh seeds (noise on), in parallel, with its
//! success rate (no fall) and the mean and spread of its measure
//! (`skillopt_campaign::validate`; seed scheme in docs/experiments.md).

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
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let report = validate(
        Arc::new(SimExecutor::new()),
        &behavior,
        &args.behavior.display().to_string(),
        args.scenario,
        args.seeds,
        args.seed_base,
        args.noise == OnOff::On,
        threads,
    );
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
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
        println!("  {n} over all (no timeouts): {}", s(report.secondary_all));
    }
    println!(
        "  {:.1} s wall, {:.2} trials/s",
        report.wall_s, report.trials_per_s
    );
    Ok(())
}
