//! CMA-ES against the published figures (anchors.md: pycma 4.6 needs a median of 4,990
//! evaluations on 10-D Rosenbrock from x0 = 0.1, sigma0 = 0.5; Hansen's ellipsoid ~6-7k at 10-D).

use skillopt_optimizer::bench::{BenchSetup, run};
use skillopt_optimizer::cmaes::Cmaes;
use skillopt_optimizer::cmaes::CmaesParams;
use skillopt_optimizer::{Algorithm, AlgorithmSpec, RunParams, SearchSpace, TestFunction};

fn setup(
    function: TestFunction,
    dim: usize,
    seeds: u64,
    budget: u64,
    x0: f64,
    sigma0: f64,
) -> BenchSetup {
    BenchSetup {
        algorithm: AlgorithmSpec::Cmaes(CmaesParams::default()),
        function,
        dim,
        target: 1e-8,
        budget,
        seeds,
        x0,
        sigma0,
        num_thread: 1,
    }
}

#[test]
fn rosenbrock_10d_median_within_6000_evaluations_over_15_seeds() {
    let r = run(&setup(TestFunction::Rosenbrock, 10, 15, 100_000, 0.1, 0.5));
    eprintln!("rosenbrock 10-D: {:?}", r.evaluations);
    assert_eq!(r.solved, 15, "{r:?}");
    let median = r.median_evaluations.unwrap();
    assert!(median <= 6000.0, "median {median} evaluations: {r:?}");
}

#[test]
fn ellipsoid_10d_like_published_cmaes() {
    // Hansen's classic figure for the 10-D ellipsoid (condition 1e6, x0 = 1, sigma0 = 1, f < 1e-10)
    // is about 6,000 evaluations without active CMA; active CMA (the default) is faster.
    let mut classic = setup(TestFunction::Ellipsoid, 10, 5, 20_000, 1.0, 1.0);
    classic.target = 1e-10;
    let active = classic.clone();
    classic.algorithm = AlgorithmSpec::Cmaes(CmaesParams {
        active: false,
        ..CmaesParams::default()
    });
    let rc = run(&classic);
    let ra = run(&active);
    eprintln!(
        "ellipsoid 10-D classic: {:?}, active: {:?}",
        rc.evaluations, ra.evaluations
    );
    assert_eq!((rc.solved, ra.solved), (5, 5), "{rc:?} {ra:?}");
    let (mc, ma) = (
        rc.median_evaluations.unwrap(),
        ra.median_evaluations.unwrap(),
    );
    assert!((5000.0..=7500.0).contains(&mc), "classic median {mc}");
    assert!(
        ma < 0.85 * mc,
        "active median {ma} should beat classic {mc}"
    );
}

#[test]
fn rastrigin_needs_restarts_with_growing_population() {
    // From x0 = 3 (far from the optimum, many local minima between) a run with the default
    // lambda = 10 ends in a local minimum; IPOP restarts with doubled populations reach the
    // global one, as in Auger & Hansen 2005.
    let dim = 10;
    let mut solved = 0;
    for seed in 1..=5 {
        let space = SearchSpace::unbounded(dim, 2.0);
        let run = RunParams {
            seed,
            sigma0: Some(2.0),
            ..RunParams::default()
        };
        let mut cma = Cmaes::new(CmaesParams::default(), space, vec![3.0; dim], run);
        let f = |x: &[f64]| TestFunction::Rastrigin.eval(x);
        let mut reached = false;
        while !cma.should_stop() && cma.evaluations() < 400_000 {
            let xs = cma.ask(0);
            let fs: Vec<f64> = xs.iter().map(|x| f(x)).collect();
            cma.tell(&fs);
            if cma.best().unwrap().1 < 1e-8 {
                reached = true;
                break;
            }
        }
        eprintln!(
            "rastrigin 10-D seed {seed}: reached {reached} after {} evaluations, {} restarts, lambda {}",
            cma.evaluations(),
            cma.restarts_done,
            cma.strategy.lambda
        );
        if reached {
            solved += 1;
            assert!(
                cma.restarts_done >= 1 && cma.strategy.lambda > 10,
                "solved without a restart"
            );
        }
    }
    assert!(solved >= 4, "only {solved}/5 solved");
}
