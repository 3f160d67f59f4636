//! `skillopt run ... --server HOST:PORT --monitor HOST:PORT`: the same trial as on
//! skillopt's sim, played on a running SimSpark (rcssserver3d) through
//! `skillopt_simspark::trial`, printed with the same JSON keys.
//!
//! [`server_trial_for`] is the one place a scenario becomes a [`ServerTrial`]: it reads
//! everything from the scenario's spec (`skillopt_trial::Scenario::spec`), the preparation
//! files from `skillopt_trial::preparation_source` and the player options from
//! `skillopt_trial::player_options`, so the two simulators cannot drift apart in numbers.
//! The start state is the one thing SimSpark cannot be given directly: the crouch is
//! reached by playing behaviors/common/ZeroWalk.xml, the zero pose is the reset pose, a
//! lying start is refused. The seed varies what SimSpark lets us vary (it is deterministic
//! in sync mode): the fall's timing (`skillopt_simspark::trial`).

use anyhow::{Context, bail};
use skillopt_sim::StartState;
use skillopt_simspark::SessionConfig;
use skillopt_simspark::trace::TraceRow;
use skillopt_simspark::trial::{
    AgentNoise, ServerTrial, ServerTrialReport, run_trial_fresh_agent, run_trial_fresh_agent_traced,
};
use skillopt_skills::{Behavior, ExperimentData};
use skillopt_trial::{ScenarioSpec, StopRule, TrialReport};

use super::run::Args;

const ZERO_WALK_XML: &str = include_str!("../../../../behaviors/common/ZeroWalk.xml");
const ZERO_WALK_PATH: &str = "behaviors/common/ZeroWalk.xml";

/// The behaviours a server trial plays besides the skill (parsed once per run).
pub struct ServerSetup {
    start: Option<Behavior>,
    prepare: Option<Behavior>,
}

impl ServerSetup {
    /// `prepare`: `--prepare`, replacing the scenario's own preparation.
    pub fn new(spec: &ScenarioSpec, prepare: Option<Behavior>) -> anyhow::Result<ServerSetup> {
        let start = match spec.start {
            StartState::StandingZero => None,
            StartState::StandingZeroWalk => {
                Some(Behavior::from_str(ZERO_WALK_XML, ZERO_WALK_PATH)?)
            }
            s @ (StartState::LyingBack | StartState::LyingFront) => {
                bail!("start state {s:?} cannot be set up on SimSpark (only standing starts)")
            }
        };
        let prepare = match prepare {
            Some(p) => Some(p),
            None => match skillopt_trial::preparation_source(spec.preparation) {
                Some((xml, path)) => Some(Behavior::from_str(xml, path)?),
                None => None,
            },
        };
        Ok(ServerSetup { start, prepare })
    }
}

/// The scenario's trial on SimSpark: every number from `spec`.
pub fn server_trial_for<'a>(
    spec: &ScenarioSpec,
    skill: &'a Behavior,
    setup: &'a ServerSetup,
    seed: u64,
    noise: Option<AgentNoise>,
    robot_type: u8,
) -> ServerTrial<'a> {
    ServerTrial {
        skill,
        start: setup.start.as_ref(),
        prepare: setup.prepare.as_ref(),
        seed,
        still_gyro_deg_s: spec.still_gyro_deg_s,
        still_cycles: spec.still_cycles,
        settle_timeout_s: spec.settle_timeout_s,
        run_timeout_s: spec.run_timeout_s,
        wait_after_s: spec.wait_after_s,
        cpg_duration_s: spec.cpg_duration_s,
        ball_rel_m: spec.ball_rel_m,
        stop_heading_deg: match spec.stop {
            StopRule::Finished => None,
            StopRule::HeadingReached { deg } => Some(deg),
        },
        // cpg_periods: run_trial derives them from cpg_duration_s itself
        player: skillopt_trial::player_options(spec, skill, robot_type),
        noise,
    }
}

/// skillopt's own noise (`NoiseConfig::default()`, the trial's) as agent-side noise.
pub fn skillopt_agent_noise() -> AgentNoise {
    let n = skillopt_sim::NoiseConfig::default();
    AgentNoise {
        initial_joint_deg: n.initial_joint_deg,
        joint_sensing_deg: n.joint_sensing_deg,
    }
}

