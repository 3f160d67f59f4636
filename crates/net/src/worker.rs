//! The agent's side (thesis 5.7): connect, prove the token, pull trials, run them
//! on a blocking thread pool, send back the experiment-data lines, reconnect when
//! the connection is lost.
//!
//! Slots: a semaphore of `threads` permits outlives each connection. A permit is
//! taken before a slot is requested and released when that slot's trial is done,
//! so trials still running from a lost connection keep their slots and a new
//! connection asks only for the free ones.

use std::collections::BTreeSet;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tokio::net::TcpStream;
use tokio::net::tcp::OwnedWriteHalf;
use tokio::sync::{OwnedSemaphorePermit, Semaphore, mpsc};
use tracing::{debug, info, warn};

use super::auth::{self, Token};
use super::frame::{self, FrameError, HANDSHAKE_MAX_FRAME_BYTES};
use super::proto::{PROTOCOL_NAME, PROTOCOL_VERSION, ToCoordinator, ToWorker};
use super::{JobSpec, TrialExecutor, TrialOutcome, run_trial_caught};

/// How a worker connects and how patient it is.
#[derive(Debug, Clone)]
pub struct WorkerOptions {
    /// `host:port`, resolved at every attempt (DNS names of cluster services work).
    pub connect_addr: String,
    pub token: Token,
    /// Trials run at once.
    pub threads: u32,
    /// Shown in the coordinator's logs.
    pub name: String,
    pub connect_timeout: Duration,
    pub handshake_timeout: Duration,
    /// First wait after a failed attempt; doubles up to `max_backoff`.
    pub initial_backoff: Duration,
    pub max_backoff: Duration,
    /// Give up when no connection has succeeded for this long (None: never). The
    /// clock restarts after every established session.
    pub give_up_after: Option<Duration>,
    /// Largest frame accepted from an authenticated coordinator (its own cap,
    /// announced in the welcome, applies below this).
    pub max_frame_bytes: u32,
}

impl WorkerOptions {
    pub fn new(connect_addr: impl Into<String>, token: Token, threads: u32) -> Self {
        Self {
            connect_addr: connect_addr.into(),
            token,
            threads,
            name: default_name(),
            connect_timeout: Duration::from_secs(5),
            handshake_timeout: Duration::from_secs(10),
            initial_backoff: Duration::from_millis(100),
            max_backoff: Duration::from_secs(5),
            give_up_after: Some(Duration::from_secs(120)),
            max_frame_bytes: 64 << 20,
        }
    }
}

fn default_name() -> String {
    let host = std::env::var("HOSTNAME")
        .ok()
        .or_else(|| std::fs::read_to_string("/proc/sys/kernel/hostname").ok())
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "worker".into());
    format!("{host}:{}", std::process::id())
}

#[derive(Debug, thiserror::Error)]
pub enum WorkerError {
    #[error("the coordinator at {addr} rejected this worker: {reason}")]
    Rejected { addr: String, reason: String },
    #[error(
        "the peer at {addr} could not prove it holds the token: not our coordinator (or a different token)"
    )]
    CoordinatorNotAuthenticated { addr: String },
    #[error("the peer at {addr} does not speak the skillopt protocol: {detail}")]
    NotACoordinator { addr: String, detail: String },
    #[error("the coordinator at {addr} speaks protocol version {theirs}, this worker {ours}")]
    VersionMismatch {
        addr: String,
        theirs: u32,
        ours: u32,
    },
    #[error("could not reach a coordinator at {addr} for {waited_s:.0} s: {last_error}")]
    Unreachable {
        addr: String,
        waited_s: f64,
        last_error: String,
    },
    #[error("invalid worker options: {0}")]
    Options(String),
}

/// Connects to `connect_addr` and runs trials until the coordinator says the run
/// is over (Ok) or a fatal error (wrong token, impostor, unreachable for too long).
pub async fn run_worker(
    connect_addr: impl Into<String>,
    token: Token,
    threads: u32,
    executor: Arc<dyn TrialExecutor>,
) -> Result<(), WorkerError> {
    run_worker_with(WorkerOptions::new(connect_addr, token, threads), executor).await
}

/// `run_worker` on its own tokio runtime (one async thread; trials run on the
/// blocking pool), for binaries that are not async.
pub fn run_worker_blocking(
    options: WorkerOptions,
    executor: Arc<dyn TrialExecutor>,
) -> Result<(), WorkerError> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .map_err(|e| WorkerError::Options(format!("cannot start the async runtime: {e}")))?;
    let result = rt.block_on(run_worker_with(options, executor));
    // Trials of a finished run may still be running: do not wait for them.
    rt.shutdown_background();
    result
}

