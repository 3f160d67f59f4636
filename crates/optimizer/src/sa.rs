//! Simulated annealing as the thesis implements it (5.6.3):
//!
//! 1-3. the original is the current and the best solution; the temperature is `temperature`.
//! 4. each iteration: `numThread` neighbours of the current solution are evaluated;
//!    (c) if the best of them is better than the best found, it becomes the best and the current
//!        solution, and the temperature cools (`T *= cool`);
//!    (d) otherwise one random member of the batch is accepted as the current solution with the
//!        probability of eq. 4.1, `exp((E(CS) - E(NS)) / T)` (>= 1 when it is better than CS);
//!    (e) after `restart` iterations without a new best, the search restarts from the best.

use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, sanitize};
use crate::hc::{Local, local_search_accessors};
use crate::neighbour::argmin;
use crate::space::SearchSpace;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaParams {
    /// Initial temperature (`temperature`; table 6.1: 450, table 6.6: 150).
    pub temperature: f64,
    /// Cooling factor applied at every new best solution (`cool`; 0.95).
    pub cool: f64,
    /// Iterations without a new best before returning to the best (`restart`/`saRestart`; 30).
    pub restart: u64,
}

impl Default for SaParams {
    fn default() -> Self {
        Self {
            temperature: 450.0,
            cool: 0.95,
            restart: 30,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SimulatedAnnealing {
    pub params: SaParams,
    pub(crate) l: Local,
    pub temperature: f64,
    pub best: Vec<f64>,
    pub best_score: Option<f64>,
    pub since_best: u64,
}

impl SimulatedAnnealing {
    pub fn new(params: SaParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        Self {
            temperature: params.temperature,
            params,
            best: x0.clone(),
            best_score: None,
            since_best: 0,
            l: Local::new(space, x0, run),
        }
    }

    /// The current solution (the one neighbours are made from) and its score.
    pub fn current(&self) -> (&[f64], Option<f64>) {
        (&self.l.current, self.l.current_score)
    }

    /// Eq. 4.1.
    pub fn acceptance_probability(current: f64, candidate: f64, temperature: f64) -> f64 {
        ((current - candidate) / temperature).exp()
    }
}

impl Algorithm for SimulatedAnnealing {
    fn name(&self) -> &'static str {
        "sa"
    }

    fn ask(&mut self, n: usize) -> Vec<Vec<f64>> {
        self.l.ask_random_neighbours(n)
    }

    fn tell(&mut self, scores: &[f64]) {
        if self.l.tell_start("sa", scores) {
            self.best_score = self.l.current_score;
            return;
        }
        check_tell("sa", self.l.pending.len(), scores.len());
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let b = argmin(&scores);
        let best_score = self.best_score.expect("start scored");
        if scores[b] < best_score {
            self.best = self.l.pending[b].x.clone();
            self.best_score = Some(scores[b]);
            self.l.current = self.best.clone();
            self.l.current_score = Some(scores[b]);
            self.temperature *= self.params.cool;
            self.since_best = 0;
        } else {
            let r = self.l.rng.random_range(0..scores.len());
            let p = Self::acceptance_probability(
                self.l.current_score.expect("start scored"),
                scores[r],
                self.temperature,
            );
            if p > self.l.rng.random::<f64>() {
                self.l.current = self.l.pending[r].x.clone();
                self.l.current_score = Some(scores[r]);
            }
            self.since_best += 1;
            if self.since_best >= self.params.restart {
                self.l.current = self.best.clone();
                self.l.current_score = self.best_score;
                self.since_best = 0;
            }
        }
        self.l.evaluations += scores.len() as u64;
        self.l.iteration += 1;
        self.l.pending.clear();
    }

    fn best(&self) -> Option<(&[f64], f64)> {
        self.best_score.map(|s| (self.best.as_slice(), s))
    }

    local_search_accessors!(counters);

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Sa(self.clone())
    }
}
