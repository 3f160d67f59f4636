//! Exploration: one-step errors of a trace, per row and per joint.
//! `cargo run --release -p skillopt-fidelity --example one_step -- TRACE [FROM TO]`
use skillopt_fidelity::{golden_dir, load_trace, one_step::one_step};
use skillopt_sim::PhysicsSettings;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args
        .get(1)
        .map(String::as_str)
        .unwrap_or("fcp_getup_back_t1");
    let from: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let to: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(100000);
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
    if std::env::var("EXACT").is_ok() {
        physics.exact_motors = true;
    }
    let envf = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f32>().ok());
    if let Some(v) = envf("ARM") {
        physics.joint_armature = v;
    }
    if let Some(v) = envf("ROOTD") {
        physics.root_damping = v;
    }
    if let Some(v) = envf("JD") {
        physics.joint_damping = v;
    }
    if let Some(v) = envf("PRED") {
        physics.prediction_distance_m = v;
    }
    if let Some(v) = envf("FRIC") {
        physics.friction = v;
    }
    if let Some(v) = envf("PGS") {
        physics.pgs_iterations = v as usize;
    }
    if let Some(v) = envf("SUB") {
        physics.substeps = v as usize;
    }
    if let Some(v) = envf("HZ") {
        physics.contact_hz = v;
    }
    if let Some(v) = envf("ZETA") {
        physics.contact_damping_ratio = v;
    }
    if let Some(v) = envf("STAB") {
        physics.stabilization_iterations = v as usize;
    }
    if std::env::var("FEVERY").is_ok() {
        physics.friction_every_iteration = true;
    }
    let nt = load_trace(&golden_dir().join(format!("{name}.csv"))).unwrap();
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
