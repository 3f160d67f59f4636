//! `skillopt run FILE --robot t1 --scenario S --server HOST:PORT --protocol rcssservermj
//! [--monitor HOST:PORT] [--seed N] [--repeat K] [--json] [--trace]`: a T1 trial played on a
//! running RCSSServerMJ through `skillopt_rcssservermj` (torso pose from its perceptions).
//!
//! FILE is either
//! * a **T1 behaviour** (`.xml`, the T1 dialect): the very trial of skillopt's T1 world
//!   (`skillopt_trial::t1::run_t1_trial` on a `skillopt_rcssservermj::ServerWorld`): beam
//!   with the seed's offsets, the stand, the scenario's fall with the seed's jitter, the
//!   wait until still, the skill played by `T1Player` on the server's perceptions, the
//!   measurement; printed with the local trial's JSON keys. One session plays every seed
//!   (each trial starts with a beam, which resets the robot); or
//! * a **T1 command trace** (`.csv`, the golden-trace format, `skillopt_rcssservermj::trace`)
//!   whose rows' commands are played open loop, one per cycle. Scenarios: `stand` (beamed
//!   standing, the way the golden traces start: the run is then also compared with the
//!   file's recorded states), and `getup-back` / `getup-front` (beamed, then placed lying by
//!   the monitor and left 1 s limp before row 0).

use anyhow::{Context, bail};
use skillopt_rcssservermj::ServerWorld;
use skillopt_rcssservermj::effector::WireCommand;
use skillopt_rcssservermj::record::{BEAM, Player, Start, play};
use skillopt_rcssservermj::trace::{Outcome, Trace, TraceRow};
use skillopt_rcssservermj::{Perception, Session, SessionConfig};
use skillopt_sim::{MotorCommand, T1Env};
use skillopt_skills::{Behavior, Dialect};
use skillopt_trial::t1::{T1Fixtures, T1Noise, T1TrialError, run_t1_trial};
use skillopt_trial::{Scenario, TrialInput, TrialReport, failed_report};

use super::run::{Args, OnOff};

/// Plays a trace's commands, row by row.
struct TracePlayer<'a>(&'a Trace);

impl Player for TracePlayer<'_> {
    fn command(&mut self, k: u32, _seen: &Perception) -> Option<(String, Vec<MotorCommand>)> {
        let row = self.0.rows.get(k as usize)?;
        Some((
            row.phase.clone(),
            row.cmd.iter().map(|c| c.to_motor()).collect(),
        ))
    }
}

/// The monitor port next to an agent address (the server's defaults are 60000 / 60001).
pub(super) fn monitor_next_to(server: &str) -> anyhow::Result<String> {
    let (host, port) = server
        .rsplit_once(':')
        .with_context(|| format!("--server {server}: expected HOST:PORT"))?;
    let port: u16 = port
        .parse()
        .with_context(|| format!("--server {server}: expected a port number after `:`"))?;
    let m = port
        .checked_add(1)
        .with_context(|| format!("--server {server}: no port after {port} for the monitor"))?;
    Ok(format!("{host}:{m}"))
}

