//! The vendored rapier's exact motor solve (vendor/rapier3d/VENDORED.md, change 12): the boxed
//! LCP solver against a brute-force enumeration and against the LCP conditions on the Nao's own
//! inverse mass matrix, and what it changes physically (`PhysicsSettings::exact_motors`).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::dynamics::BoxedLcp;
use rapier3d::na::DMatrix;
use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};

/// The worst violation of the boxed-LCP conditions by `lambda` (`r = b - K λ`; a free row has
/// `r = 0`, a row at its upper bound `r >= 0`, at its lower bound `r <= 0`, every row within its
/// bounds), in the units of `r` and `λ`.
fn violation(k: &[f64], b: &[f64], lo: &[f64], hi: &[f64], lambda: &[f64]) -> f64 {
    let n = b.len();
    let mut worst = 0.0f64;
    for i in 0..n {
        let r: f64 = b[i] - (0..n).map(|j| k[i * n + j] * lambda[j]).sum::<f64>();
        let l = lambda[i];
        worst = worst.max(lo[i] - l).max(l - hi[i]);
        let at_lo = (l - lo[i]).abs() <= 1e-12 * (1.0 + lo[i].abs());
        let at_hi = (l - hi[i]).abs() <= 1e-12 * (1.0 + hi[i].abs());
        let v = if at_lo && at_hi {
            0.0
        } else if at_lo {
            r.max(0.0)
        } else if at_hi {
            (-r).max(0.0)
        } else {
            r.abs()
        };
        worst = worst.max(v);
    }
    worst
}

/// A random symmetric positive definite matrix with condition number up to ~1e`decades`.
fn random_spd(rng: &mut ChaCha8Rng, n: usize, decades: f64) -> Vec<f64> {
    let g = DMatrix::<f64>::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
    let d = DMatrix::<f64>::from_diagonal(&rapier3d::na::DVector::from_fn(n, |_, _| {
        10f64.powf(rng.random_range(0.0..decades))
    }));
    let q = g.qr().q();
    let m = &q * d * q.transpose();
    m.iter().copied().collect::<Vec<_>>() // column-major of a symmetric matrix = row-major
}

fn load(lcp: &mut BoxedLcp, k: &[f64], b: &[f64], lo: &[f64], hi: &[f64]) {
    lcp.resize(b.len());
    lcp.k.copy_from_slice(k);
    lcp.b.copy_from_slice(b);
    lcp.lo.copy_from_slice(lo);
    lcp.hi.copy_from_slice(hi);
    lcp.k_changed();
}

/// Every one of the 3^n assignments (free / at lower / at upper bound) solved directly; the one
/// that meets the conditions is the LCP's solution (unique for a positive definite `K`).
fn brute_force(k: &[f64], b: &[f64], lo: &[f64], hi: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut best: Option<(f64, Vec<f64>)> = None;
    for code in 0..3usize.pow(n as u32) {
        let mut s = code;
        let state: Vec<usize> = (0..n)
            .map(|_| {
                let v = s % 3;
                s /= 3;
                v
            })
            .collect();
        let mut lambda = vec![0.0; n];
        for i in 0..n {
            lambda[i] = match state[i] {
                1 => lo[i],
                2 => hi[i],
                _ => 0.0,
            };
        }
        let free: Vec<usize> = (0..n).filter(|&i| state[i] == 0).collect();
        if !free.is_empty() {
            let kff = DMatrix::from_fn(free.len(), free.len(), |a, c| k[free[a] * n + free[c]]);
            let rhs = rapier3d::na::DVector::from_fn(free.len(), |a, _| {
                let i = free[a];
                b[i] - (0..n)
                    .filter(|&j| state[j] != 0)
                    .map(|j| k[i * n + j] * lambda[j])
                    .sum::<f64>()
            });
            let Some(x) = kff.lu().solve(&rhs) else {
                continue;
            };
            for (a, &i) in free.iter().enumerate() {
                lambda[i] = x[a];
            }
        }
        let v = violation(k, b, lo, hi, &lambda);
        if best.as_ref().is_none_or(|(bv, _)| v < *bv) {
            best = Some((v, lambda));
        }
    }
    let (v, lambda) = best.unwrap();
    assert!(
        v < 1e-9,
        "brute force found no solution (best violation {v:e})"
    );
    lambda
}

#[test]
fn boxed_lcp_matches_brute_force_on_small_random_problems() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut lcp = BoxedLcp::default();
    let mut saturated = 0;
    for case in 0..300 {
        let n = 1 + case % 7;
        let k = random_spd(&mut rng, n, 6.0);
        let b: Vec<f64> = (0..n).map(|_| rng.random_range(-3.0..3.0)).collect();
        let hi: Vec<f64> = (0..n)
            .map(|i| {
                if (case + i) % 11 == 0 {
                    0.0 // a motor with no force: the row is fixed at 0
                } else {
                    rng.random_range(0.0..0.5)
                }
            })
            .collect();
        let lo: Vec<f64> = hi.iter().map(|h| -h).collect();
        let reference = brute_force(&k, &b, &lo, &hi);
        load(&mut lcp, &k, &b, &lo, &hi);
        assert!(lcp.solve(), "case {case}: not converged");
        for i in 0..n {
            assert!(
                (lcp.lambda[i] - reference[i]).abs() < 1e-9 * (1.0 + reference[i].abs()),
                "case {case}, row {i}: {} vs brute force {}",
                lcp.lambda[i],
                reference[i]
            );
            if (reference[i].abs() - hi[i]).abs() < 1e-12 && hi[i] > 0.0 {
                saturated += 1;
            }
        }
    }
    // The cases exercise both kinds of rows.
    assert!(saturated > 100, "only {saturated} saturated rows");
}

