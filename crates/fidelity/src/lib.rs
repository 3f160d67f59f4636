//! skillopt's Nao physics measured against the real SimSpark (issue 10 items 4-5), and its
//! Booster T1 against RCSSServerMJ ([`t1`], issue 11 item 5).
//!
//! * [`replay`]: a golden trace's commands played open loop on skillopt's [`World`] from the
//!   trace's start (standing in the zero pose, or the limp trace's beam), row by row: row k's
//!   command is applied in step k and row k's state is what that step produced (the traces are
//!   aligned to the physics, `tests/golden/simspark/README.md`), so the world runs **without**
//!   its action delay here.
//! * [`Metrics`]: torso height RMS error, joint angle RMS (all joints, all rows), up-z RMS and
//!   the outcome (up/fallen in the last row, the README's rule) of both simulators.
//! * [`closed_loop_fcp`]: an FCP get-up trace's controller (FallBack.xml with skillopt's 2010
//!   player, then `skills::fcp::FcpGetUp`) run closed loop on skillopt with the action delay
//!   on, as SimSpark's agent ran it: open-loop replay of a get-up diverges chaotically, the
//!   procedure's outcome and `up_time` do not have to.

use serde::Serialize;
use skillopt_sim::{NoiseConfig, PhysicsSettings, SimError, StartState, World, WorldConfig};
use skillopt_simspark::trace::{Trace, TraceRow};
use skillopt_skills::fcp::{FcpGetUp, GetUpObservation};
use skillopt_skills::{Behavior, JointLimits, Player, PlayerOptions};
use std::path::{Path, PathBuf};

pub mod feet;
pub mod one_step;
pub mod plot;
pub mod report;
pub mod t1;

/// The repository root (for `tests/golden/simspark` and `behaviors/`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The committed golden traces.
pub fn golden_dir() -> PathBuf {
    repo_root().join("tests/golden/simspark")
}

/// SimSpark's limp trace ran with every motor limited to this torque (`--limp-torque-nm`).
pub const LIMP_TORQUE_NM: f64 = 0.1;

