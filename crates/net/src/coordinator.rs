//! The optimization server's side (thesis 5.5): accepts workers, checks that they
//! hold the token, and hands trials to whoever asks for work.
//!
//! One mutex-guarded `State` holds the queue, the outstanding trials ("tickets")
//! and the connections; it is never held across an `.await`. Each connection has a
//! reader task (the only place its messages are parsed) and a writer task fed by an
//! unbounded channel, so dispatching never blocks on a slow socket. A monitor task
//! sends heartbeats, drops silent workers and (optionally) re-issues overdue trials.
//!
//! Determinism: a trial's outcome depends only on its spec (and the job); the
//! coordinator puts each outcome at its input index, and the first result accepted
//! for a ticket wins, so which worker ran what never shows in `evaluate`'s output.

use std::collections::{BTreeMap, BTreeSet, HashMap, VecDeque};
use std::net::SocketAddr;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use tokio::net::tcp::{OwnedReadHalf, OwnedWriteHalf};
use tokio::net::{TcpListener, TcpStream, ToSocketAddrs};
use tokio::sync::{Notify, Semaphore, mpsc, oneshot, watch};
use tokio::task::JoinHandle;
use tracing::{debug, error, info, warn};

use super::auth::{self, Token};
use super::frame::{self, FrameError, HANDSHAKE_MAX_FRAME_BYTES};
use super::proto::{PROTOCOL_NAME, PROTOCOL_VERSION, ToCoordinator, ToWorker};
use super::{JobSpec, TrialOutcome, TrialSpec};

/// Tunables of the coordinator. The defaults suit trials of seconds to minutes.
#[derive(Debug, Clone)]
pub struct CoordinatorOptions {
    /// Cap on one frame after the handshake, bytes.
    pub max_frame_bytes: u32,
    /// A peer that has not completed the handshake within this is dropped.
    pub handshake_timeout: Duration,
    /// Both sides send a heartbeat this often.
    pub heartbeat_interval: Duration,
    /// A worker that sends nothing for this long is dropped and its trials re-queued.
    pub silence_timeout: Duration,
    /// If set, a trial running longer than this is also given to another worker
    /// (the first result wins); for workers that heartbeat but hang in a trial.
    pub trial_timeout: Option<Duration>,
    /// Unauthenticated connections allowed at once; more are closed at accept.
    pub max_pending_handshakes: usize,
    /// Most slots one worker may hold requested at once (bounds a greedy peer).
    pub max_slots_per_worker: u32,
}

impl Default for CoordinatorOptions {
    fn default() -> Self {
        Self {
            max_frame_bytes: frame::DEFAULT_MAX_FRAME_BYTES,
            handshake_timeout: Duration::from_secs(5),
            heartbeat_interval: Duration::from_secs(1),
            silence_timeout: Duration::from_secs(15),
            trial_timeout: None,
            max_pending_handshakes: 64,
            max_slots_per_worker: 1024,
        }
    }
}

/// Counters of what happened, for logs, progress displays and tests.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CoordinatorStats {
    /// Authenticated workers connected now.
    pub workers_connected: usize,
    /// Sum of their `threads`.
    pub worker_threads: u64,
    /// Workers that ever completed the handshake.
    pub workers_authenticated: u64,
    /// Connections closed during the handshake (wrong token, wrong version,
    /// garbage, timeout, too many pending).
    pub connections_rejected: u64,
    /// Of those, the ones that timed out.
    pub handshake_timeouts: u64,
    /// Authenticated connections closed for a malformed/oversized/unexpected message.
    pub protocol_errors: u64,
    /// Authenticated connections dropped for silence past `silence_timeout`.
    pub silent_workers_dropped: u64,
    /// Authenticated connections that ended while holding trials.
    pub workers_lost_mid_trial: u64,
    pub trials_dispatched: u64,
    pub trials_completed: u64,
    /// Trials put back in the queue (worker lost or silent, or trial overdue).
    pub trials_requeued: u64,
    /// Results ignored because the trial had already been answered.
    pub duplicate_results: u64,
    /// Results for trials this connection never held (ignored).
    pub unsolicited_results: u64,
}

