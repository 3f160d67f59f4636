//! skillopt's own SimSpark client (crates/simspark) against `skillopt serve` over loopback:
//! the percepts and the monitor stream parse, the action delay and the monitor pairing are
//! SimSpark's, sessions are deterministic, and a team shares one world.

mod common;

use common::{Raw, Running, options};
use skillopt_serve::simspark::Options;
use skillopt_simspark::{Session, SessionConfig};

fn session(srv: &Running, robot_type: u8, unum: u8) -> Session {
    let mut cfg = SessionConfig::new(&srv.agent, Some(&srv.monitor), robot_type);
    cfg.unum = unum;
    Session::connect(cfg).expect("session with skillopt serve")
}

#[test]
fn client_session_beam_stand_and_ground_truth() {
    let srv = Running::start(Options {
        see_mypos: true,
        ..options()
    });
    let mut s = session(&srv, 0, 1);
    assert_eq!(s.num_joints(), 22);
    s.step(&[], "(beam -5 0 0)", false).unwrap();
    let mut mypos = 0;
    for k in 0..100 {
        let p = s.step(&[0.0; 22], "", k >= 97).unwrap();
        mypos += p.mypos_m.is_some() as usize;
    }
    assert_eq!(s.monitor_slip(), 0, "one monitor message per cycle");
    let t = s.torso().expect("torso from the monitor");
    assert!(t.exact, "a full state was asked for");
    assert!(
        (t.pos_m[0] + 5.0).abs() < 0.05 && t.pos_m[1].abs() < 0.05,
        "{t:?}"
    );
    assert!(
        t.pos_m[2] > 0.33 && t.pos_m[2] < 0.40,
        "standing torso height {t:?}"
    );
    assert!(t.up_z > 0.99, "{t:?}");
    let p = s.percept();
    let acc = p.accel_m_s2.unwrap();
    assert!((acc[2] - 9.81).abs() < 0.2, "standing still: {acc:?}");
    assert!(
        p.foot[0].is_some() && p.foot[1].is_some(),
        "both feet on the ground"
    );
    // See every 3rd cycle, the head (above the torso) at the beam spot.
    assert!((33..=34).contains(&mypos), "{mypos}");
    let head = s.head().unwrap();
    assert!(head.pos_m[2] > t.pos_m[2] + 0.1);
    drop(s);
    srv.stop();
}

#[test]
fn a_command_shows_one_cycle_later_and_speeds_persist() {
    let srv = Running::start(options());
    let mut s = session(&srv, 2, 1);
    s.step(&[], "(beam -5 0 0)", false).unwrap();
    for _ in 0..20 {
        s.step(&[0.0; 22], "", false).unwrap();
    }
    let before = s.percept().joint_deg[0].unwrap();
    // he1 at 1 rad/s, sent once: the percept answering it is the state before it.
    let mut cmd = [0.0; 22];
    cmd[0] = 1.0;
    let p1 = s.step(&cmd, "", false).unwrap().joint_deg[0].unwrap();
    assert!(
        (p1 - before).abs() < 0.02,
        "not yet applied: {before} -> {p1}"
    );
    let p2 = s.step(&[], "", false).unwrap().joint_deg[0].unwrap();
    let step_deg = 0.02f64.to_degrees();
    assert!(
        (p2 - p1 - step_deg).abs() < 0.1,
        "one cycle at 1 rad/s: {p1} -> {p2}"
    );
    // Nothing sent for he1: the speed persists (ODE's motor velocity).
    let p3 = s.step(&[], "", false).unwrap().joint_deg[0].unwrap();
    assert!(
        (p3 - p2 - step_deg).abs() < 0.1,
        "still moving: {p2} -> {p3}"
    );
    drop(s);
    srv.stop();
}

#[test]
fn consecutive_sessions_are_bit_identical() {
    let srv = Running::start(options());
    let run = || {
        let mut s = session(&srv, 1, 1);
        s.step(&[], "(beam -4 1 30)", false).unwrap();
        let mut out = Vec::new();
        for k in 0..60 {
            let mut cmd = [0.0; 22];
            cmd[14] = if (k / 10) % 2 == 0 { 2.0 } else { -2.0 };
            cmd[6] = 0.5;
            let p = s.step(&cmd, "", false).unwrap().clone();
            out.push((
                p.joint_deg,
                p.gyro_deg_s,
                p.accel_m_s2,
                s.torso().map(|t| t.pos_m),
            ));
        }
        out
    };
    let a = run();
    let b = run();
    assert_eq!(a.len(), 60);
    assert_eq!(
        a, b,
        "the second session starts from the same world as the first"
    );
    srv.stop();
}

