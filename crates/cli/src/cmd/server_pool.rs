//! Trials on the robots' official servers as a [`TrialExecutor`] (session 14): the T1's on
//! RCSSServerMJ (one session per server, each trial starting with a beam), the Nao's on
//! SimSpark (rcssserver3d; a fresh agent per trial, as `skillopt run --server` plays it).
//! `skillopt validate --server` plays its T1 seeds through it, and `skillopt optimize
//! --servers N` routes the experiments of the physics variant `server`
//! ([`skillopt_trial::physics::SERVER_VARIANT`]) to N local servers it starts, while the
//! other experiments stay on skillopt's simulator ([`Routed`]).
//!
//! A slot is one server (started here on loopback ports, or a running one given by address).
//! A trial takes an idle slot, waits for one when all are busy, and gives it back. A server
//! that fails (stops answering, dies, refuses a beam) has the trial played again on a fresh
//! server (a slot that starts its own); if that fails too, the trial is lost: with
//! [`OnServerError::FailTrial`] it comes back failed (scored as the thesis's timeout) and the
//! slot starts a fresh server for the next one, so a long optimization survives crashed
//! servers; with [`OnServerError::Stop`] (validation: a failed seed would misstate the skill)
//! every later trial fails with the first error, which the caller reports. rcsssmj 0.2.1
//! degrades over rejoins (docs/t1.md), so a T1 session is never rejoined: `batch` trials on
//! one server, then a fresh server (SimSpark's too, for the same bounded growth).

use std::sync::{Arc, Condvar, Mutex};

use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};
use skillopt_rcssservermj::ServerWorld;
use skillopt_trial::physics::SERVER_VARIANT;
use skillopt_trial::t1::{T1Fixtures, T1Noise};
use skillopt_trial::{DecodedTrial, Robot, SimExecutor, TrialInput, failed_outcome};

/// What a server's failure does to the trials after it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnServerError {
    /// The trial fails (scored worst) and the slot starts a fresh server next time.
    FailTrial,
    /// Every later trial fails with the first error ([`ServerPool::fatal`] says it).
    Stop,
}

/// Where a slot's server is.
#[derive(Debug, Clone)]
pub enum SlotServer {
    /// RCSSServerMJ, started (and restarted) here on these loopback ports.
    Local { agent_port: u16, monitor_port: u16 },
    /// SimSpark, started (and restarted) here; it picks free loopback ports itself.
    LocalSimSpark,
    /// Running elsewhere: joined once, never restarted.
    Remote { agent: String, monitor: String },
}

/// A server this process started.
enum Started {
    Mj(skillopt_rcssservermj::LocalServer),
    SimSpark(skillopt_simspark::LocalServer),
}

impl Started {
    fn addresses(&self) -> (String, String) {
        match self {
            Started::Mj(s) => (s.agent_addr(), s.monitor_addr()),
            Started::SimSpark(s) => (s.agent_addr(), s.monitor_addr()),
        }
    }

    /// Keeps the server's run directory (its log) past the stop, and says where it is and
    /// whether the server had exited: for the warning of a failed trial.
    fn keep_for_inquiry(&mut self) -> String {
        let p: &mut skillopt_simspark::server::ServerProcess = match self {
            Started::Mj(s) => s,
            Started::SimSpark(s) => s,
        };
        p.keep_run_dir();
        let state = match p.try_status() {
            Some(st) => format!("the server had exited ({st})"),
            None => "the server was still running".to_string(),
        };
        format!("{state}; its log: {}", p.log_path().display())
    }

    #[cfg(test)]
    fn kill(&mut self) {
        match self {
            Started::Mj(s) => s.kill(),
            Started::SimSpark(s) => s.kill(),
        }
    }
}

struct Slot {
    server: SlotServer,
    /// The T1's session. Field order matters: it goes before its server is stopped.
    world: Option<ServerWorld>,
    local: Option<Started>,
    since_start: u32,
    /// Trials played and servers started on this slot (for the report).
    trials: u64,
    starts: u64,
}