#[derive(Debug, thiserror::Error)]
pub enum FidelityError {
    #[error("{0}")]
    Io(String),
    #[error(transparent)]
    Trace(#[from] skillopt_simspark::trace::TraceError),
    #[error("{trace}: skillopt's physics failed: {err}")]
    Sim { trace: String, err: SimError },
    #[error("{0}")]
    Skill(String),
}

/// The golden trace `name` (`tests/golden/simspark/<name>.csv`).
pub fn golden_trace(name: &str) -> Result<NamedTrace, FidelityError> {
    load_trace(&golden_dir().join(format!("{name}.csv")))
}

/// The exploration examples' arguments `TRACE K1,K2,...`: the golden trace and the rows.
pub fn trace_and_rows_from_args() -> (NamedTrace, Vec<usize>) {
    let args: Vec<String> = std::env::args().collect();
    let (Some(name), Some(rows)) = (args.get(1), args.get(2)) else {
        panic!("usage: {} TRACE|FILE.csv K1,K2,...", args[0]);
    };
    let ks = rows
        .split(',')
        .map(|s| {
            s.parse()
                .unwrap_or_else(|_| panic!("row `{s}`: expected a number"))
        })
        .collect();
    // A path to a CSV (e.g. one `skillopt run --server --record-trace` wrote), or a golden
    // trace's name.
    let nt = if name.ends_with(".csv") {
        load_trace(Path::new(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
    } else {
        golden_trace(name).expect("golden trace")
    };
    (nt, ks)
}

/// A trace file and its name (the file stem).
pub struct NamedTrace {
    pub name: String,
    pub trace: Trace,
}

pub fn load_trace(path: &Path) -> Result<NamedTrace, FidelityError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| FidelityError::Io(format!("{}: {e}", path.display())))?;
    let trace = Trace::parse_csv(&text, &path.display().to_string())?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Ok(NamedTrace { name, trace })
}

/// Every `*.csv` in `dir`, sorted by name.
pub fn load_dir(dir: &Path) -> Result<Vec<NamedTrace>, FidelityError> {
    let rd =
        std::fs::read_dir(dir).map_err(|e| FidelityError::Io(format!("{}: {e}", dir.display())))?;
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .collect();
    paths.sort();
    paths.iter().map(|p| load_trace(p)).collect()
}

/// One state, the columns compared.
#[derive(Debug, Clone, Serialize)]
pub struct StateRow {
    pub time_s: f64,
    pub torso_z_m: f64,
    pub torso_up_z: f64,
    pub joint_deg: Vec<f64>,
}

impl StateRow {
    pub fn is_up(&self) -> bool {
        self.torso_z_m > 0.30 && self.torso_up_z > 0.866
    }
    fn of_trace(r: &TraceRow) -> StateRow {
        StateRow {
            time_s: r.time_s,
            torso_z_m: r.torso_pos_m[2],
            torso_up_z: r.torso_up_z,
            joint_deg: r.joint_deg.clone(),
        }
    }
}

/// The trace starts from SimSpark's beam (the limp trace), not standing in the zero pose.
pub fn starts_from_beam(t: &Trace) -> bool {
    t.rows.get(1).is_some_and(|r| r.phase == "limp")
}

/// Both simulators' states, row by row.
#[derive(Debug, Clone, Serialize)]
pub struct Replay {
    pub name: String,
    pub robot_type: u8,
    pub simspark: Vec<StateRow>,
    pub skillopt: Vec<StateRow>,
    /// Row at which skillopt's physics failed (rows after it are missing), if it did.
    pub diverged_at: Option<usize>,
}

/// A world of the trace's robot type with `physics` and no action delay (the traces are
/// aligned to the physics), settled in the zero-pose stand.
pub fn trace_world(nt: &NamedTrace, physics: PhysicsSettings) -> Result<World, FidelityError> {
    let cfg = WorldConfig {
        robot_type: nt.trace.robot_type,
        action_delay: false,
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).map_err(|err| FidelityError::Sim {
        trace: nt.name.clone(),
        err,
    })?;
    w.reset(StartState::StandingZero, 0);
    Ok(w)
}

/// Plays the trace's commands open loop on a fresh world with `physics`.
pub fn replay(nt: &NamedTrace, physics: PhysicsSettings) -> Result<Replay, FidelityError> {
    let t = &nt.trace;
    let mut w = trace_world(nt, physics)?;
    let mut skillopt = Vec::with_capacity(t.rows.len());
    let mut first = 0;
    if starts_from_beam(t) {
        // Row 0 is the state after the beam step: beam, then that step.
        w.set_max_torque(LIMP_TORQUE_NM);
        w.beam_simspark(-5.0, 0.0, 0.0);
    } else {
        // Row 0 is the settled zero-pose stand.
        skillopt.push(state_of(&w));
        first = 1;
    }
    let mut diverged_at = None;
    for (k, row) in t.rows.iter().enumerate().skip(first) {
        if w.step(&row.cmd_rad_s).is_err() {
            diverged_at = Some(k);
            break;
        }
        skillopt.push(state_of(&w));
    }
    Ok(Replay {
        name: nt.name.clone(),
        robot_type: t.robot_type,
        simspark: t.rows.iter().map(StateRow::of_trace).collect(),
        skillopt,
        diverged_at,
    })
}

fn state_of(w: &World) -> StateRow {
    let p = w.perception();
    StateRow {
        time_s: p.time_s,
        torso_z_m: p.torso_pos_m[2],
        torso_up_z: p.torso_up_z,
        joint_deg: w.true_joint_deg(),
    }
}

/// One trace's errors (skillopt minus SimSpark).
#[derive(Debug, Clone, Serialize)]
pub struct Metrics {
    pub name: String,
    pub robot_type: u8,
    pub rows: usize,
    pub torso_z_rms_m: f64,
    pub joint_rms_deg: f64,
    pub up_z_rms: f64,
    pub simspark_up: bool,
    pub skillopt_up: bool,
    pub simspark_end_z_m: f64,
    pub skillopt_end_z_m: f64,
    pub diverged_at: Option<usize>,
}

impl Metrics {
    pub fn same_outcome(&self) -> bool {
        self.simspark_up == self.skillopt_up && self.diverged_at.is_none()
    }
    /// The issue's thresholds: torso z RMS <= 0.02 m, joints RMS <= 2 deg, same outcome.
    pub fn meets_issue(&self) -> bool {
        self.torso_z_rms_m <= 0.02 && self.joint_rms_deg <= 2.0 && self.same_outcome()
    }
}

pub fn metrics(r: &Replay) -> Metrics {
    let n = r.skillopt.len().min(r.simspark.len());
    let (mut z2, mut u2, mut j2, mut jn) = (0.0, 0.0, 0.0, 0usize);
    for (a, b) in r.skillopt[..n].iter().zip(&r.simspark[..n]) {
        z2 += (a.torso_z_m - b.torso_z_m).powi(2);
        u2 += (a.torso_up_z - b.torso_up_z).powi(2);
        for (x, y) in a.joint_deg.iter().zip(&b.joint_deg) {
            j2 += (x - y).powi(2);
            jn += 1;
        }
    }
    let rms = |s: f64, k: usize| {
        if k == 0 {
            f64::NAN
        } else {
            (s / k as f64).sqrt()
        }
    };
    let ss_end = r.simspark.last().expect("a trace has rows");
    let so_end = r.skillopt.last();
    Metrics {
        name: r.name.clone(),
        robot_type: r.robot_type,
        rows: r.simspark.len(),
        torso_z_rms_m: rms(z2, n),
        joint_rms_deg: rms(j2, jn),
        up_z_rms: rms(u2, n),
        simspark_up: ss_end.is_up(),
        skillopt_up: so_end.is_some_and(|s| s.is_up()) && r.diverged_at.is_none(),
        simspark_end_z_m: ss_end.torso_z_m,
        skillopt_end_z_m: so_end.map_or(f64::NAN, |s| s.torso_z_m),
        diverged_at: r.diverged_at,
    }
}

/// The markdown table of `ms`.
pub fn markdown_table(ms: &[Metrics]) -> String {
    let mut s = String::from(
        "| trace | type | rows | torso z RMS (m) | joints RMS (deg) | up-z RMS | SimSpark | skillopt | end z SimSpark / skillopt (m) |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let o = |up: bool| if up { "up" } else { "fallen" };
    for m in ms {
        s.push_str(&format!(
            "| {} | {} | {} | {:.4} | {:.2} | {:.3} | {} | {}{} | {:.3} / {:.3} |\n",
            m.name,
            m.robot_type,
            m.rows,
            m.torso_z_rms_m,
            m.joint_rms_deg,
            m.up_z_rms,
            o(m.simspark_up),
            o(m.skillopt_up),
            m.diverged_at
                .map_or(String::new(), |k| format!(" (diverged row {k})")),
            m.simspark_end_z_m,
            m.skillopt_end_z_m,
        ));
    }
    let same = ms.iter().filter(|m| m.same_outcome()).count();
    let meet = ms.iter().filter(|m| m.meets_issue()).count();
    let mean = |f: fn(&Metrics) -> f64| ms.iter().map(f).sum::<f64>() / ms.len().max(1) as f64;
    s.push_str(&format!(
        "\nSame outcome {same}/{}; meets all three thresholds {meet}/{}; mean torso z RMS {:.4} m, mean joints RMS {:.2} deg, mean up-z RMS {:.3}.\n",
        ms.len(),
        ms.len(),
        mean(|m| m.torso_z_rms_m),
        mean(|m| m.joint_rms_deg),
        mean(|m| m.up_z_rms),
    ));
    s
}

/// Joint limits of a robot type, as the players want them.
pub fn limits_of(robot_type: u8) -> Result<Vec<JointLimits>, FidelityError> {
    let model =
        skillopt_sim::RobotModel::nao(robot_type).map_err(|e| FidelityError::Io(e.to_string()))?;
    Ok(model
        .joints()
        .iter()
        .map(|j| JointLimits {
            min_deg: j.min_deg,
            max_deg: j.max_deg,
            max_speed_rad_s: j.max_speed_rad_s,
        })
        .collect())
}

/// What one closed-loop FCP get-up did on skillopt.
#[derive(Debug, Clone, Serialize)]
pub struct ClosedLoop {
    pub seed: u64,
    pub up: bool,
    pub up_time_s: Option<f64>,
    pub side: String,
    pub skill_cycles: usize,
    /// The states from the fall's first step on (row 0 = the start stand), as in the trace.
    pub states: Vec<StateRow>,
}

/// FallBack/FallFront.xml with the 2010 player (gain 0.8), then FCP's get-up procedure with
/// `getup`, on skillopt with its action delay on (SimSpark's latency), from the zero-pose
/// stand; `noise` seeded by `seed` (initial joints, sensing).
pub fn closed_loop_fcp(
    robot_type: u8,
    back: bool,
    getup: &Behavior,
    physics: PhysicsSettings,
    noise: Option<NoiseConfig>,
    seed: u64,
) -> Result<ClosedLoop, FidelityError> {
    let limits = limits_of(robot_type)?;
    let fall_file = if back {
        "FallBack.xml"
    } else {
        "FallFront.xml"
    };
    let fall = Behavior::load(repo_root().join("behaviors/common").join(fall_file))
        .map_err(|e| FidelityError::Skill(e.to_string()))?;
    let opts = PlayerOptions {
        gain_per_cycle: 0.8,
        ..PlayerOptions::default()
    };
    let mut player = Player::try_new(&fall, &limits, skillopt_sim::CYCLE_S, opts)
        .map_err(|e| FidelityError::Skill(e.to_string()))?;
    let (b, f) = if back {
        (Some(getup), None)
    } else {
        (None, Some(getup))
    };
    let mut fcp = FcpGetUp::new(&limits, b, f).map_err(|e| FidelityError::Skill(e.to_string()))?;
    let cfg = WorldConfig {
        robot_type,
        action_delay: true,
        noise,
        physics,
        ..WorldConfig::default()
    };
    let sim_err = |err| FidelityError::Sim {
        trace: format!("closed-loop fcp type {robot_type} seed {seed}"),
        err,
    };
    let mut w = World::new(&cfg).map_err(sim_err)?;
    w.reset(StartState::StandingZero, seed);
    let mut states = vec![state_of(&w)];
    let mut k = 0;
    while k < 500 && !player.finished() {
        let s = w.perception().joint_deg.clone();
        let v = player.step(&s).velocities_rad_s.clone();
        w.step(&v).map_err(sim_err)?;
        states.push(state_of(&w));
        k += 1;
    }
    for _ in 0..2000 {
        let Some(cmd) = fcp.cycle(&fcp_observation(w.perception())) else {
            break;
        };
        let cmd = cmd.to_vec();
        w.step(&cmd).map_err(sim_err)?;
        states.push(state_of(&w));
    }
    let o = fcp
        .outcome()
        .ok_or_else(|| FidelityError::Skill("get-up did not end in 2000 cycles".into()))?;
    Ok(ClosedLoop {
        seed,
        up: o.up,
        up_time_s: o.up_time_s,
        side: o.side.name().to_string(),
        skill_cycles: o.skill_cycles,
        states,
    })
}

/// The physics the exploration examples (`examples/one_step.rs`, `from_row.rs`,
/// `closed_from_row.rs`) play on, from environment variables applied on the default (on
/// [`PhysicsSettings::rapier`] if `RAPIER` is set): `SLIP`,
/// `DRAG`, `STOPS`, `EXACT`, `FEVERY` (set = on: `with_simspark_slip`, `with_simspark_drag`,
/// `with_ode_stops`, exact motors, friction in every iteration), then the numbers `ARM`,
/// `ROOTD`, `JD`, `PRED`, `FRIC`, `SLIPV`, `GIVE`, `PGS`, `SUB`, `HZ`, `ZETA`, `STAB` (armature, root
/// and hinge damping, prediction distance, friction, slip m/s per N, joint-give ERP, PGS iterations,
/// sub-steps, contact Hz and zeta, stabilization iterations).
pub fn physics_from_env() -> PhysicsSettings {
    let on = |k: &str| std::env::var_os(k).is_some();
    let num = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f32>().ok());
    let mut p = if on("RAPIER") {
        PhysicsSettings::rapier()
    } else {
        PhysicsSettings::default()
    };
    if on("SLIP") {
        p = p.with_simspark_slip();
    }
    if on("DRAG") {
        p = p.with_simspark_drag();
    }
    if on("STOPS") {
        p = p.with_ode_stops();
    }
    p.exact_motors |= on("EXACT");
    p.friction_every_iteration |= on("FEVERY");
    if on("NORECYCLE") {
        p.contact_recycling = false;
    }
    if on("NOSPEC") {
        p.speculative_contacts = false;
    }
    if on("COND") {
        p.condensed_motor_contacts = true;
    }
    if on("ODEC") {
        let erp = num("ODEERP").unwrap_or(skillopt_sim::SIMSPARK_CONTACT_ERP_CFM[0]);
        let cfm = num("ODECFM").unwrap_or(skillopt_sim::SIMSPARK_CONTACT_ERP_CFM[1]);
        p.ode_contacts = Some([erp, cfm]);
    }
    let fields: [(&str, &mut f32); 9] = [
        ("SLIPV", &mut p.contact_slip_m_s_per_n),
        ("GIVE", &mut p.ode_joint_erp),
        ("ARM", &mut p.joint_armature),
        ("ROOTD", &mut p.root_damping),
        ("JD", &mut p.joint_damping),
        ("PRED", &mut p.prediction_distance_m),
        ("FRIC", &mut p.friction),
        ("HZ", &mut p.contact_hz),
        ("ZETA", &mut p.contact_damping_ratio),
    ];
    for (k, f) in fields {
        if let Some(v) = num(k) {
            *f = v;
        }
    }
    let counts: [(&str, &mut usize); 3] = [
        ("PGS", &mut p.pgs_iterations),
        ("SUB", &mut p.substeps),
        ("STAB", &mut p.stabilization_iterations),
    ];
    for (k, f) in counts {
        if let Some(v) = num(k) {
            *f = v as usize;
        }
    }
    p
}

/// What FCP's get-up procedure reads of a cycle's perception.
pub fn fcp_observation(p: &skillopt_sim::Perception) -> GetUpObservation<'_> {
    GetUpObservation {
        joint_deg: &p.joint_deg,
        gyro_deg_s: p.gyro_deg_s,
        accel_m_s2: p.accel_m_s2,
        torso_height_m: p.torso_pos_m[2],
        torso_up_z: p.torso_up_z,
    }
}

