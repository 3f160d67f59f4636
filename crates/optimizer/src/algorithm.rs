//! The ask/tell contract every optimizer implements, its checkpoint state and a builder.
//!
//! # Batches
//! `ask(n)` returns the next batch of candidates; `tell(scores)` takes one score per candidate of
//! the *last* ask, in order (lower = better). How `n` is used depends on the algorithm:
//!
//! * neighbourhood searches (`hc`, `hcr`, `sa`, `tabu`): the very first ask returns only the start
//!   point (its score is the current solution's, as in the thesis's step 1); after that each ask
//!   returns `n` neighbours of the current solution, one iteration of the thesis's loop. `n = 0`
//!   means the configured `num_thread`.
//! * population methods (`ga`, `pso`, `cmaes`): the batch is the generation, whatever `n` is
//!   (GA: the members that still need a score, i.e. not the elite that kept theirs; PSO: the swarm;
//!   CMA-ES: lambda samples). `n` is ignored; a coordinator splits the batch over its workers.
//!
//! `tell` must get exactly as many scores as the last ask returned (it panics otherwise: that is
//! a caller bug, not a data error). A non-finite score (NaN, inf) counts as `f64::MAX`, the worst.
//!
//! # Checkpoints
//! [`Algorithm::save`] returns an [`AlgorithmState`], which serializes (serde, JSON via
//! [`AlgorithmState::to_json`]) the whole state, RNG included (ChaCha8 with its stream position).
//! `AlgorithmState::into_algorithm` restores it; a restored run continues bit for bit like the
//! uninterrupted one. Save between a `tell` and the next `ask` (an outstanding batch is saved
//! too, so saving after an ask also works: the restored algorithm expects that batch's scores).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::cmaes::{Cmaes, CmaesParams};
use crate::ga::{GaParams, Genetic};
use crate::hc::{HcParams, HillClimb, HillClimbRandom};
use crate::names::AlgorithmName;
use crate::pso::{ParticleSwarm, PsoParams};
use crate::sa::{SaParams, SimulatedAnnealing};
use crate::space::SearchSpace;
use crate::tabu::{TabuParams, TabuSearch};

/// An optimizer as a state machine (see the module docs for the batch rules).
pub trait Algorithm {
    /// The config name: "hc", "hcr", "sa", "tabu", "ga", "pso", "cmaes".
    fn name(&self) -> &'static str;
    /// The next batch of candidates (inside the search space's bounds).
    fn ask(&mut self, n: usize) -> Vec<Vec<f64>>;
    /// Scores of the last batch, in order; lower is better.
    fn tell(&mut self, scores: &[f64]);
    /// Best candidate told so far and its score.
    fn best(&self) -> Option<(&[f64], f64)>;
    /// The algorithm has finished (its `n_max` iterations / generations, or its restarts).
    fn should_stop(&self) -> bool;
    /// Scores told so far.
    fn evaluations(&self) -> u64;
    /// Completed iterations (neighbourhood searches) or generations (population methods).
    fn iteration(&self) -> u64;
    /// The whole state, for a checkpoint.
    fn save(&self) -> AlgorithmState;
}

/// Everything an algorithm needs to be resumed, tagged by algorithm name.
// One per run (built, checkpointed, resumed): the variants' size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "algorithm", content = "state", rename_all = "lowercase")]
pub enum AlgorithmState {
    Hc(HillClimb),
    Hcr(HillClimbRandom),
    Sa(SimulatedAnnealing),
    Tabu(TabuSearch),
    Ga(Genetic),
    Pso(ParticleSwarm),
    Cmaes(Cmaes),
}

impl AlgorithmState {
    pub fn into_algorithm(self) -> Box<dyn Algorithm> {
        match self {
            AlgorithmState::Hc(a) => Box::new(a),
            AlgorithmState::Hcr(a) => Box::new(a),
            AlgorithmState::Sa(a) => Box::new(a),
            AlgorithmState::Tabu(a) => Box::new(a),
            AlgorithmState::Ga(a) => Box::new(a),
            AlgorithmState::Pso(a) => Box::new(a),
            AlgorithmState::Cmaes(a) => Box::new(a),
        }
    }

    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("algorithm states contain only serializable data")
    }

    pub fn from_json(v: serde_json::Value) -> Result<Self, serde_json::Error> {
        serde_json::from_value(v)
    }
}

/// Which algorithm, with its own parameters (appendix C, C.2.2, plus ours for pso/cmaes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "algorithm", rename_all = "lowercase")]
pub enum AlgorithmSpec {
    Hc(HcParams),
    Hcr,
    Sa(SaParams),
    Tabu(TabuParams),
    Ga(GaParams),
    Pso(PsoParams),
    Cmaes(CmaesParams),
}

