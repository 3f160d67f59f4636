//! `cargo bench -p skillopt-sim`: 20 ms cycles of one robot per scenario, and the cost of a
//! reset to a start state.
use criterion::{Criterion, criterion_group, criterion_main};
use skillopt_sim::StartState;
use skillopt_sim::bench::{Driver, Scenario, bench_world};

fn cycles(c: &mut Criterion) {
    for scenario in [Scenario::Standing, Scenario::GetupBack, Scenario::Random] {
        let mut w = bench_world().unwrap();
        w.reset(scenario.start(), 1);
        let mut d = Driver::new(scenario, &w);
        let mut angles = w.perception().joint_deg.clone();
        let mut cycle = 0usize;
        c.bench_function(&format!("cycle/{}", scenario.name()), |b| {
            b.iter(|| {
                // Restart the scenario every 5 s so a fallen robot does not dominate.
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
    let mut w = bench_world().unwrap();
    w.reset(StartState::LyingBack, 0);
    c.bench_function("reset/lying-back", |b| {
        b.iter(|| w.reset(StartState::LyingBack, 3))
    });
}

criterion_group! { name = benches; config = Criterion::default().sample_size(20); targets = cycles }
criterion_main!(benches);