/// FCPCodebase's slot directory, the one holding `r1/`, `r2/`, `r3/` (GPL-3.0, not in this
/// repository): `$FCP_SLOT_DIR`, as the trial crate's tests read it, or
/// /tmp/fcp-slots/behaviors/slot (README of tests/golden/simspark says how to extract them).
/// A `$FCP_SLOT_DIR` that is the extraction root instead (holding `behaviors/slot/`) is
/// taken too: the two meanings were both in use before session 7.
pub fn fcp_dir() -> PathBuf {
    let dir = std::env::var_os("FCP_SLOT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/tmp/fcp-slots/behaviors/slot"));
    let nested = dir.join("behaviors/slot");
    if !dir.join("r1").is_dir() && nested.is_dir() {
        nested
    } else {
        dir
    }
}

/// For an `fcp_getup_{back,front}_tN` trace: (robot type, back?, the get-up file's path).
pub fn fcp_getup_of(name: &str) -> Option<(u8, bool, PathBuf)> {
    let rest = name.strip_prefix("fcp_getup_")?;
    let (side, t) = rest.split_once("_t")?;
    let ty: u8 = t.parse().ok()?;
    let back = side == "back";
    let file = if back {
        "Get_Up_Back.xml"
    } else {
        "Get_Up_Front.xml"
    };
    Some((ty, back, fcp_dir().join(format!("r{ty}/{file}"))))
}