/// `skillopt run --server`: one fresh agent per seed; a server that is absent, stalls or
/// dies is an error (bounded by the session's deadlines), never a hang.
pub fn run(args: &Args, behavior: &Behavior, prepare: Option<Behavior>) -> anyhow::Result<()> {
    let server = args.server.as_deref().unwrap_or_default();
    let Some(monitor) = args.monitor.as_deref() else {
        bail!(
            "--server {server} needs --monitor HOST:PORT too (the trial measures the torso from the monitor's ground truth)"
        );
    };
    if args.mcap.is_some() {
        bail!("--mcap records skillopt's sim; it does not work with --server");
    }
    if args.noise == super::run::OnOff::Off {
        eprintln!(
            "skillopt run: --noise off has no effect with --server (the server's own configuration decides; --agent-noise adds skillopt's on the agent's side)"
        );
    }
    // The session's connect retries a refused connection for its start-up deadline (a
    // server that is still starting); here the server should be running, so a monitor
    // address nobody listens on fails at once, by name. Only the monitor port is probed:
    // an agent connection that closes at once can leave sync-mode SimSpark waiting for
    // that agent's (syn) (seen as stalls while measuring); a missing agent port is the
    // session's start-up deadline (6 s).
    probe("--monitor", monitor)?;
    let spec = args.scenario.spec();
    let setup = ServerSetup::new(&spec, prepare)?;
    let mut reports = Vec::new();
    for k in 0..args.repeat.max(1) {
        let seed = args.seed + k;
        let noise = args.agent_noise.then(skillopt_agent_noise);
        let t = server_trial_for(&spec, behavior, &setup, seed, noise, args.robot_type);
        // `{e}` only: the client's error already includes its source's text.
        let failed = |e: skillopt_simspark::ClientError| {
            anyhow::anyhow!(
                "SimSpark trial on --server {server} --monitor {monitor} (seed {seed}) failed: {e}"
            )
        };
        let r = if args.trace || args.record_trace.is_some() {
            let (r, rows) = play_traced(server, monitor, args.robot_type, &t).map_err(failed)?;
            if args.trace {
                print_trace(seed, &rows);
            }
            if let Some(path) = &args.record_trace {
                write_trace(args, seed, rows, path)?;
            }
            r
        } else {
            play(server, monitor, args.robot_type, &t).map_err(failed)?
        };
        print_report(args, seed, &r);
        reports.push(r);
    }
    if args.repeat > 1 {
        print_summary(args, &reports);
    }
    Ok(())
}

/// Trial `t` on the SimSpark at `server` / `monitor` with a fresh agent of `robot_type`
/// (`run --server` and the optimizer's server pool).
pub fn play(
    server: &str,
    monitor: &str,
    robot_type: u8,
    t: &ServerTrial,
) -> Result<ServerTrialReport, skillopt_simspark::ClientError> {
    run_trial_fresh_agent(session_config(server, monitor, robot_type), t)
}

/// [`play`], with SimSpark's state after every cycle ([`run_trial_fresh_agent_traced`]).
fn play_traced(
    server: &str,
    monitor: &str,
    robot_type: u8,
    t: &ServerTrial,
) -> Result<(ServerTrialReport, Vec<TraceRow>), skillopt_simspark::ClientError> {
    run_trial_fresh_agent_traced(session_config(server, monitor, robot_type), t)
}

fn session_config(server: &str, monitor: &str, robot_type: u8) -> SessionConfig {
    let mut cfg = SessionConfig::new(server, Some(monitor), robot_type);
    // A server that accepts but never builds the robot: an error well within 10 s
    // (a running rcssserver3d answers in well under a second).
    cfg.startup_timeout = std::time::Duration::from_secs(6);
    cfg
}

/// The sim path's `--trace` lines (phase, time from the first row, torso height and up-z
/// from the monitor, gyro magnitude) for SimSpark's rows, so the two simulators' runs of
/// one skill line up; the sim's tracking error needs the player's targets, which the
/// server's rows do not keep, so it is left out.
fn print_trace(seed: u64, rows: &[TraceRow]) {
    let t0 = rows.first().map_or(0.0, |r| r.time_s);
    for r in rows {
        let gyro = r.gyro_deg_s.iter().map(|g| g * g).sum::<f64>().sqrt();
        eprintln!(
            "{}",
            super::run::trace_line(
                seed,
                &r.phase,
                r.time_s - t0,
                r.torso_pos_m[2],
                r.torso_up_z,
                gyro
            )
        );
    }
}

