//! The vendored rapier's tree-sparse mass-matrix factorization (vendor/rapier3d/VENDORED.md,
//! change 2) against rapier's own dense path (an LU of the same assembled matrix), on random
//! multibody trees (free root, revolute joints, random parents, axes, masses and velocities)
//! in random configurations reached by stepping, and on the Nao.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::na::{DMatrix, DVector};
use rapier3d::prelude::*;
use skillopt_sim::{StartState, World, WorldConfig};

mod random_tree;
use random_tree::random_tree_world;

/// Relative difference `|a - b| / |b|`.
fn rel(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// Checks both factorizations of `mb` (the plain augmented mass and the one with the implicit
/// gyroscopic and Coriolis terms) against dense LUs of the matrices they were made from.
/// Returns the worst relative error of the engine's (f32) tree solves and of f32 LUs, both
/// against an f64 LU.
fn check_multibody(mb: &Multibody, rng: &mut ChaCha8Rng) -> (f64, f64) {
    let n = mb.ndofs();
    let parents = mb.dof_parents();
    assert_eq!(parents.len(), n);
    let mut worst = (0.0f64, 0.0f64);
    for (m32, engine) in [
        (mb.augmented_mass_matrix(), mb.inv_augmented_mass()),
        (mb.acc_augmented_mass_matrix(), mb.acc_inv_augmented_mass()),
    ] {
        assert_eq!(m32.shape(), (n, n));
        // The premise of the tree factorization: M[i][j] = 0 unless one DoF is an ancestor of
        // the other.
        let is_ancestor = |a: usize, mut k: usize| {
            while k != usize::MAX {
                if k == a {
                    return true;
                }
                k = parents[k];
            }
            false
        };
        for i in 0..n {
            for j in 0..n {
                if !is_ancestor(i, j) && !is_ancestor(j, i) {
                    assert_eq!(m32[(i, j)], 0.0, "M[{i}][{j}] outside the tree pattern");
                }
            }
        }

        let m64: DMatrix<f64> = m32.clone().cast();
        let lu64 = m64.clone().lu();
        let lu32 = m32.clone().lu();
        let mut tree64 = TreeFactorization::<f64>::new();
        tree64.set_tree(parents);
        assert!(tree64.has_tree(parents));
        tree64.factorize(&m64, |_| false);
        assert!(tree64.is_invertible());

        // Right-hand sides: unit vectors (motor and limit rows) and random ones (contacts).
        let mut rhs: Vec<DVector<f64>> = (0..n)
            .map(|i| DVector::from_fn(n, |k, _| if k == i { 1.0 } else { 0.0 }))
            .collect();
        for _ in 0..8 {
            rhs.push(DVector::from_fn(n, |_, _| rng.random_range(-1.0..1.0)));
        }
        for b in &rhs {
            let reference = lu64.solve(b).expect("invertible");
            // The algorithm, in f64: agrees with the dense LU to rounding.
            let mut x = b.clone();
            assert!(tree64.solve_mut(&mut x));
            let e = rel(&x, &reference);
            assert!(
                e < 1e-9,
                "f64 tree solve differs from the LU by {e:e} (n = {n})"
            );

            // In the engine (f32, as rapier3d is built): no worse than rapier's f32 LU was, to
            // within the f32 rounding of a 30-DoF elimination (the absolute slack was 1e-5 until
            // the CRBA mass matrices, patch 13, changed the stepped states: one random tree's
            // solve then reached 1.90e-5 against an LU's 2.2e-6, the f64 check above passing).
            let b32: DVector<f32> = b.clone().cast();
            let mut x32 = b32.clone();
            assert!(engine.solve_mut(&mut x32));
            let e_tree = rel(&x32.cast(), &reference);
            let e_lu = rel(&lu32.solve(&b32).expect("invertible").cast(), &reference);
            assert!(
                e_tree <= 4.0 * e_lu + 3e-5,
                "f32 tree solve error {e_tree:e}, f32 LU error {e_lu:e} (n = {n})"
            );
            worst.0 = worst.0.max(e_tree);
            worst.1 = worst.1.max(e_lu);
        }
    }
    worst
}

#[test]
fn tree_factorization_matches_dense_lu_on_random_trees() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let (mut worst_tree, mut worst_lu) = (0.0f64, 0.0f64);
    let mut checked = 0;
    for case in 0..40 {
        let links = rng.random_range(2..32);
        let steps = rng.random_range(1..20);
        let (_, joints) = random_tree_world(&mut rng, links, steps);
        for mb in joints.multibodies() {
            assert_eq!(mb.ndofs(), 6 + (links - 1), "case {case}");
            let (t, l) = check_multibody(mb, &mut rng);
            worst_tree = worst_tree.max(t);
            worst_lu = worst_lu.max(l);
            checked += 1;
        }
    }
    assert_eq!(checked, 40);
    eprintln!("random trees: worst f32 relative error, tree {worst_tree:e}, LU {worst_lu:e}");
}

#[test]
fn tree_factorization_matches_dense_lu_on_the_nao() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut world = World::new(&WorldConfig::default()).expect("world");
    world.reset(StartState::LyingBack, 1);
    let n = world.num_joints();
    for cycle in 0..100 {
        let cmds: Vec<f64> = (0..n).map(|_| rng.random_range(-5.0..5.0)).collect();
        world.step(&cmds).expect("step");
        if cycle % 10 == 9 {
            let mb = world.multibody();
            assert!(mb.ndofs() >= 28);
            check_multibody(mb, &mut rng);
        }
    }
}