struct Ticket {
    batch: u64,
    index: usize,
    spec: TrialSpec,
    generation: u64,
    job: Arc<JobSpec>,
    /// Connections running it now, with when they got it.
    holders: Vec<(u64, Instant)>,
    /// In `State::queue` (entries of tickets no longer queued are skipped).
    queued: bool,
}

struct Batch {
    tickets: Vec<u64>,
    outcomes: Vec<Option<TrialOutcome>>,
    remaining: usize,
    done: Option<oneshot::Sender<Vec<TrialOutcome>>>,
}

struct Conn {
    name: String,
    threads: u32,
    credits: u32,
    in_flight: BTreeSet<u64>,
    tx: mpsc::UnboundedSender<ToWorker>,
    last_seen: Instant,
    sent_generation: Option<u64>,
    kill: Arc<Notify>,
}

#[derive(Default)]
struct State {
    job: Option<(u64, Arc<JobSpec>)>,
    /// Why the last `set_job` was refused.
    job_error: Option<String>,
    next_generation: u64,
    next_ticket: u64,
    next_batch: u64,
    next_conn: u64,
    queue: VecDeque<u64>,
    tickets: HashMap<u64, Ticket>,
    batches: HashMap<u64, Batch>,
    conns: BTreeMap<u64, Conn>,
    /// Round-robin position over `conns`, so no worker starves.
    rr_after: u64,
    stats: CoordinatorStats,
    shut_down: bool,
}

struct Shared {
    token: Token,
    options: CoordinatorOptions,
    state: Mutex<State>,
    stats_tx: watch::Sender<CoordinatorStats>,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock would be a bug in this module; the state
        // is still consistent enough to keep serving, so do not poison everything.
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn publish(&self, st: &mut State) {
        st.stats.workers_connected = st.conns.len();
        st.stats.worker_threads = st.conns.values().map(|c| u64::from(c.threads)).sum();
        self.stats_tx.send_replace(st.stats.clone());
    }
}

/// The coordinator: a TCP server that workers join, and `evaluate` to run trials.
pub struct Coordinator {
    shared: Arc<Shared>,
    local_addr: SocketAddr,
    tasks: Vec<JoinHandle<()>>,
}

impl Coordinator {
    /// Listens on `addr` (use `"127.0.0.1:0"` for loopback on a free port: the
    /// default everywhere; anything else exposes the port to the network, where
    /// only the token keeps strangers out). Must be called inside a tokio runtime.
    /// Errors are the plain `io::Error` (e.g. `AddrInUse`); callers name the address
    /// in their message (the driver does: "cannot listen on ADDR: ...").
    pub async fn bind(
        addr: impl ToSocketAddrs,
        token: Token,
        options: CoordinatorOptions,
    ) -> std::io::Result<Self> {
        let listener = TcpListener::bind(addr).await?;
        let local_addr = listener.local_addr()?;
        if local_addr.ip().is_loopback() {
            info!("coordinator listening on {local_addr} (loopback only)");
        } else {
            warn!(
                "coordinator listening on {local_addr}: reachable from the network, any peer holding the token can join"
            );
        }
        let (stats_tx, _) = watch::channel(CoordinatorStats::default());
        let shared = Arc::new(Shared {
            token,
            options,
            state: Mutex::new(State::default()),
            stats_tx,
        });
        let accept = tokio::spawn(accept_loop(listener, shared.clone()));
        let monitor = tokio::spawn(monitor_loop(shared.clone()));
        Ok(Self {
            shared,
            local_addr,
            tasks: vec![accept, monitor],
        })
    }

    pub fn local_addr(&self) -> SocketAddr {
        self.local_addr
    }

    pub fn token(&self) -> &Token {
        &self.shared.token
    }

    pub fn options(&self) -> &CoordinatorOptions {
        &self.shared.options
    }

