//! The command lines a new user types, as the binaries run them: errors said once, a
//! closed pipe ending the program quietly, the shared token never shown on a command line,
//! and the demonstration's trials.mcap holding the robot's motion.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use skillopt_testkit::{TempDir, behavior_path};

fn skillopt() -> Command {
    Command::new(env!("CARGO_BIN_EXE_skillopt"))
}

fn worker() -> Command {
    Command::new(env!("CARGO_BIN_EXE_skillopt-worker"))
}

#[test]
fn an_unknown_robot_type_is_reported_once() {
    let out = skillopt()
        .args(["run"])
        .arg(behavior_path("thesis/original/GetUpBack.xml"))
        .args(["--scenario", "getup-back", "--robot-type", "9"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_eq!(
        stderr.matches("unknown robot type 9").count(),
        1,
        "said more than once: {stderr}"
    );
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
}

#[test]
fn run_plays_the_physics_variant_asked_for_and_names_a_bad_one() {
    let run = |extra: &[&str]| {
        let out = skillopt()
            .args(["run"])
            .arg(behavior_path("optimized/session2/GetUpBack.xml"))
            .args(["--scenario", "getup-back", "--seed", "1", "--json"])
            .args(extra)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).to_string(),
            stderr,
        )
    };
    let (code, default, err) = run(&[]);
    assert_eq!(code, Some(0), "{err}");
    // Measured: up on rapier's own settings (the default up to session 11, on which it was
    // optimized), fallen on the SimSpark-like default (docs/experiments.md, "Re-validation on
    // the default of session 12").
    let (code, rapier, err) = run(&["--physics", "rapier"]);
    assert_eq!(code, Some(0), "{err}");
    assert_ne!(default, rapier);
    let up = |json: &str| json.contains("\"fall\":false");
    assert!(up(&rapier) && !up(&default), "{rapier}\n{default}");
    let (code, _, err) = run(&["--physics", "drag_0.01"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--physics drag_0.01") && err.contains("simspark_drag"),
        "{err}"
    );
}

#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_every_binary_quietly() {
    use std::os::unix::process::ExitStatusExt;
    // The reading end is closed before the program starts, so its first write fails
    // (what `| head` does once it has its lines).
    for mut cmd in [
        {
            let mut c = skillopt();
            c.args(["model", "--json"]);
            c
        },
        {
            let mut c = skillopt();
            c.args(["model"]);
            c
        },
        {
            let mut c = worker();
            c.arg("--help");
            c
        },
    ] {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let out = cmd.stdout(writer).stderr(Stdio::piped()).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !stderr.contains("panicked") && !stderr.contains("Broken pipe"),
            "{cmd:?}: {stderr}"
        );
        assert_ne!(out.status.code(), Some(101), "{cmd:?} panicked: {stderr}");
        // Ended by SIGPIPE, as `cat` or `grep` are.
        assert_eq!(
            out.status.signal(),
            Some(libc_sigpipe()),
            "{cmd:?}: {:?}",
            out.status
        );
    }
}

#[cfg(unix)]
fn libc_sigpipe() -> i32 {
    13 // SIGPIPE on Linux and the BSDs
}

