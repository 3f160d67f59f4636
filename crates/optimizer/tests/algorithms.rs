//! Every algorithm on plain functions: it improves on its start, a seed reproduces a run bit for
//! bit, a checkpoint (JSON) taken mid-run resumes the identical trajectory, bounds hold.

use skillopt_optimizer::cmaes::CmaesParams;
use skillopt_optimizer::ga::GaParams;
use skillopt_optimizer::hc::HcParams;
use skillopt_optimizer::pso::PsoParams;
use skillopt_optimizer::sa::{SaParams, SimulatedAnnealing};
use skillopt_optimizer::tabu::TabuParams;
use skillopt_optimizer::{
    Algorithm, AlgorithmSpec, AlgorithmState, RunParams, SearchSpace, TestFunction,
};

fn specs() -> Vec<AlgorithmSpec> {
    vec![
        AlgorithmSpec::Hc(HcParams::default()),
        AlgorithmSpec::Hcr,
        AlgorithmSpec::Sa(SaParams {
            temperature: 1.0,
            cool: 0.95,
            restart: 20,
        }),
        AlgorithmSpec::Tabu(TabuParams {
            listsize: 200,
            ..TabuParams::default()
        }),
        AlgorithmSpec::Ga(GaParams {
            pop_size: 12,
            n_elite: 3,
            final_hc_iterations: 10,
            ..GaParams::default()
        }),
        AlgorithmSpec::Pso(PsoParams::default()),
        AlgorithmSpec::Cmaes(CmaesParams::default()),
    ]
}

fn run_params(seed: u64) -> RunParams {
    RunParams {
        seed,
        num_thread: 4,
        n_max: Some(60),
        sigma0: Some(0.5),
    }
}

fn f(x: &[f64]) -> f64 {
    TestFunction::Rosenbrock.eval(x) + TestFunction::Sphere.eval(x)
}

/// Runs `steps` ask/tell rounds and returns every asked batch.
fn trajectory(alg: &mut dyn Algorithm, steps: usize) -> Vec<Vec<Vec<f64>>> {
    let mut out = Vec::new();
    for _ in 0..steps {
        if alg.should_stop() {
            break;
        }
        let batch = alg.ask(0);
        let scores: Vec<f64> = batch.iter().map(|x| f(x)).collect();
        alg.tell(&scores);
        out.push(batch);
    }
    out
}

fn bits(t: &[Vec<Vec<f64>>]) -> Vec<u64> {
    t.iter().flatten().flatten().map(|v| v.to_bits()).collect()
}

#[test]
fn each_algorithm_improves_on_its_start() {
    let x0 = vec![-1.0, 1.5, 0.5, -0.5];
    let f0 = f(&x0);
    for spec in specs() {
        let mut alg = spec.build(SearchSpace::unbounded(4, 0.5), x0.clone(), run_params(7));
        trajectory(alg.as_mut(), 400);
        let (_, best) = alg.best().unwrap();
        assert!(
            best < 0.5 * f0,
            "{}: best {best} not well below the start's {f0}",
            spec.name()
        );
        assert!(alg.evaluations() > 0);
    }
}

#[test]
fn a_seed_reproduces_a_run_bit_for_bit_and_another_seed_differs() {
    for spec in specs() {
        let space = SearchSpace::unbounded(4, 0.5);
        let mut a = spec.build(space.clone(), vec![0.3; 4], run_params(11));
        let mut b = spec.build(space.clone(), vec![0.3; 4], run_params(11));
        let mut c = spec.build(space, vec![0.3; 4], run_params(12));
        let (ta, tb, tc) = (
            trajectory(a.as_mut(), 30),
            trajectory(b.as_mut(), 30),
            trajectory(c.as_mut(), 30),
        );
        assert_eq!(bits(&ta), bits(&tb), "{}", spec.name());
        assert_ne!(bits(&ta), bits(&tc), "{}: seed has no effect", spec.name());
    }
}

#[test]
fn a_checkpoint_taken_mid_run_resumes_the_same_trajectory() {
    for spec in specs() {
        let space = SearchSpace::unbounded(4, 0.5);
        let mut whole = spec.build(space.clone(), vec![0.3; 4], run_params(5));
        let full = trajectory(whole.as_mut(), 80);

        let mut first = spec.build(space, vec![0.3; 4], run_params(5));
        let mut part = trajectory(first.as_mut(), 37);
        let text = serde_json::to_string(&first.save()).unwrap();
        drop(first);
        let state: AlgorithmState = serde_json::from_str(&text).unwrap();
        let mut resumed = state.into_algorithm();
        part.extend(trajectory(resumed.as_mut(), 80 - 37));
        assert_eq!(
            bits(&part),
            bits(&full),
            "{}: resumed run diverged",
            spec.name()
        );
        assert_eq!(
            resumed.best().map(|(x, s)| (x.to_vec(), s.to_bits())),
            whole.best().map(|(x, s)| (x.to_vec(), s.to_bits())),
            "{}",
            spec.name()
        );
        assert_eq!(resumed.evaluations(), whole.evaluations());
    }
}

