//! `skillopt pick RUN_DIR [--top 12] [--seeds 200] [--seed-base 3 x 2^40] [--threads N]
//! [--json]`: the run's best-scoring confirmed candidates re-played on fresh seeds, ranked
//! by their mean cost there; the best is written as `RUN_DIR/picked-<skill file>`
//! (`skillopt_campaign::pick`: why, in its module doc).

use std::path::PathBuf;
use std::sync::Arc;

use skillopt_trial::SimExecutor;

/// 3 x 2^40: past `skillopt validate`'s default range (2^40) and the 2^41 range the docs
/// validate on, so the seeds a pick is made on are not the ones its figure is quoted on.
pub const PICK_SEED_BASE: u64 = 3 << 40;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory of `skillopt optimize` (robust scoring on: its confirmed candidates).
    pub run_dir: PathBuf,
    /// How many of the run's best confirmed candidates to re-play.
    #[arg(long, default_value_t = 12)]
    pub top: usize,
    /// Fresh experiments per candidate.
    #[arg(long, default_value_t = 200)]
    pub seeds: u32,
    /// First seed of the fresh experiments [default: 3 x 2^40].
    #[arg(long, default_value_t = PICK_SEED_BASE)]
    pub seed_base: u64,
    /// Trials at once [default: the cores this process may use].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if args.seeds == 0 || args.top == 0 {
        anyhow::bail!("--seeds and --top: expected at least 1");
    }
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let report = skillopt_campaign::pick::pick(
        &args.run_dir,
        args.top,
        args.seeds,
        args.seed_base,
        threads,
        Arc::new(SimExecutor::new()),
    )
    .map_err(anyhow::Error::msg)?;
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
        return Ok(());
    }
    println!(
        "{}: {} confirmed candidates on {} seeds from {} (best first)",
        args.run_dir.display(),
        report.rows.len(),
        args.seeds,
        args.seed_base
    );
    println!("  iteration-candidate   run score  fresh cost        up  measure");
    for r in &report.rows {
        println!(
            "  {:>9}-{:<9} {:>10.3} {:>11.3} {:>5}/{:<4} {}",
            r.iteration,
            r.candidate,
            r.run_score,
            r.fresh_cost,
            r.successes,
            r.seeds,
            r.measure.map_or("-".into(), |m| format!("{m:.4}"))
        );
    }
    println!("picked: {}", report.file.display());
    Ok(())
}
