//! `cargo bench -p skillopt-sim --bench reference_paths`: one 20 ms cycle with the vendored
//! rapier's patches 5-8 (unit joint rows, array mass-matrix assembly, reused buffers, support-only
//! body Jacobians; vendor/rapier3d/VENDORED.md) against the same cycle on rapier's own code paths
//! (`set_skillopt_reference_paths(true)`), per scenario: standing, getup-back and the T1 stand.
//! Both give bit-identical trajectories (tests/reference_paths.rs).
use criterion::{Criterion, criterion_group, criterion_main};
use rapier3d::dynamics::set_skillopt_reference_paths;
use skillopt_sim::bench::{Driver, Scenario, bench_world};
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};

fn cycles(c: &mut Criterion) {
    for (label, reference) in [("patched", false), ("rapier", true)] {
        for scenario in [Scenario::Standing, Scenario::GetupBack] {
            set_skillopt_reference_paths(reference);
            let mut w = bench_world().unwrap();
            w.reset(scenario.start(), 1);
            let mut d = Driver::new(scenario, &w);
            let mut angles = w.perception().joint_deg.clone();
            let mut cycle = 0usize;
            c.bench_function(&format!("cycle/{}/{label}", scenario.name()), |b| {
                b.iter(|| {
                    // Restart every 5 s so a fallen robot does not dominate.
                    cycle += 1;
                    if cycle.is_multiple_of(250) {
                        w.reset(scenario.start(), 1);
                        d = Driver::new(scenario, &w);
                        angles.copy_from_slice(&w.perception().joint_deg);
                    }
                    let cmd = d.next(&angles);
                    angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
                })
            });
        }
        set_skillopt_reference_paths(reference);
        let mut t1 = T1World::new(&T1Config::default()).unwrap();
        let cmds = prepare_stand_commands();
        let mut cycle = 0usize;
        c.bench_function(&format!("cycle/t1-standing/{label}"), |b| {
            b.iter(|| {
                cycle += 1;
                if cycle.is_multiple_of(250) {
                    t1.reset();
                }
                t1.step(&cmds).unwrap();
            })
        });
    }
    set_skillopt_reference_paths(false);
}

criterion_group! { name = benches; config = Criterion::default().sample_size(20); targets = cycles }
criterion_main!(benches);
