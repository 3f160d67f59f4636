//! `bench-opt`: an algorithm on a standard test function over several seeds.

use serde::Serialize;

use crate::algorithm::{AlgorithmSpec, RunParams};
use crate::space::SearchSpace;
use crate::testfn::TestFunction;

#[derive(Debug, Clone, PartialEq)]
pub struct BenchSetup {
    pub algorithm: AlgorithmSpec,
    pub function: TestFunction,
    pub dim: usize,
    /// Solved when f < target.
    pub target: f64,
    /// Evaluations per seed.
    pub budget: u64,
    pub seeds: u64,
    /// Start point (x0, ..., x0).
    pub x0: f64,
    /// CMA-ES's sigma0, PSO's spread; the thesis algorithms change a variable by up to +-sigma0.
    pub sigma0: f64,
    /// The neighbourhood searches' batch (`numThread`).
    pub num_thread: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchReport {
    pub algorithm: String,
    pub function: String,
    pub dim: usize,
    pub target: f64,
    pub budget: u64,
    /// Evaluations until f < target, per seed (None: not within the budget).
    pub evaluations: Vec<Option<u64>>,
    /// Median over all seeds, unsolved ones counting as infinite (None when that is infinite).
    pub median_evaluations: Option<f64>,
    /// Best f per seed.
    pub best: Vec<f64>,
    pub solved: usize,
}

/// Runs seeds 1..=seeds.
pub fn run(setup: &BenchSetup) -> BenchReport {
    let mut evaluations = Vec::new();
    let mut best = Vec::new();
    for seed in 1..=setup.seeds {
        let (e, b) = run_seed(setup, seed);
        evaluations.push(e);
        best.push(b);
    }
    let mut sorted: Vec<f64> = evaluations
        .iter()
        .map(|e| e.map_or(f64::INFINITY, |v| v as f64))
        .collect();
    sorted.sort_by(f64::total_cmp);
    let median = if sorted.is_empty() {
        f64::INFINITY
    } else if sorted.len() % 2 == 1 {
        sorted[sorted.len() / 2]
    } else {
        0.5 * (sorted[sorted.len() / 2 - 1] + sorted[sorted.len() / 2])
    };
    BenchReport {
        algorithm: setup.algorithm.name().to_string(),
        function: format!("{:?}", setup.function).to_lowercase(),
        dim: setup.dim,
        target: setup.target,
        budget: setup.budget,
        solved: evaluations.iter().filter(|e| e.is_some()).count(),
        evaluations,
        median_evaluations: median.is_finite().then_some(median),
        best,
    }
}

/// One seed: (evaluations to reach the target, best value seen).
pub fn run_seed(setup: &BenchSetup, seed: u64) -> (Option<u64>, f64) {
    let space = SearchSpace::unbounded(setup.dim, setup.sigma0);
    let run = RunParams {
        seed,
        num_thread: setup.num_thread,
        n_max: None,
        sigma0: Some(setup.sigma0),
    };
    let mut alg = setup.algorithm.build(space, vec![setup.x0; setup.dim], run);
    let mut count = 0u64;
    let mut best = f64::INFINITY;
    while count < setup.budget && !alg.should_stop() {
        let batch = alg.ask(0);
        let mut scores = Vec::with_capacity(batch.len());
        for x in &batch {
            let f = setup.function.eval(x);
            count += 1;
            best = best.min(f);
            if f < setup.target {
                return (Some(count), best);
            }
            if count >= setup.budget {
                return (None, best);
            }
            scores.push(f);
        }
        alg.tell(&scores);
    }
    (None, best)
}
