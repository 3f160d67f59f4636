//! The algorithm names, typed once: the config's `algorithm`, `--algorithm`, checkpoints
//! and the campaign all parse and print them through [`AlgorithmName`], so a new algorithm
//! is added in one place and an unknown name's error lists the valid ones.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An optimization algorithm's name (its parameters are in `AlgorithmSpec`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum AlgorithmName {
    /// Hill climbing (thesis 3.3.1).
    Hc,
    /// Hill climbing with random restarts.
    Hcr,
    /// Simulated annealing.
    Sa,
    /// Tabu search.
    Tabu,
    /// Genetic algorithm.
    Ga,
    /// Particle swarm optimization.
    Pso,
    /// CMA-ES.
    Cmaes,
}

impl AlgorithmName {
    /// Every algorithm, in the order the docs and tables list them.
    pub const ALL: [AlgorithmName; 7] = [
        AlgorithmName::Hc,
        AlgorithmName::Hcr,
        AlgorithmName::Sa,
        AlgorithmName::Tabu,
        AlgorithmName::Ga,
        AlgorithmName::Pso,
        AlgorithmName::Cmaes,
    ];

    /// The names as written, in the order of [`AlgorithmName::ALL`].
    pub const NAMES: [&'static str; 7] = ["hc", "hcr", "sa", "tabu", "ga", "pso", "cmaes"];

    /// The name as written in configs and on the command line.
    pub fn as_str(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// Single-solution local searches: one candidate per iteration after the first, whose
    /// first iteration also evaluates the start point.
    pub fn is_local_search(self) -> bool {
        matches!(
            self,
            AlgorithmName::Hc | AlgorithmName::Hcr | AlgorithmName::Sa | AlgorithmName::Tabu
        )
    }
}

impl fmt::Display for AlgorithmName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An algorithm name that is none of [`AlgorithmName::NAMES`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown algorithm {name:?}; expected one of {}", AlgorithmName::NAMES.join(", "))]
pub struct UnknownAlgorithm {
    pub name: String,
}

impl FromStr for AlgorithmName {
    type Err = UnknownAlgorithm;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::NAMES
            .iter()
            .position(|n| *n == s)
            .map(|i| Self::ALL[i])
            .ok_or_else(|| UnknownAlgorithm { name: s.into() })
    }
}

impl Serialize for AlgorithmName {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for AlgorithmName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_an_unknown_one_lists_the_valid_ones() {
        for a in AlgorithmName::ALL {
            assert_eq!(a.to_string().parse::<AlgorithmName>(), Ok(a));
            let json = serde_json::to_string(&a).unwrap();
            assert_eq!(json, format!("\"{a}\""));
            assert_eq!(serde_json::from_str::<AlgorithmName>(&json).unwrap(), a);
        }
        let e = "newton".parse::<AlgorithmName>().unwrap_err().to_string();
        assert_eq!(
            e,
            "unknown algorithm \"newton\"; expected one of hc, hcr, sa, tabu, ga, pso, cmaes"
        );
        assert!(serde_json::from_str::<AlgorithmName>("\"HC\"").is_err());
    }
}
