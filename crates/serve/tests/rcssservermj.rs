//! `skillopt serve --protocol rcssservermj` over loopback: a session recorded from the real
//! rcsssmj 0.2.1 replayed (layout, number format, timing of init, beam and commands), the
//! project's own RCSSServerMJ client driving it, a team in one world, and hostile peers
//! (garbage, huge length prefix, unknown effector, silent and vanishing agents, 500 idle
//! connections), each dropped alone.

mod common;

use common::Raw;
use skillopt_rcssservermj::{Session, SessionConfig};
use skillopt_serve::rcssservermj::{Options, ServeError, Server, Stats};
use skillopt_simspark::sexp::{self, Limits, Sexp};
use std::io::Write;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

struct Running {
    agent: String,
    monitor: String,
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<Result<Stats, ServeError>>>,
}

fn options() -> Options {
    Options {
        agent_port: 0,
        monitor_port: 0,
        ..Options::default()
    }
}

impl Running {
    fn start(opts: Options) -> Running {
        let mut server = Server::bind(opts).expect("bind on loopback");
        let agent = server.agent_addr().to_string();
        let monitor = server.monitor_addr().to_string();
        let stop = server.stop_handle();
        let handle = std::thread::spawn(move || server.run());
        Running {
            agent,
            monitor,
            stop,
            handle: Some(handle),
        }
    }

