//! A trial is a pure function of (behaviour, robot type, scenario, seed, noise), bit for bit,
//! whether run twice on one runner, on a fresh runner, on another thread or through the
//! `SimExecutor` of the worker network; and a trial that fails (non-finite skill values, a
//! panic mid-trial, a bad job) comes back failed with the thesis's timeout data while the
//! runner keeps producing the same bits for the next trial.

use skillopt_net::{JobOptions, JobSpec, TrialExecutor, TrialSpec};
use skillopt_skills::{Behavior, ExperimentData, wire};
use skillopt_trial::{Phase, Scenario, SimExecutor, TrialInput, TrialReport, TrialRunner};

const GETUP_BACK: &str = include_str!("../../../behaviors/thesis/original/GetUpBack.xml");
const SIDE_LEFT: &str = include_str!("../../../behaviors/thesis/original/SideLeft.xml");

fn bits(d: &ExperimentData) -> [u64; 7] {
    [
        d.time_s.to_bits(),
        u64::from(d.fall),
        d.xdist_m.to_bits(),
        d.ydist_m.to_bits(),
        d.direction_deg.to_bits(),
        d.bdistx_m.to_bits(),
        d.bdisty_m.to_bits(),
    ]
}

fn short_side_left() -> Behavior {
    Behavior::from_str(SIDE_LEFT, "SideLeft.xml").unwrap()
}

/// A short stand trial (the cheapest scenario that still moves: noise on, 1 s wait).
fn stand_input(b: &Behavior, seed: u64) -> TrialInput<'_> {
    let mut input = TrialInput::new(b, Scenario::Stand, seed);
    input.spec.wait_after_s = 0.5;
    input
}

fn side_input(b: &Behavior, seed: u64) -> TrialInput<'_> {
    let mut input = TrialInput::new(b, Scenario::SideLeft, seed);
    input.spec.cpg_duration_s = Some(1.0);
    input.spec.wait_after_s = 0.2;
    input
}

fn ok(r: &TrialReport) -> &ExperimentData {
    assert!(r.failed.is_none(), "trial failed: {:?}", r.failed);
    &r.data
}

#[test]
fn same_inputs_same_bits_on_one_runner_a_fresh_runner_and_another_thread() {
    let b = short_side_left();
    let mut runner = TrialRunner::new(0, true).unwrap();
    let a = runner.run(&side_input(&b, 7));
    // Another trial in between must not leave state behind.
    let other = runner.run(&side_input(&b, 8));
    let again = runner.run(&side_input(&b, 7));
    assert_eq!(bits(ok(&a)), bits(ok(&again)));
    assert_eq!(a.torso_height_m.to_bits(), again.torso_height_m.to_bits());
    // The noise really depends on the seed (otherwise "same bits" proves nothing).
    assert_ne!(bits(ok(&a)), bits(ok(&other)));

    let fresh = TrialRunner::new(0, true).unwrap().run(&side_input(&b, 7));
    assert_eq!(bits(ok(&a)), bits(ok(&fresh)));

    let b2 = b.clone();
    let threaded =
        std::thread::spawn(move || TrialRunner::new(0, true).unwrap().run(&side_input(&b2, 7)))
            .join()
            .unwrap();
    assert_eq!(bits(ok(&a)), bits(ok(&threaded)));
}

fn job(xml: &str, scenario: &str) -> JobSpec {
    JobSpec {
        job_id: "determinism".into(),
        behavior_xml: xml.into(),
        robot_type: 0,
        scenario: scenario.into(),
        options: JobOptions {
            max_sim_time_s: None,
            wait_after_s: Some(0.5),
        },
        extension: serde_json::Value::Null,
    }
}

fn trial(id: u64, seed: u64, wire: String) -> TrialSpec {
    TrialSpec {
        trial_id: id,
        candidate: 0,
        experiment: 0,
        seed,
        skill_wire: wire,
    }
}

#[test]
fn the_executor_gives_the_runners_bits_and_survives_failing_trials() {
    let b = Behavior::from_str(GETUP_BACK, "GetUpBack.xml").unwrap();
    let job = job(GETUP_BACK, "getup-back");
    let exec = SimExecutor::new();
    let good = trial(1, 3, wire::encode(&b));

    let first = exec.run(&job, &good);
    assert_eq!(first.trial_id, 1);
    assert!(first.failed.is_none(), "{:?}", first.failed);
    let data = ExperimentData::from_line(&first.data_line).unwrap();
    // Same as running the trial directly with the job's options.
    let mut input = TrialInput::new(&b, Scenario::GetUpBack, 3);
    input.spec.wait_after_s = 0.5;
    let direct = TrialRunner::new(0, true).unwrap().run(&input);
    assert_eq!(bits(&data), bits(ok(&direct)));

    // A candidate whose values are not numbers the physics can take: failed, timeout data.
    let nan_wire = wire::encode(&b).replacen("100", "NaN", 1);
    assert_ne!(nan_wire, wire::encode(&b));
    let nan = exec.run(&job, &trial(2, 3, nan_wire));
    assert!(nan.failed.is_some(), "a NaN angle must fail the trial");
    assert_eq!(
        ExperimentData::from_line(&nan.data_line).unwrap(),
        ExperimentData::failed()
    );

    // A wire string that does not fit the base behaviour.
    let bad = exec.run(&job, &trial(3, 3, "1 2 3".into()));
    assert!(
        bad.failed.as_deref().unwrap().contains("wire"),
        "{:?}",
        bad.failed
    );
    assert_eq!(
        ExperimentData::from_line(&bad.data_line).unwrap(),
        ExperimentData::failed()
    );

    // An unknown scenario names the known ones.
    let unknown = exec.run(&self::job(GETUP_BACK, "getup"), &good);
    assert!(
        unknown.failed.as_deref().unwrap().contains("getup-back"),
        "{:?}",
        unknown.failed
    );

    // And the executor still gives the same bits for the good trial.
    let after = exec.run(&job, &good);
    assert_eq!(after.data_line, first.data_line);
    assert!(after.failed.is_none());
}

