//! Motion re-runs for `trials.mcap`: the original skill and each new best are run once
//! more, locally, with every link's pose recorded each cycle, so Foxglove shows the
//! robot doing them. The trial is deterministic, so the recording is that of a trial
//! that was scored (experiment 0 of the iteration that found it, see `seeds`).

use skillopt_skills::Behavior;

use skillopt_net::JobSpec;
use skillopt_output::{LinkPose, LinkShape};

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

/// Records motions on the simulator, with the same runner set-up as
/// [`skillopt_trial::SimExecutor`] (robot type, scenario, noise from the job).
pub struct SimMotionRecorder;

impl MotionRecorder for SimMotionRecorder {
    fn record(
        &self,
        job: &JobSpec,
        behavior: &Behavior,
        seed: u64,
    ) -> Result<RecordedMotion, String> {
        use skillopt_trial::{TrialInput, TrialRunner, executor::job_noise, executor::job_spec};

        if skillopt_trial::executor::job_robot(job)? == skillopt_trial::Robot::T1 {
            return Err("motion recording is not available for the T1 yet".into());
        }
        // The scenario as the executor sets it up for this job (`job_spec`).
        let spec = job_spec(job)?;
        let mut runner =
            TrialRunner::new(job.robot_type, job_noise(job)).map_err(|e| e.to_string())?;
        let input = TrialInput {
            behavior,
            spec,
            seed,
            prepare: None,
        };
        let recorded = runner.run_with_motion(&input).map_err(|e| e.to_string())?;
        if let Some(why) = recorded.report.failed {
            return Err(why);
        }
        Ok(RecordedMotion {
            shapes: recorded.shapes,
            frames: recorded.frames,
        })
    }
}

/// The recorder `skillopt optimize` uses: the simulator's.
pub fn default_recorder() -> Option<std::sync::Arc<dyn MotionRecorder>> {
    Some(std::sync::Arc::new(SimMotionRecorder))
}
