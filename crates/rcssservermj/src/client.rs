//! A lock-step session with RCSSServerMJ in sync mode: one T1 agent and, optionally, the
//! monitor connection (placement commands; its state stream is drained and discarded, the
//! torso pose comes with every perception).
//!
//! Timing (rcsssmj's default, parallel loop; `shared/rcssservermj/README.md`): in each cycle
//! the server generates the perceptions of the current state, waits for every agent's reply
//! to the *previous* perception, sends the new perceptions, then steps. So the reply to the
//! perception of state k acts in the physics step from state k+1 to k+2: a command acts one
//! cycle late, and the perception received right after sending it does not show it yet.
//!
//! Every read has a deadline (`SessionConfig::timeout` per step, `startup_timeout` for
//! connecting and joining), so a server that is absent, stalls or dies is an error naming
//! the address and the cycle within those times, never a hang.
//!
//! Quirks guarded:
//! * an `init` before the simulation's first step can kill its thread: with a monitor, the
//!   session waits for the monitor's first state message (the simulation has stepped) before
//!   it sends `init`;
//! * a joining robot's actuators hold garbage targets until its first command: the first
//!   reply must command all 23 joints ([`Session::step`] refuses anything else);
//! * an unknown effector name kills the server: joint commands are written from the T1
//!   table by index only (`effector`);
//! * in sync mode the server takes exactly one message per agent and cycle (more would
//!   queue and shift every later command by a cycle): one send per `step`, always.

use crate::effector::{self, EffectorError, WireCommand};
use crate::joints::T1_JOINTS;
use crate::percept::{PerceptError, Perception};
use skillopt_sim::MotorCommand;
use skillopt_simspark::frame::{Conn, FrameError, MONITOR_MAX_FRAME_BYTES};
use std::time::{Duration, Instant};

/// Cap on one agent message (a perception with vision is ~1.6 KB).
pub const AGENT_MAX_FRAME_BYTES: u32 = 256 * 1024;

#[derive(Debug, Clone)]
pub struct SessionConfig {
    /// Agent port, e.g. `127.0.0.1:60000`.
    pub agent_addr: String,
    /// Monitor port, e.g. `127.0.0.1:60001`; `None`: no placement commands, and the server
    /// must already have stepped (a server that has been running for a second has).
    pub monitor_addr: Option<String>,
    pub team: String,
    pub unum: u32,
    /// Deadline of one step's perception.
    pub timeout: Duration,
    /// Deadline of connecting and joining.
    pub startup_timeout: Duration,
}

