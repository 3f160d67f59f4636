//! Exploration: skillopt put into SimSpark's state of row K of an FCP get-up trace (K in the
//! lying, still rows before the skill), then FCP's get-up procedure closed loop on skillopt.
//! `cargo run --release -p skillopt-fidelity --example closed_from_row -- TRACE K1,K2,...`
use skillopt_fidelity::{fcp_getup_of, limits_of, one_step::state_of_rows};
use skillopt_sim::{StartState, World, WorldConfig};
use skillopt_skills::Behavior;
use skillopt_skills::fcp::FcpGetUp;

fn main() {
    let (nt, ks) = skillopt_fidelity::trace_and_rows_from_args();
    let name = nt.name.as_str();
    let physics = skillopt_fidelity::physics_from_env();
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
        if let Some(v) = std::env::var("ALLOWED").ok().and_then(|v| v.parse().ok()) {
            w.integration_parameters_mut()
                .normalized_allowed_linear_error = v;
        }
        if let Some(v) = std::env::var("MAXCORR").ok().and_then(|v| v.parse().ok()) {
            w.integration_parameters_mut()
                .normalized_max_corrective_velocity = v;
        }
        w.set_state(&state_of_rows(&t.rows[k - 1], &t.rows[k]));
        let mut n = 0;
        let mut best = (0.0f64, 0.0f64);
        let skill_row = t
            .rows
            .iter()
            .position(|r| r.phase == "fcp_skill")
            .unwrap_or(0);
        let mut skill_start: Option<usize> = None;
        let rows = std::env::var("ROWS").is_ok();
        for _ in 0..2000 {
            let p = w.perception();
            if p.torso_pos_m[2] > best.0 {
                best = (p.torso_pos_m[2], p.torso_up_z);
            }
            let Some(cmd) = fcp.cycle(&skillopt_fidelity::fcp_observation(p)) else {
                break;
            };
            let cmd = cmd.to_vec();
            if skill_start.is_none() && cmd.iter().any(|c| c.abs() > 5.0) {
                skill_start = Some(n);
            }
            w.step(&cmd).unwrap();
            n += 1;
            if let (true, Some(s0)) = (rows, skill_start) {
                // Row of the trace at the same time into the skill.
                let r = skill_row + (n - 1 - s0);
                if let Some(tr) = t.rows.get(r) {
                    let p = w.perception();
                    let fb = w.foot_boxes_of(0);
                    let sf = tr.foot_pose;
                    println!(
                        "row {r}: z {:.3}/{:.3} up {:.2}/{:.2} gyro x {:+.0}/{:+.0} llj3 {:.1}/{:.1} llj5 {:.1}/{:.1} fz {:.0}/{:.0} llj2 {:.1}/{:.1} lfoot y {:.3}/{:.3} z {:.3}/{:.3}",
                        p.torso_pos_m[2],
                        tr.torso_pos_m[2],
                        p.torso_up_z,
                        tr.torso_up_z,
                        p.gyro_deg_s[0],
                        tr.gyro_deg_s[0],
                        p.joint_deg[7],
                        tr.joint_deg[7],
                        p.joint_deg[11],
                        tr.joint_deg[11],
                        p.foot_force[0].map_or(0.0, |f| f.force_n[2]),
                        tr.foot_force_n.first().map_or(0.0, |f| f[2]),
                        p.joint_deg[4],
                        tr.joint_deg[4],
                        fb[0].center_m[1],
                        sf.map_or(f64::NAN, |f| f[0].pos_m[1]),
                        fb[0].center_m[2],
                        sf.map_or(f64::NAN, |f| f[0].pos_m[2]),
                    );
                    if std::env::var("LEG").is_ok() {
                        for j in [2, 4, 6, 8, 10, 12] {
                            print!(" {:.1}/{:.1}", p.joint_deg[j], tr.joint_deg[j]);
                        }
                        println!();
                    }
                    if std::env::var("POSE").is_ok() {
                        let v = |a: [f64; 3]| format!("({:.3} {:.3} {:.3})", a[0], a[1], a[2]);
                        print!(" torso {} / {}", v(p.torso_pos_m), v(tr.torso_pos_m));
                        for s in 0..2 {
                            print!(
                                " foot{s} {} / {}",
                                v(fb[s].center_m),
                                sf.map_or("-".into(), |f| v(f[s].pos_m))
                            );
                        }
                        println!();
                    }
                    if std::env::var("SYM").is_ok() {
                        // Left minus right of each joint pair (skill ids 2..21 in L/R pairs):
                        // skillopt's, then the trace's.
                        for j in (2..p.joint_deg.len()).step_by(2) {
                            print!(
                                " {:.2}/{:.2}",
                                p.joint_deg[j] - p.joint_deg[j + 1],
                                tr.joint_deg[j] - tr.joint_deg[j + 1]
                            );
                        }
                        print!(" | cmd");
                        for j in (2..cmd.len()).step_by(2) {
                            print!(" {:.2}", cmd[j] - cmd[j + 1]);
                        }
                        println!();
                    }
                    if std::env::var("ASYM").is_ok() {
                        println!(
                            "  asym: torso y {:+.5} feet y sum {:+.5} feet x diff {:+.5} yaw {:+.3}",
                            p.torso_pos_m[1],
                            fb[0].center_m[1] + fb[1].center_m[1],
                            fb[0].center_m[0] - fb[1].center_m[0],
                            p.torso_yaw_deg
                        );
                    }
                    if std::env::var("POINTS").is_ok() {
                        for (name, at, d, f) in w.ground_contact_points_of(0) {
                            println!(
                                "    {name} ({:.4} {:.4} {:.4}) d {:.4} f {:.1}",
                                at[0], at[1], at[2], d, f
                            );
                        }
                    }
                    if std::env::var("CONTACTS").is_ok() {
                        for (name, f) in w.ground_contact_forces_of(0) {
                            print!("  {name} {:.0}", f[2]);
                        }
                        println!();
                    }
                }
            }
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
