//! FCP's controller holding every joint at 0 deg on a standing Nao, as
//! `../shared/simspark/agent.py stand` does (targets 0, harmonized, tolerance 0.05 deg; the
//! joint angles rounded to 0.01 deg as SimSpark's HJ perceptor sends them), in-process with
//! the action delay. On the real SimSpark the robot is exactly still after 5 s (gyro 0, joints
//! 0.00 deg); this prints skillopt's figures for the physics of `physics_from_env` (see
//! `skillopt_fidelity::physics_from_env`; e.g. `ARM=0.005`, `RAPIER=1`).
//!
//! `cargo run --release -p skillopt-fidelity --example fcp_stand -- [SECONDS] [ROBOT_TYPE]`
use skillopt_fidelity::physics_from_env;
use skillopt_sim::{StartState, World, WorldConfig};
use skillopt_skills::fcp::{FcpController, sim_to_fcp};

fn main() {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().map_or(5.0, |s| s.parse().expect("SECONDS"));
    let robot_type: u8 = args.next().map_or(0, |s| s.parse().expect("ROBOT_TYPE"));
    let physics = physics_from_env();
    let cfg = WorldConfig {
        robot_type,
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).expect("world");
    w.reset(StartState::StandingZero, 0);
    let n = w.perception().joint_deg.len();
    let mut ctl = FcpController::new(n);
    let ids: Vec<usize> = (0..n).collect();
    let zeros = vec![0.0; n];
    let cycles = (seconds / skillopt_sim::CYCLE_S).round() as usize;
    let start = w.perception().torso_pos_m;
    let (mut gyro_sq, mut gyro_n, mut max_joint_deg) = (0.0, 0usize, 0.0f64);
    for k in 0..cycles {
        let sensed: Vec<f64> = w
            .perception()
            .joint_deg
            .iter()
            .map(|d| (d * 100.0).round() / 100.0)
            .collect();
        ctl.sense(&sensed);
        ctl.set_targets(&ids, &zeros, true, 0.05);
        let cmd = ctl.command().to_vec();
        w.step(&cmd).expect("step");
        if std::env::var_os("TRACE").is_some() && k + 12 >= cycles {
            let pts = w.ground_contact_points_of(0);
            let g = w.perception().gyro_deg_s;
            let s: Vec<String> = pts
                .iter()
                .map(|(b, _, d, f)| format!("{}{:+.2}mm/{:.0}N", &b[..1], d * 1e3, f))
                .collect();
            println!(
                "cycle {k}: gyro {:6.2} {:6.2} {:6.2} | {} pts: {}",
                g[0],
                g[1],
                g[2],
                pts.len(),
                s.join(" ")
            );
        }
        let p = w.perception();
        // The last second: is the robot still?
        if k + 50 >= cycles {
            gyro_sq += p.gyro_deg_s.iter().map(|g| g * g).sum::<f64>();
            gyro_n += 1;
            for (id, d) in p.joint_deg.iter().enumerate() {
                max_joint_deg = max_joint_deg.max(sim_to_fcp(id, *d).abs());
            }
        }
    }
    let p = w.perception();
    let drift_mm = ((p.torso_pos_m[0] - start[0]).hypot(p.torso_pos_m[1] - start[1])) * 1e3;
    println!(
        "type {robot_type}, {seconds} s: torso z {:.5} m, drift {drift_mm:.2} mm, last second gyro RMS {:.2} deg/s, max |joint| {max_joint_deg:.3} deg",
        p.torso_pos_m[2],
        (gyro_sq / gyro_n.max(1) as f64).sqrt()
    );
}
