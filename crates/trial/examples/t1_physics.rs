//! A T1 skill on skillopt's T1 world with other physics settings: per seed the outcome, the
//! highest torso origin and the `standing` measure, for finding which setting moves a throw
//! towards what rcssservermj does (docs/experiments.md, "session 7").
//!
//! cargo run --release -p skillopt-trial --example t1_physics -- FILE SCENARIO SEED N [KNOB=VALUE ...]
//! KNOB: contact_hz, damping, slip, friction, pgs, substeps, frictionloss_gain.
use skillopt_sim::T1Config;
use skillopt_skills::Behavior;
use skillopt_trial::{Scenario, T1TrialRunner, TrialInput};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("file");
    let b = Behavior::from_str(&text, &a[1]).expect("behaviour");
    let sc: Scenario = a[2].parse().expect("scenario");
    let seed: u64 = a[3].parse().expect("seed");
    let n: u64 = a[4].parse().expect("count");
    let mut cfg = T1Config::default();
    for kv in &a[5..] {
        let (k, v) = kv.split_once('=').expect("KNOB=VALUE");
        let x: f64 = v.parse().expect("a number");
        let p = &mut cfg.physics;
        match k {
            "contact_hz" => p.contact_hz = x as f32,
            "damping" => p.contact_damping_ratio = x as f32,
            "slip" => p.contact_slip_m_s_per_n = x as f32,
            "friction" => p.ground_friction = x as f32,
            "pgs" => p.pgs_iterations = x as usize,
            "substeps" => p.substeps = x as usize,
            "frictionloss_gain" => p.frictionloss_gain = x as f32,
            other => panic!("unknown knob {other}"),
        }
    }
    let mut runner = T1TrialRunner::with_config(true, cfg).expect("runner");
    let mut ups = 0;
    for s in seed..seed + n {
        let mut peak: f64 = 0.0;
        let r = runner.run_observed(&TrialInput::new(&b, sc, s), &mut |v| {
            if format!("{:?}", v.phase) != "Prepare" {
                peak = peak.max(v.world.perception().torso_pos_m[2]);
            }
        });
        ups += usize::from(r.upright);
        println!(
            "seed {s} up={} peak={:.3} end={:.3} up_z={:.2} standing={:.3} xdist={:+.2}",
            r.upright,
            peak,
            r.torso_height_m,
            r.torso_up_z,
            r.data.standing.unwrap_or(f64::NAN),
            r.data.xdist_m
        );
    }
    println!("up {ups}/{n}");
}
