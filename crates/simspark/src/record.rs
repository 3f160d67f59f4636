//! Recording golden traces: a [`Session`] stepped by a controller, every state written as a
//! [`TraceRow`] with the command that produced it.
//!
//! Timing (SimSpark sync mode, measured): the percept received after sending step k's
//! command describes the state before step k's physics, and the monitor message paired
//! with it (see [`crate::client`]) the same state. So the row of the state after step k is
//! written when step k+1's answer arrives; [`Recorder::finish`] runs one more step (its
//! command is not part of the trace) to get the last one. A controller that reacts to the
//! newest percept therefore acts on a state two steps old when its command is applied;
//! FC Portugal's controller compensates that, skillopt's 2010 player does not.

use crate::client::{ClientError, Session};
use crate::percept::Percept;
use crate::trace::{TraceRow, quantize_cmd};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skillopt_skills::fcp::{FcpGetUp, GetUpObservation, GetUpOutcome, GetUpPhase};
use skillopt_skills::{Behavior, JointLimits, Player, PlayerOptions};

pub const CYCLE_S: f64 = 0.02;

pub struct Recorder {
    session: Session,
    rows: Vec<TraceRow>,
    recording: bool,
    /// Command and phase of the step whose resulting state has not been received yet.
    pending: Option<(String, Vec<f64>)>,
    /// Ask for a full monitor state every step (exact torso pose).
    pub full_state: bool,
    limits: Vec<JointLimits>,
    cmd: Vec<f64>,
    /// Uniform noise added to every sensed joint angle the controllers read, deg, and its
    /// generator ([`Recorder::set_sensing_noise`]); the trace keeps the server's angles.
    sensing_noise: Option<(ChaCha8Rng, f64)>,
}

/// The sensed angles of the first `n` joints (0 where absent).
pub fn sensed_deg(p: &Percept, n: usize) -> Vec<f64> {
    p.joint_deg[..n].iter().map(|a| a.unwrap_or(0.0)).collect()
}

impl Recorder {
    pub fn new(session: Session) -> Result<Recorder, ClientError> {
        let model = skillopt_sim::RobotModel::nao(session.robot_type())
            .map_err(|e| ClientError::Protocol(e.to_string()))?;
        let limits: Vec<JointLimits> = model
            .joints()
            .iter()
            .map(|j| JointLimits {
                min_deg: j.min_deg,
                max_deg: j.max_deg,
                max_speed_rad_s: j.max_speed_rad_s,
            })
            .collect();
        if limits.len() != session.num_joints() {
            return Err(ClientError::Protocol(format!(
                "skillopt's type {} has {} joints, SimSpark's {}",
                session.robot_type(),
                limits.len(),
                session.num_joints()
            )));
        }
        Ok(Recorder {
            cmd: vec![0.0; limits.len()],
            session,
            rows: Vec::new(),
            recording: false,
            pending: None,
            full_state: true,
            limits,
            sensing_noise: None,
        })
    }

    /// From now on the angles the controllers read ([`Recorder::sensed`]) carry uniform
    /// noise of +-`deg` per joint and cycle, drawn from `seed`, as skillopt's
    /// `NoiseConfig::joint_sensing_deg` adds it (SimSpark's own hinge perceptors have none);
    /// `deg <= 0` turns it off.
    pub fn set_sensing_noise(&mut self, seed: u64, deg: f64) {
        self.sensing_noise = (deg > 0.0).then(|| (ChaCha8Rng::seed_from_u64(seed), deg));
    }

    /// The sensed angles of the robot's joints, as its controllers read them: the newest
    /// percept's, plus the sensing noise when it is on.
    /// One cycle's command of `player` for the newest percept: the sensed joints (with the
    /// agent-side noise) and the gyro (the walk engine's feedback).
    pub fn command(&mut self, player: &mut Player) -> Vec<f64> {
        let s = self.sensed();
        player.set_gyro(self.session.percept().gyro_deg_s.unwrap_or([0.0; 3]));
        player.step(&s).velocities_rad_s.clone()
    }

    pub fn sensed(&mut self) -> Vec<f64> {
        let n = self.num_joints();
        let mut s = sensed_deg(self.session.percept(), n);
        if let Some((rng, deg)) = self.sensing_noise.as_mut() {
            for v in &mut s {
                *v += rng.random_range(-1.0..=1.0) * *deg;
            }
        }
        s
    }

    pub fn session(&mut self) -> &mut Session {
        &mut self.session
    }

