//! Local workers: in-process workers that join the coordinator over loopback TCP,
//! through exactly the code path of a remote `skillopt-worker` (handshake, pull,
//! heartbeats, re-queue). One path means one set of behaviours to test, and the
//! cost is small (a frame per trial and result; see `throughput`).

use std::net::{Ipv4Addr, Ipv6Addr, SocketAddr};
use std::sync::Arc;

use tokio::task::JoinHandle;

use super::TrialExecutor;
use super::coordinator::Coordinator;
use super::worker::{WorkerError, WorkerOptions, run_worker_with};

/// Handles of spawned local workers.
pub struct LocalWorkers {
    handles: Vec<JoinHandle<Result<(), WorkerError>>>,
}

/// The address a local worker dials for a coordinator bound to `bound`:
/// an unspecified bind address (0.0.0.0 / ::) is reached through loopback.
pub fn loopback_addr_for(bound: SocketAddr) -> SocketAddr {
    match bound {
        SocketAddr::V4(a) if a.ip().is_unspecified() => {
            SocketAddr::from((Ipv4Addr::LOCALHOST, a.port()))
        }
        SocketAddr::V6(a) if a.ip().is_unspecified() => {
            SocketAddr::from((Ipv6Addr::LOCALHOST, a.port()))
        }
        other => other,
    }
}

/// Spawns `count` workers with `threads_each` slots each on the current tokio
/// runtime, all running `executor`, connected to `coordinator` over loopback.
pub fn spawn_local_workers(
    coordinator: &Coordinator,
    count: usize,
    threads_each: u32,
    executor: Arc<dyn TrialExecutor>,
) -> LocalWorkers {
    let addr = loopback_addr_for(coordinator.local_addr()).to_string();
    let handles = (0..count)
        .map(|i| {
            let mut o = WorkerOptions::new(addr.clone(), coordinator.token().clone(), threads_each);
            o.name = format!("local-{i}");
            tokio::spawn(run_worker_with(o, executor.clone()))
        })
        .collect();
    LocalWorkers { handles }
}

impl LocalWorkers {
    pub fn len(&self) -> usize {
        self.handles.len()
    }

    pub fn is_empty(&self) -> bool {
        self.handles.is_empty()
    }

    /// Kills worker `i` abruptly (its connection drops; trials it was running are
    /// re-queued by the coordinator). Its blocking trial threads run to completion
    /// in the background and their results are discarded.
    pub fn abort(&self, i: usize) {
        self.handles[i].abort();
    }

    /// Waits for every worker to end (after `Coordinator::shutdown` they return Ok).
    /// An aborted worker shows as `None`.
    pub async fn join(self) -> Vec<Option<Result<(), WorkerError>>> {
        let mut out = Vec::with_capacity(self.handles.len());
        for h in self.handles {
            out.push(h.await.ok());
        }
        out
    }
}