impl Slot {
    /// The server's (agent, monitor) addresses, a fresh server first when this slot starts
    /// its own and has none or its batch is done.
    fn server(&mut self, batch: u32, tag: &str) -> anyhow::Result<(String, String)> {
        let own = !matches!(self.server, SlotServer::Remote { .. });
        if own && batch > 0 && self.since_start >= batch {
            self.stop();
        }
        if own && self.local.is_none() {
            self.world = None;
            self.local = Some(match self.server {
                SlotServer::Local {
                    agent_port,
                    monitor_port,
                } => {
                    let mut o = skillopt_rcssservermj::ServerOptions::new(agent_port, monitor_port);
                    o.tag = tag.to_string();
                    Started::Mj(skillopt_rcssservermj::LocalServer::start(&o)?)
                }
                SlotServer::LocalSimSpark => {
                    let o = skillopt_simspark::ServerOptions {
                        tag: tag.to_string(),
                        ..Default::default()
                    };
                    Started::SimSpark(skillopt_simspark::LocalServer::start(&o)?)
                }
                SlotServer::Remote { .. } => unreachable!("not our own"),
            });
            self.starts += 1;
            self.since_start = 0;
        }
        Ok(match (&self.local, &self.server) {
            (Some(l), _) => l.addresses(),
            (None, SlotServer::Remote { agent, monitor }) => (agent.clone(), monitor.clone()),
            (None, _) => unreachable!("started above"),
        })
    }

    /// The T1's joined session on this slot's server, and the server's addresses.
    fn world(
        &mut self,
        batch: u32,
        tag: &str,
    ) -> anyhow::Result<(String, String, &mut ServerWorld)> {
        let (agent, monitor) = self.server(batch, tag)?;
        if self.world.is_none() {
            self.world = Some(super::run_mj::connect_world(&agent, &monitor)?);
        }
        let world = self.world.as_mut().expect("joined above");
        Ok((agent, monitor, world))
    }

    fn stop(&mut self) {
        self.world = None;
        self.local = None;
    }
}

/// Trials on a set of servers; see the module docs.
pub struct ServerPool {
    /// The robot whose server this is (a job for the other fails its trials).
    robot: Robot,
    /// Decodes the jobs' trials (its base-behaviour cache; it runs none).
    decoder: SimExecutor,
    idle: Mutex<Vec<Slot>>,
    freed: Condvar,
    fixtures: T1Fixtures,
    batch: u32,
    on_error: OnServerError,
    fatal: Mutex<Option<String>>,
    tag: String,
}

impl ServerPool {
    /// A pool over `servers` for `robot` (RCSSServerMJ for the T1, SimSpark for the Nao);
    /// `batch` trials per server before a fresh one (0: never, and a remote server is never
    /// restarted). Starts the first slot's server now (and joins it, for the T1), so that a
    /// missing server install or a taken port is an error here and not a run of failed
    /// trials.
    pub fn new(
        robot: Robot,
        servers: Vec<SlotServer>,
        batch: u32,
        on_error: OnServerError,
        tag: &str,
    ) -> anyhow::Result<ServerPool> {
        anyhow::ensure!(
            !servers.is_empty(),
            "a server pool needs at least one server"
        );
        let mut slots: Vec<Slot> = servers
            .into_iter()
            .map(|server| Slot {
                server,
                world: None,
                local: None,
                since_start: 0,
                trials: 0,
                starts: 0,
            })
            .collect();
        match robot {
            Robot::T1 => {
                slots[0].world(batch, tag)?;
            }
            Robot::Nao => {
                slots[0].server(batch, tag)?;
            }
        }
        Ok(ServerPool {
            robot,
            decoder: SimExecutor::new(),
            idle: Mutex::new(slots),
            freed: Condvar::new(),
            fixtures: T1Fixtures::builtin()?,
            batch,
            on_error,
            fatal: Mutex::new(None),
            tag: tag.to_string(),
        })
    }