    pub fn session_ref(&self) -> &Session {
        &self.session
    }

    /// Stops (or resumes) writing rows; a trial that measures without recording.
    pub fn set_recording(&mut self, on: bool) {
        self.recording = on;
    }

    pub fn limits(&self) -> &[JointLimits] {
        &self.limits
    }

    pub fn num_joints(&self) -> usize {
        self.limits.len()
    }

    pub fn percept(&self) -> &Percept {
        self.session.percept()
    }

    pub fn rows(&self) -> &[TraceRow] {
        &self.rows
    }

    /// From now on states are written; the first one (row 0) is the result of the last
    /// step sent.
    pub fn start_recording(&mut self) {
        self.recording = true;
    }

    /// One step with `cmd_rad_s` (quantized, recorded) plus `extra` effector text.
    pub fn step(&mut self, cmd_rad_s: &[f64], extra: &str, phase: &str) -> Result<(), ClientError> {
        for (c, &v) in self.cmd.iter_mut().zip(cmd_rad_s) {
            *c = quantize_cmd(v);
        }
        let full = self.full_state && self.session.has_monitor();
        self.session.step(&self.cmd, extra, full)?;
        let n = self.limits.len();
        if let Some((ph, cmd)) = self.pending.take()
            && self.recording
        {
            let cycle = self.rows.len() as u32;
            let row = TraceRow::from_state(
                cycle,
                &ph,
                &cmd,
                self.session.percept(),
                self.session.torso(),
                self.session.scene().map(|u| u.feet),
                n,
            );
            self.rows.push(row);
        }
        self.pending = Some((phase.to_string(), self.cmd.clone()));
        Ok(())
    }

    /// Runs one more step (holding `hold_rad_s`) to receive the last state, returns the rows.
    pub fn finish(mut self, hold_rad_s: &[f64]) -> Result<Vec<TraceRow>, ClientError> {
        self.step(hold_rad_s, "", "end")?;
        Ok(self.rows)
    }

    /// P control towards `targets_deg` (the angle wanted at the end of the step), `gain` as
    /// a fraction of the error per cycle, capped at each joint's speed.
    pub fn p_command(&self, targets_deg: &[f64], gain_per_cycle: f64) -> Vec<f64> {
        let p = self.session.percept();
        self.limits
            .iter()
            .enumerate()
            .map(|(j, l)| {
                let t = targets_deg
                    .get(j)
                    .copied()
                    .unwrap_or(0.0)
                    .clamp(l.min_deg, l.max_deg);
                let s = p.joint_deg[j].unwrap_or(t);
                let v = gain_per_cycle / CYCLE_S * (t - s).to_radians();
                v.clamp(-l.max_speed_rad_s, l.max_speed_rad_s)
            })
            .collect()
    }

    /// Holds `targets_deg` with P control for `cycles` steps.
    pub fn hold(
        &mut self,
        targets_deg: &[f64],
        gain: f64,
        cycles: usize,
        phase: &str,
    ) -> Result<(), ClientError> {
        for _ in 0..cycles {
            let c = self.p_command(targets_deg, gain);
            self.step(&c, "", phase)?;
        }
        Ok(())
    }

    /// Beams the robot to (x, y, yaw) and wakes it (a beam moves a sleeping robot but
    /// does not wake it: ODE auto-disable), then stands in the zero pose `settle` steps.
    pub fn beam_and_settle(
        &mut self,
        x_m: f64,
        y_m: f64,
        yaw_deg: f64,
        settle: usize,
    ) -> Result<(), ClientError> {
        let n = self.num_joints();
        let mut nudge = vec![0.0; n];
        nudge[0] = 0.05;
        self.step(&nudge, &crate::effector::beam(x_m, y_m, yaw_deg), "setup")?;
        nudge[0] = -0.05;
        self.step(&nudge, "", "setup")?;
        self.hold(&vec![0.0; n], 0.5, settle, "setup")
    }

