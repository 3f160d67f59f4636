//! The T1's trials on skillopt's T1 world: the skills crate's joint table against the sim's
//! model, the stand and the falls as physics facts, determinism, the prepared-state cache,
//! bad skills scored as failures, and the executor's robot dispatch.

use skillopt_net::{JobSpec, TrialExecutor, TrialSpec};
use skillopt_sim::t1::PREPARE_STAND;
use skillopt_sim::{T1Config, T1Model};
use skillopt_skills::t1::{T1_JOINTS, t1_joint_index};
use skillopt_skills::{Behavior, ExperimentData, wire};
use skillopt_trial::t1::{T1_PREPARE_TORSO_HEIGHT_M, t1_is_up, t1_yaw_deg};
use skillopt_trial::{Scenario, SimExecutor, T1TrialRunner, TrialInput};

const NOOP: &str = r#"<behavior robot="T1" name="Noop"><slot delta="0.2"/></behavior>"#;

fn repo_file(path: &str) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn t1(xml: &str) -> Behavior {
    Behavior::from_str(xml, "test.xml").expect("a T1 behaviour")
}

#[test]
fn the_skills_joint_table_is_the_sim_models() {
    let m = T1Model::builtin().unwrap();
    assert_eq!(m.joints().len(), T1_JOINTS.len());
    for (i, (mj, sj)) in m.joints().iter().zip(T1_JOINTS.iter()).enumerate() {
        assert_eq!(mj.name, sj.name, "joint {i}");
        assert_eq!(mj.effector, sj.effector, "joint {i}");
        assert_eq!(mj.range_rad, [sj.min_rad, sj.max_rad], "joint {i}");
        assert_eq!(
            PREPARE_STAND[i],
            (sj.prepare_rad, sj.prepare_kp, sj.prepare_kd),
            "joint {i}"
        );
        assert_eq!(t1_joint_index(&mj.name), Some(i));
    }
}

/// (torso forward axis world z, up axis world z) at the end of a trial.
fn end_pose(runner: &mut T1TrialRunner, b: &Behavior, s: Scenario, seed: u64) -> (f64, f64, f64) {
    let mut last = None;
    let r = runner.run_observed(&TrialInput::new(b, s, seed), &mut |v| {
        last = Some(v.world.perception().clone());
    });
    assert!(r.failed.is_none(), "{:?}", r.failed);
    let p = last.unwrap();
    let [w, x, y, z] = p.torso_quat_wxyz;
    let forward_z = 2.0 * (x * z - w * y);
    (forward_z, p.torso_up_z, p.torso_pos_m[2])
}

#[test]
fn the_stand_holds_the_prepare_height_and_the_falls_land_on_back_and_front() {
    let mut runner = T1TrialRunner::new(true).unwrap();
    let stand = t1(&repo_file("behaviors/t1/stand.xml"));
    for seed in 0..3 {
        let r = runner.run(&TrialInput::new(&stand, Scenario::Stand, seed));
        assert!(r.failed.is_none(), "{:?}", r.failed);
        assert!(r.upright && !r.data.fall);
        assert!(
            (r.torso_height_m - T1_PREPARE_TORSO_HEIGHT_M).abs() < 0.01,
            "seed {seed}: torso at {} m",
            r.torso_height_m
        );
        assert!(r.data.xdist_m.abs() < 0.02 && r.data.ydist_m.abs() < 0.02);
        // The standing measure (get_up_shaped's partial credit): standing throughout is ~1.
        let st = r.data.standing.expect("a T1 trial measures standing");
        assert!(st > 0.95 && st <= 1.0, "seed {seed}: stand's standing {st}");
    }
    let noop = t1(NOOP);
    for seed in 0..3 {
        // On the back the torso's forward axis points up; on the front, down.
        let (fwd, up, h) = end_pose(&mut runner, &noop, Scenario::GetUpBack, seed);
        assert!(
            fwd > 0.9 && up.abs() < 0.3 && h < 0.15,
            "back {seed}: {fwd} {up} {h}"
        );
        let (fwd, up, h) = end_pose(&mut runner, &noop, Scenario::GetUpFront, seed);
        assert!(
            fwd < -0.9 && up.abs() < 0.3 && h < 0.25,
            "front {seed}: {fwd} {up} {h}"
        );
        let r = runner.run(&TrialInput::new(&noop, Scenario::GetUpBack, seed));
        assert!(r.data.fall && !r.upright);
        // Lying from the skill's start through the hold: no partial credit, and the line
        // carries the measure.
        let st = r.data.standing.expect("a T1 trial measures standing");
        assert!(st < 0.01, "seed {seed}: lying's standing {st}");
        assert_eq!(
            ExperimentData::from_line(&r.data.to_line()).unwrap(),
            r.data
        );
    }
}

