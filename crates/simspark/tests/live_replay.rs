//! The oracle against itself (docs/fidelity.md): a golden trace's commands replayed open loop
//! on the real SimSpark reproduce the trace exactly, and one quantum of command noise (1e-4
//! rad/s, 0.0001 deg per step) is enough for FC Portugal's back get-up to fall instead.
//! Skipped with a message when rcssserver3d is not on PATH.

use skillopt_simspark::trace::{Trace, TraceRow};
use std::path::PathBuf;

mod common;
use common::recorder;

fn golden(name: &str) -> Trace {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/golden/simspark")
        .join(format!("{name}.csv"));
    Trace::parse_csv(
        &std::fs::read_to_string(&p).unwrap(),
        &p.display().to_string(),
    )
    .unwrap()
}

/// The trace's commands replayed on a fresh server with the given noise; None without one.
fn replay(t: &Trace, noise_rad_s: f64, seed: u64) -> Option<Vec<TraceRow>> {
    let (_srv, mut rec) = recorder(t.robot_type)?;
    rec.replay_commands(t, noise_rad_s, seed).unwrap();
    let n = rec.num_joints();
    Some(rec.finish(&vec![0.0; n]).unwrap())
}

fn torso_z_rms_m(a: &[TraceRow], b: &[TraceRow]) -> f64 {
    let n = a.len().min(b.len());
    let s: f64 = a[..n]
        .iter()
        .zip(&b[..n])
        .map(|(x, y)| (x.torso_pos_m[2] - y.torso_pos_m[2]).powi(2))
        .sum();
    (s / n as f64).sqrt()
}

#[test]
fn a_replayed_trace_is_the_trace_and_one_quantum_of_noise_fells_the_back_getup() {
    let t = golden("fcp_getup_back_t1");
    let Some(exact) = replay(&t, 0.0, 0) else {
        return;
    };
    assert_eq!(exact.len(), t.rows.len());
    // The CSV holds the state rounded (joints to 0.01 deg, the torso to 1e-5 m).
    for (a, b) in exact.iter().zip(&t.rows) {
        assert_eq!(
            a.cmd_rad_s, b.cmd_rad_s,
            "row {}: the command replayed",
            b.cycle
        );
        for (x, y) in a.joint_deg.iter().zip(&b.joint_deg) {
            assert!((x - y).abs() <= 0.0051, "row {}: joints {x} / {y}", b.cycle);
        }
        for (x, y) in a.torso_pos_m.iter().zip(&b.torso_pos_m) {
            assert!((x - y).abs() <= 6e-6, "row {}: torso {x} / {y}", b.cycle);
        }
    }
    assert!(t.rows.last().unwrap().is_up());
    let noisy = replay(&t, 1e-4, 1).unwrap();
    let z = torso_z_rms_m(&noisy, &t.rows);
    assert!(
        !noisy.last().unwrap().is_up() && z > 0.02,
        "one quantum of command noise: up {}, torso z RMS {z:.4} m (measured: fallen, 0.19 m)",
        noisy.last().unwrap().is_up()
    );
}