impl SessionConfig {
    pub fn new(agent_addr: &str, monitor_addr: Option<&str>) -> SessionConfig {
        SessionConfig {
            agent_addr: agent_addr.to_string(),
            monitor_addr: monitor_addr.map(str::to_string),
            team: "skillopt".into(),
            unum: 1,
            timeout: Duration::from_secs(5),
            startup_timeout: Duration::from_secs(8),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    #[error("rcssservermj: {0}")]
    Frame(#[from] FrameError),
    #[error("rcssservermj agent message, cycle {cycle}: {source}")]
    Percept { cycle: u64, source: PerceptError },
    #[error("rcssservermj: {0}")]
    Effector(#[from] EffectorError),
    #[error("rcssservermj: {0}")]
    Protocol(String),
}

pub struct Session {
    cfg: SessionConfig,
    agent: Conn,
    monitor: Option<Conn>,
    perception: Perception,
    /// Perceptions received after the join's.
    cycles: u64,
    /// All 23 joints have been commanded once.
    commanded: bool,
    /// The last joint commands sent (sticky on the server).
    last: Option<Vec<WireCommand>>,
    monitor_messages: u64,
    out: String,
}

impl Session {
    /// Connects the monitor (if any), waits for the simulation's first step, connects the
    /// agent, joins with `(init T1 team unum)` and reads the first perception (the robot at
    /// its spawn place, every joint perceived).
    pub fn connect(cfg: SessionConfig) -> Result<Session, ClientError> {
        let init = effector::init(&cfg.team, cfg.unum)?;
        let t0 = Instant::now();
        let st = cfg.startup_timeout;
        let mut monitor = match &cfg.monitor_addr {
            Some(a) => Some(Conn::connect(
                "rcssservermj monitor",
                a,
                MONITOR_MAX_FRAME_BYTES,
                st,
            )?),
            None => None,
        };
        let mut monitor_messages = 0;
        if let Some(m) = monitor.as_mut() {
            // The first state message: the simulation thread has compiled the world and
            // stepped, so an `init` can no longer kill it.
            m.recv(st.saturating_sub(t0.elapsed()))?;
            monitor_messages += 1;
        }
        let left = st.saturating_sub(t0.elapsed());
        let agent = Conn::connect(
            "rcssservermj agent",
            &cfg.agent_addr,
            AGENT_MAX_FRAME_BYTES,
            left,
        )?;
        let mut s = Session {
            cfg,
            agent,
            monitor,
            perception: Perception::default(),
            cycles: 0,
            commanded: false,
            last: None,
            monitor_messages,
            out: String::with_capacity(1024),
        };
        s.agent.send(&init)?;
        let deadline = t0 + st.max(Duration::from_millis(100));
        s.receive(deadline, 0)?;
        let p = &s.perception;
        if p.unknown_joints > 0 || p.num_joints() != T1_JOINTS {
            return Err(ClientError::Protocol(format!(
                "the joined robot is not a T1: its perception has {} of the T1's {T1_JOINTS} joints (missing {:?}) and {} others",
                p.num_joints(),
                p.missing_joints(),
                p.unknown_joints
            )));
        }
        if p.torso_pos_m.is_none() || p.torso_quat_wxyz.is_none() {
            return Err(ClientError::Protocol(
                "the perception carries no torso pose (`pos`, `quat`): not rcsssmj 0.2?".into(),
            ));
        }
        Ok(s)
    }

    /// Reads the next agent message by `deadline`, draining the monitor meanwhile (an
    /// unread monitor fills its socket and then blocks the server's simulation thread).
    fn receive(&mut self, deadline: Instant, cycle: u64) -> Result<(), ClientError> {
        loop {
            self.drain_monitor()?;
            let left = deadline.saturating_duration_since(Instant::now());
            let slice = left.min(Duration::from_millis(50));
            match self.agent.recv(slice.max(Duration::from_millis(1))) {
                Ok(msg) => {
                    self.perception = Perception::parse(msg)
                        .map_err(|source| ClientError::Percept { cycle, source })?;
                    return Ok(());
                }
                Err(FrameError::Timeout { .. }) if Instant::now() < deadline => continue,
                Err(FrameError::Timeout { peer, addr, .. }) => {
                    return Err(ClientError::Frame(FrameError::Timeout {
                        peer,
                        addr,
                        after_s: self.cfg_timeout_for(cycle).as_secs_f64(),
                    }));
                }
                Err(e) => return Err(e.into()),
            }
        }
    }

    fn cfg_timeout_for(&self, cycle: u64) -> Duration {
        if cycle == 0 {
            self.cfg.startup_timeout
        } else {
            self.cfg.timeout
        }
    }

    /// Reads and discards whatever the monitor has sent (bounded per call).
    fn drain_monitor(&mut self) -> Result<(), ClientError> {
        if let Some(m) = self.monitor.as_mut() {
            for _ in 0..1000 {
                if m.try_recv()?.is_none() {
                    break;
                }
                self.monitor_messages += 1;
            }
        }
        Ok(())
    }

    /// The last perception (after [`Session::connect`]: the join's).
    pub fn perception(&self) -> &Perception {
        &self.perception
    }

    /// Perceptions received since the join.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    pub fn has_monitor(&self) -> bool {
        self.monitor.is_some()
    }

    /// Monitor messages read (and discarded) so far.
    pub fn monitor_messages(&self) -> u64 {
        self.monitor_messages
    }

    /// The last joint commands sent, as the server parsed them.
    pub fn last_commands(&self) -> Option<&[WireCommand]> {
        self.last.as_deref()
    }

    /// One cycle: the reply to the current perception, then the next perception.
    ///
    /// `commands`: all 23 joints (effector order), or `None` to send only `(syn)` (every
    /// joint keeps its last command). `beam`: `(x, y, yaw_deg)` before the joints (only
    /// honoured before kick-off). The reply acts one cycle late (module doc); the returned
    /// perception is that of the state the server had stepped to meanwhile.
    pub fn step(
        &mut self,
        commands: Option<&[MotorCommand]>,
        beam: Option<(f64, f64, f64)>,
    ) -> Result<&Perception, ClientError> {
        let cycle = self.cycles + 1;
        self.out.clear();
        if let Some((x, y, yaw)) = beam {
            self.out.push_str(&effector::beam(x, y, yaw)?);
        }
        match commands {
            Some(c) => {
                let w = effector::wire_commands(c)?;
                effector::write_motors(&mut self.out, &w);
                self.last = Some(w);
                self.commanded = true;
            }
            None if !self.commanded => {
                return Err(ClientError::Protocol(
                    "the first reply must command all 23 joints: a joining T1's actuators hold \
                     garbage targets until their first command"
                        .into(),
                ));
            }
            None => self.out.push_str(effector::SYN),
        }
        self.agent.send(&self.out)?;
        let deadline = Instant::now() + self.cfg.timeout;
        self.receive(deadline, cycle)?;
        self.cycles = cycle;
        Ok(&self.perception)
    }

    /// Sends a raw monitor command (see `effector::monitor`).
    pub fn monitor_command(&mut self, command: &str) -> Result<(), ClientError> {
        match self.monitor.as_mut() {
            Some(m) => Ok(m.send(command)?),
            None => Err(ClientError::Protocol(
                "monitor command without a monitor connection".into(),
            )),
        }
    }

    /// Places this robot with the monitor (torso at `pos_m` with `quat_wxyz`, every joint
    /// reset to 0), then steps with `(syn)` (the sticky commands keep acting) until a
    /// perception shows the torso within 3 cm of `pos_m`, at most `max_cycles` cycles.
    /// Returns the cycles it took. The monitor thread hands the command to the simulation
    /// whenever it has read it, so the cycle it acts in is not fixed: hence the wait.
    pub fn place(
        &mut self,
        pos_m: [f64; 3],
        quat_wxyz: [f64; 4],
        max_cycles: u32,
    ) -> Result<u32, ClientError> {
        if !self.commanded {
            return Err(ClientError::Protocol(
                "place after the first reply: command all 23 joints first".into(),
            ));
        }
        let team = self.cfg.team.clone();
        let cmd = effector::monitor::place_agent(self.cfg.unum, &team, pos_m, quat_wxyz)?;
        self.monitor_command(&cmd)?;
        for k in 1..=max_cycles {
            let p = self.step(None, None)?;
            if let Some(t) = p.torso_pos_m {
                let d2: f64 = (0..3).map(|i| (t[i] - pos_m[i]).powi(2)).sum();
                if d2.sqrt() < 0.03 {
                    return Ok(k);
                }
            }
        }
        Err(ClientError::Protocol(format!(
            "the monitor's placement at {pos_m:?} did not show within {max_cycles} cycles (torso at {:?}); wrong team name `{team}`?",
            self.perception.torso_pos_m
        )))
    }
}