/// SimSpark's recorded up_time of an FCP trace (`# fcp_up_time_s:`).
pub fn simspark_up_time_s(t: &Trace) -> Option<f64> {
    t.meta("fcp_up_time_s").and_then(|v| v.parse().ok())
}

/// Per-joint RMS error, deg, in skill-id order.
pub fn joint_rms_deg(r: &Replay) -> Vec<f64> {
    let n = r.skillopt.len().min(r.simspark.len());
    let j = r.simspark[0].joint_deg.len();
    (0..j)
        .map(|i| {
            let s: f64 = r.skillopt[..n]
                .iter()
                .zip(&r.simspark[..n])
                .map(|(a, b)| (a.joint_deg[i] - b.joint_deg[i]).powi(2))
                .sum();
            (s / n.max(1) as f64).sqrt()
        })
        .collect()
}

/// What [`fcp_stand`] measures over the last second (50 cycles) of its stand.
#[derive(Clone, Copy, Debug)]
pub struct FcpStand {
    /// RMS of the gyro's three axes, deg/s (SimSpark: 0).
    pub gyro_rms_deg_s: f64,
    /// The largest joint angle in FC Portugal's conventions, deg (SimSpark: 0.00).
    pub max_joint_deg: f64,
    /// The torso's height and its horizontal drift from the start at the end (m, mm).
    pub torso_z_m: f64,
    pub drift_mm: f64,
}