impl AlgorithmSpec {
    /// The names `--algorithm` and the config's `algorithm` accept ([`AlgorithmName`]).
    pub const NAMES: [&'static str; 7] = AlgorithmName::NAMES;

    /// The algorithm with this name and default parameters (the thesis's table 6.1 where it
    /// has them), or `None` for an unknown name.
    pub fn default_for(name: &str) -> Option<Self> {
        name.parse().ok().map(Self::default_of)
    }

    /// The algorithm `kind` with default parameters (the thesis's table 6.1 where it has
    /// them).
    pub fn default_of(kind: AlgorithmName) -> Self {
        match kind {
            AlgorithmName::Hc => Self::Hc(HcParams::default()),
            AlgorithmName::Hcr => Self::Hcr,
            AlgorithmName::Sa => Self::Sa(SaParams::default()),
            AlgorithmName::Tabu => Self::Tabu(TabuParams::default()),
            AlgorithmName::Ga => Self::Ga(GaParams::default()),
            AlgorithmName::Pso => Self::Pso(PsoParams::default()),
            AlgorithmName::Cmaes => Self::Cmaes(CmaesParams::default()),
        }
    }

    /// Which algorithm this is.
    pub fn kind(&self) -> AlgorithmName {
        match self {
            Self::Hc(_) => AlgorithmName::Hc,
            Self::Hcr => AlgorithmName::Hcr,
            Self::Sa(_) => AlgorithmName::Sa,
            Self::Tabu(_) => AlgorithmName::Tabu,
            Self::Ga(_) => AlgorithmName::Ga,
            Self::Pso(_) => AlgorithmName::Pso,
            Self::Cmaes(_) => AlgorithmName::Cmaes,
        }
    }

    pub fn name(&self) -> &'static str {
        self.kind().as_str()
    }

    /// A new run from `x0` (clamped into the space). `run.sigma0` is CMA-ES's initial step and
    /// PSO's initial spread (defaulting to a quarter of each variable's change width when None).
    pub fn build(&self, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Box<dyn Algorithm> {
        assert_eq!(
            x0.len(),
            space.dim(),
            "x0 has {} values, the space {} variables",
            x0.len(),
            space.dim()
        );
        let mut x0 = x0;
        space.clamp(&mut x0);
        match self {
            Self::Hc(p) => Box::new(HillClimb::new(p.clone(), space, x0, run)),
            Self::Hcr => Box::new(HillClimbRandom::new(space, x0, run)),
            Self::Sa(p) => Box::new(SimulatedAnnealing::new(p.clone(), space, x0, run)),
            Self::Tabu(p) => Box::new(TabuSearch::new(p.clone(), space, x0, run)),
            Self::Ga(p) => Box::new(Genetic::new(p.clone(), space, x0, run)),
            Self::Pso(p) => Box::new(ParticleSwarm::new(p.clone(), space, x0, run)),
            Self::Cmaes(p) => Box::new(Cmaes::new(p.clone(), space, x0, run)),
        }
    }
}

/// Parameters every algorithm shares (thesis 5.5.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunParams {
    /// Seed of the algorithm's ChaCha8 generator.
    pub seed: u64,
    /// Default batch of a neighbourhood search (`numThread`).
    pub num_thread: usize,
    /// Iterations (generations for ga/pso/cmaes) after which `should_stop` (`nMax`); None = never.
    pub n_max: Option<u64>,
    /// Initial step size / spread for cmaes and pso, in the variables' units.
    pub sigma0: Option<f64>,
}

impl Default for RunParams {
    fn default() -> Self {
        Self {
            seed: 0,
            num_thread: 1,
            n_max: None,
            sigma0: None,
        }
    }
}

pub(crate) fn new_rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A non-finite score is the worst possible one.
pub(crate) fn sanitize(score: f64) -> f64 {
    if score.is_finite() { score } else { f64::MAX }
}

/// Panics (caller bug) when the scores do not match the outstanding batch.
pub(crate) fn check_tell(name: &str, expected: usize, got: usize) {
    assert!(
        expected == got,
        "{name}: tell() got {got} scores for a batch of {expected} candidates (call tell once per ask, one score per candidate)"
    );
}

/// Drives `alg` on `f` until `should_stop` or `max_evaluations`; returns the best score.
/// (A convenience for tests and benchmarks; real runs evaluate elsewhere.)
pub fn minimize(alg: &mut dyn Algorithm, f: &dyn Fn(&[f64]) -> f64, max_evaluations: u64) -> f64 {
    while !alg.should_stop() && alg.evaluations() < max_evaluations {
        let batch = alg.ask(0);
        let scores: Vec<f64> = batch.iter().map(|x| f(x)).collect();
        alg.tell(&scores);
    }
    alg.best().map(|(_, s)| s).unwrap_or(f64::MAX)
}
