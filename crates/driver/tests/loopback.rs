//! The optimization driver end to end on loopback, with the deterministic math executor:
//! the result (every iteration's scores, the best candidate, the journal) must not depend
//! on how many workers ran the trials, on a worker dying mid-trial, on a remote worker
//! joining and leaving, or on the run being stopped and resumed.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use skillopt_driver::{
    BehaviorSource, DriveOptions, EndReason, IterationEvent, Observer, Run, RunDir, RunSetup,
    default_codec,
};
use skillopt_net::{
    Coordinator, CoordinatorOptions, Token, TrialExecutor, WorkerOptions, run_worker_with,
    spawn_local_workers,
};
use skillopt_output::RunResults;
use skillopt_testkit::{MathExecutor, StallingExecutor};

mod common;
use common::{
    Quiet, drive, drive_to_end, getupback_config, getupback_setup, options, runtime, tmpdir,
};

/// A small hill climb on GetUpBack: 1 + 6 iterations x 3 candidates x 3 experiments (the
/// population keys for ga and pso).
fn config_text(algorithm: &str) -> String {
    getupback_config(
        algorithm,
        "pop_size = 6\nn_elite = 2\np_mutate = 0.5\np_crossover = 0.2\n",
    )
}

fn setup(algorithm: &str) -> RunSetup {
    getupback_setup(&config_text(algorithm), "test.toml")
}

/// What must be identical between runs: the per-iteration records, the best, and every
/// trial's inputs and outputs (the journal).
#[derive(Debug, PartialEq)]
struct Outcome {
    records: Vec<skillopt_output::IterationRecord>,
    best: Option<(u64, u32, f64, Vec<f64>)>,
    journal: String,
    best_xml: String,
    trials_run: u64,
}

fn outcome_of(dir: &Path) -> Outcome {
    let results = RunResults::read(&dir.join(RunDir::RESULTS)).expect("results.json");
    let cp = skillopt_driver::Checkpoint::read(dir).expect("checkpoint");
    Outcome {
        records: results.iterations,
        best: cp.best.map(|b| (b.iteration, b.candidate, b.score, b.x)),
        journal: std::fs::read_to_string(dir.join(RunDir::JOURNAL)).unwrap(),
        best_xml: std::fs::read_to_string(dir.join("best-GetUpBack.xml")).unwrap(),
        trials_run: results.trials_run,
    }
}

/// Runs a fresh run to completion with `workers` local workers of one slot each.
fn run_plain(algorithm: &str, workers: usize, exec: MathExecutor) -> (PathBuf, Outcome) {
    let dir = tmpdir(&format!("{algorithm}-{workers}"));
    let run = Run::create(setup(algorithm), &dir, default_codec).unwrap();
    drive_to_end(run, Arc::new(exec), workers);
    let o = outcome_of(&dir);
    (dir, o)
}

#[test]
fn same_result_with_one_and_two_local_workers() {
    let (d1, one) = run_plain("hcr", 1, MathExecutor::default());
    let (d2, two) = run_plain("hcr", 2, MathExecutor::default());
    // 1 iteration for the original + 6 of 3 candidates, 3 experiments each.
    assert_eq!(one.records.len(), 7);
    assert_eq!(one.trials_run, 3 + 6 * 3 * 3);
    assert_eq!(one, two);
    // The optimizer made progress on the stand-in (the original is not the best).
    assert!(one.best.as_ref().unwrap().0 > 0, "{:?}", one.best);
    // The outputs a person opens are there.
    for f in [
        "score.png",
        "score.svg",
        "measure.png",
        "measure.svg",
        "trials.mcap",
    ] {
        assert!(d1.join(f).is_file(), "{f} missing");
    }
    let _ = std::fs::remove_dir_all(d1);
    let _ = std::fs::remove_dir_all(d2);
}

#[test]
fn population_method_is_worker_count_independent_too() {
    let (d1, one) = run_plain("ga", 1, MathExecutor::default());
    let (d2, two) = run_plain("ga", 2, MathExecutor::default());
    assert_eq!(one, two);
    let _ = std::fs::remove_dir_all(d1);
    let _ = std::fs::remove_dir_all(d2);
}

