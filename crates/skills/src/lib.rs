//! skillopt-skills: FC Portugal XML behaviours, their player, the wire string and the
//! experiment-data line. No physics here (see ARCHITECTURE.md).

pub mod experiment;
pub mod joints;

pub use experiment::{ExperimentData, ExperimentParseError};
pub use joints::JointLimits;
