//! Exploration: skillopt put into SimSpark's state of row K, one step with row K+1's
//! command; prints the ground contact force per body, the torso's angular velocity and the
//! gyro against SimSpark's, for each K.
//! `cargo run --release -p skillopt-fidelity --example step_contacts -- TRACE K1,K2,...`
use skillopt_fidelity::{one_step::state_of_rows, trace_world};

fn main() {
    let (nt, ks) = skillopt_fidelity::trace_and_rows_from_args();
    let physics = skillopt_fidelity::physics_from_env();
    let t = &nt.trace;
    for k in ks {
        let mut w = trace_world(&nt, physics).unwrap();
        if std::env::var("TWO").is_ok() {
            // One step earlier: skillopt's own state of row k, not SimSpark's.
            w.set_state(&state_of_rows(&t.rows[k - 2], &t.rows[k - 1]));
            w.step(&t.rows[k].cmd_rad_s).unwrap();
        } else {
            let mut st = state_of_rows(&t.rows[k - 1], &t.rows[k]);
            // DZ: the state's torso moved by this (m), e.g. to press the contacts in.
            if let Some(dz) = std::env::var("DZ").ok().and_then(|v| v.parse::<f64>().ok()) {
                st.torso_pos_m[2] += dz;
            }
            // VZ: added to the torso's vertical velocity (m/s).
            if let Some(vz) = std::env::var("VZ").ok().and_then(|v| v.parse::<f64>().ok()) {
                st.torso_linvel_m_s[2] += vz;
            }
            w.set_state(&st);
        }
        w.step(&t.rows[k + 1].cmd_rad_s).unwrap();
        let p = w.perception().clone();
        let r = &t.rows[k + 1];
        println!(
            "row {}: gyro {:+.0} {:+.0} {:+.0} / SimSpark {:+.0} {:+.0} {:+.0}; up {:.3}/{:.3} z {:.3}/{:.3}",
            k + 1,
            p.gyro_deg_s[0],
            p.gyro_deg_s[1],
            p.gyro_deg_s[2],
            r.gyro_deg_s[0],
            r.gyro_deg_s[1],
            r.gyro_deg_s[2],
            p.torso_up_z,
            r.torso_up_z,
            p.torso_pos_m[2],
            r.torso_pos_m[2]
        );
        print!("  contacts (N):");
        for (name, f) in w.ground_contact_forces_of(0) {
            if f.iter().any(|v| v.abs() > 0.5) {
                print!(" {name} ({:.0},{:.0},{:.0})", f[0], f[1], f[2]);
            }
        }
        println!();
        if std::env::var("POINTS").is_ok() {
            for (name, pt, d, f) in w.ground_contact_points_of(0) {
                println!(
                    "    {name} at ({:.3},{:.3},{:.4}) dist {:+.4} m force {f:.1} N",
                    pt[0], pt[1], pt[2], d
                );
            }
        }
    }
}
