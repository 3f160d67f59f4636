//! The genetic algorithm as the thesis implements it (5.6.5):
//!
//! 1-2. the initial population is the original plus `popSize - 1` copies with large random
//!      mutations: every gene changes by a uniform value in the change range times
//!      `ChangeMultiplier` (appendix C);
//! 3. each generation: (a) evaluate the members without a score (the elite keep theirs, eq. 6.2);
//!    (b) rank, the best `nElite` are the elite; (c) roulette-wheel selection (weights
//!    `worst - score`, lower score = larger slice) of parents for `popSize - nElite` children;
//!    (d) uniform crossover (each gene from the second parent with probability `pCrossover`),
//!    the children replace the least fit; (e) single-point mutation: with probability `pMutate`
//!    a child has one random gene changed by a uniform value in its change range;
//! 4. after `nMax` generations, hill climbing (`hcr`, `final_hc_iterations` iterations of the
//!    batch size) on each of the `nElite` best, one after another.

use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, new_rng, sanitize};
use crate::hc::HillClimbRandom;
use crate::neighbour::uniform;
use crate::space::SearchSpace;
use rand_chacha::ChaCha8Rng;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaParams {
    /// Population size (`popSize`; 24 in tables 6.1 and 6.6).
    pub pop_size: usize,
    /// Members kept unchanged each generation (`nElite`; 6 for the get-ups, 4 side walk).
    pub n_elite: usize,
    /// Probability that a child gets a single-point mutation (`pMutate`; 0.5).
    pub p_mutate: f64,
    /// Probability that a gene comes from the second parent (`pCrossover`; 0.2).
    pub p_crossover: f64,
    /// Scale of the initial mutations (`ChangeMultiplier`; the thesis gives no value, ours: 3).
    #[serde(default = "default_change_multiplier")]
    pub change_multiplier: f64,
    /// Hill-climbing iterations per elite member after the last generation (ours; thesis: unstated).
    #[serde(default = "default_final_hc")]
    pub final_hc_iterations: u64,
}

fn default_change_multiplier() -> f64 {
    3.0
}

fn default_final_hc() -> u64 {
    20
}

