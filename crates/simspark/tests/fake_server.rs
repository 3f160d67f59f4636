//! The session against fake SimSpark servers on loopback: one that behaves (to check the
//! agent/monitor pairing), and ones that are absent, stall, die or send garbage: each must
//! give a clear error well within 10 s, never hang.

use skillopt_simspark::{ClientError, Session, SessionConfig};
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::thread;
use std::time::{Duration, Instant};

const JOINTS: [&str; 22] = [
    "hj1", "hj2", "llj1", "rlj1", "llj2", "rlj2", "llj3", "rlj3", "llj4", "rlj4", "llj5", "rlj5",
    "llj6", "rlj6", "laj1", "raj1", "laj2", "raj2", "laj3", "raj3", "laj4", "raj4",
];

fn percept(state: i64) -> String {
    let mut s = format!(
        "(time (now {:.2}))(GS (t 0.00) (pm BeforeKickOff))(GYR (n torso) (rt 0.00 0.00 0.00))(ACC (n torso) (a 0.00 0.00 9.81))",
        state as f64 * 0.02
    );
    for j in JOINTS {
        s.push_str(&format!("(HJ (n {j}) (ax 0.00))"));
    }
    s
}

/// A monitor message whose torso z is 0.001 per state.
fn monitor_msg(state: i64) -> String {
    let z = 0.001 * state as f64;
    format!(
        "((time 0))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -5 0 {z} 1) (nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1) (nd SMN (load models/naobody0.obj)))))"
    )
}

fn send(s: &mut TcpStream, text: &str) -> std::io::Result<()> {
    let mut b = (text.len() as u32).to_be_bytes().to_vec();
    b.extend_from_slice(text.as_bytes());
    s.write_all(&b)
}

fn recv(s: &mut TcpStream) -> std::io::Result<String> {
    let mut h = [0u8; 4];
    s.read_exact(&mut h)?;
    let mut b = vec![0u8; u32::from_be_bytes(h) as usize];
    s.read_exact(&mut b)?;
    Ok(String::from_utf8_lossy(&b).into_owned())
}

#[derive(Clone, Copy, PartialEq)]
enum Fault {
    None,
    /// Stops answering after this many steps (keeps the socket open).
    StallAfter(u32),
    /// Closes both sockets after this many steps.
    DieAfter(u32),
    /// Answers the first step with text that is not a percept.
    Garbage,
    /// Answers the first step with a length prefix of 1.2 GB.
    HugePrefix,
}

/// A fake sync-mode server: after the k-th `(syn)` it sends the percept of state k-1, then
/// (its "physics step") the monitor message of state k, the order SimSpark uses.
fn fake(fault: Fault) -> (String, String, thread::JoinHandle<()>) {
    let al = TcpListener::bind("127.0.0.1:0").unwrap();
    let ml = TcpListener::bind("127.0.0.1:0").unwrap();
    let a = al.local_addr().unwrap().to_string();
    let m = ml.local_addr().unwrap().to_string();
    let h = thread::spawn(move || {
        let (mut mon, _) = ml.accept().unwrap();
        send(&mut mon, &monitor_msg(0)).unwrap();
        let (mut ag, _) = al.accept().unwrap();
        let scene = recv(&mut ag).unwrap();
        assert!(
            scene.starts_with("(scene rsg/agent/nao/nao_hetero.rsg 0)"),
            "{scene}"
        );
        send(&mut ag, &percept(0)).unwrap();
        let mut k: i64 = 0;
        loop {
            let Ok(msg) = recv(&mut ag) else { return };
            assert!(
                msg.ends_with("(syn)"),
                "every message ends with (syn): {msg}"
            );
            k += 1;
            let steps = (k - 1) as u32;
            match fault {
                Fault::StallAfter(n) if steps >= n => {
                    thread::sleep(Duration::from_secs(8));
                    return;
                }
                Fault::DieAfter(n) if steps >= n => return,
                Fault::Garbage if steps >= 1 => {
                    send(&mut ag, "<html>hello</html>").unwrap();
                    thread::sleep(Duration::from_secs(1));
                    return;
                }
                Fault::HugePrefix if steps >= 1 => {
                    ag.write_all(b"GET / HTTP/1.1\r\n").unwrap();
                    thread::sleep(Duration::from_secs(1));
                    return;
                }
                _ => {}
            }
            send(&mut ag, &percept(k - 1)).unwrap();
            send(&mut mon, &monitor_msg(k)).unwrap();
        }
    });
    (a, m, h)
}