#[test]
fn a_checkpoint_with_an_outstanding_batch_expects_that_batch() {
    for spec in specs() {
        let mut a = spec.build(SearchSpace::unbounded(3, 0.5), vec![0.2; 3], run_params(3));
        trajectory(a.as_mut(), 5);
        let batch = a.ask(0);
        let saved = a.save().to_json();
        let mut b = AlgorithmState::from_json(saved).unwrap().into_algorithm();
        let scores: Vec<f64> = batch.iter().map(|x| f(x)).collect();
        a.tell(&scores);
        b.tell(&scores);
        assert_eq!(bits(&[a.ask(0)]), bits(&[b.ask(0)]), "{}", spec.name());
    }
}

#[test]
fn candidates_never_leave_the_bounds() {
    let lower = vec![-0.5, 0.0, 1.0];
    let upper = vec![0.5, 0.1, 3.0];
    let space =
        SearchSpace::new(lower.clone(), upper.clone(), vec![-2.0; 3], vec![2.0; 3]).unwrap();
    for spec in specs() {
        let mut alg = spec.build(
            space.clone(),
            vec![0.4, 0.05, 2.9],
            RunParams {
                sigma0: Some(2.0),
                ..run_params(9)
            },
        );
        // A function whose optimum lies outside the box pulls every algorithm against the walls.
        let g = |x: &[f64]| x.iter().map(|v| (v - 10.0).powi(2)).sum::<f64>();
        for _ in 0..60 {
            if alg.should_stop() {
                break;
            }
            let batch = alg.ask(0);
            for x in &batch {
                assert!(space.contains(x), "{}: {x:?} outside the box", spec.name());
            }
            let s: Vec<f64> = batch.iter().map(|x| g(x)).collect();
            alg.tell(&s);
        }
        let (x, _) = alg.best().unwrap();
        assert!(
            x[0] > 0.3 && x[2] > 2.8,
            "{}: did not push against the upper bounds: {x:?}",
            spec.name()
        );
    }
}

#[test]
fn neighbourhood_searches_score_the_start_first_then_batches_of_num_thread() {
    for spec in &specs()[..4] {
        let mut alg = spec.build(SearchSpace::unbounded(5, 1.0), vec![1.0; 5], run_params(1));
        let first = alg.ask(0);
        assert_eq!(first, vec![vec![1.0; 5]], "{}", spec.name());
        alg.tell(&[f(&first[0])]);
        let batch = alg.ask(0);
        assert_eq!(batch.len(), 4, "{}: numThread neighbours", spec.name());
        for x in &batch {
            let changed = x.iter().filter(|v| **v != 1.0).count();
            assert!(
                changed <= 1,
                "{}: a neighbour changes one variable: {x:?}",
                spec.name()
            );
            assert!(
                x.iter().all(|v| (v - 1.0).abs() <= 1.0),
                "{}: within the change range",
                spec.name()
            );
        }
        alg.tell(&[0.0; 4]);
        assert_eq!(alg.ask(7).len(), 7, "{}: an explicit n wins", spec.name());
    }
}

#[test]
fn should_stop_after_n_max_iterations() {
    for spec in specs() {
        let mut alg = spec.build(
            SearchSpace::unbounded(3, 0.5),
            vec![0.5; 3],
            RunParams {
                n_max: Some(5),
                ..run_params(2)
            },
        );
        let rounds = trajectory(alg.as_mut(), 1000).len();
        assert!(alg.should_stop(), "{}", spec.name());
        match spec.name() {
            // + 1 for the start point's batch
            "hc" | "hcr" | "sa" | "tabu" => assert_eq!(rounds, 6, "{}", spec.name()),
            // 5 generations then final hill climbing on 3 elites x 10 iterations
            "ga" => assert_eq!(rounds, 5 + 3 * 10),
            _ => assert_eq!(rounds, 5, "{}", spec.name()),
        }
    }
}

#[test]
fn sa_acceptance_is_eq_4_1() {
    // P = exp((E(CS) - E(NS)) / T)
    assert!(
        (SimulatedAnnealing::acceptance_probability(10.0, 12.0, 4.0) - (-0.5f64).exp()).abs()
            < 1e-15
    );
    assert!(SimulatedAnnealing::acceptance_probability(10.0, 9.0, 1.0) > 1.0);
    // A hot SA accepts worse moves, a cold one never does: from the minimum of the sphere no
    // neighbour is better, so the current solution moves only by eq. 4.1's acceptance.
    let moves = |temperature: f64| {
        let p = SaParams {
            temperature,
            cool: 0.95,
            restart: 1000,
        };
        let mut sa = SimulatedAnnealing::new(
            p,
            SearchSpace::unbounded(2, 1.0),
            vec![0.0; 2],
            RunParams {
                num_thread: 3,
                ..run_params(4)
            },
        );
        let mut moves = 0;
        for _ in 0..100 {
            let before = sa.current().0.to_vec();
            let b = sa.ask(0);
            let s: Vec<f64> = b.iter().map(|x| TestFunction::Sphere.eval(x)).collect();
            sa.tell(&s);
            if sa.current().0 != before.as_slice() {
                moves += 1;
            }
        }
        moves
    };
    let (hot, cold) = (moves(1e6), moves(1e-9));
    assert!(hot > 80, "a hot SA accepts almost every move: {hot}");
    assert_eq!(cold, 0, "a cold SA accepts no worse move");
}

