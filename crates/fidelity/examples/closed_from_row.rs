//! Exploration: skillopt put into SimSpark's state of row K of an FCP get-up trace (K in the
//! lying, still rows before the skill), then FCP's get-up procedure closed loop on skillopt.
//! `cargo run --release -p skillopt-fidelity --example closed_from_row -- TRACE K1,K2,...`
use skillopt_fidelity::{fcp_getup_of, golden_dir, limits_of, load_trace, one_step::state_of_rows};
use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};
use skillopt_skills::Behavior;
use skillopt_skills::fcp::{FcpGetUp, GetUpObservation};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args[1].as_str();
    let ks: Vec<usize> = args[2].split(',').map(|s| s.parse().unwrap()).collect();
    let mut physics = PhysicsSettings::default();
    if std::env::var("SLIP").is_ok() {
        physics = physics.with_simspark_slip();
    }
    if std::env::var("DRAG").is_ok() {
        physics = physics.with_simspark_drag();
    }
    if std::env::var("STOPS").is_ok() {
        physics = physics.with_ode_stops();
    }
    if let Some(v) = std::env::var("PRED").ok().and_then(|v| v.parse().ok()) {
        physics.prediction_distance_m = v;
    }
    let nt = load_trace(&golden_dir().join(format!("{name}.csv"))).unwrap();
    let t = &nt.trace;
    let (ty, back, file) = fcp_getup_of(name).unwrap();
    let getup = Behavior::load(&file).unwrap();
    let limits = limits_of(ty).unwrap();
    for k in ks {
        let (b, f) = if back {
            (Some(&getup), None)
        } else {
            (None, Some(&getup))
        };
        let mut fcp = FcpGetUp::new(&limits, b, f).unwrap();
        let cfg = WorldConfig {
            robot_type: ty,
            action_delay: true,
            physics,
            ..WorldConfig::default()
        };
        let mut w = World::new(&cfg).unwrap();
        w.reset(StartState::StandingZero, 0);
        w.set_state(&state_of_rows(&t.rows[k - 1], &t.rows[k]));
        let mut n = 0;
        let mut best = (0.0f64, 0.0f64);
        for _ in 0..2000 {
            let p = w.perception();
            if p.torso_pos_m[2] > best.0 {
                best = (p.torso_pos_m[2], p.torso_up_z);
            }
            let obs = GetUpObservation {
                joint_deg: &p.joint_deg,
                gyro_deg_s: p.gyro_deg_s,
                accel_m_s2: p.accel_m_s2,
                torso_height_m: p.torso_pos_m[2],
                torso_up_z: p.torso_up_z,
            };
            let Some(cmd) = fcp.cycle(&obs) else { break };
            let cmd = cmd.to_vec();
            w.step(&cmd).unwrap();
            n += 1;
        }
        let o = fcp.outcome();
        println!(
            "K={k}: {n} cycles, outcome {:?}, highest torso {:.3} m (up-z {:.2})",
            o.map(|o| (o.up, o.up_time_s, o.skill_cycles)),
            best.0,
            best.1
        );
    }
}
