//! skillopt-worker (see ARCHITECTURE.md): trials on the simulator, and the
//! coordinator/worker network that spreads them over cores and machines.

pub mod driver;
pub mod net;
pub mod output;

use std::sync::Arc;

/// The executor the `skillopt-worker` binary runs trials with.
///
/// STUB, to be replaced by the trial engineer: until the `trial` module (skill on
/// the simulator) exists, every trial fails with "trial runner not built yet".
pub fn default_executor() -> Arc<dyn net::TrialExecutor> {
    Arc::new(net::FailingExecutor::new("trial runner not built yet"))
}
