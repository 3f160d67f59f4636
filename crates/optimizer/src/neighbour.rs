//! The thesis's neighbour move (5.6.2): copy the solution and change one random variable by a
//! random value in its change range, then keep it inside the bounds.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::space::SearchSpace;

/// One neighbour and how it was made: `x[var]` changed by `change` (before clamping).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Move {
    pub x: Vec<f64>,
    pub var: usize,
    pub change: f64,
}

/// A uniform change in `[change_min, change_max] * scale` of one uniformly chosen variable.
pub fn random_neighbour(space: &SearchSpace, x: &[f64], scale: f64, rng: &mut ChaCha8Rng) -> Move {
    let var = rng.random_range(0..space.dim());
    let change = scale * uniform(rng, space.change_min[var], space.change_max[var]);
    apply_change(space, x, var, change)
}

pub fn apply_change(space: &SearchSpace, x: &[f64], var: usize, change: f64) -> Move {
    let mut y = x.to_vec();
    y[var] = (y[var] + change).clamp(space.lower[var], space.upper[var]);
    Move { x: y, var, change }
}

pub fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// Index of the lowest score (the first on ties, so runs are reproducible).
pub fn argmin(scores: &[f64]) -> usize {
    let mut best = 0;
    for (i, s) in scores.iter().enumerate() {
        if *s < scores[best] {
            best = i;
        }
    }
    best
}