enum Attempt {
    /// The session ran and ended; reconnect (or stop on Shutdown).
    Ended(SessionEnd),
    /// Could not establish a session; try again later.
    Retry(String),
    Fatal(WorkerError),
}

enum SessionEnd {
    Shutdown,
    Lost(String),
}

pub async fn run_worker_with(
    options: WorkerOptions,
    executor: Arc<dyn TrialExecutor>,
) -> Result<(), WorkerError> {
    if options.threads == 0 {
        return Err(WorkerError::Options("threads must be at least 1".into()));
    }
    let slots = Arc::new(Semaphore::new(options.threads as usize));
    let mut backoff = options.initial_backoff;
    let mut failing_since: Option<Instant> = None;
    loop {
        match session(&options, &executor, &slots).await {
            Attempt::Ended(SessionEnd::Shutdown) => {
                info!("coordinator ended the run; worker exiting");
                return Ok(());
            }
            Attempt::Ended(SessionEnd::Lost(why)) => {
                warn!(
                    "connection to the coordinator at {} lost: {why}; reconnecting",
                    options.connect_addr
                );
                failing_since = None;
                backoff = options.initial_backoff;
            }
            Attempt::Retry(why) => {
                let since = *failing_since.get_or_insert_with(Instant::now);
                if let Some(limit) = options.give_up_after
                    && since.elapsed() >= limit
                {
                    return Err(WorkerError::Unreachable {
                        addr: options.connect_addr.clone(),
                        waited_s: since.elapsed().as_secs_f64(),
                        last_error: why,
                    });
                }
                warn!(
                    "cannot reach the coordinator at {}: {why}; retrying in {backoff:?}",
                    options.connect_addr
                );
            }
            Attempt::Fatal(e) => return Err(e),
        }
        // Jitter (50-100 %) keeps a cluster's workers from reconnecting in lockstep.
        let jitter = 0.5 + f64::from(auth::random_bytes::<1>()[0]) / 510.0;
        tokio::time::sleep(backoff.mul_f64(jitter)).await;
        backoff = (backoff * 2).min(options.max_backoff);
    }
}

