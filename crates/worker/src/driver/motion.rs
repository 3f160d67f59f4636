//! Motion re-runs for `trials.mcap`: the original skill and each new best are run once
//! more, locally, with every link's pose recorded each cycle, so Foxglove shows the
//! robot doing them. The trial is deterministic, so the recording is that of a trial
//! that was scored (experiment 0 of the iteration that found it, see `seeds`).

use skillopt_skills::Behavior;

use crate::net::JobSpec;
use crate::output::{LinkPose, LinkShape};

/// A recorded motion: the links' shapes and, per cycle, simulated time and poses.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedMotion {
    pub shapes: Vec<LinkShape>,
    pub frames: Vec<(f64, Vec<LinkPose>)>,
}

/// Runs one trial of `behavior` under `job` with motion recording. Blocking (the driver
/// calls it on tokio's blocking pool, next to the workers' trials).
pub trait MotionRecorder: Send + Sync + 'static {
    fn record(
        &self,
        job: &JobSpec,
        behavior: &Behavior,
        seed: u64,
    ) -> Result<RecordedMotion, String>;
}

/// The recorder `skillopt optimize` uses. None until the simulator's trial runner can
/// record motion (then: the simulator's).
pub fn default_recorder() -> Option<std::sync::Arc<dyn MotionRecorder>> {
    None
}