/// A worker that keeps its connection (heartbeats) but never finishes a trial: the
/// coordinator's trial timeout gives its trials to the other worker too, and the run
/// reaches the result of an undisturbed one instead of waiting forever.
#[test]
fn a_worker_that_never_finishes_its_trials_does_not_stall_the_run() {
    let (d0, reference) = run_plain("hcr", 1, MathExecutor::default());
    let dir = tmpdir("stall");
    // Holds each trial until released after the run (at most 120 s if the test fails).
    let stall = StallingExecutor::new(Duration::from_secs(120));
    let rt = runtime();
    rt.block_on(async {
        let opts = CoordinatorOptions {
            trial_timeout: Some(Duration::from_millis(300)),
            ..options()
        };
        let coord = Coordinator::bind("127.0.0.1:0", Token::generate(), opts)
            .await
            .unwrap();
        let stalled = spawn_local_workers(&coord, 1, 2, Arc::new(stall.clone()));
        let mut run = Run::create(setup("hcr"), &dir, default_codec).unwrap();
        let (_tx, rx) = tokio::sync::watch::channel(false);
        let mut quiet = Quiet;
        let drive = run.drive(&coord, DriveOptions::new(rx), &mut quiet);
        // The healthy worker joins once the stalling one holds trials of the first batch.
        let join_late = async {
            let deadline = std::time::Instant::now() + Duration::from_secs(60);
            while stall.trials_taken() == 0 {
                assert!(
                    std::time::Instant::now() < deadline,
                    "the stalling worker got no trial"
                );
                tokio::time::sleep(Duration::from_millis(5)).await;
            }
            spawn_local_workers(&coord, 1, 1, Arc::new(MathExecutor::default()))
        };
        let (end, good) = tokio::join!(drive, join_late);
        let end = end.unwrap();
        assert_eq!(end.reason, EndReason::Finished);
        stall.release();
        coord.shutdown();
        stalled.join().await;
        good.join().await;
    });
    assert!(stall.trials_taken() >= 1);
    assert_eq!(outcome_of(&dir), reference);
    let _ = std::fs::remove_dir_all(d0);
    let _ = std::fs::remove_dir_all(dir);
}

/// Spawns a remote worker at iteration 2 and stops it at iteration 4.
struct RemoteJoinsAndLeaves {
    addr: String,
    token: Token,
    exec: Arc<dyn TrialExecutor>,
    remote: Option<tokio::task::JoinHandle<()>>,
    joined: bool,
}

impl Observer for RemoteJoinsAndLeaves {
    fn on_iteration(&mut self, e: &IterationEvent) {
        if e.iterations_done == 2 {
            let mut o = WorkerOptions::new(self.addr.clone(), self.token.clone(), 2);
            o.name = "remote".into();
            let exec = self.exec.clone();
            self.remote = Some(tokio::spawn(async move {
                let _ = run_worker_with(o, exec).await;
            }));
            self.joined = true;
        }
        if e.iterations_done == 4
            && let Some(h) = self.remote.take()
        {
            h.abort();
        }
    }
}

#[test]
fn same_result_with_a_worker_killed_mid_trial_and_a_remote_joining_and_leaving() {
    let (d0, reference) = run_plain("hcr", 1, MathExecutor::default());
    let dir = tmpdir("faults");
    let rt = runtime();
    let stats = rt.block_on(async {
        let token = Token::generate();
        let coord = Coordinator::bind("127.0.0.1:0", token.clone(), options())
            .await
            .unwrap();
        // Slow enough trials that the killed worker surely holds one.
        let exec: Arc<dyn TrialExecutor> =
            Arc::new(MathExecutor::with_delay(Duration::from_millis(20)));
        let local = Arc::new(spawn_local_workers(&coord, 2, 1, exec.clone()));
        let mut stats = coord.watch_stats();
        let killer = {
            let local = local.clone();
            tokio::spawn(async move {
                // Both local workers hold a trial now: kill one of them. Early (after the first
                // result), while they are the only workers: once the remote joins (iteration 2)
                // two trials in flight may be local-1's and the remote's, and the killed worker
                // idle (seen under load: workers_lost_mid_trial 0).
                let _ = stats
                    .wait_for(|s| {
                        s.trials_completed >= 1
                            && s.workers_authenticated == 2
                            && s.trials_dispatched >= s.trials_completed + 2
                    })
                    .await;
                local.abort(0);
            })
        };
        let mut observer = RemoteJoinsAndLeaves {
            addr: coord.local_addr().to_string(),
            token,
            exec,
            remote: None,
            joined: false,
        };
        let mut run = Run::create(setup("hcr"), &dir, default_codec).unwrap();
        let (_tx, rx) = tokio::sync::watch::channel(false);
        run.drive(&coord, DriveOptions::new(rx), &mut observer)
            .await
            .unwrap();
        killer.await.unwrap();
        assert!(observer.joined);
        let stats = coord.stats();
        coord.shutdown();
        stats
    });
    assert!(stats.workers_lost_mid_trial >= 1, "{stats:?}");
    assert!(stats.trials_requeued >= 1, "{stats:?}");
    // local-0, local-1 and the remote one.
    assert!(stats.workers_authenticated >= 3, "{stats:?}");
    assert_eq!(outcome_of(&dir), reference);
    let _ = std::fs::remove_dir_all(d0);
    let _ = std::fs::remove_dir_all(dir);
}

