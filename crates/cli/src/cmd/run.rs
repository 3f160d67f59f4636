//! `skillopt run BEHAVIOR.xml --scenario S --seed N [--robot-type T] [--prepare PREP.xml]
//! [--noise on|off] [--json] [--mcap FILE] [--repeat K] [--trace]`: one experiment (or K,
//! seeds N..N+K-1) of a skill on the simulator, run the way the thesis's agent does (5.7),
//! printing the experiment data.
//!
//! A 2023-dialect (FCPCodebase) file in getup-back/getup-front is played FCP's way on its
//! own: the fall, then FCP's get-up procedure and controller (`skillopt_skills::fcp`); its
//! JSON then carries `up_time` (s from the first skill cycle, null when not up) and
//! `fcp_getup` (side read, cycles, up). A T1 trial's JSON carries `up_time` too (s from the
//! first skill cycle to the cycle from which it stayed up, null when it does not end up), and
//! so does a thesis-dialect Nao get-up (FCP's up test on the skill's cycles and the wait
//! after: `skillopt_skills::fcp::UpStreak`, so its speed compares with FCP's); it is null for
//! every other trial, and `standing` ([`ExperimentData::standing`]: how near
//! to standing it came and stayed, 0-1, the `get_up_shaped` objective's credit; null for the
//! Nao).

use std::path::PathBuf;

use anyhow::{Context, bail};
use skillopt_output::{LinkPose, McapLog, TrialRecord};
use skillopt_skills::{Behavior, BehaviorKind, ExperimentData, wire};
use skillopt_trial::{CycleView, Scenario, TrialInput, TrialReport, TrialRunner, gyro_norm};

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OnOff {
    On,
    Off,
}

