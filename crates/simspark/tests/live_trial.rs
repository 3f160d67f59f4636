//! `trial::run_trial` against the real SimSpark: skipped with a message when rcssserver3d is
//! not on PATH (and the FCP part when FCPCodebase's slot files are absent).

use skillopt_simspark::server::find_rcssserver3d;
use skillopt_simspark::trial::{ServerTrial, run_trial, run_trial_fresh_agent};
use skillopt_simspark::{LocalServer, ServerOptions, SessionConfig};
use skillopt_skills::{Behavior, PlayerOptions};
use std::path::PathBuf;

mod common;
use common::recorder;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(p)
}

/// A server, the thesis's GetUpBack and FallBack (None, with a message, without rcssserver3d).
fn server_with_thesis_getup_back() -> Option<(LocalServer, Behavior, Behavior)> {
    if find_rcssserver3d().is_none() {
        eprintln!("SKIPPED: rcssserver3d is not on PATH");
        return None;
    }
    let srv = LocalServer::start(&ServerOptions::default()).expect("server starts");
    let skill = Behavior::load(repo("behaviors/thesis/original/GetUpBack.xml")).unwrap();
    let fall = Behavior::load(repo("behaviors/common/FallBack.xml")).unwrap();
    Some((srv, skill, fall))
}

fn trial<'a>(
    skill: &'a Behavior,
    start: Option<&'a Behavior>,
    prepare: Option<&'a Behavior>,
) -> ServerTrial<'a> {
    ServerTrial {
        skill,
        start,
        prepare,
        seed: 0,
        still_gyro_deg_s: 10.0,
        still_cycles: 10,
        settle_timeout_s: 3.0,
        run_timeout_s: 20.0,
        wait_after_s: 2.0,
        cpg_duration_s: None,
        ball_rel_m: None,
        stop_heading_deg: None,
        player: PlayerOptions::default(),
        noise: None,
    }
}

#[test]
fn thesis_getup_back_gets_up_on_simspark_twice_in_one_session() {
    let Some((_srv, mut rec)) = recorder(0) else {
        return;
    };
    let skill = Behavior::load(repo("behaviors/thesis/original/GetUpBack.xml")).unwrap();
    let zw = Behavior::load(repo("behaviors/common/ZeroWalk.xml")).unwrap();
    let fall = Behavior::load(repo("behaviors/common/FallBack.xml")).unwrap();
    let t = trial(&skill, Some(&zw), Some(&fall));
    let a = run_trial(&mut rec, &t).unwrap();
    // tests/golden/simspark/thesis_getup_back_t0.csv: up, torso 0.359 m at the end
    assert!(a.upright && !a.data.fall, "{a:?}");
    assert!((a.torso_height_m - 0.359).abs() < 0.01, "{a:?}");
    assert!(a.data.time_s < 10.0 && a.settled, "{a:?}");
    assert!(a.prepare_s > 1.5, "{a:?}");
    // The reset beams the robot standing again: the second trial does the same.
    let b = run_trial(&mut rec, &t).unwrap();
    eprintln!("trial 1: {a:?}\ntrial 2: {b:?}");
    assert!(b.upright, "{b:?}");
    assert!(
        (a.torso_height_m - b.torso_height_m).abs() < 0.01,
        "{a:?} vs {b:?}"
    );
    assert_eq!(a.data.time_s, b.data.time_s);
    assert!(
        a.data.xdist_m.abs() < 0.5 && a.data.direction_deg.abs() < 45.0,
        "{a:?}"
    );
}

#[test]
fn fcp_getup_reports_up_time() {
    let f = PathBuf::from("/tmp/fcp-slots/behaviors/slot/r1/Get_Up_Back.xml");
    if !f.is_file() {
        eprintln!(
            "SKIPPED: {} is absent (FCPCodebase's slot files, see tests/golden/simspark/README.md)",
            f.display()
        );
        return;
    }
    let Some((_srv, mut rec)) = recorder(1) else {
        return;
    };
    let skill = Behavior::load(&f).unwrap();
    let fall = Behavior::load(repo("behaviors/common/FallBack.xml")).unwrap();
    let r = run_trial(&mut rec, &trial(&skill, None, Some(&fall))).unwrap();
    eprintln!("{r:?}");
    // tests/golden/simspark/fcp_getup_back_t1.csv: 0.86 s
    let up = r.data.up_time_s.expect("up");
    assert!((up - 0.86).abs() <= 0.06, "{r:?}");
    assert!(r.upright, "{r:?}");
}

#[test]
fn a_fresh_agent_per_trial_on_one_server_repeats_it() {
    let Some((srv, skill, fall)) = server_with_thesis_getup_back() else {
        return;
    };
    let t = trial(&skill, None, Some(&fall));
    let mut out = Vec::new();
    for _ in 0..2 {
        let cfg = SessionConfig::new(&srv.agent_addr(), Some(&srv.monitor_addr()), 0);
        out.push(run_trial_fresh_agent(cfg, &t).unwrap());
    }
    eprintln!("{:?}\n{:?}", out[0], out[1]);
    let (a, b) = (&out[0].data, &out[1].data);
    // Measured: equal to ~1e-9 m and ~1e-5 deg, not bit for bit (the server's world is not
    // fresh); a robot reused across trials differs by degrees instead.
    assert_eq!((a.time_s, a.fall), (b.time_s, b.fall));
    assert!(
        (a.xdist_m - b.xdist_m).abs() < 1e-6 && (a.ydist_m - b.ydist_m).abs() < 1e-6,
        "{a:?} {b:?}"
    );
    assert!(
        (a.direction_deg - b.direction_deg).abs() < 1e-3,
        "{a:?} {b:?}"
    );
}

#[test]
fn agent_noise_is_seeded_and_breaks_simspark_s_mirror_symmetry() {
    // Without noise SimSpark ends a trial where every seed ends it (the seeds shift only the
    // fall's timing). skillopt's noise on the agent's side (start-pose offsets, sensing noise)
    // must give the same trial for the same seed and different trials for different seeds.
    let Some((srv, skill, fall)) = server_with_thesis_getup_back() else {
        return;
    };
    let noise = skillopt_simspark::trial::AgentNoise {
        initial_joint_deg: 0.5,
        joint_sensing_deg: 0.05,
    };
    let run = |seed: u64, noise| {
        let mut t = trial(&skill, None, Some(&fall));
        t.seed = seed;
        t.noise = noise;
        let cfg = SessionConfig::new(&srv.agent_addr(), Some(&srv.monitor_addr()), 0);
        run_trial_fresh_agent(cfg, &t).unwrap().data
    };
    let (a, b, c) = (
        run(3, Some(noise)),
        run(3, Some(noise)),
        run(4, Some(noise)),
    );
    eprintln!("seed 3 {a:?}\nseed 3 {b:?}\nseed 4 {c:?}");
    assert!(
        (a.xdist_m - b.xdist_m).abs() < 1e-6 && (a.direction_deg - b.direction_deg).abs() < 1e-3,
        "the same seed must repeat: {a:?} {b:?}"
    );
    assert!(
        (a.direction_deg - c.direction_deg).abs() > 0.01 || (a.ydist_m - c.ydist_m).abs() > 1e-4,
        "two seeds gave the same trial: {a:?} {c:?}"
    );
}
