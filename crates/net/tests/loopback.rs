//! The coordinator and workers on loopback: correctness, faults, hostile peers.
//! Every wait is bounded by `within` (an upper bound, never a pacing sleep); the
//! order of events is driven by channels from inside the executors.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use skillopt_net::auth;
use skillopt_net::frame::{self, DEFAULT_MAX_FRAME_BYTES, HANDSHAKE_MAX_FRAME_BYTES};
use skillopt_net::proto::{PROTOCOL_NAME, PROTOCOL_VERSION, ToCoordinator, ToWorker};
use skillopt_net::{
    Coordinator, CoordinatorOptions, CoordinatorStats, JobSpec, Token, TrialExecutor, TrialOutcome,
    TrialSpec, WorkerError, WorkerOptions, run_worker, run_worker_with, spawn_local_workers,
};
use skillopt_skills::ExperimentData;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::mpsc;

/// Upper bound for any single wait in these tests.
const BOUND: Duration = Duration::from_secs(30);

async fn within<F: std::future::Future>(what: &str, f: F) -> F::Output {
    tokio::time::timeout(BOUND, f)
        .await
        .unwrap_or_else(|_| panic!("{what}: not done within {BOUND:?}"))
}

fn fast_options() -> CoordinatorOptions {
    CoordinatorOptions {
        heartbeat_interval: Duration::from_millis(50),
        silence_timeout: Duration::from_secs(1),
        handshake_timeout: Duration::from_millis(500),
        ..CoordinatorOptions::default()
    }
}

fn job() -> JobSpec {
    JobSpec {
        job_id: "test-run".into(),
        behavior_xml: "<behavior/>".into(),
        robot_type: 2,
        scenario: "rotate".into(),
        options: Default::default(),
        extension: serde_json::json!({"k": 1}),
    }
}

fn fnv1a(bytes: impl IntoIterator<Item = u8>, mut h: u64) -> u64 {
    for b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x100_0000_01b3);
    }
    h
}

/// The stand-in trial: experiment data as a pure function of the job and the spec.
/// Trials whose id is 3 mod 7 panic (a crashing trial must not crash the worker).
fn math_trial(job: &JobSpec, t: &TrialSpec) -> TrialOutcome {
    if t.trial_id % 7 == 3 {
        panic!("diverged on purpose in trial {}", t.trial_id);
    }
    let h = fnv1a(
        job.scenario.bytes().chain(t.skill_wire.bytes()),
        0xcbf2_9ce4_8422_2325 ^ t.seed,
    );
    let h = fnv1a([job.robot_type], h);
    let d = ExperimentData {
        time_s: (h % 10_000) as f64 / 1000.0,
        fall: h >> 63 == 1,
        xdist_m: ((h >> 8) % 2000) as f64 / 1000.0 - 1.0,
        ydist_m: ((h >> 20) % 2000) as f64 / 1000.0 - 1.0,
        direction_deg: ((h >> 32) % 360) as f64,
        bdistx_m: 0.0,
        bdisty_m: 0.0,
        standing: None,
        up_time_s: None,
    };
    TrialOutcome {
        trial_id: t.trial_id,
        data_line: d.to_line(),
        failed: None,
    }
}

/// What any correct run of `trials` must return: computed directly, no network.
fn reference(trials: &[TrialSpec]) -> Vec<TrialOutcome> {
    let exec: &dyn TrialExecutor = &math_trial;
    trials
        .iter()
        .map(|t| skillopt_net::run_trial_caught(exec, &job(), t))
        .collect()
}

fn specs(n: u64, first_id: u64) -> Vec<TrialSpec> {
    (first_id..first_id + n)
        .map(|i| TrialSpec {
            trial_id: i,
            candidate: i / 4,
            experiment: (i % 4) as u32,
            seed: 1000 + i * 17,
            skill_wire: format!("{} 0.25 -1.5\n{} 3 4", i % 5, i % 3),
        })
        .collect()
}

