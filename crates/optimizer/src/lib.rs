//! skillopt-optimizer: the thesis's optimization algorithms (hc, hcr, sa, tabu, ga) and the
//! modern ones (pso, cmaes) behind one ask/tell [`Algorithm`] trait with serde checkpoints; the
//! decision space of a behaviour; the chapter-6 objectives; the optimizer config (TOML and the
//! thesis's `key = value;` form). No sockets, no physics (see ARCHITECTURE.md).

pub mod algorithm;
pub mod bench;
pub mod cmaes;
pub mod config;
pub mod convert;
pub mod decision;
pub mod ga;
pub mod hc;
pub mod names;
pub mod neighbour;
pub mod objective;
pub mod pso;
pub mod sa;
mod serde_ext;
pub mod space;
pub mod tabu;
pub mod testfn;

pub use algorithm::{Algorithm, AlgorithmSpec, AlgorithmState, RunParams, minimize};
pub use decision::DecisionSpace;
pub use names::{AlgorithmName, UnknownAlgorithm};
pub use objective::Objective;
pub use space::{SearchSpace, SpaceError};
pub use testfn::TestFunction;
