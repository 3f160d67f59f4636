//! One trial on a running SimSpark (e.g. `../shared/simspark/agent.py serve --agent-port 3100
//! --monitor-port 3200`), the way `skillopt run --server` is meant to play it:
//!
//!     cargo run -p skillopt-simspark --example server_trial -- --agent 127.0.0.1:3100 \
//!         --monitor 127.0.0.1:3200 behaviors/thesis/original/GetUpBack.xml \
//!         --start behaviors/common/ZeroWalk.xml --prepare behaviors/common/FallBack.xml

use clap::Parser;
use skillopt_simspark::SessionConfig;
use skillopt_simspark::trial::{ServerTrial, run_trial_fresh_agent};
use skillopt_skills::{Behavior, PlayerOptions};
use std::path::PathBuf;

#[derive(Parser)]
struct Args {
    skill: PathBuf,
    #[arg(long, default_value = "127.0.0.1:3100")]
    agent: String,
    #[arg(long, default_value = "127.0.0.1:3200")]
    monitor: String,
    #[arg(long, default_value_t = 0)]
    robot_type: u8,
    #[arg(long)]
    start: Option<PathBuf>,
    #[arg(long)]
    prepare: Option<PathBuf>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[arg(long, default_value_t = 2.0)]
    wait_s: f64,
}

fn main() {
    let a = Args::parse();
    let load = |p: &PathBuf| {
        Behavior::load(p).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(2)
        })
    };
    let skill = load(&a.skill);
    let start = a.start.as_ref().map(load);
    let prepare = a.prepare.as_ref().map(load);
    let t = ServerTrial {
        skill: &skill,
        start: start.as_ref(),
        prepare: prepare.as_ref(),
        seed: a.seed,
        still_gyro_deg_s: 10.0,
        still_cycles: 10,
        settle_timeout_s: 3.0,
        run_timeout_s: 20.0,
        wait_after_s: a.wait_s,
        cpg_duration_s: None,
        ball_rel_m: None,
        stop_heading_deg: None,
        player: PlayerOptions::default(),
        noise: None,
    };
    let cfg = SessionConfig::new(&a.agent, Some(&a.monitor), a.robot_type);
    match run_trial_fresh_agent(cfg, &t) {
        Ok(r) => println!(
            "{{\"time\":{:.2},\"fall\":{},\"xdist\":{:.4},\"ydist\":{:.4},\"direction\":{:.2},\"torso_height_m\":{:.4},\"torso_up_z\":{:.4},\"up_time\":{}}}",
            r.data.time_s,
            r.data.fall,
            r.data.xdist_m,
            r.data.ydist_m,
            r.data.direction_deg,
            r.torso_height_m,
            r.torso_up_z,
            r.data
                .up_time_s
                .map_or("null".into(), |t| format!("{t:.2}"))
        ),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    }
}