    /// The oracle's own sensitivity (docs/fidelity.md, "The oracle against itself"): the
    /// setup every golden trace starts from (the limp trace's beam step, the others'
    /// [`Recorder::beam_and_settle`]), then `trace`'s recorded commands open loop, each plus a
    /// seeded uniform noise of +-`cmd_noise_rad_s` before the 1e-4 rad/s quantization.
    /// Row j of a recording holds the command sent one step before its state, so rows 1..
    /// are sent here and [`Recorder::finish`] then receives the last one.
    pub fn replay_commands(
        &mut self,
        trace: &crate::trace::Trace,
        cmd_noise_rad_s: f64,
        seed: u64,
    ) -> Result<(), ClientError> {
        let n = self.num_joints();
        if trace.rows.get(1).is_some_and(|r| r.phase == "limp") {
            self.step(
                &vec![0.0; n],
                &crate::effector::beam(-5.0, 0.0, 0.0),
                "setup",
            )?;
        } else {
            self.beam_and_settle(-5.0, 0.0, 0.0, 48)?;
        }
        self.start_recording();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for row in trace.rows.iter().skip(1) {
            let cmd: Vec<f64> = row
                .cmd_rad_s
                .iter()
                .map(|&c| {
                    if cmd_noise_rad_s > 0.0 {
                        c + rng.random_range(-1.0..=1.0) * cmd_noise_rad_s
                    } else {
                        c
                    }
                })
                .collect();
            self.step(&cmd, "", &row.phase)?;
        }
        Ok(())
    }

    /// A skillopt [`Player`] for `behavior` on this robot.
    pub fn player(&self, behavior: &Behavior, opts: PlayerOptions) -> Result<Player, ClientError> {
        Player::try_new(behavior, &self.limits, CYCLE_S, opts)
            .map_err(|e| ClientError::Protocol(format!("{}: {e}", behavior.name)))
    }

    /// Plays `player` until it finishes (at most `max_cycles`); returns the cycles played.
    pub fn play(
        &mut self,
        player: &mut Player,
        max_cycles: usize,
        phase: &str,
    ) -> Result<usize, ClientError> {
        let mut k = 0;
        while k < max_cycles && !player.finished() {
            let v = self.command(player);
            self.step(&v, "", phase)?;
            k += 1;
        }
        Ok(k)
    }

    /// Keeps stepping `player` (it holds its last targets) until the gyro norm stayed below
    /// `gyro_deg_s` for `still_cycles` steps, at most `max_cycles`. Returns whether it did.
    pub fn settle(
        &mut self,
        player: &mut Player,
        gyro_deg_s: f64,
        still_cycles: usize,
        max_cycles: usize,
        phase: &str,
    ) -> Result<bool, ClientError> {
        let mut still = 0;
        for _ in 0..max_cycles {
            let g = self
                .session
                .percept()
                .gyro_deg_s
                .unwrap_or([f64::INFINITY; 3]);
            if g.iter().map(|v| v * v).sum::<f64>().sqrt() < gyro_deg_s {
                still += 1;
                if still >= still_cycles {
                    return Ok(true);
                }
            } else {
                still = 0;
            }
            let v = self.command(player);
            self.step(&v, "", phase)?;
        }
        Ok(false)
    }
}

impl Recorder {
    /// FC Portugal's get-up procedure (skills::fcp: Zero until still, the file for the side,
    /// 2 s of Zero_Bent_Knees), fed each cycle with the newest percept and the monitor's torso
    /// paired with it: the way FCP's agent and ../shared/simspark/agent.py see the robot, so
    /// `up_time_s` includes SimSpark's command latency as theirs does.
    pub fn fcp_getup(&mut self, getup: &mut FcpGetUp) -> Result<GetUpOutcome, ClientError> {
        for _ in 0..2000 {
            let joints = self.sensed();
            let p = self.session.percept();
            let torso = self
                .session
                .torso()
                .ok_or_else(|| ClientError::Protocol("no torso pose from the monitor".into()))?;
            let obs = GetUpObservation {
                joint_deg: &joints,
                gyro_deg_s: p.gyro_deg_s.unwrap_or([0.0; 3]),
                accel_m_s2: p.accel_m_s2.unwrap_or([0.0; 3]),
                torso_height_m: torso.pos_m[2],
                torso_up_z: torso.up_z,
            };
            let Some(cmd) = getup.cycle(&obs) else {
                return getup.outcome().ok_or_else(|| {
                    ClientError::Protocol("get-up ended without an outcome".into())
                });
            };
            let cmd = cmd.to_vec();
            let phase = match getup.last_command() {
                GetUpPhase::Zero => "fcp_zero",
                GetUpPhase::Skill => "fcp_skill",
                GetUpPhase::Hold | GetUpPhase::Done => "fcp_hold",
            };
            self.step(&cmd, "", phase)?;
        }
        Err(ClientError::Protocol(
            "get-up did not end in 2000 cycles".into(),
        ))
    }
}
