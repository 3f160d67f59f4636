//! `cargo bench -p skillopt-sim --bench mass_matrix`: the vendored rapier's tree-sparse
//! factorization of the Nao's augmented mass matrix and its solves (vendor/rapier3d/VENDORED.md)
//! against the dense LU rapier used before, on a state from the get-up-back scenario; and the
//! assembly of both mass matrices by composite rigid bodies (patch 13) against the per-link
//! sums over support pairs it replaced, on the Nao (get-up-back) and the T1 (standing); and the
//! solves without bounds checks (patch 15) against the checked ones, and the T1's step-start
//! forward kinematics skipped (patch 14) against rapier's pass; the batched solves of every unit
//! vector (patch 16) against one solve each; the factorization without bounds checks (patch 18)
//! against the checked one.
use criterion::{Criterion, criterion_group, criterion_main};
use rapier3d::dynamics::set_skillopt_reference_paths;
use rapier3d::na::{DMatrix, DVector};
use rapier3d::prelude::TreeFactorization;
use skillopt_sim::bench::{Driver, Scenario, bench_world};
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};
use std::hint::black_box;

fn mass_matrix(c: &mut Criterion) {
    let mut w = bench_world().unwrap();
    let scenario = Scenario::GetupBack;
    w.reset(scenario.start(), 1);
    let mut d = Driver::new(scenario, &w);
    let mut angles = w.perception().joint_deg.clone();
    for _ in 0..40 {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
    }
    {
        let (mb, bodies) = w.multibody_and_bodies();
        let mut mb = mb.clone();
        let n = mb.ndofs();
        for (name, crba) in [("crba", true), ("per-link-sums", false)] {
            c.bench_function(&format!("assemble/{name}/nao-{n}dof"), |b| {
                b.iter(|| mb.skillopt_assemble_mass_matrices(0.005, black_box(bodies), crba))
            });
        }
    }
    {
        let mut t1 = T1World::new(&T1Config::default()).unwrap();
        t1.reset();
        let cmds = prepare_stand_commands();
        for _ in 0..20 {
            t1.step(&cmds).unwrap();
        }
        let (mb, bodies) = t1.multibody_and_bodies();
        let mut mb = mb.clone();
        let n = mb.ndofs();
        for (name, crba) in [("crba", true), ("per-link-sums", false)] {
            c.bench_function(&format!("assemble/{name}/t1-{n}dof"), |b| {
                b.iter(|| mb.skillopt_assemble_mass_matrices(0.005, black_box(bodies), crba))
            });
        }
        // Patch 14: the step-start forward kinematics when nothing changed (the input
        // comparison) against rapier's unconditional pass.
        c.bench_function("step-start-kinematics/skipped/t1", |b| {
            b.iter(|| mb.forward_kinematics_on_user_change(black_box(bodies)))
        });
        c.bench_function("step-start-kinematics/rapier/t1", |b| {
            b.iter(|| mb.forward_kinematics(black_box(bodies), true))
        });
    }
    let mb = w.multibody();
    let n = mb.ndofs();
    let m: DMatrix<f32> = mb.acc_augmented_mass_matrix().clone();
    let mut tree = TreeFactorization::<f32>::new();
    tree.set_tree(mb.dof_parents());
    tree.factorize(&m, |_| false);
    let lu = m.clone().lu();
    // A motor row (unit vector on a knee DoF) and a dense right-hand side (a contact row).
    let unit = DVector::from_fn(n, |k, _| if k == n - 3 { 1.0f32 } else { 0.0 });
    let dense = DVector::from_fn(n, |k, _| ((k as f32) * 0.37).sin());

    c.bench_function(&format!("factorize/tree/nao-{n}dof"), |b| {
        b.iter(|| tree.factorize(black_box(&m), |_| false))
    });
    // Patch 18: the factorization without bounds checks (above) against patch 2's indexed
    // loops (its reference path).
    set_skillopt_reference_paths(true);
    c.bench_function(&format!("factorize/tree-checked/nao-{n}dof"), |b| {
        b.iter(|| tree.factorize(black_box(&m), |_| false))
    });
    set_skillopt_reference_paths(false);
    tree.factorize(&m, |_| false);
    c.bench_function(&format!("factorize/dense-lu/nao-{n}dof"), |b| {
        b.iter(|| black_box(m.clone()).lu())
    });
    // Patch 16: every unit vector's solve (what the motor, limit and friction rows need), in
    // batches of 8 (`solve_many`) against one `solve_slice` each.
    let mut units = vec![0.0f32; n * n];
    let starts: Vec<usize> = (0..n).map(|k| k * n).collect();
    let reset_units = |u: &mut Vec<f32>| {
        u.fill(0.0);
        for k in 0..n {
            u[k * n + k] = 1.0;
        }
    };
    c.bench_function(&format!("solve-all-units/batched/nao-{n}dof"), |b| {
        b.iter(|| {
            reset_units(&mut units);
            tree.solve_many(black_box(&mut units), &starts)
        })
    });
    c.bench_function(&format!("solve-all-units/one-by-one/nao-{n}dof"), |b| {
        b.iter(|| {
            reset_units(&mut units);
            for &s in &starts {
                tree.solve_slice(black_box(&mut units[s..s + n]));
            }
        })
    });
    for (name, rhs) in [("unit", &unit), ("dense", &dense)] {
        // Patch 15: the in-place slice solve without bounds checks (what the engine runs)
        // against the bounds-checked loops of patch 2 (its reference path).
        for (path, reference) in [("unchecked", false), ("checked", true)] {
            let mut x: Vec<f32> = rhs.iter().copied().collect();
            set_skillopt_reference_paths(reference);
            c.bench_function(&format!("solve-{name}/tree-slice-{path}/nao-{n}dof"), |b| {
                b.iter(|| {
                    x.copy_from_slice(rhs.as_slice());
                    tree.solve_slice(black_box(&mut x))
                })
            });
            set_skillopt_reference_paths(false);
        }
        let mut x = rhs.clone();
        c.bench_function(&format!("solve-{name}/tree/nao-{n}dof"), |b| {
            b.iter(|| {
                x.copy_from(rhs);
                tree.solve_mut(black_box(&mut x))
            })
        });
        c.bench_function(&format!("solve-{name}/dense-lu/nao-{n}dof"), |b| {
            b.iter(|| {
                x.copy_from(rhs);
                lu.solve_mut(black_box(&mut x))
            })
        });
    }
}

criterion_group! { name = benches; config = Criterion::default().sample_size(30); targets = mass_matrix }
criterion_main!(benches);
