//! The whole fidelity report behind `skillopt fidelity`: every golden trace replayed open
//! loop, the FCP get-ups closed loop on noisy seeds, the tables, and (with an output
//! directory) table.md / table.json and per trace a PNG + SVG plot, SimSpark vs skillopt.

use crate::{
    ClosedLoop, FidelityError, Metrics, NamedTrace, Replay, closed_loop_fcp, fcp_getup_of,
    joint_rms_deg, load_dir, markdown_table, metrics, one_step::OneStepSummary, plot, replay,
    simspark_up_time_s,
};
use serde::Serialize;
use skillopt_sim::{NoiseConfig, PhysicsSettings};
use skillopt_skills::Behavior;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What to replay and where to write it.
#[derive(Debug, Clone)]
pub struct Options {
    /// The golden traces (`tests/golden/simspark`).
    pub dir: PathBuf,
    /// Only traces whose name starts with one of these.
    pub only: Option<Vec<String>>,
    /// The physics knobs (default: skillopt's physics).
    pub physics: PhysicsSettings,
    /// Noisy seeds per FCP get-up, closed loop (0: no closed-loop part).
    pub closed_loop_seeds: u64,
    /// Writes table.md, table.json and the plots here.
    pub out: Option<PathBuf>,
    /// Writes each replay as JSON here.
    pub dump: Option<PathBuf>,
    /// Logs the per-joint RMS of every trace.
    pub per_joint: bool,
}

/// One FCP get-up played closed loop on skillopt (noiseless run + noisy seeds).
#[derive(Debug, Clone, Serialize)]
pub struct ClosedLoopRow {
    pub trace: String,
    pub simspark_up_time_s: Option<f64>,
    /// `None`: the FCP slot file is absent (GPL-3.0, not in this repository).
    pub missing_file: Option<String>,
    pub noiseless_up: bool,
    pub noiseless_up_time_s: Option<f64>,
    pub seeds: u64,
    pub seeds_up: u64,
    /// Seeds whose up_time is within [`UP_TIME_TOLERANCE_S`] of SimSpark's.
    pub seeds_within_tolerance: u64,
    /// Seeds whose physics diverged: counted as fallen, the run goes on (a diverging trial
    /// fails, it does not end the measurement).
    pub seeds_diverged: u64,
    /// The real SimSpark under skillopt's noise (`tests/golden/simspark/oracle/noisy_getups.csv`):
    /// seeds up, seeds.
    pub simspark_noisy: Option<(u64, u64)>,
}

/// One row of `tests/golden/simspark/oracle/noisy_getups.csv`: an FCP get-up on the real SimSpark
/// with skillopt's noise on the agent's side (`skillopt run --server --agent-noise`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoisyOracle {
    pub trace: String,
    pub seeds: u64,
    pub seeds_up: u64,
    pub up_time_min_s: f64,
    pub up_time_max_s: f64,
}

/// The oracle's own closed-loop rates under skillopt's noise, from `dir/oracle/noisy_getups.csv`
/// (`#` lines are comments, then a header). A malformed line is an error naming it.
pub fn noisy_oracle(dir: &Path) -> Result<Vec<NoisyOracle>, FidelityError> {
    let path = dir.join("oracle").join("noisy_getups.csv");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| FidelityError::Io(format!("{}: {e}", path.display())))?;
    let bad = |line: usize, what: &str| {
        FidelityError::Skill(format!("{}:{line}: {what}", path.display()))
    };
    let mut out = Vec::new();
    let mut header = false;
    for (i, l) in text.lines().enumerate() {
        let l = l.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        if !header {
            if l != "trace,seeds,seeds_up,up_time_min_s,up_time_max_s" {
                return Err(bad(
                    i + 1,
                    "expected the header trace,seeds,seeds_up,up_time_min_s,up_time_max_s",
                ));
            }
            header = true;
            continue;
        }
        let f: Vec<&str> = l.split(',').collect();
        if f.len() != 5 {
            return Err(bad(i + 1, &format!("expected 5 fields, found {}", f.len())));
        }
        let int = |k: usize| {
            f[k].parse::<u64>()
                .map_err(|_| bad(i + 1, &format!("field {} `{}` is not a count", k + 1, f[k])))
        };
        let num = |k: usize| {
            f[k].parse::<f64>().map_err(|_| {
                bad(
                    i + 1,
                    &format!("field {} `{}` is not a number", k + 1, f[k]),
                )
            })
        };
        let row = NoisyOracle {
            trace: f[0].to_string(),
            seeds: int(1)?,
            seeds_up: int(2)?,
            up_time_min_s: num(3)?,
            up_time_max_s: num(4)?,
        };
        if row.seeds_up > row.seeds {
            return Err(bad(i + 1, "more seeds up than seeds"));
        }
        out.push(row);
    }
    Ok(out)
}

