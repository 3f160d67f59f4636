//! Speed of skillopt's T1 on a recorded RCSSServerMJ trace's commands: the same workload as
//! `scripts/t1_mj_trace_bench.py` on bare MuJoCo (rcsssmj's own model), for
//! `scripts/t1-bench-compare.sh`. Open loop from the trace's beam, every row's PD command,
//! the whole trace played `LOOPS` times from the same start (the state restored between
//! loops; only the steps are timed). One JSON line per run, then the median.
//!
//! `cargo run --release -p skillopt-fidelity --example t1_trace_bench -- [TRACE] [LOOPS] [RUNS]`
//! (default tests/golden/rcssservermj/getup_back.csv, 10 loops, 3 runs).
use std::time::Instant;

use skillopt_fidelity::t1::{golden_dir, load_trace};
use skillopt_sim::{MotorCommand, T1Config, T1World};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .filter(|s| !s.is_empty())
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| golden_dir().join("getup_back.csv"));
    let loops: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(10);
    let runs: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(3);
    let nt = load_trace(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let beam = nt.trace.beam().expect("a `# beam:` line");
    let mut w = T1World::new(&T1Config {
        action_delay: false,
        ..T1Config::default()
    })
    .expect("T1 world");
    // rcsssmj's world has a ball (at the centre spot, away from the robot): so has this one.
    w.add_ball();
    w.beam(-beam.0.abs(), beam.1, beam.2);
    let start = w.save_state();
    let n = w.num_joints();
    let rows: Vec<Vec<MotorCommand>> = nt
        .trace
        .rows
        .iter()
        .map(|r| r.cmd.iter().take(n).map(|c| c.to_motor()).collect())
        .collect();
    let mut rates = Vec::with_capacity(runs);
    for _ in 0..runs {
        let mut elapsed_s = 0.0;
        let mut z = 0.0;
        for _ in 0..loops {
            w.restore_state(&start);
            let t0 = Instant::now();
            for cmds in &rows {
                z = w.step(cmds).expect("step").torso_pos_m[2];
            }
            elapsed_s += t0.elapsed().as_secs_f64();
        }
        let cycles = rows.len() * loops;
        let rate = cycles as f64 / elapsed_s;
        rates.push(rate);
        println!(
            "{{\"trace\": \"{}\", \"cycles\": {cycles}, \"wall_s\": {elapsed_s:.4}, \"cycles_per_s\": {rate:.1}, \"end_torso_z_m\": {z:.4}}}",
            nt.name
        );
    }
    rates.sort_by(f64::total_cmp);
    println!(
        "{{\"skillopt\": true, \"trace\": \"{}\", \"runs\": {runs}, \"median_cycles_per_s\": {:.1}}}",
        nt.name,
        rates[runs / 2]
    );
}
