//! skillopt's Booster T1 measured against RCSSServerMJ (issue 11 item 5).
//!
//! [`replay`]: a golden trace's commands (`tests/golden/rcssservermj/*.csv`, recorded with
//! `rcssservermj-record`) played open loop on skillopt's [`T1World`] from the trace's beam:
//! row k's command in step k, **without** the world's action delay, because the traces are
//! aligned to the physics (the server's one-cycle lateness is already taken out,
//! `skillopt_rcssservermj::trace`). Compared per row: the perceived torso height and the 23
//! perceived joint angles (both simulators sense at the start of the cycle's last 5 ms step),
//! and the outcome at the end (up, on the back, on the front).

use serde::Serialize;
pub use skillopt_rcssservermj::trace::Outcome;
use skillopt_rcssservermj::trace::Trace;
use skillopt_sim::{SimError, T1Config, T1World};
use std::path::{Path, PathBuf};

use crate::FidelityError;

/// The committed T1 golden traces.
pub fn golden_dir() -> PathBuf {
    crate::repo_root().join("tests/golden/rcssservermj")
}

/// One state, the columns compared.
#[derive(Debug, Clone, Serialize)]
pub struct T1State {
    pub time_s: f64,
    pub torso_pos_m: [f64; 3],
    pub torso_quat_wxyz: [f64; 4],
    pub joint_deg: Vec<f64>,
}

/// A trace file and its name (the file stem).
pub struct NamedT1Trace {
    pub name: String,
    pub trace: Trace,
}

pub fn load_trace(path: &Path) -> Result<NamedT1Trace, FidelityError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| FidelityError::Io(format!("{}: {e}", path.display())))?;
    let trace = Trace::parse_csv(&text, &path.display().to_string())
        .map_err(|e| FidelityError::Io(e.to_string()))?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Ok(NamedT1Trace { name, trace })
}

/// Every `*.csv` in `dir` with a `# beam:` line (T1 traces), sorted by name.
pub fn load_dir(dir: &Path) -> Result<Vec<NamedT1Trace>, FidelityError> {
    let rd =
        std::fs::read_dir(dir).map_err(|e| FidelityError::Io(format!("{}: {e}", dir.display())))?;
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .filter(|p| {
            std::fs::read_to_string(p)
                .is_ok_and(|t| t.lines().take(20).any(|l| l.starts_with("# beam:")))
        })
        .collect();
    paths.sort();
    paths.iter().map(|p| load_trace(p)).collect()
}

/// Both simulators' states, row by row.
#[derive(Debug, Clone, Serialize)]
pub struct T1Replay {
    pub name: String,
    pub beam: (f64, f64, f64),
    pub server: Vec<T1State>,
    pub skillopt: Vec<T1State>,
    /// Row at which skillopt's physics failed (rows after it are missing), if it did.
    pub diverged_at: Option<usize>,
}

/// Plays the trace's commands open loop on a fresh T1 world with `cfg` (its action delay is
/// switched off: the rows are aligned to the physics).
pub fn replay(nt: &NamedT1Trace, cfg: &T1Config) -> Result<T1Replay, FidelityError> {
    let t = &nt.trace;
    let beam = t
        .beam()
        .ok_or_else(|| FidelityError::Io(format!("{}: no `# beam: x y yaw` line", nt.name)))?;
    let cfg = T1Config {
        action_delay: false,
        ..cfg.clone()
    };
    let sim_err = |err: SimError| FidelityError::Skill(format!("{}: {err}", nt.name));
    let mut w = T1World::new(&cfg).map_err(sim_err)?;
    // The server's beam (left team: x = -|x|).
    w.beam(-beam.0.abs(), beam.1, beam.2);
    let mut skillopt = Vec::with_capacity(t.rows.len());
    let mut diverged_at = None;
    let mut cmds = vec![skillopt_sim::MotorCommand::default(); w.num_joints()];
    for (k, row) in t.rows.iter().enumerate() {
        for (c, r) in cmds.iter_mut().zip(&row.cmd) {
            *c = r.to_motor();
        }
        match w.step(&cmds) {
            Ok(p) => skillopt.push(T1State {
                time_s: p.time_s,
                torso_pos_m: p.torso_pos_m,
                torso_quat_wxyz: p.torso_quat_wxyz,
                joint_deg: p.joint_rad.iter().map(|a| a.to_degrees()).collect(),
            }),
            Err(_) => {
                diverged_at = Some(k);
                break;
            }
        }
    }
    let server = t
        .rows
        .iter()
        .map(|r| T1State {
            time_s: r.time_s,
            torso_pos_m: r.torso_pos_m,
            torso_quat_wxyz: r.torso_quat_wxyz,
            joint_deg: r.joint_deg.clone(),
        })
        .collect();
    Ok(T1Replay {
        name: nt.name.clone(),
        beam,
        server,
        skillopt,
        diverged_at,
    })
}

