//! The bench-opt table of docs/optimizers.md: every algorithm on the four functions, through
//! the same `bench::run` that `skillopt bench-opt` calls.
//! `cargo run --release -p skillopt-optimizer --example bench_table`

use skillopt_optimizer::bench::{BenchSetup, run};
use skillopt_optimizer::{AlgorithmSpec, TestFunction};

fn main() {
    let rows: [(TestFunction, f64, f64, u64); 5] = [
        (TestFunction::Sphere, 0.1, 0.5, 100_000),
        (TestFunction::Ellipsoid, 0.1, 0.5, 100_000),
        (TestFunction::Rosenbrock, 0.1, 0.5, 100_000),
        (TestFunction::Rastrigin, 0.1, 0.5, 100_000),
        (TestFunction::Rastrigin, 3.0, 2.0, 400_000),
    ];
    for name in AlgorithmSpec::NAMES {
        for (function, x0, sigma0, budget) in rows {
            let mut algorithm = AlgorithmSpec::default_for(name).unwrap();
            if let AlgorithmSpec::Sa(p) = &mut algorithm {
                p.temperature = 1.0;
            }
            let setup = BenchSetup {
                algorithm,
                function,
                dim: 10,
                target: 1e-8,
                budget,
                seeds: 15,
                x0,
                sigma0,
                num_thread: 4,
            };
            let t = std::time::Instant::now();
            let r = run(&setup);
            let mut best = r.best.clone();
            best.sort_by(f64::total_cmp);
            println!(
                "| {name} | {:?} | {x0} | {sigma0} | {budget} | {}/15 | {} | {:.3e} | {:.1} s |",
                function,
                r.solved,
                r.median_evaluations
                    .map_or("-".into(), |m| format!("{m:.0}")),
                best[7],
                t.elapsed().as_secs_f64()
            );
        }
    }
}
