//! CPU accounting for the throughput figures: how much CPU the trials took (summed over
//! the threads that ran them) against the whole process, so the coordinator's own share
//! (process minus trials) can be reported even with local workers in the same process.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};

/// CPU time of the calling thread, ns (exact: `CLOCK_THREAD_CPUTIME_ID`). None where
/// unsupported. (An earlier version read /proc/thread-self/schedstat, whose counter is only
/// brought up to date at scheduler events, so short trials were under-counted and the
/// coordinator's share, process minus trials, came out several times too high.)
pub fn thread_cpu_ns() -> Option<u64> {
    skillopt_net::throughput::thread_cpu_ns()
}

/// This process's CPU time over all its threads, s (exact; see
/// [`skillopt_net::throughput::process_cpu_s`]).
pub fn process_cpu_s() -> Option<f64> {
    skillopt_net::throughput::process_cpu_s()
}

/// Wraps an executor and sums the thread CPU time of its trials.
pub struct CpuMeter {
    inner: Arc<dyn TrialExecutor>,
    trial_cpu_ns: AtomicU64,
    trials: AtomicU64,
}

impl CpuMeter {
    pub fn new(inner: Arc<dyn TrialExecutor>) -> Arc<Self> {
        Arc::new(Self {
            inner,
            trial_cpu_ns: AtomicU64::new(0),
            trials: AtomicU64::new(0),
        })
    }

    /// CPU spent inside trials so far, s.
    pub fn trial_cpu_s(&self) -> f64 {
        self.trial_cpu_ns.load(Ordering::Relaxed) as f64 * 1e-9
    }

    pub fn trials(&self) -> u64 {
        self.trials.load(Ordering::Relaxed)
    }
}

impl TrialExecutor for CpuMeter {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let t0 = thread_cpu_ns();
        let out = skillopt_net::run_trial_caught(self.inner.as_ref(), job, trial);
        if let (Some(a), Some(b)) = (t0, thread_cpu_ns()) {
            self.trial_cpu_ns
                .fetch_add(b.saturating_sub(a), Ordering::Relaxed);
        }
        self.trials.fetch_add(1, Ordering::Relaxed);
        out
    }
}

/// Peak resident set size of this process, bytes (Linux: `VmHWM` of /proc/self/status).
pub fn peak_rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
