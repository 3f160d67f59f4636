//! RCSSServerMJ's protocol (rcsssmj 0.2.1) on skillopt's Booster T1 (`skillopt_sim::T1World`):
//! the agent port (init, beam, PD motor effectors, syn; perceptions in the real layout, units
//! and truncation) and the monitor port (placement and game commands, an RSMP state stream),
//! one thread, `poll(2)` over every connection ([`crate::conn`]).
//!
//! The cycle is the real server's parallel sync loop (`server.py`, `_parallel_update_loop`):
//!
//! 1. agents whose `init` arrived are activated (a T1 spawned at the side line, x = -(2 unum
//!    + 1) for the left team, y = 21 m, facing -y);
//! 2. the server waits until every active agent sent one message (its reply to the previous
//!    perception);
//! 3. every active agent gets the perception of the current state, the new ones included;
//! 4. the collected actions are realised (beam, sticky motor commands) and every robot steps
//!    20 ms (4 x 5 ms), the PD law recomputed at each 5 ms step by `T1World`;
//! 5. the monitor commands of the cycle act;
//! 6. every 2nd step the monitors get a state message.
//!
//! So a reply to perception k acts in the step after perception k+1, as on the real server
//! (its "one cycle late").
//!
//! The team is one world: one `T1World` with `--robots N` T1s and rcsssmj's ball
//! (`T1World::with_robots`, `T1World::add_ball`), so the robots collide with each other (every
//! collision part with every part of another robot, as in rcsssmj's MuJoCo world where all
//! collision geoms have `contype`/`conaffinity` 1) and every robot touches the ball. Each
//! player's perception, `See` ([`vision`]) and its node in the monitor stream are read from
//! that one world. rcsssmj attaches a robot to its MuJoCo model when its agent joins and
//! detaches it when it leaves; here the N robots are always in the world, and a robot no agent
//! holds is parked lying limp outside the field (`PARK_Y_M`, 1.5 m apart), out of everyone's
//! way, and not shown or seen. When nobody plays, the world is reset (the ball stays where it
//! is), so the next session starts from the same state as the first. One world also means one
//! fate: if it diverges, every player is dropped and the world reset.
//!
//! Faults stay with the peer that made them (the real server dies on an unknown effector name
//! and on an `init` before its first step): a malformed, oversized or non-text message, an
//! unknown effector, a non-finite number, a first message that is not `(init T1 team unum)`, a
//! taken player number or a full server, a peer that does not read, an agent that stays
//! silent longer than the agent timeout: logged, that connection closed, its robot freed
//! (parked); the server and the other agents go on.

pub mod vision;
pub mod wire;

use crate::conn::{self, Conn, log};
use skillopt_sim::t1::T1_BALL_RADIUS_M;
use skillopt_sim::{MotorCommand, T1Config, T1World};
use std::net::{IpAddr, Ipv4Addr, SocketAddr, TcpListener};
use std::os::fd::AsRawFd;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};
use wire::{AgentCommand, MonitorCommand, PerceptContext};

/// Cap on one agent or monitor message (a T1 motor message is ~600 bytes).
pub const MAX_FRAME_BYTES: u32 = 64 * 1024;
/// Monitor commands held for the next cycle at most (all monitors together).
pub const MAX_QUEUED_MONITOR_COMMANDS: usize = 1024;
/// MuJoCo steps per cycle and their length (the server's `n_substeps`, `timestep`).
const SUBSTEPS: usize = 4;
const SUBSTEP_S: f64 = 0.005;
/// The spawn line: half the field width (18 m) plus the border (3 m).
const SPAWN_Y_M: f64 = 21.0;
/// Where robots no agent holds lie: beyond the spawn line, robot `r` at x = -16 + 1.5 r.
const PARK_Y_M: f64 = 28.0;
/// rcsssmj's `PlayMode` values, in its order (the monitor's `play_mode` is an index).
pub const PLAY_MODES: [&str; 22] = [
    "BeforeKickOff",
    "KickOff_Left",
    "KickOff_Right",
    "PlayOn",
    "KickIn_Left",
    "KickIn_Right",
    "corner_kick_left",
    "corner_kick_right",
    "goal_kick_left",
    "goal_kick_right",
    "offside_left",
    "offside_right",
    "GameOver",
    "Goal_Left",
    "Goal_Right",
    "free_kick_left",
    "free_kick_right",
    "direct_free_kick_left",
    "direct_free_kick_right",
    "penalty_kick_left",
    "penalty_kick_right",
    "penalty_shoot_left",
];

