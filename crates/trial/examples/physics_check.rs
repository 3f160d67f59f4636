//! A skill on one physics variant over fresh seeds (2^40 + i, as `skillopt validate`):
//! `cargo run --release -p skillopt-trial --example physics_check -- FILE SCENARIO VARIANT N`.
//! Prints up/no-fall count and the mean time, travel and heading change: the quick check of
//! which physics variant reproduces a skill's behaviour on the real SimSpark.

use skillopt_skills::Behavior;
use skillopt_trial::{Scenario, TrialInput, TrialRunner, physics::parse_variant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [file, scenario, variant, n] = args.as_slice() else {
        return Err("usage: physics_check FILE SCENARIO VARIANT N".into());
    };
    let behavior = Behavior::load(file)?;
    let scenario: Scenario = scenario.parse()?;
    let n: u32 = n.parse()?;
    let mut runner = TrialRunner::with_physics(0, true, parse_variant(variant)?)?;
    let (mut ok, mut time, mut x, mut y, mut dir, mut bx, mut by) =
        (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut max_dir: f64 = 0.0;
    for i in 0..n {
        let r = runner.run(&TrialInput::new(
            &behavior,
            scenario,
            (1u64 << 40) + u64::from(i),
        ));
        let d = &r.data;
        if !d.fall && r.failed.is_none() {
            ok += 1;
        }
        time += d.time_s;
        x += d.xdist_m;
        y += d.ydist_m;
        dir += d.direction_deg;
        max_dir = max_dir.max(d.direction_deg.abs());
        bx += d.bdistx_m;
        by += d.bdisty_m;
    }
    let m = f64::from(n);
    println!(
        "{file} {variant}: no fall {ok}/{n}, time {:.3} s, x {:.3} m, y {:.3} m, dir {:.1} deg (max |dir| {:.1}), ball x {:.3} y {:.3} m",
        time / m,
        x / m,
        y / m,
        dir / m,
        max_dir,
        bx / m,
        by / m
    );
    Ok(())
}
