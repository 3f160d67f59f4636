//! A team of T1s in one world (`T1World::with_robots`): the robots touch each other and the
//! ball, each on its own commands, deterministically.

use skillopt_sim::t1::{T1_MAX_ROBOTS, prepare_stand_commands};
use skillopt_sim::{MotorCommand, T1Config, T1Model, T1World};

fn team(n: usize) -> T1World {
    T1World::with_robots(T1Model::builtin().unwrap(), &T1Config::default(), n).unwrap()
}

/// rapier's rigid normal contact rows instead of the T1's default soft ones.
fn rigid() -> T1Config {
    T1Config {
        physics: skillopt_sim::T1Physics {
            soft_normal: false,
            ..Default::default()
        },
        ..T1Config::default()
    }
}

fn dist_xy(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Both robots on the prepare stand.
fn stand_all(w: &mut T1World) {
    let stand = prepare_stand_commands();
    for r in 0..w.num_robots() {
        w.set_robot_commands(r, &stand).unwrap();
    }
}

#[test]
fn a_team_world_holds_its_robots_apart_at_the_start_and_refuses_too_many() {
    let w = team(3);
    assert_eq!(w.num_robots(), 3);
    for r in 0..3 {
        let p = w.robot_perception(r).torso_pos_m;
        assert!(
            (p[0]).abs() < 1e-6 && (p[1] - r as f64).abs() < 1e-6,
            "{r}: {p:?}"
        );
    }
    assert!(T1World::with_robots(T1Model::builtin().unwrap(), &T1Config::default(), 0).is_err());
    assert!(
        T1World::with_robots(
            T1Model::builtin().unwrap(),
            &T1Config::default(),
            T1_MAX_ROBOTS + 1
        )
        .is_err()
    );
}

/// Two standing T1s placed 0.2 m apart side by side (each one's arm inside the other's torso)
/// are pushed apart by contact forces between them (kN while inside each other); in a world
/// where they do not touch (the second one beamed far away) the first does not move.
// Measured with MuJoCo's contact diagApprox (session 12, the default): 0.238 m apart after 2
// s, 0.260 after 3 s, 0.291 after 4 s, both still standing at 6 s (0.334 m); with the points'
// exact `A_n` (session 11) 0.283 m after 2 s, and then both fell (torsos at 0.015 / 0.08 m
// from 3.5 s). The floor contacts changed, not the robots' (no pyramid between robots).
// On the default physics: robot-robot contacts keep patch 24's soft normal rows with rapier's
// friction (`SoftNormalContact::combine` leaves patch 25's pyramid to robot-floor contacts).
// With the pyramid between the robots too, these two jammed: 104 kN between them after 1 s,
// still 0.21-0.23 m apart after 8 s (docs/t1.md, "Soft friction (session 9)").
#[test]
fn overlapping_t1s_are_pushed_apart() {
    let mut w = team(2);
    w.beam_robot(0, 0.0, 0.0, 0.0);
    w.beam_robot(1, 0.0, 0.2, 0.0);
    stand_all(&mut w);
    let mut peak = 0.0f64;
    for _ in 0..200 {
        w.step_team().unwrap();
        peak = peak.max(w.robot_contact_force_n(0, 1));
    }
    let d = dist_xy(w.robot_true_torso_pos_m(0), w.robot_true_torso_pos_m(1));
    assert!(
        peak > 50.0,
        "peak contact force between the robots {peak:.1} N"
    );
    assert!(
        d > 0.26,
        "torsos {d:.3} m apart after 4 s (placed 0.2 m apart)"
    );
    let m = w.contact_normal_forces();
    assert!(
        m.iter()
            .any(|(a, b, _)| a.starts_with("r1/") || b.starts_with("r1/")),
        "robot 1's contacts are named r1/..: {m:?}"
    );

    // The same without the other robot near: robot 0 stays where it was.
    let mut alone = team(2);
    alone.beam_robot(1, 20.0, 20.0, 0.0);
    stand_all(&mut alone);
    for _ in 0..100 {
        alone.step_team().unwrap();
    }
    let p = alone.robot_true_torso_pos_m(0);
    assert!(p[0].abs() < 0.05 && p[1].abs() < 0.05, "alone: {p:?}");
    assert_eq!(alone.robot_contact_force_n(0, 1), 0.0);
}

/// Robot 1 thrown at a standing robot 0 (2 m/s along -x, facing it): its torso stops short
/// of robot 0's and pushes robot 0 back, where without robot 0 in its way it flies past
/// robot 0's spot.
#[test]
fn a_t1_thrown_at_another_stops_at_it_and_pushes_it() {
    let throw = |other_there: bool| {
        let mut w = team(2);
        let y0 = if other_there { 0.0 } else { 10.0 };
        w.beam_robot(0, 0.0, y0, 0.0);
        w.beam_robot(1, 0.7, 0.0, 180.0);
        stand_all(&mut w);
        let mut s = w.robot_mech_state(1);
        s.torso_linvel_m_s = [-2.0, 0.0, 0.0];
        w.set_robot_mech_state(1, &s).unwrap();
        let mut min_x1 = f64::MAX;
        for _ in 0..50 {
            w.step_team().unwrap();
            min_x1 = min_x1.min(w.robot_true_torso_pos_m(1)[0]);
        }
        (min_x1, w.robot_true_torso_pos_m(0))
    };
    let (min_x1, p0) = throw(true);
    let (min_x1_alone, _) = throw(false);
    assert!(
        min_x1_alone < 0.0,
        "alone, the thrown robot's torso reached x = {min_x1_alone:.3} m"
    );
    assert!(
        min_x1 > p0[0].min(0.0) + 0.12,
        "the thrown robot's torso came to x = {min_x1:.3} m, robot 0's is at {:.3} m",
        p0[0]
    );
    assert!(p0[0] < -0.02, "robot 0 was not pushed back: {p0:?}");
}

/// The ball rolled at robot 1 (robot 0 far away) bounces off it; with robot 1 away it rolls
/// on through robot 1's spot.
#[test]
fn robot_1_moves_the_ball() {
    let roll = |robot_there: bool| {
        let mut w = team(2);
        w.add_ball();
        w.beam_robot(0, -20.0, -20.0, 0.0);
        let y1 = if robot_there { 0.0 } else { 10.0 };
        w.beam_robot(1, 0.0, y1, 0.0);
        stand_all(&mut w);
        w.place_ball([1.0, 0.0, 0.11], [-2.5, 0.0, 0.0]);
        let mut min_x = f64::MAX;
        let mut touched = false;
        for _ in 0..50 {
            w.step_team().unwrap();
            min_x = min_x.min(w.ball().unwrap().pos_m[0]);
            touched |= w.contact_normal_forces().iter().any(|(a, b, f)| {
                *f > 0.0 && a.starts_with("r1/") && b == "ball"
                    || *f > 0.0 && b.starts_with("r1/") && a == "ball"
            });
        }
        (min_x, w.ball().unwrap().vel_m_s[0], touched)
    };
    let (min_x, vx, touched) = roll(true);
    let (min_x_alone, _, touched_alone) = roll(false);
    assert!(touched && !touched_alone);
    assert!(
        min_x_alone < -0.5,
        "without robot 1 the ball got to {min_x_alone:.3} m"
    );
    assert!(
        min_x > 0.05,
        "the ball got to x = {min_x:.3} m through robot 1"
    );
    assert!(
        vx > 0.0,
        "the ball did not bounce back off robot 1: vx {vx:.3}"
    );
}

/// A team world is deterministic: the same commands give the same states, twice, and a
/// saved state continues bit for bit.
#[test]
fn a_team_world_is_deterministic() {
    let run = || {
        let mut w = team(3);
        w.add_ball();
        w.beam_robot(0, 0.0, 0.0, 0.0);
        w.beam_robot(1, 0.35, 0.05, 180.0);
        w.beam_robot(2, -0.3, 0.3, 90.0);
        w.place_ball([0.2, -0.3, 0.11], [0.0, 1.0, 0.0]);
        let stand = prepare_stand_commands();
        let limp = vec![MotorCommand::default(); w.num_joints()];
        let mut hashes = Vec::new();
        let mut saved = None;
        for k in 0..80 {
            w.set_robot_commands(0, &stand).unwrap();
            w.set_robot_commands(1, if k % 20 < 10 { &stand } else { &limp })
                .unwrap();
            w.set_robot_commands(2, &stand).unwrap();
            w.step_team().unwrap();
            hashes.push(w.state_hash());
            if k == 39 {
                saved = Some(w.save_state());
            }
        }
        // Continue from the saved state.
        w.restore_state(saved.as_ref().unwrap());
        let mut again = Vec::new();
        for k in 40..80 {
            w.set_robot_commands(1, if k % 20 < 10 { &stand } else { &limp })
                .unwrap();
            w.step_team().unwrap();
            again.push(w.state_hash());
        }
        assert_eq!(
            &hashes[40..],
            &again[..],
            "restored state continued differently"
        );
        hashes
    };
    let a = run();
    let b = run();
    assert_eq!(a, b);
    assert_ne!(a[0], a[79], "the state did not change");
}

/// A team robot's perception is its own: robot 1 beamed lying on its side senses that, robot
/// 0 upright senses upright.
#[test]
fn each_robot_has_its_own_perception_and_torques() {
    // On rapier's rigid normal rows: placed at 0.2 m, part of robot 1 starts in the
    // ground (rigid rows push it out: it rises to 0.21 m), and the soft rows (the T1's default,
    // MuJoCo's law) throw it out hard (to 1.07 m in 0.5 s): the contact law's business, not this test's.
    let mut w = T1World::with_robots(T1Model::builtin().unwrap(), &rigid(), 2).unwrap();
    w.place_robot(1, [0.0, 3.0, 0.2], [1.0, 1.0, 0.0, 0.0]);
    stand_all(&mut w);
    w.set_robot_commands(1, &vec![MotorCommand::default(); w.num_joints()])
        .unwrap();
    for _ in 0..10 {
        w.step_team().unwrap();
    }
    assert!(w.robot_perception(0).torso_up_z > 0.95);
    let up1 = w.robot_perception(1).torso_up_z;
    assert!(up1.abs() < 0.3, "robot 1 up_z {up1}");
    assert!(w.robot_joint_torques_nm(0).iter().any(|t| t.abs() > 1.0));
    assert!(w.robot_joint_torques_nm(1).iter().all(|t| *t == 0.0));
    let (p, _) = w.robot_body_pose(1, 0);
    assert_eq!(p, w.robot_true_torso_pos_m(1));
}

/// What touches what across robots is MuJoCo's: every collision part of one robot with every
/// part of another, the model's `<exclude>` pairs only within a robot (MuJoCo's compiled model
/// has 4 exclusions per robot, none across). rcsssmj 0.2.1's world with two T1s attached as its
/// `_attach_agent` does, at the zero pose 0.3 m apart side by side (`mj_forward`, MuJoCo
/// 3.5.0), has these robot-robot contacts (robot 0's body first), among them excluded kinds
/// across robots (shank with shank, foot with foot, hip with hip):
const MUJOCO_PAIRS_0_3_M: [(&str, &str); 9] = [
    ("AL3", "torso"),
    ("AR3", "right_hand_link"),
    ("Hip_Roll_Left", "Hip_Roll_Right"),
    ("Shank_Left", "Shank_Right"),
    ("left_foot_link", "right_foot_link"),
    ("left_hand_link", "AL3"),
    ("left_hand_link", "torso"),
    ("torso", "AR3"),
    ("torso", "right_hand_link"),
];

#[test]
fn robots_touch_where_mujocos_do_excluded_pairs_only_within_a_robot() {
    // Which pairs collide is the collision filter's business, measured on rapier's rigid
    // normal rows: the soft ones (the T1's default) give a predicted, not yet penetrating
    // contact no force, so a listing by force after one step depends on the contact law.
    let mut w = T1World::with_robots(T1Model::builtin().unwrap(), &rigid(), 2).unwrap();
    w.beam_robot(1, 0.0, 0.3, 0.0);
    w.step_team().unwrap();
    let mut ours: Vec<(String, String)> = w
        .contact_normal_forces()
        .into_iter()
        .filter_map(
            |(a, b, _)| match (a.strip_prefix("r1/"), b.strip_prefix("r1/")) {
                (None, Some(b1)) if a != "ground" && a != "ball" => {
                    Some((a.clone(), b1.to_string()))
                }
                (Some(a1), None) if b != "ground" && b != "ball" => {
                    Some((b.clone(), a1.to_string()))
                }
                _ => None,
            },
        )
        .collect();
    ours.sort();
    ours.dedup();
    for (a, b) in MUJOCO_PAIRS_0_3_M {
        assert!(
            ours.iter().any(|(x, y)| x == a && y == b),
            "MuJoCo's contact {a} / r1 {b} is missing: {ours:?}"
        );
    }
    // rapier has one more: the two forearms (robot 0's left, robot 1's right), which meet there.
    assert!(ours.len() <= MUJOCO_PAIRS_0_3_M.len() + 1, "{ours:?}");
    // An excluded kind pair does touch across robots: robot 1 right above robot 0 (its feet
    // in robot 0's shanks).
    let mut w2 = team(2);
    w2.place_robot(1, [0.0, 0.0, 0.6735 + 0.25], [1.0, 0.0, 0.0, 0.0]);
    w2.step_team().unwrap();
    let pairs = w2.contact_normal_forces();
    let touch = |x: &str, y: &str| {
        pairs
            .iter()
            .any(|(a, b, _)| (a == x && b == y) || (a == y && b == x))
    };
    assert!(
        touch("Shank_Left", "r1/left_foot_link") && touch("Shank_Right", "r1/right_foot_link"),
        "robot 1's feet in robot 0's shanks: {pairs:?}"
    );
    // Within a robot an excluded pair never touches (its own shank and foot).
    assert!(!w.contact_normal_forces().iter().any(|(a, b, _)| {
        (a == "Shank_Left" && b == "left_foot_link") || (b == "Shank_Left" && a == "left_foot_link")
    }));
}

/// The teleport invariant for a team robot: beamed away from a robot it was pushing against,
/// its colliders go with it (`sync_colliders`), so the next step has no contact between them
/// (rapier's recycled contacts of the old place would push the first robot still).
#[test]
fn a_team_robot_beamed_away_leaves_no_contact_behind() {
    let mut w = team(2);
    w.beam_robot(1, 0.0, 0.2, 0.0);
    stand_all(&mut w);
    w.step_team().unwrap();
    assert!(w.robot_contact_force_n(0, 1) > 50.0);
    w.beam_robot(1, 10.0, 10.0, 0.0);
    w.step_team().unwrap();
    assert_eq!(w.robot_contact_force_n(0, 1), 0.0);
    let p = w.robot_true_torso_pos_m(1);
    assert!(
        (p[0] - 10.0).abs() < 0.01 && (p[1] - 10.0).abs() < 0.01,
        "{p:?}"
    );
}
