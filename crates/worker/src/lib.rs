//! skillopt-worker (see ARCHITECTURE.md): trials on the simulator, and the
//! coordinator/worker network that spreads them over cores and machines.

pub mod driver;
pub mod experiments;
pub mod net;
pub mod output;
pub mod trial;

use std::sync::Arc;

/// The executor the `skillopt-worker` binary runs trials with: the skill on the simulator
/// ([`trial::SimExecutor`]).
pub fn default_executor() -> Arc<dyn net::TrialExecutor> {
    Arc::new(trial::SimExecutor::new())
}
