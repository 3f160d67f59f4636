//! The vendored rapier's patches 5 and later against rapier's own computations, in one build:
//! `rapier3d::dynamics::set_skillopt_reference_paths(true)` selects the unpatched code paths
//! (vendor/rapier3d/VENDORED.md). Global to the process, so this file holds a single test.
//! Change 13 (the CRBA mass matrices) changes the rounding, so the bit-for-bit comparison runs
//! with it off (`set_skillopt_crba(false)`: the per-link sums of patches 1 and 6), and the CRBA
//! trajectories are compared with those to a tolerance.

use rapier3d::dynamics::{set_skillopt_crba, set_skillopt_reference_paths};
use skillopt_sim::bench::{Driver, Scenario, T1GetupDriver, bench_world};
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};
use skillopt_sim::{PhysicsSettings, World, WorldConfig};

/// State hash after every cycle of `cycles` cycles of a Nao scenario.
fn nao_hashes(scenario: Scenario, cycles: usize) -> Vec<u64> {
    nao_hashes_with(PhysicsSettings::default(), scenario, cycles)
}

/// [`nao_hashes`] with other physics.
fn nao_hashes_with(physics: PhysicsSettings, scenario: Scenario, cycles: usize) -> Vec<u64> {
    let mut w = World::new(&WorldConfig {
        physics,
        ..WorldConfig::default()
    })
    .unwrap();
    w.reset(scenario.start(), 7);
    let mut d = Driver::new(scenario, &w);
    let mut angles = w.perception().joint_deg.clone();
    (0..cycles)
        .map(|_| {
            let cmd = d.next(&angles);
            angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
            w.state_hash()
        })
        .collect()
}

/// A named run producing per-cycle state hashes.
type Run = (&'static str, fn() -> Vec<u64>);

fn t1_hashes(cycles: usize) -> Vec<u64> {
    let mut w = T1World::new(&T1Config::default()).unwrap();
    w.reset();
    let cmds = prepare_stand_commands();
    (0..cycles)
        .map(|_| {
            w.step(&cmds).unwrap();
            w.state_hash()
        })
        .collect()
}

/// The T1's get-up-back workload (`bench::T1GetupDriver`: contacts of the back, hands, feet
/// and hips changing, self-contacts), from its start.
fn t1_getup_hashes(cycles: usize) -> Vec<u64> {
    let mut w = T1World::new(&T1Config::default()).unwrap();
    let mut d = T1GetupDriver::start(&mut w).unwrap();
    (0..cycles)
        .map(|_| {
            w.step(d.next_commands()).unwrap();
            w.state_hash()
        })
        .collect()
}

/// The exact motor solve (change 12) with armature 0, as SimSpark's joints.
fn exact_motor_hashes(scenario: Scenario, cycles: usize) -> Vec<u64> {
    let physics = PhysicsSettings {
        exact_motors: true,
        joint_armature: 0.0,
        ..PhysicsSettings::default()
    };
    nao_hashes_with(physics, scenario, cycles)
}

/// Joint angles (deg) after `cycles` cycles of a Nao scenario, and of the T1 standing.
fn nao_angles(scenario: Scenario, cycles: usize) -> Vec<f64> {
    let mut w = bench_world().unwrap();
    w.reset(scenario.start(), 7);
    let mut d = Driver::new(scenario, &w);
    let mut angles = w.perception().joint_deg.clone();
    for _ in 0..cycles {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
    }
    w.true_joint_deg()
}

fn t1_angles(cycles: usize) -> Vec<f64> {
    let mut w = T1World::new(&T1Config::default()).unwrap();
    w.reset();
    let cmds = prepare_stand_commands();
    for _ in 0..cycles {
        w.step(&cmds).unwrap();
    }
    w.true_joint_rad().iter().map(|a| a.to_degrees()).collect()
}

/// Patch 5 (unit-Jacobian joint rows read one velocity instead of a dense dot; inactive limit
/// rows are skipped) adds or multiplies nothing differently, so trajectories must agree bit for
/// bit with rapier's dense rows, cycle by cycle: standing, the get-up-like motion (limits hit
/// and left, contacts changing), random commands, and the T1 (friction-loss rows) standing and
/// in its get-up-like loop. Patches 16 and 17 (the unit rows' and the contact rows' solves
/// batched) likewise. Change 12
/// (exact motors) takes its rows' DoFs from the unit row kind or, on rapier's dense rows, from
/// the Jacobian, and reads the same `M⁻¹Jᵀ`: the same trajectories on both paths too (and not
/// those of PGS motors: the switch does something).
#[test]
fn patched_joint_rows_give_the_same_trajectories_bit_for_bit() {
    set_skillopt_crba(false);
    let runs: [Run; 7] = [
        ("standing", || nao_hashes(Scenario::Standing, 100)),
        ("getup-back", || nao_hashes(Scenario::GetupBack, 150)),
        ("random", || nao_hashes(Scenario::Random, 150)),
        ("t1", || t1_hashes(60)),
        ("t1 getup-back", || t1_getup_hashes(120)),
        ("exact motors, getup-back", || {
            exact_motor_hashes(Scenario::GetupBack, 150)
        }),
        ("exact motors, random", || {
            exact_motor_hashes(Scenario::Random, 150)
        }),
    ];
    for (name, run) in runs {
        set_skillopt_reference_paths(false);
        let patched = run();
        set_skillopt_reference_paths(true);
        let reference = run();
        set_skillopt_reference_paths(false);
        let first_diff = patched.iter().zip(&reference).position(|(a, b)| a != b);
        assert_eq!(
            first_diff, None,
            "{name}: the patched and reference trajectories first differ after cycle {first_diff:?}"
        );
        // The hash must move (a frozen world would agree trivially).
        assert_ne!(
            patched.first(),
            patched.last(),
            "{name}: the state did not change"
        );
    }
    let pgs = nao_hashes_with(PhysicsSettings::rapier(), Scenario::GetupBack, 150);
    let exact = nao_hashes_with(
        PhysicsSettings {
            exact_motors: true,
            ..PhysicsSettings::rapier()
        },
        Scenario::GetupBack,
        150,
    );
    assert_ne!(
        pgs.last(),
        exact.last(),
        "exact motors changed nothing in getup-back"
    );

    // Change 13: the CRBA mass matrices against the per-link sums. Rounding differences only,
    // so the held stances stay together (a get-up amplifies them, as any change of summation
    // order would: docs/performance.md, session 3).
    type AngleRun = (&'static str, fn() -> Vec<f64>);
    let runs: [AngleRun; 2] = [
        ("standing", || nao_angles(Scenario::Standing, 250)),
        ("t1", || t1_angles(100)),
    ];
    for (name, run) in runs {
        set_skillopt_crba(false);
        let sums = run();
        set_skillopt_crba(true);
        let crba = run();
        let worst = sums
            .iter()
            .zip(&crba)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!("{name}: CRBA vs per-link sums, worst joint angle difference {worst:e} deg");
        assert!(
            worst < 0.01,
            "{name}: the CRBA trajectory drifted {worst} deg from the per-link sums'"
        );
    }
    set_skillopt_crba(true);
}
