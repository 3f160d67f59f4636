//! Throughput measurement of the network layer with a CPU-bound stand-in trial,
//! for `docs/performance.md` (issue 5: trials/s with 1 vs 2 local workers, and the
//! coordinator's share of the CPU). Run it with
//! `cargo test -p skillopt-net --test throughput -- --ignored --nocapture`.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use super::{
    Coordinator, CoordinatorOptions, JobSpec, Token, TrialExecutor, TrialOutcome, TrialSpec, mix64,
    spawn_local_workers,
};

/// A deterministic CPU-bound executor: `iterations` rounds of a 64-bit mixer
/// seeded by the trial's seed and wire string. Records its busy (wall) time and,
/// on Linux, the CPU time its threads spent in it.
pub struct SpinExecutor {
    pub iterations: u64,
    busy_ns: AtomicU64,
    cpu_ns: AtomicU64,
}

impl SpinExecutor {
    pub fn new(iterations: u64) -> Self {
        Self {
            iterations,
            busy_ns: AtomicU64::new(0),
            cpu_ns: AtomicU64::new(0),
        }
    }

    pub fn busy_s(&self) -> f64 {
        self.busy_ns.load(Ordering::Relaxed) as f64 * 1e-9
    }

    pub fn cpu_s(&self) -> f64 {
        self.cpu_ns.load(Ordering::Relaxed) as f64 * 1e-9
    }
}

/// CPU time of the calling thread, ns (`CLOCK_THREAD_CPUTIME_ID`: exact, unlike
/// the tick-based or lazily updated /proc counters). None where unsupported.
pub fn thread_cpu_ns() -> Option<u64> {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: clock_gettime only writes the timespec we pass.
        let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
        (rc == 0).then(|| ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

impl TrialExecutor for SpinExecutor {
    fn run(&self, _job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let t0 = Instant::now();
        let cpu0 = thread_cpu_ns();
        let mut h = trial.seed;
        for b in trial.skill_wire.bytes() {
            h = mix64(h ^ u64::from(b));
        }
        for _ in 0..self.iterations {
            h = mix64(h);
        }
        self.busy_ns
            .fetch_add(t0.elapsed().as_nanos() as u64, Ordering::Relaxed);
        if let (Some(a), Some(b)) = (cpu0, thread_cpu_ns()) {
            self.cpu_ns
                .fetch_add(b.saturating_sub(a), Ordering::Relaxed);
        }
        TrialOutcome {
            trial_id: trial.trial_id,
            data_line: format!("{h}"),
            failed: None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct ThroughputReport {
    pub workers: usize,
    pub threads_per_worker: u32,
    pub trials: usize,
    pub wall_s: f64,
    pub trials_per_s: f64,
    /// Wall time spent inside the executor, summed over threads.
    pub executor_busy_s: f64,
    /// CPU time spent inside the executor, summed over threads (0 where unknown).
    pub executor_cpu_s: f64,
    /// The whole process's CPU time during the batch (Linux /proc; None elsewhere).
    pub process_cpu_s: Option<f64>,
}

impl ThroughputReport {
    /// CPU spent outside the executor (coordinator + worker networking, both in
    /// this process) as a fraction of the executor's CPU: an upper bound on the
    /// coordinator's share. Process CPU has 10 ms resolution, so use long runs.
    pub fn overhead_fraction(&self) -> Option<f64> {
        if self.executor_cpu_s <= 0.0 {
            return None;
        }
        self.process_cpu_s
            .map(|cpu| (cpu - self.executor_cpu_s).max(0.0) / self.executor_cpu_s)
    }
}

/// This process's CPU time over all its threads, also those that have exited, s (exact:
/// `CLOCK_PROCESS_CPUTIME_ID`, not /proc's 10 ms ticks). None where unsupported.
pub fn process_cpu_s() -> Option<f64> {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: clock_gettime only writes the timespec we pass.
        let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
        (rc == 0).then_some(ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9)
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// Runs `trials` spin trials of `iterations` each through a loopback coordinator
/// and `workers` local workers of `threads_each` slots. Call inside a
/// multi-threaded tokio runtime.
pub async fn measure(
    workers: usize,
    threads_each: u32,
    trials: usize,
    iterations: u64,
) -> ThroughputReport {
    let coord = Coordinator::bind(
        "127.0.0.1:0",
        Token::generate(),
        CoordinatorOptions::default(),
    )
    .await
    .expect("bind loopback");
    coord.set_job(JobSpec {
        job_id: "throughput".into(),
        behavior_xml: String::new(),
        robot_type: 0,
        scenario: "spin".into(),
        options: Default::default(),
        extension: serde_json::Value::Null,
    });
    let exec = Arc::new(SpinExecutor::new(iterations));
    let local = spawn_local_workers(&coord, workers, threads_each, exec.clone());
    let specs: Vec<TrialSpec> = (0..trials as u64)
        .map(|i| TrialSpec {
            trial_id: i,
            candidate: i / 14,
            experiment: (i % 14) as u32,
            seed: i,
            skill_wire: format!("{i} 0.5 1.5"),
        })
        .collect();
    let cpu0 = process_cpu_s();
    let t0 = Instant::now();
    let outcomes = coord.evaluate(specs).await;
    let wall_s = t0.elapsed().as_secs_f64();
    let cpu1 = process_cpu_s();
    assert_eq!(outcomes.len(), trials);
    coord.shutdown();
    let _ = local.join().await;
    ThroughputReport {
        workers,
        threads_per_worker: threads_each,
        trials,
        wall_s,
        trials_per_s: trials as f64 / wall_s,
        executor_busy_s: exec.busy_s(),
        executor_cpu_s: exec.cpu_s(),
        process_cpu_s: cpu0.zip(cpu1).map(|(a, b)| b - a),
    }
}