async fn coordinator() -> Arc<Coordinator> {
    let c = Coordinator::bind("127.0.0.1:0", Token::generate(), fast_options())
        .await
        .unwrap();
    c.set_job(job());
    Arc::new(c)
}

async fn wait_stats(
    c: &Coordinator,
    what: &str,
    pred: impl FnMut(&CoordinatorStats) -> bool,
) -> CoordinatorStats {
    let mut rx = c.watch_stats();
    within(what, rx.wait_for(pred))
        .await
        .expect("stats channel open")
        .clone()
}

/// An executor that reports each trial it starts and, while `gate` is closed,
/// holds it (bounded by BOUND): a worker "busy mid-trial" on demand.
struct Gated {
    started: mpsc::UnboundedSender<u64>,
    gate: Arc<(Mutex<bool>, Condvar)>,
    runs: AtomicUsize,
}

impl Gated {
    fn new() -> (Arc<Self>, mpsc::UnboundedReceiver<u64>) {
        let (tx, rx) = mpsc::unbounded_channel();
        (
            Arc::new(Self {
                started: tx,
                gate: Arc::new((Mutex::new(false), Condvar::new())),
                runs: AtomicUsize::new(0),
            }),
            rx,
        )
    }
    fn open(&self) {
        *self.gate.0.lock().unwrap() = true;
        self.gate.1.notify_all();
    }
}

impl TrialExecutor for Gated {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let _ = self.started.send(trial.trial_id);
        let (lock, cv) = &*self.gate;
        let open = lock.lock().unwrap();
        drop(cv.wait_timeout_while(open, BOUND, |open| !*open).unwrap());
        self.runs.fetch_add(1, Ordering::SeqCst);
        math_trial(job, trial)
    }
}

/// Counts the trials it ran.
struct Counting {
    runs: AtomicUsize,
    done: mpsc::UnboundedSender<u64>,
}