    /// Sets the job that the following `evaluate` calls run under. Trials already
    /// queued keep the job they were queued with.
    ///
    /// A job too large for one frame is refused here (logged; the following
    /// `evaluate` calls fail every trial with the reason) rather than discovered
    /// as a connection that breaks on every attempt to send it.
    pub fn set_job(&self, job: JobSpec) {
        let mut st = self.shared.lock();
        st.next_generation += 1;
        let generation = st.next_generation;
        let msg = ToWorker::Job { generation, job };
        let bytes = serde_json::to_vec(&msg).map_or(usize::MAX, |v| v.len());
        let ToWorker::Job { job, .. } = msg else {
            unreachable!()
        };
        let max = self.shared.options.max_frame_bytes;
        if bytes > max as usize {
            let why = format!(
                "job {:?} is {bytes} bytes as a message, over the frame cap of {max} bytes \
                 (CoordinatorOptions::max_frame_bytes)",
                job.job_id
            );
            error!("{why}");
            st.job = None;
            st.job_error = Some(why);
            return;
        }
        info!("job {:?} (generation {generation}) set", job.job_id);
        st.job = Some((generation, Arc::new(job)));
        st.job_error = None;
    }

    /// Runs `trials` on whatever workers are (or become) connected and returns their
    /// outcomes in the order of `trials`. Waits as long as it takes: with no worker
    /// connected it waits for one. Without a job set, or after `shutdown`, every
    /// trial comes back failed. A trial id repeated within `trials` fails (its first
    /// occurrence runs). Dropping the future withdraws its trials.
    pub async fn evaluate(&self, trials: Vec<TrialSpec>) -> Vec<TrialOutcome> {
        if trials.is_empty() {
            return Vec::new();
        }
        let (done_tx, done_rx) = oneshot::channel();
        let batch_id = {
            let mut st = self.shared.lock();
            let why = if st.shut_down {
                Some("coordinator shut down".to_string())
            } else if st.job.is_none() {
                Some(st.job_error.clone().unwrap_or_else(|| {
                    "coordinator has no job: call set_job before evaluate".to_string()
                }))
            } else {
                None
            };
            if let Some(why) = why {
                error!("{why}");
                return trials
                    .iter()
                    .map(|t| TrialOutcome::failure(t.trial_id, why.clone()))
                    .collect();
            }
            let (generation, job) = st.job.clone().expect("checked above");
            let batch_id = st.next_batch;
            st.next_batch += 1;
            let n = trials.len();
            let mut tickets = Vec::with_capacity(n);
            let mut outcomes = vec![None; n];
            let max = self.shared.options.max_frame_bytes as usize;
            let mut ids = std::collections::HashSet::with_capacity(n);
            for (index, spec) in trials.into_iter().enumerate() {
                // Outcomes are matched to trials by id: a repeated id would hand one
                // trial's result to another, so the repeat fails (the first runs). A trial
                // too large for one frame would break every connection it is sent on; it
                // fails here instead.
                let bytes = trial_message_bytes(&spec);
                let refused = if !ids.insert(spec.trial_id) {
                    Some(format!(
                        "trial id {} appears more than once in the batch; ids must be unique",
                        spec.trial_id
                    ))
                } else if bytes > max {
                    Some(format!(
                        "trial {} is {bytes} bytes as a message, over the frame cap of {max} bytes",
                        spec.trial_id
                    ))
                } else {
                    None
                };
                if let Some(why) = refused {
                    error!("{why}");
                    outcomes[index] = Some(TrialOutcome::failure(spec.trial_id, why));
                    continue;
                }
                let id = st.next_ticket;
                st.next_ticket += 1;
                st.tickets.insert(
                    id,
                    Ticket {
                        batch: batch_id,
                        index,
                        spec,
                        generation,
                        job: job.clone(),
                        holders: Vec::new(),
                        queued: true,
                    },
                );
                st.queue.push_back(id);
                tickets.push(id);
            }
            let remaining = outcomes.iter().filter(|o| o.is_none()).count();
            if remaining == 0 {
                return outcomes
                    .into_iter()
                    .map(|o| o.expect("all failed"))
                    .collect();
            }
            st.batches.insert(
                batch_id,
                Batch {
                    tickets,
                    outcomes,
                    remaining,
                    done: Some(done_tx),
                },
            );
            dispatch(&mut st);
            self.shared.publish(&mut st);
            batch_id
        };
        let guard = BatchGuard {
            shared: &self.shared,
            batch_id,
        };
        let outcomes = done_rx.await.unwrap_or_default();
        drop(guard);
        outcomes
    }

    /// The counters now.
    pub fn stats(&self) -> CoordinatorStats {
        self.shared.stats_tx.borrow().clone()
    }

