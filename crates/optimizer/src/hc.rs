//! Hill climbing, the thesis's two variants (5.6.2):
//!
//! * `hc` (HillClimb): the change of a variable grows by the `acceleration` factor after it gave
//!   a better solution and shrinks by it after it did not. Each variable has its own step length
//!   (starting at a quarter of its change width); a neighbour changes one random variable by
//!   +-step (random sign, or the sign that last improved it).
//! * `hcr` (HillClimbRandom): the change is always uniform in `[minChange, maxChange]`.
//!
//! Both: 1. the original is the current solution; 2. each iteration makes `numThread` neighbours
//! (one random variable each), evaluates them, and the best replaces the current solution if it
//! is better.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, new_rng, sanitize};
use crate::neighbour::{Move, apply_change, argmin, random_neighbour};
use crate::space::SearchSpace;

/// The `Algorithm` accessors every search built on [`Local`] (a field `l`) shares. hc, hcr and
/// tabu report the current point as the best (they only ever move to a better one);
/// `local_search_accessors!(counters)` leaves `best` out for sa, which keeps its best apart
/// from the current point.
macro_rules! local_search_accessors {
    () => {
        fn best(&self) -> Option<(&[f64], f64)> {
            self.l.current_score.map(|s| (self.l.current.as_slice(), s))
        }

        local_search_accessors!(counters);
    };
    (counters) => {
        fn should_stop(&self) -> bool {
            self.l.done()
        }

        fn evaluations(&self) -> u64 {
            self.l.evaluations
        }

        fn iteration(&self) -> u64 {
            self.l.iteration
        }
    };
}
pub(crate) use local_search_accessors;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HcParams {
    /// Factor by which a variable's step grows after an improvement (and shrinks after a
    /// failure). Not in the thesis's appendix C (it names no value); 1.2 is the classic choice.
    #[serde(default = "default_acceleration")]
    pub acceleration: f64,
}

fn default_acceleration() -> f64 {
    1.2
}

impl Default for HcParams {
    fn default() -> Self {
        Self {
            acceleration: default_acceleration(),
        }
    }
}

/// State shared by the neighbourhood searches: the current solution and the outstanding batch.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Local {
    pub space: SearchSpace,
    pub run: RunParams,
    pub rng: ChaCha8Rng,
    pub current: Vec<f64>,
    /// None until the start point has been scored.
    pub current_score: Option<f64>,
    pub pending: Vec<Move>,
    pub awaiting_start: bool,
    pub iteration: u64,
    pub evaluations: u64,
}

impl Local {
    pub fn new(space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        Self {
            space,
            run,
            rng: new_rng(run.seed),
            current: x0,
            current_score: None,
            pending: Vec::new(),
            awaiting_start: false,
            iteration: 0,
            evaluations: 0,
        }
    }

    /// The start point's batch if it is not scored yet.
    pub fn ask_start(&mut self) -> Option<Vec<Vec<f64>>> {
        if self.current_score.is_none() {
            self.awaiting_start = true;
            self.pending.clear();
            return Some(vec![self.current.clone()]);
        }
        None
    }

    /// Takes the start point's score if that was the outstanding batch.
    pub fn tell_start(&mut self, name: &str, scores: &[f64]) -> bool {
        if self.awaiting_start {
            check_tell(name, 1, scores.len());
            self.current_score = Some(sanitize(scores[0]));
            self.awaiting_start = false;
            self.evaluations += 1;
            return true;
        }
        false
    }

    pub fn batch_size(&self, n: usize) -> usize {
        if n == 0 {
            self.run.num_thread.max(1)
        } else {
            n
        }
    }

    pub fn pending_xs(&self) -> Vec<Vec<f64>> {
        self.pending.iter().map(|m| m.x.clone()).collect()
    }