/// Stops the run (as Ctrl-C does) while iteration `at` is being evaluated.
fn stop_mid_iteration(dir: &Path, at: u64) {
    let run = Run::create(setup("hcr"), dir, default_codec).unwrap();
    let exec = Arc::new(MathExecutor::with_delay(Duration::from_millis(5)));
    // Iteration 0 has 3 trials, the others 9: stop once part of iteration `at` is done.
    let threshold = 3 + 9 * (at - 1) + 4;
    let (reason, run) = drive(run, exec, 2, Some(threshold));
    assert_eq!(reason, EndReason::Stopped);
    assert_eq!(run.iterations_done(), at, "stopped inside iteration {at}");
}

fn resume_to_end(dir: &Path, workers: usize) {
    let run = Run::resume(dir, default_codec).unwrap();
    drive_to_end(run, Arc::new(MathExecutor::default()), workers);
}

#[test]
fn stopped_mid_iteration_and_resumed_equals_uninterrupted() {
    let (d0, reference) = run_plain("hcr", 2, MathExecutor::default());
    let dir = tmpdir("stop-resume");
    stop_mid_iteration(&dir, 3);
    // The interrupted run's outputs cover the completed iterations.
    let partial = RunResults::read(&dir.join(RunDir::RESULTS)).unwrap();
    assert_eq!(partial.iterations.len(), 3);
    assert_eq!(partial.iterations[..], reference.records[..3]);
    resume_to_end(&dir, 1);
    assert_eq!(outcome_of(&dir), reference);
    let _ = std::fs::remove_dir_all(d0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_torn_journal_tail_is_dropped_on_resume() {
    let (d0, reference) = run_plain("hcr", 1, MathExecutor::default());
    let dir = tmpdir("torn");
    stop_mid_iteration(&dir, 2);
    // A crash between the journal append and the checkpoint leaves an extra line.
    let mut j = std::fs::OpenOptions::new()
        .append(true)
        .open(dir.join(RunDir::JOURNAL))
        .unwrap();
    std::io::Write::write_all(&mut j, b"{\"iteration\": 2, \"candid").unwrap();
    drop(j);
    resume_to_end(&dir, 2);
    assert_eq!(outcome_of(&dir), reference);
    let _ = std::fs::remove_dir_all(d0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_directory_with_a_run_is_not_overwritten_and_resume_needs_a_checkpoint() {
    let (d0, _) = run_plain("hcr", 1, MathExecutor::default());
    let e = Run::create(setup("hcr"), &d0, default_codec).err().unwrap();
    assert!(e.to_string().contains("already holds a run"), "{e}");
    let empty = tmpdir("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let e = Run::resume(&empty, default_codec).err().unwrap();
    assert!(e.to_string().contains("checkpoint.json: not found"), "{e}");
    let _ = std::fs::remove_dir_all(d0);
    let _ = std::fs::remove_dir_all(empty);
}

#[test]
fn bad_inputs_are_reported_with_their_place() {
    let xml = || BehaviorSource::Text {
        name: "GetUpBack.xml".into(),
        xml: common::read("behaviors/thesis/original/GetUpBack.xml"),
    };
    let e = RunSetup::new("behavior = 3\n", "bad.toml", xml(), None, None, None).unwrap_err();
    assert!(e.to_string().starts_with("bad.toml:1:"), "{e}");
    let e = RunSetup::new(
        &config_text("hcr"),
        "t.toml",
        xml(),
        None,
        Some("newton"),
        None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("unknown algorithm"), "{e}");
    assert!(e.to_string().contains("cmaes"), "{e}");
    let e = RunSetup::new(
        &config_text("hcr"),
        "t.toml",
        BehaviorSource::FromConfig,
        None,
        None,
        None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("GetUpBack.xml"), "{e}");
    let e = RunSetup::new(
        &config_text("hcr"),
        "t.toml",
        BehaviorSource::Text {
            name: "broken.xml".into(),
            xml: "<behavior".into(),
        },
        None,
        None,
        None,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("broken.xml"), "{e}");
}
