//! Records skillopt's golden traces from the real SimSpark (one fresh server per trace, the
//! measuring configuration of `skillopt_simspark::server`).
//!
//!     . ../shared/simspark/env.sh
//!     cargo run -p skillopt-simspark --bin simspark-record -- --out tests/golden/simspark
//!     ... --only stand_t0,limp_t0      # some of them;   --list: what there is

use clap::Parser;
use skillopt_simspark::record::{CYCLE_S, Recorder};
use skillopt_simspark::trace::Trace;
use skillopt_simspark::{LocalServer, RsgEdit, ServerOptions, Session, SessionConfig};
use skillopt_skills::{Behavior, PlayerOptions};
use std::path::{Path, PathBuf};

#[derive(Parser)]
#[command(about = "Record golden traces from the real SimSpark (rcssserver3d on PATH)")]
struct Args {
    /// Directory for the CSV files.
    #[arg(long, default_value = "tests/golden/simspark")]
    out: PathBuf,
    /// Comma-separated trace names (default: all).
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// List the traces and exit.
    #[arg(long)]
    list: bool,
    /// The repository root (behaviors/ is read from here).
    #[arg(long, default_value = ".")]
    repo: PathBuf,
    /// Motor torque of the "limp" traces, N m (0 makes ODE explode; see server.rs).
    #[arg(long, default_value_t = 0.1)]
    limp_torque_nm: f64,
    /// A directory holding FCPCodebase's behaviors/slot/r1..r3 (GPL-3.0: never committed);
    /// the fcp_* traces are skipped with a message without it.
    #[arg(long, default_value = "/tmp/fcp-slots")]
    fcp_dir: PathBuf,
    /// P gain per cycle of skillopt's 2010 player for the thesis skills and the falls.
    #[arg(long, default_value_t = skillopt_skills::player::DEFAULT_GAIN_PER_CYCLE)]
    player_gain: f64,
    /// Perturbing the oracle (docs/fidelity.md): ODE's world ERP (SimSpark's: ODE's 0.2).
    #[arg(long)]
    world_erp: Option<f64>,
    /// Perturbing the oracle: the hinge stops' bounce (hingejoint.rsg `$Bounce`, installed 1),
    /// for every hinge, or with --stop-bounce-joints for those only.
    #[arg(long)]
    stop_bounce: Option<f64>,
    /// The hinges --stop-bounce applies to, by their template's joint number, both sides:
    /// `leg1`..`leg6` (naoleg.rsg's Joint1-6: hip yaw-pitch, hip roll, hip pitch, knee, ankle
    /// pitch, ankle roll), `arm1`..`arm4` (naoarm.rsg). Types 0-3 (type 4's legs are
    /// naolegtoe.rsg).
    #[arg(long, value_delimiter = ',')]
    stop_bounce_joints: Vec<String>,
    /// Perturbing the oracle: `FILE:FROM=>TO`, a text replaced once in rsg/agent/nao/FILE
    /// (repeatable; after the --stop-bounce edits).
    #[arg(long)]
    rsg_edit: Vec<String>,
    /// The oracle's own sensitivity (docs/fidelity.md): instead of playing each trace's
    /// skills, replay the recorded commands of `DIR/<trace>.csv` open loop after the same
    /// setup (what skillopt's open-loop replay does), and record what SimSpark does.
    #[arg(long)]
    replay: Option<PathBuf>,
    /// With --replay: uniform noise of +-this (rad/s) added to every replayed command
    /// before the 1e-4 rad/s quantization, seeded by --replay-seed.
    #[arg(long, default_value_t = 0.0)]
    replay_cmd_noise_rad_s: f64,
    /// With --replay-cmd-noise-rad-s: the noise's seed.
    #[arg(long, default_value_t = 0)]
    replay_seed: u64,
}