    /// The thesis's neighbourhood ask (5.6.2-5.6.3): the start point first, then `n` copies
    /// of the current solution with one random variable changed by a random step.
    pub fn ask_random_neighbours(&mut self, n: usize) -> Vec<Vec<f64>> {
        if let Some(b) = self.ask_start() {
            return b;
        }
        self.pending = (0..self.batch_size(n))
            .map(|_| random_neighbour(&self.space, &self.current, 1.0, &mut self.rng))
            .collect();
        self.pending_xs()
    }

    pub fn done(&self) -> bool {
        self.run.n_max.is_some_and(|n| self.iteration >= n)
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HillClimbRandom {
    pub(crate) l: Local,
}

impl HillClimbRandom {
    pub fn new(space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        Self {
            l: Local::new(space, x0, run),
        }
    }
}

impl Algorithm for HillClimbRandom {
    fn name(&self) -> &'static str {
        "hcr"
    }

    fn ask(&mut self, n: usize) -> Vec<Vec<f64>> {
        self.l.ask_random_neighbours(n)
    }

    fn tell(&mut self, scores: &[f64]) {
        if self.l.tell_start("hcr", scores) {
            return;
        }
        let l = &mut self.l;
        check_tell("hcr", l.pending.len(), scores.len());
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let b = argmin(&scores);
        if scores[b] < l.current_score.expect("start scored") {
            l.current = l.pending[b].x.clone();
            l.current_score = Some(scores[b]);
        }
        l.evaluations += scores.len() as u64;
        l.iteration += 1;
        l.pending.clear();
    }

    local_search_accessors!();

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Hcr(self.clone())
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HillClimb {
    pub params: HcParams,
    pub(crate) l: Local,
    /// Current step length of each variable.
    pub step: Vec<f64>,
    /// Sign of the last improving move of each variable (0: none yet).
    pub direction: Vec<i8>,
}

impl HillClimb {
    pub fn new(params: HcParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        let n = space.dim();
        let step = (0..n).map(|i| space.change_width(i) / 4.0).collect();
        Self {
            params,
            l: Local::new(space, x0, run),
            step,
            direction: vec![0; n],
        }
    }
}

impl Algorithm for HillClimb {
    fn name(&self) -> &'static str {
        "hc"
    }

    fn ask(&mut self, n: usize) -> Vec<Vec<f64>> {
        if let Some(b) = self.l.ask_start() {
            return b;
        }
        let count = self.l.batch_size(n);
        let mut pending = Vec::with_capacity(count);
        for _ in 0..count {
            let var = self.l.rng.random_range(0..self.l.space.dim());
            let sign = match self.direction[var] {
                0 => {
                    if self.l.rng.random::<bool>() {
                        1.0
                    } else {
                        -1.0
                    }
                }
                d => f64::from(d),
            };
            pending.push(apply_change(
                &self.l.space,
                &self.l.current,
                var,
                sign * self.step[var],
            ));
        }
        self.l.pending = pending;
        self.l.pending_xs()
    }

    fn tell(&mut self, scores: &[f64]) {
        if self.l.tell_start("hc", scores) {
            return;
        }
        check_tell("hc", self.l.pending.len(), scores.len());
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let current = self.l.current_score.expect("start scored");
        let acc = self.params.acceleration;
        // Every neighbour teaches its variable: better than the current solution -> longer step
        // in that direction; not better -> shorter step, direction forgotten.
        for (m, s) in self.l.pending.iter().zip(&scores) {
            if *s < current {
                self.step[m.var] *= acc;
                self.direction[m.var] = if m.change >= 0.0 { 1 } else { -1 };
            } else {
                self.step[m.var] /= acc;
                self.direction[m.var] = 0;
            }
        }
        let b = argmin(&scores);
        if scores[b] < current {
            self.l.current = self.l.pending[b].x.clone();
            self.l.current_score = Some(scores[b]);
        }
        self.l.evaluations += scores.len() as u64;
        self.l.iteration += 1;
        self.l.pending.clear();
    }

    local_search_accessors!();

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Hc(self.clone())
    }
}