    /// `n` local servers for `robot`: the T1's RCSSServerMJ on loopback ports `base`,
    /// `base + 1` (agent, monitor), `base + 2`, ...; the Nao's SimSpark on free ports it picks.
    pub fn local(
        robot: Robot,
        n: u32,
        base_port: u16,
        batch: u32,
        on_error: OnServerError,
        tag: &str,
    ) -> anyhow::Result<ServerPool> {
        anyhow::ensure!(n > 0, "--servers 0: expected at least one server");
        let servers = match robot {
            Robot::T1 => {
                let monitor = base_port.checked_add(1).ok_or_else(|| {
                    anyhow::anyhow!("server base port {base_port}: its monitor port is past 65535")
                })?;
                local_mj_slots(n, base_port, monitor)?
            }
            Robot::Nao => (0..n).map(|_| SlotServer::LocalSimSpark).collect(),
        };
        ServerPool::new(robot, servers, batch, on_error, tag)
    }

    /// Trials per server before a fresh one when not told: RCSSServerMJ grows over a
    /// session's life (docs/t1.md), rcssserver3d 0.7.3 aborts after about seven agent
    /// reconnects (scripts/simspark-validate.sh's limit).
    pub fn default_batch(robot: Robot) -> u32 {
        match robot {
            Robot::T1 => 100,
            Robot::Nao => 5,
        }
    }

    /// The first server error, with [`OnServerError::Stop`].
    pub fn fatal(&self) -> Option<String> {
        self.fatal.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }

    /// (trials played, servers started) over the slots that are idle now (all of them once
    /// no trial runs).
    pub fn counts(&self) -> (u64, u64) {
        let idle = self.idle.lock().unwrap_or_else(|p| p.into_inner());
        idle.iter()
            .fold((0, 0), |(t, s), slot| (t + slot.trials, s + slot.starts))
    }

    /// Stops every idle slot's server (the pool's drop does too).
    pub fn shutdown(&self) {
        let mut idle = self.idle.lock().unwrap_or_else(|p| p.into_inner());
        for s in idle.iter_mut() {
            s.stop();
        }
    }

    fn take(&self) -> Slot {
        let mut idle = self.idle.lock().unwrap_or_else(|p| p.into_inner());
        loop {
            if let Some(s) = idle.pop() {
                return s;
            }
            idle = self.freed.wait(idle).unwrap_or_else(|p| p.into_inner());
        }
    }

    fn give_back(&self, slot: Slot) {
        self.idle
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(slot);
        self.freed.notify_one();
    }

    /// One decoded trial on a server.
    pub fn run_decoded(&self, trial: &TrialSpec, d: &DecodedTrial) -> TrialOutcome {
        if d.robot != self.robot {
            return failed_outcome(
                trial.trial_id,
                format!(
                    "this run's servers are {}; a {} job cannot play on them",
                    server_name(self.robot),
                    d.robot
                ),
            );
        }
        if let Some(f) = self.fatal() {
            return failed_outcome(trial.trial_id, f);
        }
        let mut slot = self.take();
        // A server that fails is the server's fault, not the skill's (SimSpark 0.7.3's agent
        // threads crash now and then on the agents' comings and goings: `boost::lock_error` in
        // `AgentControl::AgentThread`, every few dozen fresh agents under load): the trial is
        // played again on a fresh server once, where this slot starts its own, and fails only
        // if that fails too. A trial is a pure function of its inputs, so the retry is the
        // same trial.
        let attempts = if matches!(slot.server, SlotServer::Remote { .. }) {
            1
        } else {
            SERVER_ATTEMPTS
        };
        let mut attempt = 1;
        let outcome = loop {
            let result = match self.robot {
                Robot::T1 => self.t1_trial(&mut slot, trial, d),
                Robot::Nao => self.nao_trial(&mut slot, trial, d),
            };
            slot.since_start += 1;
            slot.trials += 1;
            let e = match result {
                Ok((data_line, failed)) => {
                    break TrialOutcome {
                        trial_id: trial.trial_id,
                        data_line,
                        failed,
                    };
                }
                Err(e) => e,
            };
            let why = format!(
                "{} trial (seed {}): {e:#}",
                server_name(self.robot),
                trial.seed
            );
            let kept = slot
                .local
                .as_mut()
                .map(|l| format!(" ({})", l.keep_for_inquiry()))
                .unwrap_or_default();
            slot.stop();
            if attempt < attempts {
                tracing::warn!("{why}{kept}; played again on a fresh server");
                attempt += 1;
                continue;
            }
            tracing::warn!("{why}{kept}; the next trial on this slot starts a fresh server");
            if self.on_error == OnServerError::Stop {
                let mut f = self.fatal.lock().unwrap_or_else(|p| p.into_inner());
                f.get_or_insert_with(|| why.clone());
            }
            break failed_outcome(trial.trial_id, why);
        };
        self.give_back(slot);
        outcome
    }