/// The up-time tolerance against SimSpark's, s.
pub const UP_TIME_TOLERANCE_S: f64 = 0.06;

/// The open-loop metrics of every trace and the closed-loop rows.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub open_loop: Vec<Metrics>,
    pub closed_loop: Vec<ClosedLoopRow>,
    /// One-step errors of every trace ([`crate::one_step`]): row k's state, one step with row
    /// k+1's command, compared with row k+1.
    pub one_step: Vec<OneStepSummary>,
    /// The feet's geometry against SimSpark's, for traces recorded with foot poses
    /// ([`crate::feet`]).
    pub feet: Vec<crate::feet::FeetSummary>,
    /// FC Portugal's controller holding 0 deg on a standing Nao of each type for 5 s
    /// ([`crate::fcp_stand`]; on the real SimSpark the robot is exactly still), with the closed
    /// loop only (`closed_loop_seeds > 0`).
    pub stand: Vec<StandRow>,
}

/// One robot type's [`crate::fcp_stand`] over 5 s (the last second's figures).
#[derive(Debug, Clone, Serialize)]
pub struct StandRow {
    pub robot_type: u8,
    pub gyro_rms_deg_s: f64,
    pub max_joint_deg: f64,
    pub torso_z_m: f64,
}

/// SimSpark's standing torso height of type 0 under FCP's controller
/// (`../shared/simspark/README.md`; its gyro is 0 and its joints 0.00 deg).
pub const SIMSPARK_STAND_TORSO_Z_M: f64 = 0.38387;

impl Report {
    /// Both tables as Markdown (the open-loop one with its summary line).
    pub fn markdown(&self) -> String {
        let mut s = markdown_table(&self.open_loop);
        if !self.one_step.is_empty() {
            s.push_str(&one_step_table(&self.one_step));
        }
        if !self.feet.is_empty() {
            s.push_str(&crate::feet::feet_table(&self.feet));
        }
        if !self.stand.is_empty() {
            s.push_str(&format!(
                "\n| FCP stand, 5 s (SimSpark: still, gyro 0, joints 0.00 deg; type 0 torso {SIMSPARK_STAND_TORSO_Z_M} m) | gyro RMS (deg/s) | max joint (deg) | torso z (m) |\n|---|---|---|---|\n"
            ));
            for r in &self.stand {
                s.push_str(&format!(
                    "| type {} | {:.2} | {:.3} | {:.5} |\n",
                    r.robot_type, r.gyro_rms_deg_s, r.max_joint_deg, r.torso_z_m
                ));
            }
        }
        if !self.closed_loop.is_empty() {
            s.push_str(
                "\n| FCP trace | SimSpark up_time (s) | skillopt noiseless: up, up_time | noisy seeds up | up_time within 0.06 s | real SimSpark, skillopt's noise |\n|---|---|---|---|---|---|\n",
            );
            for r in &self.closed_loop {
                let ss = r
                    .simspark_up_time_s
                    .map_or("-".into(), |v| format!("{v:.2}"));
                if let Some(m) = &r.missing_file {
                    s.push_str(&format!(
                        "| {} | {ss} | skipped: {m} absent | | |\n",
                        r.trace
                    ));
                    continue;
                }
                let diverged = if r.seeds_diverged > 0 {
                    format!(" ({} diverged)", r.seeds_diverged)
                } else {
                    String::new()
                };
                let oracle = r
                    .simspark_noisy
                    .map_or("-".into(), |(up, n)| format!("{up}/{n}"));
                s.push_str(&format!(
                    "| {} | {ss} | {} {} | {}/{}{diverged} | {}/{} | {oracle} |\n",
                    r.trace,
                    if r.noiseless_up { "up" } else { "fallen" },
                    r.noiseless_up_time_s
                        .map_or("-".into(), |v| format!("{v:.2}")),
                    r.seeds_up,
                    r.seeds,
                    r.seeds_within_tolerance,
                    r.seeds
                ));
            }
        }
        s
    }
}

