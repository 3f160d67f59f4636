//! Prints skillopt's foot boxes against SimSpark's per row (crates/fidelity/src/feet.rs):
//!
//!     cargo run --release -p skillopt-fidelity --example feet -- tests/golden/simspark/fcp_getup_back_t1.csv [FROM TO]

use skillopt_fidelity::feet::foot_geometry;
use skillopt_fidelity::load_trace;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let nt = load_trace(Path::new(&args[0])).expect("trace");
    let from: usize = args.get(1).map_or(0, |a| a.parse().expect("FROM"));
    let to: usize = args.get(2).map_or(usize::MAX, |a| a.parse().expect("TO"));
    let rows = foot_geometry(&nt).expect("feet");
    println!("row phase foot  dx_mm dy_mm dz_mm rot_deg  lowest_ours_mm lowest_simspark_mm  fz_n");
    for r in rows.iter().filter(|r| r.row >= from && r.row < to) {
        println!(
            "{:4} {:9} {} {:6.2} {:6.2} {:6.2} {:6.2}  {:7.2} {:7.2}  {:7.1}",
            r.row,
            r.phase,
            ["L", "R"][r.foot],
            r.center_err_m[0] * 1e3,
            r.center_err_m[1] * 1e3,
            r.center_err_m[2] * 1e3,
            r.rot_err_deg,
            r.lowest_z_m[0] * 1e3,
            r.lowest_z_m[1] * 1e3,
            r.simspark_fz_n
        );
    }
}
