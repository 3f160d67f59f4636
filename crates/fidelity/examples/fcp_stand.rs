//! FCP's controller holding every joint at 0 deg on a standing Nao, as
//! `../shared/simspark/agent.py stand` does (`skillopt_fidelity::fcp_stand`). On the real
//! SimSpark the robot is exactly still after 5 s (gyro 0, joints 0.00 deg); this prints
//! skillopt's figures for the physics of `physics_from_env` (see
//! `skillopt_fidelity::physics_from_env`; e.g. `ARM=0.005`, `RAPIER=1`, `COND=1 PGS=8`).
//! `TRACE=1` also prints the last 12 cycles' gyro and ground contact points (body initial,
//! signed distance, normal force).
//!
//! `cargo run --release -p skillopt-fidelity --example fcp_stand -- [SECONDS] [ROBOT_TYPE]`
use skillopt_fidelity::{fcp_stand, physics_from_env};

fn main() {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().map_or(5.0, |s| s.parse().expect("SECONDS"));
    let robot_type: u8 = args.next().map_or(0, |s| s.parse().expect("ROBOT_TYPE"));
    let trace = std::env::var_os("TRACE").is_some();
    let cycles = (seconds / skillopt_sim::CYCLE_S).round() as usize;
    let s = fcp_stand(physics_from_env(), robot_type, seconds, |k, w| {
        if trace && k + 12 >= cycles {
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
    })
    .expect("stand");
    println!(
        "type {robot_type}, {seconds} s: torso z {:.5} m, drift {:.2} mm, last second gyro RMS {:.2} deg/s, max |joint| {:.3} deg",
        s.torso_z_m, s.drift_mm, s.gyro_rms_deg_s, s.max_joint_deg
    );
}