/// One trace's errors (skillopt minus the server).
#[derive(Debug, Clone, Serialize)]
pub struct T1Metrics {
    pub name: String,
    pub rows: usize,
    pub torso_z_rms_m: f64,
    pub joint_rms_deg: f64,
    /// The worst joint's RMS, deg, and its perceptor name.
    pub worst_joint_rms_deg: f64,
    pub worst_joint: String,
    /// Horizontal distance between the two torsos at the end, m.
    pub end_xy_distance_m: f64,
    #[serde(serialize_with = "outcome_name")]
    pub server_outcome: Outcome,
    #[serde(serialize_with = "outcome_name")]
    pub skillopt_outcome: Outcome,
    pub server_end_z_m: f64,
    pub skillopt_end_z_m: f64,
    pub diverged_at: Option<usize>,
}

fn outcome_name<S: serde::Serializer>(o: &Outcome, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(o.name())
}

impl T1Metrics {
    pub fn same_outcome(&self) -> bool {
        self.server_outcome == self.skillopt_outcome && self.diverged_at.is_none()
    }
    /// The issue's thresholds: trunk height RMS <= 0.02 m, joints RMS <= 2 deg, same outcome.
    pub fn meets_issue(&self) -> bool {
        self.torso_z_rms_m <= 0.02 && self.joint_rms_deg <= 2.0 && self.same_outcome()
    }
}

/// Errors of `r` over its rows, `shift` rows of skillopt later than the server's (0: as
/// aligned; the timing check tries -1 and +1).
pub fn metrics_shifted(r: &T1Replay, shift: isize) -> T1Metrics {
    let pairs: Vec<(&T1State, &T1State)> = r
        .server
        .iter()
        .enumerate()
        .filter_map(|(k, s)| {
            let j = k as isize + shift;
            (j >= 0)
                .then(|| r.skillopt.get(j as usize))
                .flatten()
                .map(|o| (o, s))
        })
        .collect();
    let n = pairs.len();
    let nj = r.server.first().map_or(0, |s| s.joint_deg.len());
    let (mut z2, mut j2) = (0.0, vec![0.0; nj]);
    for (a, b) in &pairs {
        z2 += (a.torso_pos_m[2] - b.torso_pos_m[2]).powi(2);
        for (i, (x, y)) in a.joint_deg.iter().zip(&b.joint_deg).enumerate() {
            j2[i] += (x - y).powi(2);
        }
    }
    let rms = |s: f64, k: usize| {
        if k == 0 {
            f64::NAN
        } else {
            (s / k as f64).sqrt()
        }
    };
    let per_joint: Vec<f64> = j2.iter().map(|s| rms(*s, n)).collect();
    let (wi, wv) =
        per_joint.iter().enumerate().fold(
            (0, 0.0),
            |acc, (i, v)| if *v > acc.1 { (i, *v) } else { acc },
        );
    let yaw = r.beam.2;
    let se = r.server.last().expect("a trace has rows");
    let so = r.skillopt.last();
    T1Metrics {
        name: r.name.clone(),
        rows: r.server.len(),
        torso_z_rms_m: rms(z2, n),
        joint_rms_deg: rms(j2.iter().sum(), n * nj),
        worst_joint_rms_deg: wv,
        worst_joint: skillopt_rcssservermj::joints::T1_PERCEPTORS
            .get(wi)
            .copied()
            .unwrap_or("?")
            .to_string(),
        end_xy_distance_m: so.map_or(f64::NAN, |o| {
            ((o.torso_pos_m[0] - se.torso_pos_m[0]).powi(2)
                + (o.torso_pos_m[1] - se.torso_pos_m[1]).powi(2))
            .sqrt()
        }),
        server_outcome: Outcome::of(se.torso_pos_m[2], se.torso_quat_wxyz, yaw),
        skillopt_outcome: match (so, r.diverged_at) {
            (Some(o), None) => Outcome::of(o.torso_pos_m[2], o.torso_quat_wxyz, yaw),
            _ => Outcome::Other,
        },
        server_end_z_m: se.torso_pos_m[2],
        skillopt_end_z_m: so.map_or(f64::NAN, |o| o.torso_pos_m[2]),
        diverged_at: r.diverged_at,
    }
}

pub fn metrics(r: &T1Replay) -> T1Metrics {
    metrics_shifted(r, 0)
}

/// The markdown table of `ms`.
pub fn markdown_table(ms: &[T1Metrics]) -> String {
    let mut s = String::from(
        "| trace | rows | trunk z RMS (m) | joints RMS (deg) | worst joint RMS (deg) | server | skillopt | end z server / skillopt (m) | end xy apart (m) |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for m in ms {
        s.push_str(&format!(
            "| {} | {} | {:.4} | {:.2} | {:.2} ({}) | {:?} | {:?}{} | {:.3} / {:.3} | {:.3} |\n",
            m.name,
            m.rows,
            m.torso_z_rms_m,
            m.joint_rms_deg,
            m.worst_joint_rms_deg,
            m.worst_joint,
            m.server_outcome,
            m.skillopt_outcome,
            m.diverged_at
                .map_or(String::new(), |k| format!(" (diverged row {k})")),
            m.server_end_z_m,
            m.skillopt_end_z_m,
            m.end_xy_distance_m,
        ));
    }
    let meet = ms.iter().filter(|m| m.meets_issue()).count();
    s.push_str(&format!(
        "\nMeets all three thresholds (trunk z RMS <= 0.02 m, joints RMS <= 2 deg, same outcome): {meet}/{}.\n",
        ms.len()
    ));
    s
}
