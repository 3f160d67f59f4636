//! The vendored rapier's change 15 (vendor/rapier3d/VENDORED.md): the tree-sparse solves without
//! bounds checks against the bounds-checked solve of change 2 that they replace (selected by
//! `set_skillopt_reference_paths(true)`, global to the process: this file holds one test).
//! Same operations in the same order, so the solutions must agree bit for bit. Change 16's
//! batched solves (`TreeFactorization::solve_many`: the `L` pass on 8 right-hand sides at once)
//! (and change 21's `U` pass on 8 right-hand sides at once) against one `solve_slice` per
//! right-hand side, and change 18's elimination on slices against
//! the indexed loops of change 2 (through the solves of both factorizations), likewise bit for
//! bit.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::dynamics::set_skillopt_reference_paths;
use rapier3d::na::DMatrix;
use rapier3d::prelude::TreeFactorization;

const NO_PARENT: usize = usize::MAX;

#[test]
fn unchecked_and_batched_tree_solves_equal_the_checked_ones_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    let mut compared = 0;
    let mut many = 0;
    for _ in 0..200 {
        let n = rng.random_range(1..40);
        // A random DoF tree (parents first) and a matrix on its pattern (ancestor pairs),
        // diagonally dominant and not symmetric, as rapier's matrix with Coriolis terms.
        let parents: Vec<usize> = (0..n)
            .map(|k: usize| {
                if k == 0 || rng.random_range(0..8) == 0 {
                    NO_PARENT
                } else {
                    rng.random_range(k.saturating_sub(6)..k)
                }
            })
            .collect();
        let mut m = DMatrix::<f32>::zeros(n, n);
        for k in 0..n {
            m[(k, k)] = rng.random_range(5.0..10.0);
            let mut a = parents[k];
            while a != NO_PARENT {
                m[(k, a)] = rng.random_range(-1.0..1.0);
                m[(a, k)] = rng.random_range(-1.0..1.0);
                a = parents[a];
            }
        }
        let excluded: Vec<bool> = (0..n).map(|_| rng.random_range(0..10) == 0).collect();
        let mut f = TreeFactorization::<f32>::new();
        f.set_tree(&parents);
        f.factorize(&m, |k| excluded[k]);
        // Change 18: the elimination on slices (the default) against patch 2's indexed loops
        // (the reference path): every solve below must then agree bit for bit too.
        set_skillopt_reference_paths(true);
        let mut f_ref = TreeFactorization::<f32>::new();
        f_ref.set_tree(&parents);
        f_ref.factorize(&m, |k| excluded[k]);
        set_skillopt_reference_paths(false);
        // Unit right-hand sides (motor, limit rows), sparse and dense ones (contact rows).
        let mut rhs: Vec<Vec<f32>> = (0..n)
            .map(|i| (0..n).map(|k| if k == i { 1.0 } else { 0.0 }).collect())
            .collect();
        // Zeros of both signs (patch 21's lanes subtract +0 where a lane's entry is zero).
        rhs.push(
            (0..n)
                .map(|_| match rng.random_range(0..3) {
                    0 => -0.0,
                    1 => 0.0,
                    _ => rng.random_range(-1.0..1.0),
                })
                .collect(),
        );
        for _ in 0..4 {
            rhs.push((0..n).map(|_| rng.random_range(-1.0..1.0)).collect());
            rhs.push(
                (0..n)
                    .map(|_| {
                        if rng.random_range(0..3) == 0 {
                            rng.random_range(-1.0..1.0)
                        } else {
                            0.0
                        }
                    })
                    .collect(),
            );
        }
        // Change 16: all right-hand sides in one buffer, in a random order, at gaps, solved in
        // batches of 8 (the last one partial), against one `solve_slice` each.
        let mut order: Vec<usize> = (0..rhs.len()).collect();
        for i in (1..order.len()).rev() {
            order.swap(i, rng.random_range(0..=i));
        }
        let take = rng.random_range(1..=order.len());
        let mut buf = vec![f32::NAN; 3];
        let mut starts = Vec::new();
        for &i in &order[..take] {
            starts.push(buf.len());
            buf.extend_from_slice(&rhs[i]);
            buf.extend(std::iter::repeat_n(f32::NAN, rng.random_range(0..3)));
        }
        let before = buf.clone();
        f.solve_many(&mut buf, &starts);
        for (&i, &s) in order[..take].iter().zip(&starts) {
            let mut one = rhs[i].clone();
            f.solve_slice(&mut one);
            for (k, (p, c)) in buf[s..s + n].iter().zip(&one).enumerate() {
                assert_eq!(
                    p.to_bits(),
                    c.to_bits(),
                    "solve_many, n = {n}, DoF {k}: {p} vs {c}"
                );
            }
            many += 1;
        }
        // Nothing outside the right-hand sides is written.
        let mut outside = vec![true; buf.len()];
        for &s in &starts {
            outside[s..s + n].fill(false);
        }
        for (k, ((a, b), o)) in buf.iter().zip(&before).zip(&outside).enumerate() {
            if *o {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "solve_many wrote entry {k} outside"
                );
            }
        }
        for b in &rhs {
            let mut patched = b.clone();
            f.solve_slice(&mut patched);
            let mut ref_factors = b.clone();
            f_ref.solve_slice(&mut ref_factors);
            for (k, (p, c)) in patched.iter().zip(&ref_factors).enumerate() {
                assert_eq!(
                    p.to_bits(),
                    c.to_bits(),
                    "factors, n = {n}, DoF {k}: {p} vs {c}"
                );
            }
            set_skillopt_reference_paths(true);
            let mut checked = b.clone();
            f.solve_slice(&mut checked);
            set_skillopt_reference_paths(false);
            for (k, (p, c)) in patched.iter().zip(&checked).enumerate() {
                assert_eq!(p.to_bits(), c.to_bits(), "n = {n}, DoF {k}: {p} vs {c}");
            }
            compared += 1;
        }
    }
    assert!(compared > 4000);
    assert!(many > 1000, "{many} batched solves");
}