    /// The T1's trial on the slot's session: (data line, why it failed as a trial).
    fn t1_trial(
        &self,
        slot: &mut Slot,
        trial: &TrialSpec,
        d: &DecodedTrial,
    ) -> anyhow::Result<(String, Option<String>)> {
        let input = TrialInput {
            behavior: &d.behavior,
            spec: d.spec,
            seed: trial.seed,
            prepare: None,
        };
        let noise = d.noise.then(T1Noise::default);
        let (agent, monitor, world) = slot.world(self.batch, &self.tag)?;
        let r = super::run_mj::server_trial(world, &input, &self.fixtures, noise, false, None)
            .map_err(|e| anyhow::anyhow!("on {agent} (monitor {monitor}): {e}"))?;
        Ok((r.data.to_line(), r.failed))
    }

    /// The Nao's trial on the slot's SimSpark, a fresh agent (robot) of the job's type, with
    /// skillopt's noise on the agent's side when the job has noise (`run --server
    /// --agent-noise`).
    fn nao_trial(
        &self,
        slot: &mut Slot,
        trial: &TrialSpec,
        d: &DecodedTrial,
    ) -> anyhow::Result<(String, Option<String>)> {
        let (agent, monitor) = slot.server(self.batch, &self.tag)?;
        let setup = super::run_server::ServerSetup::new(&d.spec, None)?;
        let noise = d.noise.then(super::run_server::skillopt_agent_noise);
        let t = super::run_server::server_trial_for(
            &d.spec,
            &d.behavior,
            &setup,
            trial.seed,
            noise,
            d.robot_type,
        );
        let r = super::run_server::play(&agent, &monitor, d.robot_type, &t)
            .map_err(|e| anyhow::anyhow!("on {agent} (monitor {monitor}): {e}"))?;
        Ok((r.data.to_line(), None))
    }
}

/// `n` RCSSServerMJ slots started here: server `i` on `agent_port + 2 i` and
/// `monitor_port + 2 i`.
pub fn local_mj_slots(
    n: u32,
    agent_port: u16,
    monitor_port: u16,
) -> anyhow::Result<Vec<SlotServer>> {
    let top = u32::from(agent_port.max(monitor_port)) + 2 * (n.max(1) - 1);
    anyhow::ensure!(
        top <= u32::from(u16::MAX),
        "{n} servers from ports {agent_port} / {monitor_port} need ports up to {top}, past 65535"
    );
    Ok((0..n as u16)
        .map(|i| SlotServer::Local {
            agent_port: agent_port + 2 * i,
            monitor_port: monitor_port + 2 * i,
        })
        .collect())
}

/// Tries of a trial on servers this pool starts: the first, and one on a fresh server.
const SERVER_ATTEMPTS: u32 = 2;

/// The server a robot's trials play on.
pub(crate) fn server_name(robot: Robot) -> &'static str {
    match robot {
        Robot::T1 => "RCSSServerMJ (the T1's)",
        Robot::Nao => "SimSpark (the Nao's)",
    }
}

impl Drop for ServerPool {
    fn drop(&mut self) {
        self.shutdown();
    }
}

impl TrialExecutor for ServerPool {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        match self.decoder.decode(job, trial) {
            Ok(d) => self.run_decoded(trial, &d),
            Err(e) => failed_outcome(trial.trial_id, e),
        }
    }
}