    fn stop(mut self) -> Stats {
        self.stop.store(true, Ordering::Relaxed);
        self.handle
            .take()
            .unwrap()
            .join()
            .expect("server thread panicked")
            .expect("server error")
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

fn load(name: &str) -> Vec<(String, String)> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Heads and `(n name)`s in order, GS's keys; `See` left out (no vision here).
fn layout(text: &str) -> Vec<String> {
    let items = sexp::parse(text, Limits::AGENT).expect("perception parses");
    items
        .iter()
        .filter(|it| it.head() != Some("See"))
        .map(|it| {
            let head = it.head().unwrap();
            if head == "GS" {
                let keys: Vec<&str> = it.list().unwrap()[1..]
                    .iter()
                    .filter_map(Sexp::head)
                    .collect();
                format!("GS {}", keys.join(" "))
            } else {
                let n = it
                    .find("n")
                    .and_then(|n| n.list()?.get(1)?.atom())
                    .unwrap_or("");
                format!("{head} {n}")
            }
        })
        .collect()
}

/// Every number is Python's `str(float)` of a value truncated to `quat`/`pos`: 3 decimals,
/// the rest 2 (GS's scores are integers): a `.`, at most that many decimals.
fn python_numbers(text: &str) -> Result<(), String> {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    fn go(s: &Sexp, max: usize, head: &str) -> Result<(), String> {
        match s {
            Sexp::Atom(a) if a.parse::<f64>().is_ok() => {
                let Some((_, frac)) = a.split_once('.') else {
                    return Err(format!("{head}: `{a}` has no `.`"));
                };
                if frac.is_empty() || frac.len() > max {
                    return Err(format!("{head}: `{a}` has {} decimals", frac.len()));
                }
                Ok(())
            }
            Sexp::Atom(_) => Ok(()),
            Sexp::List(l) => l.iter().try_for_each(|x| go(x, max, head)),
        }
    }
    for it in &items {
        let head = it.head().unwrap();
        match head {
            "See" => {}
            "GS" => go(it.find("t").unwrap(), 3, "GS t")?,
            "quat" | "pos" => go(it, 3, head)?,
            _ => go(it, 2, head)?,
        }
    }
    Ok(())
}

fn num(text: &str, head: &str, key: &str) -> Vec<f64> {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let it = items.iter().find(|i| i.head() == Some(head)).unwrap();
    it.find(key).unwrap().list().unwrap()[1..]
        .iter()
        .map(|a| a.atom().unwrap().parse().unwrap())
        .collect()
}

fn joint(text: &str, name: &str) -> f64 {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let it = items
        .iter()
        .find(|i| {
            i.head() == Some("HJ") && i.find("n").unwrap().list().unwrap()[1].atom() == Some(name)
        })
        .unwrap();
    it.find("ax").unwrap().numbers::<1>().unwrap()[0]
}

#[test]
fn a_recorded_real_session_replays_with_the_real_layout_numbers_and_timing() {
    let log = load("rcssservermj_session.json");
    let srv = Running::start(options());
    let mut agent = Raw::connect(&srv.agent);
    let mut prev: Option<(f64, f64)> = None;
    let mut compared = 0;
    let mut worst_knee_deg: f64 = 0.0;
    let mut beamed: (Option<usize>, Option<usize>) = (None, None);
    for (i, (who, text)) in log.iter().enumerate() {
        match who.as_str() {
            "agent>" => agent.send(text).unwrap(),
            "agent<" => {
                let ours = agent.recv().unwrap();
                if compared == 0 {
                    // The join's perception (no physics yet) byte for byte, but for the
                    // clock (the real one free-ran before the agent came), vision and the
                    // accelerometer: the real one reads (-0.0 -0.0 0.0) there (MuJoCo's
                    // acceleration-stage sensors are not evaluated after the recompilation
                    // that adds the robot), ours reads gravity as it does from then on.
                    let strip = |m: &str| {
                        let from = m.find(")(GS").unwrap();
                        let to = m.find("(See").unwrap_or(m.len());
                        let acc = m.find("(ACC").unwrap();
                        let acc_end = acc + m[acc..].find("))").unwrap();
                        format!("{}{}", &m[from..acc], &m[acc_end..to])
                    };
                    assert_eq!(strip(&ours), strip(text), "the join's perception");
                }
                assert_eq!(
                    layout(&ours),
                    layout(text),
                    "message {i}\nreal: {text}\nours: {ours}"
                );
                python_numbers(text).expect("the recording is what we think the server sends");
                python_numbers(&ours).unwrap_or_else(|e| panic!("message {i}: {e}\n{ours}"));
                // 20 ms per cycle (both truncate the time to 2 decimals: +-0.01).
                let (tr, to) = (num(text, "time", "now")[0], num(&ours, "time", "now")[0]);
                if let Some((pr, po)) = prev {
                    assert!((tr - pr - 0.02).abs() < 0.0101, "real {pr} -> {tr}");
                    assert!(
                        (to - po - 0.02).abs() < 0.0101,
                        "message {i}: ours {po} -> {to}"
                    );
                }
                prev = Some((tr, to));
                // Spawn, then the beam one perception late, then the stand: the torso where
                // the real one is (the physics differs: MuJoCo vs rapier).
                let (pr, po) = (num(text, "pos", "p"), num(&ours, "pos", "p"));
                // (During the knee bend skillopt's T1 drifts a few cm forward of MuJoCo's:
                // crates/sim/README.md, "The Booster T1"; the beam's timing is exact.)
                for k in 0..2 {
                    assert!(
                        (pr[k] - po[k]).abs() < 0.1,
                        "message {i}: torso real {pr:?} ours {po:?}"
                    );
                }
                if (pr[0] + 5.0).abs() < 0.1 {
                    beamed.0.get_or_insert(compared);
                }
                if (po[0] + 5.0).abs() < 0.1 {
                    beamed.1.get_or_insert(compared);
                }
                assert!(
                    (pr[2] - po[2]).abs() < 0.04,
                    "message {i}: torso real {pr:?} ours {po:?}"
                );
                let (qr, qo) = (num(text, "quat", "q"), num(&ours, "quat", "q"));
                let dot: f64 = (0..4).map(|k| qr[k] * qo[k]).sum();
                assert!(
                    dot.abs() > 0.99,
                    "message {i}: quat real {qr:?} ours {qo:?}"
                );
                assert_eq!(num(&ours, "GS", "t"), num(text, "GS", "t"));
                worst_knee_deg =
                    worst_knee_deg.max((joint(text, "q_llj4") - joint(&ours, "q_llj4")).abs());
                compared += 1;
            }
            w => panic!("unexpected entry {w}"),
        }
    }
    assert_eq!(compared, 41, "every perception compared");
    assert_eq!(
        beamed.0,
        Some(2),
        "the real beam shows in the 3rd perception"
    );
    assert_eq!(beamed.1, beamed.0, "the beam shows in the same perception");
    // The knee follows the recorded commands as the real one does (a 0.3 rad bend).
    assert!(worst_knee_deg < 4.0, "knee off by {worst_knee_deg} deg");
    drop(agent);
    srv.stop();
}

fn session(srv: &Running, unum: u32, monitor: bool) -> Session {
    let mut cfg = SessionConfig::new(&srv.agent, monitor.then_some(srv.monitor.as_str()));
    cfg.unum = unum;
    Session::connect(cfg).expect("session")
}

fn stand(s: &mut Session, n: usize) {
    let cmds = skillopt_sim::t1::prepare_stand_commands();
    for _ in 0..n {
        s.step(Some(&cmds), None)
            .expect("the good agent keeps stepping");
    }
}

#[test]
fn the_projects_client_drives_it_stands_and_places() {
    let srv = Running::start(options());
    let mut s = session(&srv, 1, true);
    let p = s.perception().clone();
    assert_eq!(
        p.torso_pos_m,
        Some([-3.0, 21.0, 0.673]),
        "spawn at the side line"
    );
    assert_eq!(p.play_mode.as_deref(), Some("BeforeKickOff"));
    assert_eq!(p.team_left.as_deref(), Some("skillopt"));
    let cmds = skillopt_sim::t1::prepare_stand_commands();
    s.step(Some(&cmds), Some((-5.0, 0.0, 0.0))).unwrap();
    stand(&mut s, 150);
    let p = s.perception();
    let t = p.torso_pos_m.unwrap();
    assert!(
        (t[0] + 5.0).abs() < 0.05 && t[1].abs() < 0.05,
        "beamed: {t:?}"
    );
    assert!(t[2] > 0.6, "the prepare stand holds: {t:?}");
    assert!(p.torso_up_z().unwrap() > 0.99);
    assert!(
        (p.accel_m_s2.unwrap()[2] - 9.81).abs() < 0.3,
        "{:?}",
        p.accel_m_s2
    );
    assert!(s.monitor_messages() > 50, "a state message every 2nd cycle");
    // The monitor's placement (joints zeroed, as the server's place_at + init_joints).
    let took = s
        .place([2.0, 1.0, 0.6735], [1.0, 0.0, 0.0, 0.0], 10)
        .unwrap();
    assert!(took <= 3, "placed within {took} cycles");
    drop(s);
    let stats = srv.stop();
    assert!(stats.cycles > 150, "{stats:?}");
}

#[test]
fn a_team_shares_one_server_each_player_at_its_own_spawn() {
    let srv = Running::start(Options {
        robots: 3,
        ..options()
    });
    // A player that joins is activated at the start of a cycle, which waits for the players
    // already in: they step (syn) until the newcomer's first perception comes.
    fn join(new: &mut Raw, init: &str, others: &mut [&mut Raw]) -> String {
        new.send(init).unwrap();
        new.s
            .set_read_timeout(Some(Duration::from_millis(500)))
            .unwrap();
        for _ in 0..20 {
            if let Ok(p) = new.recv() {
                new.s
                    .set_read_timeout(Some(Duration::from_secs(10)))
                    .unwrap();
                return p;
            }
            for o in others.iter_mut() {
                o.send("(syn)").unwrap();
            }
            for o in others.iter_mut() {
                o.recv().unwrap();
            }
        }
        panic!("{init}: no first perception");
    }
    let mut a = Raw::connect(&srv.agent);
    let mut b = Raw::connect(&srv.agent);
    let mut c = Raw::connect(&srv.agent);
    let pa = join(&mut a, "(init T1 Blue 1)", &mut []);
    let pb = join(&mut b, "(init T1 Blue 4)", &mut [&mut a]);
    let pc = join(&mut c, "(init T1 Red 2)", &mut [&mut a, &mut b]);
    assert_eq!(num(&pa, "pos", "p"), vec![-3.0, 21.0, 0.673]);
    assert_eq!(num(&pb, "pos", "p"), vec![-9.0, 21.0, 0.673]);
    assert_eq!(num(&pc, "pos", "p"), vec![5.0, 21.0, 0.673]);
    assert!(pc.contains("(tl Blue)(tr Red)"), "{pc}");
    // Lock-step: nobody gets the next perception before everyone replied.
    a.send("(beam 2 1 0)(syn)").unwrap();
    c.send("(beam 2 1 0)(syn)").unwrap();
    a.s.set_read_timeout(Some(Duration::from_millis(300)))
        .unwrap();
    assert!(a.recv().is_err(), "a cycle ran without b's reply");
    a.s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    b.send("(syn)").unwrap();
    let _ = (a.recv().unwrap(), b.recv().unwrap(), c.recv().unwrap());
    for r in [&mut a, &mut b, &mut c] {
        r.send("(syn)").unwrap();
    }
    let (pa, pc) = (a.recv().unwrap(), c.recv().unwrap());
    b.recv().unwrap();
    let (xa, xc) = (num(&pa, "pos", "p"), num(&pc, "pos", "p"));
    // The left team's x is -|x|, the right team's +|x| (and it faces -x).
    assert!(
        (xa[0] + 2.0).abs() < 0.02 && (xa[1] - 1.0).abs() < 0.02,
        "{xa:?}"
    );
    assert!(
        (xc[0] - 2.0).abs() < 0.02 && (xc[1] - 1.0).abs() < 0.02,
        "{xc:?}"
    );
    let q = num(&pc, "quat", "q");
    assert!(q[3].abs() > 0.99, "the right team turned by 180 deg: {q:?}");
    let mut d = Raw::connect(&srv.agent);
    d.send("(init T1 Blue 1)").unwrap();
    assert!(d.closed_by_server(), "player 1 of Blue is taken");
    let mut e = Raw::connect(&srv.agent);
    e.send("(init T1 Green 1)").unwrap();
    assert!(e.closed_by_server(), "a third team is refused");
    drop((a, b, c));
    srv.stop();
}

#[test]
fn garbage_huge_prefix_and_bad_messages_close_only_that_connection() {
    let srv = Running::start(options());
    let mut good = session(&srv, 1, true);
    stand(&mut good, 5);
    let mut http = Raw::connect(&srv.agent);
    http.s
        .write_all(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n")
        .unwrap();
    assert!(http.closed_by_server(), "HTTP: a 1.2 GB length prefix");
    stand(&mut good, 5);
    let mut huge = Raw::connect(&srv.monitor);
    huge.recv().unwrap();
    huge.s.write_all(&[0xff, 0xff, 0xff, 0xff, b'(']).unwrap();
    assert!(huge.closed_by_server(), "huge prefix on the monitor port");
    for (what, msg) in [
        ("unbalanced", "(init T1 x 2"),
        ("not an init first", "(lle4 1 0 50 1 0)"),
        ("not a T1", "(init K1 x 2)"),
        ("a bad team name", "(init T1 a)(b 2)"),
    ] {
        let mut bad = Raw::connect(&srv.agent);
        bad.send(msg).unwrap();
        assert!(bad.closed_by_server(), "{what}");
        stand(&mut good, 2);
    }
    let mut bin = Raw::connect(&srv.agent);
    bin.s.write_all(&[0, 0, 0, 3, 0xff, 0xfe, 0xfd]).unwrap();
    assert!(bin.closed_by_server(), "not text");
    let mut mon = Raw::connect(&srv.monitor);
    mon.recv().unwrap();
    mon.send("(explode now)").unwrap();
    assert!(mon.closed_by_server(), "unknown monitor command");
    stand(&mut good, 20);
    let t = good.perception().torso_pos_m.unwrap();
    assert!(t[2] > 0.6, "the good robot was not disturbed: {t:?}");
    drop(good);
    let stats = srv.stop();
    assert!(stats.dropped >= 8, "{stats:?}");
}

/// Sends `init` on `new` and steps `good` until `new`'s first perception comes (a joining
/// player is activated at the start of a cycle, which waits for `good`'s reply).
fn join_beside(good: &mut Session, new: &mut Raw, init: &str) {
    new.send(init).unwrap();
    new.s
        .set_read_timeout(Some(Duration::from_millis(200)))
        .unwrap();
    for _ in 0..20 {
        stand(good, 1);
        if new.recv().is_ok() {
            new.s
                .set_read_timeout(Some(Duration::from_secs(10)))
                .unwrap();
            return;
        }
    }
    panic!("{init}: no first perception");
}

#[test]
fn unknown_effector_silent_and_vanishing_agents_are_dropped_alone() {
    let srv = Running::start(Options {
        robots: 2,
        agent_timeout: Duration::from_millis(1500),
        ..options()
    });
    let mut good = session(&srv, 1, false);
    stand(&mut good, 3);
    // An unknown effector name (it kills the real server).
    let mut rogue = Raw::connect(&srv.agent);
    join_beside(&mut good, &mut rogue, "(init T1 skillopt 2)");
    rogue.send("(lle4 10 0 50 1 0)(bogus 10 0 50 1 0)").unwrap();
    stand(&mut good, 1);
    assert!(rogue.closed_by_server(), "unknown effector");
    let mut nan = Raw::connect(&srv.agent);
    join_beside(&mut good, &mut nan, "(init T1 skillopt 2)");
    nan.send("(lle4 nan 0 50 1 0)").unwrap();
    stand(&mut good, 1);
    assert!(nan.closed_by_server(), "a non-finite number");
    // Silent after joining: the good agent waits at most the timeout.
    let mut silent = Raw::connect(&srv.agent);
    join_beside(&mut good, &mut silent, "(init T1 skillopt 3)");
    let t0 = Instant::now();
    stand(&mut good, 1);
    let waited = t0.elapsed();
    assert!(
        waited >= Duration::from_millis(1400) && waited < Duration::from_secs(6),
        "{waited:?}"
    );
    assert!(silent.closed_by_server());
    // One that leaves mid-cycle.
    let mut gone = Raw::connect(&srv.agent);
    join_beside(&mut good, &mut gone, "(init T1 skillopt 4)");
    drop(gone);
    stand(&mut good, 30);
    let t = good.perception().torso_pos_m.unwrap();
    assert!(t[2] > 0.6, "the good robot still stands: {t:?}");
    drop(good);
    let stats = srv.stop();
    assert!(stats.dropped >= 4, "{stats:?}");
}

#[test]
fn five_hundred_idle_connections_are_bounded_and_time_out() {
    let srv = Running::start(Options {
        handshake_timeout: Duration::from_secs(4),
        max_connections: 300,
        ..options()
    });
    let mut good = session(&srv, 1, true);
    let idle: Vec<Raw> = (0..500).map(|_| Raw::connect(&srv.agent)).collect();
    stand(&mut good, 50);
    let t0 = Instant::now();
    let mut closed = 0;
    for mut c in idle {
        c.s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        closed += c.closed_by_server() as usize;
    }
    assert_eq!(closed, 500);
    assert!(t0.elapsed() < Duration::from_secs(20));
    stand(&mut good, 10);
    drop(good);
    let stats = srv.stop();
    assert!(stats.refused_over_cap > 0, "the cap was reached: {stats:?}");
    assert!(stats.open_now <= 2, "{stats:?}");
    assert_eq!(
        stats.accepted,
        2 + 500 - stats.refused_over_cap,
        "{stats:?}"
    );
}

#[test]
fn a_second_session_starts_from_the_same_state_as_the_first() {
    let srv = Running::start(options());
    let run = || {
        let mut s = session(&srv, 1, false);
        let cmds = skillopt_sim::t1::prepare_stand_commands();
        s.step(Some(&cmds), Some((-5.0, 0.0, 0.0))).unwrap();
        stand(&mut s, 40);
        s.perception().clone()
    };
    let (a, b) = (run(), run());
    assert_eq!(a.joint_deg, b.joint_deg);
    assert_eq!(a.torso_pos_m, b.torso_pos_m);
    assert_eq!(a.time_s, b.time_s);
    srv.stop();
}

#[test]
fn the_monitor_gets_a_state_at_once_then_every_second_step_with_each_players_torso() {
    let srv = Running::start(options());
    let mut mon = Raw::connect(&srv.monitor);
    let first = mon.recv().unwrap();
    assert!(
        first.starts_with("((RSMP 1 0)((gt 1 0)0.00)((sg 1 0)full(nd TRF(SLT 1.0000 "),
        "{first}"
    );
    let mut a = Raw::connect(&srv.agent);
    a.send("(init T1 Blue 2)").unwrap();
    a.recv().unwrap();
    a.send("(syn)").unwrap();
    a.recv().unwrap();
    // Two steps: one state message, a diff with the player's torso at its spawn (x = -5).
    let m = mon.recv().unwrap();
    let items = sexp::parse(&m, Limits::MONITOR).expect("the state message parses");
    let rsmp = items[0].list().unwrap();
    assert_eq!(rsmp[0].head(), Some("RSMP"));
    assert!(
        m.contains("((sg 1 0)diff(nd(nd(nd(nd)))(nd DSC(agent Blue 2)(nd TRF(SLT "),
        "{m}"
    );
    let slt = m.split("(SLT ").nth(1).unwrap().split(')').next().unwrap();
    let v: Vec<f64> = slt.split(' ').map(|x| x.parse().unwrap()).collect();
    assert_eq!(v.len(), 16);
    assert!(
        (v[12] + 5.0).abs() < 0.01 && (v[13] - 21.0).abs() < 0.01,
        "{v:?}"
    );
    assert!((v[14] - 0.67).abs() < 0.02 && v[15] == 1.0, "{v:?}");
    assert!(m.contains("(play_mode 0)"), "{m}");
    drop(a);
    srv.stop();
}

type Seen = Vec<(String, [f64; 3])>;

/// `(See ..)` of a perception as name -> (distance, azimuth, elevation); players as
/// `P<team>.<id>.<part>`.
fn see(text: &str) -> Option<Vec<(String, [f64; 3])>> {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let it = items.iter().find(|i| i.head() == Some("See"))?;
    let mut out = Vec::new();
    for d in &it.list().unwrap()[1..] {
        let head = d.head().unwrap();
        if head == "P" {
            let team = d.find("team").unwrap().list().unwrap()[1].atom().unwrap();
            let id = d.find("id").unwrap().list().unwrap()[1].atom().unwrap();
            for part in &d.list().unwrap()[1..] {
                if let Some(pol) = part.find("pol") {
                    let name = format!("P{team}.{id}.{}", part.head().unwrap());
                    out.push((name, pol.numbers::<3>().unwrap()));
                }
            }
        } else {
            out.push((
                head.to_string(),
                d.find("pol").unwrap().numbers::<3>().unwrap(),
            ));
        }
    }
    Some(out)
}

fn names(s: &[(String, [f64; 3])]) -> Vec<&str> {
    s.iter().map(|(n, _)| n.as_str()).collect()
}

fn ball_of(s: &[(String, [f64; 3])]) -> Option<[f64; 3]> {
    s.iter().find(|(n, _)| n == "B").map(|(_, p)| *p)
}

/// The ball's translation in a monitor message (full or diff), if sent.
fn monitor_ball(m: &str) -> Option<[f64; 3]> {
    let at = if let Some(i) = m.find("(nd DSC(ball)(nd TRF(SLT ") {
        i + "(nd DSC(ball)(nd TRF(SLT ".len()
    } else {
        let pre = "(sg 1 0)diff(nd(nd(nd TRF(SLT ";
        m.find(pre)? + pre.len()
    };
    let v: Vec<f64> = m[at..]
        .split(')')
        .next()
        .unwrap()
        .split(' ')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(v.len(), 16, "{m}");
    Some([v[12], v[13], v[14]])
}

#[test]
fn a_recorded_real_session_with_the_ball_and_a_lying_placement_replays() {
    // rcssservermj_ball.json (record_rcssservermj_ball.py on the real rcsssmj 0.2.1): the ball
    // put 1 m ahead of the robot, then rolled across in front of it at 2 m/s, then the robot
    // laid on its back by the monitor's move3d.
    let log = load("rcssservermj_ball.json");
    let srv = Running::start(options());
    let mut mon = Raw::connect(&srv.monitor);
    let first = mon.recv().unwrap();
    // The ball's node as rcsssmj writes it, at the centre spot (ours sits 0.2 mm lower).
    let real_first = &log
        .iter()
        .find(|(w, t)| w == "monitor<" && t.contains("full"))
        .unwrap()
        .1;
    let node = |m: &str| {
        let i = m.find("(nd DSC(ball)").unwrap();
        m[i..i + m[i..].find("(SLT").unwrap()].to_string()
    };
    assert_eq!(node(&first), node(real_first));
    assert!(
        first.contains(
            "(sg 1 0)full(nd TRF(SLT 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000)(nd DSC(ball)(nd TRF(SLT 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.0000 1.0000 0.0000 0.0000 0.0000 0.1"
        ),
        "{first}"
    );
    assert!(
        first.contains(
            "(nd SMN (setVisible 1)(load StdUnitSphere)(sMat ball)(sSc 0.11 0.11 0.11))))"
        ),
        "{first}"
    );
    let mut mon_msgs = vec![first];
    let mut agent = Raw::connect(&srv.agent);
    let mut n = 0usize; // perceptions received
    let (mut seen_ball, mut lying_at, mut real_lying_at) = (0, None, None);
    let mut worst = [0.0f64; 3];
    let mut last_pos = (vec![], vec![]);
    let mut real_sees: Vec<(usize, Seen)> = Vec::new();
    let mut our_sees = 0;
    // The real torso of the perception before (a shifted comparison across a beam or a
    // placement is skipped).
    let mut prev_real_pos: Option<Vec<f64>> = None;
    let mut placed_at: Option<usize> = None;
    for (i, (who, text)) in log.iter().enumerate() {
        match who.as_str() {
            "agent>" => agent.send(text).unwrap(),
            "monitor>" => {
                mon.send(text).unwrap();
                placed_at = Some(n);
            }
            "monitor<" => {}
            "agent<" => {
                let ours = agent.recv().unwrap();
                // Every perception has the real one's layout and vision in the same cycles.
                assert_eq!(layout(&ours), layout(text), "message {i}");
                // Vision every 2nd perception on both; which ones depends on the frame
                // parity at the join (the real server free-runs before it): ours is compared
                // with the real one of the same perception or, with the other parity, of the
                // one before (20 ms earlier: the rolling ball moves 4 cm).
                let (sr, so) = (see(text), see(&ours));
                if let Some(sr) = &sr {
                    real_sees.push((n, sr.clone()));
                }
                let pr_now = num(text, "pos", "p");
                let pr_now_z = pr_now[2];
                let jumped = prev_real_pos
                    .as_ref()
                    .is_some_and(|p: &Vec<f64>| (0..3).any(|k| (p[k] - pr_now[k]).abs() > 0.05));
                prev_real_pos = Some(pr_now);
                // While both stand (lying, the two robots' heads point differently).
                let standing = pr_now_z > 0.5 && num(&ours, "pos", "p")[2] > 0.5;
                // A shifted comparison is skipped across a jump of the robot or the ball.
                let jumped = jumped || placed_at.is_some_and(|k| n <= k + 3);
                if let Some(so) = so.filter(|_| standing && !(sr.is_none() && jumped)) {
                    let shifted = sr.is_none();
                    our_sees += 1;
                    let real = real_sees.iter().rev().find(|(k, _)| *k + 1 >= n);
                    if let Some((_, sr)) = real {
                        assert_eq!(names(&so), names(sr), "message {i}: what is in view");
                        for ((_, r), (name, o)) in sr.iter().zip(&so) {
                            // Markers: the robot's pose differs by millimetres (rapier vs
                            // MuJoCo).
                            let tol = match (name == "B", shifted) {
                                // (The two T1s' heads pitch differently by up to a few
                                // degrees while they settle into the stand: rapier vs MuJoCo.)
                                (false, _) => [0.1, 1.5, 5.0],
                                // The ball: rolled by rapier, not MuJoCo (a few cm apart
                                // after a second, ~0.1 m at 1.4 m is 4 deg).
                                (true, false) => [0.08, 4.5, 5.0],
                                (true, true) => [0.12, 6.5, 6.0],
                            };
                            for k in 0..3 {
                                assert!(
                                    (r[k] - o[k]).abs() <= tol[k],
                                    "message {i}: {name} real {r:?} ours {o:?}"
                                );
                                if name == "B" {
                                    worst[k] = worst[k].max((r[k] - o[k]).abs());
                                }
                            }
                        }
                        if ball_of(&so).is_some() {
                            seen_ball += 1;
                        }
                    }
                }
                let (pr, po) = (num(text, "pos", "p"), num(&ours, "pos", "p"));
                if pr[2] < 0.3 {
                    real_lying_at.get_or_insert(n);
                }
                if po[2] < 0.3 {
                    lying_at.get_or_insert(n);
                }
                if real_lying_at == Some(n) {
                    // The placement itself: where and how the monitor put it.
                    let (qr, qo) = (num(text, "quat", "q"), num(&ours, "quat", "q"));
                    for k in 0..3 {
                        assert!(
                            (pr[k] - po[k]).abs() < 0.01,
                            "placed: real {pr:?} ours {po:?}"
                        );
                    }
                    for k in 0..4 {
                        assert!(
                            (qr[k] - qo[k]).abs() < 0.015,
                            "placed: real {qr:?} ours {qo:?}"
                        );
                    }
                }
                last_pos = (pr, po);
                n += 1;
                // The monitor messages of the frames run so far (one at connect, then every
                // 2nd frame): perception n comes after n frames.
                while mon_msgs.len() < 1 + n / 2 {
                    mon_msgs.push(mon.recv().unwrap());
                }
            }
            w => panic!("unexpected entry {w}"),
        }
    }
    assert_eq!(
        n, 61,
        "every perception compared (the join, 59 replies, the last)"
    );
    assert!(our_sees >= 12, "See compared in {our_sees} perceptions");
    assert_eq!(real_sees.len(), 30, "the real one's every 2nd");
    assert!(
        seen_ball >= 10,
        "the ball in view in {seen_ball} perceptions"
    );
    assert_eq!(
        lying_at, real_lying_at,
        "the placement in the same perception"
    );
    assert!(lying_at.is_some());
    // Lying on its back at the end, both (the real torso origin is at 0.015 m).
    let (pr, po) = last_pos;
    assert!(pr[2] < 0.1 && po[2] < 0.12, "real {pr:?} ours {po:?}");
    // The ball through the monitor: placed, rolled, slowed as the real one (MuJoCo: from
    // (-4, -1) at 2 m/s along y to y = 0.96 after 2.1 s).
    let ours: Vec<[f64; 3]> = mon_msgs.iter().filter_map(|m| monitor_ball(m)).collect();
    let reals: Vec<[f64; 3]> = log
        .iter()
        .filter(|(w, _)| w == "monitor<")
        .filter_map(|(_, m)| monitor_ball(m))
        .collect();
    // From the roll's first message past y = -0.8 on (the frame parity differs: up to 20 ms,
    // 4 cm apart), message by message (every 2nd frame on both).
    let start = |v: &[[f64; 3]]| {
        v.iter()
            .position(|b| b[1] > -0.8 && b[1] < 0.0)
            .expect("the roll")
    };
    let (rs, os) = (start(&reals), start(&ours));
    let m = (reals.len() - rs).min(ours.len() - os) - 1;
    assert!(m >= 15, "{m} monitor messages of the roll compared");
    let mut worst_y = 0.0f64;
    for k in 0..=m {
        let (r, o) = (reals[rs + k], ours[os + k]);
        assert!(
            (o[0] - r[0]).abs() < 0.02 && (o[1] - r[1]).abs() < 0.12 && (o[2] - r[2]).abs() < 0.005,
            "the ball {k} monitor messages into the roll: real {r:?} ours {o:?}"
        );
        worst_y = worst_y.max((o[1] - r[1]).abs());
    }
    let (o, r) = (ours[os + m], reals[rs + m]);
    // A diff without the ball moving says so as rcsssmj does.
    assert!(
        mon_msgs[1..]
            .iter()
            .any(|m| m.contains("(sg 1 0)diff(nd(nd(nd(nd)))")),
        "an unmoved ball's diff"
    );
    eprintln!(
        "ball in See vs the real server, worst |d| {:.3} m, |az| {:.2} deg, |el| {:.2} deg; \
         monitor, {m} messages into the roll: real {r:?} ours {o:?} (worst |y| {worst_y:.3} m)",
        worst[0], worst[1], worst[2]
    );
    drop(agent);
    srv.stop();
}

/// Booster's prepare stand as 23 motor commands (deg; the recording scripts' gains).
fn stand_msg() -> String {
    const EFF: [&str; 23] = [
        "he1", "he2", "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4", "te1",
        "lle1", "lle2", "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4", "rle5",
        "rle6",
    ];
    const Q: [f64; 23] = [
        0.0, 0.0, 0.25, -1.4, 0.0, -0.5, 0.25, 1.4, 0.0, 0.5, 0.0, -0.1, 0.0, 0.0, 0.2, -0.1, 0.0,
        -0.1, 0.0, 0.0, 0.2, -0.1, 0.0,
    ];
    const KP: [f64; 23] = [
        5.0, 5.0, 40.0, 50.0, 20.0, 10.0, 40.0, 50.0, 20.0, 10.0, 100.0, 350.0, 350.0, 180.0,
        350.0, 450.0, 450.0, 350.0, 350.0, 180.0, 350.0, 450.0, 450.0,
    ];
    const KD: [f64; 23] = [
        0.1, 0.1, 0.5, 1.5, 0.2, 0.2, 0.5, 1.5, 0.2, 0.2, 5.0, 7.5, 7.5, 3.0, 5.5, 0.5, 0.5, 7.5,
        7.5, 3.0, 5.5, 0.5, 0.5,
    ];
    (0..23)
        .map(|i| {
            format!(
                "({} {:.4} 0 {} {} 0)",
                EFF[i],
                Q[i].to_degrees(),
                KP[i],
                KD[i]
            )
        })
        .collect()
}

#[test]
fn the_monitor_places_the_ball_and_drops_it_and_players_see_each_other() {
    let mut opts = options();
    opts.robots = 2;
    let srv = Running::start(opts);
    let mut mon = Raw::connect(&srv.monitor);
    mon.recv().unwrap();
    // Before any agent: the ball placed at once, and kept when a player joins.
    mon.send("(ball (pos 2 1 0.5) (vel 0 0 0))").unwrap();
    let mut a = Raw::connect(&srv.agent);
    a.send("(init T1 Blue 1)").unwrap();
    let p0 = a.recv().unwrap();
    // The ball kept its placement (in the air, 0.5 m up) when the player joined: from the
    // spawn's camera (-3, 20.89, 1.10), facing -y, it is 20.5 m away, 14 deg to the left.
    let b0 = ball_of(&see(&p0).unwrap()).unwrap();
    let (dx, dy, dz) = (5.0f64, 19.89f64, -0.6f64);
    let d0 = (dx * dx + dy * dy + dz * dz).sqrt();
    assert!((b0[0] - d0).abs() < 0.02, "{b0:?} vs {d0}");
    assert!((b0[1] - dx.atan2(dy).to_degrees()).abs() < 0.05, "{b0:?}");
    let mut b = Raw::connect(&srv.agent);
    b.send("(init T1 Red 1)").unwrap();
    let stand = stand_msg();
    a.send(&format!("(beam -1 0 0){stand}")).unwrap();
    // Player b's first perception in the same cycle as a's second.
    a.recv().unwrap();
    b.recv().unwrap();
    let mut both = |am: &str, bm: &str| {
        a.send(am).unwrap();
        b.send(bm).unwrap();
        (a.recv().unwrap(), b.recv().unwrap())
    };
    // b (the right team) beams to (1, 0) facing -x: the two face each other 2 m apart.
    both(&stand, &format!("(beam 1 0 0){stand}"));
    let mut pa = String::new();
    for _ in 0..30 {
        pa = both(&stand, &stand).0;
    }
    let pa = if see(&pa).is_some() {
        pa
    } else {
        both(&stand, &stand).0
    };
    let s = see(&pa).unwrap();
    let ball = ball_of(&s).expect("the ball ahead is in view");
    // From a's camera (about (-0.89, 0, 1.09) standing) to (2, 1, 0.11 after its fall).
    let (dx, dy, dz) = (2.89f64, 1.0f64, -0.98f64);
    let d = (dx * dx + dy * dy + dz * dz).sqrt();
    assert!((ball[0] - d).abs() < 0.1, "{ball:?} vs {d}");
    assert!(
        (ball[1] - dy.atan2(dx).to_degrees()).abs() < 2.5,
        "{ball:?}"
    );
    // The goal posts at x = 27.5 m are in view, and so is b: head and both feet, its head
    // straight ahead 1.8 m away (a's camera at x = -0.89, b's head marker at x = 0.93).
    assert!(
        names(&s).contains(&"g_rup") && names(&s).contains(&"g_rlp"),
        "{s:?}"
    );
    for part in ["PRed.1.head", "PRed.1.lfoot", "PRed.1.rfoot"] {
        assert!(names(&s).contains(&part), "{part} not in {s:?}");
    }
    let head = s.iter().find(|(n, _)| n == "PRed.1.head").unwrap().1;
    // (Both stand leaning forward a little in the prepare stand: 1.71 m measured.)
    assert!(
        (head[0] - 1.78).abs() < 0.1 && head[1].abs() < 0.5,
        "{head:?}"
    );
    // a does not see itself (its head marker is behind its camera, its feet below the view).
    assert!(!names(&s).iter().any(|n| n.starts_with("PBlue")), "{s:?}");
    // Roll it away and drop it: it stops where it is, on the ground, play on.
    mon.send("(ball (pos 0 0 0.11) (vel 3 0 0))").unwrap();
    for _ in 0..4 {
        both(&stand, &stand);
    }
    mon.send("(dropBall)").unwrap();
    let mut seen = Vec::new();
    for _ in 0..12 {
        let (p, _) = both(&stand, &stand);
        if let Some(s) = see(&p) {
            seen.push((p.contains("(pm PlayOn)"), ball_of(&s).unwrap()));
        }
    }
    // Dropped after about 5 cycles at about 2.6-3 m/s from x = 0: 0.15-0.45 m ahead of x = 0,
    // 1.0-1.35 m ahead of a's camera; not 0.89 (never rolled), not rolling on.
    let (play_on, ball) = seen[1];
    assert!(play_on, "play mode after dropBall");
    let ahead = (ball[0] * ball[0] - 0.99f64.powi(2)).max(0.0).sqrt();
    assert!((1.0..1.35).contains(&ahead), "{ball:?} ({ahead} m ahead)");
    let last = seen.last().unwrap().1;
    assert!(
        (last[0] - ball[0]).abs() < 0.02,
        "still: {ball:?} then {last:?}"
    );
    drop((a, b));
    srv.stop();
}

/// The torso position of `(agent team unum)` in a monitor state message (its `SLT`'s
/// translation), if the message has the node.
fn monitor_torso(m: &str, team: &str, unum: u32) -> Option<[f64; 3]> {
    let key = format!("(nd DSC(agent {team} {unum})(nd TRF(SLT ");
    let rest = &m[m.find(&key)? + key.len()..];
    let v: Vec<f64> = rest[..rest.find(')')?]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    Some([v[12], v[13], v[14]])
}

/// Two agents on one server are robots of one world: beamed onto the same spot they are
/// pushed apart: their perceived torsos and the monitor's nodes separate (in separate worlds
/// they stood 5 cm apart).
#[test]
fn two_agents_robots_collide_in_one_world() {
    let srv = Running::start(Options {
        robots: 2,
        ..options()
    });
    let mut mon = Raw::connect(&srv.monitor);
    mon.recv().unwrap();
    let mut a = Raw::connect(&srv.agent);
    a.send("(init T1 Blue 1)").unwrap();
    a.recv().unwrap();
    let mut b = Raw::connect(&srv.agent);
    b.send("(init T1 Blue 2)").unwrap();
    let stand = stand_msg();
    // Both beamed to (-1, 0) (the left team's beam keeps x = -|x|): the same spot.
    a.send(&format!("(beam -1 0 0){stand}")).unwrap();
    a.recv().unwrap();
    b.recv().unwrap();
    a.send(&stand).unwrap();
    b.send(&format!("(beam -1 0.05 0){stand}")).unwrap();
    a.recv().unwrap();
    b.recv().unwrap();
    // The beam acted in that cycle's step: this perception shows it.
    a.send(&stand).unwrap();
    b.send(&stand).unwrap();
    let (mut pa, mut pb) = (a.recv().unwrap(), b.recv().unwrap());
    let start = (num(&pa, "pos", "p"), num(&pb, "pos", "p"));
    let mut last_monitor = None;
    for _ in 0..100 {
        a.send(&stand).unwrap();
        b.send(&stand).unwrap();
        pa = a.recv().unwrap();
        pb = b.recv().unwrap();
    }
    // The monitor's latest state message (one every 2nd cycle, 50 of them).
    mon.s
        .set_read_timeout(Some(Duration::from_millis(200)))
        .unwrap();
    while let Ok(m) = mon.recv() {
        if m.contains("(agent Blue 2)") {
            last_monitor = Some(m);
        }
    }
    let (sa, sb) = start;
    let d0 = ((sa[0] - sb[0]).powi(2) + (sa[1] - sb[1]).powi(2)).sqrt();
    assert!(d0 < 0.1, "beamed onto (about) the same spot: {sa:?} {sb:?}");
    let (ta, tb) = (num(&pa, "pos", "p"), num(&pb, "pos", "p"));
    let d = ((ta[0] - tb[0]).powi(2) + (ta[1] - tb[1]).powi(2)).sqrt();
    // Beamed 0.05 m apart (alone each would stay there); deep inside each other, the contacts
    // part them: 0.18 m after 2 s measured in session 8, 0.097 m since the floor has MuJoCo's
    // soft pyramidal friction (session 9: the feet hold, one robot is knocked over).
    assert!(
        d > 0.08,
        "perceived torsos {d:.3} m apart after 2 s (beamed {d0:.3} apart): {ta:?} {tb:?}"
    );
    let m = last_monitor.expect("monitor state messages with both players");
    let (ma, mb) = (
        monitor_torso(&m, "Blue", 1).unwrap(),
        monitor_torso(&m, "Blue", 2).unwrap(),
    );
    let dm = ((ma[0] - mb[0]).powi(2) + (ma[1] - mb[1]).powi(2)).sqrt();
    assert!(dm > 0.08, "monitor torsos {dm:.3} m apart: {ma:?} {mb:?}");
    drop((a, b, mon));
    srv.stop();
}
