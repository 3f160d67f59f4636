//! Hostile and broken peers over loopback: each is logged and dropped, the server and the
//! other agents go on, and memory stays bounded.

mod common;

use common::{Raw, Running, options};
use skillopt_serve::simspark::Options;
use skillopt_simspark::{Session, SessionConfig};
use std::io::Write;
use std::time::{Duration, Instant};

fn session(srv: &Running, monitor: bool) -> Session {
    let mon = monitor.then_some(srv.monitor.as_str());
    let mut s = Session::connect(SessionConfig::new(&srv.agent, mon, 0)).expect("session");
    s.step(&[], "(beam -5 0 0)", false).unwrap();
    s
}

fn steps(s: &mut Session, n: usize) {
    for _ in 0..n {
        s.step(&[0.0; 22], "", false)
            .expect("the good agent keeps stepping");
    }
}

#[test]
fn garbage_huge_prefix_and_malformed_messages_close_only_that_connection() {
    let srv = Running::start(options());
    let mut good = session(&srv, true);
    steps(&mut good, 5);
    // HTTP on the agent port: "GET " is a 1.2 GB length prefix, refused before any read.
    let mut http = Raw::connect(&srv.agent);
    http.s
        .write_all(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
        .unwrap();
    assert!(http.closed_by_server());
    steps(&mut good, 5);
    let mut huge = Raw::connect(&srv.monitor);
    huge.s.write_all(&[0xff, 0xff, 0xff, 0xff, b'(']).unwrap();
    assert!(huge.closed_by_server(), "huge prefix on the monitor port");
    steps(&mut good, 5);
    let mut bad = Raw::connect(&srv.agent);
    bad.send("(scene rsg/agent/nao/nao_hetero.rsg 0").unwrap();
    assert!(bad.closed_by_server(), "unbalanced parentheses");
    let mut bin = Raw::connect(&srv.agent);
    bin.s.write_all(&[0, 0, 0, 3, 0xff, 0xfe, 0xfd]).unwrap();
    assert!(bin.closed_by_server(), "not text");
    let mut early = Raw::connect(&srv.agent);
    early.send("(he1 1)(syn)").unwrap();
    assert!(early.closed_by_server(), "effectors before a scene");
    let mut trainer = Raw::connect(&srv.monitor);
    trainer.recv().unwrap();
    trainer.send("(explode now)").unwrap();
    assert!(trainer.closed_by_server(), "unknown trainer command");
    steps(&mut good, 20);
    assert_eq!(good.monitor_slip(), 0);
    drop(good);
    let stats = srv.stop();
    assert!(stats.dropped >= 6, "{stats:?}");
}

#[test]
fn unknown_effector_silent_and_disconnecting_agents_are_dropped_others_go_on() {
    let srv = Running::start(Options {
        robots: 2,
        agent_timeout: Duration::from_millis(500),
        ..options()
    });
    let mut good = session(&srv, true);
    steps(&mut good, 3);
    // A second agent that sends an unknown effector.
    let mut rogue = Raw::connect(&srv.agent);
    rogue
        .send("(scene rsg/agent/nao/nao_hetero.rsg 0)")
        .unwrap();
    rogue.recv().unwrap();
    rogue
        .send("(init (unum 2)(teamname skillopt))(lle9 1.0)(syn)")
        .unwrap();
    assert!(rogue.closed_by_server(), "unknown effector");
    steps(&mut good, 3);
    // One that takes a robot and goes silent: the good agent waits at most the timeout.
    let mut silent = Raw::connect(&srv.agent);
    silent
        .send("(scene rsg/agent/nao/nao_hetero.rsg 0)")
        .unwrap();
    silent.recv().unwrap();
    let t0 = Instant::now();
    steps(&mut good, 1);
    let waited = t0.elapsed();
    assert!(
        waited >= Duration::from_millis(400) && waited < Duration::from_secs(4),
        "{waited:?}"
    );
    assert!(silent.closed_by_server());
    steps(&mut good, 3);
    // One that disconnects after its (syn): the cycle runs without it.
    let mut gone = Raw::connect(&srv.agent);
    gone.send("(scene rsg/agent/nao/nao_hetero.rsg 0)").unwrap();
    gone.recv().unwrap();
    gone.send("(init (unum 3)(teamname skillopt))(syn)")
        .unwrap();
    drop(gone);
    steps(&mut good, 10);
    let t = good.torso().unwrap();
    assert!(t.up_z > 0.95, "the good robot still stands: {t:?}");
    drop(good);
    let stats = srv.stop();
    assert!(stats.dropped >= 3, "{stats:?}");
}

#[test]
fn a_monitor_that_does_not_read_is_dropped_at_its_backlog_cap() {
    let srv = Running::start(Options {
        max_monitor_backlog_bytes: 256 * 1024,
        ..options()
    });
    let mut good = session(&srv, true);
    let mut slow = Raw::connect(&srv.monitor);
    // It asks for a full state every cycle and never reads: the server's output to it grows
    // by a full scene per cycle until the kernel buffers and the cap are full.
    let mut dropped_after = None;
    for k in 0..4000 {
        if slow.send("(reqfullstate)").is_err() {
            dropped_after = Some(k);
            break;
        }
        good.step(&[0.0; 22], "", false).unwrap();
    }
    assert!(dropped_after.is_some(), "the slow reader was never dropped");
    steps(&mut good, 10);
    assert_eq!(good.monitor_slip(), 0);
    drop(good);
    srv.stop();
}

#[test]
fn five_hundred_idle_connections_are_bounded_and_time_out() {
    let srv = Running::start(Options {
        // Connections beyond the listen backlog wait for SYN retries (1 s, 3 s): long enough
        // that all 500 are open together and the cap is reached.
        handshake_timeout: Duration::from_secs(4),
        max_connections: 300,
        ..options()
    });
    let mut good = session(&srv, true);
    let idle: Vec<Raw> = (0..500).map(|_| Raw::connect(&srv.agent)).collect();
    // The agent is not slowed by them (and is not among the refused: it came first).
    steps(&mut good, 50);
    // Over the cap: closed at once; the rest: closed after the handshake timeout.
    let t0 = Instant::now();
    let mut closed = 0;
    for mut c in idle {
        c.s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        closed += c.closed_by_server() as usize;
    }
    assert_eq!(closed, 500);
    assert!(t0.elapsed() < Duration::from_secs(20));
    steps(&mut good, 10);
    drop(good);
    let stats = srv.stop();
    assert!(stats.refused_over_cap > 0, "the cap was reached: {stats:?}");
    // Only the good session's two connections may still be open (just closed by the test).
    assert!(stats.open_now <= 2, "{stats:?}");
    assert_eq!(
        stats.accepted,
        2 + 500 - stats.refused_over_cap,
        "{stats:?}"
    );
}