/// skillopt's simulator, except the experiments of the physics variant `server`, which go to
/// the pool.
pub struct Routed {
    pub sim: SimExecutor,
    pub pool: Arc<ServerPool>,
}

impl TrialExecutor for Routed {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        match self.sim.decode(job, trial) {
            Ok(d) if d.variant.as_deref() == Some(SERVER_VARIANT) => {
                self.pool.run_decoded(trial, &d)
            }
            Ok(d) => self.sim.run_decoded(trial, d),
            Err(e) => failed_outcome(trial.trial_id, e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skillopt_rcssservermj::server::rcsssmj_available;

    fn job(physics: &[&str]) -> JobSpec {
        let xml = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../behaviors/t1/stand.xml"
        ))
        .unwrap();
        JobSpec {
            job_id: "pool-test".into(),
            behavior_xml: xml,
            robot_type: 0,
            scenario: "stand".into(),
            options: Default::default(),
            extension: serde_json::json!({ "robot": "t1", "physics": physics }),
        }
    }

    /// Experiment `experiment` of the job's own behaviour (its wire string unchanged).
    fn trial(job: &JobSpec, trial_id: u64, experiment: u32) -> TrialSpec {
        let b = skillopt_skills::Behavior::from_str(&job.behavior_xml, "job").unwrap();
        TrialSpec {
            trial_id,
            candidate: 0,
            experiment,
            seed: 100 + trial_id,
            skill_wire: skillopt_skills::wire::encode(&b),
        }
    }

    impl ServerPool {
        /// Test fault: kill every idle slot's server (the session stays, as after a crash).
        fn kill_idle_servers(&self) {
            let mut idle = self.idle.lock().unwrap();
            for s in idle.iter_mut() {
                if let Some(l) = s.local.as_mut() {
                    l.kill();
                }
            }
        }
    }

