//! The T1 golden traces' open-loop table (`tests/t1_golden.rs`'s figures) on a chosen T1
//! physics, to compare a physics switch without editing the test's default:
//!
//! `cargo run --release -p skillopt-fidelity --example t1_golden_table -- [diag] [rows=NAME]`
//!
//! `diag`: `T1Physics::contact_diag_approx` on (MuJoCo's `diagApprox` from `body_invweight0`
//! in the pyramid's regularisation, vendored rapier patch 30), `exact`: off; without either the
//! default physics. `rows=NAME`: also every 5th row of trace NAME, the torso's height on the
//! server and on skillopt.
use skillopt_fidelity::t1::{golden_dir, load_dir, markdown_table, metrics, replay};
use skillopt_sim::T1Config;

fn main() {
    let mut cfg = T1Config::default();
    let mut rows_of = None;
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "diag" => cfg.physics.contact_diag_approx = true,
            "exact" => cfg.physics.contact_diag_approx = false,
            other => match other.strip_prefix("rows=") {
                Some(name) => rows_of = Some(name.to_string()),
                None => panic!("unknown argument `{other}` (diag | exact | rows=NAME)"),
            },
        }
    }
    let traces = load_dir(&golden_dir()).expect("tests/golden/rcssservermj");
    let ms: Vec<_> = traces
        .iter()
        .map(|nt| metrics(&replay(nt, &cfg).expect("replay")))
        .collect();
    println!(
        "contact_diag_approx = {}\n{}",
        cfg.physics.contact_diag_approx,
        markdown_table(&ms)
    );
    for nt in traces
        .iter()
        .filter(|nt| Some(&nt.name) == rows_of.as_ref())
    {
        let r = replay(nt, &cfg).expect("replay");
        println!("{}: row, time, torso z server / skillopt (m)", nt.name);
        for (k, (a, b)) in r.server.iter().zip(&r.skillopt).enumerate().step_by(5) {
            println!(
                "{k:4} {:6.2} {:.3} / {:.3}",
                a.time_s, a.torso_pos_m[2], b.torso_pos_m[2]
            );
        }
    }
}
