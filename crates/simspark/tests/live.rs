//! Against the real SimSpark (rcssserver3d 0.7.3): skipped with a message when it is not on
//! PATH (`. ../shared/simspark/env.sh` after ../shared/simspark/build.sh).

use skillopt_simspark::monitor::trainer;
use skillopt_simspark::record::Recorder;
use skillopt_simspark::server::find_rcssserver3d;
use skillopt_simspark::{LocalServer, ServerOptions, Session, SessionConfig};
use std::time::{Duration, Instant};

fn server() -> Option<LocalServer> {
    if find_rcssserver3d().is_none() {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
        return None;
    }
    Some(LocalServer::start(&ServerOptions::default()).expect("rcssserver3d starts"))
}

fn session(srv: &LocalServer, robot_type: u8) -> Session {
    Session::connect(SessionConfig::new(
        &srv.agent_addr(),
        Some(&srv.monitor_addr()),
        robot_type,
    ))
    .expect("session")
}

#[test]
fn standing_nao_rests_at_the_measured_height_on_both_feet() {
    let Some(srv) = server() else { return };
    let mut rec = Recorder::new(session(&srv, 0)).unwrap();
    rec.beam_and_settle(-5.0, 0.0, 0.0, 100).unwrap();
    let p = rec.percept().clone();
    let t = rec.session().torso().expect("torso from the monitor");
    assert!(t.exact, "full state requested every step");
    // ../shared/simspark/README.md: 0.38387 m (ODE's soft contact, 1.1 mm below 0.385)
    assert!(
        (t.pos_m[2] - 0.38387).abs() < 0.002,
        "torso z {}",
        t.pos_m[2]
    );
    assert!(
        (t.pos_m[0] + 5.0).abs() < 0.02 && t.pos_m[1].abs() < 0.02,
        "{:?}",
        t.pos_m
    );
    assert!(t.up_z > 0.999, "{}", t.up_z);
    let acc = p.accel_m_s2.unwrap();
    assert!((acc[2] - 9.81).abs() < 0.1, "{acc:?}");
    let lf = p.foot[0].expect("left foot contact").force_n[2];
    let rf = p.foot[1].expect("right foot contact").force_n[2];
    assert!((lf + rf - 45.2).abs() < 2.0, "feet {lf} + {rf} N");
    assert!(p.joint_deg[..22].iter().all(|a| a.unwrap().abs() < 0.5));
    assert_eq!(rec.session().monitor_slip(), 0);
}

#[test]
fn monitor_pairing_agrees_with_mypos_while_the_robot_falls() {
    // mypos is the head centre (2 decimals, every 3rd cycle); the paired monitor message's
    // head must match it, the neighbouring messages must not (the head moves several cm
    // per cycle while falling).
    let Some(srv) = server() else { return };
    let mut rec = Recorder::new(session(&srv, 0)).unwrap();
    rec.beam_and_settle(-5.0, 0.0, 0.0, 25).unwrap();
    let n = rec.num_joints();
    let mut tg = vec![0.0; n];
    tg[6] = -25.0;
    tg[7] = -25.0;
    tg[10] = -45.0;
    tg[11] = -45.0;
    let mut err = [0.0f64; 3];
    let mut count = 0;
    for _ in 0..75 {
        let c = rec.p_command(&tg, 0.5);
        rec.step(&c, "", "fall").unwrap();
        let s = rec.session();
        let Some(my) = s.percept().mypos_m else {
            continue;
        };
        let dz = |lag| {
            s.scene_lagged(lag).and_then(|u| u.head).map(|h| {
                (0..3)
                    .map(|i| (h.pos_m[i] - my[i]).abs())
                    .fold(0.0, f64::max)
            })
        };
        if let (Some(a), Some(b), Some(c)) = (dz(-1), dz(0), dz(1)) {
            err[0] = err[0].max(a);
            err[1] = err[1].max(b);
            err[2] = err[2].max(c);
            count += 1;
        }
    }
    let t = rec.session().torso().unwrap();
    eprintln!(
        "head vs mypos, max error over {count} samples: lag -1 {:.4} m, paired {:.4} m, lag +1 {:.4} m",
        err[0], err[1], err[2]
    );
    assert!(t.pos_m[2] < 0.2, "it fell: torso z {}", t.pos_m[2]);
    assert!(count > 10, "{count} mypos samples");
    assert!(
        err[1] < 0.011,
        "paired head vs mypos, max error {:.4} m",
        err[1]
    );
    assert!(
        err[0] > 0.02 && err[2] > 0.02,
        "lagged pairings should disagree: {err:?}"
    );
}