#[test]
fn trials_are_deterministic_seeded_and_the_cache_changes_nothing() {
    let noop = t1(NOOP);
    let mut a = T1TrialRunner::new(true).unwrap();
    let mut b = T1TrialRunner::new(true).unwrap();
    let mut lines = Vec::new();
    for seed in [3, 4] {
        let first = a.run(&TrialInput::new(&noop, Scenario::GetUpFront, seed));
        let cached = a.run(&TrialInput::new(&noop, Scenario::GetUpFront, seed));
        let played = b.run_observed(
            &TrialInput::new(&noop, Scenario::GetUpFront, seed),
            &mut |_| {},
        );
        assert_eq!(first, cached);
        assert_eq!(first, played);
        lines.push(first.data.to_line());
    }
    assert_eq!(a.prepared_hits(), 2);
    assert_ne!(lines[0], lines[1], "different seeds, different falls");
    // Without noise every seed is the same trial.
    let mut quiet = T1TrialRunner::new(false).unwrap();
    let r3 = quiet.run(&TrialInput::new(&noop, Scenario::GetUpBack, 3));
    let r4 = quiet.run(&TrialInput::new(&noop, Scenario::GetUpBack, 4));
    assert_eq!(r3, r4);
}

#[test]
fn a_skill_the_t1_cannot_play_fails_and_scores_as_a_timeout() {
    let nao = Behavior::from_str(
        r#"<behavior name="N" type="SlotBehavior"><slot delta="0.1"><move id="3" angle="2"/></slot></behavior>"#,
        "n.xml",
    )
    .unwrap();
    let mut runner = T1TrialRunner::new(true).unwrap();
    let r = runner.run(&TrialInput::new(&nao, Scenario::Stand, 1));
    assert!(
        r.failed.as_deref().unwrap().contains("not a T1"),
        "{:?}",
        r.failed
    );
    assert_eq!(r.data, ExperimentData::failed());
    let r = runner.run(&TrialInput::new(&t1(NOOP), Scenario::Kick, 1));
    assert!(
        r.failed.as_deref().unwrap().contains("ball"),
        "{:?}",
        r.failed
    );
    // The runner still works afterwards.
    let stand = t1(&repo_file("behaviors/t1/stand.xml"));
    assert!(
        runner
            .run(&TrialInput::new(&stand, Scenario::Stand, 1))
            .upright
    );
}

#[test]
fn the_up_rule_and_the_yaw() {
    assert!((t1_yaw_deg([0.0f64.cos(), 0.0, 0.0, 0.0]) - 0.0).abs() < 1e-12);
    let h = 30f64.to_radians() / 2.0;
    assert!((t1_yaw_deg([h.cos(), 0.0, 0.0, h.sin()]) - 30.0).abs() < 1e-9);
    let mut w = skillopt_sim::T1World::new(&Default::default()).unwrap();
    w.beam(0.0, 0.0, 0.0);
    assert!(t1_is_up(w.perception()), "beamed upright at 0.6735 m");
}

fn job(robot: Option<&str>, xml: &str, scenario: Scenario) -> JobSpec {
    let mut ext = serde_json::Map::new();
    if let Some(r) = robot {
        ext.insert("robot".into(), r.into());
    }
    JobSpec {
        job_id: "t1-test".into(),
        behavior_xml: xml.into(),
        robot_type: 0,
        scenario: scenario.to_string(),
        options: Default::default(),
        extension: serde_json::Value::Object(ext),
    }
}