    /// A receiver that sees every change of the counters (`wait_for` in tests and
    /// progress displays).
    pub fn watch_stats(&self) -> watch::Receiver<CoordinatorStats> {
        self.shared.stats_tx.subscribe()
    }

    /// Tells every worker the run is over (they exit 0), stops accepting, and fails
    /// any trial still pending.
    pub fn shutdown(&self) {
        for t in &self.tasks {
            t.abort();
        }
        let mut st = self.shared.lock();
        if st.shut_down {
            return;
        }
        st.shut_down = true;
        for conn in st.conns.values() {
            // The writer task sends it and then closes the socket; the reader stops.
            let _ = conn.tx.send(ToWorker::Shutdown);
            conn.kill.notify_one();
        }
        st.conns.clear();
        st.queue.clear();
        let tickets = std::mem::take(&mut st.tickets);
        for (_, mut batch) in st.batches.drain() {
            for id in &batch.tickets {
                if let Some(t) = tickets.get(id) {
                    batch.outcomes[t.index].get_or_insert_with(|| {
                        TrialOutcome::failure(t.spec.trial_id, "coordinator shut down")
                    });
                }
            }
            let outcomes = batch.outcomes.into_iter().flatten().collect();
            if let Some(tx) = batch.done.take() {
                let _ = tx.send(outcomes);
            }
        }
        self.shared.publish(&mut st);
        info!("coordinator shut down");
    }
}

impl Drop for Coordinator {
    fn drop(&mut self) {
        self.shutdown();
    }
}

/// Withdraws a batch whose `evaluate` future was dropped before it finished.
struct BatchGuard<'a> {
    shared: &'a Arc<Shared>,
    batch_id: u64,
}

impl Drop for BatchGuard<'_> {
    fn drop(&mut self) {
        let mut st = self.shared.lock();
        if let Some(batch) = st.batches.remove(&self.batch_id) {
            debug!(
                "batch {} withdrawn with {} trials outstanding",
                self.batch_id, batch.remaining
            );
            for id in batch.tickets {
                if let Some(t) = st.tickets.remove(&id) {
                    for (h, _) in t.holders {
                        if let Some(c) = st.conns.get_mut(&h) {
                            c.in_flight.remove(&id);
                        }
                    }
                }
            }
            let State { queue, tickets, .. } = &mut *st;
            queue.retain(|id| tickets.contains_key(id));
        }
    }
}

/// Size of the `trial` message for `spec`, with the largest ticket and generation.
fn trial_message_bytes(spec: &TrialSpec) -> usize {
    let msg = ToWorker::Trial {
        ticket: u64::MAX,
        generation: u64::MAX,
        trial: spec.clone(),
    };
    serde_json::to_vec(&msg).map_or(usize::MAX, |v| v.len())
}

/// Hands queued tickets to connections with free requested slots, round robin.
fn dispatch(st: &mut State) {
    let now = Instant::now();
    while let Some(&ticket_id) = st.queue.front() {
        let Some(ticket) = st.tickets.get(&ticket_id) else {
            st.queue.pop_front();
            continue;
        };
        if !ticket.queued {
            st.queue.pop_front();
            continue;
        }
        // Prefer a connection that is not already running this ticket (re-issued
        // overdue trials should go elsewhere), then round robin.
        let holders: Vec<u64> = ticket.holders.iter().map(|h| h.0).collect();
        let with_credit = |c: &&Conn| c.credits > 0;
        let ordered = st
            .conns
            .range(st.rr_after + 1..)
            .chain(st.conns.range(..=st.rr_after))
            .filter(|(_, c)| with_credit(c));
        let mut pick = None;
        for (&id, _) in ordered {
            if !holders.contains(&id) {
                pick = Some(id);
                break;
            }
            pick.get_or_insert(id);
        }
        let Some(conn_id) = pick else { break };
        st.queue.pop_front();
        st.rr_after = conn_id;
        let ticket = st.tickets.get_mut(&ticket_id).expect("looked up above");
        ticket.queued = false;
        ticket.holders.push((conn_id, now));
        let conn = st.conns.get_mut(&conn_id).expect("picked from conns");
        conn.credits -= 1;
        conn.in_flight.insert(ticket_id);
        if conn.sent_generation != Some(ticket.generation) {
            let _ = conn.tx.send(ToWorker::Job {
                generation: ticket.generation,
                job: (*ticket.job).clone(),
            });
            conn.sent_generation = Some(ticket.generation);
        }
        let _ = conn.tx.send(ToWorker::Trial {
            ticket: ticket_id,
            generation: ticket.generation,
            trial: ticket.spec.clone(),
        });
        st.stats.trials_dispatched += 1;
    }
}

