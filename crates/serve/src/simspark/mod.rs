//! SimSpark's protocol (rcssserver3d 0.7.3) on skillopt's world: the agent port (scene,
//! init, beam, hinge effectors, syn; percepts) and the monitor port (scene graph stream,
//! trainer commands), one thread, `poll(2)` over every connection.
//!
//! The cycle, in the real server's order (agent sync mode): once every agent that has a
//! robot sent `(syn)`, (1) each agent gets the percept of the current state, (2) the
//! effectors it sent are realised (init, beam, joint speeds; speeds persist until changed,
//! as ODE's motor velocity does), (3) the world steps 20 ms, (4) each monitor gets the new
//! state. So a command sent with `(syn)` k shows in percept k+1 (SimSpark's one-cycle action
//! delay) and the monitor runs one message ahead of the percepts, as measured on the real
//! server (../shared/simspark/README.md). With `--real-time` the cycle runs every 20 ms of
//! wall time instead, whoever sent `(syn)`.
//!
//! Faults stay with the peer that made them: a malformed, oversized or non-text message, an
//! unknown effector, a peer that does not read or (with a robot, in sync mode) stays silent
//! longer than the agent timeout, or a connection that never sends `(scene ..)`: logged,
//! that connection closed, its robot parked; the server and the other agents go on.

pub mod command;
pub mod percept;
pub mod scene;
pub mod vision;