#[test]
fn the_executor_runs_t1_jobs_and_refuses_a_mismatched_robot() {
    let ex = SimExecutor::new();
    let stand_xml = repo_file("behaviors/t1/stand.xml");
    let stand = t1(&stand_xml);
    let trial = TrialSpec {
        trial_id: 1,
        candidate: 0,
        experiment: 0,
        skill_wire: wire::encode(&stand),
        seed: 5,
    };
    let out = ex.run(&job(Some("t1"), &stand_xml, Scenario::Stand), &trial);
    assert!(out.failed.is_none(), "{:?}", out.failed);
    let mut runner = T1TrialRunner::new(true).unwrap();
    let direct = runner.run(&TrialInput::new(&stand, Scenario::Stand, 5));
    assert_eq!(out.data_line, direct.data.to_line());
    // A T1 behaviour in a Nao job, and an unknown robot.
    let out = ex.run(&job(None, &stand_xml, Scenario::Stand), &trial);
    assert!(
        out.failed
            .as_deref()
            .unwrap()
            .contains("written for the t1"),
        "{:?}",
        out.failed
    );
    let out = ex.run(&job(Some("k1"), &stand_xml, Scenario::Stand), &trial);
    assert!(
        out.failed.as_deref().unwrap().contains("unknown robot"),
        "{:?}",
        out.failed
    );
    // A T1-only physics variant term (session 11: `substeps_N`) plays in a T1 job as on a
    // runner of that physics, and fails a Nao job's trial, naming the term.
    let mut j = job(Some("t1"), &stand_xml, Scenario::Stand);
    j.extension["physics"] = serde_json::json!(["substeps_8"]);
    let out = ex.run(&j, &trial);
    assert!(out.failed.is_none(), "{:?}", out.failed);
    let mut cfg = T1Config::default();
    cfg.physics.substeps = 8;
    let direct = T1TrialRunner::with_config(true, cfg)
        .unwrap()
        .run(&TrialInput::new(&stand, Scenario::Stand, 5));
    assert_eq!(out.data_line, direct.data.to_line());
    let nao_xml = repo_file("behaviors/thesis/original/GetUpBack.xml");
    let nao = Behavior::from_str(&nao_xml, "GetUpBack.xml").unwrap();
    let mut j = job(None, &nao_xml, Scenario::GetUpBack);
    j.extension["physics"] = serde_json::json!(["substeps_8"]);
    let nao_trial = TrialSpec {
        skill_wire: wire::encode(&nao),
        ..trial.clone()
    };
    let out = ex.run(&j, &nao_trial);
    assert!(
        out.failed.as_deref().unwrap_or("").contains("substeps_8"),
        "{:?}",
        out.failed
    );
}

/// The committed optimized get-ups still get up on skillopt's T1 world: each on the same
/// handful of seeds, at least as often as measured when they were committed (trials are
/// pure functions of skill, scenario and seed, so a change in the count is a change in the
/// physics, the trial or the skill; docs/experiments.md, T1, has the 100-seed figures).
/// Seeds of the committed get-ups' check, and how many of them each got up on when it was
/// committed (`skillopt run FILE --robot t1 --scenario S --seed 0 --repeat 8`).
const GETUP_SEEDS: std::ops::Range<u64> = 0..8;
// Session 7's get-ups (get_up_shaped, docs/experiments.md "T1 get-ups, session 7"): back 8/8
// when committed (98/100 on fresh seeds), front 8/8 (90/100 on fresh seeds), on the rigid
// normal contacts of sessions 6-7 (`T1Physics::soft_normal` off; on the soft default they get
// up on 19/100 and 0/100). Session 8's back get-up on the soft default: 7/8 (95/100 on fresh
// seeds). Session 5's (getup_back_optimized.xml, getup_front_optimized.xml) fall on the
// session-6 physics.
const MIN_UP_BACK: usize = 8;
const MIN_UP_FRONT: usize = 8;
const MIN_UP_BACK_SOFT: usize = 7;
// Session 9's back get-up on its physics (soft normal contact and soft pyramidal friction,
// hard joint limits): 4/8 when committed (79/100 on fresh seeds).
const MIN_UP_BACK_FRIC: usize = 4;
// Session 11's back get-up on its physics (soft contacts, soft friction and soft joint limits,
// the pyramid's regularisation from the points' exact `A_n`): 4/8 when committed (64/100 on
// fresh seeds; 33/100 on the session-12 default with MuJoCo's diagApprox).
const MIN_UP_BACK_LIMIT: usize = 4;
// Session 12's back get-up on the default physics (session 11's with MuJoCo's contact
// diagApprox, `T1Physics::contact_diag_approx`): 5/8 when committed (87/100 on fresh seeds).
const MIN_UP_BACK_DIAG: usize = 5;

