//! The T1 on skillopt's sim beside rcssservermj's in-process reference:
//!
//!     cargo run -p skillopt-sim --example t1_trace -- stand [CYCLES]     # prepare stand: cycle, x, y, z
//!     cargo run -p skillopt-sim --example t1_trace -- squat              # squat vs tests/golden/rcssservermj/squat_inproc.csv
//!
//! The squat is agent.py's scripted motion (knee 0.6 + 0.4 sin(pi t), hip and ankle pitch
//! -knee/2, prepare gains), run without the action delay like rcsssmj driven in-process.

use skillopt_sim::t1::{PREPARE_STAND, T1_CYCLE_S};
use skillopt_sim::{MotorCommand, T1Config, T1World};

const GOLDEN: &str = include_str!("../../../tests/golden/rcssservermj/squat_inproc.csv");

fn squat(cycle: usize, w: &T1World) -> Vec<MotorCommand> {
    let t = cycle as f64 * T1_CYCLE_S;
    let k = 0.6 + 0.4 * (std::f64::consts::PI * t).sin();
    let mut c: Vec<MotorCommand> = PREPARE_STAND
        .iter()
        .map(|&(q, kp, kd)| MotorCommand::pd(q, kp, kd))
        .collect();
    for side in ["l", "r"] {
        let j = |n: &str| w.model().joint_index(&format!("{side}le{n}")).unwrap();
        c[j("1")].q_rad = -k / 2.0;
        c[j("4")].q_rad = k;
        c[j("5")].q_rad = -k / 2.0;
    }
    c
}

/// `T1_PGS` / `T1_SUBSTEPS` override the solver settings (experiments).
fn config(action_delay: bool) -> T1Config {
    let mut cfg = T1Config {
        action_delay,
        ..T1Config::default()
    };
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<usize>().ok());
    if let Some(p) = env("T1_PGS") {
        cfg.physics.pgs_iterations = p;
    }
    if let Some(s) = env("T1_SUBSTEPS") {
        cfg.physics.substeps = s;
    }
    if std::env::var("T1_NO_SELF").is_ok() {
        cfg.physics.self_contacts = false;
    }
    cfg
}

/// `T1_HZ` / `T1_ZETA`: the ground contacts' softness (experiments).
fn world(action_delay: bool) -> T1World {
    let mut w = T1World::new(&config(action_delay)).unwrap();
    let envf = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f32>().ok());
    let p = w.integration_parameters_mut();
    if let Some(hz) = envf("T1_HZ") {
        p.static_contact_softness.natural_frequency = hz;
        p.contact_softness.natural_frequency = hz;
    }
    if let Some(z) = envf("T1_ZETA") {
        p.static_contact_softness.damping_ratio = z;
        p.contact_softness.damping_ratio = z;
    }
    if let Some(e) = envf("T1_ERR") {
        p.normalized_allowed_linear_error = e;
    }
    w
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("squat");
    match what {
        "stand" => {
            let cycles: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(500);
            let mut w = world(true);
            let cmds: Vec<MotorCommand> = PREPARE_STAND
                .iter()
                .map(|&(q, kp, kd)| MotorCommand::pd(q, kp, kd))
                .collect();
            println!("cycle,x,y,z,up_z,left_foot_x,left_foot_z");
            for i in 1..=cycles {
                let p = w.step(&cmds).unwrap().clone();
                let (_, foot, _) = w
                    .body_poses()
                    .find(|(n, _, _)| *n == "left_foot_link")
                    .unwrap();
                println!(
                    "{i},{:.5},{:.5},{:.5},{:.4},{:.5},{:.5}",
                    p.torso_pos_m[0],
                    p.torso_pos_m[1],
                    p.torso_pos_m[2],
                    p.torso_up_z,
                    foot[0],
                    foot[2]
                );
            }
        }
        _ => {
            let mut w = world(false);
            let mut lines = GOLDEN.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let q0 = header.iter().position(|h| *h == "q_hj1").unwrap();
            let (mut se_z, mut se_q, mut n, mut nq) = (0.0, 0.0, 0usize, 0usize);
            let mut worst_q = (0.0f64, String::new());
            // The reference beams before its first step, which acts command 0.
            let mut cmds = squat(0, &w);
            let mut x0 = None;
            for (i, line) in lines.enumerate() {
                let cycle = i + 1;
                let v: Vec<f64> = line
                    .split(',')
                    .map(|s| s.parse().unwrap_or(f64::NAN))
                    .collect();
                let p = w.step(&cmds).unwrap().clone();
                let (gx, gz) = (v[2], v[4]);
                let x0 = *x0.get_or_insert(gx);
                let dz = p.torso_pos_m[2] - gz;
                se_z += dz * dz;
                n += 1;
                for j in 0..23 {
                    let d = (p.joint_rad[j] - v[q0 + j]).to_degrees();
                    se_q += d * d;
                    nq += 1;
                    if d.abs() > worst_q.0.abs() {
                        worst_q = (d, format!("{} at cycle {cycle}", header[q0 + j]));
                    }
                }
                if std::env::var("T1_DUMP").is_ok() && cycle <= 12 {
                    let d: Vec<String> = (0..23)
                        .map(|j| format!("{:+.1}", (p.joint_rad[j] - v[q0 + j]).to_degrees()))
                        .collect();
                    println!("cycle {cycle} joint diffs deg: {}", d.join(" "));
                }
                if cycle % 25 == 0 || cycle <= 3 {
                    let (_, f, fq) = w
                        .body_poses()
                        .find(|(n, _, _)| *n == "left_foot_link")
                        .unwrap();
                    let [qw, qx, qy, qz] = fq;
                    // World x of the foot's up axis: its forward tilt.
                    println!(
                        "    left foot at x {:+.4} z {:.4}, up axis x {:+.3}",
                        f[0],
                        f[2],
                        2.0 * (qx * qz + qw * qy)
                    );
                    let j = w.model().joint_index("lle4").unwrap();
                    println!(
                        "cycle {cycle:>3}: trunk z {:.4} (ref {gz:.4})  x {:+.4} (ref {:+.4})  knee {:.3} (ref {:.3}) rad",
                        p.torso_pos_m[2],
                        p.torso_pos_m[0],
                        gx - x0,
                        p.joint_rad[j],
                        v[q0 + j]
                    );
                }
                cmds = squat(cycle, &w);
            }
            println!(
                "{n} cycles: trunk height RMS {:.4} m, joints RMS {:.3} deg, worst joint {:.2} deg ({})",
                (se_z / n as f64).sqrt(),
                (se_q / nq as f64).sqrt(),
                worst_q.0,
                worst_q.1
            );
        }
    }
}
