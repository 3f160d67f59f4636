//! Physics facts of the simulated Nao ("What it must show" in issue 2).

use skillopt_sim::{NoiseConfig, SimError, StartState, World, WorldConfig, joint_id};

fn world() -> World {
    World::new(&WorldConfig::default()).unwrap()
}

fn foot_xy(w: &World) -> Vec<[f64; 2]> {
    w.link_poses()
        .filter(|(n, _, _)| n.ends_with("foot"))
        .map(|(_, p, _)| [p[0], p[1]])
        .collect()
}

/// Rotates v by quaternion q (x, y, z, w).
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [x, y, z, w] = q;
    let u = [x, y, z];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, v).map(|c| 2.0 * c);
    let ut = cross(u, t);
    [
        v[0] + w * t[0] + ut[0],
        v[1] + w * t[1] + ut[1],
        v[2] + w * t[2] + ut[2],
    ]
}

fn conj(q: [f64; 4]) -> [f64; 4] {
    [-q[0], -q[1], -q[2], q[3]]
}

#[test]
fn stands_in_the_zero_pose_for_10_s_at_0_385_m() {
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    let p = w.perception().clone();
    assert!(
        (p.torso_pos_m[2] - 0.385).abs() < 0.01,
        "settled torso height {}",
        p.torso_pos_m[2]
    );
    let feet0 = foot_xy(&w);
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..500 {
        let p = w.step(&hold).unwrap();
        assert!(
            p.torso_up_z > 0.98,
            "tipped at t = {}: up_z {}",
            p.time_s,
            p.torso_up_z
        );
    }
    let p = w.perception().clone();
    assert!((p.time_s - 10.0).abs() < 1e-9);
    assert!(
        (p.torso_pos_m[2] - 0.385).abs() < 0.01,
        "torso height after 10 s {}",
        p.torso_pos_m[2]
    );
    for (a, b) in feet0.iter().zip(foot_xy(&w)) {
        let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
        assert!(d < 0.01, "a foot drifted {d} m");
    }
    // Perceptors of a robot standing still.
    assert!(
        (p.accel_m_s2[2] - 9.81).abs() < 0.3 && p.accel_m_s2[0].abs() < 0.3,
        "accel {:?}",
        p.accel_m_s2
    );
    assert!(
        p.gyro_deg_s.iter().all(|g| g.abs() < 2.0),
        "gyro {:?}",
        p.gyro_deg_s
    );
    let weight = 4.6071 * 9.81;
    let fz: f64 = p
        .foot_force
        .iter()
        .map(|f| f.expect("both feet touch").force_n[2])
        .sum();
    assert!(
        (fz - weight).abs() < 0.1 * weight,
        "feet carry {fz} N of {weight} N"
    );
    for f in p.foot_force.iter().flatten() {
        // Centre on the sole (foot frame: 8 x 16 cm box, 2 cm high).
        assert!(f.centre_m[0].abs() <= 0.04 + 1e-3 && f.centre_m[1].abs() <= 0.08 + 1e-3);
        assert!(
            (f.centre_m[2] + 0.01).abs() < 2e-3,
            "centre {:?}",
            f.centre_m
        );
    }
    assert!(p.torso_yaw_deg.abs() < 2.0, "heading {}", p.torso_yaw_deg);
}

#[test]
fn limp_motors_collapse_within_2_s() {
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    w.set_max_torque(0.0);
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..100 {
        w.step(&hold).unwrap();
    }
    let z = w.perception().torso_pos_m[2];
    assert!(z < 0.25, "torso still at {z} m after 2 s limp");
}

