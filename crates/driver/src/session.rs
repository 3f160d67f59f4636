//! One `skillopt optimize` session as a blocking call: its own tokio runtime, the
//! coordinator, the local worker, Ctrl-C handling, and the driver; what the CLI prints
//! comes back in a [`SessionReport`]. Keeps the CLI thin (and free of tokio).

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Instant;

use super::cpu::{CpuMeter, process_cpu_s};
use super::{DriveEnd, DriveOptions, DriverError, MotionRecorder, Observer, Run};
use skillopt_net::{Coordinator, CoordinatorOptions, Token, TrialExecutor, spawn_local_workers};

pub struct SessionOptions {
    /// Address to listen on (`127.0.0.1:0`: loopback, any free port).
    pub listen: String,
    pub token: Token,
    /// Trials run at once in this process (one local worker with this many slots); 0: none.
    pub local_threads: u32,
    /// What local trials run on (the simulator, or a stand-in in tests).
    pub executor: Arc<dyn TrialExecutor>,
    pub motion: Option<Arc<dyn MotionRecorder>>,
    pub coordinator: CoordinatorOptions,
    /// Ctrl-C stops the run cleanly (a second one exits the process with 130).
    pub handle_ctrl_c: bool,
}

pub struct SessionReport {
    pub end: DriveEnd,
    pub addr: SocketAddr,
    pub wall_s: f64,
    /// CPU of the whole process during the session, s (Linux).
    pub process_cpu_s: Option<f64>,
    /// CPU spent inside local trials, s.
    pub trial_cpu_s: f64,
    pub local_trials: u64,
    /// CPU of the motion re-runs for trials.mcap (trials too, but not the workers'), s.
    pub motion_cpu_s: f64,
    /// Peak resident memory of the process, bytes (Linux).
    pub peak_rss_bytes: Option<u64>,
}

impl SessionReport {
    /// CPU of the coordinator (and the local worker's networking): the process minus
    /// its trials and motion re-runs.
    pub fn coordinator_cpu_s(&self) -> Option<f64> {
        self.process_cpu_s
            .map(|p| (p - self.trial_cpu_s - self.motion_cpu_s).max(0.0))
    }
}

/// Runs `run` until it finishes or is stopped. `on_listening` is called once the
/// coordinator is bound (to print how workers join).
pub fn run_session(
    run: &mut Run,
    options: SessionOptions,
    on_listening: impl FnOnce(SocketAddr),
    observer: &mut dyn Observer,
) -> Result<SessionReport, DriverError> {
    let rt = tokio::runtime::Builder::new_multi_thread()
        // The coordinator, the driver and the local worker's networking are light; the
        // trials themselves run on tokio's blocking pool.
        .worker_threads(1)
        .enable_all()
        .build()
        .map_err(|e| DriverError::Invalid(format!("cannot start the async runtime: {e}")))?;
    rt.block_on(async move {
        let mut coordinator_options = options.coordinator.clone();
        coordinator_options
            .trial_timeout
            .get_or_insert_with(|| super::default_trial_timeout(run.setup().scenario));
        let coordinator = Coordinator::bind(
            options.listen.as_str(),
            options.token.clone(),
            coordinator_options,
        )
        .await
        .map_err(|e| DriverError::Invalid(format!("cannot listen on {}: {e}", options.listen)))?;
        let addr = coordinator.local_addr();
        on_listening(addr);
        let meter = CpuMeter::new(options.executor.clone());
        let local = (options.local_threads > 0)
            .then(|| spawn_local_workers(&coordinator, 1, options.local_threads, meter.clone()));

        let (stop_tx, stop_rx) = tokio::sync::watch::channel(false);
        let ctrl_c = options.handle_ctrl_c.then(|| {
            tokio::spawn(async move {
                if tokio::signal::ctrl_c().await.is_ok() {
                    eprintln!("\ninterrupted: stopping (Ctrl-C again to quit at once)");
                    let _ = stop_tx.send(true);
                    if tokio::signal::ctrl_c().await.is_ok() {
                        eprintln!("interrupted twice: quitting; the last checkpoint is kept");
                        std::process::exit(130);
                    }
                }
            })
        });
        let mut drive = DriveOptions::new(stop_rx);
        drive.motion = options.motion.clone();
        let cpu0 = process_cpu_s();
        let t0 = Instant::now();
        let motion0 = run.motion_cpu_s();
        let end = run.drive(&coordinator, drive, observer).await;
        let wall_s = t0.elapsed().as_secs_f64();
        let cpu1 = process_cpu_s();
        coordinator.shutdown();
        // shutdown() queues a Shutdown frame for every worker; give the writer tasks a
        // moment to send them before the runtime (and its tasks) is dropped, so remote
        // workers exit at once instead of retrying a vanished coordinator until they give up.
        tokio::time::sleep(std::time::Duration::from_millis(200)).await;
        if let Some(l) = local {
            let _ = l.join().await;
        }
        if let Some(h) = ctrl_c {
            h.abort();
        }
        Ok(SessionReport {
            end: end?,
            addr,
            wall_s,
            process_cpu_s: cpu0.zip(cpu1).map(|(a, b)| b - a),
            trial_cpu_s: meter.trial_cpu_s(),
            local_trials: meter.trials(),
            motion_cpu_s: run.motion_cpu_s() - motion0,
            peak_rss_bytes: super::cpu::peak_rss_bytes(),
        })
    })
}