#[derive(Debug, Clone)]
pub struct Options {
    pub bind: IpAddr,
    /// 0: any free port (tests).
    pub agent_port: u16,
    pub monitor_port: u16,
    /// Robots this server simulates (the players it takes, both teams together).
    pub robots: usize,
    /// An active agent that sends nothing for this long is dropped (the real server: 5 s).
    pub agent_timeout: Duration,
    /// A connection that sends no `init` for this long is dropped.
    pub handshake_timeout: Duration,
    /// Open connections at most (both ports); more are closed at once.
    pub max_connections: usize,
    /// Output a peer may leave unread before it is dropped.
    pub max_agent_backlog_bytes: usize,
    pub max_monitor_backlog_bytes: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            bind: IpAddr::V4(Ipv4Addr::LOCALHOST),
            agent_port: 60000,
            monitor_port: 60001,
            robots: 1,
            agent_timeout: Duration::from_secs(10),
            handshake_timeout: Duration::from_secs(10),
            max_connections: 1024,
            max_agent_backlog_bytes: 1 << 20,
            max_monitor_backlog_bytes: 16 << 20,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("cannot listen on {addr} ({port_name} port): {source}")]
    Bind {
        addr: SocketAddr,
        port_name: &'static str,
        source: std::io::Error,
    },
    #[error("--robots must be 1-22, got {0}")]
    Robots(usize),
    #[error("cannot build the T1 world: {0}")]
    Sim(#[from] skillopt_sim::SimError),
    #[error("poll failed: {0}")]
    Poll(std::io::Error),
}

/// Counters of one server run (for tests and the log).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Stats {
    pub cycles: u64,
    pub accepted: u64,
    pub refused_over_cap: u64,
    pub dropped: u64,
    pub open_now: usize,
    pub agents_now: usize,
}

struct AgentState {
    /// The robot (world index) after `init`.
    robot: Option<usize>,
    side: usize,
    unum: u32,
    /// Has had its first perception (before that it waits for the next cycle).
    active: bool,
    /// Sent its message of this cycle.
    replied: bool,
    /// Sticky per-joint commands, SI units.
    commands: Vec<MotorCommand>,
    beam: Option<(f64, f64, f64)>,
    /// The last perception sent or, before the first, the init.
    waiting_since: Instant,
}

struct MonitorState {
    sent_full: bool,
    /// The ball's transform as last sent to this monitor (a diff sends it again only where an
    /// element moved more than 0.005, as rcsssmj's `TransformNode.update`).
    ball_slt: [f64; 16],
}

enum Role {
    Agent(Box<AgentState>),
    Monitor(MonitorState),
}

struct Client {
    conn: Conn,
    role: Role,
    since: Instant,
    drop_reason: Option<String>,
}

/// A player's side, number and head, left foot and right foot markers (world, m).
type Markers = (usize, u32, [f64; 3], [f64; 3], [f64; 3]);

pub struct Server {
    opts: Options,
    agent_listener: TcpListener,
    monitor_listener: TcpListener,
    clients: Vec<Client>,
    /// The one world of every robot and the ball.
    world: T1World,
    /// Which robots agents hold.
    claimed: Vec<bool>,
    effectors: Vec<String>,
    perceptors: Vec<String>,
    /// Body indices of the head (`H2`, camera and head marker) and the feet (markers).
    head_body: usize,
    lfoot_body: usize,
    rfoot_body: usize,
    teams: [Option<String>; 2],
    play_mode: usize,
    play_time_ms: u64,
    /// The server's `mj_data.time`: 5 ms added per MuJoCo step.
    sim_time_s: f64,
    /// Steps run (the server's `frame_id`).
    frame: u64,
    stop: Arc<AtomicBool>,
    monitor_queue: Vec<MonitorCommand>,
    /// The commands taken at the start of this cycle, applied after its step: the real
    /// server collects them before it waits for the agents, so one that arrives during that
    /// wait acts after the next cycle's step (recorded: a placement shows in the second
    /// perception after the command).
    monitor_due: Vec<MonitorCommand>,
    stats: Stats,
    text: String,
    pollfds: Vec<libc::pollfd>,
    /// Scratch: the players' markers for `See` (side, number, head, left foot, right foot).
    players: Vec<Markers>,
    /// One limp command per joint (parked robots).
    limp: Vec<MotorCommand>,
}

fn t1_config() -> T1Config {
    T1Config {
        // The server realises a reply after sending the next perception, which is the real
        // server's one-cycle lateness already.
        action_delay: false,
        ..T1Config::default()
    }
}