/// The server's scene edits for the perturbation flags.
fn perturbation(args: &Args) -> Result<Vec<RsgEdit>, String> {
    let mut edits = Vec::new();
    let bounce_line = "(def $Bounce        1)";
    if let Some(b) = args.stop_bounce {
        let to = format!("(def $Bounce        {b})");
        if args.stop_bounce_joints.is_empty() {
            edits.push(RsgEdit {
                file: "hingejoint.rsg".into(),
                save_as: None,
                from: bounce_line.into(),
                to,
            });
        } else {
            // A variant of the hinge template that the chosen joints import instead.
            edits.push(RsgEdit {
                file: "hingejoint.rsg".into(),
                save_as: Some("hingejoint_bounce.rsg".into()),
                from: bounce_line.into(),
                to,
            });
            for j in &args.stop_bounce_joints {
                let (file, n) = if let Some(n) = j.strip_prefix("leg") {
                    ("naoleg.rsg", n)
                } else if let Some(n) = j.strip_prefix("arm") {
                    ("naoarm.rsg", n)
                } else {
                    return Err(format!(
                        "--stop-bounce-joints: `{j}` is not leg1-6 or arm1-4"
                    ));
                };
                let import = "(importScene rsg/agent/nao/hingejoint.rsg";
                let name = format!("$Joint{n}PerName");
                // The import line and the joint's perceptor name after it, as the file has
                // them (whitespace included): read from the install.
                let text = find_rsg(file)?;
                let from = text
                    .match_indices(import)
                    .find_map(|(start, _)| {
                        let after = &text[start + import.len()..];
                        let gap = after.len() - after.trim_start().len();
                        after
                            .trim_start()
                            .starts_with(&format!("{name} "))
                            .then(|| {
                                text[start..start + import.len() + gap + name.len()].to_string()
                            })
                    })
                    .ok_or_else(|| format!("{file}: no hinge import of {name}"))?;
                let to = from.replacen("hingejoint.rsg", "hingejoint_bounce.rsg", 1);
                edits.push(RsgEdit {
                    file: file.into(),
                    save_as: None,
                    from,
                    to,
                });
            }
        }
    } else if !args.stop_bounce_joints.is_empty() {
        return Err("--stop-bounce-joints needs --stop-bounce".into());
    }
    for e in &args.rsg_edit {
        let (file, rest) = e
            .split_once(':')
            .ok_or_else(|| format!("--rsg-edit `{e}`: expected FILE:FROM=>TO"))?;
        let (from, to) = rest
            .split_once("=>")
            .ok_or_else(|| format!("--rsg-edit `{e}`: expected FILE:FROM=>TO"))?;
        edits.push(RsgEdit {
            file: file.into(),
            save_as: None,
            from: from.into(),
            to: to.into(),
        });
    }
    Ok(edits)
}

/// An installed Nao scene file's text.
fn find_rsg(file: &str) -> Result<String, String> {
    let exe =
        skillopt_simspark::server::find_rcssserver3d().ok_or("rcssserver3d is not on PATH")?;
    let p = exe
        .parent()
        .and_then(Path::parent)
        .ok_or("no install prefix")?
        .join("share/rcssserver3d/rsg/agent/nao")
        .join(file);
    std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))
}

#[derive(Clone, Copy)]
enum Kind {
    Stand {
        seconds: f64,
    },
    Limp {
        seconds: f64,
    },
    Fall {
        file: &'static str,
    },
    Squat,
    ArmSwing,
    /// FC Portugal's get-up procedure with FCPCodebase's `behaviors/slot/rN/FILE`, after
    /// `fall` played with skillopt's 2010 player.
    Fcp {
        fall: &'static str,
        file: &'static str,
    },
    /// A thesis skill: optional preparation file, CPG duration cap, wait after.
    Thesis {
        file: &'static str,
        prepare: Option<&'static str>,
        cpg_s: Option<f64>,
        wait_s: f64,
    },
}

struct Spec {
    name: &'static str,
    robot_type: u8,
    kind: Kind,
    what: &'static str,
}

