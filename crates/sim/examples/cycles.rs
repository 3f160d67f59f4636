//! Runs a fixed number of 20 ms cycles of a bench scenario and prints the final state hash: the
//! fixed workload for instruction counts (`scripts/bench-instructions.sh` runs it under
//! callgrind at two cycle counts and divides the difference) and for checking that a change
//! keeps trajectories bit for bit (same hash).
//!
//! `cargo run --release -p skillopt-sim --example cycles -- standing|getup-back|random|t1|t1-getup-back CYCLES [WORLDS]`
//! (`t1`: the T1 holding the prepare stand; `t1-getup-back`: the T1's get-up-like loop from
//! lying on its back, `bench::T1GetupDriver`, after its 50 cycles of settling)
//! WORLDS (Nao scenarios, default 1): that many independent worlds stepped in turn on the one
//! thread, as a worker running several trials per core would; CYCLES is per world, the hash is
//! the last world's (all worlds run the same trajectory).
//! With `SKILLOPT_REFERENCE_PATHS=1` the vendored rapier runs its own (unpatched) code paths of
//! patches 5 and later (vendor/rapier3d/VENDORED.md): same hash, more instructions (with
//! `SKILLOPT_CRBA=0` as well: change 13's CRBA mass matrices change the rounding, so the
//! reference paths' hashes are those of the per-link sums). `SKILLOPT_CRBA=0` alone selects
//! the per-link mass-matrix sums of patches 1 and 6 instead of the CRBA assembly. With
//! `SKILLOPT_EXACT_MOTORS=0|1` the Nao's motors are solved by PGS or exactly (change 12; the
//! default physics solves them exactly) and with `SKILLOPT_ARMATURE=X` its hinges get armature
//! X kg m^2 (the default physics' 0.0005); `SKILLOPT_CONDENSED=1` condenses the contacts against
//! the motor block (patch 32) and `SKILLOPT_PGS=N` sets the PGS passes per sub-step.
use skillopt_sim::bench::{Driver, Scenario, T1GetupDriver};
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};
use skillopt_sim::{PhysicsSettings, World, WorldConfig};

fn main() {
    let mut args = std::env::args().skip(1);
    let scenario = args.next().unwrap_or_else(|| "standing".into());
    let cycles: usize = args
        .next()
        .map(|s| s.parse().expect("CYCLES: a whole number"))
        .unwrap_or(100);
    let worlds: usize = args
        .next()
        .map(|s| s.parse().expect("WORLDS: a whole number"))
        .unwrap_or(1);
    if std::env::var_os("SKILLOPT_REFERENCE_PATHS").is_some_and(|v| v == "1") {
        rapier3d::dynamics::set_skillopt_reference_paths(true);
    }
    if std::env::var_os("SKILLOPT_CRBA").is_some_and(|v| v == "0") {
        rapier3d::dynamics::set_skillopt_crba(false);
    }
    let hash = if scenario == "t1" {
        let mut w = T1World::new(&T1Config::default()).expect("T1 world");
        w.reset();
        let cmds = prepare_stand_commands();
        for _ in 0..cycles {
            w.step(&cmds).expect("T1 step");
        }
        w.state_hash()
    } else if scenario == "t1-getup-back" {
        let mut w = T1World::new(&T1Config::default()).expect("T1 world");
        let mut d = T1GetupDriver::start(&mut w).expect("T1 lying on its back");
        for _ in 0..cycles {
            w.step(d.next_commands()).expect("T1 step");
        }
        w.state_hash()
    } else {
        let scenario = match scenario.as_str() {
            "standing" => Scenario::Standing,
            "getup-back" => Scenario::GetupBack,
            "random" => Scenario::Random,
            other => panic!(
                "unknown scenario `{other}` (standing, getup-back, random, t1, t1-getup-back)"
            ),
        };
        let env = |k: &str| std::env::var(k).ok();
        // The default physics (SimSpark's since session 12: exact motors, armature 0.0005)
        // unless the environment says otherwise.
        let mut physics = PhysicsSettings::default();
        if let Some(v) = env("SKILLOPT_EXACT_MOTORS") {
            physics.exact_motors = v == "1";
        }
        if let Some(v) = env("SKILLOPT_CONDENSED") {
            physics.condensed_motor_contacts = v == "1";
        }
        if let Some(v) = env("SKILLOPT_PGS") {
            physics.pgs_iterations = v.parse().expect("SKILLOPT_PGS: a whole number");
        }
        if let Some(a) = env("SKILLOPT_ARMATURE") {
            physics.joint_armature = a.parse().expect("SKILLOPT_ARMATURE: a number");
        }
        let mut runs: Vec<_> = (0..worlds.max(1))
            .map(|_| {
                let mut w = World::new(&WorldConfig {
                    physics,
                    ..WorldConfig::default()
                })
                .expect("world");
                w.reset(scenario.start(), 1);
                let d = Driver::new(scenario, &w);
                let angles = w.perception().joint_deg.clone();
                (w, d, angles)
            })
            .collect();
        for _ in 0..cycles {
            for (w, d, angles) in &mut runs {
                let cmd = d.next(angles);
                angles.copy_from_slice(&w.step(cmd).expect("step").joint_deg);
            }
        }
        runs.last().expect("a world").0.state_hash()
    };
    println!("{scenario} {cycles} cycles: state hash {hash:016x}");
}
