//! The real `skillopt-worker` binary and the deploy/ scripts against a loopback
//! coordinator. Needs the binary built first, so it is ignored by default:
//!
//! ```text
//! cargo build -p skillopt-cli --bin skillopt-worker
//! SKILLOPT_WORKER_BIN=$PWD/target/debug/skillopt-worker \
//!   cargo test -p skillopt-net --test binary -- --ignored
//! ```

use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::Duration;

use skillopt_net::{Coordinator, CoordinatorOptions, JobSpec, Token, TrialSpec};
use tokio::process::Command;

const BOUND: Duration = Duration::from_secs(60);

fn worker_bin() -> PathBuf {
    PathBuf::from(
        std::env::var("SKILLOPT_WORKER_BIN")
            .expect("set SKILLOPT_WORKER_BIN to the skillopt-worker binary"),
    )
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

fn job() -> JobSpec {
    JobSpec {
        job_id: "binary-test".into(),
        behavior_xml: String::new(),
        robot_type: 0,
        scenario: "none".into(),
        options: Default::default(),
        extension: serde_json::Value::Null,
    }
}

fn specs(n: u64) -> Vec<TrialSpec> {
    (0..n)
        .map(|i| TrialSpec {
            trial_id: i,
            candidate: 0,
            experiment: i as u32,
            seed: i,
            skill_wire: "0 1".into(),
        })
        .collect()
}

async fn coordinator(token: &Token) -> Coordinator {
    let c = Coordinator::bind("127.0.0.1:0", token.clone(), CoordinatorOptions::default())
        .await
        .unwrap();
    c.set_job(job());
    c
}

/// Runs `cmd` against a fresh coordinator: it must join, return an outcome for
/// every trial, and exit 0 after the shutdown.
async fn joins_runs_and_exits_0(mut cmd: Command, token: &Token, c: Coordinator) {
    let mut child = cmd.stdin(Stdio::null()).kill_on_drop(true).spawn().unwrap();
    let out = tokio::time::timeout(BOUND, c.evaluate(specs(6)))
        .await
        .expect("trials done");
    assert_eq!(
        out.iter().map(|o| o.trial_id).collect::<Vec<_>>(),
        (0..6).collect::<Vec<_>>()
    );
    assert_eq!(c.stats().workers_authenticated, 1);
    let _ = token;
    c.shutdown();
    let status = tokio::time::timeout(BOUND, child.wait())
        .await
        .expect("worker exits")
        .unwrap();
    assert!(status.success(), "{status}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs SKILLOPT_WORKER_BIN"]
async fn binary_with_token_in_the_environment() {
    let token = Token::generate();
    let c = coordinator(&token).await;
    let mut cmd = Command::new(worker_bin());
    cmd.args(["--connect", &c.local_addr().to_string(), "--threads", "2"])
        .env("SKILLOPT_TOKEN", token.expose_secret());
    joins_runs_and_exits_0(cmd, &token, c).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs SKILLOPT_WORKER_BIN"]
async fn slurm_script_outside_slurm() {
    let token = Token::generate();
    let c = coordinator(&token).await;
    let dir = std::env::temp_dir().join(format!("skillopt-slurm-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let token_file = dir.join("token");
    std::fs::write(&token_file, token.expose_secret()).unwrap();
    let mut cmd = Command::new("bash");
    cmd.arg(repo_root().join("deploy/slurm/skillopt-worker.sbatch"))
        .env("SKILLOPT_COORDINATOR", c.local_addr().to_string())
        .env("SKILLOPT_TOKEN_FILE", &token_file)
        .env("SKILLOPT_WORKER_BIN", worker_bin())
        .env("SLURM_CPUS_PER_TASK", "2")
        .env("SLURM_ARRAY_JOB_ID", "77")
        .env("SLURM_ARRAY_TASK_ID", "3")
        .env_remove("SKILLOPT_TOKEN");
    joins_runs_and_exits_0(cmd, &token, c).await;
    std::fs::remove_dir_all(&dir).unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs SKILLOPT_WORKER_BIN"]
async fn htcondor_wrapper_in_a_scratch_dir() {
    let token = Token::generate();
    let c = coordinator(&token).await;
    // What HTCondor's file transfer leaves in the job's scratch directory.
    let scratch = std::env::temp_dir().join(format!("skillopt-condor-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    std::fs::copy(worker_bin(), scratch.join("skillopt-worker")).unwrap();
    std::fs::write(scratch.join("skillopt-token"), token.expose_secret()).unwrap();
    let mut cmd = Command::new("sh");
    cmd.arg(repo_root().join("deploy/htcondor/skillopt-worker.sh"))
        .args([&c.local_addr().to_string(), "2", "12.0"])
        .current_dir(&scratch)
        .env_remove("SKILLOPT_TOKEN");
    joins_runs_and_exits_0(cmd, &token, c).await;
    assert!(
        !scratch.join("skillopt-token").exists(),
        "the wrapper removes the token file"
    );
    std::fs::remove_dir_all(&scratch).unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs SKILLOPT_WORKER_BIN"]
async fn binary_errors_are_one_clear_line_and_nonzero() {
    let c = coordinator(&Token::generate()).await;
    let run = |args: Vec<String>, token: Option<&str>| {
        let mut cmd = Command::new(worker_bin());
        cmd.args(args)
            .env_remove("SKILLOPT_TOKEN")
            .stdin(Stdio::null());
        if let Some(t) = token {
            cmd.env("SKILLOPT_TOKEN", t);
        }
        async move {
            tokio::time::timeout(BOUND, cmd.output())
                .await
                .expect("exits")
                .unwrap()
        }
    };
    let addr = c.local_addr().to_string();
    let wrong = run(vec!["--connect".into(), addr.clone()], Some("wrong")).await;
    assert_eq!(wrong.status.code(), Some(1));
    let err = String::from_utf8_lossy(&wrong.stderr);
    assert!(
        err.contains("skillopt-worker: error: the coordinator at") && err.contains("wrong token"),
        "{err}"
    );

    let free = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .to_string();
    let gone = run(
        vec![
            "--connect".into(),
            free.clone(),
            "--give-up-after".into(),
            "1".into(),
        ],
        Some("t"),
    )
    .await;
    assert_eq!(gone.status.code(), Some(1));
    let err = String::from_utf8_lossy(&gone.stderr);
    assert!(
        err.contains(&format!("could not reach a coordinator at {free}")),
        "{err}"
    );

    let no_token = run(vec!["--connect".into(), addr], None).await;
    assert_eq!(no_token.status.code(), Some(2), "clap: missing --token");
    assert!(String::from_utf8_lossy(&no_token.stderr).contains("--token"));
}

/// The batch script as a real job array, on a Slurm whose nodes reach this machine's
/// loopback (a single-node Slurm on this machine: `apt-get install slurm-wlm`, see
/// docs/distributed.md). Also needs SKILLOPT_WORKER_BIN.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "needs SKILLOPT_WORKER_BIN and a local Slurm (sbatch)"]
async fn slurm_job_array_on_a_local_slurm() {
    let token = Token::generate();
    let c = coordinator(&token).await;
    let dir = std::env::temp_dir().join(format!("skillopt-sbatch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let token_file = dir.join("token");
    std::fs::write(&token_file, token.expose_secret()).unwrap();
    let mut sbatch = Command::new("sbatch");
    sbatch
        .args([
            "--wait",
            "--array=0-1",
            "--cpus-per-task=1",
            "--mem-per-cpu=100M",
            "--time=00:05:00",
        ])
        .arg(format!("--output={}/worker-%A_%a.log", dir.display()))
        .arg(repo_root().join("deploy/slurm/skillopt-worker.sbatch"))
        .env("SKILLOPT_COORDINATOR", c.local_addr().to_string())
        .env("SKILLOPT_TOKEN_FILE", &token_file)
        .env("SKILLOPT_WORKER_BIN", worker_bin())
        .env_remove("SKILLOPT_TOKEN")
        .stdin(Stdio::null())
        .kill_on_drop(true);
    let mut job = sbatch.spawn().unwrap();
    let mut stats = c.watch_stats();
    tokio::time::timeout(BOUND, stats.wait_for(|s| s.workers_authenticated == 2))
        .await
        .expect("both array tasks join")
        .unwrap();
    let out = tokio::time::timeout(BOUND, c.evaluate(specs(8)))
        .await
        .expect("trials done");
    assert_eq!(out.len(), 8);
    assert_eq!(
        c.stats().worker_threads,
        2,
        "--threads came from SLURM_CPUS_PER_TASK=1, twice"
    );
    c.shutdown();
    let status = tokio::time::timeout(BOUND, job.wait())
        .await
        .expect("array ends")
        .unwrap();
    assert!(
        status.success(),
        "sbatch --wait: {status} (logs in {})",
        dir.display()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