#[derive(clap::Args)]
pub struct Args {
    /// The behaviour file (2010 or 2023 dialect).
    pub behavior: PathBuf,
    /// Experiment set-up: stand, getup-back, getup-front, side-left, side-right,
    /// rotate-left-40, rotate-right-40, kick, walk.
    #[arg(long, value_parser = parse_scenario)]
    pub scenario: Scenario,
    /// Seed of the trial's noise (beam, initial pose, sensing).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Heterogeneous robot type 0-4.
    #[arg(long, default_value_t = 0)]
    pub robot_type: u8,
    /// Which robot: SimSpark's Nao or RCSSServerMJ's Booster T1 (a T1-dialect behaviour,
    /// docs/skills.md; scenarios stand, getup-back, getup-front).
    #[arg(long, value_enum, default_value = "nao")]
    pub robot: super::model::RobotArg,
    /// Preparation skill instead of the scenario's own (FallBack for getup-back ...).
    #[arg(long)]
    pub prepare: Option<PathBuf>,
    /// SimSpark-like noise.
    #[arg(long, value_enum, default_value_t = OnOff::On)]
    pub noise: OnOff,
    /// Print one JSON object per experiment.
    #[arg(long)]
    pub json: bool,
    /// Write the motion (and the experiment record) as MCAP for Foxglove.
    #[arg(long)]
    pub mcap: Option<PathBuf>,
    /// Run K experiments, seeds N .. N+K-1, and print a summary line after them.
    #[arg(long, default_value_t = 1)]
    pub repeat: u64,
    /// Print one line per simulated cycle to stderr: phase, time, torso height, torso up-z,
    /// gyro magnitude, largest joint tracking error (the Nao); for the T1 also its pose: the
    /// torso's lean and the head, hands, shanks and feet as x (from the torso, along the
    /// start's forward) / z, m. With --server (SimSpark): the same keys from SimSpark's
    /// monitor, every cycle from the trial's reset on, without the tracking error.
    #[arg(long)]
    pub trace: bool,
    /// Play the trial on a running SimSpark (rcssserver3d) at this agent address instead
    /// of skillopt's sim (needs --monitor); same output.
    #[arg(long, value_name = "HOST:PORT")]
    pub server: Option<String>,
    /// With --server (SimSpark): play skillopt's noise on the agent's side too: each joint's
    /// start-pose offset (+-0.5 deg) and sensing noise (+-0.05 deg per cycle), seeded. The
    /// real SimSpark is deterministic and mirror-symmetric, so without it its seeds only
    /// shift the fall's timing; with it both simulators see the same perturbations.
    #[arg(long, requires = "server")]
    pub agent_noise: bool,
    /// SimSpark's monitor address (ground truth and trainer commands), with --server;
    /// with --protocol rcssservermj its monitor (placement; default: the agent port + 1).
    #[arg(long, value_name = "HOST:PORT", requires = "server")]
    pub monitor: Option<String>,
    /// The server's protocol with --server: SimSpark (rcssserver3d, the Nao) or
    /// RCSSServerMJ (rcsssmj, the T1; FILE is then a T1 command trace CSV, see run_mj.rs).
    #[arg(long, value_enum, default_value = "simspark")]
    pub protocol: Protocol,
    /// With --protocol rcssservermj and a T1 behaviour (--noise off, one seed): write the
    /// trial's cycles as a golden-trace CSV (tests/golden/rcssservermj/ format). With
    /// SimSpark (one seed): every cycle from the trial's reset on, commands, joints, torso and
    /// feet, in tests/golden/simspark/'s format.
    #[arg(long, value_name = "FILE.csv", requires = "server")]
    pub record_trace: Option<PathBuf>,
    /// The physics on skillopt's sim: a physics variant text (docs/optimizers.md,
    /// "Physics-robust scoring"), e.g. `rapier` for the Nao (rapier's own settings, the
    /// default up to session 11; the default is SimSpark-like: docs/fidelity.md); for a T1
    /// behaviour the T1's terms (`skillopt_trial::physics::parse_t1_variant`, e.g.
    /// `diag_approx+substeps_8`).
    #[arg(long, value_name = "VARIANT", conflicts_with = "server")]
    pub physics: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Protocol {
    Simspark,
    Rcssservermj,
}

fn parse_scenario(s: &str) -> Result<Scenario, String> {
    s.parse()
        .map_err(|e: skillopt_trial::UnknownScenario| e.to_string())
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if args.protocol == Protocol::Rcssservermj {
        if args.robot != super::model::RobotArg::T1 {
            bail!("--protocol rcssservermj plays the Booster T1: add --robot t1");
        }
        return super::run_mj::run(&args);
    }
    if args.record_trace.is_some() && args.repeat > 1 {
        bail!("--record-trace writes one trial's cycles: drop --repeat");
    }
    let behavior = Behavior::load(&args.behavior)?;
    let prepare = match &args.prepare {
        Some(p) => Some(Behavior::load(p)?),
        None => None,
    };
    let spec = args.scenario.spec();
    // A ParamBehavior (e.g. kicks indexed by the ball's offset) plays the entry nearest to
    // the scenario's ball offset.
    let behavior = match &behavior.kind {
        BehaviorKind::Param(p) => {
            let Some([fwd, left]) = spec.ball_rel_m else {
                bail!(
                    "{}: a ParamBehavior needs a scenario with a ball (its entries are chosen by the ball's offset); `{}` has none",
                    args.behavior.display(),
                    args.scenario
                );
            };
            let entry = p.get(fwd, left).with_context(|| {
                format!(
                    "{}: the ParamBehavior has no entries",
                    args.behavior.display()
                )
            })?;
            eprintln!(
                "skillopt run: ParamBehavior entry `{}` (nearest to the ball offset {fwd} {left})",
                entry.name
            );
            entry.clone()
        }
        _ => behavior,
    };
    if args.server.is_some() {
        return super::run_server::run(&args, &behavior, prepare);
    }
    let is_t1 = behavior.dialect == skillopt_skills::Dialect::T1;
    if is_t1 != (args.robot == super::model::RobotArg::T1) {
        bail!(
            "{}: a {} behaviour, but --robot {}: a T1 behaviour (robot=\"T1\") needs --robot t1, a Nao one --robot nao",
            args.behavior.display(),
            if is_t1 { "T1" } else { "Nao" },
            if args.robot == super::model::RobotArg::T1 {
                "t1"
            } else {
                "nao"
            }
        );
    }
    if is_t1 {
        return run_t1(&args, &behavior, prepare.as_ref());
    }
    let noise = args.noise == OnOff::On;
    let physics = super::physics_arg(
        args.physics.as_deref(),
        skillopt_trial::physics::parse_variant,
    )?;
    let mut runner = TrialRunner::with_physics(args.robot_type, noise, physics)?;
    let model = skillopt_sim::RobotModel::nao(args.robot_type)?;
    let shapes = skillopt_trial::link_shapes(&model);
    let mut mcap = match &args.mcap {
        Some(p) => Some(McapLog::create(p)?),
        None => None,
    };
    let wire_skill = wire::encode(&behavior);
    let label_base: String = behavior
        .name
        .chars()
        .map(|c| {
            if c == '/' || c.is_whitespace() {
                '_'
            } else {
                c
            }
        })
        .collect();

    let mut reports = Vec::new();
    for k in 0..args.repeat.max(1) {
        let seed = args.seed + k;
        let input = TrialInput {
            behavior: &behavior,
            spec,
            seed,
            prepare: prepare.as_ref(),
        };
        let mut frames: Vec<(f64, Vec<LinkPose>)> = Vec::new();
        let record = mcap.is_some();
        let trace = args.trace;
        let mut observer = |v: &CycleView| {
            let p = v.world.perception();
            if trace {
                eprintln!(
                    "{} track_err={:.2}",
                    trace_line(
                        seed,
                        v.phase.name(),
                        p.time_s,
                        p.torso_pos_m[2],
                        p.torso_up_z,
                        gyro_norm(p)
                    ),
                    v.tracking_error_deg()
                );
            }
            if record {
                frames.push(skillopt_trial::motion_frame(v));
            }
        };
        let report = runner.run_observed(&input, &mut observer);
        if let Some(log) = mcap.as_mut() {
            log.begin_motion(&format!("{label_base}-seed-{seed}"), &shapes)?;
            for (t, poses) in &frames {
                log.log_motion_frame(*t, poses)?;
            }
            log.end_motion()?;
            log.log_trial_record(&TrialRecord {
                iteration: 0,
                candidate: 0,
                experiment: k as u32,
                seed,
                wire_skill: wire_skill.clone(),
                data_line: report.data.to_line(),
                score: None,
                failed: report.failed.clone(),
            })?;
        }
        print_report(&args, seed, &report);
        reports.push(report);
    }
    if let Some(log) = mcap {
        let s = log.finish()?;
        eprintln!(
            "skillopt run: wrote {} ({} bytes, {} motions)",
            s.path.display(),
            s.file_bytes,
            s.motions.len()
        );
    }
    if args.repeat > 1 {
        print_summary(&args, &reports);
    }
    if let Some(r) = reports.iter().find(|r| r.failed.is_some()) {
        bail!(
            "trial failed: {}",
            r.failed.as_deref().unwrap_or("unknown reason")
        );
    }
    Ok(())
}

/// The start of every `--trace` line, one format for skillopt's worlds, SimSpark's and
/// RCSSServerMJ's rows, so the runs of one skill on two simulators line up (each printer adds
/// what only it has: the Nao's tracking error, the T1's pose).
pub(super) fn trace_line(
    seed: u64,
    phase: &str,
    time_s: f64,
    torso_z_m: f64,
    up_z: f64,
    gyro_deg_s: f64,
) -> String {
    format!(
        "trace seed={seed} phase={phase} t={time_s:.2} torso_z={torso_z_m:.3} up_z={up_z:.3} gyro={gyro_deg_s:.1}"
    )
}

/// The T1 bodies that touch the ground in a get-up (those with collision geoms besides the
/// torso), as the trace names them.
const T1_TRACE_BODIES: [(&str, &str); 7] = [
    ("head", "H2"),
    ("hand_l", "left_hand_link"),
    ("hand_r", "right_hand_link"),
    ("shank_l", "Shank_Left"),
    ("shank_r", "Shank_Right"),
    ("foot_l", "left_foot_link"),
    ("foot_r", "right_foot_link"),
];

/// The T1 trace's pose view: where the head, hands, shanks and feet are (body origins), each
/// as x/z in m, x from the torso along world x (the robot is beamed facing +x, so that is its
/// start's forward), z the height; and the torso's lean (its up axis' world x: + leaning
/// forward, toward where it faced). Torso height and up-z alone do not say which way a
/// get-up tips or what it stands on.
fn t1_pose_view(world: &skillopt_sim::T1World) -> String {
    let torso = world.true_torso_pos_m();
    // World x of the torso's up (z) axis.
    let lean = skillopt_sim::quat::qrot(world.perception().torso_quat_wxyz, [0.0, 0.0, 1.0])[0];
    let mut out = format!(" lean={lean:.2}");
    let poses: Vec<_> = world.body_poses().collect();
    for (label, body) in T1_TRACE_BODIES {
        if let Some((_, pos, _)) = poses.iter().find(|(name, _, _)| *name == body) {
            out.push_str(&format!(" {label}={:.2}/{:.2}", pos[0] - torso[0], pos[2]));
        }
    }
    out
}

/// `skillopt run --robot t1`: the T1's trials on skillopt's T1 world (`trial::t1`).
fn run_t1(args: &Args, behavior: &Behavior, prepare: Option<&Behavior>) -> anyhow::Result<()> {
    if args.mcap.is_some() {
        bail!("--mcap is not available for the T1 yet");
    }
    let config = skillopt_sim::T1Config {
        physics: super::physics_arg(
            args.physics.as_deref(),
            skillopt_trial::physics::parse_t1_variant,
        )?,
        ..skillopt_sim::T1Config::default()
    };
    let mut runner = skillopt_trial::T1TrialRunner::with_config(args.noise == OnOff::On, config)?;
    let mut reports = Vec::new();
    for k in 0..args.repeat.max(1) {
        let seed = args.seed + k;
        let input = TrialInput {
            behavior,
            spec: args.scenario.spec(),
            seed,
            prepare,
        };
        let report = if args.trace {
            runner.run_observed(&input, &mut |v| {
                let p = v.world.perception();
                eprintln!(
                    "{}{}",
                    trace_line(
                        seed,
                        v.phase.name(),
                        p.time_s,
                        p.torso_pos_m[2],
                        p.torso_up_z,
                        skillopt_trial::t1::t1_gyro_norm_deg_s(p)
                    ),
                    t1_pose_view(v.world),
                );
            })
        } else {
            runner.run(&input)
        };
        print_report(args, seed, &report);
        reports.push(report);
    }
    if args.repeat > 1 {
        print_summary(args, &reports);
    }
    if let Some(r) = reports.iter().find(|r| r.failed.is_some()) {
        bail!(
            "trial failed: {}",
            r.failed.as_deref().unwrap_or("unknown reason")
        );
    }
    Ok(())
}

/// One experiment as the JSON line `--json` prints, for the sim and the `--server` path alike
/// (`up_time`: s from the first skill cycle to upright; get-ups and T1 trials only).
pub(super) fn report_json(args: &Args, seed: u64, r: &TrialReport) -> serde_json::Value {
    let d = &r.data;
    serde_json::json!({
        "time": d.time_s,
        "fall": d.fall,
        "xdist": d.xdist_m,
        "ydist": d.ydist_m,
        "direction": d.direction_deg,
        "bdistx": d.bdistx_m,
        "bdisty": d.bdisty_m,
        // Derived (skills::ExperimentData): the walk's and the kick's measures, in m/s, m, deg.
        "forward_speed": d.forward_speed_m_s(),
        "ball_travel": d.ball_travel_m(),
        "ball_direction": d.ball_direction_deg(),
        "torso_height": r.torso_height_m,
        "torso_up_z": r.torso_up_z,
        "upright": r.upright,
        "seed": seed,
        "scenario": args.scenario.name(),
        "settled": r.settled,
        "failed": r.failed,
        "up_time": d.up_time_s,
        "standing": d.standing,
        "fcp_getup": r.fcp_getup,
    })
}

pub(super) fn print_report(args: &Args, seed: u64, r: &TrialReport) {
    let d = &r.data;
    if args.json {
        let v = report_json(args, seed, r);
        println!("{v}");
    } else if args.repeat > 1 {
        println!(
            "seed {seed}: {}  (torso {:.3} m, up-z {:.2}, {})",
            d.to_line(),
            r.torso_height_m,
            r.torso_up_z,
            if r.upright { "up" } else { "down" }
        );
    } else {
        println!("{}", d.to_line());
        eprintln!(
            "time {} s, fall {}, xdist {:.4} m, ydist {:.4} m, direction {:.2} deg, ball {:.4} {:.4} m; torso {:.3} m, {}",
            d.time_s,
            u8::from(d.fall),
            d.xdist_m,
            d.ydist_m,
            d.direction_deg,
            d.bdistx_m,
            d.bdisty_m,
            r.torso_height_m,
            if r.upright { "upright" } else { "not upright" }
        );
    }
    if !args.json
        && let Some(o) = r.fcp_getup
    {
        eprintln!(
            "fcp get-up: lying on the {} (Zero {} cycles, {}), {} {} skill cycles, {}",
            o.side.name(),
            o.zero_cycles,
            if o.still { "still" } else { "not still" },
            if o.played {
                "played"
            } else {
                "no file for that side,"
            },
            o.skill_cycles,
            match o.up_time_s {
                Some(t) => format!("up after {t:.2} s"),
                None => "not up".to_string(),
            }
        );
    }
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { f64::NAN } else { s / n as f64 }
}

/// Mean `up_time` of the get-ups and T1 trials that got up (None when none did).
fn mean_up_time_s(reports: &[TrialReport]) -> Option<f64> {
    let t: Vec<f64> = reports.iter().filter_map(|r| r.data.up_time_s).collect();
    (!t.is_empty()).then(|| mean(t.into_iter()))
}

pub(super) fn print_summary(args: &Args, reports: &[TrialReport]) {
    let n = reports.len();
    let up = reports.iter().filter(|r| !r.data.fall).count();
    let ok: Vec<&ExperimentData> = reports
        .iter()
        .filter(|r| r.failed.is_none() && r.data.time_s < ExperimentData::TIMEOUT_S)
        .map(|r| &r.data)
        .collect();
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
        "mean_forward_speed": mean(ok.iter().map(|d| d.forward_speed_m_s())),
        "mean_ball_travel": mean(ok.iter().map(|d| d.ball_travel_m())),
        "mean_ball_direction": mean(ok.iter().map(|d| d.ball_direction_deg())),
        "mean_up_time": mean_up_time_s(reports),
    });
    if args.json {
        println!("{line}");
    } else {
        println!(
            "{} experiments: {} up ({:.0} %), {} timed out; mean time {:.2} s, xdist {:.3} m, ydist {:.3} m, direction {:.1} deg, forward speed {:.3} m/s, ball travel {:.3} m",
            n,
            up,
            100.0 * up as f64 / n as f64,
            n - ok.len(),
            mean(ok.iter().map(|d| d.time_s)),
            mean(ok.iter().map(|d| d.xdist_m)),
            mean(ok.iter().map(|d| d.ydist_m)),
            mean(ok.iter().map(|d| d.direction_deg)),
            mean(ok.iter().map(|d| d.forward_speed_m_s())),
            mean(ok.iter().map(|d| d.ball_travel_m())),
        );
    }
}