fn specs() -> Vec<Spec> {
    let th = |name, file, prepare, cpg_s, wait_s, what| Spec {
        name,
        robot_type: 0,
        kind: Kind::Thesis {
            file,
            prepare,
            cpg_s,
            wait_s,
        },
        what,
    };
    let fcp = |name, robot_type, fall, file, what| Spec {
        name,
        robot_type,
        kind: Kind::Fcp { fall, file },
        what,
    };
    vec![
        fcp(
            "fcp_getup_back_t1",
            1,
            "behaviors/common/FallBack.xml",
            "Get_Up_Back.xml",
            "FallBack.xml (skillopt's 2010 player), then FC Portugal's get-up procedure (skills::fcp) with FCPCodebase behaviors/slot/r1/Get_Up_Back.xml",
        ),
        fcp(
            "fcp_getup_front_t1",
            1,
            "behaviors/common/FallFront.xml",
            "Get_Up_Front.xml",
            "FallFront.xml, then FCP's get-up with behaviors/slot/r1/Get_Up_Front.xml",
        ),
        fcp(
            "fcp_getup_back_t2",
            2,
            "behaviors/common/FallBack.xml",
            "Get_Up_Back.xml",
            "FallBack.xml, then FCP's get-up with behaviors/slot/r2/Get_Up_Back.xml",
        ),
        fcp(
            "fcp_getup_front_t2",
            2,
            "behaviors/common/FallFront.xml",
            "Get_Up_Front.xml",
            "FallFront.xml, then FCP's get-up with behaviors/slot/r2/Get_Up_Front.xml",
        ),
        fcp(
            "fcp_getup_back_t3",
            3,
            "behaviors/common/FallBack.xml",
            "Get_Up_Back.xml",
            "FallBack.xml, then FCP's get-up with behaviors/slot/r3/Get_Up_Back.xml",
        ),
        fcp(
            "fcp_getup_front_t3",
            3,
            "behaviors/common/FallFront.xml",
            "Get_Up_Front.xml",
            "FallFront.xml, then FCP's get-up with behaviors/slot/r3/Get_Up_Front.xml",
        ),
        Spec {
            name: "stand_t0",
            robot_type: 0,
            kind: Kind::Stand { seconds: 5.0 },
            what: "standing 5 s in the zero pose (P control to 0, gain 0.5/cycle)",
        },
        Spec {
            name: "stand_t4",
            robot_type: 4,
            kind: Kind::Stand { seconds: 5.0 },
            what: "standing 5 s in the zero pose, type 4 (toes)",
        },
        Spec {
            name: "limp_t0",
            robot_type: 0,
            kind: Kind::Limp { seconds: 3.0 },
            what: "limp collapse (approximation): every hinge motor limited to 0.1 N m ($FMax in hingejoint.rsg; installed 10; 0 makes ODE explode), beamed standing in the zero pose, speeds 0; the weak motors do not hold the joint stops either (knee to +88 deg): compare heights and outcome, not angles",
        },
        Spec {
            name: "fall_back_t0",
            robot_type: 0,
            kind: Kind::Fall {
                file: "behaviors/common/FallBack.xml",
            },
            what: "behaviors/common/FallBack.xml played with skillopt's 2010 player, then 2 s holding its last targets",
        },
        Spec {
            name: "fall_front_t0",
            robot_type: 0,
            kind: Kind::Fall {
                file: "behaviors/common/FallFront.xml",
            },
            what: "behaviors/common/FallFront.xml played with skillopt's 2010 player, then 2 s holding its last targets",
        },
        Spec {
            name: "fall_back_t4",
            robot_type: 4,
            kind: Kind::Fall {
                file: "behaviors/common/FallBack.xml",
            },
            what: "FallBack.xml, type 4",
        },
        Spec {
            name: "squat_t0",
            robot_type: 0,
            kind: Kind::Squat,
            what: "scripted squat: hip pitch 30 (1-cos)/2, knee -60 (1-cos)/2, ankle pitch 30 (1-cos)/2 deg, period 2 s, 2 periods, P control gain 0.5/cycle",
        },
        Spec {
            name: "squat_t3",
            robot_type: 3,
            kind: Kind::Squat,
            what: "scripted squat, type 3",
        },
        Spec {
            name: "arm_swing_t1",
            robot_type: 1,
            kind: Kind::ArmSwing,
            what: "scripted arm swing: shoulder pitch -90 +- 60 sin(2 pi t / 1.5 s) deg, left and right in antiphase, shoulder roll +-20 deg, 4 s, P control gain 0.5/cycle",
        },
        th(
            "thesis_getup_back_t0",
            "behaviors/thesis/original/GetUpBack.xml",
            Some("behaviors/common/FallBack.xml"),
            None,
            2.0,
            "thesis GetUpBack (original): ZeroWalk, FallBack, settle, skill, 2 s wait; skillopt's 2010 player",
        ),
        th(
            "thesis_getup_front_t0",
            "behaviors/thesis/original/GetUpFront.xml",
            Some("behaviors/common/FallFront.xml"),
            None,
            2.0,
            "thesis GetUpFront (original): ZeroWalk, FallFront, settle, skill, 2 s wait",
        ),
        th(
            "thesis_side_left_t0",
            "behaviors/thesis/original/SideLeft.xml",
            None,
            Some(4.0),
            1.0,
            "thesis SideLeft (original CPG): ZeroWalk, settle, 4 s of CPG, 1 s wait",
        ),
        th(
            "thesis_side_right_t0",
            "behaviors/thesis/original/SideRight.xml",
            None,
            Some(4.0),
            1.0,
            "thesis SideRight (original CPG): ZeroWalk, settle, 4 s of CPG, 1 s wait",
        ),
        th(
            "thesis_rot_left_t0",
            "behaviors/thesis/original/RotAroundLeft40.xml",
            None,
            Some(6.0),
            1.0,
            "thesis RotAroundLeft40 (original CPG): ZeroWalk, settle, 6 s of CPG (the trial's 15 s cap, shortened to keep the file small), 1 s wait",
        ),
        th(
            "thesis_rot_right_t0",
            "behaviors/thesis/original/RotAroundRight40.xml",
            None,
            Some(6.0),
            1.0,
            "thesis RotAroundRight40 (original CPG): as rot_left",
        ),
    ]
}