impl Default for GaParams {
    fn default() -> Self {
        Self {
            pop_size: 24,
            n_elite: 6,
            p_mutate: 0.5,
            p_crossover: 0.2,
            change_multiplier: default_change_multiplier(),
            final_hc_iterations: default_final_hc(),
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
enum Phase {
    Evolving,
    /// Hill climbing on elite member `index` (of the final ranking).
    Polishing {
        elite: Vec<(Vec<f64>, f64)>,
        index: usize,
        hc: Box<HillClimbRandom>,
    },
    Done,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Genetic {
    pub params: GaParams,
    space: SearchSpace,
    run: RunParams,
    rng: ChaCha8Rng,
    population: Vec<Vec<f64>>,
    scores: Vec<Option<f64>>,
    /// Indices of the members in the outstanding batch.
    pending: Vec<usize>,
    phase: Phase,
    generation: u64,
    evaluations: u64,
    best: Option<(Vec<f64>, f64)>,
}

impl Genetic {
    pub fn new(params: GaParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        let mut rng = new_rng(run.seed);
        let pop_size = params.pop_size.max(2);
        let mut population = vec![x0.clone()];
        for _ in 1..pop_size {
            let mut x = x0.clone();
            for (i, v) in x.iter_mut().enumerate() {
                *v += params.change_multiplier
                    * uniform(&mut rng, space.change_min[i], space.change_max[i]);
            }
            space.clamp(&mut x);
            population.push(x);
        }
        Self {
            params,
            space,
            run,
            rng,
            scores: vec![None; population.len()],
            population,
            pending: Vec::new(),
            phase: Phase::Evolving,
            generation: 0,
            evaluations: 0,
            best: None,
        }
    }

    fn note(&mut self, x: &[f64], s: f64) {
        if self.best.as_ref().is_none_or(|(_, b)| s < *b) {
            self.best = Some((x.to_vec(), s));
        }
    }

    /// Members sorted best first (stable: equal scores keep their order).
    fn ranking(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.population.len()).collect();
        idx.sort_by(|a, b| {
            let (sa, sb) = (self.scores[*a].unwrap(), self.scores[*b].unwrap());
            sa.total_cmp(&sb)
        });
        idx
    }

    // `!(total > 0.0)` on purpose: it is also true for NaN.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn roulette(&mut self, ranked: &[usize]) -> usize {
        let worst = self.scores[*ranked.last().unwrap()].unwrap();
        let weights: Vec<f64> = ranked
            .iter()
            .map(|i| worst - self.scores[*i].unwrap())
            .collect();
        let total: f64 = weights.iter().sum();
        if !(total > 0.0) || !total.is_finite() {
            return ranked[self.rng.random_range(0..ranked.len())];
        }
        let mut r = self.rng.random::<f64>() * total;
        for (k, w) in weights.iter().enumerate() {
            if r < *w {
                return ranked[k];
            }
            r -= w;
        }
        ranked[0]
    }

    fn next_generation(&mut self) {
        let ranked = self.ranking();
        let n_elite = self.params.n_elite.min(self.population.len());
        let mut population: Vec<Vec<f64>> = ranked[..n_elite]
            .iter()
            .map(|i| self.population[*i].clone())
            .collect();
        let mut scores: Vec<Option<f64>> =
            ranked[..n_elite].iter().map(|i| self.scores[*i]).collect();
        while population.len() < self.population.len() {
            let a = self.roulette(&ranked);
            let b = self.roulette(&ranked);
            let mut child = self.population[a].clone();
            for (g, v) in child.iter_mut().enumerate() {
                if self.rng.random::<f64>() < self.params.p_crossover {
                    *v = self.population[b][g];
                }
            }
            if self.rng.random::<f64>() < self.params.p_mutate {
                let g = self.rng.random_range(0..child.len());
                child[g] += uniform(
                    &mut self.rng,
                    self.space.change_min[g],
                    self.space.change_max[g],
                );
            }
            self.space.clamp(&mut child);
            population.push(child);
            scores.push(None);
        }
        self.population = population;
        self.scores = scores;
    }

    fn start_polishing(&mut self, index: usize, elite: Vec<(Vec<f64>, f64)>) {
        if index >= elite.len() || self.params.final_hc_iterations == 0 {
            self.phase = Phase::Done;
            return;
        }
        let run = RunParams {
            seed: self.rng.random(),
            n_max: Some(self.params.final_hc_iterations),
            ..self.run
        };
        let mut hc = HillClimbRandom::new(self.space.clone(), elite[index].0.clone(), run);
        hc.l.current_score = Some(elite[index].1);
        self.phase = Phase::Polishing {
            elite,
            index,
            hc: Box::new(hc),
        };
    }
}

impl Algorithm for Genetic {
    fn name(&self) -> &'static str {
        "ga"
    }

    fn ask(&mut self, n: usize) -> Vec<Vec<f64>> {
        match &mut self.phase {
            Phase::Evolving => {
                self.pending = (0..self.population.len())
                    .filter(|i| self.scores[*i].is_none())
                    .collect();
                self.pending
                    .iter()
                    .map(|i| self.population[*i].clone())
                    .collect()
            }
            Phase::Polishing { hc, .. } => hc.ask(n),
            Phase::Done => Vec::new(),
        }
    }

    fn tell(&mut self, scores: &[f64]) {
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let mut finished_hc = None;
        match &mut self.phase {
            Phase::Evolving => {
                check_tell("ga", self.pending.len(), scores.len());
                let pending = std::mem::take(&mut self.pending);
                for (i, s) in pending.iter().zip(&scores) {
                    self.scores[*i] = Some(*s);
                    let x = self.population[*i].clone();
                    self.note(&x, *s);
                }
                self.evaluations += scores.len() as u64;
                self.generation += 1;
                if self.run.n_max.is_some_and(|n| self.generation >= n) {
                    let ranked = self.ranking();
                    let elite: Vec<(Vec<f64>, f64)> = ranked
                        .iter()
                        .take(self.params.n_elite)
                        .map(|i| (self.population[*i].clone(), self.scores[*i].unwrap()))
                        .collect();
                    self.start_polishing(0, elite);
                } else {
                    self.next_generation();
                }
            }
            Phase::Polishing { elite, index, hc } => {
                hc.tell(&scores);
                self.evaluations += scores.len() as u64;
                if let Some((x, s)) = hc.best() {
                    let (x, s) = (x.to_vec(), s);
                    if self.best.as_ref().is_none_or(|(_, b)| s < *b) {
                        self.best = Some((x, s));
                    }
                }
                if hc.should_stop() {
                    finished_hc = Some((std::mem::take(elite), *index + 1));
                }
            }
            Phase::Done => check_tell("ga", 0, scores.len()),
        }
        if let Some((elite, next)) = finished_hc {
            self.start_polishing(next, elite);
        }
    }

    fn best(&self) -> Option<(&[f64], f64)> {
        self.best.as_ref().map(|(x, s)| (x.as_slice(), *s))
    }

    fn should_stop(&self) -> bool {
        matches!(self.phase, Phase::Done)
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn iteration(&self) -> u64 {
        self.generation
    }

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Ga(self.clone())
    }
}