use crate::conn::{self, Conn, ConnError, log};
use command::{AgentCommand, TrainerCommand};
use percept::{PerceptContext, write_percept};
use scene::{PLAY_MODES, Scene, SceneRobot, matrix, write_delta_header, write_full_header};
use skillopt_sim::{CYCLE_S, PhysicsSettings, SimError, StartState, World, WorldConfig};
use std::net::{IpAddr, Ipv4Addr, SocketAddr, TcpListener};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Cap on one agent or trainer message (a Nao's effector message is ~500 bytes).
pub const MAX_AGENT_FRAME_BYTES: u32 = 64 * 1024;
/// Trainer commands held for the next cycle at most (all monitors together).
pub const MAX_QUEUED_TRAINER_COMMANDS: usize = 1024;

#[derive(Debug, Clone)]
pub struct Options {
    pub bind: IpAddr,
    /// 0: any free port (tests).
    pub agent_port: u16,
    pub monitor_port: u16,
    /// Robot type of the world before the first `(scene ..)`; a scene of another type
    /// rebuilds the world while no robot is in use.
    pub robot_type: u8,
    /// Robots the world holds (the team size this server accepts).
    pub robots: usize,
    pub real_time: bool,
    /// `(See (mypos ..) (myorien ..))` every 3rd cycle (SimSpark: `setSenseMyPos` in the
    /// robot file; off in the installed server).
    pub see_mypos: bool,
    /// The objects of `See` every 3rd cycle (goal posts, corner flags, ball, robots' parts;
    /// [`vision`]): on, as the real server (off: `See` only with `see_mypos`).
    pub see_objects: bool,
    /// SimSpark's vision noise (`addNoise true` in the installed robot file): off by default
    /// (deterministic); seeded per robot by `see_noise_seed`.
    pub see_noise: bool,
    pub see_noise_seed: u64,
    /// An agent with a robot that sends no `(syn)` for this long is dropped.
    pub agent_timeout: Duration,
    /// A connection that sends no `(scene ..)` (agent port) for this long is dropped.
    pub handshake_timeout: Duration,
    /// Open connections at most (both ports); more are closed at once.
    pub max_connections: usize,
    /// Output a peer may leave unread before it is dropped.
    pub max_agent_backlog_bytes: usize,
    pub max_monitor_backlog_bytes: usize,
    /// skillopt's physics behind the protocol (default: `PhysicsSettings::default()`, the
    /// SimSpark-like physics of docs/fidelity.md, "The default made SimSpark's").
    pub physics: PhysicsSettings,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            bind: IpAddr::V4(Ipv4Addr::LOCALHOST),
            agent_port: 3100,
            monitor_port: 3200,
            robot_type: 0,
            robots: 1,
            real_time: false,
            see_mypos: false,
            see_objects: true,
            see_noise: false,
            see_noise_seed: 0,
            agent_timeout: Duration::from_secs(10),
            handshake_timeout: Duration::from_secs(10),
            max_connections: 1024,
            max_agent_backlog_bytes: 1 << 20,
            max_monitor_backlog_bytes: 16 << 20,
            physics: PhysicsSettings::default(),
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
    #[error("robot type {0} does not exist (Nao types 0-4)")]
    RobotType(u8),
    #[error("--robots must be 1-22, got {0}")]
    Robots(usize),
    #[error(transparent)]
    Sim(#[from] SimError),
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
    /// World robot index.
    robot: Option<usize>,
    unum: u8,
    /// 0 left, 1 right (after `init`).
    side: Option<usize>,
    synced: bool,
    /// Sticky joint speeds, rad/s.
    speeds: Vec<f64>,
    beam: Option<(f64, f64, f64)>,
    init: Option<(u8, String)>,
    announce: bool,
    /// Last `(syn)` or, before the first, the robot's creation.
    waiting_since: Instant,
}

struct MonitorState {
    sent: Vec<[f64; 16]>,
    scene_version: u64,
    play_mode_sent: usize,
    want_full: bool,
}

enum Role {
    Agent(Box<AgentState>),
    Monitor(MonitorState),
}

struct Client {
    conn: Conn,
    role: Role,
    since: Instant,
    /// Set when the client is to be closed (with the reason logged).
    drop_reason: Option<String>,
}

pub struct Server {
    opts: Options,
    agent_listener: TcpListener,
    monitor_listener: TcpListener,
    clients: Vec<Client>,
    world: World,
    world_type: u8,
    /// Which robots agents hold, in the order they got them (the scene's order).
    claimed: Vec<usize>,
    scene: Scene,
    scene_version: u64,
    values: Vec<[f64; 16]>,
    teams: [String; 2],
    play_mode: usize,
    game_time_s: f64,
    /// Steps run; the server time is `cycles * 0.02 s`.
    cycles: u64,
    stop: Arc<AtomicBool>,
    trainer_queue: Vec<TrainerCommand>,
    rebuild_next_cycle: bool,
    stats: Stats,
    next_tick: Instant,
    text: String,
    cmds: Vec<Vec<f64>>,
    pollfds: Vec<libc::pollfd>,
    /// Per robot: its vision noise (calibration error and stream), when `see_noise`.
    noise: Vec<vision::Noise>,
    see: String,
    see_lines: String,
}

fn world_config(robot_type: u8, robots: usize, physics: PhysicsSettings) -> WorldConfig {
    WorldConfig {
        robot_type,
        robots,
        physics,
        ball: true,
        noise: None,
        // The server realises a cycle's commands after sending that cycle's percepts, which
        // is SimSpark's one-cycle delay already.
        action_delay: false,
    }
}

/// Where unused robots wait: off the field (|y| > 10 m), one metre apart.
fn park(world: &mut World, robot: usize) {
    world.beam_robot(robot, -13.0 + robot as f64, 12.0, 0.0, false);
}

fn fresh_world(robot_type: u8, robots: usize, physics: PhysicsSettings) -> Result<World, SimError> {
    // World::new leaves the world in the settled standing start state.
    let mut w = World::new(&world_config(robot_type, robots, physics))?;
    for r in 0..robots {
        park(&mut w, r);
    }
    Ok(w)
}

fn heading_deg(q: [f64; 4]) -> f64 {
    // Forward (body y) axis in the world: R * (0, 1, 0).
    let [x, y, z, w] = q;
    let fx = 2.0 * (x * y - w * z);
    let fy = 1.0 - 2.0 * (x * x + z * z);
    fy.atan2(fx).to_degrees()
}

impl Server {
    pub fn bind(opts: Options) -> Result<Server, ServeError> {
        if opts.robot_type > 4 {
            return Err(ServeError::RobotType(opts.robot_type));
        }
        if opts.robots == 0 || opts.robots > 22 {
            return Err(ServeError::Robots(opts.robots));
        }
        let listen = |port: u16, port_name: &'static str| {
            let addr = SocketAddr::new(opts.bind, port);
            let l = TcpListener::bind(addr).map_err(|source| ServeError::Bind {
                addr,
                port_name,
                source,
            })?;
            l.set_nonblocking(true).map_err(|source| ServeError::Bind {
                addr,
                port_name,
                source,
            })?;
            Ok::<_, ServeError>(l)
        };
        let agent_listener = listen(opts.agent_port, "agent")?;
        let monitor_listener = listen(opts.monitor_port, "monitor")?;
        let world = fresh_world(opts.robot_type, opts.robots, opts.physics)?;
        let n = world.num_joints();
        let mut s = Server {
            world_type: opts.robot_type,
            agent_listener,
            monitor_listener,
            clients: Vec::new(),
            world,
            claimed: Vec::new(),
            scene: Scene::new(&[]),
            scene_version: 0,
            values: Vec::new(),
            teams: [String::new(), String::new()],
            play_mode: 0,
            game_time_s: 0.0,
            cycles: 0,
            stop: Arc::new(AtomicBool::new(false)),
            trainer_queue: Vec::new(),
            rebuild_next_cycle: false,
            stats: Stats::default(),
            next_tick: Instant::now(),
            text: String::with_capacity(64 * 1024),
            cmds: vec![vec![0.0; n]; opts.robots],
            pollfds: Vec::new(),
            noise: Vec::new(),
            see: String::new(),
            see_lines: String::new(),
            opts,
        };
        s.rebuild_scene();
        Ok(s)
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
        s.agents_now = self.claimed.len();
        s
    }

    /// Serves until `killsim` or the stop handle.
    pub fn run(&mut self) -> Result<Stats, ServeError> {
        self.next_tick = Instant::now() + Duration::from_secs_f64(CYCLE_S);
        while !self.stop.load(Ordering::Relaxed) {
            self.wait()?;
            self.accept_all();
            self.service(false);
            self.reap();
            if self.cycle_due() {
                // A trainer command sent just before an agent's (syn) (a `reqfullstate`)
                // belongs to this cycle: read the monitors once more.
                self.service(true);
                self.reap();
                if self.cycle_due() {
                    self.cycle();
                    // Agents that sent the next cycle's messages early have them buffered.
                    self.service_buffered();
                    self.reap();
                }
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
            .push(conn::pollfd(self.agent_listener_fd(), false));
        self.pollfds
            .push(conn::pollfd(self.monitor_listener_fd(), false));
        for c in &self.clients {
            let mut p = conn::pollfd(c.conn.fd(), c.conn.has_output());
            // A synced agent's next messages wait for the step (no busy wake-ups).
            if matches!(&c.role, Role::Agent(a) if a.synced && !self.opts.real_time) {
                p.events &= !libc::POLLIN;
            }
            self.pollfds.push(p);
        }
        let timeout = if self.opts.real_time {
            self.next_tick.saturating_duration_since(Instant::now())
        } else {
            Duration::from_millis(100)
        };
        conn::poll(&mut self.pollfds, timeout).map_err(ServeError::Poll)?;
        Ok(())
    }

    fn agent_listener_fd(&self) -> i32 {
        use std::os::fd::AsRawFd;
        self.agent_listener.as_raw_fd()
    }

    fn monitor_listener_fd(&self) -> i32 {
        use std::os::fd::AsRawFd;
        self.monitor_listener.as_raw_fd()
    }

    fn accept_all(&mut self) {
        for is_monitor in [false, true] {
            let limits = conn::AcceptLimits {
                max_open: self.opts.max_connections,
                max_frame: MAX_AGENT_FRAME_BYTES,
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
                        sent: Vec::new(),
                        scene_version: u64::MAX,
                        play_mode_sent: self.play_mode,
                        want_full: true,
                    })
                } else {
                    Role::Agent(Box::new(AgentState {
                        robot: None,
                        unum: 0,
                        side: None,
                        synced: false,
                        speeds: vec![0.0; self.world.num_joints()],
                        beam: None,
                        init: None,
                        announce: false,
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
                    // A monitor gets the whole scene at once (the real server's first
                    // message to it is a full state too).
                    let k = self.clients.len() - 1;
                    self.send_monitor(k);
                }
            }
        }
    }

    /// Reads every connection (`monitors_only`: just the monitors) and handles whole messages.
    fn service(&mut self, monitors_only: bool) {
        for k in 0..self.clients.len() {
            let is_monitor = matches!(self.clients[k].role, Role::Monitor(_));
            if monitors_only && !is_monitor {
                continue;
            }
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

    /// A synced agent (sync mode) reads nothing more until the step.
    fn agent_waits(&self, k: usize) -> bool {
        !self.opts.real_time && matches!(&self.clients[k].role, Role::Agent(a) if a.synced)
    }

    fn handle_frames(&mut self, k: usize) {
        while self.clients[k].drop_reason.is_none() && !self.agent_waits(k) {
            match self.clients[k].conn.next_frame() {
                Ok(Some(text)) => match self.clients[k].role {
                    Role::Agent(_) => self.agent_message(k, &text),
                    Role::Monitor(_) => self.trainer_message(k, &text),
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
        let cmds = match command::parse_agent(text) {
            Ok(c) => c,
            Err(e) => return self.mark(k, format!("malformed agent message: {e}")),
        };
        for c in cmds {
            let has_robot = self.agent_mut(k).robot.is_some();
            match c {
                AgentCommand::Scene { robot_type } => {
                    if has_robot {
                        log(format_args!(
                            "{}: a second (scene ..) ignored",
                            self.clients[k].conn.peer
                        ));
                    } else if let Err(e) = self.create_robot(k, robot_type) {
                        return self.mark(k, e);
                    }
                }
                _ if !has_robot => {
                    return self.mark(
                        k,
                        "sent effectors before `(scene rsg/agent/nao/nao_hetero.rsg TYPE)`".into(),
                    );
                }
                AgentCommand::Init { unum, team } => self.agent_mut(k).init = Some((unum, team)),
                AgentCommand::Beam { x_m, y_m, yaw_deg } => {
                    self.agent_mut(k).beam = Some((x_m, y_m, yaw_deg))
                }
                AgentCommand::Joint { id, speed_rad_s } => {
                    let a = self.agent_mut(k);
                    if id >= a.speeds.len() {
                        let n = a.speeds.len();
                        return self.mark(
                            k,
                            format!(
                                "unknown effector `{}`: this robot has {n} hinges (toes only on type 4)",
                                skillopt_simspark::effector::EFFECTOR_NAMES_BY_ID[id]
                            ),
                        );
                    }
                    a.speeds[id] = speed_rad_s;
                }
                AgentCommand::Syn => {
                    let a = self.agent_mut(k);
                    a.synced = true;
                    a.waiting_since = Instant::now();
                }
                AgentCommand::Ignored(_) => {}
            }
        }
    }

    fn create_robot(&mut self, k: usize, robot_type: u8) -> Result<(), String> {
        if robot_type != self.world_type {
            if !self.claimed.is_empty() {
                return Err(format!(
                    "asked for a type {robot_type} robot, but the world holds type {} robots in use \
                     (one robot type per server: start another server for mixed types)",
                    self.world_type
                ));
            }
            self.world = fresh_world(robot_type, self.opts.robots, self.opts.physics)
                .map_err(|e| format!("cannot build a type {robot_type} world: {e}"))?;
            self.world_type = robot_type;
            self.cmds = vec![vec![0.0; self.world.num_joints()]; self.opts.robots];
        }
        // Robots of agents already marked for dropping are free now.
        for j in 0..self.clients.len() {
            if self.clients[j].drop_reason.is_some()
                && let Role::Agent(a) = &self.clients[j].role
                && let Some(r) = a.robot
                && self.claimed.contains(&r)
            {
                self.claimed.retain(|x| *x != r);
                park(&mut self.world, r);
                self.cmds[r].iter_mut().for_each(|v| *v = 0.0);
            }
        }
        let Some(r) = (0..self.opts.robots).find(|r| !self.claimed.contains(r)) else {
            return Err(format!(
                "no free robot: this server simulates {} (start it with --robots N for a team)",
                self.opts.robots
            ));
        };
        self.claimed.push(r);
        let n = self.world.num_joints();
        let a = self.agent_mut(k);
        a.robot = Some(r);
        a.speeds = vec![0.0; n];
        a.waiting_since = Instant::now();
        self.rebuild_scene();
        log(format_args!(
            "{}: robot {r} (type {robot_type}) created",
            self.clients[k].conn.peer
        ));
        // The real server answers a new robot with a percept before its first (syn).
        self.send_percept(k);
        Ok(())
    }

    fn trainer_message(&mut self, k: usize, text: &str) {
        let cmds = match command::parse_trainer(text) {
            Ok(c) => c,
            Err(e) => return self.mark(k, format!("malformed trainer message: {e}")),
        };
        for c in cmds {
            match c {
                // The rest take effect in the next cycle, after its percepts (the real
                // server: a play mode sent before cycle k shows in percept k+1).
                TrainerCommand::ReqFullState | TrainerCommand::KillSim => self.trainer_now(k, c),
                c => {
                    if self.trainer_queue.len() >= MAX_QUEUED_TRAINER_COMMANDS {
                        return self.mark(
                            k,
                            format!("sent more than {MAX_QUEUED_TRAINER_COMMANDS} trainer commands in one cycle"),
                        );
                    }
                    self.trainer_queue.push(c);
                }
            }
        }
    }

    fn trainer_now(&mut self, k: usize, c: TrainerCommand) {
        {
            match c {
                TrainerCommand::ReqFullState => {
                    if let Role::Monitor(m) = &mut self.clients[k].role {
                        m.want_full = true;
                    }
                }
                TrainerCommand::KillSim => {
                    log(format_args!("killsim from {}", self.clients[k].conn.peer));
                    self.stop.store(true, Ordering::Relaxed);
                }
                TrainerCommand::PlayMode(m) => match PLAY_MODES.iter().position(|p| *p == m) {
                    Some(i) => self.play_mode = i,
                    None => log(format_args!("trainer: unknown play mode `{m}` ignored")),
                },
                TrainerCommand::Time(t) => self.game_time_s = t,
                TrainerCommand::Kill { unum, team } => match self.find_agent(unum, &team) {
                    Some(j) => self.mark(j, "killed by the trainer".into()),
                    None => log(format_args!(
                        "trainer: no agent {unum} of team {team} to kill"
                    )),
                },
                TrainerCommand::Agent {
                    unum,
                    team,
                    pos_m,
                    move_to,
                } => {
                    let Some(j) = self.find_agent(unum, &team) else {
                        log(format_args!("trainer: no agent {unum} of team {team}"));
                        return;
                    };
                    let Role::Agent(a) = &self.clients[j].role else {
                        return;
                    };
                    let r = a.robot.expect("found agents have robots");
                    if let Some(p) = pos_m {
                        let yaw = self.world.perception_of(r).torso_yaw_deg;
                        self.world.beam_robot(r, p[0], p[1], yaw, false);
                    }
                    if let Some((p, yaw)) = move_to {
                        self.world.beam_robot(r, p[0], p[1], yaw, false);
                    }
                }
                TrainerCommand::Ball { pos_m, vel_m_s } => {
                    // TrainerCommandParser::ParseBallCommand: the position (velocity kept),
                    // then the velocity (spin zeroed).
                    if let Some(p) = pos_m {
                        self.world.set_ball_position(p);
                    }
                    if let Some(v) = vel_m_s {
                        self.world.set_ball_velocity(v);
                    }
                }
                TrainerCommand::Unsupported(name) => log(format_args!(
                    "trainer: `{name}` is not implemented; ignored"
                )),
            }
        }
    }

    /// The agent with `unum` on team `Left`/`Right` (or the team's name).
    fn find_agent(&self, unum: u8, team: &str) -> Option<usize> {
        let side = match team {
            "Left" | "left" => 0,
            "Right" | "right" => 1,
            t => self.teams.iter().position(|n| n == t)?,
        };
        self.clients.iter().position(|c| {
            matches!(&c.role, Role::Agent(a) if a.robot.is_some() && a.side == Some(side) && a.unum == unum)
                && c.drop_reason.is_none()
        })
    }

    fn cycle_due(&self) -> bool {
        if self.opts.real_time {
            return !self.claimed.is_empty() && Instant::now() >= self.next_tick;
        }
        let mut any = false;
        for c in &self.clients {
            if let Role::Agent(a) = &c.role
                && a.robot.is_some()
                && c.drop_reason.is_none()
            {
                if !a.synced {
                    return false;
                }
                any = true;
            }
        }
        any
    }

    fn send_percept(&mut self, k: usize) {
        let Role::Agent(a) = &self.clients[k].role else {
            return;
        };
        let Some(r) = a.robot else { return };
        let see_cycle = self.cycles.is_multiple_of(3);
        let head = self
            .world
            .link_poses_of(r)
            .find(|(n, _, _)| *n == "head")
            .map(|(_, p, q)| (p, q));
        let see = (self.opts.see_mypos && see_cycle)
            .then(|| head.map(|(p, q)| (p, heading_deg(q))))
            .flatten();
        let mut objects = std::mem::take(&mut self.see);
        objects.clear();
        let mut lines = std::mem::take(&mut self.see_lines);
        lines.clear();
        if self.opts.see_objects
            && see_cycle
            && let Some((pos_m, quat_xyzw)) = head
        {
            let robots: Vec<vision::Robot> = self
                .clients
                .iter()
                .filter_map(|c| match &c.role {
                    Role::Agent(a) if c.drop_reason.is_none() => {
                        let r = a.robot?;
                        let side = a.side?;
                        let mut parts_m = [[0.0; 3]; 5];
                        for (name, p, _) in self.world.link_poses_of(r) {
                            if let Some(i) = vision::BODY_PARTS.iter().position(|b| *b == name) {
                                parts_m[i] = p;
                            }
                        }
                        Some(vision::Robot {
                            team: &self.teams[side],
                            unum: a.unum,
                            parts_m,
                        })
                    }
                    _ => None,
                })
                .collect();
            let noise = if self.opts.see_noise {
                while self.noise.len() <= r {
                    let i = self.noise.len() as u64;
                    self.noise
                        .push(vision::Noise::new(self.opts.see_noise_seed.wrapping_add(i)));
                }
                Some(&mut self.noise[r])
            } else {
                None
            };
            let head = vision::Head { pos_m, quat_xyzw };
            let mut noise = noise;
            vision::push_objects(
                &mut objects,
                &head,
                self.world.perception().ball_pos_m,
                &robots,
                noise.as_deref_mut(),
            );
            vision::push_lines(&mut lines, &head, noise);
        }
        let side_name = ["left", "right"];
        let ctx = PerceptContext {
            time_s: self.cycles as f64 * CYCLE_S,
            game_time_s: self.game_time_s,
            play_mode: PLAY_MODES[self.play_mode],
            score: (0, 0),
            announce: if a.announce {
                a.side.map(|s| (a.unum, side_name[s]))
            } else {
                None
            },
            see,
            see_objects: (self.opts.see_objects && see_cycle).then_some(objects.as_str()),
            see_lines: (self.opts.see_objects && see_cycle).then_some(lines.as_str()),
        };
        write_percept(&mut self.text, self.world.perception_of(r), &ctx);
        self.see = objects;
        self.see_lines = lines;
        if let Role::Agent(a) = &mut self.clients[k].role {
            a.announce = false;
        }
        if let Err(e) = self.clients[k].conn.send(&self.text) {
            self.mark(k, e.to_string());
        }
    }

    fn cycle(&mut self) {
        if std::mem::take(&mut self.rebuild_next_cycle) {
            self.rebuild_scene();
        }
        // (1) percepts of the current state
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_none() {
                self.send_percept(k);
            }
        }
        // (2) the trainer's commands, then the agents' effectors
        for c in std::mem::take(&mut self.trainer_queue) {
            self.trainer_now(usize::MAX, c);
        }
        for c in self.cmds.iter_mut() {
            c.iter_mut().for_each(|v| *v = 0.0);
        }
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_some() {
                continue;
            }
            let Role::Agent(a) = &mut self.clients[k].role else {
                continue;
            };
            let Some(r) = a.robot else { continue };
            a.synced = false;
            // Its silence counts from the percept it just got, not from its last (syn)
            // (it may have waited for the others since).
            a.waiting_since = Instant::now();
            if let Some((unum, team)) = a.init.take()
                && let Err(e) = self.realise_init(k, unum, &team)
            {
                self.mark(k, e);
                continue;
            }
            let Role::Agent(a) = &mut self.clients[k].role else {
                continue;
            };
            if let Some((x, y, yaw)) = a.beam.take() {
                let mode = PLAY_MODES[self.play_mode];
                if matches!(mode, "BeforeKickOff" | "Goal_Left" | "Goal_Right") {
                    // Own half only (beameffector.cpp), mirrored for the right team.
                    let x = x.clamp(-15.0, 0.0);
                    let (x, y, yaw) = if a.side == Some(1) {
                        (-x, -y, yaw + 180.0)
                    } else {
                        (x, y, yaw)
                    };
                    self.world.beam_robot(r, x, y, yaw, true);
                }
            }
            let Role::Agent(a) = &self.clients[k].role else {
                continue;
            };
            self.cmds[r].copy_from_slice(&a.speeds);
        }
        // (3) step
        let refs: Vec<&[f64]> = self.cmds.iter().map(|c| c.as_slice()).collect();
        let res = self.world.step_robots(&refs);
        self.cycles += 1;
        self.stats.cycles += 1;
        if !matches!(PLAY_MODES[self.play_mode], "BeforeKickOff" | "GameOver") {
            self.game_time_s += CYCLE_S;
        }
        if let Err(e) = res {
            log(format_args!(
                "the world diverged ({e}): every agent is dropped and the world rebuilt"
            ));
            for k in 0..self.clients.len() {
                if matches!(&self.clients[k].role, Role::Agent(a) if a.robot.is_some()) {
                    self.mark(k, "the simulation diverged".into());
                }
            }
            self.reap();
            return;
        }
        // (4) monitors
        self.update_values();
        for k in 0..self.clients.len() {
            if self.clients[k].drop_reason.is_none() {
                self.send_monitor(k);
            }
        }
        self.next_tick += Duration::from_secs_f64(CYCLE_S);
        let now = Instant::now();
        if self.next_tick < now {
            // Behind (a slow machine): do not race to catch up.
            self.next_tick = now + Duration::from_secs_f64(CYCLE_S);
        }
    }

    fn realise_init(&mut self, k: usize, unum: u8, team: &str) -> Result<(), String> {
        let side = match self.teams.iter().position(|t| t == team) {
            Some(s) => s,
            None => match self.teams.iter().position(String::is_empty) {
                Some(s) => {
                    self.teams[s] = team.to_string();
                    self.scene_version += 1;
                    s
                }
                None => {
                    return Err(format!(
                        "team `{team}` refused: `{}` and `{}` are playing",
                        self.teams[0], self.teams[1]
                    ));
                }
            },
        };
        let taken: Vec<u8> = self
            .clients
            .iter()
            .enumerate()
            .filter(|(j, c)| *j != k && c.drop_reason.is_none())
            .filter_map(|(_, c)| match &c.role {
                Role::Agent(a) if a.side == Some(side) => Some(a.unum),
                _ => None,
            })
            .collect();
        let unum = if unum == 0 {
            (1..=11)
                .find(|u| !taken.contains(u))
                .ok_or_else(|| format!("team `{team}` is full"))?
        } else if taken.contains(&unum) {
            return Err(format!("unum {unum} of team `{team}` is taken"));
        } else {
            unum
        };
        let a = self.agent_mut(k);
        a.unum = unum;
        a.side = Some(side);
        a.announce = true;
        // The robot's team colours change in the next cycle's scene (the real server's full
        // state follows the percept that announces the team, one cycle after the init).
        self.rebuild_next_cycle = true;
        Ok(())
    }

    fn update_values(&mut self) {
        self.values.clear();
        let ball = self
            .world
            .perception()
            .ball_pos_m
            .unwrap_or([0.0, 0.0, 0.042]);
        self.values.push(matrix(ball, [0.0, 0.0, 0.0, 1.0]));
        for &r in &self.claimed {
            for (_, p, q) in self.world.link_poses_of(r) {
                self.values.push(matrix(p, q));
            }
        }
    }

    fn rebuild_scene(&mut self) {
        let names: Vec<&str> = self.world.link_poses_of(0).map(|(n, _, _)| n).collect();
        let mut robots = Vec::new();
        for &r in &self.claimed {
            let (unum, left) = self
                .clients
                .iter()
                .find_map(|c| match &c.role {
                    Role::Agent(a) if a.robot == Some(r) => Some((a.unum, a.side != Some(1))),
                    _ => None,
                })
                .unwrap_or((0, true));
            robots.push(SceneRobot {
                robot_type: self.world_type,
                unum,
                left,
                bodies: &names,
            });
        }
        self.scene = Scene::new(&robots);
        self.scene_version += 1;
        self.update_values();
    }

    fn send_monitor(&mut self, k: usize) {
        let Role::Monitor(m) = &mut self.clients[k].role else {
            return;
        };
        self.text.clear();
        if m.want_full || m.scene_version != self.scene_version {
            let teams = [self.teams[0].as_str(), self.teams[1].as_str()];
            write_full_header(
                &mut self.text,
                self.game_time_s,
                teams,
                (0, 0),
                self.play_mode,
            );
            self.scene
                .write_full(&mut self.text, &self.values, &mut m.sent);
            m.want_full = false;
            m.scene_version = self.scene_version;
        } else {
            let pm = (m.play_mode_sent != self.play_mode).then_some(self.play_mode);
            write_delta_header(&mut self.text, self.game_time_s, pm);
            self.scene
                .write_delta(&mut self.text, &self.values, &mut m.sent);
        }
        m.play_mode_sent = self.play_mode;
        if let Err(e) = self.clients[k].conn.send(&self.text) {
            self.mark(k, e.to_string());
        }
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
                            "sent no (scene ..) within {:.1} s",
                            self.opts.handshake_timeout.as_secs_f64()
                        )
                    })
                }
                Role::Agent(a) if !a.synced => {
                    (now.duration_since(a.waiting_since) > self.opts.agent_timeout).then(|| {
                        format!(
                            "silent: no (syn) for {:.1} s",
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
        let mut scene_changed = false;
        while k < self.clients.len() {
            let Some(reason) = self.clients[k].drop_reason.take() else {
                k += 1;
                continue;
            };
            let c = self.clients.swap_remove(k);
            self.stats.dropped += 1;
            let quiet = matches!(&c.role, Role::Agent(a) if a.robot.is_none())
                && (reason == ConnError::Closed.to_string()
                    || reason.starts_with("sent no (scene"));
            if let Role::Agent(a) = &c.role
                && let Some(r) = a.robot
            {
                // `create_robot` may already have freed this robot (its agent was marked for
                // dropping) and given it to a new agent: then it is that agent's now.
                let taken = self
                    .clients
                    .iter()
                    .any(|o| matches!(&o.role, Role::Agent(b) if b.robot == Some(r)));
                if !taken {
                    self.claimed.retain(|x| *x != r);
                    park(&mut self.world, r);
                    self.cmds[r].iter_mut().for_each(|v| *v = 0.0);
                }
                scene_changed = true;
                log(format_args!(
                    "{}: agent {} dropped ({reason}); robot {r} parked",
                    c.conn.peer, a.unum
                ));
            } else if !quiet || self.stats.dropped.is_power_of_two() {
                let what = if matches!(c.role, Role::Monitor(_)) {
                    "monitor"
                } else {
                    "connection"
                };
                log(format_args!("{}: {what} dropped ({reason})", c.conn.peer));
            }
        }
        if scene_changed {
            // Team names belong to the agents playing.
            for side in 0..2 {
                let used = self
                    .clients
                    .iter()
                    .any(|c| matches!(&c.role, Role::Agent(a) if a.side == Some(side)));
                if !used {
                    self.teams[side].clear();
                }
            }
            if self.claimed.is_empty() {
                // Nobody left: the next session starts from the same world as the first.
                self.world.reset(StartState::StandingZero, 0);
                for r in 0..self.opts.robots {
                    park(&mut self.world, r);
                }
                self.play_mode = 0;
                self.game_time_s = 0.0;
            }
            // The next cycle's monitor message is a full state (one message per cycle, as
            // the monitor readers count them).
            self.rebuild_scene();
        }
    }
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
