//! The client against a real RCSSServerMJ (`python3 -m rcsssmj`, ports 60100/60101). Skips
//! with a message when rcsssmj is not installed (`pip install rcsssmj==0.2.1`). One test
//! function, so the servers it starts never share the ports.

use skillopt_rcssservermj::client::ClientError;
use skillopt_rcssservermj::record::{record_script, script};
use skillopt_rcssservermj::server::{LocalServer, ServerOptions, rcsssmj_available};
use skillopt_rcssservermj::trace::{Outcome, Trace};
use skillopt_rcssservermj::{Session, SessionConfig};
use std::time::{Duration, Instant};

const APORT: u16 = 60100;
const MPORT: u16 = 60101;

#[test]
fn an_absent_server_is_a_clear_error_within_10_s() {
    // Nobody listens on this port: a TCP socket bound to it but never listening holds it for
    // the whole test (connections to it are refused), where a port bound and released could
    // be taken by the rcsssmj server the other test starts (seen in a clean-clone CI run:
    // "connection closed by the server").
    let (_held, addr) = bound_not_listening();
    let t0 = Instant::now();
    let e = Session::connect(SessionConfig::new(&addr, Some(&addr)))
        .err()
        .unwrap();
    assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    let s = e.to_string();
    assert!(s.contains("cannot connect") && s.contains(&addr), "{s}");
}

#[test]
fn live_session_guards_records_like_the_golden_trace_and_reports_a_dying_server() {
    if !rcsssmj_available() {
        eprintln!(
            "SKIPPED: rcsssmj is not installed for `python3` (pip install rcsssmj==0.2.1, or set RCSSSMJ_PYTHON)"
        );
        return;
    }
    // 1. The first 100 cycles of the stand, recorded now, equal the committed trace's.
    let golden_path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/golden/rcssservermj/stand.csv"
    );
    let golden =
        Trace::parse_csv(&std::fs::read_to_string(golden_path).unwrap(), golden_path).unwrap();
    {
        let srv = LocalServer::start(&ServerOptions::new(APORT, MPORT)).unwrap();
        let mut s = Session::connect(SessionConfig::new(
            &srv.agent_addr(),
            Some(&srv.monitor_addr()),
        ))
        .unwrap();
        let p = s.perception();
        assert_eq!(p.num_joints(), 23);
        assert_eq!(p.play_mode.as_deref(), Some("BeforeKickOff"));
        let mut short = *script("stand").unwrap();
        short.cycles = 100;
        let short: &'static _ = Box::leak(Box::new(short));
        let t = record_script(&mut s, short, vec![]).unwrap();
        assert_eq!(t.rows.len(), 100);
        for (a, b) in t.rows.iter().zip(&golden.rows) {
            assert_eq!(
                a, b,
                "row {} differs from tests/golden/rcssservermj/stand.csv",
                a.cycle
            );
        }
    }
    // 2. Guards, placement, and a server that dies mid-trial.
    let mut srv = LocalServer::start(&ServerOptions::new(APORT, MPORT)).unwrap();
    let mut s = Session::connect(SessionConfig::new(
        &srv.agent_addr(),
        Some(&srv.monitor_addr()),
    ))
    .unwrap();
    let e = s.step(None, None).err().unwrap();
    assert!(
        e.to_string()
            .contains("first reply must command all 23 joints"),
        "{e}"
    );
    let e = s
        .step(Some(&skillopt_sim::t1::prepare_stand_commands()[..5]), None)
        .err()
        .unwrap();
    assert!(e.to_string().contains("expected 23"), "{e}");
    let stand = skillopt_sim::t1::prepare_stand_commands();
    s.step(Some(&stand), Some((-3.0, 1.0, 0.0))).unwrap();
    for _ in 0..30 {
        s.step(Some(&stand), None).unwrap();
    }
    let p = s.perception().torso_pos_m.unwrap();
    assert!(
        (p[0] + 3.0).abs() < 0.1 && (p[1] - 1.0).abs() < 0.1,
        "beamed to (-3, 1): {p:?}"
    );
    // Lying on the back, by the monitor.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // The monitor command travels on its own connection and the server reads it between
    // cycles when its loop gets to it, so how many cycles it takes depends on the host's load
    // (1-3 idle, 6 seen at load 7): `place` fails if it does not show within 20.
    s.place([-2.0, 0.5, 0.2], [h, 0.0, -h, 0.0], 20).unwrap();
    for _ in 0..50 {
        s.step(
            Some(&vec![skillopt_sim::MotorCommand::pd(0.0, 0.0, 0.5); 23]),
            None,
        )
        .unwrap();
    }
    let p = s.perception();
    let pos = p.torso_pos_m.unwrap();
    assert_eq!(
        Outcome::of(pos[2], p.torso_quat_wxyz.unwrap(), 0.0),
        Outcome::Back,
        "{p:?}"
    );
    assert!(s.monitor_messages() > 10, "the monitor stream is drained");
    srv.kill();
    let t0 = Instant::now();
    let mut err = None;
    for _ in 0..3 {
        if let Err(e) = s.step(None, None) {
            err = Some(e);
            break;
        }
    }
    let e = err.expect("a dead server is an error");
    assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    assert!(matches!(e, ClientError::Frame(_)), "{e}");
    assert!(e.to_string().contains("rcssservermj"), "{e}");
    drop(srv);
    // 3. A server that stops answering (SIGSTOP): the step's deadline.
    let mut srv = LocalServer::start(&ServerOptions::new(APORT, MPORT)).unwrap();
    let mut cfg = SessionConfig::new(&srv.agent_addr(), Some(&srv.monitor_addr()));
    cfg.timeout = Duration::from_secs(2);
    let mut s = Session::connect(cfg).unwrap();
    s.step(Some(&stand), None).unwrap();
    srv.pause(true);
    let t0 = Instant::now();
    // A perception the server sent before it stopped may still be in the socket (the parallel
    // loop answers as soon as every agent has spoken): the step after it hits the deadline.
    let mut err = None;
    for _ in 0..3 {
        if let Err(e) = s.step(Some(&stand), None) {
            err = Some(e);
            break;
        }
    }
    let e = err.expect("a stopped server is an error");
    assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    assert!(
        e.to_string().contains("no complete message within 2.0 s"),
        "{e}"
    );
}

