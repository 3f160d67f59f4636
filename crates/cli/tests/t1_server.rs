//! `skillopt run/validate FILE.xml --robot t1 --server --protocol rcssservermj`: the T1's
//! trial (the local T1 trial's flow) played on a real RCSSServerMJ through the command line.
//! An absent server is an error within 10 s without rcsssmj; the live tests start
//! `python3 -m rcsssmj` on ports 61010-61035 and skip with a message when it is missing.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use skillopt_rcssservermj::server::rcsssmj_available;
use skillopt_rcssservermj::{LocalServer, ServerOptions};

fn skillopt() -> Command {
    Command::new(env!("CARGO_BIN_EXE_skillopt"))
}

fn repo(path: &str) -> String {
    format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))
}

fn stand_on(server: &str, seed: u64, repeat: u64) -> Command {
    let mut c = skillopt();
    c.arg("run")
        .arg(repo("behaviors/t1/stand.xml"))
        .args(["--robot", "t1", "--scenario", "stand", "--json"])
        .args(["--seed", &seed.to_string(), "--repeat", &repeat.to_string()])
        .args(["--server", server, "--protocol", "rcssservermj"]);
    c
}

fn json_lines(stdout: &[u8]) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}")))
        .collect()
}

fn keys(v: &serde_json::Value) -> Vec<String> {
    let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
    k.sort();
    k
}

fn skip() -> bool {
    if rcsssmj_available() {
        return false;
    }
    eprintln!(
        "SKIPPED: rcsssmj is not installed for `python3` (python3 -m pip install rcsssmj==0.2.1, or set RCSSSMJ_PYTHON)"
    );
    true
}

#[test]
fn a_t1_behaviour_on_an_absent_server_is_an_error_within_10_s_naming_it() {
    let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = l.local_addr().unwrap().to_string();
    drop(l);
    let t0 = Instant::now();
    let out = stand_on(&addr, 1, 1).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    assert!(
        stderr.contains("rcssservermj") && stderr.contains("cannot connect"),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn the_stand_xml_plays_through_rcsssmj_with_the_local_trials_keys() {
    if skip() {
        return;
    }
    let srv = LocalServer::start(&ServerOptions::new(61010, 61011)).unwrap();
    let out = stand_on(&srv.agent_addr(), 3, 2).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let lines = json_lines(&out.stdout);
    assert_eq!(lines.len(), 3, "two trials and the summary");
    let local = skillopt()
        .arg("run")
        .arg(repo("behaviors/t1/stand.xml"))
        .args([
            "--robot",
            "t1",
            "--scenario",
            "stand",
            "--seed",
            "3",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(local.status.success());
    let local = &json_lines(&local.stdout)[0];
    for (k, r) in lines[..2].iter().enumerate() {
        assert_eq!(
            keys(r),
            keys(local),
            "the server's JSON has the local trial's keys"
        );
        assert_eq!(r["seed"], 3 + k as u64);
        assert_eq!(r["upright"], true, "{r}");
        assert_eq!(r["fall"], false, "{r}");
        assert_eq!(r["settled"], true, "{r}");
        // The prepare stand on the server: 0.664 m (t1-facts.json), truncated to 3 decimals.
        let z = r["torso_height"].as_f64().unwrap();
        assert!((z - 0.664).abs() <= 0.01, "torso at {z} m");
        assert!(r["xdist"].as_f64().unwrap().abs() < 0.02, "{r}");
        assert!(r["ydist"].as_f64().unwrap().abs() < 0.02, "{r}");
        assert!(r["failed"].is_null());
    }
    assert_eq!(lines[2]["summary"], true);
    assert_eq!(lines[2]["up"], 2);
    // A Nao file is refused before anything is played.
    let out = skillopt()
        .arg("run")
        .arg(repo("behaviors/thesis/original/GetUpBack.xml"))
        .args(["--robot", "t1", "--scenario", "getup-back"])
        .args(["--server", &srv.agent_addr(), "--protocol", "rcssservermj"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("not a T1 behaviour"),
        "{stderr}"
    );
}

/// Starts `--repeat 50` stands, waits for the first trial's line, then does `fault` to the
/// server: the command must fail within 10 s, naming the server.
fn fault_mid_run(aport: u16, fault: impl FnOnce(&mut LocalServer)) {
    let mut srv = LocalServer::start(&ServerOptions::new(aport, aport + 1)).unwrap();
    let mut child = stand_on(&srv.agent_addr(), 1, 50)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.contains("\"upright\":true"), "{first}");
    fault(&mut srv);
    let t0 = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if t0.elapsed() > Duration::from_secs(15) {
            let _ = child.kill();
            panic!("the client did not give up within 15 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let took = t0.elapsed();
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
    assert!(!status.success(), "{stderr}");
    assert!(took < Duration::from_secs(10), "took {took:?}: {stderr}");
    assert!(stderr.contains(&srv.agent_addr()), "{stderr}");
}

#[test]
fn a_server_that_dies_or_stops_answering_mid_run_is_an_error_within_10_s() {
    if skip() {
        return;
    }
    fault_mid_run(61020, |s| s.kill());
    fault_mid_run(61022, |s| s.pause(true));
}

/// `validate` of the stand on 3 seeds on servers it starts from agent port `port` with
/// `extra` flags: every seed stands, and afterwards `ports` are free again (the servers it
/// started are gone).
fn validate_stand_on_started_servers(
    port: u16,
    extra: &[&str],
    ports: std::ops::RangeInclusive<u16>,
) {
    let out = skillopt()
        .arg("validate")
        .arg(repo("behaviors/t1/stand.xml"))
        .args([
            "--robot",
            "t1",
            "--scenario",
            "stand",
            "--seeds",
            "3",
            "--json",
        ])
        .args([
            "--server",
            &format!("127.0.0.1:{port}"),
            "--protocol",
            "rcssservermj",
        ])
        .arg("--start-server")
        .args(extra)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let r = &json_lines(&out.stdout)[0];
    assert_eq!(r["seeds"], 3);
    assert_eq!(r["successes"], 3, "{r}");
    assert_eq!(r["failed"], 0, "{r}");
    assert_eq!(r["data"].as_array().unwrap().len(), 3);
    for p in ports {
        assert!(
            std::net::TcpListener::bind(("127.0.0.1", p)).is_ok(),
            "port {p}"
        );
    }
}

#[test]
fn validate_starts_a_fresh_server_per_batch_and_counts_the_seeds() {
    if skip() {
        return;
    }
    validate_stand_on_started_servers(61030, &["--server-batch", "2"], 61030..=61031);
    // Two servers side by side (ports 61032-61035, session 14's `--servers`).
    validate_stand_on_started_servers(61032, &["--servers", "2"], 61032..=61035);
}
