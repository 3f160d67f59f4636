//! `skillopt run --server`: the trial on a real SimSpark through the command line. A
//! server that is not there, or never answers, is a clear error in bounded time; with
//! rcssserver3d on PATH (`. ../shared/simspark/env.sh`) a live get-up prints the sim path's
//! JSON keys (skipped with a message otherwise).

use std::collections::BTreeSet;
use std::net::TcpListener;
use std::process::Command;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use skillopt_simspark::server::find_rcssserver3d;
use skillopt_simspark::{LocalServer, ServerOptions};
use skillopt_testkit::behavior_path;

fn skillopt() -> Command {
    Command::new(env!("CARGO_BIN_EXE_skillopt"))
}

fn getup_back(server: &str, monitor: &str) -> Command {
    let mut c = skillopt();
    c.arg("run")
        .arg(behavior_path("thesis/original/GetUpBack.xml"))
        .args(["--scenario", "getup-back", "--seed", "0", "--json"])
        .args(["--server", server, "--monitor", monitor]);
    c
}

/// A loopback port nobody listens on (bound, then released).
fn unused_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[test]
fn a_server_that_is_not_there_fails_fast_naming_the_address() {
    let addr = format!("127.0.0.1:{}", unused_port());
    let mon = format!("127.0.0.1:{}", unused_port());
    let t0 = Instant::now();
    let out = getup_back(&addr, &mon).output().unwrap();
    let took = t0.elapsed();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains(&mon), "does not name {mon}: {stderr}");
    assert!(took < Duration::from_secs(10), "took {took:?}: {stderr}");
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn a_server_that_accepts_but_never_answers_is_an_error_within_10_s() {
    // Accepts agent and monitor connections, reads nothing, sends nothing.
    let agent = TcpListener::bind("127.0.0.1:0").unwrap();
    let monitor = TcpListener::bind("127.0.0.1:0").unwrap();
    let (a, m) = (
        agent.local_addr().unwrap().to_string(),
        monitor.local_addr().unwrap().to_string(),
    );
    let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let stop = done.clone();
    let hold = std::thread::spawn(move || {
        let mut kept = Vec::new();
        agent.set_nonblocking(true).unwrap();
        monitor.set_nonblocking(true).unwrap();
        let t0 = Instant::now();
        while t0.elapsed() < Duration::from_secs(15) && !stop.load(Ordering::Relaxed) {
            for l in [&agent, &monitor] {
                if let Ok((s, _)) = l.accept() {
                    kept.push(s);
                }
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        kept.len()
    });
    let t0 = Instant::now();
    let out = getup_back(&a, &m).output().unwrap();
    let took = t0.elapsed();
    done.store(true, Ordering::Relaxed);
    let stderr = String::from_utf8_lossy(&out.stderr);
    eprintln!("{stderr}");
    assert!(!out.status.success(), "{stderr}");
    assert!(took < Duration::from_secs(10), "took {took:?}: {stderr}");
    assert!(
        stderr.contains(&a) || stderr.contains(&m),
        "names neither address: {stderr}"
    );
    assert!(stderr.contains("within"), "not a deadline error: {stderr}");
    // the session connected both: the stall was on real connections
    assert!(hold.join().unwrap() >= 2);
}

fn json_keys(stdout: &[u8]) -> (BTreeSet<String>, serde_json::Value) {
    let text = String::from_utf8_lossy(stdout);
    let line = text.lines().next().unwrap_or_default();
    let v: serde_json::Value =
        serde_json::from_str(line).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"));
    let keys = v.as_object().unwrap().keys().cloned().collect();
    (keys, v)
}

#[test]
fn live_thesis_getup_back_on_simspark_prints_the_sim_paths_json() {
    if find_rcssserver3d().is_none() {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
        return;
    }
    let srv = LocalServer::start(&ServerOptions::default()).expect("server starts");
    let out = getup_back(&srv.agent_addr(), &srv.monitor_addr())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let (server_keys, v) = json_keys(&out.stdout);

    let sim = skillopt()
        .arg("run")
        .arg(behavior_path("thesis/original/GetUpBack.xml"))
        .args(["--scenario", "getup-back", "--seed", "0", "--json"])
        .output()
        .unwrap();
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let (sim_keys, _) = json_keys(&sim.stdout);
    assert_eq!(server_keys, sim_keys);

    // tests/golden/simspark/thesis_getup_back_t0.csv: up, torso 0.359 m at the end
    assert_eq!(v["fall"], false, "{v}");
    assert_eq!(v["upright"], true, "{v}");
    assert_eq!(v["scenario"], "getup-back", "{v}");
    let h = v["torso_height"].as_f64().unwrap();
    assert!((h - 0.359).abs() < 0.01, "{v}");
    let t = v["time"].as_f64().unwrap();
    assert!(t > 0.5 && t < 10.0, "{v}");
    // FCP's up time (session 15: every get-up has one): the torso stays above 0.30 m with its
    // up axis within 30 deg of vertical from some cycle of the skill or the 2 s wait on.
    let up_time = v["up_time"]
        .as_f64()
        .expect("an upright get-up has an up_time");
    assert!(up_time > 0.3 && up_time <= t + 2.0, "{v}");
}

#[test]
fn live_trace_on_simspark_prints_the_sim_paths_trace_lines() {
    if find_rcssserver3d().is_none() {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
        return;
    }
    let srv = LocalServer::start(&ServerOptions::default()).expect("server starts");
    let csv = std::env::temp_dir().join(format!("skillopt-trace-{}.csv", std::process::id()));
    let out = getup_back(&srv.agent_addr(), &srv.monitor_addr())
        .arg("--trace")
        .arg("--record-trace")
        .arg(&csv)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let (_, v) = json_keys(&out.stdout);
    // (phase, torso_z, up_z) of every trace line, keyed as the sim path's
    let rows: Vec<(String, f64, f64)> = stderr
        .lines()
        .filter(|l| l.starts_with("trace seed=0 "))
        .map(|l| {
            let field = |k: &str| {
                l.split_whitespace()
                    .find_map(|f| f.strip_prefix(k))
                    .unwrap_or_else(|| panic!("no {k} in {l}"))
                    .to_string()
            };
            let num = |k: &str| field(k).parse::<f64>().unwrap();
            (field("phase="), num("torso_z="), num("up_z="))
        })
        .collect();
    let skill = rows.iter().filter(|r| r.0 == "skill").count();
    let t = v["time"].as_f64().unwrap();
    // one line per skill cycle, 20 ms each
    assert_eq!(skill, (t / 0.02).round() as usize, "{v}");
    // lying on the back before the skill (the fall), upright at the end as the JSON says
    let first_skill = rows.iter().position(|r| r.0 == "skill").unwrap();
    assert!(rows[first_skill].1 < 0.15, "{:?}", rows[first_skill]);
    let (_, z_end, up_end) = rows.last().unwrap();
    let h = v["torso_height"].as_f64().unwrap();
    assert!((z_end - h).abs() < 0.005, "end {z_end} against {h}");
    assert!(*up_end > 0.866, "{:?}", rows.last());
    // --record-trace wrote the same rows as a golden-format CSV that parses back
    let text = std::fs::read_to_string(&csv).unwrap();
    let _ = std::fs::remove_file(&csv);
    let t = skillopt_simspark::trace::Trace::parse_csv(&text, "recorded").unwrap();
    assert_eq!(t.rows.len(), rows.len());
    assert_eq!(t.meta("scenario"), Some("getup-back"));
    assert_eq!(t.rows.iter().filter(|r| r.phase == "skill").count(), skill);
    assert!((t.rows.last().unwrap().torso_pos_m[2] - z_end).abs() < 0.001);
}

#[test]
fn a_missing_agent_port_is_an_error_within_10_s_naming_it() {
    // The monitor port answers (accepts), the agent port is closed.
    let monitor = TcpListener::bind("127.0.0.1:0").unwrap();
    let m = monitor.local_addr().unwrap().to_string();
    let a = format!("127.0.0.1:{}", unused_port());
    let t0 = Instant::now();
    let out = getup_back(&a, &m).output().unwrap();
    let took = t0.elapsed();
    drop(monitor);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(took < Duration::from_secs(10), "took {took:?}: {stderr}");
    assert!(stderr.contains(&a), "does not name {a}: {stderr}");
}

/// The forward walk and the kick (issue 14) on the real SimSpark through `run --server`: the
/// walk goes forward standing, the kick's ball (put by the trainer's `ball pos`, read from the
/// monitor) goes forward, the robot standing. Figures: docs/experiments.md.
#[test]
fn live_walk_and_kick_on_simspark_move_the_robot_and_the_ball() {
    if find_rcssserver3d().is_none() {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
        return;
    }
    let srv = LocalServer::start(&ServerOptions::default()).expect("server starts");
    // LocalServer::start returns once both ports listen (read from /proc, not by connecting).
    let run = |file: &str, scenario: &str| {
        let out = skillopt()
            .arg("run")
            .arg(behavior_path(file))
            .args(["--scenario", scenario, "--seed", "0", "--json"])
            .args([
                "--server",
                &srv.agent_addr(),
                "--monitor",
                &srv.monitor_addr(),
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        json_keys(&out.stdout).1
    };
    let w = run("walk/Walk.xml", "walk");
    assert_eq!(w["fall"], false, "{w}");
    assert_eq!(w["time"], 4.0, "{w}");
    let v = w["forward_speed"].as_f64().unwrap();
    assert!(v > 0.15, "forward {v} m/s: {w}");
    assert!(
        (v - w["xdist"].as_f64().unwrap() / 4.0).abs() < 1e-12,
        "{w}"
    );
    let k = run("kick/Kick.xml", "kick");
    assert_eq!(k["fall"], false, "{k}");
    let (bx, travel) = (
        k["bdistx"].as_f64().unwrap(),
        k["ball_travel"].as_f64().unwrap(),
    );
    assert!(bx > 0.5 && travel >= bx, "ball {bx} m forward: {k}");
    assert!(k["ball_direction"].as_f64().unwrap().abs() < 30.0, "{k}");
}