fn load(repo: &Path, file: &str) -> Result<Behavior, String> {
    Behavior::load(repo.join(file)).map_err(|e| e.to_string())
}

fn run(spec: &Spec, args: &Args, rec: &mut Recorder) -> Result<Vec<(String, String)>, String> {
    let n = rec.num_joints();
    let zero = vec![0.0; n];
    let e = |x: skillopt_simspark::ClientError| x.to_string();
    let opts = PlayerOptions {
        gain_per_cycle: args.player_gain,
        // The walk engine's legs are the recorded robot type's.
        leg: skillopt_skills::LegGeometry::nao(spec.robot_type).unwrap_or_default(),
        ..PlayerOptions::default()
    };
    let mut notes = Vec::new();
    match spec.kind {
        Kind::Stand { seconds } => {
            rec.beam_and_settle(-5.0, 0.0, 0.0, 48).map_err(e)?;
            rec.start_recording();
            rec.hold(&zero, 0.5, (seconds / CYCLE_S).round() as usize, "stand")
                .map_err(e)?;
        }
        Kind::Limp { seconds } => {
            rec.step(
                &zero,
                &skillopt_simspark::effector::beam(-5.0, 0.0, 0.0),
                "setup",
            )
            .map_err(e)?;
            rec.start_recording();
            for _ in 0..(seconds / CYCLE_S).round() as usize {
                rec.step(&zero, "", "limp").map_err(e)?;
            }
        }
        Kind::Fall { file } => {
            rec.beam_and_settle(-5.0, 0.0, 0.0, 48).map_err(e)?;
            rec.start_recording();
            let mut p = rec.player(&load(&args.repo, file)?, opts).map_err(e)?;
            let k = rec.play(&mut p, 500, "fall").map_err(e)?;
            for _ in 0..100 {
                let s = skillopt_simspark::record::sensed_deg(rec.percept(), n);
                let v = p.step(&s).velocities_rad_s.clone();
                rec.step(&v, "", "hold").map_err(e)?;
            }
            notes.push(("fall_cycles".into(), k.to_string()));
        }
        Kind::Squat | Kind::ArmSwing => {
            rec.beam_and_settle(-5.0, 0.0, 0.0, 48).map_err(e)?;
            rec.start_recording();
            let (period, cycles) = if matches!(spec.kind, Kind::Squat) {
                (2.0, 200)
            } else {
                (1.5, 200)
            };
            for k in 0..cycles {
                // target for the end of this step
                let t = (k + 1) as f64 * CYCLE_S;
                let w = 2.0 * std::f64::consts::PI * t / period;
                let mut tg = vec![0.0; n];
                if matches!(spec.kind, Kind::Squat) {
                    let a = (1.0 - w.cos()) / 2.0;
                    for (l, r, amp) in [(6, 7, 30.0), (8, 9, -60.0), (10, 11, 30.0)] {
                        tg[l] = amp * a;
                        tg[r] = amp * a;
                    }
                } else {
                    tg[14] = -90.0 + 60.0 * w.sin();
                    tg[15] = -90.0 - 60.0 * w.sin();
                    tg[16] = 20.0 * (0.5 + 0.5 * w.cos());
                    tg[17] = -20.0 * (0.5 + 0.5 * w.cos());
                }
                let c = rec.p_command(&tg, 0.5);
                rec.step(
                    &c,
                    "",
                    if matches!(spec.kind, Kind::Squat) {
                        "squat"
                    } else {
                        "swing"
                    },
                )
                .map_err(e)?;
            }
        }
        Kind::Fcp { fall, file } => {
            let path = args
                .fcp_dir
                .join(format!("behaviors/slot/r{}/{file}", spec.robot_type));
            let b = Behavior::load(&path).map_err(|e| e.to_string())?;
            let (back, front) = if file.contains("Back") {
                (Some(&b), None)
            } else {
                (None, Some(&b))
            };
            let mut g = skillopt_skills::fcp::FcpGetUp::new(rec.limits(), back, front)
                .map_err(|e| e.to_string())?;
            rec.beam_and_settle(-5.0, 0.0, 0.0, 48).map_err(e)?;
            rec.start_recording();
            let mut p = rec.player(&load(&args.repo, fall)?, opts).map_err(e)?;
            rec.play(&mut p, 500, "fall").map_err(e)?;
            let o = rec.fcp_getup(&mut g).map_err(e)?;
            notes.push(("fcp_side".into(), o.side.name().into()));
            notes.push(("fcp_zero_cycles".into(), o.zero_cycles.to_string()));
            notes.push(("fcp_still".into(), o.still.to_string()));
            notes.push(("fcp_skill_cycles".into(), o.skill_cycles.to_string()));
            notes.push(("fcp_up".into(), o.up.to_string()));
            notes.push((
                "fcp_up_time_s".into(),
                o.up_time_s.map_or("null".into(), |t| format!("{t:.2}")),
            ));
        }
        Kind::Thesis {
            file,
            prepare,
            cpg_s,
            wait_s,
        } => {
            rec.beam_and_settle(-5.0, 0.0, 0.0, 48).map_err(e)?;
            rec.start_recording();
            let mut zw = rec
                .player(&load(&args.repo, "behaviors/common/ZeroWalk.xml")?, opts)
                .map_err(e)?;
            rec.play(&mut zw, 500, "zerowalk").map_err(e)?;
            let s1 = rec.settle(&mut zw, 10.0, 10, 150, "settle").map_err(e)?;
            notes.push(("settled_zerowalk".into(), s1.to_string()));
            if let Some(prep) = prepare {
                let mut pp = rec.player(&load(&args.repo, prep)?, opts).map_err(e)?;
                rec.play(&mut pp, 1000, "prepare").map_err(e)?;
                let s2 = rec.settle(&mut pp, 10.0, 10, 150, "settle").map_err(e)?;
                notes.push(("settled_prepare".into(), s2.to_string()));
            }
            let b = load(&args.repo, file)?;
            let mut p = rec.player(&b, opts.for_duration(&b, cpg_s)).map_err(e)?;
            let k = rec.play(&mut p, 1000, "skill").map_err(e)?;
            notes.push(("skill_cycles".into(), k.to_string()));
            for _ in 0..(wait_s / CYCLE_S).round() as usize {
                let s = skillopt_simspark::record::sensed_deg(rec.percept(), n);
                let v = p.step(&s).velocities_rad_s.clone();
                rec.step(&v, "", "wait").map_err(e)?;
            }
        }
    }
    Ok(notes)
}

