//! The oracle's own spread: SimSpark against SimSpark. Compares the traces of DIR (e.g. the
//! golden traces' commands replayed open loop on SimSpark with a small perturbation,
//! `simspark-record --replay tests/golden/simspark --replay-cmd-noise-rad-s E --out DIR`)
//! with the golden traces of the same names, by the metrics the golden test holds skillopt
//! to (torso z RMS, joints RMS, same outcome).
//! `cargo run --release -p skillopt-fidelity --example oracle_spread -- DIR [REFERENCE_DIR]`;
//! with `CSV=FILE` also appends one line per trace to FILE (header written when FILE is new):
//! `trace,cmd_noise_rad_s,seed,torso_z_rms_m,joints_rms_deg,up_z_rms,same_outcome,meets`,
//! noise and seed read from each replay's `replay_cmd_noise_rad_s` / `replay_seed` metadata.
use skillopt_fidelity::{
    Replay, StateRow, golden_dir, load_dir, load_trace, markdown_table, metrics,
};
use std::path::PathBuf;

fn states(t: &skillopt_simspark::trace::Trace) -> Vec<StateRow> {
    t.rows
        .iter()
        .map(|r| StateRow {
            time_s: r.time_s,
            torso_z_m: r.torso_pos_m[2],
            torso_up_z: r.torso_up_z,
            joint_deg: r.joint_deg.clone(),
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = PathBuf::from(args.get(1).expect("DIR of replayed traces"));
    let reference = args.get(2).map_or_else(golden_dir, PathBuf::from);
    let mut ms = Vec::new();
    for b in load_dir(&dir).unwrap() {
        let a = load_trace(&reference.join(format!("{}.csv", b.name))).unwrap();
        let r = Replay {
            name: b.name.clone(),
            robot_type: b.trace.robot_type,
            simspark: states(&a.trace),
            skillopt: states(&b.trace),
            diverged_at: None,
        };
        let m = metrics(&r);
        if let Ok(path) = std::env::var("CSV") {
            use std::io::Write;
            let new = !std::path::Path::new(&path).exists();
            let mut f = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(&path)
                .unwrap();
            if new {
                writeln!(
                    f,
                    "trace,cmd_noise_rad_s,seed,torso_z_rms_m,joints_rms_deg,up_z_rms,same_outcome,meets"
                )
                .unwrap();
            }
            let meta = |k: &str| b.trace.meta(k).unwrap_or("?").to_string();
            writeln!(
                f,
                "{},{},{},{:.4},{:.2},{:.3},{},{}",
                m.name,
                meta("replay_cmd_noise_rad_s"),
                meta("replay_seed"),
                m.torso_z_rms_m,
                m.joint_rms_deg,
                m.up_z_rms,
                m.same_outcome(),
                m.meets_issue()
            )
            .unwrap();
        }
        ms.push(m);
    }
    println!("(columns: the reference = \"SimSpark\", DIR = \"skillopt\")");
    print!("{}", markdown_table(&ms));
}