#[test]
fn a_team_shares_one_world_and_the_extra_agent_is_refused() {
    let srv = Running::start(Options {
        robots: 3,
        ..options()
    });
    let agent = srv.agent.clone();
    let monitor = srv.monitor.clone();
    let handles: Vec<_> = (1..=3u8)
        .map(|unum| {
            let (agent, monitor) = (agent.clone(), monitor.clone());
            std::thread::spawn(move || {
                // Only the first has a monitor (ground truth of the first robot).
                let mon = (unum == 1).then_some(monitor.as_str());
                let mut cfg = SessionConfig::new(&agent, mon, 0);
                cfg.unum = unum;
                let mut s = Session::connect(cfg).expect("team member connects");
                let beam = format!("(beam {} {} 0)", -2.0 * unum as f64, unum as f64);
                let t_beam = s.step(&[], &beam, false).unwrap().time_s;
                let mut t = 0.0;
                for _ in 0..50 {
                    t = s.step(&[0.0; 22], "", false).unwrap().time_s;
                }
                // Server time this member saw pass: a member that joins while the others
                // already step starts a cycle or two later (sync mode steps once every
                // *connected* agent has synced), so only the elapsed time is the same.
                (unum, t - t_beam, s.torso().map(|p| p.pos_m))
            })
        })
        .collect();
    let results: Vec<_> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    // All stepped in lock-step: 50 cycles of server time each, none skipped or repeated.
    assert!(
        results.iter().all(|r| (r.1 - 50.0 * 0.02).abs() < 1e-6),
        "{results:?}"
    );
    // The monitor tracks the first robot in the scene (the first to connect); it stands
    // where one of them beamed.
    let torso = results[0].2.unwrap();
    assert!(
        (1..=3).any(|u| (torso[0] + 2.0 * u as f64).abs() < 0.15 && (torso[1] - u as f64).abs() < 0.15),
        "{torso:?}"
    );
    drop(results);
    // A fourth agent: refused with the connection closed (the three left, robots free again).
    let mut a = Raw::connect(&srv.agent);
    let mut b: Vec<Raw> = (0..3).map(|_| Raw::connect(&srv.agent)).collect();
    for r in b.iter_mut() {
        r.send("(scene rsg/agent/nao/nao_hetero.rsg 0)").unwrap();
        r.recv().unwrap();
    }
    a.send("(scene rsg/agent/nao/nao_hetero.rsg 0)").unwrap();
    assert!(a.closed_by_server(), "the fourth robot is refused");
    drop(b);
    srv.stop();
}

#[test]
fn a_type_4_robot_has_toes_and_a_world_of_another_type_is_built_on_demand() {
    let srv = Running::start(options());
    let mut s = session(&srv, 4, 1);
    assert_eq!(s.num_joints(), 24);
    s.step(&[], "(beam -5 0 0)", false).unwrap();
    for _ in 0..40 {
        s.step(&[0.0; 24], "", false).unwrap();
    }
    let p = s.percept();
    assert!(
        p.joint_deg[22].is_some() && p.joint_deg[23].is_some(),
        "toe hinges llj7/rlj7"
    );
    assert!(
        p.foot[0].is_some() || p.foot[1].is_some(),
        "it stands on a foot: {:?}",
        p.foot
    );
    drop(s);
    srv.stop();
}

#[test]
fn killsim_ends_the_server() {
    let srv = Running::start(options());
    let mut m = Raw::connect(&srv.monitor);
    let full = m.recv().unwrap();
    assert!(
        full.contains("(RSG 0 1)"),
        "a monitor gets a full state at once"
    );
    m.send("(killsim)").unwrap();
    let stats = srv.join();
    assert_eq!(stats.cycles, 0);
}

