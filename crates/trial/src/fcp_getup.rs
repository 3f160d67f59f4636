//! A 2023-dialect get-up trial played the FCPCodebase way (issue 10 item 2): the scenario's
//! fall, then FCP's own get-up procedure ([`skillopt_skills::fcp::FcpGetUp`]: Zero until
//! still, the file for the side the accelerometer reads, Zero_Bent_Knees for 2 s) with FCP's
//! delay-compensating controller, judged by FCP's up rule (torso centre above 0.30 m and
//! up-axis z above 0.866 at the end of the hold) with its `up_time`.
//!
//! The fall is played as before (the thesis player, `behaviors/common/FallBack.xml` /
//! `FallFront.xml`, or `--prepare`), without the thesis's step-4 settle: FCP's Zero phase
//! is its own wait for stillness. The prepared-state cache is not used here (the Zero phase
//! would be cacheable too; not done yet).

use super::{
    CYCLE_S, CycleView, Phase, Preparation, TrialError, TrialInput, TrialReport, TrialRunner,
    cycles, measure, player_options, prepare_and_settle,
};
use skillopt_sim::{SimError, World};
use skillopt_skills::fcp::{FcpGetUp, GetUpObservation, GetUpPhase};
use skillopt_skills::{Behavior, Dialect, ExperimentData, Player};

/// Whether `input` is a trial FCP's get-up procedure plays: a 2023-dialect skill in a
/// scenario that starts with a fall (getup-back, getup-front).
pub fn applies(input: &TrialInput) -> bool {
    input.behavior.dialect == Dialect::Fcp2023
        && matches!(
            input.spec.preparation,
            Preparation::FallBack | Preparation::FallFront
        )
}

fn world_of(slot: &mut Option<World>, cfg: &skillopt_sim::WorldConfig) -> Result<(), SimError> {
    if slot.is_none() {
        *slot = Some(World::new(cfg)?);
    }
    Ok(())
}

impl TrialRunner {
    /// The trial of [`applies`]. The skill is the get-up for the scenario's side; the
    /// report's `fcp_getup` holds the procedure's outcome (side read, cycles, up, up_time).
    pub(super) fn run_fcp_getup(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&CycleView),
    ) -> Result<TrialReport, TrialError> {
        let spec = &input.spec;
        let prepare = input
            .prepare
            .or_else(|| self.default_preparation(spec.preparation));
        let mut prep = match prepare {
            Some(p) => Some(
                Player::try_new(
                    p,
                    &self.limits,
                    CYCLE_S,
                    player_options(spec, p, self.robot_type),
                )
                .map_err(|e| TrialError::Skill(e.to_string()))?,
            ),
            None => None,
        };
        let (back, front): (Option<&Behavior>, Option<&Behavior>) = match spec.preparation {
            Preparation::FallFront => (None, Some(input.behavior)),
            _ => (Some(input.behavior), None),
        };
        let mut getup = FcpGetUp::new(&self.limits, back, front)
            .map_err(|e| TrialError::Skill(e.to_string()))?;

        let cfg = Self::config(
            self.robot_type,
            self.noise,
            &self.physics,
            spec.ball_rel_m.is_some(),
        );
        let slot = if cfg.ball {
            &mut self.world_with_ball
        } else {
            &mut self.world
        };
        world_of(slot, &cfg)?;
        let world = slot.as_mut().expect("just built");
        let commands = &mut self.commands;

        // The fall, to its end; no thesis settle (FCP's Zero phase waits for stillness).
        let fall_only = TrialInput {
            spec: super::ScenarioSpec {
                settle_timeout_s: 0.0,
                ..*spec
            },
            ..input.clone()
        };
        prepare_and_settle(
            world,
            &fall_only,
            prep.as_mut(),
            &self.limits,
            commands,
            observer,
        )?;
        let prepare_end_s = world.perception().time_s;

        // The procedure is bounded by its own rules (Zero <= 200 cycles, hold 100); the
        // skill by the scenario's run timeout.
        let max_skill_cycles = cycles(spec.run_timeout_s);
        let mut start = None;
        let mut skill_cycles = 0usize;
        let mut timed_out = false;
        loop {
            let p = world.perception();
            let obs = GetUpObservation {
                joint_deg: &p.joint_deg,
                gyro_deg_s: p.gyro_deg_s,
                accel_m_s2: p.accel_m_s2,
                torso_height_m: p.torso_pos_m[2],
                torso_up_z: p.torso_up_z,
            };
            let Some(cmd) = getup.cycle(&obs) else { break };
            commands.copy_from_slice(cmd);
            let phase = match getup.last_command() {
                GetUpPhase::Zero => Phase::Settle,
                GetUpPhase::Skill => Phase::Skill,
                _ => Phase::WaitAfter,
            };
            if phase == Phase::Skill {
                if start.is_none() {
                    // Not stepped yet: the state the first skill command starts from.
                    start = Some(world.perception().clone());
                }
                skill_cycles += 1;
                if skill_cycles > max_skill_cycles {
                    timed_out = true;
                    break;
                }
            }
            if let Some((j, v)) = commands.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TrialError::Skill(format!(
                    "non-finite velocity command {v} for joint {j} at t = {:.2} s",
                    world.perception().time_s
                )));
            }
            world.step(commands)?;
            observer(&CycleView {
                phase,
                world,
                command: None,
            });
        }
        let outcome = getup.outcome();
        let end = world.perception();
        let start = start.unwrap_or_else(|| end.clone());
        let up = outcome.is_some_and(|o| o.up);
        let played = outcome.is_some_and(|o| o.played);
        // A file never played (the robot lay on the other side) or cut off is the thesis's
        // timeout, not a fast get-up.
        let time_s = if timed_out || !played {
            ExperimentData::TIMEOUT_S
        } else {
            skill_cycles as f64 * CYCLE_S
        };
        let mut report = measure(
            end,
            &start,
            None,
            time_s,
            start.time_s.max(prepare_end_s),
            outcome.is_some_and(|o| o.still),
        )?;
        // Upright by FCP's rule (held through the 2 s hold), not the thesis's end-state test.
        report.upright = up;
        report.data.fall = !up;
        report.data.up_time_s = outcome.and_then(|o| o.up_time_s);
        report.fcp_getup = outcome;
        Ok(report)
    }
}