impl Server {
    pub fn bind(opts: Options) -> Result<Server, ServeError> {
        if opts.robots == 0 || opts.robots > 22 {
            return Err(ServeError::Robots(opts.robots));
        }
        let listen = |port: u16, port_name: &'static str| {
            let addr = SocketAddr::new(opts.bind, port);
            let err = |source| ServeError::Bind {
                addr,
                port_name,
                source,
            };
            let l = TcpListener::bind(addr).map_err(err)?;
            l.set_nonblocking(true).map_err(err)?;
            Ok::<_, ServeError>(l)
        };
        let agent_listener = listen(opts.agent_port, "agent")?;
        let monitor_listener = listen(opts.monitor_port, "monitor")?;
        let model = skillopt_sim::T1Model::builtin().map_err(skillopt_sim::SimError::from)?;
        let first = T1World::with_robots(model, &t1_config(), opts.robots)?;
        let effectors = first
            .model()
            .joints()
            .iter()
            .map(|j| j.effector.clone())
            .collect();
        let perceptors = first
            .model()
            .joints()
            .iter()
            .map(|j| j.perceptor.clone())
            .collect();
        let body = |name: &str| {
            first.model().body_index(name).ok_or_else(|| {
                ServeError::Sim(skillopt_sim::SimError::Diverged {
                    time_s: 0.0,
                    what: format!("the T1 model has no body `{name}`"),
                })
            })
        };
        let (head_body, lfoot_body, rfoot_body) = (
            body("H2")?,
            body("left_foot_link")?,
            body("right_foot_link")?,
        );
        let mut world = first;
        world.add_ball();
        let mut server = Server {
            agent_listener,
            monitor_listener,
            clients: Vec::new(),
            claimed: vec![false; opts.robots],
            world,
            effectors,
            perceptors,
            head_body,
            lfoot_body,
            rfoot_body,
            teams: [None, None],
            play_mode: 0,
            play_time_ms: 0,
            sim_time_s: 0.0,
            frame: 0,
            stop: Arc::new(AtomicBool::new(false)),
            monitor_queue: Vec::new(),
            monitor_due: Vec::new(),
            stats: Stats::default(),
            text: String::with_capacity(8 * 1024),
            pollfds: Vec::new(),
            players: Vec::new(),
            limp: Vec::new(),
            opts,
        };
        server.limp = vec![MotorCommand::default(); server.effectors.len()];
        for r in 0..server.opts.robots {
            server.park(r);
        }
        Ok(server)
    }

    /// Robot `r` out of play: lying on its back, limp, at its place beyond the spawn line.
    fn park(&mut self, r: usize) {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        self.world.place_robot(
            r,
            [-16.0 + 1.5 * r as f64, PARK_Y_M, 0.25],
            [h, 0.0, -h, 0.0],
        );
        self.world
            .set_robot_commands(r, &self.limp)
            .expect("one command per joint");
    }

    pub fn agent_addr(&self) -> SocketAddr {
        self.agent_listener.local_addr().expect("bound")
    }

    pub fn monitor_addr(&self) -> SocketAddr {
        self.monitor_listener.local_addr().expect("bound")
    }

    /// Setting it ends [`Server::run`] within about 100 ms.
    pub fn stop_handle(&self) -> Arc<AtomicBool> {
        self.stop.clone()
    }

    pub fn stats(&self) -> Stats {
        let mut s = self.stats.clone();
        s.open_now = self.clients.len();
        s.agents_now = self.claimed.iter().filter(|c| **c).count();
        s
    }

    /// Serves until `killsim` or the stop handle.
    pub fn run(&mut self) -> Result<Stats, ServeError> {
        while !self.stop.load(Ordering::Relaxed) {
            self.wait()?;
            self.accept_all();
            self.service();
            self.reap();
            if self.cycle_due() {
                self.cycle();
                // Agents that answered at once have their reply buffered already.
                self.service_buffered();
                self.reap();
            }
            self.check_timeouts();
            self.reap();
        }
        for c in &mut self.clients {
            let _ = c.conn.flush();
        }
        Ok(self.stats())
    }

    fn wait(&mut self) -> Result<(), ServeError> {
        self.pollfds.clear();
        self.pollfds
            .push(conn::pollfd(self.agent_listener.as_raw_fd(), false));
        self.pollfds
            .push(conn::pollfd(self.monitor_listener.as_raw_fd(), false));
        for c in &self.clients {
            let mut p = conn::pollfd(c.conn.fd(), c.conn.has_output());
            if matches!(&c.role, Role::Agent(a) if Self::waits(a)) {
                p.events &= !libc::POLLIN;
            }
            self.pollfds.push(p);
        }
        conn::poll(&mut self.pollfds, Duration::from_millis(100)).map_err(ServeError::Poll)?;
        Ok(())
    }

    /// An agent that sent its message of this cycle, or that joined and waits for its first
    /// perception, reads nothing more until the cycle (one message per agent and cycle).
    fn waits(a: &AgentState) -> bool {
        a.replied || (a.robot.is_some() && !a.active)
    }

    fn accept_all(&mut self) {
        for is_monitor in [false, true] {
            let limits = conn::AcceptLimits {
                max_open: self.opts.max_connections,
                max_frame: MAX_FRAME_BYTES,
                max_out: if is_monitor {
                    self.opts.max_monitor_backlog_bytes
                } else {
                    self.opts.max_agent_backlog_bytes
                },
            };
            let l = if is_monitor {
                &self.monitor_listener
            } else {
                &self.agent_listener
            };
            let new = conn::accept_pending(
                l,
                &limits,
                self.clients.len(),
                &mut self.stats.refused_over_cap,
            );
            for conn in new {
                self.stats.accepted += 1;
                let role = if is_monitor {
                    Role::Monitor(MonitorState {
                        sent_full: false,
                        ball_slt: [0.0; 16],
                    })
                } else {
                    Role::Agent(Box::new(AgentState {
                        robot: None,
                        side: 0,
                        unum: 0,
                        active: false,
                        replied: false,
                        commands: vec![MotorCommand::default(); self.effectors.len()],
                        beam: None,
                        waiting_since: Instant::now(),
                    }))
                };
                self.clients.push(Client {
                    conn,
                    role,
                    since: Instant::now(),
                    drop_reason: None,
                });
                if is_monitor {
                    // At once, not at the next step: with no agent this server does not step
                    // (the real one free-runs), and clients wait for a first state message
                    // before they send `init`.
                    let k = self.clients.len() - 1;
                    self.send_monitor(k);
                }
            }
        }
    }

    fn service(&mut self) {
        for k in 0..self.clients.len() {
            crate::conn::service_peer(self, k);
        }
    }

    fn service_buffered(&mut self) {
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_none() {
                self.handle_frames(k);
            }
        }
    }

    fn agent_waits(&self, k: usize) -> bool {
        matches!(&self.clients[k].role, Role::Agent(a) if Self::waits(a))
    }

    fn handle_frames(&mut self, k: usize) {
        while self.clients[k].drop_reason.is_none() && !self.agent_waits(k) {
            match self.clients[k].conn.next_frame() {
                Ok(Some(text)) => match self.clients[k].role {
                    Role::Agent(_) => self.agent_message(k, &text),
                    Role::Monitor(_) => self.monitor_message(k, &text),
                },
                Ok(None) => break,
                Err(e) => self.mark(k, e.to_string()),
            }
        }
    }

    fn mark(&mut self, k: usize, reason: String) {
        let c = &mut self.clients[k];
        if c.drop_reason.is_none() {
            c.drop_reason = Some(reason);
        }
    }

    fn agent_mut(&mut self, k: usize) -> &mut AgentState {
        match &mut self.clients[k].role {
            Role::Agent(a) => a,
            Role::Monitor(_) => unreachable!("an agent's index"),
        }
    }

    fn agent_message(&mut self, k: usize, text: &str) {
        let cmds = match wire::parse_agent(text, &self.effectors) {
            Ok(c) => c,
            Err(e) => return self.mark(k, format!("malformed agent message: {e}")),
        };
        if self.agent_mut(k).robot.is_none() {
            // rcsssmj's `parse_init`: the first message is exactly one init.
            return match cmds.as_slice() {
                [AgentCommand::Init { model, team, unum }] => {
                    if let Err(e) = self.join(k, model, team, *unum) {
                        self.mark(k, e);
                    }
                }
                _ => self.mark(
                    k,
                    "the first message must be (init T1 <team> <unum>)".into(),
                ),
            };
        }
        for c in cmds {
            let a = self.agent_mut(k);
            match c {
                AgentCommand::Motor { joint, fields } => {
                    let [q, dq, kp, kd, tau] = fields;
                    a.commands[joint] = MotorCommand {
                        // Python's math.radians.
                        q_rad: q.to_radians(),
                        dq_rad_s: dq.to_radians(),
                        kp,
                        kd,
                        tau_nm: tau,
                    };
                }
                AgentCommand::Beam { x_m, y_m, yaw_deg } => a.beam = Some((x_m, y_m, yaw_deg)),
                AgentCommand::Init { .. } => {
                    log(format_args!(
                        "{}: a second (init ..) ignored",
                        self.clients[k].conn.peer
                    ));
                }
                AgentCommand::Syn | AgentCommand::Say => {}
            }
        }
        let a = self.agent_mut(k);
        a.replied = true;
    }

    /// `(init T1 team unum)`: a side for the team, the player number checked, a robot
    /// claimed; the agent gets its first perception in the next cycle.
    fn join(&mut self, k: usize, model: &str, team: &str, unum: u32) -> Result<(), String> {
        if model != "T1" {
            return Err(format!(
                "robot model `{model}` is not simulated here (only T1)"
            ));
        }
        let ok_name = !team.is_empty()
            && team.len() <= 32
            && team
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
        if !ok_name {
            return Err(format!(
                "team name `{team}`: expected 1-32 characters of A-Z a-z 0-9 _ -"
            ));
        }
        if unum == 0 {
            return Err("player number 0: expected 1-99".into());
        }
        let side = match self.teams.iter().position(|t| t.as_deref() == Some(team)) {
            Some(s) => s,
            None => match self.teams.iter().position(Option::is_none) {
                Some(s) => s,
                None => {
                    return Err(format!(
                        "team `{team}` refused: `{}` and `{}` are playing",
                        self.teams[0].as_deref().unwrap_or(""),
                        self.teams[1].as_deref().unwrap_or("")
                    ));
                }
            },
        };
        let taken = self.clients.iter().enumerate().any(|(j, c)| {
            j != k
                && c.drop_reason.is_none()
                && matches!(&c.role, Role::Agent(a) if a.robot.is_some() && a.side == side && a.unum == unum)
        });
        if taken {
            return Err(format!("player {unum} of team `{team}` is taken"));
        }
        self.free_marked_robots();
        if !self.claimed.contains(&true) {
            // The last players may have left in this very wake-up, before `reap` saw them.
            self.reset_game();
        }
        let Some(r) = self.claimed.iter().position(|c| !c) else {
            return Err(format!(
                "no free robot: this server simulates {} (start it with --robots N for a team)",
                self.opts.robots
            ));
        };
        self.claimed[r] = true;
        self.teams[side] = Some(team.to_string());
        let a = self.agent_mut(k);
        a.robot = Some(r);
        a.side = side;
        a.unum = unum;
        a.waiting_since = Instant::now();
        log(format_args!(
            "{}: player {unum} of team {team} ({}) joined on robot {r}",
            self.clients[k].conn.peer,
            ["left", "right"][side]
        ));
        Ok(())
    }

    /// Robots of agents already marked for dropping are free for a newcomer.
    fn free_marked_robots(&mut self) {
        for j in 0..self.clients.len() {
            if self.clients[j].drop_reason.is_some()
                && let Role::Agent(a) = &mut self.clients[j].role
                && let Some(r) = a.robot.take()
            {
                self.claimed[r] = false;
                self.park(r);
            }
        }
    }

    fn monitor_message(&mut self, k: usize, text: &str) {
        let cmds = match wire::parse_monitor(text) {
            Ok(c) => c,
            Err(e) => return self.mark(k, format!("malformed monitor message: {e}")),
        };
        for c in cmds {
            if c == MonitorCommand::KillSim {
                log(format_args!("killsim from {}", self.clients[k].conn.peer));
                self.stop.store(true, Ordering::Relaxed);
            } else if !self.claimed.contains(&true) {
                // Nothing steps: the real server would apply it at its next (free-running)
                // step, i.e. at once.
                self.monitor_now(c);
            } else if self.monitor_queue.len() >= MAX_QUEUED_MONITOR_COMMANDS {
                return self.mark(
                    k,
                    format!(
                        "sent more than {MAX_QUEUED_MONITOR_COMMANDS} monitor commands in one cycle"
                    ),
                );
            } else {
                self.monitor_queue.push(c);
            }
        }
    }

    fn monitor_now(&mut self, c: MonitorCommand) {
        match c {
            MonitorCommand::PlaceAgent {
                unum,
                team,
                pos_m,
                quat_wxyz,
            } => {
                let side = match team.as_str() {
                    "Left" | "left" => Some(0),
                    "Right" | "right" => Some(1),
                    t => self.teams.iter().position(|n| n.as_deref() == Some(t)),
                };
                let robot = side.and_then(|side| {
                    self.clients.iter().find_map(|c| match &c.role {
                        Role::Agent(a)
                            if a.side == side && a.unum == unum && c.drop_reason.is_none() =>
                        {
                            a.robot
                        }
                        _ => None,
                    })
                });
                let Some(r) = robot else {
                    log(format_args!(
                        "monitor: player {unum} of team {team} does not exist; placement ignored"
                    ));
                    return;
                };
                // The server's place_at + init_joints: the torso at that pose (lying, if so
                // given), joints zeroed, at rest.
                self.world.place_robot(r, pos_m, quat_wxyz);
            }
            MonitorCommand::KickOff { left } => {
                self.play_mode = if left.unwrap_or(true) { 1 } else { 2 };
            }
            MonitorCommand::PlayMode(m) => {
                // rcsssmj 0.2.1's SetPlayModeCommand only logs (its request is commented out).
                log(format_args!(
                    "monitor: (playMode {m}) ignored, as rcsssmj 0.2.1 does"
                ));
            }
            MonitorCommand::Ball { pos_m, vel_m_s } => match pos_m {
                // rcsssmj's place_at: identity orientation, that velocity or none, no spin.
                Some(p) => self.world.place_ball(p, vel_m_s.unwrap_or([0.0; 3])),
                None => log(format_args!(
                    "monitor: (ball ..) without (pos x y z) ignored, as rcsssmj does"
                )),
            },
            MonitorCommand::DropBall => {
                // The referee's drop_ball: where it is, on the ground, at rest; play on.
                if let Some(b) = self.world.ball() {
                    self.world
                        .place_ball([b.pos_m[0], b.pos_m[1], T1_BALL_RADIUS_M], [0.0; 3]);
                }
                self.play_mode = 3;
            }
            MonitorCommand::KillSim => self.stop.store(true, Ordering::Relaxed),
        }
    }

    fn cycle_due(&self) -> bool {
        let mut any = false;
        for c in &self.clients {
            if c.drop_reason.is_some() {
                continue;
            }
            if let Role::Agent(a) = &c.role
                && a.robot.is_some()
            {
                if a.active && !a.replied {
                    return false;
                }
                any = true;
            }
        }
        any
    }

    fn cycle(&mut self) {
        // (1) + (3): perceptions of the current state, the newly joined included.
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_some() {
                continue;
            }
            let Role::Agent(a) = &mut self.clients[k].role else {
                continue;
            };
            let Some(r) = a.robot else { continue };
            if !a.active {
                a.active = true;
                let x = if a.side == 0 { -1.0 } else { 1.0 } * (2 * a.unum + 1) as f64;
                // From its parking place to the spawn line (the others and the ball stay).
                self.world.beam_robot(r, x, SPAWN_Y_M, -90.0);
                a.commands.fill(MotorCommand::default());
            }
            a.replied = false;
            a.waiting_since = Instant::now();
            self.send_perception(k);
        }
        // (4) the actions, then the step.
        let beam_ok = matches!(
            PLAY_MODES[self.play_mode],
            "BeforeKickOff" | "Goal_Left" | "Goal_Right"
        );
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_some() {
                continue;
            }
            let Role::Agent(a) = &mut self.clients[k].role else {
                continue;
            };
            let Some(r) = a.robot else { continue };
            if let Some((x, y, yaw)) = a.beam.take()
                && beam_ok
            {
                // soccer_sim.beam_agent: own half, mirrored for the right team.
                let (x, yaw) = if a.side == 0 {
                    (-x.abs(), yaw)
                } else {
                    (x.abs(), yaw + 180.0)
                };
                self.world.beam_robot(r, x, y, yaw);
            }
            self.world
                .set_robot_commands(r, &a.commands)
                .expect("one command per joint");
        }
        if let Err(e) = self.world.step_team() {
            // One world, one fate: every player's robot was in it.
            let reason = format!("the team's simulation diverged ({e})");
            for k in 0..self.clients.len() {
                if matches!(&self.clients[k].role, Role::Agent(a) if a.robot.is_some()) {
                    self.mark(k, reason.clone());
                }
            }
            self.reset_world();
        }
        for _ in 0..SUBSTEPS {
            self.sim_time_s += SUBSTEP_S;
        }
        self.frame += 1;
        self.stats.cycles += 1;
        if !matches!(
            PLAY_MODES[self.play_mode],
            "BeforeKickOff" | "GameOver" | "Goal_Left" | "Goal_Right"
        ) {
            self.play_time_ms += 20;
        }
        // (5) monitor commands act after the physics (`_post_step`): those taken at the start
        // of the previous cycle; the ones that came since are taken now.
        let due = std::mem::replace(
            &mut self.monitor_due,
            std::mem::take(&mut self.monitor_queue),
        );
        for c in due {
            self.monitor_now(c);
        }
        // (6) monitors, every 2nd frame (RSMPMonitor's update_interval).
        if self.frame.is_multiple_of(2) {
            for k in 0..self.clients.len() {
                if self.clients[k].drop_reason.is_none() {
                    self.send_monitor(k);
                }
            }
        }
    }

    fn send_perception(&mut self, k: usize) {
        let Role::Agent(a) = &self.clients[k].role else {
            return;
        };
        let Some(r) = a.robot else { return };
        let ctx = PerceptContext {
            time_s: self.sim_time_s,
            play_time_s: self.play_time_ms as f64 / 1000.0,
            play_mode: PLAY_MODES[self.play_mode],
            team_left: self.teams[0].as_deref(),
            team_right: self.teams[1].as_deref(),
        };
        wire::write_perception(
            &mut self.text,
            self.world.robot_perception(r),
            &self.perceptors,
            &ctx,
        );
        // Vision every 2nd frame (SoccerSimulation's vision_interval).
        if self.frame.is_multiple_of(2) {
            let head = self.body_frame(r, self.head_body);
            let cam = vision::Camera {
                pos_m: vision::point_in(head, vision::CAMERA_IN_H2),
                quat_wxyz: head.1,
            };
            let ball = self.world.ball_sensed_pos_m();
            let mut markers = std::mem::take(&mut self.players);
            markers.clear();
            for c in &self.clients {
                let Role::Agent(a) = &c.role else { continue };
                let Some(r) = a.robot.filter(|_| a.active && c.drop_reason.is_none()) else {
                    continue;
                };
                markers.push((
                    a.side,
                    a.unum,
                    vision::point_in(
                        self.body_frame(r, self.head_body),
                        vision::HEAD_MARKER_IN_H2,
                    ),
                    self.body_frame(r, self.lfoot_body).0,
                    self.body_frame(r, self.rfoot_body).0,
                ));
            }
            let players: Vec<vision::PlayerMarkers> = markers
                .iter()
                .map(
                    |&(side, unum, head_m, lfoot_m, rfoot_m)| vision::PlayerMarkers {
                        team: self.teams[side].as_deref().unwrap_or(""),
                        unum,
                        head_m,
                        lfoot_m,
                        rfoot_m,
                    },
                )
                .collect();
            vision::push_see(&mut self.text, &cam, ball, &players);
            drop(players);
            self.players = markers;
        }
        if let Err(e) = self.clients[k].conn.send(&self.text) {
            self.mark(k, e.to_string());
        }
    }

    /// `((RSMP 1 0)((gt 1 0)t)((sg 1 0)full|diff ..)((gs 1 0)..))`. The scene graph: the
    /// world's root node, in it the ball's node as rcsssmj writes it (full: `(nd DSC(ball)(nd
    /// TRF(SLT ..)(nd SMN (setVisible 1)(load StdUnitSphere)(sMat ball)(sSc 0.11 0.11 0.11))))`,
    /// diff: `(nd(nd TRF(SLT ..)(nd)))` or `(nd(nd(nd)))` unmoved), then a stand-in per robot:
    /// a node with its agent description and the torso's world transform (`SLT`, column-major,
    /// 4 decimals, as the real one prints transforms), no geometry; no goals or field.
    fn send_monitor(&mut self, k: usize) {
        use std::fmt::Write;
        let ball = self
            .world
            .ball_sensed_pos_m()
            .zip(self.world.ball_sensed_quat_wxyz())
            .map(|(p, q)| slt(q, p));
        let Role::Monitor(m) = &mut self.clients[k].role else {
            return;
        };
        let full = !m.sent_full;
        m.sent_full = true;
        let t = &mut self.text;
        t.clear();
        let _ = write!(t, "((RSMP 1 0)((gt 1 0){:.2})((sg 1 0)", self.sim_time_s);
        t.push_str(if full { "full" } else { "diff" });
        let push_slt = |t: &mut String, v: &[f64; 16]| {
            t.push_str("(SLT");
            for x in v {
                let _ = write!(t, " {x:.4}");
            }
            t.push(')');
        };
        if full {
            t.push_str("(nd TRF");
            push_slt(t, &slt([1.0, 0.0, 0.0, 0.0], [0.0; 3]));
        } else {
            t.push_str("(nd");
        }
        if let Some(b) = ball {
            if full {
                t.push_str("(nd DSC(ball)(nd TRF");
                push_slt(t, &b);
                t.push_str(
                    "(nd SMN (setVisible 1)(load StdUnitSphere)(sMat ball)(sSc 0.11 0.11 0.11))))",
                );
                m.ball_slt = b;
            } else if b
                .iter()
                .zip(&m.ball_slt)
                .any(|(x, y)| (x - y).abs() > 0.005)
            {
                t.push_str("(nd(nd TRF");
                push_slt(t, &b);
                t.push_str("(nd)))");
                m.ball_slt = b;
            } else {
                t.push_str("(nd(nd(nd)))");
            }
        }
        for c in &self.clients {
            let Role::Agent(a) = &c.role else { continue };
            let Some(r) = a.robot.filter(|_| a.active) else {
                continue;
            };
            let team = self.teams[a.side].as_deref().unwrap_or("");
            let p = self.world.robot_perception(r);
            let _ = write!(t, "(nd DSC(agent {team} {})(nd TRF", a.unum);
            push_slt(t, &slt(p.torso_quat_wxyz, p.torso_pos_m));
            t.push_str("))");
        }
        // The root node.
        t.push(')');
        t.push_str(")((gs 1 0)(time ");
        wire::push_py_float(t, self.play_time_ms as f64 / 1000.0);
        let _ = write!(
            t,
            ")(half 1)(score_left 0)(score_right 0)(play_mode {})",
            self.play_mode
        );
        if full {
            let _ = write!(
                t,
                "(team_left {})(team_right {})",
                self.teams[0].as_deref().unwrap_or("<LEFT>"),
                self.teams[1].as_deref().unwrap_or("<RIGHT>")
            );
        }
        t.push_str("))");
        if let Err(e) = self.clients[k].conn.send(&self.text) {
            self.mark(k, e.to_string());
        }
    }

    /// A body's world frame (origin, w x y z) of robot `r`.
    fn body_frame(&self, r: usize, body: usize) -> ([f64; 3], [f64; 4]) {
        self.world.robot_body_pose(r, body)
    }

    fn check_timeouts(&mut self) {
        let now = Instant::now();
        for k in 0..self.clients.len() {
            let c = &self.clients[k];
            if c.drop_reason.is_some() {
                continue;
            }
            let reason = match &c.role {
                Role::Agent(a) if a.robot.is_none() => {
                    (now.duration_since(c.since) > self.opts.handshake_timeout).then(|| {
                        format!(
                            "sent no (init ..) within {:.1} s",
                            self.opts.handshake_timeout.as_secs_f64()
                        )
                    })
                }
                Role::Agent(a) if a.active && !a.replied => {
                    (now.duration_since(a.waiting_since) > self.opts.agent_timeout).then(|| {
                        format!(
                            "silent: no reply to its perception for {:.1} s",
                            self.opts.agent_timeout.as_secs_f64()
                        )
                    })
                }
                _ => None,
            };
            if let Some(r) = reason {
                self.mark(k, r);
            }
        }
    }

    /// Closes the marked connections and frees their robots.
    fn reap(&mut self) {
        let mut k = 0;
        let mut freed = false;
        while k < self.clients.len() {
            let Some(reason) = self.clients[k].drop_reason.take() else {
                k += 1;
                continue;
            };
            let c = self.clients.swap_remove(k);
            self.stats.dropped += 1;
            match &c.role {
                Role::Agent(a) => {
                    if let Some(r) = a.robot {
                        self.claimed[r] = false;
                        // rcsssmj detaches a leaving player's robot: out of the others' way.
                        self.park(r);
                    }
                    if a.robot.is_some() || a.unum != 0 {
                        freed = true;
                        log(format_args!(
                            "{}: player {} dropped ({reason})",
                            c.conn.peer, a.unum
                        ));
                    } else if reason != conn::ConnError::Closed.to_string()
                        || self.stats.dropped.is_power_of_two()
                    {
                        log(format_args!(
                            "{}: connection dropped ({reason})",
                            c.conn.peer
                        ));
                    }
                }
                Role::Monitor(_) => {
                    log(format_args!("{}: monitor dropped ({reason})", c.conn.peer))
                }
            }
        }
        if freed {
            for side in 0..2 {
                let used = self.clients.iter().any(
                    |c| matches!(&c.role, Role::Agent(a) if a.robot.is_some() && a.side == side),
                );
                if !used {
                    self.teams[side] = None;
                }
            }
            if !self.claimed.contains(&true) {
                self.reset_game();
            }
        }
    }

    /// The world back to its start, every robot parked; the ball stays where it is.
    fn reset_world(&mut self) {
        let ball = self.world.ball();
        self.world.reset();
        if let Some(b) = ball.filter(|b| b.pos_m.iter().chain(&b.vel_m_s).all(|x| x.is_finite())) {
            self.world.set_ball(&b);
        }
        for r in 0..self.opts.robots {
            self.park(r);
        }
    }

    /// Nobody plays: the next session starts from the same state as the first (the world is
    /// reset, the ball stays where it is).
    fn reset_game(&mut self) {
        self.reset_world();
        self.play_mode = 0;
        self.play_time_ms = 0;
        self.sim_time_s = 0.0;
        self.frame = 0;
        self.monitor_queue.clear();
        self.monitor_due.clear();
    }
}

/// A transform as rcsssmj's monitor prints it: the 4x4 matrix of (rotation `q`, w x y z;
/// translation `p`) transposed, i.e. column-major (rotation columns, each with a 0, then the
/// position and 1).
fn slt(q: [f64; 4], p: [f64; 3]) -> [f64; 16] {
    let [w, x, y, z] = q;
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    let mut m = [0.0; 16];
    for col in 0..3 {
        for row in 0..3 {
            m[4 * col + row] = r[row][col];
        }
    }
    m[12] = p[0];
    m[13] = p[1];
    m[14] = p[2];
    m[15] = 1.0;
    m
}

impl crate::conn::Peers for Server {
    fn conn(&mut self, k: usize) -> &mut crate::conn::Conn {
        &mut self.clients[k].conn
    }
    fn dropped(&self, k: usize) -> bool {
        self.clients[k].drop_reason.is_some()
    }
    fn mark(&mut self, k: usize, reason: String) {
        Server::mark(self, k, reason)
    }
    fn waits(&self, k: usize) -> bool {
        self.agent_waits(k)
    }
    fn handle_frames(&mut self, k: usize) {
        Server::handle_frames(self, k)
    }
}