#[test]
fn real_time_mode_steps_on_the_clock() {
    let srv = Running::start(Options {
        real_time: true,
        ..options()
    });
    // No monitor: in real time it never goes quiet, which the client's handshake waits for.
    let mut s = Session::connect(SessionConfig::new(&srv.agent, None, 0)).expect("session");
    let t0 = std::time::Instant::now();
    let first = s.step(&[], "(beam -5 0 0)", false).unwrap().time_s;
    let mut last = first;
    for _ in 0..10 {
        let t = s.step(&[0.0; 22], "", false).unwrap().time_s;
        assert!(t > last, "server time advances: {last} -> {t}");
        last = t;
    }
    // Ten 20 ms ticks cannot pass in less than 200 ms of wall time.
    assert!(
        t0.elapsed() >= std::time::Duration::from_millis(190),
        "{:?}",
        t0.elapsed()
    );
    drop(s);
    srv.stop();
}

/// `(B (pol d h v))` of a percept's `See`, if there.
fn ball_pol(text: &str) -> Option<[f64; 3]> {
    use skillopt_simspark::sexp::{self, Limits};
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let see = items.iter().find(|i| i.head() == Some("See"))?;
    see.find("B")?.find("pol")?.numbers::<3>()
}

#[test]
fn the_trainer_sets_the_balls_position_and_velocity_and_see_shows_it() {
    let srv = Running::start(Options {
        see_mypos: true,
        ..options()
    });
    let mut mon = Raw::connect(&srv.monitor);
    mon.recv().unwrap();
    let mut a = Raw::connect(&srv.agent);
    a.send("(scene rsg/agent/nao/nao_hetero.rsg 0)").unwrap();
    a.recv().unwrap();
    a.send("(init (unum 1)(teamname Test))(syn)").unwrap();
    a.recv().unwrap();
    a.send("(beam -5 0 0)(syn)").unwrap();
    a.recv().unwrap();
    // Every cycle: a percept to the agent, a message to the monitor (drained).
    fn cycle(a: &mut Raw, mon: &mut Raw) -> String {
        a.send("(syn)").unwrap();
        let p = a.recv().unwrap();
        mon.recv().unwrap();
        p
    }
    fn see_ball(a: &mut Raw, mon: &mut Raw) -> Option<[f64; 3]> {
        loop {
            let p = cycle(a, mon);
            if p.contains("(See") {
                return ball_pol(&p);
            }
        }
    }
    // The ball at the centre spot, 5 m ahead (the head about 0.5 m up).
    let b0 = see_ball(&mut a, &mut mon).expect("the ball ahead is in view");
    assert!((b0[0] - 5.02).abs() < 0.05, "{b0:?}");
    // The position: 2 m ahead of the robot, on the ground; no velocity: it stays.
    mon.send("(ball (pos -3 0 0.042))").unwrap();
    let b1 = see_ball(&mut a, &mut mon).unwrap();
    let b1b = see_ball(&mut a, &mut mon).unwrap();
    assert!((b1[0] - 2.06).abs() < 0.05, "{b1:?}");
    // (The robot sways a little after its beam: its head moves by millimetres.)
    assert!((b1b[0] - b1[0]).abs() < 0.04, "at rest: {b1:?} {b1b:?}");
    // A velocity alone: it rolls from where it is, away from the robot. Over the ~0.54 s
    // until the next See: sliding turns 1 m/s into rolling at 5/7 of it, which ball.rsg's
    // linear and (stronger) angular drag slow further: about 0.3 m (0.29 measured).
    mon.send("(ball (vel 1 0 0))").unwrap();
    for _ in 0..25 {
        cycle(&mut a, &mut mon);
    }
    let b2 = see_ball(&mut a, &mut mon).unwrap();
    assert!(
        b2[0] > b1[0] + 0.2 && b2[0] < b1[0] + 0.6,
        "rolled about 0.5 s at <= 1 m/s: {b1:?} -> {b2:?}"
    );
    // Position and velocity together, the position in the air: it falls and moves sideways
    // (+y: to the robot's left, a positive h-angle).
    mon.send("(ball (pos -3 0 0.6) (vel 0 2 0))").unwrap();
    let b3 = see_ball(&mut a, &mut mon).unwrap();
    for _ in 0..12 {
        cycle(&mut a, &mut mon);
    }
    let b4 = see_ball(&mut a, &mut mon).unwrap();
    assert!(b4[1] > b3[1] + 10.0, "moved left: {b3:?} -> {b4:?}");
    assert!(b4[2] < b3[2], "fell: {b3:?} -> {b4:?}");
    drop(a);
    srv.stop();
}
