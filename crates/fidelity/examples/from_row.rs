//! Exploration: skillopt put into SimSpark's state of row K, then SimSpark's commands open
//! loop to the trace's end; torso height / up-z every 10 rows against SimSpark's.
//! `cargo run --release -p skillopt-fidelity --example from_row -- TRACE K1,K2,...`
use skillopt_fidelity::{one_step::state_of_rows, trace_world};

fn main() {
    let (nt, ks) = skillopt_fidelity::trace_and_rows_from_args();
    let _name = nt.name.as_str();
    let physics = skillopt_fidelity::physics_from_env();
    let t = &nt.trace;
    for k in ks {
        let mut w = trace_world(&nt, physics).unwrap();
        w.set_state(&state_of_rows(&t.rows[k - 1], &t.rows[k]));
        print!("K={k}:");
        for j in k + 1..t.rows.len() {
            w.step(&t.rows[j].cmd_rad_s).unwrap();
            if std::env::var("ROWS").is_ok() {
                // Row by row: torso z, hip roll (llj2), left foot y and z, left foot's FRP z,
                // skillopt / SimSpark.
                let (p, r) = (w.perception(), &t.rows[j]);
                let fb = w.foot_boxes_of(0);
                let sf = r.foot_pose.map(|f| f[0].pos_m);
                println!(
                    "  row {j}: z {:.3}/{:.3} up {:.3}/{:.3} llj2 {:.1}/{:.1} llj6 {:.1}/{:.1} lfoot y {:.3}/{:.3} z {:.4}/{:.4} fz {:.0}/{:.0} f {:?}",
                    p.torso_pos_m[2],
                    r.torso_pos_m[2],
                    p.torso_up_z,
                    r.torso_up_z,
                    p.joint_deg[4],
                    r.joint_deg[4],
                    p.joint_deg[12],
                    r.joint_deg[12],
                    fb[0].center_m[1],
                    sf.map_or(f64::NAN, |f| f[1]),
                    fb[0].center_m[2],
                    sf.map_or(f64::NAN, |f| f[2]),
                    p.foot_force[0].map_or(0.0, |f| f.force_n[2]),
                    r.foot_force_n.first().map_or(0.0, |f| f[2]),
                    p.foot_force[0].map(|f| f.force_n.map(|v| v.round())),
                );
                if std::env::var("CONTACTS").is_ok() {
                    for (name, f) in w.ground_contact_forces_of(0) {
                        print!("    {name} ({:.0} {:.0} {:.0})", f[0], f[1], f[2]);
                    }
                    println!();
                }
            }
            if (j - k) % 10 == 0 || j + 1 == t.rows.len() {
                let p = w.perception();
                print!(
                    " {j}:{:.2}/{:.2},{:.2}/{:.2}",
                    p.torso_pos_m[2], t.rows[j].torso_pos_m[2], p.torso_up_z, t.rows[j].torso_up_z
                );
            }
        }
        println!();
    }
}