/// RMS of (run - recorded) over the rows both have: trunk z (m), joints (deg).
fn compare(run: &Trace, recorded: &Trace) -> (f64, f64) {
    let n = run.rows.len().min(recorded.rows.len());
    let (mut z2, mut j2, mut jn) = (0.0, 0.0, 0usize);
    for (a, b) in run.rows[..n].iter().zip(&recorded.rows[..n]) {
        z2 += (a.torso_pos_m[2] - b.torso_pos_m[2]).powi(2);
        for (x, y) in a.joint_deg.iter().zip(&b.joint_deg) {
            j2 += (x - y).powi(2);
            jn += 1;
        }
    }
    (
        (z2 / n.max(1) as f64).sqrt(),
        (j2 / jn.max(1) as f64).sqrt(),
    )
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let Some(server) = args.server.as_deref() else {
        bail!(
            "--protocol rcssservermj plays on a server: give --server HOST:PORT (its agent port)"
        );
    };
    let monitor = match &args.monitor {
        Some(m) => m.clone(),
        None => monitor_next_to(server)?,
    };
    let file = &args.behavior;
    if file.extension().is_none_or(|e| e != "csv") {
        return run_skill(args, server, &monitor);
    }
    if args.mcap.is_some() || args.trace || args.prepare.is_some() {
        bail!("--mcap, --trace and --prepare do not work with --protocol rcssservermj");
    }
    let text = std::fs::read_to_string(file).with_context(|| file.display().to_string())?;
    let recorded = Trace::parse_csv(&text, &file.display().to_string())?;
    let start = match args.scenario {
        Scenario::Stand => Start::Beam,
        Scenario::GetUpBack => Start::lying(true),
        Scenario::GetUpFront => Start::lying(false),
        s => bail!("--scenario {s}: the T1 on rcssservermj plays stand, getup-back or getup-front"),
    };
    if args.repeat > 1 {
        eprintln!(
            "skillopt run: rcssservermj in sync mode is deterministic and the command trace is open loop: every seed gives the same run"
        );
    }
    for k in 0..args.repeat.max(1) {
        let seed = args.seed + k;
        let mut cfg = SessionConfig::new(server, Some(&monitor));
        cfg.unum = 1;
        let what =
            || format!("rcssservermj trial on --server {server} (monitor {monitor}, seed {seed})");
        // `{e}` only: the client's errors already carry their sources' text.
        let mut session = Session::connect(cfg).map_err(|e| anyhow::anyhow!("{}: {e}", what()))?;
        let rows = recorded.rows.len() as u32;
        let run = play(
            &mut session,
            &mut TracePlayer(&recorded),
            rows,
            &start,
            vec![("trace".into(), file.display().to_string())],
        )
        .map_err(|e| anyhow::anyhow!("{}: {e}", what()))?;
        let first = run.rows.first().context("no rows played")?;
        let last = run.rows.last().context("no rows played")?;
        let outcome = Outcome::of(last.torso_pos_m[2], last.torso_quat_wxyz, BEAM.2);
        // Displacement from row 0 in the start heading's frame (beamed facing +x).
        let (xdist, ydist) = (
            last.torso_pos_m[0] - first.torso_pos_m[0],
            last.torso_pos_m[1] - first.torso_pos_m[1],
        );
        let (z_rms, j_rms) = match start {
            Start::Beam => {
                let (z, j) = compare(&run, &recorded);
                (Some(z), Some(j))
            }
            Start::Placed { .. } => (None, None),
        };
        if args.json {
            println!(
                "{}",
                serde_json::json!({
                    "robot": "t1",
                    "protocol": "rcssservermj",
                    "scenario": args.scenario.name(),
                    "seed": seed,
                    "rows": run.rows.len(),
                    "time": last.time_s,
                    "outcome": outcome.name(),
                    "upright": outcome == Outcome::Up,
                    "torso_height": last.torso_pos_m[2],
                    "torso_up_z": last.torso_up_z(),
                    "xdist": xdist,
                    "ydist": ydist,
                    "recorded_torso_z_rms_m": z_rms,
                    "recorded_joint_rms_deg": j_rms,
                })
            );
        } else {
            println!(
                "t1 on rcssservermj, {} seed {seed}: {} rows, {}, torso {:.3} m, up-z {:.3}, moved {:.3} {:.3} m{}",
                args.scenario.name(),
                run.rows.len(),
                outcome.name(),
                last.torso_pos_m[2],
                last.torso_up_z(),
                xdist,
                ydist,
                match (z_rms, j_rms) {
                    (Some(z), Some(j)) => format!(
                        "; against the file's recorded states: trunk z RMS {z:.4} m, joints RMS {j:.2} deg"
                    ),
                    _ => String::new(),
                }
            );
        }
    }
    Ok(())
}

/// Joins the server as the T1 a trial plays on; errors name the addresses.
pub(super) fn connect_world(server: &str, monitor: &str) -> anyhow::Result<ServerWorld> {
    let cfg = SessionConfig::new(server, Some(monitor));
    let session = Session::connect(cfg).map_err(|e| {
        anyhow::anyhow!("rcssservermj on --server {server} (monitor {monitor}): {e}")
    })?;
    Ok(ServerWorld::new(session))
}