#[test]
fn a_server_killed_mid_trial_is_an_error_within_10_s() {
    let Some(mut srv) = server() else { return };
    let mut s = session(&srv, 0);
    for _ in 0..10 {
        s.step(&[0.0; 22], "", false).unwrap();
    }
    srv.kill();
    let t0 = Instant::now();
    let e = (0..3)
        .find_map(|_| s.step(&[0.0; 22], "", false).err())
        .expect("a dead server is an error");
    assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    let m = e.to_string();
    assert!(m.contains("closed") || m.contains("within"), "{m}");
}

#[test]
fn a_stalled_server_is_a_timeout_not_a_hang() {
    let Some(srv) = server() else { return };
    let mut cfg = SessionConfig::new(&srv.agent_addr(), Some(&srv.monitor_addr()), 0);
    cfg.timeout = Duration::from_secs(2);
    let mut s = Session::connect(cfg).expect("session");
    s.step(&[0.0; 22], "", false).unwrap();
    let pid = srv.pid().expect("running") as libc::pid_t;
    // SAFETY: stops and resumes our own child process.
    unsafe { libc::kill(pid, libc::SIGSTOP) };
    let t0 = Instant::now();
    let e = s.step(&[0.0; 22], "", false).err();
    unsafe { libc::kill(pid, libc::SIGCONT) };
    let e = e.expect("a stopped server is an error");
    assert!(t0.elapsed() < Duration::from_secs(4), "{:?}", t0.elapsed());
    assert!(
        e.to_string().contains("no complete message within 2.0 s"),
        "{e}"
    );
}

#[test]
fn trainer_puts_the_ball_and_the_monitor_sees_it() {
    let Some(srv) = server() else { return };
    let mut rec = Recorder::new(session(&srv, 0)).unwrap();
    rec.beam_and_settle(-5.0, 0.0, 0.0, 10).unwrap();
    let b = rec.session().ball().expect("ball tracked").pos_m;
    assert!(
        b[0].abs() < 1e-6 && b[1].abs() < 1e-6,
        "at the centre: {b:?}"
    );
    let zero = vec![0.0; rec.num_joints()];
    let place = trainer::ball_pos([-4.8, 0.1, 0.042]);
    // Before kick-off the referee keeps the ball at the centre.
    rec.session().trainer(&place).unwrap();
    for _ in 0..3 {
        rec.step(&zero, "", "ball").unwrap();
    }
    assert_eq!(rec.session().ball().unwrap().pos_m[..2], [0.0, 0.0]);
    rec.session()
        .trainer(&trainer::play_mode("PlayOn"))
        .unwrap();
    rec.session().trainer(&place).unwrap();
    for _ in 0..3 {
        rec.step(&zero, "", "ball").unwrap();
    }
    assert_eq!(rec.percept().play_mode.as_deref(), Some("PlayOn"));
    let b = rec.session().ball().unwrap().pos_m;
    assert!(
        (b[0] + 4.8).abs() < 1e-3 && (b[1] - 0.1).abs() < 1e-3,
        "{b:?}"
    );
    assert!((b[2] - 0.042).abs() < 2e-3, "resting on the ground: {b:?}");
}
