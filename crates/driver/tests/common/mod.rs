//! Set-up shared by the driver's loopback tests (`loopback.rs`, `robust.rs`): the small
//! GetUpBack hill climb they configure, a loopback coordinator with local stand-in workers,
//! and driving a run on it to its end or to a stop.
// Each test binary uses its own part of this module.
#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use skillopt_driver::{BehaviorSource, DriveOptions, EndReason, Observer, Run, RunSetup};
use skillopt_net::{Coordinator, CoordinatorOptions, Token, TrialExecutor, spawn_local_workers};

/// A file of the repository, as text.
pub fn read(rel: &str) -> String {
    let p = skillopt_testkit::repo_root().join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// A fresh path under the temporary directory (not created; removed if it exists).
pub fn tmpdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "skillopt-driver-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A small hill climb on GetUpBack: 1 + 6 iterations x 3 candidates x 3 experiments, with
/// `extra` (more keys, or a table such as `[robust]`) appended.
pub fn getupback_config(algorithm: &str, extra: &str) -> String {
    format!(
        r#"
behavior = "GetUpBack.xml"
type = "SlotBehavior"
objective = "get_up"
algorithm = "{algorithm}"
num_exp = 3
num_thread = 3
n_max = 6
min_change = -5.0
max_change = 5.0
min_change_delta = -0.4
max_change_delta = 0.4
seed = 11
{extra}"#
    )
}

/// A run set-up of `config` (named `file` in errors) on the thesis's original GetUpBack.
pub fn getupback_setup(config: &str, file: &str) -> RunSetup {
    RunSetup::new(
        config,
        file,
        BehaviorSource::Text {
            name: "GetUpBack.xml".into(),
            xml: read("behaviors/thesis/original/GetUpBack.xml"),
        },
        None,
        None,
        None,
    )
    .expect("valid setup")
}

pub fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap()
}

/// Fast heartbeats, so a lost worker is noticed within seconds.
pub fn options() -> CoordinatorOptions {
    CoordinatorOptions {
        heartbeat_interval: Duration::from_millis(100),
        silence_timeout: Duration::from_secs(3),
        ..CoordinatorOptions::default()
    }
}

pub struct Quiet;
impl Observer for Quiet {}

/// Drives `run` on a fresh loopback coordinator with `workers` local workers of one slot each
/// running `exec`; with `stop_after`, stops it (as Ctrl-C does) once that many trials are
/// done. Returns why it ended, and the run.
pub fn drive(
    mut run: Run,
    exec: Arc<dyn TrialExecutor>,
    workers: usize,
    stop_after: Option<u64>,
) -> (EndReason, Run) {
    let end = runtime().block_on(async {
        let coord = Coordinator::bind("127.0.0.1:0", Token::generate(), options())
            .await
            .unwrap();
        let local = spawn_local_workers(&coord, workers, 1, exec);
        let (tx, rx) = tokio::sync::watch::channel(false);
        // Without a stop the sender is held until the run ends.
        let _held = match stop_after {
            Some(after) => {
                let mut stats = coord.watch_stats();
                tokio::spawn(async move {
                    let _ = stats.wait_for(|s| s.trials_completed >= after).await;
                    let _ = tx.send(true);
                });
                None
            }
            None => Some(tx),
        };
        let end = run
            .drive(&coord, DriveOptions::new(rx), &mut Quiet)
            .await
            .unwrap();
        coord.shutdown();
        local.join().await;
        end
    });
    (end.reason, run)
}

/// [`drive`] to the end; asserts that the run finished.
pub fn drive_to_end(run: Run, exec: Arc<dyn TrialExecutor>, workers: usize) {
    let (reason, _) = drive(run, exec, workers, None);
    assert_eq!(reason, EndReason::Finished);
}