/// One T1 trial of `input` on the server. A skill the T1 cannot play comes back `failed`
/// (as on skillopt's sim); a server that fails (absent, stalled, dead, beam refused) is an
/// error. `trace`: a line per cycle on stderr. `record`: the trial's cycles as golden-trace
/// rows (aligned to the physics, `skillopt_rcssservermj::trace`: row 0 is the limp step
/// from the beam, row k+1's command the one the flow sent in cycle k).
pub(super) fn server_trial(
    world: &mut ServerWorld,
    input: &TrialInput,
    fixtures: &T1Fixtures,
    noise: Option<T1Noise>,
    trace: bool,
    mut record: Option<&mut Vec<TraceRow>>,
) -> Result<TrialReport, skillopt_rcssservermj::ClientError> {
    let seed = input.seed;
    let limp = skillopt_rcssservermj::effector::wire_commands(
        &[MotorCommand::default(); skillopt_rcssservermj::joints::T1_JOINTS],
    )?;
    // The command whose effect the next perception shows (rows are aligned to the physics).
    let mut pending: Option<(&'static str, Vec<WireCommand>)> = None;
    let mut observer = |v: &skillopt_trial::t1::T1CycleView<ServerWorld>| {
        let p = v.world.perception();
        if trace {
            eprintln!(
                "{}",
                super::run::trace_line(
                    seed,
                    v.phase.name(),
                    p.time_s,
                    p.torso_pos_m[2],
                    p.torso_up_z,
                    skillopt_trial::t1::t1_gyro_norm_deg_s(p),
                )
            );
        }
        if let Some(rows) = record.as_deref_mut() {
            if let Some((phase, cmd)) = pending.take() {
                let k = rows.len() as u32;
                let t = ((k + 1) as f64 * 2.0).round() / 100.0;
                rows.push(TraceRow::new(
                    k,
                    t,
                    phase,
                    &cmd,
                    v.world.session().perception(),
                ));
            }
            let sent = match v.commands {
                None => limp.clone(),
                Some(_) => v
                    .world
                    .session()
                    .last_commands()
                    .map(<[WireCommand]>::to_vec)
                    .unwrap_or_else(|| limp.clone()),
            };
            pending = Some((
                if v.commands.is_none() {
                    "beam"
                } else {
                    v.phase.name()
                },
                sent,
            ));
        }
    };
    match run_t1_trial(world, input, fixtures, noise, &mut observer) {
        Ok(r) => Ok(r),
        Err(T1TrialError::Trial(e)) => Ok(failed_report(e.to_string())),
        Err(T1TrialError::World(e)) => Err(e),
    }
}

/// `skillopt run FILE.xml --protocol rcssservermj`: the T1 trial on the server, seed by seed.
fn run_skill(args: &Args, server: &str, monitor: &str) -> anyhow::Result<()> {
    if args.mcap.is_some() {
        bail!("--mcap records skillopt's sim; it does not work with --protocol rcssservermj");
    }
    let behavior = Behavior::load(&args.behavior)?;
    if behavior.dialect != Dialect::T1 {
        bail!(
            "{}: not a T1 behaviour (robot=\"T1\"): --protocol rcssservermj plays the Booster T1",
            args.behavior.display()
        );
    }
    let prepare = match &args.prepare {
        Some(p) => Some(Behavior::load(p)?),
        None => None,
    };
    let fixtures = T1Fixtures::builtin()?;
    let noise = (args.noise == OnOff::On).then(T1Noise::default);
    if args.record_trace.is_some() && (args.repeat > 1 || noise.is_some()) {
        bail!(
            "--record-trace records one trial without noise (the beam at the trace's origin): add --noise off, drop --repeat"
        );
    }
    let mut world = connect_world(server, monitor)?;
    let mut rows = Vec::new();
    let mut reports = Vec::new();
    for k in 0..args.repeat.max(1) {
        let seed = args.seed + k;
        let input = TrialInput {
            behavior: &behavior,
            spec: args.scenario.spec(),
            seed,
            prepare: prepare.as_ref(),
        };
        let record = args.record_trace.is_some().then_some(&mut rows);
        let r = server_trial(&mut world, &input, &fixtures, noise, args.trace, record).map_err(
            |e| {
                anyhow::anyhow!(
                    "rcssservermj trial on --server {server} (monitor {monitor}, seed {seed}): {e}"
                )
            },
        )?;
        super::run::print_report(args, seed, &r);
        reports.push(r);
    }
    if args.repeat > 1 {
        super::run::print_summary(args, &reports);
    }
    if let Some(path) = &args.record_trace {
        let r = &reports[0];
        let meta = vec![
            (
                "what".to_string(),
                format!(
                    "the T1 trial of {} in scenario {} (seed {}, noise {}) played through the server by `skillopt run --protocol rcssservermj`: beam, stand, preparation, settle, skill, wait (phase column), closed loop on the server's perceptions",
                    args.behavior.display(),
                    args.scenario.name(),
                    args.seed,
                    if noise.is_some() { "on" } else { "off" }
                ),
            ),
            (
                "server".to_string(),
                format!(
                    "{} at {server}",
                    skillopt_rcssservermj::server::rcsssmj_version()
                        .unwrap_or_else(|| "rcsssmj (version unknown)".into())
                ),
            ),
            (
                "command".to_string(),
                std::env::args().collect::<Vec<_>>().join(" "),
            ),
            (
                "result".to_string(),
                format!(
                    "{} (torso {:.3} m, up-z {:.3}, skill time {} s)",
                    if r.upright { "up" } else { "not up" },
                    r.torso_height_m,
                    r.torso_up_z,
                    r.data.time_s
                ),
            ),
            (
                "beam".to_string(),
                format!(
                    "{} {} 0",
                    skillopt_rcssservermj::world::ORIGIN.0,
                    skillopt_rcssservermj::world::ORIGIN.1
                ),
            ),
        ];
        let t = Trace { meta, rows };
        std::fs::write(path, t.to_csv()).with_context(|| path.display().to_string())?;
        eprintln!(
            "skillopt run: wrote {} ({} rows)",
            path.display(),
            t.rows.len()
        );
    }
    if let Some(r) = reports.iter().find(|r| r.failed.is_some()) {
        bail!(
            "trial failed: {}",
            r.failed.as_deref().unwrap_or("unknown reason")
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_monitor_defaults_to_the_next_port() {
        assert_eq!(
            monitor_next_to("127.0.0.1:60000").unwrap(),
            "127.0.0.1:60001"
        );
        assert!(monitor_next_to("localhost").is_err());
        assert!(monitor_next_to("h:65535").is_err());
    }
}