#[test]
fn tilted_20_deg_forward_it_falls_forward() {
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    let x0 = w.perception().torso_pos_m[0];
    w.tilt_forward(20.0);
    let p = w.perception();
    assert!(
        (p.torso_up_z - 20f64.to_radians().cos()).abs() < 0.01,
        "tilt gave up_z {}",
        p.torso_up_z
    );
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..150 {
        w.step(&hold).unwrap();
    }
    let p = w.perception();
    assert!(p.torso_up_z < 0.3, "did not fall: up_z {}", p.torso_up_z);
    // Heading 0 = robot forward along world +x.
    assert!(
        p.torso_pos_m[0] - x0 > 0.15,
        "fell to x {} (from {x0})",
        p.torso_pos_m[0]
    );
    // Lying face down: the robot's forward axis points down.
    let fwd = rotate(p.torso_quat, [0.0, 1.0, 0.0]);
    assert!(fwd[2] < -0.7, "forward axis {fwd:?}");
}

#[test]
fn a_free_arm_joint_turns_at_most_7_035_deg_per_cycle() {
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let id = joint_id("laj1").unwrap();
    let mut cmd = vec![0.0; w.num_joints()];
    cmd[id] = 100.0; // far beyond 6.1395 rad/s
    let mut angles = vec![w.perception().joint_deg[id]];
    for _ in 0..14 {
        angles.push(w.step(&cmd).unwrap().joint_deg[id]);
    }
    // Cycle 1 runs the old (hold) command (action delay); 2-3 accelerate the arm.
    for k in 5..14 {
        let d = angles[k + 1] - angles[k];
        assert!((6.9..=7.04).contains(&d), "cycle {k}: {d} deg ({angles:?})");
    }
    assert!(
        angles[1].abs() < 0.05,
        "the action delay holds the first cycle: {angles:?}"
    );
    // Floating in the air nothing touches the feet: no FRP.
    assert!(w.perception().foot_force.iter().all(Option::is_none));
}

#[test]
fn the_ball_rests_on_the_ground_and_can_be_placed() {
    let cfg = WorldConfig {
        ball: true,
        robots: 2,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 0);
    w.place_ball(1.0, 2.0);
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..50 {
        w.step(&hold).unwrap();
    }
    let b = w.perception().ball_pos_m.expect("ball");
    assert!(
        (b[0] - 1.0).abs() < 1e-3 && (b[1] - 2.0).abs() < 1e-3,
        "{b:?}"
    );
    assert!((b[2] - 0.042).abs() < 2e-3, "ball at height {}", b[2]);
    // The second robot stands 1 m to the right (y = -1) of the first.
    let p1 = w.perception_of(1);
    assert!(
        (p1.torso_pos_m[1] + 1.0).abs() < 0.01 && p1.torso_up_z > 0.98,
        "{:?}",
        p1.torso_pos_m
    );
}

