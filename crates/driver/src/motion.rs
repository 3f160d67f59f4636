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
        use skillopt_output::ShapeKind;
        use skillopt_sim::model::{Geometry, RobotModel};
        use skillopt_trial::{TrialInput, TrialRunner, executor::job_noise, executor::job_spec};

        let spec = job_spec(job)?;
        let mut runner =
            TrialRunner::new(job.robot_type, job_noise(job)).map_err(|e| e.to_string())?;
        // The scenario as the executor sets it up for this job (`job_spec`).
        let input = TrialInput {
            behavior,
            spec,
            seed,
            prepare: None,
        };
        let mut link_names: Vec<String> = Vec::new();
        let mut frames: Vec<(f64, Vec<LinkPose>)> = Vec::new();
        let report = runner.run_observed(&input, &mut |view| {
            if link_names.is_empty() {
                link_names = view
                    .world
                    .link_poses()
                    .map(|(n, _, _)| n.to_string())
                    .collect();
            }
            let poses = view
                .world
                .link_poses()
                .enumerate()
                .map(|(i, (_, p, q))| (i, p, q))
                .collect();
            frames.push((view.world.perception().time_s, poses));
        });
        if let Some(why) = report.failed {
            return Err(why);
        }
        let model = RobotModel::nao(job.robot_type).map_err(|e| e.to_string())?;
        let shapes = link_names
            .iter()
            .map(|name| {
                let body = model
                    .bodies()
                    .iter()
                    .find(|b| &b.name == name)
                    .ok_or_else(|| format!("link {name} not in the robot model"))?;
                let kind = match body.geometry {
                    Geometry::Box { size_m } => ShapeKind::Box { size_m },
                    Geometry::Sphere { radius_m } => ShapeKind::Sphere { radius_m },
                    Geometry::Capsule { radius_m, length_m } => {
                        ShapeKind::Capsule { radius_m, length_m }
                    }
                };
                Ok(LinkShape {
                    name: name.clone(),
                    kind,
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(RecordedMotion { shapes, frames })
    }
}

/// The recorder `skillopt optimize` uses: the simulator's.
pub fn default_recorder() -> Option<std::sync::Arc<dyn MotionRecorder>> {
    Some(std::sync::Arc::new(SimMotionRecorder))
}
