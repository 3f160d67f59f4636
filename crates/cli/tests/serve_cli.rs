//! `skillopt serve` as a process: the binary starts on loopback (ephemeral ports, read from
//! its first log line), the project's clients drive it over TCP with both protocols, and
//! SIGINT ends it cleanly. Wrong option combinations are clear errors.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

struct Served {
    child: Child,
    agent: String,
    monitor: String,
}

/// `skillopt serve ARGS --agent-port 0 --monitor-port 0`; the addresses from the log line
/// "... agents on A, monitor on M, ...".
fn serve(args: &[&str]) -> Served {
    let mut child = Command::new(env!("CARGO_BIN_EXE_skillopt"))
        .arg("serve")
        .args(args)
        .args(["--agent-port", "0", "--monitor-port", "0"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("skillopt starts");
    let stderr = child.stderr.take().unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            // Keep draining (the server logs joins and drops) so it never blocks on stderr.
            let _ = tx.send(line);
        }
    });
    let line = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("the server's first log line");
    let addr = |key: &str| {
        let at = line
            .find(key)
            .unwrap_or_else(|| panic!("`{key}` in `{line}`"))
            + key.len();
        line[at..].split(',').next().unwrap().trim().to_string()
    };
    Served {
        agent: addr("agents on "),
        monitor: addr("monitor on "),
        child,
    }
}

impl Served {
    /// SIGINT, as harnesses stop a server: it must exit 0 promptly.
    fn interrupt(mut self) {
        // SAFETY: kill(2) on our own child's pid.
        unsafe {
            libc::kill(self.child.id() as i32, libc::SIGINT);
        }
        for _ in 0..100 {
            if let Some(st) = self.child.try_wait().unwrap() {
                assert!(st.success(), "exit status {st}");
                return;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
        panic!("the server did not stop within 5 s of SIGINT");
    }
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[test]
fn rcssservermj_protocol_serves_the_projects_client_and_stops_on_sigint() {
    let srv = serve(&["--protocol", "rcssservermj"]);
    let cfg = skillopt_rcssservermj::SessionConfig::new(&srv.agent, Some(&srv.monitor));
    let mut s = skillopt_rcssservermj::Session::connect(cfg).expect("joins");
    assert_eq!(s.perception().torso_pos_m, Some([-3.0, 21.0, 0.673]));
    let cmds = skillopt_sim::t1::prepare_stand_commands();
    s.step(Some(&cmds), Some((-5.0, 0.0, 0.0))).unwrap();
    for _ in 0..100 {
        s.step(Some(&cmds), None).unwrap();
    }
    let t = s.perception().torso_pos_m.unwrap();
    assert!(
        (t[0] + 5.0).abs() < 0.05 && t[2] > 0.6,
        "stands where beamed: {t:?}"
    );
    drop(s);
    srv.interrupt();
}

/// The project's SimSpark client joins, beams to (-5, 0) and holds the zero pose for 1 s:
/// the monitor shows the robot there, upright.
fn stands_after_a_beam(srv: &Served) {
    let cfg = skillopt_simspark::SessionConfig::new(&srv.agent, Some(&srv.monitor), 0);
    let mut s = skillopt_simspark::Session::connect(cfg).expect("joins");
    s.step(&[], "(beam -5 0 0)", false).unwrap();
    for _ in 0..50 {
        s.step(&[0.0; 22], "", false).unwrap();
    }
    let t = s.torso().expect("the monitor's torso");
    assert!((t.pos_m[0] + 5.0).abs() < 0.1 && t.up_z > 0.95, "{t:?}");
}

#[test]
fn simspark_protocol_serves_the_projects_client_and_stops_on_sigint() {
    let srv = serve(&["--protocol", "simspark"]);
    stands_after_a_beam(&srv);
    srv.interrupt();
}

#[test]
fn simspark_only_options_are_refused_for_rcssservermj() {
    let out = Command::new(env!("CARGO_BIN_EXE_skillopt"))
        .args(["serve", "--protocol", "rcssservermj", "--real-time"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("SimSpark options"), "{err}");
}

#[test]
fn a_physics_variant_serves_and_a_bad_one_is_named() {
    // SimSpark's drag and slip behind the protocol: the robot stands as on the default.
    let srv = serve(&[
        "--protocol",
        "simspark",
        "--physics",
        "simspark_slip+simspark_drag+prediction_0.001",
    ]);
    stands_after_a_beam(&srv);
    srv.interrupt();
    let out = Command::new(env!("CARGO_BIN_EXE_skillopt"))
        .args(["serve", "--physics", "simspark_drag+drag_2"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--physics simspark_drag+drag_2") && err.contains("simspark_drag"),
        "{err}"
    );
}