/// `--record-trace`: the trial's rows as a tests/golden/simspark/-format CSV, with how it
/// was made in its `#` lines.
fn write_trace(
    args: &Args,
    seed: u64,
    rows: Vec<TraceRow>,
    path: &std::path::Path,
) -> anyhow::Result<()> {
    let num_joints = rows.first().map_or(0, |r| r.joint_deg.len());
    let meta = [
        (
            "made_by",
            "skillopt run --server --record-trace".to_string(),
        ),
        ("behavior", args.behavior.display().to_string()),
        ("scenario", args.scenario.name().to_string()),
        ("seed", seed.to_string()),
        ("agent_noise", args.agent_noise.to_string()),
        ("robot_type", args.robot_type.to_string()),
    ]
    .map(|(k, v)| (k.to_string(), v))
    .to_vec();
    let t = skillopt_simspark::trace::Trace {
        meta,
        robot_type: args.robot_type,
        num_joints,
        rows,
    };
    std::fs::write(path, t.to_csv()).with_context(|| format!("--record-trace {}", path.display()))
}

/// Fails unless something accepts a TCP connection at `addr` within 2 s.
fn probe(what: &str, addr: &str) -> anyhow::Result<()> {
    use std::net::{TcpStream, ToSocketAddrs};
    let timeout = std::time::Duration::from_secs(2);
    let sockaddrs: Vec<_> = addr
        .to_socket_addrs()
        .with_context(|| format!("{what} {addr}: not a HOST:PORT address"))?
        .collect();
    let mut last = None;
    for a in &sockaddrs {
        match TcpStream::connect_timeout(a, timeout) {
            Ok(_) => return Ok(()),
            Err(e) => last = Some(e),
        }
    }
    match last {
        Some(e) => bail!("{what} {addr}: no SimSpark there (cannot connect: {e})"),
        None => bail!("{what} {addr}: the address resolves to nothing"),
    }
}

fn print_report(args: &Args, seed: u64, r: &ServerTrialReport) {
    let d = &r.data;
    if args.json {
        // The sim path's keys; `fcp_getup` (the sim's side read and cycle counts) has no
        // server counterpart and is null.
        let as_sim = TrialReport {
            data: r.data,
            torso_height_m: r.torso_height_m,
            torso_up_z: r.torso_up_z,
            upright: r.upright,
            prepare_s: r.prepare_s,
            settled: r.settled,
            failed: None,
            fcp_getup: None,
        };
        let v = super::run::report_json(args, seed, &as_sim);
        println!("{v}");
    } else {
        println!("{}", d.to_line());
        eprintln!(
            "SimSpark seed {seed}: time {} s, fall {}, xdist {:.4} m, ydist {:.4} m, direction {:.2} deg; torso {:.3} m, {}{}",
            d.time_s,
            u8::from(d.fall),
            d.xdist_m,
            d.ydist_m,
            d.direction_deg,
            r.torso_height_m,
            if r.upright { "upright" } else { "not upright" },
            match d.up_time_s {
                Some(t) => format!(", up after {t:.2} s"),
                None => String::new(),
            }
        );
    }
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { f64::NAN } else { s / n as f64 }
}

fn print_summary(args: &Args, reports: &[ServerTrialReport]) {
    let n = reports.len();
    let up = reports.iter().filter(|r| !r.data.fall).count();
    let ok: Vec<&ExperimentData> = reports
        .iter()
        .filter(|r| r.data.time_s < ExperimentData::TIMEOUT_S)
        .map(|r| &r.data)
        .collect();
    let up_times: Vec<f64> = reports.iter().filter_map(|r| r.data.up_time_s).collect();
    let line = serde_json::json!({
        "summary": true,
        "scenario": args.scenario.name(),
        "experiments": n,
        "up": up,
        "up_rate": up as f64 / n as f64,
        "timeouts": n - ok.len(),
        "mean_time": mean(ok.iter().map(|d| d.time_s)),
        "mean_xdist": mean(ok.iter().map(|d| d.xdist_m)),
        "mean_ydist": mean(ok.iter().map(|d| d.ydist_m)),
        "mean_direction": mean(ok.iter().map(|d| d.direction_deg)),
        "mean_bdistx": mean(ok.iter().map(|d| d.bdistx_m)),
        "mean_up_time": (!up_times.is_empty()).then(|| mean(up_times.into_iter())),
    });
    if args.json {
        println!("{line}");
    } else {
        println!(
            "{n} experiments on SimSpark: {up} up, {} timed out; mean time {:.2} s",
            n - ok.len(),
            mean(ok.iter().map(|d| d.time_s)),
        );
    }
}
