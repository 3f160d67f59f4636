//! The vendored rapier's composite-rigid-body (CRBA) assembly of the multibody mass matrices
//! (vendor/rapier3d/VENDORED.md, patch 13) against the per-link sums over support pairs it
//! replaces (patches 1 and 6, bit-identical to rapier's own `quadform`s), on the same states:
//! random multibody trees (free root, revolute joints, random parents, axes, masses and
//! velocities) reached by stepping, the Nao in random motion, and the T1 standing.
//!
//! rapier3d is built in f32, so "the same matrix" means equal to f32 rounding of sums in
//! another order (relative to the matrix's largest entry), not the 1e-10 an f64 build allows.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::na::{DMatrix, DVector};
use rapier3d::prelude::*;
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};
use skillopt_sim::{StartState, World, WorldConfig};

mod random_tree;
use random_tree::random_tree_world;

/// Largest entry-wise difference of `a` and `b`, relative to `b`'s largest entry.
fn rel_max(a: &DMatrix<f32>, b: &DMatrix<f32>) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs() as f64));
    let diff = a
        .iter()
        .zip(b.iter())
        .fold(0.0f64, |m, (x, y)| m.max((*x as f64 - *y as f64).abs()));
    diff / scale
}

/// Worst errors of one comparison: matrix entries, and solves.
#[derive(Default, Debug, Clone, Copy)]
struct Worst {
    matrix: f64,
    solve: f64,
}

impl Worst {
    fn max(self, o: Worst) -> Worst {
        Worst {
            matrix: self.matrix.max(o.matrix),
            solve: self.solve.max(o.solve),
        }
    }
}

/// Assembles both mass matrices of (copies of) `mb` with the CRBA and with the per-link sums
/// and compares them: the entries, the exact symmetry of the CRBA's plain augmented mass, the
/// zero pattern, and the engine's (f32, tree-factorized) solves of unit and random right-hand
/// sides against each other.
fn compare(mb: &Multibody, bodies: &RigidBodySet, dt: f32, rng: &mut ChaCha8Rng) -> Worst {
    let mut crba = mb.clone();
    let mut sums = mb.clone();
    crba.skillopt_assemble_mass_matrices(dt, bodies, true);
    sums.skillopt_assemble_mass_matrices(dt, bodies, false);
    let n = mb.ndofs();
    let mut worst = Worst::default();
    for (name, a, b, fa, fb) in [
        (
            "augmented",
            crba.augmented_mass_matrix(),
            sums.augmented_mass_matrix(),
            crba.inv_augmented_mass(),
            sums.inv_augmented_mass(),
        ),
        (
            "acc-augmented",
            crba.acc_augmented_mass_matrix(),
            sums.acc_augmented_mass_matrix(),
            crba.acc_inv_augmented_mass(),
            sums.acc_inv_augmented_mass(),
        ),
    ] {
        assert_eq!(a.shape(), (n, n));
        for i in 0..n {
            for j in 0..n {
                if b[(i, j)] == 0.0 {
                    assert_eq!(a[(i, j)], 0.0, "{name}[{i}][{j}]: outside the tree pattern");
                }
            }
        }
        let e = rel_max(a, b);
        assert!(
            e < 2e-6,
            "{name}: CRBA and per-link sums differ by {e:e} (n = {n})"
        );
        worst.matrix = worst.matrix.max(e);
        if name == "augmented" {
            assert_eq!(
                a,
                &a.transpose(),
                "the CRBA's augmented mass is not symmetric"
            );
        }
        let mut rhs: Vec<DVector<f32>> = (0..n)
            .map(|i| DVector::from_fn(n, |k, _| if k == i { 1.0 } else { 0.0 }))
            .collect();
        for _ in 0..4 {
            rhs.push(DVector::from_fn(n, |_, _| rng.random_range(-1.0..1.0)));
        }
        for r in &rhs {
            let (mut xa, mut xb) = (r.clone(), r.clone());
            assert!(fa.solve_mut(&mut xa) && fb.solve_mut(&mut xb));
            let e = ((&xa - &xb).norm() / xb.norm()) as f64;
            assert!(e < 5e-4, "{name}: solves differ by {e:e} (n = {n})");
            worst.solve = worst.solve.max(e);
        }
    }
    worst
}

#[test]
fn crba_mass_matrices_match_the_per_link_sums_on_random_trees() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut worst = Worst::default();
    for case in 0..40 {
        let links = rng.random_range(2..32);
        let steps = rng.random_range(1..20);
        let (bodies, joints) = random_tree_world(&mut rng, links, steps);
        let mut checked = 0;
        for mb in joints.multibodies() {
            assert_eq!(mb.ndofs(), 6 + (links - 1), "case {case}");
            worst = worst.max(compare(mb, &bodies, 0.02, &mut rng));
            checked += 1;
        }
        assert_eq!(checked, 1, "case {case}");
    }
    eprintln!("random trees: worst CRBA vs per-link sums {worst:?}");
}

#[test]
fn crba_mass_matrices_match_the_per_link_sums_on_the_nao_and_the_t1() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut world = World::new(&WorldConfig::default()).expect("world");
    world.reset(StartState::LyingBack, 1);
    let n = world.num_joints();
    let mut worst = Worst::default();
    for cycle in 0..100 {
        let cmds: Vec<f64> = (0..n).map(|_| rng.random_range(-5.0..5.0)).collect();
        world.step(&cmds).expect("step");
        if cycle % 10 == 9 {
            let (mb, bodies) = world.multibody_and_bodies();
            assert!(mb.ndofs() >= 28);
            worst = worst.max(compare(mb, bodies, 0.005, &mut rng));
        }
    }
    eprintln!("Nao: worst CRBA vs per-link sums {worst:?}");

    let mut t1 = T1World::new(&T1Config::default()).expect("T1 world");
    t1.reset();
    let cmds = prepare_stand_commands();
    let mut worst = Worst::default();
    for cycle in 0..40 {
        t1.step(&cmds).expect("step");
        if cycle % 10 == 9 {
            let (mb, bodies) = t1.multibody_and_bodies();
            assert_eq!(mb.ndofs(), 29);
            worst = worst.max(compare(mb, bodies, 0.005, &mut rng));
        }
    }
    eprintln!("T1: worst CRBA vs per-link sums {worst:?}");
}
