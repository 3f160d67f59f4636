//! A lock-step session with a SimSpark server in sync mode: one agent (a Nao of type 0-4)
//! and, optionally, the monitor connection for ground truth and trainer commands.
//!
//! Sync mode: the server runs one 20 ms step as soon as every agent sent `(syn)`, then
//! sends each agent its next percept. Every read has a deadline (`SessionConfig::timeout`
//! per step, agent and monitor together), so a server that is not there, stalls or dies
//! is an error naming the address and the cycle, never a hang.
//!
//! Pairing the monitor with the agent: the server sends one monitor message per step, and
//! the message of a step arrives one step ahead of the agent's percept describing it
//! (measured, ../shared/simspark/README.md). The session counts messages: after the
//! handshake (server blocked on our `(syn)`) it drains the monitor until it is quiet, then
//! expects exactly one message per step, and pairs percept k with message `base + k - 1`.
//! A surplus message (should not happen) is counted in [`Session::monitor_slip`].

use crate::effector;
use crate::frame::{AGENT_MAX_FRAME_BYTES, Conn, FrameError, MONITOR_MAX_FRAME_BYTES};
use crate::monitor::{BodyPose, MonitorError, SceneTracker, SceneUpdate, trainer};
use crate::percept::{Percept, PerceptError};
use std::collections::VecDeque;
use std::time::{Duration, Instant};

#[derive(Debug, Clone)]
pub struct SessionConfig {
    /// Agent port, e.g. `127.0.0.1:3100`.
    pub agent_addr: String,
    /// Monitor port, e.g. `127.0.0.1:3200`; `None`: no ground truth, no trainer.
    pub monitor_addr: Option<String>,
    pub robot_type: u8,
    pub unum: u8,
    pub team: String,
    /// Deadline of one step (agent percept + monitor message).
    pub timeout: Duration,
    /// Deadline of connecting and the first messages (the server builds the robot).
    pub startup_timeout: Duration,
    /// How long the monitor must stay quiet after the handshake to count as drained.
    pub monitor_quiet: Duration,
}

