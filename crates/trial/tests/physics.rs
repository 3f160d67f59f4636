//! Physics variants (physics-robust scoring): a trial on a variant is a pure function of
//! (skill, robot, scenario, seed, variant), it differs from the default physics, and the
//! `SimExecutor` plays variant `experiment mod n` of the job's `physics` extension.

use skillopt_net::{JobSpec, TrialExecutor, TrialSpec};
use skillopt_skills::{Behavior, ExperimentData, wire};
use skillopt_trial::physics::{EXT_PHYSICS, parse_variant};
use skillopt_trial::{Scenario, SimExecutor, TrialInput, TrialRunner};

const SIDE_LEFT: &str = include_str!("../../../behaviors/thesis/original/SideLeft.xml");

fn bits(d: &ExperimentData) -> [u64; 5] {
    [
        d.time_s.to_bits(),
        u64::from(d.fall),
        d.xdist_m.to_bits(),
        d.ydist_m.to_bits(),
        d.direction_deg.to_bits(),
    ]
}

/// A short side walk: the CPG moves the feet over the ground, so contact friction and slip
/// show in where the robot ends.
fn side_input(b: &Behavior, seed: u64) -> TrialInput<'_> {
    let mut input = TrialInput::new(b, Scenario::SideLeft, seed);
    input.spec.cpg_duration_s = Some(1.0);
    input.spec.wait_after_s = 0.2;
    input
}

fn run(physics: &str, b: &Behavior, seed: u64) -> ExperimentData {
    let mut r = TrialRunner::with_physics(0, true, parse_variant(physics).unwrap()).unwrap();
    let report = r.run(&side_input(b, seed));
    assert!(report.failed.is_none(), "{physics}: {:?}", report.failed);
    report.data
}

#[test]
fn a_variant_differs_from_the_default_and_is_deterministic() {
    let b = Behavior::from_str(SIDE_LEFT, "SideLeft.xml").unwrap();
    let default = run("default", &b, 5);
    // The default variant is the default runner's physics, bit for bit.
    let plain = TrialRunner::new(0, true)
        .unwrap()
        .run(&side_input(&b, 5))
        .data;
    assert_eq!(bits(&default), bits(&plain));
    for v in ["rapier", "armature_0.001", "friction_0.4+contact_hz_30"] {
        let a = run(v, &b, 5);
        assert_ne!(bits(&a), bits(&default), "{v} plays like the default");
        // Twice on fresh runners, and once more on a runner that ran another seed first.
        assert_eq!(bits(&a), bits(&run(v, &b, 5)), "{v}");
        let mut r = TrialRunner::with_physics(0, true, parse_variant(v).unwrap()).unwrap();
        let _ = r.run(&side_input(&b, 6));
        assert_eq!(bits(&a), bits(&r.run(&side_input(&b, 5)).data), "{v}");
    }
}

fn job(extension: serde_json::Value) -> JobSpec {
    let b = Behavior::from_str(SIDE_LEFT, "SideLeft.xml").unwrap();
    JobSpec {
        job_id: "physics".into(),
        behavior_xml: b.to_xml(),
        robot_type: 0,
        scenario: "stand".into(),
        options: skillopt_net::JobOptions {
            max_sim_time_s: None,
            wait_after_s: Some(0.3),
        },
        extension,
    }
}

fn trial(experiment: u32, seed: u64) -> TrialSpec {
    let b = Behavior::from_str(SIDE_LEFT, "SideLeft.xml").unwrap();
    TrialSpec {
        trial_id: u64::from(experiment),
        candidate: 0,
        experiment,
        seed,
        skill_wire: wire::encode(&b),
    }
}

#[test]
fn the_executor_plays_variant_experiment_mod_n() {
    let ex = SimExecutor::new();
    let plain = job(serde_json::json!({}));
    let varied = job(serde_json::json!({ EXT_PHYSICS: ["default", "rapier"] }));
    let rapier_only = job(serde_json::json!({ EXT_PHYSICS: ["rapier"] }));
    let line = |j: &JobSpec, e: u32| {
        let o = ex.run(j, &trial(e, 9));
        assert!(o.failed.is_none(), "{:?}", o.failed);
        o.data_line
    };
    // Experiments 0 and 2 play the default physics, 1 and 3 rapier's (same seed for all).
    assert_eq!(line(&varied, 0), line(&plain, 0));
    assert_eq!(line(&varied, 2), line(&plain, 2));
    assert_eq!(line(&varied, 1), line(&rapier_only, 1));
    assert_eq!(line(&varied, 3), line(&rapier_only, 0));
    assert_ne!(line(&varied, 1), line(&plain, 1));
    // A bad extension fails the trial with a message, it does not panic the worker.
    for (ext, needle) in [
        (
            serde_json::json!({ EXT_PHYSICS: "default" }),
            "expected an array",
        ),
        (serde_json::json!({ EXT_PHYSICS: [3] }), "expected strings"),
        (
            serde_json::json!({ EXT_PHYSICS: ["armature_9"] }),
            "armature must be in",
        ),
    ] {
        let o = ex.run(&job(ext), &trial(0, 9));
        let why = o.failed.expect("a bad physics extension fails the trial");
        assert!(why.contains(needle), "{why}");
    }
    // The official server's experiments (session 14): the simulator's executor plays the
    // others and fails these with what to do, scored as the thesis's timeout.
    let served = job(serde_json::json!({ EXT_PHYSICS: ["default", "server"] }));
    assert_eq!(line(&served, 0), line(&plain, 0));
    let o = ex.run(&served, &trial(1, 9));
    let why = o
        .failed
        .expect("a server experiment fails on the simulator's executor");
    assert!(
        why.contains("experiment 1") && why.contains("--servers N"),
        "{why}"
    );
    assert_eq!(o.data_line, ExperimentData::failed().to_line());
}
