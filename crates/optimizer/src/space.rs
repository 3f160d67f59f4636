//! The box an algorithm searches in: per-variable bounds and per-variable change ranges.
//!
//! The thesis's neighbour move adds a uniform random value in `[minChange, maxChange]` to one
//! variable (`[minChangeDelta, maxChangeDelta]` when the variable is a time interval, 5.5.1).
//! A [`SearchSpace`] carries that range per variable, so angle and time variables can differ;
//! the [`crate::decision::DecisionSpace`] of a behaviour builds one, `bench-opt` builds a uniform one.

use serde::{Deserialize, Serialize};

/// Bounds (`lower <= x <= upper`, either may be infinite) and change ranges of every variable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchSpace {
    #[serde(with = "crate::serde_ext::f64_vec")]
    pub lower: Vec<f64>,
    #[serde(with = "crate::serde_ext::f64_vec")]
    pub upper: Vec<f64>,
    /// Most negative change of one neighbour move (thesis `minChange` / `minChangeDelta`).
    pub change_min: Vec<f64>,
    /// Most positive change of one neighbour move (thesis `maxChange` / `maxChangeDelta`).
    pub change_max: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpaceError {
    #[error("search space: {what} has {found} entries, expected {expected} (one per variable)")]
    Length {
        what: &'static str,
        found: usize,
        expected: usize,
    },
    #[error("search space: variable {index}: lower bound {lower} is above upper bound {upper}")]
    EmptyRange {
        index: usize,
        lower: f64,
        upper: f64,
    },
    #[error(
        "search space: variable {index}: change range [{min}, {max}] must satisfy min <= 0 <= max with min < max"
    )]
    ChangeRange { index: usize, min: f64, max: f64 },
}

impl SearchSpace {
    // `!(lower <= upper)` on purpose: it is also true for NaN bounds.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn new(
        lower: Vec<f64>,
        upper: Vec<f64>,
        change_min: Vec<f64>,
        change_max: Vec<f64>,
    ) -> Result<Self, SpaceError> {
        let n = lower.len();
        for (what, len) in [
            ("upper", upper.len()),
            ("change_min", change_min.len()),
            ("change_max", change_max.len()),
        ] {
            if len != n {
                return Err(SpaceError::Length {
                    what,
                    found: len,
                    expected: n,
                });
            }
        }
        for i in 0..n {
            if !(lower[i] <= upper[i]) {
                return Err(SpaceError::EmptyRange {
                    index: i,
                    lower: lower[i],
                    upper: upper[i],
                });
            }
            let (min, max) = (change_min[i], change_max[i]);
            if !(min <= 0.0 && max >= 0.0 && min < max && min.is_finite() && max.is_finite()) {
                return Err(SpaceError::ChangeRange { index: i, min, max });
            }
        }
        Ok(Self {
            lower,
            upper,
            change_min,
            change_max,
        })
    }

    /// `dim` unbounded variables, each with change range `[-change, change]`.
    pub fn unbounded(dim: usize, change: f64) -> Self {
        Self::new(
            vec![f64::NEG_INFINITY; dim],
            vec![f64::INFINITY; dim],
            vec![-change; dim],
            vec![change; dim],
        )
        .expect("a positive change makes a valid unbounded space")
    }

    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// Width of variable `i`'s change range, the natural scale of that variable.
    pub fn change_width(&self, i: usize) -> f64 {
        self.change_max[i] - self.change_min[i]
    }

    pub fn is_bounded(&self) -> bool {
        self.lower.iter().chain(&self.upper).any(|b| b.is_finite())
    }

    /// Move `x` into the box (the repair every algorithm applies before a candidate leaves it).
    pub fn clamp(&self, x: &mut [f64]) {
        for (i, v) in x.iter_mut().enumerate() {
            *v = v.clamp(self.lower[i], self.upper[i]);
        }
    }

    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .enumerate()
                .all(|(i, v)| *v >= self.lower[i] && *v <= self.upper[i])
    }
}
