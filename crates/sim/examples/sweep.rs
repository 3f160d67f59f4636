//! Settings sweep for docs/performance.md: speed of `standing` and `getup-back` and the
//! quality of a 10 s zero-pose stand, per solver setting.
//! `cargo run --release -p skillopt-sim --example sweep [repeats]`
use skillopt_sim::bench::{self, Scenario};
use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};

/// A change made to a fresh world before measuring it.
type Tweak = Option<Box<dyn Fn(&mut World)>>;

fn stand_quality(cfg: &WorldConfig, tweak: &Tweak) -> (f64, f64) {
    let mut w = World::new(cfg).unwrap();
    if let Some(t) = tweak {
        t(&mut w);
    }
    w.reset(StartState::StandingZero, 0);
    let j0 = w.true_joint_deg();
    let f0: Vec<_> = w
        .link_poses()
        .filter(|l| l.0.ends_with("foot"))
        .map(|l| l.1)
        .collect();
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..500 {
        if w.step(&hold).is_err() {
            return (f64::NAN, f64::NAN);
        }
    }
    let dj = j0
        .iter()
        .zip(w.true_joint_deg())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let f1: Vec<_> = w
        .link_poses()
        .filter(|l| l.0.ends_with("foot"))
        .map(|l| l.1)
        .collect();
    let df = f0
        .iter()
        .zip(&f1)
        .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
        .fold(0.0, f64::max);
    (dj, df * 1e3)
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(3);
    let base = PhysicsSettings::default();
    let mut variants: Vec<(String, PhysicsSettings, Tweak)> = vec![
        (
            "default (1 sub-step, 32 PGS, armature 0.01)".into(),
            base,
            None,
        ),
        (
            "16 PGS".into(),
            PhysicsSettings {
                pgs_iterations: 16,
                ..base
            },
            None,
        ),
        (
            "24 PGS".into(),
            PhysicsSettings {
                pgs_iterations: 24,
                ..base
            },
            None,
        ),
        (
            "48 PGS".into(),
            PhysicsSettings {
                pgs_iterations: 48,
                ..base
            },
            None,
        ),
        (
            "2 sub-steps x 16 PGS".into(),
            PhysicsSettings {
                substeps: 2,
                pgs_iterations: 16,
                ..base
            },
            None,
        ),
        (
            "armature 0.02, 16 PGS".into(),
            PhysicsSettings {
                joint_armature: 0.02,
                pgs_iterations: 16,
                ..base
            },
            None,
        ),
    ];
    variants.push((
        "no stabilization pass".into(),
        base,
        Some(Box::new(|w: &mut World| {
            w.integration_parameters_mut()
                .num_internal_stabilization_iterations = 0
        })),
    ));
    variants.push((
        "no contact recycling/clustering".into(),
        base,
        Some(Box::new(|w: &mut World| {
            let p = w.integration_parameters_mut();
            p.contact_recycling = false;
            p.contact_clustering = false;
        })),
    ));
    for (name, ps, tweak) in &variants {
        let cfg = WorldConfig {
            physics: *ps,
            ..WorldConfig::default()
        };
        let (dj, df) = stand_quality(&cfg, tweak);
        let mut out =
            format!("{name:<45} stand 10 s: max joint change {dj:6.2} deg, foot drift {df:5.1} mm");
        for sc in [Scenario::Standing, Scenario::GetupBack] {
            let mut best: f64 = 0.0;
            let mut best_cpu: f64 = 0.0;
            for _ in 0..repeats {
                let mut w = World::new(&cfg).unwrap();
                if let Some(t) = tweak {
                    t(&mut w);
                }
                let r = bench::run(&mut w, sc, 50, 10.0).unwrap();
                best = best.max(r.realtime_factor);
                if let Some(c) = r.cpu_s {
                    best_cpu = best_cpu.max(r.cycles as f64 * 0.02 / c);
                }
            }
            out += &format!(" | {} {:5.1}x wall, {:5.1}x CPU", sc.name(), best, best_cpu);
        }
        println!("{out}");
    }
}