async fn session(
    o: &WorkerOptions,
    executor: &Arc<dyn TrialExecutor>,
    slots: &Arc<Semaphore>,
) -> Attempt {
    let addr = &o.connect_addr;
    let stream = match tokio::time::timeout(o.connect_timeout, TcpStream::connect(addr.as_str()))
        .await
    {
        Ok(Ok(s)) => s,
        Ok(Err(e)) => return Attempt::Retry(e.to_string()),
        Err(_) => return Attempt::Retry(format!("no connection within {:?}", o.connect_timeout)),
    };
    let _ = stream.set_nodelay(true);
    let (mut rd, mut wr) = stream.into_split();
    let welcome = match tokio::time::timeout(o.handshake_timeout, handshake(o, &mut rd, &mut wr))
        .await
    {
        Ok(Ok(w)) => w,
        Ok(Err(a)) => return a,
        Err(_) => return Attempt::Retry(format!("no handshake within {:?}", o.handshake_timeout)),
    };
    let heartbeat = Duration::from_millis(welcome.heartbeat_interval_ms.max(1));
    let silence = Duration::from_millis(welcome.silence_timeout_ms.max(1));
    let max = welcome.max_frame_bytes.min(o.max_frame_bytes);
    info!(
        "joined the coordinator at {addr} with {} thread(s)",
        o.threads
    );

    let (tx, rx) = mpsc::unbounded_channel::<ToCoordinator>();
    let running: Arc<Mutex<BTreeSet<u64>>> = Arc::default();
    let writer = tokio::spawn(write_loop(wr, rx, max));
    // Pull: one request per free slot, each backed by a held permit.
    let (permit_tx, mut permit_rx) = mpsc::unbounded_channel::<OwnedSemaphorePermit>();
    let requester = {
        let (slots, tx) = (slots.clone(), tx.clone());
        tokio::spawn(async move {
            while let Ok(permit) = slots.clone().acquire_owned().await {
                if permit_tx.send(permit).is_err()
                    || tx.send(ToCoordinator::Request { slots: 1 }).is_err()
                {
                    break;
                }
            }
        })
    };
    let beater = {
        let (tx, running) = (tx.clone(), running.clone());
        tokio::spawn(async move {
            let mut tick = tokio::time::interval(heartbeat);
            loop {
                tick.tick().await;
                let now: Vec<u64> = running
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .iter()
                    .copied()
                    .collect();
                if tx.send(ToCoordinator::Heartbeat { running: now }).is_err() {
                    break;
                }
            }
        })
    };

    // If this future is dropped (the worker's task aborted, as when its process is
    // killed), the helper tasks must die with it so that the socket closes.
    let _helpers = AbortOnDrop(vec![writer, requester, beater]);
    let mut job: Option<(u64, Arc<JobSpec>)> = None;
    let end = loop {
        let msg =
            match tokio::time::timeout(silence, frame::read_message::<_, ToWorker>(&mut rd, max))
                .await
            {
                Err(_) => break SessionEnd::Lost(format!("coordinator silent for {silence:?}")),
                Ok(Err(FrameError::Closed)) => {
                    break SessionEnd::Lost("coordinator closed the connection".into());
                }
                Ok(Err(e)) => break SessionEnd::Lost(e.to_string()),
                Ok(Ok(m)) => m,
            };
        match msg {
            ToWorker::Job {
                generation,
                job: spec,
            } => {
                debug!("job {:?} (generation {generation})", spec.job_id);
                job = Some((generation, Arc::new(spec)));
            }
            ToWorker::Trial {
                ticket,
                generation,
                trial,
            } => {
                let (Ok(permit), Some((g, spec))) = (permit_rx.try_recv(), job.as_ref()) else {
                    let why = "protocol error: trial without a requested slot or before its job";
                    warn!("{why}");
                    let _ = tx.send(ToCoordinator::Result {
                        ticket,
                        outcome: TrialOutcome::failure(trial.trial_id, why),
                    });
                    continue;
                };
                if *g != generation {
                    let why =
                        format!("protocol error: trial for job generation {generation}, have {g}");
                    let _ = tx.send(ToCoordinator::Result {
                        ticket,
                        outcome: TrialOutcome::failure(trial.trial_id, why),
                    });
                    drop(permit);
                    continue;
                }
                let (spec, executor, tx, running) =
                    (spec.clone(), executor.clone(), tx.clone(), running.clone());
                running
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .insert(ticket);
                tokio::task::spawn_blocking(move || {
                    let outcome = clip(run_trial_caught(executor.as_ref(), &spec, &trial), max);
                    running
                        .lock()
                        .unwrap_or_else(|p| p.into_inner())
                        .remove(&ticket);
                    // If the connection is gone the result is dropped: the
                    // coordinator has re-queued the trial already.
                    let _ = tx.send(ToCoordinator::Result { ticket, outcome });
                    drop(permit);
                });
            }
            ToWorker::Heartbeat => {}
            ToWorker::Shutdown => break SessionEnd::Shutdown,
            other => {
                break SessionEnd::Lost(format!(
                    "protocol error: unexpected {:?} after the handshake",
                    kind(&other)
                ));
            }
        }
    };
    // Nothing queued matters any more: on shutdown the run is over, on loss the
    // coordinator re-queues whatever this connection held. `_helpers` aborts the
    // writer, requester and heartbeat tasks here.
    Attempt::Ended(end)
}

/// Keeps a result sendable: a result over the frame cap would break the connection,
/// the trial would be re-queued and break the next one too. A long failure message
/// is cut; an oversized data line becomes a failure.
fn clip(mut outcome: TrialOutcome, max_frame_bytes: u32) -> TrialOutcome {
    const MAX_FAILED_BYTES: usize = 16 << 10;
    if let Some(why) = outcome.failed.as_mut()
        && why.len() > MAX_FAILED_BYTES
    {
        let mut cut = MAX_FAILED_BYTES;
        while !why.is_char_boundary(cut) {
            cut -= 1;
        }
        why.truncate(cut);
        why.push_str(" ...(truncated)");
    }
    // Leave room for the envelope and JSON escaping (at most 6 bytes per byte).
    let budget = (max_frame_bytes as usize).saturating_sub(MAX_FAILED_BYTES + 1024) / 6;
    if outcome.data_line.len() > budget {
        let n = outcome.data_line.len();
        outcome.data_line.clear();
        outcome.failed = Some(format!(
            "data line of {n} bytes is over the {budget}-byte limit"
        ));
    }
    outcome
}

struct AbortOnDrop(Vec<tokio::task::JoinHandle<()>>);

impl Drop for AbortOnDrop {
    fn drop(&mut self) {
        for h in &self.0 {
            h.abort();
        }
    }
}

fn kind(m: &ToWorker) -> &'static str {
    match m {
        ToWorker::Challenge { .. } => "challenge",
        ToWorker::Welcome { .. } => "welcome",
        ToWorker::Reject { .. } => "reject",
        ToWorker::Job { .. } => "job",
        ToWorker::Trial { .. } => "trial",
        ToWorker::Heartbeat => "heartbeat",
        ToWorker::Shutdown => "shutdown",
    }
}

