//! `fidelity [--dir DIR] [--only a,b] [--armature X] [--gain X] [--friction X] [--substeps N]
//! [--pgs N] [--contact-hz X] [--contact-zeta X] [--joint-damping X] [--root-damping X]
//! [--slip M_S_PER_N] [--stab-iters N] [--friction-every-iteration BOOL] [--simspark-slip]
//! [--closed-loop SEEDS] [--json] [--per-joint] [--dump DIR] [--out DIR]`: the error table of skillopt against the golden traces
//! for one choice of physics knobs (defaults: skillopt's current physics). `--out DIR` also
//! writes table.md, table.json and per trace a PNG + SVG plot (SimSpark vs skillopt);
//! `--dump DIR` the replays as JSON.

use skillopt_fidelity::*;
use skillopt_sim::{NoiseConfig, PhysicsSettings};
use skillopt_skills::Behavior;

fn main() {
    if let Err(e) = run() {
        eprintln!("fidelity: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), String> {
    let mut ps = PhysicsSettings::default();
    let mut dir = golden_dir();
    let mut only: Option<Vec<String>> = None;
    let mut seeds = 0u64;
    let mut json = false;
    let mut per_joint = false;
    let mut dump: Option<String> = None;
    let mut out: Option<std::path::PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--per-joint" {
            per_joint = true;
            continue;
        }
        if a == "--simspark-slip" {
            ps = ps.with_simspark_slip();
            continue;
        }
        if a == "--json" {
            json = true;
            continue;
        }
        let v = args
            .next()
            .ok_or_else(|| format!("{a}: expected a value"))?;
        let f = || v.parse::<f32>().map_err(|e| format!("{a} {v}: {e}"));
        let u = || v.parse::<usize>().map_err(|e| format!("{a} {v}: {e}"));
        match a.as_str() {
            "--dir" => dir = v.clone().into(),
            "--only" => only = Some(v.split(',').map(String::from).collect()),
            "--armature" => ps.joint_armature = f()?,
            "--gain" => ps.motor_gain = f()?,
            "--friction" => ps.friction = f()?,
            "--substeps" => ps.substeps = u()?,
            "--pgs" => ps.pgs_iterations = u()?,
            "--contact-hz" => ps.contact_hz = f()?,
            "--contact-zeta" => ps.contact_damping_ratio = f()?,
            "--joint-damping" => ps.joint_damping = f()?,
            "--root-damping" => ps.root_damping = f()?,
            "--stab-iters" => ps.stabilization_iterations = u()?,
            "--slip" => ps.contact_slip_m_s_per_n = f()?,
            "--friction-every-iteration" => {
                ps.friction_every_iteration = v.parse().map_err(|e| format!("{a} {v}: {e}"))?
            }
            "--dump" => dump = Some(v.clone()),
            "--out" => out = Some(v.clone().into()),
            "--closed-loop" => seeds = u()? as u64,
            _ => return Err(format!("unknown option {a}")),
        }
    }
    let traces: Vec<NamedTrace> = load_dir(&dir)
        .map_err(|e| e.to_string())?
        .into_iter()
        .filter(|t| {
            only.as_ref()
                .is_none_or(|o| o.iter().any(|n| t.name.starts_with(n.as_str())))
        })
        .collect();
    eprintln!("physics: {ps:?}");
    let mut ms = Vec::new();
    for t in &traces {
        let r = replay(t, ps).map_err(|e| e.to_string())?;
        if let Some(d) = &dump {
            let path = format!("{d}/{}.json", t.name);
            std::fs::write(&path, serde_json::to_string(&r).map_err(|e| e.to_string())?)
                .map_err(|e| format!("{path}: {e}"))?;
        }
        if let Some(o) = &out {
            std::fs::create_dir_all(o).map_err(|e| format!("{}: {e}", o.display()))?;
            plot::write_plots(o, &r)?;
        }
        if per_joint {
            let pj = joint_rms_deg(&r);
            let names = &skillopt_sim::JOINT_NAMES_BY_ID[..pj.len()];
            let txt: Vec<String> = names
                .iter()
                .zip(&pj)
                .map(|(n, v)| format!("{n} {v:.1}"))
                .collect();
            eprintln!("{}: {}", t.name, txt.join(", "));
        }
        ms.push(metrics(&r));
    }
    if let Some(o) = &out {
        let md = o.join("table.md");
        std::fs::write(&md, markdown_table(&ms)).map_err(|e| format!("{}: {e}", md.display()))?;
        let js = o.join("table.json");
        std::fs::write(
            &js,
            serde_json::to_string_pretty(&ms).map_err(|e| e.to_string())?,
        )
        .map_err(|e| format!("{}: {e}", js.display()))?;
    }
    if json {
        println!("{}", serde_json::to_string(&ms).map_err(|e| e.to_string())?);
    } else {
        print!("{}", markdown_table(&ms));
    }
    if seeds > 0 {
        println!(
            "\n| FCP trace | SimSpark up_time (s) | skillopt noiseless: up, up_time | noisy seeds up | up_time within 0.06 s |\n|---|---|---|---|---|"
        );
        for t in &traces {
            let Some((ty, back, path)) = fcp_getup_of(&t.name) else {
                continue;
            };
            let Ok(b) = Behavior::load(&path) else {
                println!("| {} | skipped: {} absent | | | |", t.name, path.display());
                continue;
            };
            let ss = simspark_up_time_s(&t.trace);
            let c0 = closed_loop_fcp(ty, back, &b, ps, None, 0).map_err(|e| e.to_string())?;
            if let Some(o) = &out {
                let base = replay(t, ps).map_err(|e| e.to_string())?;
                let r = Replay {
                    name: format!("{}_closed_loop", t.name),
                    skillopt: c0.states.clone(),
                    diverged_at: None,
                    ..base
                };
                plot::write_plots(o, &r)?;
            }
            if let Some(d) = &dump {
                let path = format!("{d}/{}_closed.json", t.name);
                std::fs::write(
                    &path,
                    serde_json::to_string(&c0).map_err(|e| e.to_string())?,
                )
                .map_err(|e| format!("{path}: {e}"))?;
            }
            let (mut up, mut near) = (0, 0);
            for s in 1..=seeds {
                let c = closed_loop_fcp(ty, back, &b, ps, Some(NoiseConfig::default()), s)
                    .map_err(|e| e.to_string())?;
                up += c.up as usize;
                if let (Some(a), Some(b)) = (c.up_time_s, ss) {
                    near += ((a - b).abs() <= 0.06) as usize;
                }
            }
            println!(
                "| {} | {} | {} {} | {up}/{seeds} | {near}/{seeds} |",
                t.name,
                ss.map_or("-".into(), |v| format!("{v:.2}")),
                if c0.up { "up" } else { "fallen" },
                c0.up_time_s.map_or("-".into(), |v| format!("{v:.2}")),
            );
        }
    }
    Ok(())
}