/// FC Portugal's controller holding every joint at 0 deg on a standing Nao of `robot_type` for
/// `seconds`, as `../shared/simspark/agent.py stand` does (targets 0, harmonized, tolerance
/// 0.05 deg; the joint angles rounded to 0.01 deg as SimSpark's HJ perceptor sends them), with
/// the action delay. On the real SimSpark the robot is exactly still after 5 s. `each` sees
/// the world after every cycle (cycle index, world).
pub fn fcp_stand(
    physics: PhysicsSettings,
    robot_type: u8,
    seconds: f64,
    mut each: impl FnMut(usize, &World),
) -> Result<FcpStand, SimError> {
    use skillopt_skills::fcp::{FcpController, sim_to_fcp};
    let mut w = World::new(&WorldConfig {
        robot_type,
        physics,
        ..WorldConfig::default()
    })?;
    w.reset(StartState::StandingZero, 0);
    let n = w.perception().joint_deg.len();
    let mut ctl = FcpController::new(n);
    let ids: Vec<usize> = (0..n).collect();
    let zeros = vec![0.0; n];
    let cycles = (seconds / skillopt_sim::CYCLE_S).round() as usize;
    let start = w.perception().torso_pos_m;
    let (mut gyro_sq, mut count, mut max_joint_deg) = (0.0, 0usize, 0.0f64);
    let mut sensed = vec![0.0; n];
    for k in 0..cycles {
        for (s, d) in sensed.iter_mut().zip(&w.perception().joint_deg) {
            *s = (d * 100.0).round() / 100.0;
        }
        ctl.sense(&sensed);
        ctl.set_targets(&ids, &zeros, true, 0.05);
        w.step(ctl.command())?;
        each(k, &w);
        let p = w.perception();
        if k + 50 >= cycles {
            gyro_sq += p.gyro_deg_s.iter().map(|g| g * g).sum::<f64>();
            count += 1;
            for (id, d) in p.joint_deg.iter().enumerate() {
                max_joint_deg = max_joint_deg.max(sim_to_fcp(id, *d).abs());
            }
        }
    }
    let p = w.perception();
    Ok(FcpStand {
        gyro_rms_deg_s: (gyro_sq / count.max(1) as f64).sqrt(),
        max_joint_deg,
        torso_z_m: p.torso_pos_m[2],
        drift_mm: (p.torso_pos_m[0] - start[0]).hypot(p.torso_pos_m[1] - start[1]) * 1e3,
    })
}