fn config(a: &str, m: &str) -> SessionConfig {
    let mut c = SessionConfig::new(a, Some(m), 0);
    c.timeout = Duration::from_secs(2);
    c.startup_timeout = Duration::from_secs(3);
    c.monitor_quiet = Duration::from_millis(100);
    c
}

#[test]
fn monitor_state_is_paired_with_the_percept_describing_it() {
    let (a, m, h) = fake(Fault::None);
    let mut s = Session::connect(config(&a, &m)).unwrap();
    assert_eq!(s.num_joints(), 22);
    for _ in 0..20 {
        s.step(&[0.1; 22], "", true).unwrap();
        let t = s.percept().time_s;
        let z = s.torso().expect("torso tracked").pos_m[2];
        assert!(
            (z - t * 0.05).abs() < 1e-9,
            "cycle {}: percept of state {:.0} paired with monitor state {:.0}",
            s.cycles(),
            t / 0.02,
            z / 0.001
        );
    }
    assert_eq!(s.monitor_slip(), 0);
    drop(s);
    h.join().unwrap();
}

fn expect_err(fault: Fault, steps: u32) -> (ClientError, Duration) {
    let (a, m, _h) = fake(fault);
    let mut s = Session::connect(config(&a, &m)).unwrap();
    let t0 = Instant::now();
    for _ in 0..steps + 5 {
        if let Err(e) = s.step(&[0.0; 22], "", false) {
            return (e, t0.elapsed());
        }
    }
    panic!("no error from a faulty server");
}

#[test]
fn a_server_that_stops_answering_is_a_timeout_naming_the_port() {
    let (e, dt) = expect_err(Fault::StallAfter(3), 3);
    let msg = e.to_string();
    assert!(msg.contains("no complete message within 2.0 s"), "{msg}");
    assert!(msg.contains("agent 127.0.0.1:"), "{msg}");
    assert!(dt < Duration::from_secs(4), "{dt:?}");
}

#[test]
fn a_server_that_dies_mid_trial_is_reported_at_once() {
    let (e, dt) = expect_err(Fault::DieAfter(5), 5);
    let msg = e.to_string();
    assert!(msg.contains("connection closed by the server"), "{msg}");
    assert!(dt < Duration::from_secs(2), "{dt:?}");
}

#[test]
fn garbage_and_hostile_prefixes_are_errors_not_panics() {
    let (e, _) = expect_err(Fault::Garbage, 1);
    let msg = e.to_string();
    assert!(
        msg.contains("cycle 1") && msg.contains("no `(time (now t))`"),
        "{msg}"
    );
    let (e, _) = expect_err(Fault::HugePrefix, 1);
    assert!(e.to_string().contains("exceeds the cap"), "{e}");
}

#[test]
fn no_server_is_a_clear_error_within_the_startup_timeout() {
    let l = TcpListener::bind("127.0.0.1:0").unwrap();
    let a = l.local_addr().unwrap().to_string();
    drop(l);
    let t0 = Instant::now();
    let mut c = SessionConfig::new(&a, None, 0);
    c.startup_timeout = Duration::from_secs(1);
    let e = Session::connect(c).err().expect("nothing listens");
    assert!(t0.elapsed() < Duration::from_secs(3));
    assert!(e.to_string().contains("cannot connect"), "{e}");
    assert!(matches!(
        Session::connect(SessionConfig::new(&a, None, 5)),
        Err(ClientError::RobotType(5))
    ));
}