/// Puts a ticket back at the head of the queue unless it is already there.
fn requeue(st: &mut State, ticket_id: u64) {
    if let Some(t) = st.tickets.get_mut(&ticket_id)
        && !t.queued
    {
        t.queued = true;
        st.queue.push_front(ticket_id);
        st.stats.trials_requeued += 1;
    }
}

/// Forgets a connection; trials only it was running go back to the queue.
fn drop_conn(shared: &Shared, st: &mut State, conn_id: u64) {
    let Some(conn) = st.conns.remove(&conn_id) else {
        return;
    };
    conn.kill.notify_one();
    if !conn.in_flight.is_empty() {
        st.stats.workers_lost_mid_trial += 1;
        warn!(
            "worker {} lost with {} trial(s) running: re-queueing them",
            conn.name,
            conn.in_flight.len()
        );
    }
    for ticket_id in conn.in_flight {
        let orphaned = match st.tickets.get_mut(&ticket_id) {
            Some(t) => {
                t.holders.retain(|h| h.0 != conn_id);
                t.holders.is_empty()
            }
            None => false,
        };
        if orphaned {
            requeue(st, ticket_id);
        }
    }
    dispatch(st);
    shared.publish(st);
}

fn on_result(st: &mut State, conn_id: u64, ticket_id: u64, mut outcome: TrialOutcome) {
    let held = st
        .conns
        .get_mut(&conn_id)
        .is_some_and(|c| c.in_flight.remove(&ticket_id));
    if !held {
        // Either a late twin of an answered trial (a re-issued one, or a batch that
        // was withdrawn) or a ticket this connection never had.
        if st.tickets.contains_key(&ticket_id) {
            st.stats.unsolicited_results += 1;
            warn!("worker sent a result for ticket {ticket_id} it does not hold: ignored");
        } else {
            st.stats.duplicate_results += 1;
            debug!("result for ticket {ticket_id} already answered: ignored");
        }
        return;
    }
    let Some(ticket) = st.tickets.remove(&ticket_id) else {
        st.stats.duplicate_results += 1;
        return;
    };
    for (h, _) in &ticket.holders {
        if let Some(c) = st.conns.get_mut(h) {
            c.in_flight.remove(&ticket_id);
        }
    }
    st.stats.trials_completed += 1;
    // The coordinator's spec is authoritative for the id.
    outcome.trial_id = ticket.spec.trial_id;
    if let Some(batch) = st.batches.get_mut(&ticket.batch) {
        if batch.outcomes[ticket.index].is_none() {
            batch.outcomes[ticket.index] = Some(outcome);
            batch.remaining -= 1;
        }
        if batch.remaining == 0 {
            let mut batch = st.batches.remove(&ticket.batch).expect("present");
            let outcomes = batch
                .outcomes
                .drain(..)
                .map(|o| o.expect("all answered"))
                .collect();
            if let Some(tx) = batch.done.take() {
                let _ = tx.send(outcomes);
            }
        }
    }
}

async fn accept_loop(listener: TcpListener, shared: Arc<Shared>) {
    let pending = Arc::new(Semaphore::new(shared.options.max_pending_handshakes));
    loop {
        let (stream, peer) = match listener.accept().await {
            Ok(x) => x,
            Err(e) => {
                // E.g. out of file descriptors: back off briefly instead of spinning.
                warn!("accept failed: {e}");
                tokio::time::sleep(Duration::from_millis(100)).await;
                continue;
            }
        };
        let Ok(permit) = pending.clone().try_acquire_owned() else {
            warn!("{peer}: too many connections in handshake; closing");
            let mut st = shared.lock();
            st.stats.connections_rejected += 1;
            shared.publish(&mut st);
            continue;
        };
        let shared = shared.clone();
        tokio::spawn(async move {
            handle_connection(stream, peer, shared, permit).await;
        });
    }
}