#[test]
fn ga_keeps_the_elite_without_re_evaluating_it() {
    let spec = AlgorithmSpec::Ga(GaParams {
        pop_size: 10,
        n_elite: 4,
        ..GaParams::default()
    });
    let mut alg = spec.build(SearchSpace::unbounded(3, 0.5), vec![0.5; 3], run_params(8));
    let first = alg.ask(0);
    assert_eq!(first.len(), 10);
    assert_eq!(
        first[0],
        vec![0.5; 3],
        "the original is a member of the initial population"
    );
    let s: Vec<f64> = first.iter().map(|x| f(x)).collect();
    alg.tell(&s);
    // eq. 6.2: afterwards only popSize - nElite solutions are tested per generation
    for _ in 0..5 {
        let b = alg.ask(0);
        assert_eq!(b.len(), 6);
        let s: Vec<f64> = b.iter().map(|x| f(x)).collect();
        alg.tell(&s);
    }
    assert_eq!(alg.evaluations(), 10 + 5 * 6);
}

#[test]
fn tabu_avoids_visited_solutions_and_tabu_directions() {
    use skillopt_optimizer::tabu::TabuSearch;
    let space = SearchSpace::unbounded(2, 1.0);
    let mut t = TabuSearch::new(
        TabuParams::default(),
        space,
        vec![2.0; 2],
        RunParams {
            num_thread: 3,
            ..run_params(6)
        },
    );
    let b = t.ask(0);
    t.tell(&[TestFunction::Sphere.eval(&b[0])]);
    for _ in 0..30 {
        let b = t.ask(0);
        // no new candidate may lie in the cell of a visited solution (resolution 1 % of width 2)
        for x in &b {
            assert!(
                !t.visited.contains(&t.cell(x)),
                "{x:?} is a visited solution"
            );
        }
        let s: Vec<f64> = b.iter().map(|x| TestFunction::Sphere.eval(x)).collect();
        t.tell(&s);
    }
    assert!(
        !t.tabu_directions.is_empty(),
        "improvements leave their inverse direction tabu"
    );
}

#[test]
fn hc_steps_grow_after_improvements_and_shrink_after_failures() {
    use skillopt_optimizer::hc::HillClimb;
    let mut h = HillClimb::new(
        HcParams { acceleration: 2.0 },
        SearchSpace::unbounded(1, 1.0),
        vec![5.0],
        RunParams {
            num_thread: 1,
            ..run_params(1)
        },
    );
    let b = h.ask(0);
    h.tell(&[TestFunction::Sphere.eval(&b[0])]);
    assert_eq!(h.step[0], 0.5);
    let b = h.ask(0);
    let better = TestFunction::Sphere.eval(&b[0]) < 25.0;
    h.tell(&[TestFunction::Sphere.eval(&b[0])]);
    assert_eq!(h.step[0], if better { 1.0 } else { 0.25 });
}

/// CMA-ES samples each variable in proportion to its change range (a skill mixes slot
/// durations, width 0.8 s, with joint angles, width 10 deg): one sigma in mixed units made
/// the first GetUpBack samples 14 s long get-ups.
#[test]
fn cmaes_steps_follow_each_variables_change_range() {
    let space = SearchSpace::new(
        vec![f64::NEG_INFINITY; 2],
        vec![f64::INFINITY; 2],
        vec![-5.0, -0.4],
        vec![5.0, 0.4],
    )
    .unwrap();
    let run = RunParams {
        seed: 3,
        num_thread: 4,
        n_max: Some(10),
        sigma0: None,
    };
    let mut alg = AlgorithmSpec::Cmaes(CmaesParams {
        popsize: Some(400),
        ..CmaesParams::default()
    })
    .build(space, vec![10.0, 1.0], run);
    let xs = alg.ask(0);
    let sd = |k: usize, centre: f64| {
        (xs.iter().map(|x| (x[k] - centre).powi(2)).sum::<f64>() / xs.len() as f64).sqrt()
    };
    let (sd_angle, sd_delta) = (sd(0, 10.0), sd(1, 1.0));
    let ratio = sd_angle / sd_delta;
    // Widths 10 and 0.8: ratio 12.5; the mean width is 5.2, sigma0 = 5.2 / 4 = 1.3.
    assert!(
        (10.0..15.0).contains(&ratio),
        "{sd_angle} / {sd_delta} = {ratio}"
    );
    assert!((2.0..3.0).contains(&sd_angle), "{sd_angle}");
}