/// The Nao's hinge block of `M⁻¹` (the constraint rows' inverse mass, with armature 0 as in
/// SimSpark) on states reached by random commands: the solve meets the conditions to 1e-6, with
/// SimSpark-like targets (up to 6.14 rad/s) and bounds (10 N m x 20 ms), and warm-started
/// solves (the states kept from the previous solve) give the same solution.
#[test]
fn boxed_lcp_meets_the_conditions_on_the_nao_inverse_mass() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let physics = PhysicsSettings {
        joint_armature: 0.0,
        exact_motors: true,
        ..PhysicsSettings::rapier()
    };
    let mut world = World::new(&WorldConfig {
        physics,
        ..WorldConfig::default()
    })
    .unwrap();
    world.reset(StartState::LyingBack, 3);
    let nj = world.num_joints();
    let mut lcp = BoxedLcp::default();
    let mut checked = 0;
    let mut saturated = 0;
    for cycle in 0..60 {
        let cmds: Vec<f64> = (0..nj).map(|_| rng.random_range(-6.0..6.0)).collect();
        world.step(&cmds).unwrap();
        if cycle % 6 != 5 {
            continue;
        }
        let mb = world.multibody();
        let n = mb.ndofs();
        let m = mb.augmented_mass_matrix().map(|x| x as f64);
        let minv = m.try_inverse().expect("invertible mass matrix");
        // The hinge DoFs (the first 6 are the free root).
        let dofs: Vec<usize> = (6..n).collect();
        let nm = dofs.len();
        let mut k = vec![0.0; nm * nm];
        for (i, &di) in dofs.iter().enumerate() {
            for (j, &dj) in dofs.iter().enumerate() {
                k[i * nm + j] = minv[(di, dj)];
            }
            k[i * nm + i] += 1e-6 * minv[(di, di)]; // the motor's CFM
        }
        for _ in 0..5 {
            // Velocity errors that need impulses around the bound (0.2 N m s) on about half
            // the rows: b_i = K_ii x an impulse of up to 0.5 N m s.
            let b: Vec<f64> = (0..nm)
                .map(|i| k[i * nm + i] * rng.random_range(-0.5..0.5))
                .collect();
            let hi = vec![10.0 * 0.02; nm];
            let lo = vec![-10.0 * 0.02; nm];
            load(&mut lcp, &k, &b, &lo, &hi);
            assert!(lcp.solve(), "cycle {cycle}: not converged");
            let v = violation(&k, &b, &lo, &hi, &lcp.lambda);
            assert!(v < 1e-6, "cycle {cycle}: violation {v:e}");
            let cold = lcp.lambda.clone();
            saturated += cold.iter().filter(|l| l.abs() >= 0.2 - 1e-12).count();
            // Warm start: same problem again from the kept states.
            lcp.b.copy_from_slice(&b);
            assert!(lcp.solve());
            for (a, c) in lcp.lambda.iter().zip(&cold) {
                assert!((a - c).abs() < 1e-9, "warm {a} vs cold {c}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 50);
    assert!(saturated > 50, "only {saturated} saturated rows");
}

/// Holding the zero pose with SimSpark's armature-free joints: with rapier's PGS the stand
/// creeps and falls within 4 s (crates/sim/README.md); with the motors solved exactly it holds
/// for 10 s at SimSpark's height.
#[test]
fn armature_free_stand_holds_10_s_with_exact_motors() {
    for exact_motors in [true, false] {
        let physics = PhysicsSettings {
            joint_armature: 0.0,
            exact_motors,
            ..PhysicsSettings::rapier()
        };
        let mut w = World::new(&WorldConfig {
            physics,
            ..WorldConfig::default()
        })
        .unwrap();
        w.reset(StartState::StandingZero, 0);
        let hold = vec![0.0; w.num_joints()];
        let mut min_up = 1.0f64;
        for _ in 0..500 {
            let p = w.step(&hold).unwrap();
            min_up = min_up.min(p.torso_up_z);
        }
        let z = w.perception().torso_pos_m[2];
        eprintln!("exact {exact_motors}: min up_z {min_up:.4}, z after 10 s {z:.4} m");
        if exact_motors {
            assert!(min_up > 0.98, "exact motors: tipped, up_z {min_up}");
            assert!((z - 0.385).abs() < 0.01, "exact motors: torso at {z} m");
        } else {
            assert!(
                min_up < 0.9,
                "PGS, armature 0: expected to fall, min up_z {min_up}"
            );
        }
    }
}