impl TrialExecutor for Counting {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        self.runs.fetch_add(1, Ordering::SeqCst);
        let out = math_trial(job, trial);
        let _ = self.done.send(trial.trial_id);
        out
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn two_local_workers_evaluate_batches_in_input_order() {
    let c = coordinator().await;
    let local = spawn_local_workers(&c, 2, 1, Arc::new(math_trial));
    // Ids are not sorted and repeat nothing: outcomes follow the input order.
    let mut batch = specs(30, 0);
    batch.reverse();
    let got = within("batch 1", c.evaluate(batch.clone())).await;
    assert_eq!(got, reference(&batch));
    let failed: Vec<u64> = got
        .iter()
        .filter(|o| o.failed.is_some())
        .map(|o| o.trial_id)
        .collect();
    assert_eq!(
        failed,
        vec![24, 17, 10, 3],
        "the panicking trials come back failed"
    );
    assert!(
        got.iter()
            .find(|o| o.trial_id == 10)
            .unwrap()
            .failed
            .as_ref()
            .unwrap()
            .contains("diverged on purpose in trial 10")
    );
    // The workers survived the panics and serve a second batch.
    let batch2 = specs(9, 100);
    assert_eq!(
        within("batch 2", c.evaluate(batch2.clone())).await,
        reference(&batch2)
    );
    let s = c.stats();
    assert_eq!(
        (s.trials_completed, s.trials_dispatched, s.trials_requeued),
        (39, 39, 0)
    );
    assert_eq!(s.workers_connected, 2);
    assert!(
        within("empty batch", c.evaluate(Vec::new()))
            .await
            .is_empty()
    );
    c.shutdown();
    for r in within("workers exit", local.join()).await {
        assert!(matches!(r, Some(Ok(()))), "worker ended with {r:?}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn worker_killed_mid_trial_loses_nothing() {
    let c = coordinator().await;
    let (gated, mut started) = Gated::new();
    let doomed = spawn_local_workers(&c, 1, 2, gated.clone());
    let batch = specs(12, 0);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    // Both slots of the doomed worker are busy, then it dies.
    within("doomed worker starts", started.recv())
        .await
        .unwrap();
    within("doomed worker starts", started.recv())
        .await
        .unwrap();
    doomed.abort(0);
    wait_stats(&c, "loss noticed", |s| {
        s.workers_lost_mid_trial == 1 && s.workers_connected == 0
    })
    .await;
    let (tx, _rx) = mpsc::unbounded_channel();
    let survivor = Arc::new(Counting {
        runs: AtomicUsize::new(0),
        done: tx,
    });
    let _rescue = spawn_local_workers(&c, 1, 1, survivor.clone());
    let got = within("run completes", run).await.unwrap();
    assert_eq!(got, reference(&batch), "equal to the fault-free result");
    assert_eq!(
        survivor.runs.load(Ordering::SeqCst),
        12,
        "the survivor re-ran the two lost trials"
    );
    assert_eq!(c.stats().trials_requeued, 2);
    gated.open();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn remote_worker_joins_mid_run_and_leaves() {
    let c = coordinator().await;
    let (local_exec, mut local_started) = Gated::new();
    let _local = spawn_local_workers(&c, 1, 1, local_exec.clone());
    let batch = specs(10, 0);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    within("local worker busy", local_started.recv())
        .await
        .unwrap();
    // A "remote" worker: a separate run_worker, as `skillopt-worker --connect` runs it.
    let (done_tx, mut remote_done) = mpsc::unbounded_channel();
    let remote_exec = Arc::new(Counting {
        runs: AtomicUsize::new(0),
        done: done_tx,
    });
    let remote = tokio::spawn(run_worker(
        c.local_addr().to_string(),
        c.token().clone(),
        2,
        remote_exec.clone(),
    ));
    // The remote takes work while the local worker is held, then the local goes on.
    within("remote ran a trial", remote_done.recv())
        .await
        .unwrap();
    local_exec.open();
    let got = within("batch with remote", run).await.unwrap();
    assert_eq!(got, reference(&batch));
    let remote_runs = remote_exec.runs.load(Ordering::SeqCst);
    let local_runs = local_exec.runs.load(Ordering::SeqCst);
    assert!(
        remote_runs >= 1 && local_runs >= 1,
        "remote {remote_runs}, local {local_runs}"
    );
    assert_eq!(remote_runs + local_runs, 10, "every trial ran exactly once");
    assert_eq!(c.stats().workers_connected, 2);
    // The remote leaves (its process is killed while idle); the run goes on without it.
    remote.abort();
    wait_stats(&c, "remote gone", |s| s.workers_connected == 1).await;
    let batch2 = specs(6, 50);
    assert_eq!(
        within("batch after leave", c.evaluate(batch2.clone())).await,
        reference(&batch2)
    );
    assert_eq!(
        remote_exec.runs.load(Ordering::SeqCst),
        remote_runs,
        "nothing went to the departed worker"
    );
}

/// Reads the challenge as a raw peer and returns the coordinator's nonce.
async fn read_challenge(s: &mut TcpStream) -> Vec<u8> {
    let m: ToWorker = within(
        "challenge",
        frame::read_message(s, HANDSHAKE_MAX_FRAME_BYTES),
    )
    .await
    .unwrap();
    let ToWorker::Challenge {
        protocol,
        version,
        coordinator_nonce,
    } = m
    else {
        panic!("expected challenge, got {m:?}")
    };
    assert_eq!(
        (protocol.as_str(), version),
        (PROTOCOL_NAME, PROTOCOL_VERSION)
    );
    auth::hex_decode(&coordinator_nonce).unwrap()
}

/// True when the peer closed the connection (EOF or reset) within the bound.
async fn closed_by_peer(s: &mut TcpStream) -> bool {
    let mut buf = [0u8; 4096];
    within("peer closes", async {
        loop {
            match s.read(&mut buf).await {
                Ok(0) | Err(_) => return true,
                Ok(_) => continue, // e.g. a reject message before the close
            }
        }
    })
    .await
}

/// A raw peer that completes the handshake honestly, as a worker would.
async fn authenticated_raw_worker(c: &Coordinator, threads: u32) -> TcpStream {
    let mut s = TcpStream::connect(c.local_addr()).await.unwrap();
    let c_nonce = read_challenge(&mut s).await;
    let w_nonce = auth::new_nonce();
    let hello = ToCoordinator::Hello {
        version: PROTOCOL_VERSION,
        worker_nonce: auth::hex_encode(&w_nonce),
        proof: c.token().worker_proof(&c_nonce, &w_nonce),
        threads,
        name: "raw".into(),
    };
    frame::write_message(&mut s, &hello, HANDSHAKE_MAX_FRAME_BYTES)
        .await
        .unwrap();
    let m: ToWorker = within(
        "welcome",
        frame::read_message(&mut s, HANDSHAKE_MAX_FRAME_BYTES),
    )
    .await
    .unwrap();
    let ToWorker::Welcome { proof, .. } = m else {
        panic!("expected welcome, got {m:?}")
    };
    assert!(
        c.token().verify_coordinator(&c_nonce, &w_nonce, &proof),
        "the coordinator proves itself"
    );
    s
}

/// Requests one slot and reads frames until a trial arrives; returns its ticket and spec.
async fn take_one_trial(s: &mut TcpStream) -> (u64, TrialSpec) {
    frame::write_message(
        s,
        &ToCoordinator::Request { slots: 1 },
        DEFAULT_MAX_FRAME_BYTES,
    )
    .await
    .unwrap();
    within("a trial", async {
        loop {
            match frame::read_message::<_, ToWorker>(s, DEFAULT_MAX_FRAME_BYTES)
                .await
                .unwrap()
            {
                ToWorker::Trial { ticket, trial, .. } => return (ticket, trial),
                ToWorker::Job { job: j, .. } => {
                    assert_eq!(j, job(), "the job arrives intact before its trials")
                }
                ToWorker::Heartbeat => {}
                other => panic!("unexpected {other:?}"),
            }
        }
    })
    .await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hostile_peers_are_closed_and_change_nothing() {
    let c = coordinator().await;
    let addr = c.local_addr();
    let _honest = spawn_local_workers(&c, 1, 2, Arc::new(math_trial));

    // Garbage: an HTTP request. Its first 4 bytes read as a 1.2 GB length prefix.
    let garbage = tokio::spawn(async move {
        let mut s = TcpStream::connect(addr).await.unwrap();
        read_challenge(&mut s).await;
        s.write_all(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
            .await
            .unwrap();
        closed_by_peer(&mut s).await
    });
    // A well-framed frame that is not a message.
    let malformed = tokio::spawn(async move {
        let mut s = TcpStream::connect(addr).await.unwrap();
        read_challenge(&mut s).await;
        frame::write_frame(&mut s, b"{\"type\":\"hello\",\"version\":", 100)
            .await
            .unwrap();
        closed_by_peer(&mut s).await
    });
    // Never answers the challenge.
    let mute = tokio::spawn(async move {
        let mut s = TcpStream::connect(addr).await.unwrap();
        read_challenge(&mut s).await;
        closed_by_peer(&mut s).await
    });
    // A future protocol version: told why, then closed.
    let future = tokio::spawn(async move {
        let mut s = TcpStream::connect(addr).await.unwrap();
        read_challenge(&mut s).await;
        let hello = ToCoordinator::Hello {
            version: 99,
            worker_nonce: auth::hex_encode(&auth::new_nonce()),
            proof: String::new(),
            threads: 1,
            name: "future".into(),
        };
        frame::write_message(&mut s, &hello, HANDSHAKE_MAX_FRAME_BYTES)
            .await
            .unwrap();
        let m: ToWorker = frame::read_message(&mut s, HANDSHAKE_MAX_FRAME_BYTES)
            .await
            .unwrap();
        let ToWorker::Reject { reason } = m else {
            panic!("expected reject, got {m:?}")
        };
        assert!(reason.contains("version 99"), "{reason}");
        closed_by_peer(&mut s).await
    });
    // The wrong token: the real worker code gets a clear, fatal error.
    let wrong = run_worker(
        addr.to_string(),
        Token::new("not-the-token").unwrap(),
        1,
        Arc::new(math_trial),
    );
    match within("wrong token refused", wrong).await {
        Err(WorkerError::Rejected { reason, .. }) => assert_eq!(reason, "wrong token"),
        other => panic!("expected Rejected, got {other:?}"),
    }
    for (name, t) in [
        ("garbage", garbage),
        ("malformed", malformed),
        ("mute", mute),
        ("future", future),
    ] {
        assert!(within(name, t).await.unwrap(), "{name} peer was closed");
    }
    let s = wait_stats(&c, "five rejections", |s| s.connections_rejected == 5).await;
    assert_eq!(s.handshake_timeouts, 1, "only the mute peer timed out");
    assert_eq!(s.workers_authenticated, 1, "only the honest worker got in");

    let batch = specs(20, 0);
    assert_eq!(
        within("batch", c.evaluate(batch.clone())).await,
        reference(&batch)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn worker_that_takes_a_trial_and_goes_silent_is_dropped_and_its_trial_requeued() {
    let c = coordinator().await;
    let mut silent = authenticated_raw_worker(&c, 1).await;
    let batch = specs(5, 0);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    let (_ticket, taken) = take_one_trial(&mut silent).await;
    assert_eq!(taken, batch[0], "the first trial went to the silent worker");
    // From here the raw worker sends nothing; an honest worker joins.
    let _honest = spawn_local_workers(&c, 1, 1, Arc::new(math_trial));
    let got = within("run completes", run).await.unwrap();
    assert_eq!(got, reference(&batch));
    let s = c.stats();
    assert_eq!(
        (
            s.silent_workers_dropped,
            s.trials_requeued,
            s.workers_lost_mid_trial
        ),
        (1, 1, 1)
    );
    assert!(
        closed_by_peer(&mut silent).await,
        "the silent worker's connection was closed"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn oversized_frame_after_auth_closes_only_that_connection() {
    let c = coordinator().await;
    let mut big = authenticated_raw_worker(&c, 1).await;
    let batch = specs(4, 0);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    let _ = take_one_trial(&mut big).await;
    // A 2 MiB frame announced (cap 1 MiB): refused from the header alone.
    big.write_all(&(2u32 << 20).to_be_bytes()).await.unwrap();
    assert!(closed_by_peer(&mut big).await);
    wait_stats(&c, "protocol error counted", |s| {
        s.protocol_errors == 1 && s.trials_requeued == 1
    })
    .await;
    let _honest = spawn_local_workers(&c, 1, 1, Arc::new(math_trial));
    assert_eq!(
        within("run completes", run).await.unwrap(),
        reference(&batch)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn first_result_wins_and_duplicates_are_ignored() {
    let c = coordinator().await;
    let mut w = authenticated_raw_worker(&c, 1).await;
    let batch = specs(1, 42);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    let (ticket, _) = take_one_trial(&mut w).await;
    // The outcome's own trial_id is not trusted: the coordinator's spec decides.
    let first = TrialOutcome {
        trial_id: 999,
        data_line: "1 0 0.5 0 90 0 0".into(),
        failed: None,
    };
    let second = TrialOutcome {
        trial_id: 42,
        data_line: "2 1 0 0 0 0 0".into(),
        failed: None,
    };
    for o in [&first, &second] {
        let m = ToCoordinator::Result {
            ticket,
            outcome: o.clone(),
        };
        frame::write_message(&mut w, &m, DEFAULT_MAX_FRAME_BYTES)
            .await
            .unwrap();
    }
    let m = ToCoordinator::Result {
        ticket: ticket + 1000,
        outcome: second.clone(),
    };
    frame::write_message(&mut w, &m, DEFAULT_MAX_FRAME_BYTES)
        .await
        .unwrap();
    let got = within("run completes", run).await.unwrap();
    assert_eq!(
        got,
        vec![TrialOutcome {
            trial_id: 42,
            ..first
        }]
    );
    let s = wait_stats(&c, "duplicates counted", |s| s.duplicate_results == 2).await;
    assert_eq!(s.trials_completed, 1);
}

/// A fake coordinator on a raw listener: challenges with `version`, and answers the
/// hello with a welcome proven by `token`.
async fn fake_coordinator(
    version: u32,
    token: Token,
) -> (String, tokio::task::JoinHandle<Option<ToCoordinator>>) {
    let l = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = l.local_addr().unwrap().to_string();
    let h = tokio::spawn(async move {
        let (mut s, _) = l.accept().await.unwrap();
        let c_nonce = auth::new_nonce();
        let ch = ToWorker::Challenge {
            protocol: PROTOCOL_NAME.into(),
            version,
            coordinator_nonce: auth::hex_encode(&c_nonce),
        };
        frame::write_message(&mut s, &ch, 4096).await.unwrap();
        let Ok(ToCoordinator::Hello { worker_nonce, .. }) = frame::read_message(&mut s, 4096).await
        else {
            return None;
        };
        let w_nonce = auth::hex_decode(&worker_nonce).unwrap();
        let welcome = ToWorker::Welcome {
            proof: token.coordinator_proof(&c_nonce, &w_nonce),
            heartbeat_interval_ms: 50,
            silence_timeout_ms: 1000,
            max_frame_bytes: DEFAULT_MAX_FRAME_BYTES,
        };
        frame::write_message(&mut s, &welcome, 4096).await.unwrap();
        // What does the worker do next? (None: it hung up.)
        frame::read_message(&mut s, DEFAULT_MAX_FRAME_BYTES)
            .await
            .ok()
    });
    (addr, h)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn worker_refuses_a_coordinator_that_cannot_prove_the_token() {
    let token = Token::new("ours").unwrap();
    let (addr, fake) = fake_coordinator(PROTOCOL_VERSION, Token::new("theirs").unwrap()).await;
    match within(
        "impostor refused",
        run_worker(addr.clone(), token.clone(), 1, Arc::new(math_trial)),
    )
    .await
    {
        Err(WorkerError::CoordinatorNotAuthenticated { addr: a }) => assert_eq!(a, addr),
        other => panic!("expected CoordinatorNotAuthenticated, got {other:?}"),
    }
    assert_eq!(
        within("fake ends", fake).await.unwrap(),
        None,
        "the worker hung up without asking for work"
    );

    let (addr, fake) = fake_coordinator(PROTOCOL_VERSION + 1, token.clone()).await;
    let e = within(
        "version refused",
        run_worker(addr.clone(), token, 1, Arc::new(math_trial)),
    )
    .await
    .unwrap_err();
    assert!(
        matches!(e, WorkerError::VersionMismatch { theirs, ours, .. } if theirs == ours + 1),
        "{e:?}"
    );
    fake.abort();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn worker_reconnects_after_losing_the_connection_and_exits_on_shutdown() {
    let token = Token::generate();
    let l = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = l.local_addr().unwrap().to_string();
    let worker = tokio::spawn(run_worker(
        addr.clone(),
        token.clone(),
        3,
        Arc::new(math_trial),
    ));
    let mut requests_per_session = Vec::new();
    for session in 0..2 {
        let (mut s, _) = within("worker (re)connects", l.accept()).await.unwrap();
        let c_nonce = auth::new_nonce();
        let ch = ToWorker::Challenge {
            protocol: PROTOCOL_NAME.into(),
            version: PROTOCOL_VERSION,
            coordinator_nonce: auth::hex_encode(&c_nonce),
        };
        frame::write_message(&mut s, &ch, 4096).await.unwrap();
        let m: ToCoordinator = within("hello", frame::read_message(&mut s, 4096))
            .await
            .unwrap();
        let ToCoordinator::Hello {
            worker_nonce,
            proof,
            threads,
            ..
        } = m
        else {
            panic!("{m:?}")
        };
        let w_nonce = auth::hex_decode(&worker_nonce).unwrap();
        assert!(token.verify_worker(&c_nonce, &w_nonce, &proof));
        assert_eq!(threads, 3);
        let welcome = ToWorker::Welcome {
            proof: token.coordinator_proof(&c_nonce, &w_nonce),
            heartbeat_interval_ms: 50,
            silence_timeout_ms: 5000,
            max_frame_bytes: DEFAULT_MAX_FRAME_BYTES,
        };
        frame::write_message(&mut s, &welcome, 4096).await.unwrap();
        // Pull: the worker asks for one slot per thread.
        let mut slots = 0;
        while slots < 3 {
            match within(
                "requests",
                frame::read_message::<_, ToCoordinator>(&mut s, DEFAULT_MAX_FRAME_BYTES),
            )
            .await
            .unwrap()
            {
                ToCoordinator::Request { slots: n } => slots += n,
                ToCoordinator::Heartbeat { running } => assert!(running.is_empty()),
                other => panic!("{other:?}"),
            }
        }
        requests_per_session.push(slots);
        if session == 0 {
            drop(s); // connection lost without a shutdown: the worker must come back
        } else {
            frame::write_message(&mut s, &ToWorker::Shutdown, 4096)
                .await
                .unwrap();
        }
    }
    assert_eq!(
        requests_per_session,
        vec![3, 3],
        "a fresh session asks for all free slots again"
    );
    assert!(matches!(
        within("worker exits", worker).await.unwrap(),
        Ok(())
    ));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn unreachable_coordinator_ends_with_a_clear_error() {
    // A port that was free a moment ago and has no listener now.
    let addr = TcpListener::bind("127.0.0.1:0")
        .await
        .unwrap()
        .local_addr()
        .unwrap()
        .to_string();
    let mut o = WorkerOptions::new(addr.clone(), Token::generate(), 1);
    o.initial_backoff = Duration::from_millis(10);
    o.max_backoff = Duration::from_millis(40);
    o.give_up_after = Some(Duration::from_millis(300));
    let e = within("gives up", run_worker_with(o, Arc::new(math_trial)))
        .await
        .unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, WorkerError::Unreachable { .. }), "{e:?}");
    assert!(
        msg.contains(&addr) && msg.contains("could not reach"),
        "{msg}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn evaluate_without_a_job_fails_every_trial_clearly() {
    let c = Coordinator::bind("127.0.0.1:0", Token::generate(), fast_options())
        .await
        .unwrap();
    let got = within("no job", c.evaluate(specs(2, 0))).await;
    assert_eq!(got.len(), 2);
    assert!(
        got.iter()
            .all(|o| o.failed.as_deref().unwrap().contains("set_job"))
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn overdue_trial_on_a_live_worker_is_given_to_another_and_the_late_twin_ignored() {
    let options = CoordinatorOptions {
        trial_timeout: Some(Duration::from_millis(300)),
        ..fast_options()
    };
    let c = Arc::new(
        Coordinator::bind("127.0.0.1:0", Token::generate(), options)
            .await
            .unwrap(),
    );
    c.set_job(job());
    // This worker heartbeats normally but hangs inside its trial.
    let (hung, mut hung_started) = Gated::new();
    let _hung_worker = spawn_local_workers(&c, 1, 1, hung.clone());
    let batch = specs(3, 0);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    let stuck_id = within("hung worker starts", hung_started.recv())
        .await
        .unwrap();
    let _healthy = spawn_local_workers(&c, 1, 1, Arc::new(math_trial));
    let got = within("run completes", run).await.unwrap();
    assert_eq!(got, reference(&batch));
    assert!(c.stats().trials_requeued >= 1);
    assert_eq!(
        c.stats().silent_workers_dropped,
        0,
        "the hung worker was not silent"
    );
    // The hung trial finishes after all: its result is a duplicate and changes nothing.
    hung.open();
    let s = wait_stats(&c, "late twin ignored", |s| s.duplicate_results >= 1).await;
    assert_eq!(s.trials_completed, 3);
    assert!(batch.iter().any(|t| t.trial_id == stuck_id));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn port_in_use_is_an_addr_in_use_error_and_harms_nothing() {
    let first = Coordinator::bind("127.0.0.1:0", Token::generate(), fast_options())
        .await
        .unwrap();
    let addr = first.local_addr().to_string();
    let Err(e) = Coordinator::bind(addr.as_str(), Token::generate(), fast_options()).await else {
        panic!("a second coordinator bound {addr}");
    };
    assert_eq!(e.kind(), std::io::ErrorKind::AddrInUse, "{e}");
    // The first coordinator is unharmed by the attempt.
    let c = Arc::new(first);
    c.set_job(job());
    let _w = spawn_local_workers(&c, 1, 1, Arc::new(math_trial));
    let batch = specs(2, 0);
    assert_eq!(
        within("batch", c.evaluate(batch.clone())).await,
        reference(&batch)
    );
}

/// Outcomes are matched by trial id: a repeated id in one batch fails (in release builds
/// too) instead of one trial's result standing in for another's.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_repeated_trial_id_in_a_batch_fails_and_the_others_run() {
    let c = coordinator().await;
    c.set_job(job());
    let _w = spawn_local_workers(&c, 1, 2, Arc::new(math_trial));
    let mut batch = specs(3, 0);
    batch[2].trial_id = batch[0].trial_id;
    batch[2].seed ^= 1; // a different trial under the same id
    let got = within("batch with a repeated id", c.evaluate(batch.clone())).await;
    assert_eq!(got.len(), 3);
    assert_eq!(got[0], reference(&batch)[0]);
    assert_eq!(got[1], reference(&batch)[1]);
    let why = got[2].failed.as_deref().unwrap_or("");
    assert!(
        why.contains(&format!(
            "trial id {} appears more than once",
            batch[0].trial_id
        )),
        "{why:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn jobs_and_trials_over_the_frame_cap_fail_clearly_instead_of_breaking_connections() {
    let c = coordinator().await;
    let _w = spawn_local_workers(&c, 1, 1, Arc::new(math_trial));
    let huge = JobSpec {
        behavior_xml: "x".repeat(2 << 20),
        ..job()
    };
    c.set_job(huge);
    let got = within("huge job", c.evaluate(specs(2, 0))).await;
    assert!(got.iter().all(|o| {
        o.failed
            .as_deref()
            .unwrap()
            .contains("over the frame cap of 1048576 bytes")
    }));
    c.set_job(job());
    let mut batch = specs(3, 0);
    batch[1].skill_wire = "0.5 ".repeat(300_000);
    let got = within("batch with a huge trial", c.evaluate(batch.clone())).await;
    assert!(
        got[1].failed.as_deref().unwrap().contains("trial 1 is"),
        "{:?}",
        got[1].failed
    );
    assert_eq!(got[0], reference(&batch)[0]);
    assert_eq!(got[2], reference(&batch)[2]);
    let s = c.stats();
    assert_eq!(
        (s.workers_connected, s.protocol_errors, s.trials_requeued),
        (1, 0, 0)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn shutdown_fails_pending_trials_with_their_ids_and_workers_exit_0() {
    let c = coordinator().await;
    let (gated, mut started) = Gated::new();
    let local = spawn_local_workers(&c, 1, 1, gated.clone());
    let batch = specs(3, 10);
    let run = tokio::spawn({
        let (c, batch) = (c.clone(), batch.clone());
        async move { c.evaluate(batch).await }
    });
    within("worker busy", started.recv()).await.unwrap();
    c.shutdown();
    let got = within("evaluate returns", run).await.unwrap();
    assert_eq!(
        got.iter().map(|o| o.trial_id).collect::<Vec<_>>(),
        vec![10, 11, 12]
    );
    assert!(
        got.iter()
            .all(|o| o.failed.as_deref() == Some("coordinator shut down"))
    );
    for r in within("worker exits", local.join()).await {
        assert!(matches!(r, Some(Ok(()))), "{r:?}");
    }
    gated.open();
    let after = within("after shutdown", c.evaluate(specs(1, 0))).await;
    assert_eq!(after[0].failed.as_deref(), Some("coordinator shut down"));
}