/// The physics a committed get-up was optimized on.
enum Physics {
    /// Sessions 6-7: rapier's rigid normal rows.
    Rigid,
    /// Session 8: patch 24's soft normal rows, rapier's friction.
    SoftNormal,
    /// Session 9: soft normal rows and soft pyramidal friction, rapier's hard joint limits
    /// (`T1Physics::soft_limits` off).
    SoftFriction,
    /// Session 11: soft normal rows, soft pyramidal friction, soft joint limits, the pyramid's
    /// `R` from the points' exact `A_n` (`T1Physics::contact_diag_approx` off).
    SoftLimits,
    /// Session 12's default: session 11's with the pyramid's `R` from MuJoCo's
    /// `body_invweight0`.
    Default,
}

#[test]
fn the_committed_optimized_get_ups_get_up_on_a_handful_of_seeds() {
    // Each on the physics it was optimized on: every one before session 11 with rapier's hard
    // joint limits (`T1Physics::soft_limits` off), every one before session 12 with the
    // pyramid's `R` from the points' exact `A_n` (`T1Physics::contact_diag_approx` off).
    let mut rigid = T1Config::default();
    rigid.physics.soft_normal = false;
    rigid.physics.soft_limits = false;
    let mut runner_rigid = T1TrialRunner::with_config(true, rigid).unwrap();
    // Session 8's soft get-up on its physics: patch 24's soft normal rows with rapier's
    // friction (`T1Physics::soft_friction` off; on the session-9 default it falls, as on the
    // server).
    let mut soft = T1Config::default();
    soft.physics.soft_friction = false;
    soft.physics.soft_limits = false;
    let mut runner_soft = T1TrialRunner::with_config(true, soft).unwrap();
    let mut fric = T1Config::default();
    fric.physics.soft_limits = false;
    fric.physics.contact_diag_approx = false;
    let mut runner_fric = T1TrialRunner::with_config(true, fric).unwrap();
    let mut limits = T1Config::default();
    limits.physics.contact_diag_approx = false;
    let mut runner_limits = T1TrialRunner::with_config(true, limits).unwrap();
    let mut runner_default = T1TrialRunner::new(true).unwrap();
    for (path, scenario, min_up, physics) in [
        (
            "behaviors/t1/getup_back_shaped.xml",
            Scenario::GetUpBack,
            MIN_UP_BACK,
            Physics::Rigid,
        ),
        (
            "behaviors/t1/getup_front_shaped.xml",
            Scenario::GetUpFront,
            MIN_UP_FRONT,
            Physics::Rigid,
        ),
        (
            "behaviors/t1/getup_back_soft.xml",
            Scenario::GetUpBack,
            MIN_UP_BACK_SOFT,
            Physics::SoftNormal,
        ),
        (
            "behaviors/t1/getup_back_fric.xml",
            Scenario::GetUpBack,
            MIN_UP_BACK_FRIC,
            Physics::SoftFriction,
        ),
        (
            "behaviors/t1/getup_back_limit.xml",
            Scenario::GetUpBack,
            MIN_UP_BACK_LIMIT,
            Physics::SoftLimits,
        ),
        (
            "behaviors/t1/getup_back_diag.xml",
            Scenario::GetUpBack,
            MIN_UP_BACK_DIAG,
            Physics::Default,
        ),
    ] {
        let runner = match physics {
            Physics::Rigid => &mut runner_rigid,
            Physics::SoftNormal => &mut runner_soft,
            Physics::SoftFriction => &mut runner_fric,
            Physics::SoftLimits => &mut runner_limits,
            Physics::Default => &mut runner_default,
        };
        let b = t1(&repo_file(path));
        let mut up = Vec::new();
        for seed in GETUP_SEEDS.clone() {
            let r = runner.run(&TrialInput::new(&b, scenario, seed));
            assert!(r.failed.is_none(), "{path} seed {seed}: {:?}", r.failed);
            assert_eq!(r.upright, !r.data.fall);
            // up_time: from the skill's first cycle to the cycle it stayed up from; within
            // the skill and the 2 s after it; none when it does not end up.
            match r.data.up_time_s {
                Some(t) => assert!(
                    r.upright && t > 0.0 && t <= r.data.time_s + 2.0 + 1e-9,
                    "{path} seed {seed}: up_time {t} with time {}",
                    r.data.time_s
                ),
                None => assert!(!r.upright, "{path} seed {seed}: up without an up_time"),
            }
            if r.upright {
                up.push(seed);
            }
        }
        assert!(
            up.len() >= min_up,
            "{path}: up on seeds {up:?} of {GETUP_SEEDS:?}, expected at least {min_up}"
        );
    }
}