/// A loopback TCP socket bound to a free port and never listening (closed on drop).
fn bound_not_listening() -> (OwnedSocket, String) {
    // SAFETY: plain socket calls on a socket this function owns; every result is checked.
    unsafe {
        let fd = libc::socket(libc::AF_INET, libc::SOCK_STREAM, 0);
        assert!(fd >= 0, "socket");
        let mut sa: libc::sockaddr_in = std::mem::zeroed();
        sa.sin_family = libc::AF_INET as libc::sa_family_t;
        sa.sin_addr.s_addr = u32::from_ne_bytes([127, 0, 0, 1]);
        sa.sin_port = 0;
        let len = std::mem::size_of::<libc::sockaddr_in>() as libc::socklen_t;
        assert_eq!(
            libc::bind(fd, &sa as *const _ as *const libc::sockaddr, len),
            0,
            "bind"
        );
        let mut got: libc::sockaddr_in = std::mem::zeroed();
        let mut glen = len;
        assert_eq!(
            libc::getsockname(fd, &mut got as *mut _ as *mut libc::sockaddr, &mut glen),
            0,
            "getsockname"
        );
        (
            OwnedSocket(fd),
            format!("127.0.0.1:{}", u16::from_be(got.sin_port)),
        )
    }
}

struct OwnedSocket(libc::c_int);

impl Drop for OwnedSocket {
    fn drop(&mut self) {
        // SAFETY: the descriptor is this value's own and closed once.
        unsafe {
            libc::close(self.0);
        }
    }
}