#[test]
fn a_panic_mid_trial_fails_that_trial_and_the_next_is_unaffected() {
    let b = Behavior::from_str(SIDE_LEFT, "SideLeft.xml").unwrap();
    let mut runner = TrialRunner::new(0, true).unwrap();
    let reference = TrialRunner::new(0, true).unwrap().run(&side_input(&b, 11));

    // Panic in the middle of the skill (as a rapier panic would, from inside the loop).
    let mut cycles = 0;
    let r = runner.run_observed(&side_input(&b, 11), &mut |v| {
        if v.phase == Phase::Skill {
            cycles += 1;
            if cycles == 20 {
                panic!("injected fault at cycle 20");
            }
        }
    });
    assert_eq!(r.data, ExperimentData::failed());
    let why = r.failed.expect("failed");
    assert!(why.contains("injected fault"), "{why}");

    let next = runner.run(&side_input(&b, 11));
    assert_eq!(bits(ok(&next)), bits(ok(&reference)));
    // The world without ball was the one discarded; a stand trial works as well.
    let s = runner.run(&stand_input(&b, 1));
    assert!(s.failed.is_none(), "{:?}", s.failed);
}

#[test]
fn a_skill_with_a_non_finite_angle_fails_instead_of_poisoning_the_sim() {
    // The reader refuses `NaN`, but an optimizer's arithmetic can make one: set it directly.
    let xml = r#"<behavior name="Bad" type="SlotBehavior">
  <slot delta="0.2"><move id="6" angle="10"/></slot>
</behavior>"#;
    let mut b = Behavior::from_str(xml, "bad.xml").unwrap();
    match &mut b.kind {
        skillopt_skills::BehaviorKind::Slot(s) => s.slots[0].moves[0].angle_deg.value = f64::NAN,
        _ => unreachable!(),
    }
    let mut runner = TrialRunner::new(0, false).unwrap();
    let r = runner.run(&stand_input(&b, 0));
    assert_eq!(r.data, ExperimentData::failed());
    assert!(r.failed.unwrap().contains("non-finite"));
    let good = short_side_left();
    let a = runner.run(&stand_input(&good, 0));
    let b2 = TrialRunner::new(0, false)
        .unwrap()
        .run(&stand_input(&good, 0));
    assert_eq!(bits(ok(&a)), bits(ok(&b2)));
}

/// Trials of one seed share the preparation (fall, settling) through the runner's cache; a
/// trial that starts from the cached state gives the same bits as one that plays it.
#[test]
fn a_cached_preparation_gives_the_same_bits_as_playing_it() {
    let b = Behavior::from_str(GETUP_BACK, "GetUpBack.xml").unwrap();
    let input = |seed| {
        let mut i = TrialInput::new(&b, Scenario::GetUpBack, seed);
        i.spec.wait_after_s = 0.5;
        i
    };
    let mut cached = TrialRunner::new(0, true).unwrap();
    let first = cached.run(&input(11));
    assert_eq!(cached.prepared_hits(), 0);
    let _other_seed = cached.run(&input(12));
    let hit = cached.run(&input(11));
    assert_eq!(
        cached.prepared_hits(),
        1,
        "the second trial of seed 11 restores"
    );

    // run_observed never uses the cache: it plays the fall and settling every time.
    let mut played = TrialRunner::new(0, true).unwrap();
    let reference = played.run_observed(&input(11), &mut |_| {});
    assert_eq!(played.prepared_hits(), 0);
    for r in [&first, &hit] {
        assert_eq!(bits(ok(r)), bits(ok(&reference)));
        assert_eq!(r.prepare_s.to_bits(), reference.prepare_s.to_bits());
        assert_eq!(r.settled, reference.settled);
        assert_eq!(
            r.torso_height_m.to_bits(),
            reference.torso_height_m.to_bits()
        );
    }
    assert!(
        reference.prepare_s > 0.5,
        "the fall was played: {}",
        reference.prepare_s
    );
}

/// Runners on different threads that share a `PreparedCache` (as `SimExecutor`'s do) play a
/// seed's preparation once between them, with the same bits as playing it.
#[test]
fn runners_sharing_a_prepared_cache_play_each_seed_once() {
    use skillopt_trial::PreparedCache;
    let b = Behavior::from_str(GETUP_BACK, "GetUpBack.xml").unwrap();
    let cache = PreparedCache::default();
    let mut a = TrialRunner::with_prepared_cache(0, true, cache.clone()).unwrap();
    let mut input = TrialInput::new(&b, Scenario::GetUpBack, 21);
    input.spec.wait_after_s = 0.5;
    let first = a.run(&input);
    assert_eq!(a.prepared_hits(), 0);
    let b2 = b.clone();
    let (hits, other) = std::thread::spawn(move || {
        let mut r = TrialRunner::with_prepared_cache(0, true, cache).unwrap();
        let mut input = TrialInput::new(&b2, Scenario::GetUpBack, 21);
        input.spec.wait_after_s = 0.5;
        let rep = r.run(&input);
        (r.prepared_hits(), rep)
    })
    .join()
    .unwrap();
    assert_eq!(hits, 1, "the second runner restored the first one's state");
    assert_eq!(bits(ok(&first)), bits(ok(&other)));
    assert_eq!(first.prepare_s.to_bits(), other.prepare_s.to_bits());
}