/// The one-step table with a mean row.
pub fn one_step_table(rows: &[OneStepSummary]) -> String {
    let mut s = String::from(
        "\n| trace | one-step rows | joints RMS (deg) | worst joint (deg) | torso centre RMS (mm) | torso orientation RMS (deg) | gyro RMS (deg/s) |\n|---|---|---|---|---|---|---|\n",
    );
    let names = skillopt_sim::JOINT_NAMES_BY_ID;
    for r in rows {
        let (wj, wv) = r
            .per_joint_rms_deg
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(("-", 0.0), |(j, v)| {
                (names.get(j).copied().unwrap_or("?"), *v)
            });
        s.push_str(&format!(
            "| {} | {} | {:.3} | {wj} {wv:.2} | {:.2} | {:.3} | {:.1} |\n",
            r.name, r.rows, r.joint_rms_deg, r.torso_rms_mm, r.torso_rot_rms_deg, r.gyro_rms_deg_s
        ));
    }
    let n = rows.len().max(1) as f64;
    let mean = |f: fn(&OneStepSummary) -> f64| rows.iter().map(f).sum::<f64>() / n;
    s.push_str(&format!(
        "\nOne-step mean over {} traces: joints {:.3} deg, torso centre {:.2} mm, orientation {:.3} deg, gyro {:.1} deg/s.\n",
        rows.len(),
        mean(|r| r.joint_rms_deg),
        mean(|r| r.torso_rms_mm),
        mean(|r| r.torso_rot_rms_deg),
        mean(|r| r.gyro_rms_deg_s)
    ));
    s
}

fn write_file(path: &Path, text: &str) -> Result<(), FidelityError> {
    std::fs::write(path, text).map_err(|e| FidelityError::Io(format!("{}: {e}", path.display())))
}

fn json<T: Serialize>(v: &T) -> Result<String, FidelityError> {
    serde_json::to_string_pretty(v).map_err(|e| FidelityError::Io(e.to_string()))
}

/// Runs the report; progress and per-joint figures go to `log`.
pub fn run(opts: &Options, log: &mut dyn Write) -> Result<Report, FidelityError> {
    let traces: Vec<NamedTrace> = load_dir(&opts.dir)?
        .into_iter()
        .filter(|t| {
            opts.only
                .as_ref()
                .is_none_or(|o| o.iter().any(|n| t.name.starts_with(n.as_str())))
        })
        .collect();
    if traces.is_empty() {
        return Err(FidelityError::Io(format!(
            "{}: no golden trace (*.csv){}",
            opts.dir.display(),
            if opts.only.is_some() {
                " matches --only"
            } else {
                ""
            }
        )));
    }
    for d in [&opts.out, &opts.dump].into_iter().flatten() {
        std::fs::create_dir_all(d)
            .map_err(|e| FidelityError::Io(format!("{}: {e}", d.display())))?;
    }
    let _ = writeln!(log, "physics: {:?}", opts.physics);
    let mut open_loop = Vec::new();
    let mut one_step = Vec::new();
    let mut feet = Vec::new();
    let mut replays = Vec::new();
    for t in &traces {
        let r = replay(t, opts.physics)?;
        if let Some(d) = &opts.dump {
            write_file(&d.join(format!("{}.json", t.name)), &json(&r)?)?;
        }
        if let Some(o) = &opts.out {
            plot::write_plots(o, &r).map_err(FidelityError::Io)?;
        }
        if opts.per_joint {
            let pj = joint_rms_deg(&r);
            let names = &skillopt_sim::JOINT_NAMES_BY_ID[..pj.len()];
            let txt: Vec<String> = names
                .iter()
                .zip(&pj)
                .map(|(n, v)| format!("{n} {v:.1}"))
                .collect();
            let _ = writeln!(log, "{}: {}", t.name, txt.join(", "));
        }
        open_loop.push(metrics(&r));
        replays.push(r);
        one_step.push(
            crate::one_step::one_step(t, opts.physics, 0..usize::MAX)?.summary(0..usize::MAX),
        );
        feet.extend(crate::feet::summary(
            &t.name,
            &crate::feet::foot_geometry(t)?,
        ));
    }
    let mut closed_loop = Vec::new();
    if opts.closed_loop_seeds > 0 {
        // The oracle's own noisy rates, when the trace directory has them.
        let oracle = if opts.dir.join("oracle").join("noisy_getups.csv").is_file() {
            noisy_oracle(&opts.dir)?
        } else {
            Vec::new()
        };
        for (t, base) in traces.iter().zip(replays) {
            let Some((ty, back, path)) = fcp_getup_of(&t.name) else {
                continue;
            };
            let simspark_up_time_s = simspark_up_time_s(&t.trace);
            let Ok(b) = Behavior::load(&path) else {
                let _ = writeln!(log, "{}: skipped, {} is absent", t.name, path.display());
                closed_loop.push(ClosedLoopRow {
                    trace: t.name.clone(),
                    simspark_up_time_s,
                    missing_file: Some(path.display().to_string()),
                    noiseless_up: false,
                    noiseless_up_time_s: None,
                    seeds: 0,
                    seeds_up: 0,
                    seeds_within_tolerance: 0,
                    seeds_diverged: 0,
                    simspark_noisy: None,
                });
                continue;
            };
            let c0 = closed_loop_fcp(ty, back, &b, opts.physics, None, 0)?;
            if let Some(o) = &opts.out {
                let r = Replay {
                    name: format!("{}_closed_loop", t.name),
                    skillopt: c0.states.clone(),
                    diverged_at: None,
                    ..base
                };
                plot::write_plots(o, &r).map_err(FidelityError::Io)?;
            }
            if let Some(d) = &opts.dump {
                write_file(&d.join(format!("{}_closed.json", t.name)), &json(&c0)?)?;
            }
            let (mut up, mut near, mut diverged) = (0, 0, 0);
            for s in 1..=opts.closed_loop_seeds {
                let c: ClosedLoop = match closed_loop_fcp(
                    ty,
                    back,
                    &b,
                    opts.physics,
                    Some(NoiseConfig::default()),
                    s,
                ) {
                    Ok(c) => c,
                    Err(e @ FidelityError::Sim { .. }) => {
                        let _ = writeln!(log, "{}: seed {s}: {e}", t.name);
                        diverged += 1;
                        continue;
                    }
                    Err(e) => return Err(e),
                };
                up += c.up as u64;
                if let (Some(a), Some(b)) = (c.up_time_s, simspark_up_time_s) {
                    near += ((a - b).abs() <= UP_TIME_TOLERANCE_S) as u64;
                }
            }
            let _ = writeln!(
                log,
                "{}: closed loop {up}/{} up",
                t.name, opts.closed_loop_seeds
            );
            closed_loop.push(ClosedLoopRow {
                trace: t.name.clone(),
                simspark_up_time_s,
                missing_file: None,
                noiseless_up: c0.up,
                noiseless_up_time_s: c0.up_time_s,
                seeds: opts.closed_loop_seeds,
                seeds_up: up,
                seeds_within_tolerance: near,
                seeds_diverged: diverged,
                simspark_noisy: oracle
                    .iter()
                    .find(|o| o.trace == t.name)
                    .map(|o| (o.seeds_up, o.seeds)),
            });
        }
    }
    let mut stand = Vec::new();
    if opts.closed_loop_seeds > 0 {
        for robot_type in 0..5u8 {
            let f = crate::fcp_stand(opts.physics, robot_type, 5.0, |_, _| {}).map_err(|err| {
                FidelityError::Sim {
                    trace: format!("FCP stand, type {robot_type}"),
                    err,
                }
            })?;
            let _ = writeln!(
                log,
                "FCP stand type {robot_type}: gyro RMS {:.2} deg/s, max joint {:.3} deg",
                f.gyro_rms_deg_s, f.max_joint_deg
            );
            stand.push(StandRow {
                robot_type,
                gyro_rms_deg_s: f.gyro_rms_deg_s,
                max_joint_deg: f.max_joint_deg,
                torso_z_m: f.torso_z_m,
            });
        }
    }
    let report = Report {
        open_loop,
        closed_loop,
        one_step,
        feet,
        stand,
    };
    if let Some(o) = &opts.out {
        write_file(&o.join("table.md"), &report.markdown())?;
        write_file(&o.join("table.json"), &json(&report)?)?;
    }
    Ok(report)
}

