//! Exploration: one-step errors of a trace, per row and per joint.
//! `cargo run --release -p skillopt-fidelity --example one_step -- TRACE [FROM TO]`
use skillopt_fidelity::{one_step::one_step, physics_from_env};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args
        .get(1)
        .map(String::as_str)
        .unwrap_or("fcp_getup_back_t1");
    let from: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let to: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(100000);
    let physics = physics_from_env();
    let nt = skillopt_fidelity::golden_trace(name).unwrap();
    let os = one_step(&nt, physics, from.saturating_sub(1)..to).unwrap();
    let s = os.summary(from..to);
    println!(
        "{name} rows {from}..{to}: {} steps, joints RMS {:.3} deg, torso {:.2} mm, rot {:.3} deg",
        s.rows, s.joint_rms_deg, s.torso_rms_mm, s.torso_rot_rms_deg
    );
    print!("per joint:");
    for (n, v) in os.joint_names.iter().zip(&s.per_joint_rms_deg) {
        print!(" {n} {v:.2}");
    }
    println!();
    if std::env::var("ROWS").is_ok() {
        for st in &os.steps {
            let worst = st
                .joint_err_deg
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .unwrap();
            print!(
                "row {} {} torso dz {:+.1} mm rot {:.2} | worst {} {:+.2} (moved {:+.2}) |",
                st.row,
                st.phase,
                st.torso_err_m[2] * 1e3,
                st.torso_rot_err_deg,
                os.joint_names[worst.0],
                worst.1,
                st.joint_moved_deg[worst.0]
            );
            print!(
                " gyro x {:+.0}/{:+.0} fz {:.0},{:.0}/{:.0},{:.0} |",
                st.gyro_deg_s[0][0],
                st.gyro_deg_s[1][0],
                st.foot_fz_n[0][0],
                st.foot_fz_n[0][1],
                st.foot_fz_n[1][0],
                st.foot_fz_n[1][1]
            );
            for (j, e) in st.joint_err_deg.iter().enumerate() {
                if e.abs() > 0.5 {
                    print!(
                        " {}:{:+.1}/{:+.1}",
                        os.joint_names[j], e, st.joint_moved_deg[j]
                    );
                }
            }
            println!();
        }
    }
}
