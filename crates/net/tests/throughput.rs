//! Throughput of the network layer (issue 5 asks for 1 vs 2 local workers at least
//! 1.8x apart on the 2-core machine, and the coordinator's CPU below 2 % of the
//! workers'). A measurement, not a gate, so it is ignored by default:
//! `cargo test -p skillopt-net --test throughput -- --ignored --nocapture`.

use skillopt_net::throughput::{ThroughputReport, measure};

fn print(r: &ThroughputReport) {
    println!(
        "workers {} x {} thread(s): {} trials in {:.3} s = {:.1} trials/s; executor wall {:.3} s, \
         executor CPU {:.3} s, process CPU {:.2} s, non-executor CPU / executor CPU {:.4}",
        r.workers,
        r.threads_per_worker,
        r.trials,
        r.wall_s,
        r.trials_per_s,
        r.executor_busy_s,
        r.executor_cpu_s,
        r.process_cpu_s.unwrap_or(f64::NAN),
        r.overhead_fraction().unwrap_or(f64::NAN)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "measurement; run with --ignored --nocapture"]
async fn net_throughput() {
    // ~20 ms of CPU per trial: the order of a short skill on the sim.
    let iterations = 6_000_000;
    let trials = 200;
    let one = measure(1, 1, trials, iterations).await;
    print(&one);
    let two = measure(2, 1, trials, iterations).await;
    print(&two);
    println!(
        "speed-up 2 vs 1 worker: {:.2}x",
        two.trials_per_s / one.trials_per_s
    );
    // Network cost alone: trials that do (almost) nothing.
    let empty = measure(2, 1, 2000, 0).await;
    print(&empty);
}

/// A quick, always-run sanity check of the helper itself.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn measure_runs_every_trial() {
    let r = measure(2, 1, 20, 100_000).await;
    assert_eq!(r.trials, 20);
    assert!(r.trials_per_s > 0.0 && r.wall_s > 0.0);
    assert!(r.executor_busy_s > 0.0);
    if cfg!(target_os = "linux") {
        assert!(r.executor_cpu_s > 0.0 && r.process_cpu_s.is_some());
    }
}
