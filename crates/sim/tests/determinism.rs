//! Same seed, same bits: in one process, across a reset, and in a second process.

use skillopt_sim::{NoiseConfig, StartState, World, WorldConfig};

fn run(seed: u64, noise: bool) -> Vec<u64> {
    let cfg = WorldConfig {
        noise: noise.then(NoiseConfig::default),
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    trace(&mut w, seed)
}

/// 500 cycles of a fixed, joint-dependent sine command after a beam; a hash per cycle.
fn trace(w: &mut World, seed: u64) -> Vec<u64> {
    w.reset(StartState::StandingZero, seed);
    w.beam(-1.0, 0.5, 30.0);
    let n = w.num_joints();
    let mut cmd = vec![0.0; n];
    let mut hashes = Vec::with_capacity(500);
    for k in 0..500 {
        for (j, c) in cmd.iter_mut().enumerate() {
            *c = 2.0 * ((k as f64) * 0.05 + j as f64).sin();
        }
        w.step(&cmd).unwrap();
        hashes.push(w.state_hash());
    }
    hashes
}

#[test]
fn same_seed_same_hashes_also_after_reset() {
    let a = run(42, true);
    let b = run(42, true);
    assert_eq!(a, b);
    // The same world, reset from its snapshot after another run, repeats the run bit for bit.
    let cfg = WorldConfig {
        noise: Some(NoiseConfig::default()),
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    let _ = trace(&mut w, 7);
    assert_eq!(trace(&mut w, 42), a);
}

#[test]
fn different_seeds_differ_with_noise_and_not_without() {
    assert_ne!(run(1, true), run(2, true));
    assert_eq!(run(1, false), run(2, false));
}

/// Child half of the two-process test: prints the hashes when asked to.
#[test]
#[ignore = "run by same_hashes_in_a_second_process"]
fn hash_child() {
    if let Ok(path) = std::env::var("SKILLOPT_SIM_HASH_OUT") {
        let text: Vec<String> = run(42, true).iter().map(|h| h.to_string()).collect();
        std::fs::write(path, text.join("\n")).unwrap();
    }
}

#[test]
fn same_hashes_in_a_second_process() {
    let out = std::env::temp_dir().join(format!("skillopt-sim-hashes-{}.txt", std::process::id()));
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "hash_child", "--ignored", "--test-threads", "1"])
        .env("SKILLOPT_SIM_HASH_OUT", &out)
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_file(&out);
    let child: Vec<u64> = text.lines().map(|l| l.parse().unwrap()).collect();
    assert_eq!(child, run(42, true));
}

/// A saved state restored later (into the same world after other work, or into a second
/// world) continues bit for bit: the trial runner's prepared-state cache relies on it.
#[test]
fn restored_state_continues_bit_for_bit() {
    let cfg = WorldConfig {
        noise: Some(NoiseConfig::default()),
        ..WorldConfig::default()
    };
    let cmd_at = |k: usize, n: usize| -> Vec<f64> {
        (0..n)
            .map(|j| 2.0 * ((k as f64) * 0.05 + j as f64).sin())
            .collect()
    };
    let mut a = World::new(&cfg).unwrap();
    a.reset(StartState::LyingBack, 7);
    let n = a.num_joints();
    for k in 0..100 {
        a.step(&cmd_at(k, n)).unwrap();
    }
    let saved = a.save_state();
    let mut straight = Vec::new();
    for k in 100..300 {
        a.step(&cmd_at(k, n)).unwrap();
        straight.push((a.state_hash(), a.perception().clone()));
    }

    // The same world after unrelated work, and a second world that never ran these cycles.
    a.reset(StartState::StandingZero, 99);
    for k in 0..50 {
        a.step(&cmd_at(k + 17, n)).unwrap();
    }
    let mut b = World::new(&cfg).unwrap();
    for w in [&mut a, &mut b] {
        w.restore_state(&saved);
        for (i, k) in (100..300).enumerate() {
            w.step(&cmd_at(k, n)).unwrap();
            assert_eq!(w.state_hash(), straight[i].0, "cycle {k}");
            assert_eq!(w.perception(), &straight[i].1, "cycle {k}");
        }
    }
}
