//! `skillopt optimize` as a user runs it: the binary, killed with SIGKILL mid-run and
//! resumed, must reach the result of an uninterrupted run; bad input must end with one
//! clear message and a non-zero exit. The kill test's trials run on the test kit's
//! deterministic math stand-in, so it takes seconds: the production binary has no test
//! executor, so those runs are this test binary re-started as a child process that runs
//! the CLI's very commands in-process with [`skillopt_cli::Hooks`] (see
//! [`stand_in_cli_child`]).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use clap::Parser;
use skillopt_testkit::MathExecutor;

const CHILD_ARGS_ENV: &str = "SKILLOPT_CLI_TEST_CHILD_ARGS";
const CHILD_DELAY_ENV: &str = "SKILLOPT_CLI_TEST_CHILD_DELAY_MS";

/// The child process of the tests below (not a test of its own): runs `skillopt ARGS`
/// (JSON array in [`CHILD_ARGS_ENV`]) in-process on the math stand-in, sleeping
/// [`CHILD_DELAY_ENV`] ms per trial, and exits as the binary would.
#[test]
#[ignore = "the child process of kill_9_mid_run_then_resume_gives_the_uninterrupted_result"]
fn stand_in_cli_child() {
    let Ok(args) = std::env::var(CHILD_ARGS_ENV) else {
        return;
    };
    let args: Vec<String> = serde_json::from_str(&args).unwrap();
    let delay_ms: u64 = std::env::var(CHILD_DELAY_ENV)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let hooks = skillopt_cli::Hooks {
        executor: Some(Arc::new(MathExecutor::with_delay(Duration::from_millis(
            delay_ms,
        )))),
    };
    let cli =
        skillopt_cli::Cli::try_parse_from(std::iter::once("skillopt".to_string()).chain(args))
            .unwrap_or_else(|e| e.exit());
    let code = match skillopt_cli::run(cli, &hooks) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("skillopt: error: {e:#}");
            1
        }
    };
    std::process::exit(code);
}

/// `skillopt ARGS` on the math stand-in (`delay_ms` per trial), as a child process.
fn stand_in(args: &[&str], delay_ms: u64) -> Command {
    let mut c = Command::new(std::env::current_exe().unwrap());
    c.args([
        "stand_in_cli_child",
        "--exact",
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ])
    .env(CHILD_ARGS_ENV, serde_json::to_string(args).unwrap())
    .env(CHILD_DELAY_ENV, delay_ms.to_string());
    c
}

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_skillopt")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmpdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "skillopt-cli-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_config(dir: &Path, n_max: u32) -> PathBuf {
    let behavior = repo().join("behaviors/thesis/original/GetUpBack.xml");
    let text = format!(
        r#"behavior = "{}"
type = "SlotBehavior"
objective = "get_up"
algorithm = "hc"
num_exp = 3
num_thread = 3
n_max = {n_max}
min_change = -5.0
max_change = 5.0
min_change_delta = -0.4
max_change_delta = 0.4
seed = 5
"#,
        behavior.display()
    );
    let path = dir.join("small.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn results(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("results.json")).expect("results.json");
    serde_json::from_str(&text).unwrap()
}

fn next_iteration(dir: &Path) -> Option<u64> {
    let text = std::fs::read_to_string(dir.join("checkpoint.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["next_iteration"].as_u64()
}

#[test]
fn kill_9_mid_run_then_resume_gives_the_uninterrupted_result() {
    let tmp = tmpdir("kill");
    let config = write_config(&tmp, 12);

    let reference = tmp.join("reference");
    let out = stand_in(
        &[
            "optimize",
            config.to_str().unwrap(),
            "--local-workers",
            "2",
            "--out",
            reference.to_str().unwrap(),
        ],
        0,
    )
    .stdin(Stdio::null())
    .output()
    .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    // The same run, slowed down (10 ms per trial) so it can be killed in the middle.
    let killed = tmp.join("killed");
    let mut child = stand_in(
        &[
            "optimize",
            config.to_str().unwrap(),
            "--local-workers",
            "2",
            "--out",
            killed.to_str().unwrap(),
        ],
        10,
    )
    .stdin(Stdio::null())
    .stdout(Stdio::null())
    .stderr(Stdio::null())
    .spawn()
    .unwrap();
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        if next_iteration(&killed).is_some_and(|n| n >= 4) {
            break;
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before it could be killed"
        );
        assert!(
            Instant::now() < deadline,
            "no checkpoint of iteration 4 within 60 s"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap(); // SIGKILL: no chance to clean up
    child.wait().unwrap();
    let at_kill = next_iteration(&killed).unwrap();
    assert!(at_kill < 13, "killed after the run finished ({at_kill})");

    let out = stand_in(
        &[
            "optimize",
            "--resume",
            killed.to_str().unwrap(),
            "--local-workers",
            "1",
        ],
        0,
    )
    .stdin(Stdio::null())
    .output()
    .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("resuming after iteration"), "{stderr}");

    let (a, b) = (results(&reference), results(&killed));
    assert_eq!(a["iterations"], b["iterations"]);
    assert_eq!(a["best_score"], b["best_score"]);
    assert_eq!(a["best_iteration"], b["best_iteration"]);
    assert_eq!(a["trials_run"], b["trials_run"]);
    assert_eq!(a["iterations"].as_array().unwrap().len(), 13);
    let best = |d: &Path| std::fs::read_to_string(d.join("best-GetUpBack.xml")).unwrap();
    assert_eq!(best(&reference), best(&killed));
    let _ = std::fs::remove_dir_all(tmp);
}

/// Runs `skillopt optimize ARGS` (the binary; every case fails before a trial runs);
/// returns its stderr after checking it failed.
fn fails(args: &[&str]) -> String {
    let out = Command::new(bin())
        .arg("optimize")
        .args(args)
        .args(["--local-workers", "1"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "succeeded: {args:?}\n{stderr}");
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    stderr
}

#[test]
fn bad_input_ends_with_one_clear_message() {
    let tmp = tmpdir("bad");
    let e = fails(&["/nonexistent/x.toml"]);
    assert!(e.contains("cannot read config /nonexistent/x.toml"), "{e}");
    assert_eq!(e.trim().lines().count(), 1, "{e}");

    let bad = tmp.join("bad.toml");
    std::fs::write(&bad, "behavior = \"x.xml\"\nnum_exp = \"three\"\n").unwrap();
    let e = fails(&[bad.to_str().unwrap()]);
    assert!(e.contains(&format!("{}:2:", bad.display())), "{e}");

    let config = write_config(&tmp, 2);
    let e = fails(&[config.to_str().unwrap(), "--algorithm", "newton"]);
    assert!(e.contains("unknown algorithm") && e.contains("hcr"), "{e}");

    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = taken.local_addr().unwrap().to_string();
    let out_dir = tmp.join("port");
    let e = fails(&[
        config.to_str().unwrap(),
        "--listen",
        &addr,
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(e.contains(&format!("cannot listen on {addr}")), "{e}");

    let e = fails(&["--resume", tmp.join("nothing-here").to_str().unwrap()]);
    assert!(e.contains("no such run directory"), "{e}");
    let _ = std::fs::remove_dir_all(tmp);
}