#[derive(Debug, thiserror::Error)]
enum HandshakeError {
    #[error("{0}")]
    Frame(#[from] FrameError),
    #[error("expected hello, got {0}")]
    Unexpected(&'static str),
    #[error("protocol version {got}, this coordinator speaks {PROTOCOL_VERSION}")]
    Version { got: u32 },
    #[error("wrong token (HMAC proof did not verify)")]
    BadProof,
    #[error("malformed nonce")]
    BadNonce,
}

struct Hello {
    name: String,
    threads: u32,
}

async fn handshake(
    rd: &mut OwnedReadHalf,
    wr: &mut OwnedWriteHalf,
    shared: &Shared,
) -> Result<Hello, HandshakeError> {
    let c_nonce = auth::new_nonce();
    let challenge = ToWorker::Challenge {
        protocol: PROTOCOL_NAME.into(),
        version: PROTOCOL_VERSION,
        coordinator_nonce: auth::hex_encode(&c_nonce),
    };
    frame::write_message(wr, &challenge, HANDSHAKE_MAX_FRAME_BYTES).await?;
    let hello: ToCoordinator = frame::read_message(rd, HANDSHAKE_MAX_FRAME_BYTES).await?;
    let ToCoordinator::Hello {
        version,
        worker_nonce,
        proof,
        threads,
        name,
    } = hello
    else {
        return Err(HandshakeError::Unexpected("another message"));
    };
    let reject = |reason: String| ToWorker::Reject { reason };
    if version != PROTOCOL_VERSION {
        let why = format!(
            "protocol version {version} not supported; this coordinator speaks {PROTOCOL_VERSION}"
        );
        let _ = frame::write_message(wr, &reject(why), HANDSHAKE_MAX_FRAME_BYTES).await;
        return Err(HandshakeError::Version { got: version });
    }
    let w_nonce = match auth::hex_decode(&worker_nonce) {
        Some(n) if n.len() == auth::NONCE_BYTES => n,
        _ => return Err(HandshakeError::BadNonce),
    };
    if !shared.token.verify_worker(&c_nonce, &w_nonce, &proof) {
        let _ = frame::write_message(wr, &reject("wrong token".into()), HANDSHAKE_MAX_FRAME_BYTES)
            .await;
        return Err(HandshakeError::BadProof);
    }
    let o = &shared.options;
    let welcome = ToWorker::Welcome {
        proof: shared.token.coordinator_proof(&c_nonce, &w_nonce),
        heartbeat_interval_ms: o.heartbeat_interval.as_millis() as u64,
        silence_timeout_ms: o.silence_timeout.as_millis() as u64,
        max_frame_bytes: o.max_frame_bytes,
    };
    frame::write_message(wr, &welcome, HANDSHAKE_MAX_FRAME_BYTES).await?;
    let name: String = name.chars().take(128).collect();
    Ok(Hello { name, threads })
}

async fn handle_connection(
    stream: TcpStream,
    peer: SocketAddr,
    shared: Arc<Shared>,
    permit: tokio::sync::OwnedSemaphorePermit,
) {
    let _ = stream.set_nodelay(true);
    let (mut rd, mut wr) = stream.into_split();
    let hs = tokio::time::timeout(
        shared.options.handshake_timeout,
        handshake(&mut rd, &mut wr, &shared),
    )
    .await;
    drop(permit);
    let hello = match hs {
        Ok(Ok(h)) => h,
        Ok(Err(e)) => {
            warn!("{peer}: handshake failed: {e}; connection closed");
            let mut st = shared.lock();
            st.stats.connections_rejected += 1;
            shared.publish(&mut st);
            return;
        }
        Err(_) => {
            warn!(
                "{peer}: no handshake within {:?}; connection closed",
                shared.options.handshake_timeout
            );
            let mut st = shared.lock();
            st.stats.connections_rejected += 1;
            st.stats.handshake_timeouts += 1;
            shared.publish(&mut st);
            return;
        }
    };
    let name = format!("{} ({peer})", hello.name);
    let (tx, rx) = mpsc::unbounded_channel();
    let kill = Arc::new(Notify::new());
    let conn_id = {
        let mut st = shared.lock();
        if st.shut_down {
            return;
        }
        let id = st.next_conn;
        st.next_conn += 1;
        st.conns.insert(
            id,
            Conn {
                name: name.clone(),
                threads: hello.threads,
                credits: 0,
                in_flight: BTreeSet::new(),
                tx,
                last_seen: Instant::now(),
                sent_generation: None,
                kill: kill.clone(),
            },
        );
        st.stats.workers_authenticated += 1;
        shared.publish(&mut st);
        id
    };
    info!("worker {name} joined with {} thread(s)", hello.threads);
    let max = shared.options.max_frame_bytes;
    let writer = tokio::spawn(write_loop(wr, rx, max));
    loop {
        let msg = tokio::select! {
            _ = kill.notified() => break,
            m = frame::read_message::<_, ToCoordinator>(&mut rd, max) => m,
        };
        let msg = match msg {
            Ok(m) => m,
            Err(FrameError::Closed) => {
                info!("worker {name} disconnected");
                break;
            }
            Err(e) => {
                warn!("worker {name}: {e}; connection closed");
                let mut st = shared.lock();
                st.stats.protocol_errors += 1;
                break;
            }
        };
        let mut st = shared.lock();
        let max_slots = shared.options.max_slots_per_worker;
        let Some(conn) = st.conns.get_mut(&conn_id) else {
            break;
        };
        conn.last_seen = Instant::now();
        match msg {
            ToCoordinator::Request { slots } => {
                conn.credits = conn.credits.saturating_add(slots).min(max_slots);
                dispatch(&mut st);
                shared.publish(&mut st);
            }
            ToCoordinator::Result { ticket, outcome } => {
                on_result(&mut st, conn_id, ticket, outcome);
                shared.publish(&mut st);
            }
            ToCoordinator::Heartbeat { .. } => {}
            ToCoordinator::Hello { .. } => {
                warn!("worker {name}: hello after the handshake; connection closed");
                st.stats.protocol_errors += 1;
                break;
            }
        }
    }
    {
        let mut st = shared.lock();
        drop_conn(&shared, &mut st, conn_id);
    }
    // Dropping the sender (in drop_conn) ends the writer, which closes the socket
    // (after a final shutdown message, if any). A peer that stopped reading could
    // block that write forever: bound it.
    let mut writer = writer;
    if tokio::time::timeout(Duration::from_secs(5), &mut writer)
        .await
        .is_err()
    {
        writer.abort();
    }
}

async fn write_loop(mut wr: OwnedWriteHalf, mut rx: mpsc::UnboundedReceiver<ToWorker>, max: u32) {
    use tokio::io::AsyncWriteExt;
    while let Some(msg) = rx.recv().await {
        let last = matches!(msg, ToWorker::Shutdown);
        if let Err(e) = frame::write_message(&mut wr, &msg, max).await {
            debug!("write to worker failed: {e}");
            break;
        }
        if last {
            break;
        }
    }
    let _ = wr.shutdown().await;
}

async fn monitor_loop(shared: Arc<Shared>) {
    let mut tick = tokio::time::interval(shared.options.heartbeat_interval);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        tick.tick().await;
        let mut st = shared.lock();
        let now = Instant::now();
        let silent: Vec<u64> = st
            .conns
            .iter()
            .filter(|(_, c)| now.duration_since(c.last_seen) > shared.options.silence_timeout)
            .map(|(&id, _)| id)
            .collect();
        for id in silent {
            if let Some(c) = st.conns.get(&id) {
                warn!(
                    "worker {} silent for over {:?}: dropping it",
                    c.name, shared.options.silence_timeout
                );
            }
            st.stats.silent_workers_dropped += 1;
            drop_conn(&shared, &mut st, id);
        }
        for c in st.conns.values() {
            let _ = c.tx.send(ToWorker::Heartbeat);
        }
        if let Some(limit) = shared.options.trial_timeout {
            let overdue: Vec<u64> = st
                .tickets
                .iter()
                .filter(|(_, t)| {
                    !t.queued
                        && t.holders.iter().all(|h| now.duration_since(h.1) > limit)
                        && !t.holders.is_empty()
                })
                .map(|(&id, _)| id)
                .collect();
            for id in overdue {
                warn!("ticket {id} overdue (> {limit:?}): giving it to another worker too");
                requeue(&mut st, id);
            }
            dispatch(&mut st);
        }
        shared.publish(&mut st);
    }
}