struct Welcome {
    heartbeat_interval_ms: u64,
    silence_timeout_ms: u64,
    max_frame_bytes: u32,
}

async fn handshake(
    o: &WorkerOptions,
    rd: &mut tokio::net::tcp::OwnedReadHalf,
    wr: &mut OwnedWriteHalf,
) -> Result<Welcome, Attempt> {
    let addr = || o.connect_addr.clone();
    let not_ours = |detail: String| {
        Attempt::Fatal(WorkerError::NotACoordinator {
            addr: addr(),
            detail,
        })
    };
    let frame_err = |e: FrameError| match e {
        // Closed or reset: e.g. the coordinator is busy or restarting; try again.
        FrameError::Closed | FrameError::Io(_) => Attempt::Retry(e.to_string()),
        other => not_ours(other.to_string()),
    };
    let challenge: ToWorker = frame::read_message(rd, HANDSHAKE_MAX_FRAME_BYTES)
        .await
        .map_err(frame_err)?;
    let ToWorker::Challenge {
        protocol,
        version,
        coordinator_nonce,
    } = challenge
    else {
        return Err(not_ours(format!(
            "expected a challenge, got {}",
            kind(&challenge)
        )));
    };
    if protocol != PROTOCOL_NAME {
        return Err(not_ours(format!("protocol {protocol:?}")));
    }
    if version != PROTOCOL_VERSION {
        return Err(Attempt::Fatal(WorkerError::VersionMismatch {
            addr: addr(),
            theirs: version,
            ours: PROTOCOL_VERSION,
        }));
    }
    let c_nonce = match auth::hex_decode(&coordinator_nonce) {
        Some(n) if n.len() == auth::NONCE_BYTES => n,
        _ => return Err(not_ours("malformed coordinator nonce".into())),
    };
    let w_nonce = auth::new_nonce();
    let hello = ToCoordinator::Hello {
        version: PROTOCOL_VERSION,
        worker_nonce: auth::hex_encode(&w_nonce),
        proof: o.token.worker_proof(&c_nonce, &w_nonce),
        threads: o.threads,
        name: o.name.clone(),
    };
    frame::write_message(wr, &hello, HANDSHAKE_MAX_FRAME_BYTES)
        .await
        .map_err(frame_err)?;
    let answer: ToWorker = frame::read_message(rd, HANDSHAKE_MAX_FRAME_BYTES)
        .await
        .map_err(frame_err)?;
    match answer {
        ToWorker::Welcome {
            proof,
            heartbeat_interval_ms,
            silence_timeout_ms,
            max_frame_bytes,
        } => {
            if !o.token.verify_coordinator(&c_nonce, &w_nonce, &proof) {
                return Err(Attempt::Fatal(WorkerError::CoordinatorNotAuthenticated {
                    addr: addr(),
                }));
            }
            Ok(Welcome {
                heartbeat_interval_ms,
                silence_timeout_ms,
                max_frame_bytes,
            })
        }
        ToWorker::Reject { reason } => Err(Attempt::Fatal(WorkerError::Rejected {
            addr: addr(),
            reason,
        })),
        other => Err(not_ours(format!("expected welcome, got {}", kind(&other)))),
    }
}

async fn write_loop(
    mut wr: OwnedWriteHalf,
    mut rx: mpsc::UnboundedReceiver<ToCoordinator>,
    max: u32,
) {
    use tokio::io::AsyncWriteExt;
    while let Some(msg) = rx.recv().await {
        if let Err(e) = frame::write_message(&mut wr, &msg, max).await {
            debug!("write to coordinator failed: {e}");
            break;
        }
    }
    let _ = wr.shutdown().await;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_are_clipped_to_fit_a_frame() {
        let long = "é".repeat(20_000); // 40 000 bytes, 2-byte characters
        let o = clip(TrialOutcome::failure(1, long), 1 << 20);
        let why = o.failed.unwrap();
        assert!(
            why.len() <= (16 << 10) + 20 && why.ends_with("...(truncated)"),
            "{}",
            why.len()
        );
        let o = TrialOutcome {
            trial_id: 2,
            data_line: "1 ".repeat(100_000),
            failed: None,
        };
        let o = clip(o, 1 << 20);
        assert!(o.data_line.is_empty());
        assert!(o.failed.unwrap().contains("data line of 200000 bytes"));
        let ok = TrialOutcome {
            trial_id: 3,
            data_line: "1 0 0 0 0 0 0".into(),
            failed: None,
        };
        assert_eq!(clip(ok.clone(), 1 << 20), ok);
    }
}
