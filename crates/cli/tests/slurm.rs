//! deploy/slurm/single-node.sh for real: a single-node Slurm (Debian's slurm-wlm + munge)
//! runs deploy/slurm/skillopt-worker.sbatch as a two-task job array against a loopback
//! coordinator that has no local workers, and the run must reach exactly the result of the
//! same config and seed on local workers. Needs root and slurm-wlm, munge and jq
//! (`deploy/slurm/single-node.sh --install` installs them); skips with a message otherwise.
//! Two short optimizations on the real simulator: about 15 s, in the test profile too.
//!
//! ```text
//! cargo test -p skillopt-cli --test slurm -- --nocapture
//! ```

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn on_path(cmd: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(cmd).is_file()))
        || ["/usr/sbin", "/sbin"]
            .iter()
            .any(|d| Path::new(d).join(cmd).is_file())
}

fn is_root() -> bool {
    // The real uid, as /proc reports it (no libc call needed for one number).
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Uid:"))
                .and_then(|rest| rest.split_whitespace().next().map(|u| u == "0"))
        })
        .unwrap_or(false)
}

fn json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// results.json without the fields that measure time (they differ between any two runs).
fn results_but_timings(run: &Path) -> serde_json::Value {
    let mut v = json(&run.join("results.json"));
    let obj = v.as_object_mut().expect("results.json is an object");
    for key in ["wall_time_s", "trials_per_s"] {
        assert!(obj.remove(key).is_some(), "results.json has {key}");
    }
    v
}

#[test]
fn slurm_job_array_reaches_the_local_result() {
    let missing: Vec<&str> = ["slurmctld", "slurmd", "sbatch", "munged", "jq"]
        .into_iter()
        .filter(|c| !on_path(c))
        .collect();
    if !missing.is_empty() {
        eprintln!(
            "skipping: {} not installed (Debian: apt-get install slurm-wlm munge jq, or \
             deploy/slurm/single-node.sh --install)",
            missing.join(", ")
        );
        return;
    }
    if !is_root() {
        eprintln!("skipping: deploy/slurm/single-node.sh must run as root (slurmd starts jobs)");
        return;
    }

    let work = std::env::temp_dir().join(format!("skillopt-slurm-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_skillopt"))
        .parent()
        .unwrap()
        .to_path_buf();
    // Two ports the OS just had free (both held at once, so they differ): a Slurm
    // already running here on the default ports is left alone.
    let listeners: Vec<_> = (0..2)
        .map(|_| std::net::TcpListener::bind("127.0.0.1:0").unwrap())
        .collect();
    let ports: Vec<String> = listeners
        .iter()
        .map(|l| l.local_addr().unwrap().port().to_string())
        .collect();
    let ports = ports.join(",");
    drop(listeners);
    // Every wait inside the script is bounded (daemons 20-60 s, each run --timeout).
    let out = Command::new(repo().join("deploy/slurm/single-node.sh"))
        .arg("--work-dir")
        .arg(&work)
        .arg("--bin-dir")
        .arg(&bin_dir)
        .args(["--iterations", "3", "--seed", "11", "--tasks", "2"])
        .args(["--timeout", "600", "--ports", &ports])
        .stdin(Stdio::null())
        .output()
        .expect("run deploy/slurm/single-node.sh");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}");
    assert!(
        out.status.success(),
        "single-node.sh: {}\n{stdout}\n{stderr}",
        out.status
    );
    assert!(stdout.contains("RESULT: equal"), "{stdout}");

    // Independently of the script's own comparison: the two run directories.
    let slurm_run = work.join("slurm-run");
    let local_run = work.join("local-run");
    let slurm = results_but_timings(&slurm_run);
    let local = results_but_timings(&local_run);
    assert_eq!(slurm, local, "results.json (timings aside)");
    let trials = slurm["trials_run"].as_u64().unwrap();
    // demo.toml: 3 experiments for the original + 3 iterations x 4 candidates x 3.
    assert_eq!(trials, 3 + 3 * 4 * 3, "trials_run");
    let best_x = |run: &Path| json(&run.join("checkpoint.json"))["best"]["x"].clone();
    assert!(best_x(&slurm_run).as_array().is_some_and(|x| !x.is_empty()));
    assert_eq!(
        best_x(&slurm_run),
        best_x(&local_run),
        "best decision vector"
    );

    // The Slurm run had no local workers, so its trials ran in the array's tasks: both
    // joined the coordinator under the name the batch script gives them.
    let coordinator_log = std::fs::read_to_string(work.join("log/coordinator.log")).unwrap();
    for task in 0..2 {
        assert!(
            coordinator_log.lines().any(|l| l.contains("worker slurm-")
                && l.contains(&format!("_{task}@"))
                && l.contains("joined with 1 thread")),
            "array task {task} joined (coordinator log):\n{coordinator_log}"
        );
    }
    std::fs::remove_dir_all(&work).unwrap();
}