#[cfg(test)]
mod noisy_oracle_tests {
    use super::*;

    #[test]
    fn the_committed_oracle_rates_cover_the_six_fcp_get_ups() {
        let rows = noisy_oracle(&crate::golden_dir()).expect("oracle/noisy_getups.csv");
        let names: Vec<&str> = rows.iter().map(|r| r.trace.as_str()).collect();
        for t in 1..=3 {
            for side in ["back", "front"] {
                let name = format!("fcp_getup_{side}_t{t}");
                assert!(names.contains(&name.as_str()), "{name} missing: {names:?}");
            }
        }
        for r in &rows {
            assert!(r.seeds >= 20 && r.up_time_min_s <= r.up_time_max_s, "{r:?}");
        }
    }

    #[test]
    fn a_malformed_oracle_line_is_named() {
        let dir = std::env::temp_dir().join(format!("skillopt-oracle-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("oracle")).unwrap();
        std::fs::write(
            dir.join("oracle").join("noisy_getups.csv"),
            "# c\ntrace,seeds,seeds_up,up_time_min_s,up_time_max_s\nfcp_getup_back_t1,20,x,0.8,0.9\n",
        )
        .unwrap();
        let e = noisy_oracle(&dir).unwrap_err().to_string();
        std::fs::remove_dir_all(&dir).ok();
        assert!(
            e.contains("noisy_getups.csv:3") && e.contains("`x` is not a count"),
            "{e}"
        );
    }
}
