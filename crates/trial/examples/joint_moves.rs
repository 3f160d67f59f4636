//! Per skill cycle, how far chosen joints moved against what they were commanded, on
//! skillopt's sim: `cargo run --release -p skillopt-trial --example joint_moves -- FILE
//! SCENARIO SEED JOINT [JOINT ...]` (joints by index in the Nao's id order, e.g. 14 = laj1,
//! 6 = llj3). Prints `t cmd moved` (deg per cycle) per joint and the torso's up-z: the
//! skillopt side of docs/fidelity.md "The front get-up's push on both simulators", whose
//! SimSpark side is `skillopt run FILE --server ... --agent-noise --record-trace F.csv`.

use skillopt_skills::Behavior;
use skillopt_trial::{Phase, Scenario, TrialInput, TrialRunner};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [file, scenario, seed, joints @ ..] = args.as_slice() else {
        return Err("usage: joint_moves FILE SCENARIO SEED JOINT [JOINT ...]".into());
    };
    let behavior = Behavior::load(file)?;
    let scenario: Scenario = scenario.parse()?;
    let seed: u64 = seed.parse()?;
    let joints: Vec<usize> = joints.iter().map(|j| j.parse()).collect::<Result<_, _>>()?;
    let mut runner = TrialRunner::new(0, true)?;
    let mut prev: Option<Vec<f64>> = None;
    let mut k = 0usize;
    let r = runner.run_observed(&TrialInput::new(&behavior, scenario, seed), &mut |v| {
        if !matches!(v.phase, Phase::Skill | Phase::WaitAfter) {
            prev = Some(v.world.perception().joint_deg.clone());
            return;
        }
        let p = v.world.perception();
        let mut line = format!("{:.2}", k as f64 * 0.02);
        for &j in &joints {
            let cmd = v
                .command
                .and_then(|c| c.velocities_rad_s.get(j).copied())
                .unwrap_or(0.0)
                .to_degrees()
                * 0.02;
            let moved = prev.as_ref().map_or(0.0, |q| p.joint_deg[j] - q[j]);
            line.push_str(&format!(" | j{j} {cmd:+6.2} {moved:+6.2}"));
        }
        println!("{line} | up {:+.3}", p.torso_up_z);
        prev = Some(p.joint_deg.clone());
        k += 1;
    });
    eprintln!("{}", r.data.to_line());
    Ok(())
}