    #[test]
    fn a_crashed_server_costs_a_retry_and_a_server_that_cannot_restart_one_trial() {
        if !rcsssmj_available() {
            eprintln!(
                "SKIPPED: rcsssmj is not installed for `python3` (python3 -m pip install rcsssmj==0.2.1, or set RCSSSMJ_PYTHON)"
            );
            return;
        }
        // Ports 61040-61041 (tests/t1_server.rs has 61010-61035).
        let pool = Arc::new(
            ServerPool::local(Robot::T1, 1, 61040, 0, OnServerError::FailTrial, "pooltest")
                .unwrap(),
        );
        let routed = Routed {
            sim: SimExecutor::new(),
            pool: pool.clone(),
        };
        let job = job(&["default", "server"]);
        // Experiment 0 on skillopt's sim, experiment 1 on the server: both stand.
        let on_sim = routed.run(&job, &trial(&job, 1, 0));
        assert_eq!(on_sim.failed, None);
        assert_eq!(
            pool.counts().0,
            0,
            "the sim's experiment went to the server"
        );
        let on_server = routed.run(&job, &trial(&job, 2, 1));
        assert_eq!(on_server.failed, None, "{on_server:?}");
        assert_eq!(pool.counts(), (1, 1));
        let stood = skillopt_skills::ExperimentData::from_line(&on_server.data_line).unwrap();
        assert!(!stood.fall, "{stood:?}");
        // The server dies between trials: the trial is played again on a fresh server and
        // stands (one failed attempt, one start more).
        pool.kill_idle_servers();
        let retried = routed.run(&job, &trial(&job, 3, 1));
        assert_eq!(retried.failed, None, "{retried:?}");
        let stood = skillopt_skills::ExperimentData::from_line(&retried.data_line).unwrap();
        assert!(!stood.fall, "{stood:?}");
        assert_eq!(pool.counts(), (3, 2));
        // It dies again and its port is taken, so the fresh one cannot start: that trial fails
        // (scored as a timeout) naming the server, and once the port is free the next trial
        // gets a fresh server and stands.
        pool.kill_idle_servers();
        let squatter = std::net::TcpListener::bind("127.0.0.1:61040").unwrap();
        let crashed = routed.run(&job, &trial(&job, 4, 1));
        let why = crashed
            .failed
            .clone()
            .expect("a trial whose server cannot be restarted fails");
        assert!(
            why.contains("127.0.0.1:61040") || why.contains("61040"),
            "{why}"
        );
        assert_eq!(
            crashed.data_line,
            skillopt_skills::ExperimentData::failed().to_line()
        );
        assert_eq!(pool.counts(), (5, 2));
        drop(squatter);
        let again = routed.run(&job, &trial(&job, 5, 1));
        assert_eq!(again.failed, None, "{again:?}");
        assert_eq!(pool.counts(), (6, 3));
        // A job for the Nao cannot play on the T1's server: it says so, no server used.
        let nao = JobSpec {
            behavior_xml: std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../behaviors/thesis/original/GetUpBack.xml"
            ))
            .unwrap(),
            scenario: "getup-back".into(),
            extension: serde_json::json!({ "physics": ["default", "server"] }),
            ..job.clone()
        };
        let refused = routed.run(&nao, &trial(&nao, 6, 1));
        let why = refused
            .failed
            .expect("a Nao trial on the T1's server fails");
        assert!(
            why.contains("RCSSServerMJ") && why.contains("nao job"),
            "{why}"
        );
        assert_eq!(pool.counts(), (6, 3));
        drop(routed);
        pool.shutdown();
        for p in [61040, 61041] {
            assert!(
                std::net::TcpListener::bind(("127.0.0.1", p)).is_ok(),
                "port {p}"
            );
        }
    }

    #[test]
    fn the_naos_server_experiments_play_on_simspark_and_survive_its_crash() {
        if skillopt_simspark::server::find_rcssserver3d().is_none() {
            eprintln!(
                "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
            );
            return;
        }
        let side_left = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../behaviors/thesis/original/SideLeft.xml"
        ))
        .unwrap();
        let job = JobSpec {
            job_id: "pool-nao".into(),
            behavior_xml: side_left,
            robot_type: 0,
            scenario: "side-left".into(),
            options: Default::default(),
            extension: serde_json::json!({ "physics": ["default", "server"] }),
        };
        let pool = Arc::new(
            ServerPool::local(Robot::Nao, 1, 0, 0, OnServerError::FailTrial, "pooltest").unwrap(),
        );
        let routed = Routed {
            sim: SimExecutor::new(),
            pool: pool.clone(),
        };
        let on_sim = routed.run(&job, &trial(&job, 1, 0));
        assert_eq!(on_sim.failed, None);
        let on_server = routed.run(&job, &trial(&job, 2, 1));
        assert_eq!(on_server.failed, None, "{on_server:?}");
        assert_eq!(pool.counts(), (1, 1));
        // A real trial's data, not the failed one's: the side walk moved the torso.
        let d = skillopt_skills::ExperimentData::from_line(&on_server.data_line).unwrap();
        assert!(
            d.time_s < 100.0 && d.xdist_m.hypot(d.ydist_m) > 0.01,
            "{d:?}"
        );
        // SimSpark dies between trials: the same trial again is played on a fresh server, and
        // gives the same walk (SimSpark's fresh-agent trials repeat to ~1e-9 m).
        pool.kill_idle_servers();
        let retried = routed.run(&job, &trial(&job, 2, 1));
        assert_eq!(retried.failed, None, "{retried:?}");
        let r = skillopt_skills::ExperimentData::from_line(&retried.data_line).unwrap();
        assert!(
            (r.xdist_m - d.xdist_m).abs() < 1e-6 && (r.ydist_m - d.ydist_m).abs() < 1e-6,
            "{r:?} against {d:?}"
        );
        assert_eq!(pool.counts(), (3, 2));
        // The T1's jobs cannot play on the Nao's server.
        let t1 = self::job(&["default", "server"]);
        let refused = routed.run(&t1, &trial(&t1, 5, 1));
        let why = refused.failed.expect("a T1 trial on SimSpark fails");
        assert!(why.contains("SimSpark") && why.contains("t1 job"), "{why}");
    }
}