#[test]
fn without_action_delay_a_command_acts_in_the_same_cycle() {
    let cfg = WorldConfig {
        action_delay: false,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let id = joint_id("raj1").unwrap();
    let mut cmd = vec![0.0; w.num_joints()];
    cmd[id] = -3.0;
    let a = w.step(&cmd).unwrap().joint_deg[id];
    assert!(a < -1.0, "moved {a} deg");
}

#[test]
fn a_joint_at_its_stop_ignores_commands_into_it_and_follows_one_off_it() {
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let id = joint_id("laj1").unwrap();
    let mut cmd = vec![0.0; w.num_joints()];
    cmd[id] = 6.0;
    for _ in 0..25 {
        w.step(&cmd).unwrap();
    }
    let at = w.perception().joint_deg[id];
    assert!((at - 120.0).abs() < 0.1, "at the stop: {at}");
    // Pushing further in keeps it there.
    cmd[id] = 1.0;
    for _ in 0..5 {
        w.step(&cmd).unwrap();
    }
    let still = w.perception().joint_deg[id];
    assert!(still > 119.9, "left the stop: {still}");
    // A reversed command takes it off the stop, as on SimSpark, whose soft stop returns the
    // joint inside the range where the next command is taken (golden trace arm_swing_t1,
    // rows 44-75).
    cmd[id] = -6.0;
    for _ in 0..5 {
        w.step(&cmd).unwrap();
    }
    let off = w.perception().joint_deg[id];
    assert!(off < 100.0, "stuck at the stop: {off}");
}

/// A link's position and orientation quaternion.
type LinkPose = ([f64; 3], [f64; 4]);

/// Moves one joint of a pinned robot by `sign` for 4 cycles; returns the link poses before and
/// after in the torso frame.
fn move_joint(name: &str, robot_type: u8, sign: f64) -> (World, Vec<LinkPose>, Vec<LinkPose>) {
    let cfg = WorldConfig {
        robot_type,
        action_delay: false,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let local = |w: &World| -> Vec<([f64; 3], [f64; 4])> {
        let p = w.perception();
        let (tp, tq) = (p.torso_pos_m, p.torso_quat);
        w.link_poses()
            .map(|(_, pos, q)| {
                let d = [pos[0] - tp[0], pos[1] - tp[1], pos[2] - tp[2]];
                let rel = rotate(conj(tq), d);
                // relative rotation: conj(tq) * q
                let a = conj(tq);
                let b = q;
                let r = [
                    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
                    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
                    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
                    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
                ];
                (rel, r)
            })
            .collect()
    };
    let before = local(&w);
    let id = joint_id(name).unwrap();
    let mut cmd = vec![0.0; w.num_joints()];
    cmd[id] = 2.0 * sign;
    for _ in 0..4 {
        w.step(&cmd).unwrap();
    }
    let angle = w.perception().joint_deg[id];
    assert!(angle * sign > 5.0, "{name} moved to {angle}");
    let after = local(&w);
    (w, before, after)
}

#[test]
fn every_joint_turns_the_way_the_sign_table_says() {
    let body = |w: &World, n: &str| w.model().body_index(n).unwrap();
    // (joint, sign of the command, body, check on (position change, body axes after)).
    type Check = fn([f64; 3], [f64; 4]) -> bool;
    let cases: Vec<(&str, f64, &str, Check, &str)> = vec![
        (
            "hj1",
            1.0,
            "head",
            |_, q| rotate(q, [0.0, 1.0, 0.0])[0] < -0.05,
            "+hj1 turns the head left",
        ),
        (
            "hj2",
            1.0,
            "head",
            |_, q| rotate(q, [0.0, 1.0, 0.0])[2] > 0.05,
            "+hj2 tilts the head up",
        ),
        (
            "laj1",
            1.0,
            "llowerarm",
            |d, _| d[2] > 0.005,
            "+aj1 raises the arm",
        ),
        (
            "raj1",
            1.0,
            "rlowerarm",
            |d, _| d[2] > 0.005,
            "+aj1 raises the arm",
        ),
        (
            "laj2",
            1.0,
            "llowerarm",
            |d, _| d[0] < -0.005,
            "+aj2 swings the arm to the left",
        ),
        (
            "raj2",
            -1.0,
            "rlowerarm",
            |d, _| d[0] > 0.005,
            "-aj2 swings the right arm outward",
        ),
        (
            "laj3",
            1.0,
            "llowerarm",
            |_, q| rotate(q, [1.0, 0.0, 0.0])[2] < -0.05,
            "+aj3 turns ccw about +y",
        ),
        (
            "raj3",
            1.0,
            "rlowerarm",
            |_, q| rotate(q, [1.0, 0.0, 0.0])[2] < -0.05,
            "+aj3 turns ccw about +y",
        ),
        (
            "laj4",
            -1.0,
            "llowerarm",
            |d, _| d[0] > 0.003,
            "-laj4 flexes the left elbow (inward)",
        ),
        (
            "raj4",
            1.0,
            "rlowerarm",
            |d, _| d[0] < -0.003,
            "+raj4 flexes the right elbow toward the left",
        ),
        (
            "llj1",
            -1.0,
            "lfoot",
            |d, _| d[1] > 0.003,
            "-lj1 pitches the thigh forward",
        ),
        (
            "rlj1",
            -1.0,
            "rfoot",
            |d, _| d[1] > 0.003,
            "-lj1 pitches the thigh forward",
        ),
        (
            "llj2",
            1.0,
            "lfoot",
            |d, _| d[0] < -0.005,
            "+lj2 moves the leg to the left",
        ),
        (
            "rlj2",
            1.0,
            "rfoot",
            |d, _| d[0] < -0.005,
            "+lj2 moves the leg to the left",
        ),
        (
            "llj3",
            1.0,
            "lfoot",
            |d, _| d[1] > 0.01,
            "+lj3 swings the leg forward",
        ),
        (
            "rlj3",
            1.0,
            "rfoot",
            |d, _| d[1] > 0.01,
            "+lj3 swings the leg forward",
        ),
        (
            "llj4",
            -1.0,
            "lfoot",
            |d, _| d[1] < -0.005,
            "-lj4 bends the knee (shank back)",
        ),
        (
            "rlj4",
            -1.0,
            "rfoot",
            |d, _| d[1] < -0.005,
            "-lj4 bends the knee (shank back)",
        ),
        (
            "llj5",
            1.0,
            "lfoot",
            |_, q| rotate(q, [0.0, 1.0, 0.0])[2] > 0.05,
            "+lj5 lifts the toes",
        ),
        (
            "rlj5",
            1.0,
            "rfoot",
            |_, q| rotate(q, [0.0, 1.0, 0.0])[2] > 0.05,
            "+lj5 lifts the toes",
        ),
        (
            "llj6",
            1.0,
            "lfoot",
            |_, q| rotate(q, [1.0, 0.0, 0.0])[2] < -0.05,
            "+lj6 lowers the foot's +x edge",
        ),
        (
            "rlj6",
            1.0,
            "rfoot",
            |_, q| rotate(q, [1.0, 0.0, 0.0])[2] < -0.05,
            "+lj6 lowers the foot's +x edge",
        ),
    ];
    for (name, sign, b, check, what) in cases {
        let (w, before, after) = move_joint(name, 0, sign);
        let i = body(&w, b);
        let d = [
            after[i].0[0] - before[i].0[0],
            after[i].0[1] - before[i].0[1],
            after[i].0[2] - before[i].0[2],
        ];
        assert!(
            check(d, after[i].1),
            "{what}: {name} moved {b} by {d:?}, axes {:?}",
            after[i].1
        );
    }
    for name in ["llj7", "rlj7"] {
        let (w, _, after) = move_joint(name, 4, 1.0);
        let i = body(&w, &format!("{}toe", &name[..1]));
        assert!(
            rotate(after[i].1, [0.0, 1.0, 0.0])[2] > 0.05,
            "+lj7 lifts the toe tip"
        );
    }
}

#[test]
fn sixty_seconds_of_random_commands_stay_finite_and_near() {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut w = world();
    w.reset(StartState::StandingZero, 0);
    let n = w.num_joints();
    let mut cmd = vec![0.0; n];
    for _ in 0..3000 {
        for c in cmd.iter_mut() {
            *c = rng.random_range(-7.0..7.0);
        }
        let p = w
            .step(&cmd)
            .expect("random commands must not break the physics");
        assert!(p.joint_deg.iter().all(|a| a.is_finite()));
    }
    for (name, pos, q) in w.link_poses() {
        assert!(pos.iter().chain(q.iter()).all(|v| v.is_finite()), "{name}");
        let r = (pos[0] * pos[0] + pos[1] * pos[1] + pos[2] * pos[2]).sqrt();
        assert!(r < 50.0, "{name} at {r} m");
    }
}

#[test]
fn a_diverged_world_reports_an_error_and_others_carry_on() {
    let mut bad = world();
    let mut good = world();
    let hold = vec![0.0; bad.num_joints()];
    bad.inject_nan_for_tests();
    let err = bad.step(&hold).unwrap_err();
    assert!(
        matches!(err, SimError::Diverged { .. } | SimError::Panic { .. }),
        "{err}"
    );
    assert!(bad.step(&hold).is_err(), "stays failed until reset");
    for _ in 0..10 {
        good.step(&hold).unwrap();
    }
    bad.reset(StartState::StandingZero, 0);
    bad.step(&hold).expect("a reset world runs again");
    assert!(matches!(
        bad.step(&hold[..3]),
        Err(SimError::CommandCount {
            expected: 22,
            got: 3
        })
    ));
}

#[test]
fn beam_places_the_robot_keeping_joint_angles() {
    let mut w = world();
    w.reset(StartState::StandingZeroWalk, 0);
    let before = w.true_joint_deg();
    w.beam(-3.0, 1.5, 90.0);
    let p = w.perception().clone();
    assert!((p.torso_pos_m[0] + 3.0).abs() < 1e-4 && (p.torso_pos_m[1] - 1.5).abs() < 1e-4);
    assert!((p.torso_yaw_deg - 90.0).abs() < 0.01, "{}", p.torso_yaw_deg);
    for (a, b) in before.iter().zip(w.true_joint_deg()) {
        assert!((a - b).abs() < 1e-3);
    }
    assert!(w.joint_velocities_rad_s().iter().all(|v| *v == 0.0));
    // SimSpark's own beam: torso at 0.4 m, upright.
    w.beam_simspark(1.0, 2.0, -45.0);
    let p = w.perception();
    assert!((p.torso_pos_m[2] - 0.4).abs() < 1e-4 && (p.torso_up_z - 1.0).abs() < 1e-4);
    assert!((p.torso_yaw_deg + 45.0).abs() < 0.01);
}

#[test]
fn beam_noise_stays_within_simsparks_bounds() {
    let cfg = WorldConfig {
        noise: Some(NoiseConfig::default()),
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    let mut spread = 0.0f64;
    for seed in 0..20 {
        w.reset(StartState::StandingZero, seed);
        w.beam(-2.0, 0.0, 0.0);
        let p = w.perception();
        assert!(
            (p.torso_pos_m[0] + 2.0).abs() <= 0.05 + 1e-4 && p.torso_pos_m[1].abs() <= 0.05 + 1e-4
        );
        assert!(p.torso_yaw_deg.abs() <= 10.0 + 0.5);
        spread = spread.max(p.torso_yaw_deg.abs());
    }
    assert!(spread > 3.0, "noise too small: {spread}");
}

#[test]
fn start_states_are_settled() {
    let mut w = world();
    w.reset(StartState::StandingZeroWalk, 0);
    let p = w.perception().clone();
    let j = |n: &str| p.joint_deg[joint_id(n).unwrap()];
    assert!(
        (j("llj3") - 28.44).abs() < 1.0
            && (j("rlj4") + 46.33).abs() < 1.0
            && (j("llj5") - 31.0).abs() < 1.0
    );
    assert!((j("raj1") + 90.0).abs() < 1.0);
    assert!(
        p.torso_pos_m[2] < 0.37 && p.torso_up_z > 0.9,
        "crouch at {} m",
        p.torso_pos_m[2]
    );
    w.reset(StartState::LyingBack, 0);
    let p = w.perception().clone();
    let fwd = rotate(p.torso_quat, [0.0, 1.0, 0.0]);
    assert!(
        p.torso_pos_m[2] < 0.1 && fwd[2] > 0.9,
        "on the back: z {} forward {fwd:?}",
        p.torso_pos_m[2]
    );
    w.reset(StartState::LyingFront, 0);
    let p = w.perception().clone();
    let fwd = rotate(p.torso_quat, [0.0, 1.0, 0.0]);
    assert!(
        p.torso_pos_m[2] < 0.1 && fwd[2] < -0.9,
        "on the front: z {} forward {fwd:?}",
        p.torso_pos_m[2]
    );
    // Settled: one second later nothing has moved much.
    let hold = vec![0.0; w.num_joints()];
    for _ in 0..50 {
        w.step(&hold).unwrap();
    }
    let q = w.perception();
    assert!((q.torso_pos_m[2] - p.torso_pos_m[2]).abs() < 0.01);
}
