//! `skillopt bench-opt`: an optimizer on a standard test function over several seeds.

use anyhow::{Context, bail};
use skillopt_optimizer::bench::{BenchSetup, run as run_bench};
use skillopt_optimizer::{AlgorithmSpec, TestFunction};

#[derive(clap::Args)]
pub struct Args {
    /// hc, hcr, sa, tabu, ga, pso or cmaes (default parameters; the thesis's table 6.1 where
    /// it has them, except sa's temperature, which is scaled to the function: see --temperature).
    #[arg(long)]
    algorithm: String,
    /// sphere, rosenbrock, rastrigin or ellipsoid.
    #[arg(long)]
    function: String,
    #[arg(long, default_value_t = 10)]
    dim: usize,
    /// Solved when f < target.
    #[arg(long, default_value_t = 1e-8)]
    target: f64,
    /// Evaluations per seed.
    #[arg(long, default_value_t = 100_000)]
    budget: u64,
    /// Seeds 1..=K.
    #[arg(long, default_value_t = 15)]
    seeds: u64,
    /// Start point (V, ..., V).
    #[arg(long, default_value_t = 0.1)]
    x0: f64,
    /// CMA-ES's sigma0 / PSO's spread; the thesis algorithms change a variable by up to +-S.
    #[arg(long, default_value_t = 0.5)]
    sigma0: f64,
    /// Batch of the neighbourhood searches (the thesis's numThread).
    #[arg(long, default_value_t = 4)]
    num_thread: usize,
    /// Simulated annealing's initial temperature (table 6.1's 450 is on the get-up's score scale).
    #[arg(long, default_value_t = 1.0)]
    temperature: f64,
    /// Print the report as one JSON object (otherwise a short summary).
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let mut algorithm = AlgorithmSpec::default_for(&a.algorithm).with_context(|| {
        format!(
            "unknown --algorithm {:?}, expected one of {:?}",
            a.algorithm,
            AlgorithmSpec::NAMES
        )
    })?;
    if let AlgorithmSpec::Sa(p) = &mut algorithm {
        p.temperature = a.temperature;
    }
    let function = TestFunction::from_name(&a.function).with_context(|| {
        format!(
            "unknown --function {:?}, expected one of {:?}",
            a.function,
            TestFunction::NAMES
        )
    })?;
    if a.dim == 0 {
        bail!("--dim must be at least 1");
    }
    if a.sigma0.is_nan() || a.sigma0 <= 0.0 {
        bail!("--sigma0 must be > 0");
    }
    let setup = BenchSetup {
        algorithm,
        function,
        dim: a.dim,
        target: a.target,
        budget: a.budget,
        seeds: a.seeds,
        x0: a.x0,
        sigma0: a.sigma0,
        num_thread: a.num_thread,
    };
    let report = run_bench(&setup);
    if a.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        let median = report
            .median_evaluations
            .map_or("-".to_string(), |m| format!("{m}"));
        let mut best = report.best.clone();
        best.sort_by(f64::total_cmp);
        println!(
            "{} on {}-D {}: solved {}/{} (f < {:e}), median evaluations {}, median best f {:e}",
            report.algorithm,
            report.dim,
            report.function,
            report.solved,
            report.evaluations.len(),
            report.target,
            median,
            best.get(best.len() / 2).copied().unwrap_or(f64::NAN)
        );
    }
    Ok(())
}