impl SessionConfig {
    pub fn new(agent_addr: &str, monitor_addr: Option<&str>, robot_type: u8) -> SessionConfig {
        SessionConfig {
            agent_addr: agent_addr.to_string(),
            monitor_addr: monitor_addr.map(str::to_string),
            robot_type,
            unum: 1,
            team: "skillopt".into(),
            timeout: Duration::from_secs(5),
            startup_timeout: Duration::from_secs(10),
            monitor_quiet: Duration::from_millis(250),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    #[error("SimSpark: {0}")]
    Frame(#[from] FrameError),
    #[error("SimSpark agent message, cycle {cycle}: {source}")]
    Percept { cycle: u64, source: PerceptError },
    #[error("SimSpark monitor message, cycle {cycle}: {source}")]
    Monitor { cycle: u64, source: MonitorError },
    #[error("SimSpark: robot type {0} does not exist (Nao types 0-4)")]
    RobotType(u8),
    #[error("SimSpark: {0}")]
    Protocol(String),
}

/// Team side as the trainer names it.
pub const LEFT: &str = "Left";

pub struct Session {
    cfg: SessionConfig,
    agent: Conn,
    monitor: Option<Conn>,
    tracker: SceneTracker,
    percept: Percept,
    cycles: u64,
    /// Monitor messages expected after `cycles` steps: `base + cycles`.
    mon_base: u64,
    /// Last few monitor updates, by message number (1 = first).
    history: VecDeque<(u64, SceneUpdate)>,
    slip: u64,
    out: String,
    num_joints: usize,
}

impl Session {
    /// Connects the monitor (if any) and the agent, creates the robot and joins the team.
    pub fn connect(cfg: SessionConfig) -> Result<Session, ClientError> {
        if cfg.robot_type > 4 {
            return Err(ClientError::RobotType(cfg.robot_type));
        }
        let st = cfg.startup_timeout;
        let mut monitor = match &cfg.monitor_addr {
            Some(a) => Some(Conn::connect("monitor", a, MONITOR_MAX_FRAME_BYTES, st)?),
            None => None,
        };
        let mut tracker = SceneTracker::new();
        let mut history = VecDeque::new();
        if let Some(m) = monitor.as_mut() {
            let msg = m.recv(st)?;
            let u = tracker
                .handle(msg)
                .map_err(|source| ClientError::Monitor { cycle: 0, source })?;
            history.push_back((tracker.messages, u));
        }
        let mut agent = Conn::connect("agent", &cfg.agent_addr, AGENT_MAX_FRAME_BYTES, st)?;
        agent.send(&effector::scene(cfg.robot_type))?;
        let first = agent.recv(st)?;
        Percept::parse(first).map_err(|source| ClientError::Percept { cycle: 0, source })?;
        agent.send(&format!(
            "{}{}",
            effector::init(cfg.unum, &cfg.team),
            effector::SYN
        ))?;
        let p = agent.recv(st)?;
        let percept =
            Percept::parse(p).map_err(|source| ClientError::Percept { cycle: 0, source })?;
        let num_joints = percept.joint_deg.iter().filter(|a| a.is_some()).count();
        let expected = if cfg.robot_type == 4 { 24 } else { 22 };
        if num_joints != expected {
            return Err(ClientError::Protocol(format!(
                "robot type {} should have {expected} hinge perceptors, the percept has {num_joints}",
                cfg.robot_type
            )));
        }
        let mut s = Session {
            cfg,
            agent,
            monitor,
            tracker,
            percept,
            cycles: 0,
            mon_base: 0,
            history,
            slip: 0,
            out: String::with_capacity(1024),
            num_joints,
        };
        s.drain_monitor_until_quiet()?;
        Ok(s)
    }

    /// The server is blocked on our `(syn)`: every message it will send before the next
    /// step is on its way. Wait until nothing arrives for `monitor_quiet`.
    fn drain_monitor_until_quiet(&mut self) -> Result<(), ClientError> {
        let Some(m) = self.monitor.as_mut() else {
            return Ok(());
        };
        let t0 = Instant::now();
        let mut last = Instant::now();
        while last.elapsed() < self.cfg.monitor_quiet {
            if t0.elapsed() > self.cfg.startup_timeout {
                return Err(ClientError::Protocol(format!(
                    "monitor {} kept sending for {:.0} s while the server waited for our (syn): is it in sync mode?",
                    m.addr(),
                    self.cfg.startup_timeout.as_secs_f64()
                )));
            }
            match m.try_recv()? {
                Some(msg) => {
                    let u = self
                        .tracker
                        .handle(msg)
                        .map_err(|source| ClientError::Monitor { cycle: 0, source })?;
                    Self::remember(&mut self.history, self.tracker.messages, u);
                    last = Instant::now();
                }
                None => std::thread::sleep(Duration::from_millis(5)),
            }
        }
        self.mon_base = self.tracker.messages - self.cycles;
        Ok(())
    }

    fn remember(h: &mut VecDeque<(u64, SceneUpdate)>, n: u64, u: SceneUpdate) {
        h.push_back((n, u));
        while h.len() > 8 {
            h.pop_front();
        }
    }

    pub fn robot_type(&self) -> u8 {
        self.cfg.robot_type
    }

    pub fn num_joints(&self) -> usize {
        self.num_joints
    }

    /// Steps run since the handshake.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    pub fn percept(&self) -> &Percept {
        &self.percept
    }

    pub fn monitor_slip(&self) -> u64 {
        self.slip
    }

    pub fn has_monitor(&self) -> bool {
        self.monitor.is_some()
    }

    /// Sends a trainer command on the monitor connection (takes effect in the next step).
    pub fn trainer(&mut self, command: &str) -> Result<(), ClientError> {
        match self.monitor.as_mut() {
            Some(m) => Ok(m.send(command)?),
            None => Err(ClientError::Protocol(
                "trainer command without a monitor connection".into(),
            )),
        }
    }

    /// The monitor's view of the state the current percept describes.
    pub fn scene(&self) -> Option<&SceneUpdate> {
        let want = (self.mon_base + self.cycles).checked_sub(1)?;
        self.history
            .iter()
            .rev()
            .find(|(n, _)| *n == want)
            .map(|(_, u)| u)
    }

    /// The monitor message `lag` messages after the paired one (tests of the pairing).
    pub fn scene_lagged(&self, lag: i64) -> Option<&SceneUpdate> {
        let want = (self.mon_base + self.cycles) as i64 - 1 + lag;
        self.history
            .iter()
            .rev()
            .find(|(n, _)| *n as i64 == want)
            .map(|(_, u)| u)
    }

    /// Torso pose of the state the current percept describes (monitor ground truth).
    pub fn torso(&self) -> Option<BodyPose> {
        self.scene()?.torso
    }

    pub fn head(&self) -> Option<BodyPose> {
        self.scene()?.head
    }

    /// The ball's pose, paired like [`Session::torso`].
    pub fn ball(&self) -> Option<BodyPose> {
        self.scene()?.ball
    }

    /// One step: joint speeds (rad/s, by skill id; fewer than the robot has: the rest get
    /// nothing, i.e. keep their last speed), `extra` effector text (a beam, ...), `(syn)`;
    /// then the next percept and the monitor message. `full_state`: ask the monitor for
    /// a full state first (exact transforms in the next messages).
    pub fn step(
        &mut self,
        speeds_rad_s: &[f64],
        extra: &str,
        full_state: bool,
    ) -> Result<&Percept, ClientError> {
        let t0 = Instant::now();
        let cycle = self.cycles + 1;
        if full_state {
            self.trainer(trainer::REQ_FULL_STATE)?;
        }
        self.out.clear();
        let n = speeds_rad_s.len().min(self.num_joints);
        if let Some(j) = effector::joint_speeds(&mut self.out, &speeds_rad_s[..n]) {
            return Err(ClientError::Protocol(format!(
                "cycle {cycle}: non-finite speed {} for joint {j}",
                speeds_rad_s[j]
            )));
        }
        self.out.push_str(extra);
        self.out.push_str(effector::SYN);
        self.agent.send(&self.out)?;
        let msg = self.agent.recv(self.cfg.timeout)?;
        self.percept =
            Percept::parse(msg).map_err(|source| ClientError::Percept { cycle, source })?;
        self.cycles = cycle;
        if let Some(m) = self.monitor.as_mut() {
            let target = self.mon_base + self.cycles;
            while self.tracker.messages < target {
                let left = self.cfg.timeout.saturating_sub(t0.elapsed());
                let msg = m.recv(left)?;
                let u = self
                    .tracker
                    .handle(msg)
                    .map_err(|source| ClientError::Monitor { cycle, source })?;
                Self::remember(&mut self.history, self.tracker.messages, u);
            }
            while let Some(msg) = m.try_recv()? {
                let u = self
                    .tracker
                    .handle(msg)
                    .map_err(|source| ClientError::Monitor { cycle, source })?;
                Self::remember(&mut self.history, self.tracker.messages, u);
            }
            if self.tracker.messages > target {
                self.slip += self.tracker.messages - target;
                self.mon_base += self.tracker.messages - target;
            }
        }
        Ok(&self.percept)
    }
}