/// `--replay`: the recorded trace of `spec` in `dir`.
fn replayed(spec: &Spec, dir: &Path) -> Result<Trace, String> {
    let path = dir.join(format!("{}.csv", spec.name));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let t = Trace::parse_csv(&text, &path.display().to_string()).map_err(|e| e.to_string())?;
    if t.robot_type != spec.robot_type {
        return Err(format!(
            "{}: robot type {} (expected {})",
            path.display(),
            t.robot_type,
            spec.robot_type
        ));
    }
    Ok(t)
}

fn main() {
    let args = Args::parse();
    let all = specs();
    if args.list {
        for s in &all {
            println!("{:24} type {}  {}", s.name, s.robot_type, s.what);
        }
        return;
    }
    for o in &args.only {
        if !all.iter().any(|s| s.name == o) {
            eprintln!("unknown trace `{o}`; --list shows them");
            std::process::exit(2);
        }
    }
    let edits = match perturbation(&args) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let perturbed = args.world_erp.is_some() || !edits.is_empty();
    if args.replay.as_ref().is_some_and(|d| d == &args.out) {
        eprintln!(
            "--replay and --out name the same directory: the replays would overwrite what they replay"
        );
        std::process::exit(2);
    }
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("{}: {e}", args.out.display());
        std::process::exit(1);
    }
    let mut failed = 0;
    for spec in all
        .iter()
        .filter(|s| args.only.is_empty() || args.only.iter().any(|o| o == s.name))
    {
        if let Kind::Fcp { file, .. } = spec.kind {
            let f = args
                .fcp_dir
                .join(format!("behaviors/slot/r{}/{file}", spec.robot_type));
            if !f.is_file() {
                eprintln!(
                    "{}: SKIPPED: {} is absent (extract FCPCodebase's behaviors/slot/r1..r3 there; see tests/golden/simspark/README.md)",
                    spec.name,
                    f.display()
                );
                continue;
            }
        }
        let limp = matches!(spec.kind, Kind::Limp { .. });
        let r = (|| -> Result<String, String> {
            let mut srv = LocalServer::start(&ServerOptions {
                motor_max_torque_nm: limp.then_some(args.limp_torque_nm),
                tag: spec.name.into(),
                world_erp: args.world_erp,
                rsg_edits: edits.clone(),
                ..ServerOptions::default()
            })
            .map_err(|e| e.to_string())?;
            let res = (|| {
                let cfg = SessionConfig::new(
                    &srv.agent_addr(),
                    Some(&srv.monitor_addr()),
                    spec.robot_type,
                );
                let session = Session::connect(cfg).map_err(|e| e.to_string())?;
                let mut rec = Recorder::new(session).map_err(|e| e.to_string())?;
                let notes = if let Some(dir) = &args.replay {
                    let t = replayed(spec, dir)?;
                    rec.replay_commands(&t, args.replay_cmd_noise_rad_s, args.replay_seed)
                        .map_err(|e| e.to_string())?;
                    vec![
                        (
                            "replay_of".into(),
                            dir.join(format!("{}.csv", spec.name)).display().to_string(),
                        ),
                        (
                            "replay_cmd_noise_rad_s".into(),
                            args.replay_cmd_noise_rad_s.to_string(),
                        ),
                        ("replay_seed".into(), args.replay_seed.to_string()),
                    ]
                } else {
                    run(spec, &args, &mut rec)?
                };
                let slip = rec.session().monitor_slip();
                let n = rec.num_joints();
                let mut rows = rec.finish(&vec![0.0; n]).map_err(|e| e.to_string())?;
                // Server time starts when the server does (it free-runs a wall-clock
                // dependent number of cycles until the agent connects; the physics does not
                // depend on it): count from row 0 so that a re-recording is identical.
                let t0 = rows.first().map_or(0.0, |r| r.time_s);
                for r in &mut rows {
                    r.time_s = ((r.time_s - t0) * 100.0).round() / 100.0;
                }
                Ok::<_, String>((rows, notes, slip))
            })();
            let (rows, notes, slip) = match res {
                Ok(x) => x,
                Err(e) => {
                    srv.keep_run_dir();
                    return Err(format!("{e} (server log in {})", srv.run_dir().display()));
                }
            };
            srv.stop();
            let last = rows.last().ok_or("no rows")?;
            let outcome = if last.is_up() { "up" } else { "fallen" };
            let mut meta: Vec<(String, String)> = vec![
                ("trace".into(), spec.name.into()),
                ("robot_type".into(), spec.robot_type.to_string()),
                ("what".into(), spec.what.into()),
                ("simulator".into(), "SimSpark 0.3.2 / rcssserver3d 0.7.3 (BerlinUnited/SimSpark-SPL e1f3c0af, ../shared/simspark/build.sh)".into()),
                ("server".into(), format!("sync mode, single-threaded, monitor every cycle, beam noise 0, referee fallen limits 1e6 s, BeforeKickOff, mypos on{}", if limp { format!(", hinge motor torque $FMax {} N m instead of 10 (nearly limp)", args.limp_torque_nm) } else { String::new() })),
                ("command".into(), format!("cargo run -p skillopt-simspark --bin simspark-record -- --out tests/golden/simspark --only {}", spec.name)),
                ("player_gain_per_cycle".into(), args.player_gain.to_string()),
                ("outcome".into(), outcome.into()),
                ("monitor_slip".into(), slip.to_string()),
            ];
            meta.extend(notes);
            if perturbed {
                meta.push((
                    "perturbation".into(),
                    format!(
                        "NOT SimSpark as installed: world ERP {:?}, scene edits {:?}",
                        args.world_erp,
                        edits
                            .iter()
                            .map(|e| format!(
                                "{}: {:?} -> {:?}",
                                e.save_as.as_deref().unwrap_or(&e.file),
                                e.from,
                                e.to
                            ))
                            .collect::<Vec<_>>()
                    ),
                ));
            }
            let nj = if spec.robot_type == 4 { 24 } else { 22 };
            let t = Trace {
                meta,
                robot_type: spec.robot_type,
                num_joints: nj,
                rows,
            };
            let path = args.out.join(format!("{}.csv", spec.name));
            std::fs::write(&path, t.to_csv()).map_err(|e| format!("{}: {e}", path.display()))?;
            let l = t.rows.last().expect("checked");
            Ok(format!(
                "{{\"trace\":\"{}\",\"robot_type\":{},\"rows\":{},\"outcome\":\"{outcome}\",\"torso_z_end_m\":{:.4},\"up_z_end\":{:.4},\"exact_rows\":{},\"monitor_slip\":{slip}}}",
                spec.name,
                spec.robot_type,
                t.rows.len(),
                l.torso_pos_m[2],
                l.torso_up_z,
                t.rows.iter().filter(|r| r.torso_exact).count()
            ))
        })();
        match r {
            Ok(line) => println!("{line}"),
            Err(e) => {
                failed += 1;
                eprintln!("{}: {e}", spec.name);
            }
        }
    }
    if failed > 0 {
        std::process::exit(1);
    }
}
