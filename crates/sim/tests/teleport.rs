//! A teleport (beam, placement) after the world has stepped must not carry the old pose's
//! contacts along. rapier moves colliders with their bodies only inside a step, and its
//! contact recycling reused the old place's contacts, with world-space anchors metres away:
//! the Nao yawed 13.6 deg in the first cycle after a beam (found through `skillopt serve`,
//! where the real SimSpark's robot stays at 0 deg).

use skillopt_sim::t1::prepare_stand_commands;
use skillopt_sim::{StartState, T1Config, T1World, World, WorldConfig, joint_id};

fn nao_after_a_beam(ball: bool, simspark_beam: bool) {
    let mut w = World::new(&WorldConfig {
        ball,
        ..WorldConfig::default()
    })
    .unwrap();
    w.reset(StartState::StandingZero, 0);
    let n = w.num_joints();
    w.beam(-13.0, 12.0, 0.0);
    // One cycle at the first place builds that place's contacts.
    w.step(&vec![0.0; n]).unwrap();
    if simspark_beam {
        w.beam_simspark(-5.0, 0.0, 0.0);
    } else {
        w.beam(-5.0, 0.0, 0.0);
    }
    let hips = [joint_id("rlj1").unwrap(), joint_id("llj1").unwrap()];
    let hips_before: Vec<f64> = hips.iter().map(|j| w.perception().joint_deg[*j]).collect();
    for cycle in 0..15 {
        let p = w.step(&vec![0.0; n]).unwrap();
        assert!(
            p.torso_yaw_deg.abs() < 0.3,
            "ball {ball}, simspark beam {simspark_beam}: cycle {cycle} after the beam the torso \
             is yawed {:.2} deg",
            p.torso_yaw_deg
        );
        for (j, b) in hips.iter().zip(&hips_before) {
            assert!(
                (p.joint_deg[*j] - b).abs() < 0.5,
                "cycle {cycle}: hip yaw-pitch moved from {b:.2} to {:.2} deg",
                p.joint_deg[*j]
            );
        }
        assert!((p.torso_pos_m[0] + 5.0).abs() < 0.01 && p.torso_pos_m[1].abs() < 0.01);
    }
}

#[test]
fn a_nao_beamed_after_a_step_keeps_its_heading() {
    nao_after_a_beam(false, false);
    nao_after_a_beam(false, true);
}

#[test]
fn a_nao_beamed_away_from_the_ball_keeps_its_heading() {
    // The serve set-up: the ball at the centre, where the robot was built.
    nao_after_a_beam(true, true);
}

#[test]
fn a_t1_set_into_its_own_state_elsewhere_moves_as_it_did_there() {
    // Translation invariance across a teleport: the T1's state after standing for 1 s, put
    // 18 m away, must go on as it did in place (the old place's contacts must not act).
    let mut w = T1World::new(&T1Config::default()).unwrap();
    let stand = prepare_stand_commands();
    for _ in 0..50 {
        w.step(&stand).unwrap();
    }
    let s = w.mech_state();
    let mut here = Vec::new();
    for _ in 0..20 {
        here.push(w.step(&stand).unwrap().torso_pos_m);
    }
    let shift = [-15.0, 10.0];
    let mut moved = s.clone();
    moved.torso_pos_m[0] += shift[0];
    moved.torso_pos_m[1] += shift[1];
    w.set_mech_state(&moved).unwrap();
    for (cycle, h) in here.iter().enumerate() {
        let p = w.step(&stand).unwrap().torso_pos_m;
        let d = ((p[0] - shift[0] - h[0]).powi(2) + (p[1] - shift[1] - h[1]).powi(2)).sqrt();
        assert!(
            d < 1e-3 && (p[2] - h[2]).abs() < 1e-3,
            "cycle {cycle}: torso {p:?} where it was {h:?} before the shift ({d:.4} m)"
        );
    }
}