/// A one-iteration get-up config: 2 trials on the simulator.
fn tiny_config(dir: &Path) -> PathBuf {
    let text = format!(
        r#"behavior = "{}"
type = "SlotBehavior"
objective = "get_up"
algorithm = "hc"
num_exp = 1
num_thread = 1
n_max = 1
min_change = -2.0
max_change = 2.0
min_change_delta = -0.1
max_change_delta = 0.1
seed = 3
"#,
        behavior_path("thesis/original/GetUpBack.xml").display()
    );
    let path = dir.join("tiny.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// A generated token is written to RUN_DIR/token (0600) and never printed; a
/// `skillopt-worker --token-file` of that path joins and runs the trials.
#[test]
fn a_generated_token_goes_to_a_private_file_and_workers_join_with_it() {
    let tmp = TempDir::new("cli-token");
    let config = tiny_config(tmp.path());
    let run_dir = tmp.join("run");
    let mut coord = skillopt()
        .arg("optimize")
        .arg(&config)
        .args(["--local-workers", "0", "--no-motion", "--out"])
        .arg(&run_dir)
        .env_remove("SKILLOPT_TOKEN")
        .env_remove("SKILLOPT_TOKEN_FILE")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(coord.stderr.take().unwrap()).lines();
    let mut seen = String::new();
    let (addr, token_file) = loop {
        let line = lines
            .next()
            .expect("the coordinator ended before saying how workers join")
            .unwrap();
        seen.push_str(&line);
        seen.push('\n');
        if let Some(rest) = line.strip_prefix("workers join with: SKILLOPT_TOKEN_FILE=") {
            let (file, cmd) = rest.split_once(' ').unwrap();
            let addr = cmd.rsplit(' ').next().unwrap().to_string();
            break (addr, PathBuf::from(file));
        }
    };
    assert_eq!(token_file, run_dir.join("token"), "{seen}");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(&token_file).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o600, "token file mode {mode:o}");
    }
    let token = std::fs::read_to_string(&token_file).unwrap();
    let token = token.trim();
    assert!(token.len() >= 16, "{token:?}");

    let w = worker()
        .args(["--connect", &addr, "--threads", "1", "--token-file"])
        .arg(&token_file)
        .env_remove("SKILLOPT_TOKEN")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The rest of the coordinator's output, to its end (bounded by the worker's trials).
    let deadline = Instant::now() + Duration::from_secs(300);
    for line in lines {
        seen.push_str(&line.unwrap());
        seen.push('\n');
        assert!(Instant::now() < deadline, "no end within 300 s:\n{seen}");
    }
    let status = coord.wait().unwrap();
    let w = w.wait_with_output().unwrap();
    assert!(status.success(), "{seen}");
    assert!(w.status.success(), "{}", String::from_utf8_lossy(&w.stderr));
    assert!(!seen.contains(token), "the token was printed:\n{seen}");
    assert!(run_dir.join("results.json").is_file());
}

#[test]
fn a_bad_token_file_is_named_in_the_error() {
    let tmp = TempDir::new("cli-badtoken");
    let missing = tmp.join("no-such-token");
    let out = worker()
        .args(["--connect", "127.0.0.1:9", "--token-file"])
        .arg(&missing)
        .env_remove("SKILLOPT_TOKEN")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(&format!("--token-file {}", missing.display())),
        "{stderr}"
    );
    let empty = tmp.join("empty");
    std::fs::write(&empty, "\n").unwrap();
    let out = skillopt()
        .arg("optimize")
        .arg(tiny_config(tmp.path()))
        .args(["--local-workers", "1", "--no-motion", "--token-file"])
        .arg(&empty)
        .args(["--out"])
        .arg(tmp.join("run"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(&format!("--token-file {}", empty.display())) && stderr.contains("empty"),
        "{stderr}"
    );
}

/// The demonstration (`skillopt optimize` without a config, here cut to two iterations)
/// records the robot's motion in trials.mcap: the original skill and the best.
#[test]
fn the_demo_records_the_robot_getting_up() {
    let tmp = TempDir::new("cli-demo");
    let run_dir = tmp.join("demo");
    let out = skillopt()
        .args([
            "optimize",
            "--iterations",
            "2",
            "--local-workers",
            "2",
            "--out",
        ])
        .arg(&run_dir)
        .env_remove("SKILLOPT_TOKEN")
        .env_remove("SKILLOPT_TOKEN_FILE")
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let bytes = std::fs::read(run_dir.join("trials.mcap")).unwrap();
    let mut labels = Vec::new();
    let mut tf_frames = 0usize;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        match m.channel.topic.as_str() {
            "/motions" => {
                let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
                labels.push(v["label"].as_str().unwrap_or("").to_string());
            }
            "/robot/tf" => tf_frames += 1,
            _ => {}
        }
    }
    assert!(
        labels.iter().any(|l| l == "original"),
        "{labels:?}\n{stderr}"
    );
    assert!(labels.iter().any(|l| l == "best"), "{labels:?}\n{stderr}");
    // A get-up takes seconds: hundreds of 20 ms frames per motion.
    assert!(tf_frames > 200, "{tf_frames} frames");
}
