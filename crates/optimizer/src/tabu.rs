//! Tabu search as the thesis implements it (5.6.4): a hill climb whose neighbours may be neither
//! a solution already visited nor a step in a tabu direction.
//!
//! 1. the original is the current solution;
//! 2. each iteration: (a) `numThread` neighbours of the current solution (one random variable
//!    each), none of them tabu and none in a tabu direction; (b) evaluate them; (c) add them to the
//!    tabu list (the last `listsize` visited solutions); (d) the best replaces the current
//!    solution if better; (e) then the inverse of that move's direction (back towards the old,
//!    worse solution) becomes tabu.
//!
//! Continuous variables need two choices the thesis leaves open, documented here:
//! * a candidate "is" a visited solution when both fall into the same cell of a grid whose
//!   spacing is `resolution` times each variable's change width (default 1 %), so the check is
//!   a set lookup, not a scan of the list;
//! * a direction is (variable, sign); the direction list keeps the last `direction_tenure`
//!   entries (default: the number of variables, so at most half of all directions are tabu).
//!
//! When 100 draws in a row are tabu the last one is used anyway, so an iteration always ends.

use std::collections::{BTreeMap, VecDeque};

use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, sanitize};
use crate::hc::{Local, local_search_accessors};
use crate::neighbour::{Move, argmin, random_neighbour};
use crate::space::SearchSpace;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TabuParams {
    /// Size of the tabu list of visited solutions (`listsize`; 1000 for the get-ups, 500 side walk).
    pub listsize: usize,
    /// Two solutions are the same when all variables differ by at most this fraction of their
    /// change width.
    #[serde(default = "default_resolution")]
    pub resolution: f64,
    /// Length of the list of tabu directions; None = the number of variables.
    #[serde(default)]
    pub direction_tenure: Option<usize>,
}

fn default_resolution() -> f64 {
    0.01
}

impl Default for TabuParams {
    fn default() -> Self {
        Self {
            listsize: 1000,
            resolution: default_resolution(),
            direction_tenure: None,
        }
    }
}

const MAX_DRAWS: usize = 100;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TabuSearch {
    pub params: TabuParams,
    pub(crate) l: Local,
    /// The grid cells of the last `listsize` visited solutions, oldest first.
    pub visited: VecDeque<Vec<i64>>,
    /// (variable, sign of the change) pairs that may not be taken.
    pub tabu_directions: VecDeque<(usize, i8)>,
    /// How often each cell is in `visited` (rebuilt from it after a restore).
    #[serde(skip)]
    counts: BTreeMap<Vec<i64>, u32>,
}

fn sign(change: f64) -> i8 {
    if change >= 0.0 { 1 } else { -1 }
}

impl TabuSearch {
    pub fn new(params: TabuParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        Self {
            params,
            l: Local::new(space, x0, run),
            visited: VecDeque::new(),
            tabu_directions: VecDeque::new(),
            counts: BTreeMap::new(),
        }
    }

    /// The grid cell of `x` (see the module docs).
    pub fn cell(&self, x: &[f64]) -> Vec<i64> {
        x.iter()
            .enumerate()
            .map(|(i, v)| {
                (v / (self.params.resolution * self.l.space.change_width(i))).floor() as i64
            })
            .collect()
    }

    fn ensure_counts(&mut self) {
        if self.counts.is_empty() && !self.visited.is_empty() {
            for c in &self.visited {
                *self.counts.entry(c.clone()).or_default() += 1;
            }
        }
    }

    pub fn is_tabu(&self, m: &Move) -> bool {
        self.tabu_directions.contains(&(m.var, sign(m.change)))
            || self.counts.contains_key(&self.cell(&m.x))
    }

    fn remember(&mut self, x: &[f64]) {
        if self.params.listsize == 0 {
            return;
        }
        if self.visited.len() >= self.params.listsize {
            let old = self.visited.pop_front().expect("non-empty");
            if let Some(n) = self.counts.get_mut(&old) {
                *n -= 1;
                if *n == 0 {
                    self.counts.remove(&old);
                }
            }
        }
        let c = self.cell(x);
        *self.counts.entry(c.clone()).or_default() += 1;
        self.visited.push_back(c);
    }
}

impl Algorithm for TabuSearch {
    fn name(&self) -> &'static str {
        "tabu"
    }

    fn ask(&mut self, n: usize) -> Vec<Vec<f64>> {
        if let Some(b) = self.l.ask_start() {
            return b;
        }
        self.ensure_counts();
        let count = self.l.batch_size(n);
        let mut pending: Vec<Move> = Vec::with_capacity(count);
        for _ in 0..count {
            let mut m = random_neighbour(&self.l.space, &self.l.current, 1.0, &mut self.l.rng);
            let mut draws = 1;
            while draws < MAX_DRAWS
                && (self.is_tabu(&m) || pending.iter().any(|p| self.cell(&p.x) == self.cell(&m.x)))
            {
                m = random_neighbour(&self.l.space, &self.l.current, 1.0, &mut self.l.rng);
                draws += 1;
            }
            pending.push(m);
        }
        self.l.pending = pending;
        self.l.pending_xs()
    }

    fn tell(&mut self, scores: &[f64]) {
        self.ensure_counts();
        if self.l.tell_start("tabu", scores) {
            let x = self.l.current.clone();
            self.remember(&x);
            return;
        }
        check_tell("tabu", self.l.pending.len(), scores.len());
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let pending = std::mem::take(&mut self.l.pending);
        for m in &pending {
            self.remember(&m.x);
        }
        let b = argmin(&scores);
        if scores[b] < self.l.current_score.expect("start scored") {
            self.l.current = pending[b].x.clone();
            self.l.current_score = Some(scores[b]);
            let tenure = self.params.direction_tenure.unwrap_or(self.l.space.dim());
            if tenure > 0 {
                if self.tabu_directions.len() >= tenure {
                    self.tabu_directions.pop_front();
                }
                // The inverse direction: from the new solution back to the old one.
                self.tabu_directions
                    .push_back((pending[b].var, -sign(pending[b].change)));
            }
        }
        self.l.evaluations += scores.len() as u64;
        self.l.iteration += 1;
    }

    local_search_accessors!();

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Tabu(self.clone())
    }
}
