//! Exploration: skillopt put into SimSpark's state of row K, then SimSpark's commands open
//! loop to the trace's end; torso height / up-z every 10 rows against SimSpark's.
//! `cargo run --release -p skillopt-fidelity --example from_row -- TRACE K1,K2,...`
use skillopt_fidelity::{golden_dir, load_trace, one_step::state_of_rows, trace_world};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args[1].as_str();
    let ks: Vec<usize> = args[2].split(',').map(|s| s.parse().unwrap()).collect();
    let physics = skillopt_fidelity::physics_from_env();
    let nt = load_trace(&golden_dir().join(format!("{name}.csv"))).unwrap();
    let t = &nt.trace;
    for k in ks {
        let mut w = trace_world(&nt, physics).unwrap();
        w.set_state(&state_of_rows(&t.rows[k - 1], &t.rows[k]));
        print!("K={k}:");
        for j in k + 1..t.rows.len() {
            w.step(&t.rows[j].cmd_rad_s).unwrap();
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
