//! The T1 world's ball and free placement against figures measured on rcsssmj 0.2.1's own
//! model with MuJoCo 3.5.0 (`t1/ball.rs`): dropped from 1 m the centre comes back to 0.478 m;
//! rolled at 2 m/s it stops after 2.06 m; at rest its centre sits at 0.1097 m.

use skillopt_sim::t1::T1_BALL_RADIUS_M;
use skillopt_sim::{MotorCommand, T1Config, T1World};

fn world() -> T1World {
    let mut w = T1World::new(&T1Config::default()).unwrap();
    w.add_ball();
    // The robot out of the way (the ball's tests are about the ball).
    w.beam(-20.0, 10.0, 0.0);
    w
}

fn limp(w: &T1World) -> Vec<MotorCommand> {
    vec![MotorCommand::default(); w.num_joints()]
}

#[test]
fn ball_bounces_and_rolls_as_rcsssmjs() {
    let mut w = world();
    assert!(w.has_ball());
    let b = w.ball().unwrap();
    assert_eq!(b.pos_m, [0.0, 0.0, T1_BALL_RADIUS_M as f32 as f64]);
    let cmd = limp(&w);

    // Drop from 1 m: the first apex.
    w.place_ball([0.0, 0.0, 1.0], [0.0; 3]);
    let (mut prev_vz, mut apex) = (0.0, None);
    for _ in 0..100 {
        w.step(&cmd).unwrap();
        let b = w.ball().unwrap();
        if prev_vz > 0.0 && b.vel_m_s[2] <= 0.0 && apex.is_none() {
            apex = Some(b.pos_m[2]);
        }
        prev_vz = b.vel_m_s[2];
    }
    let apex = apex.expect("the ball bounced");
    assert!(
        (apex - 0.478).abs() < 0.06,
        "first apex {apex:.3} m, MuJoCo 0.478 m"
    );
    // At rest on the ground.
    for _ in 0..100 {
        w.step(&cmd).unwrap();
    }
    let z = w.ball().unwrap().pos_m[2];
    assert!((z - 0.1097).abs() < 0.003, "rest z {z:.4}");

    // Rolled at 2 m/s along +x: where it stops.
    w.place_ball([0.0, 0.0, 0.11], [2.0, 0.0, 0.0]);
    let mut x_at_1s = 0.0;
    for k in 0..250 {
        w.step(&cmd).unwrap();
        if k == 49 {
            x_at_1s = w.ball().unwrap().pos_m[0];
        }
    }
    let b = w.ball().unwrap();
    assert!(
        b.vel_m_s[0].abs() < 0.05,
        "still rolling after 5 s: {:?}",
        b.vel_m_s
    );
    assert!(
        (b.pos_m[0] - 2.06).abs() < 0.25,
        "stopped at {:.3} m, MuJoCo 2.06 m",
        b.pos_m[0]
    );
    eprintln!(
        "ball: first apex {apex:.3} m (MuJoCo 0.478), rest z {z:.4} m (0.1097), rolled from 2 m/s: \
         {x_at_1s:.3} m after 1 s (1.28), stopped at {:.3} m (2.06)",
        b.pos_m[0]
    );
    // MuJoCo: 1.28 m after 1 s.
    assert!((x_at_1s - 1.28).abs() < 0.15, "after 1 s {x_at_1s:.3} m");
    assert!(b.pos_m[1].abs() < 0.01, "{:?}", b.pos_m);
}

#[test]
fn the_sensed_ball_is_the_start_of_the_last_step_and_reset_keeps_a_ball() {
    let mut w = world();
    let cmd = limp(&w);
    w.place_ball([0.0, 0.0, 0.11], [2.0, 0.0, 0.0]);
    w.step(&cmd).unwrap();
    let now = w.ball().unwrap().pos_m[0];
    let sensed = w.ball_sensed_pos_m().unwrap()[0];
    // 5 ms at about 2 m/s behind.
    assert!(
        (now - sensed - 0.01).abs() < 0.003,
        "now {now}, sensed {sensed}"
    );
    w.reset();
    assert_eq!(
        w.ball().unwrap().pos_m,
        [0.0, 0.0, T1_BALL_RADIUS_M as f32 as f64]
    );
    assert_eq!(w.ball_sensed_pos_m().unwrap(), [0.0, 0.0, T1_BALL_RADIUS_M]);
    // A world without a ball has none and ignores placing one.
    let mut bare = T1World::new(&T1Config::default()).unwrap();
    bare.place_ball([1.0, 0.0, 0.11], [0.0; 3]);
    assert!(bare.ball().is_none() && !bare.has_ball());
}

#[test]
fn the_robot_kicks_the_ball_it_stands_before() {
    // A robot placed so its shin hits a ball rolling at it: the ball is deflected, so robot
    // and ball share one physics world.
    let mut w = T1World::new(&T1Config::default()).unwrap();
    w.add_ball();
    w.beam(0.0, 0.0, 0.0);
    w.place_ball([1.0, 0.1, 0.11], [-3.0, 0.0, 0.0]);
    let cmd = limp(&w);
    for _ in 0..25 {
        w.step(&cmd).unwrap();
    }
    let b = w.ball().unwrap();
    assert!(
        b.pos_m[0] > -0.3,
        "the ball rolled through the robot: {:?}",
        b.pos_m
    );
}

#[test]
fn place_lays_the_robot_down_at_any_pose() {
    let mut w = T1World::new(&T1Config::default()).unwrap();
    // On its back: pitched -90 deg about y (the torso's front up), 0.25 m up.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    w.place([-5.0, 0.0, 0.25], [h, 0.0, -h, 0.0]);
    let p = w.perception().clone();
    assert!(
        (p.torso_pos_m[2] - 0.25).abs() < 1e-6,
        "{:?}",
        p.torso_pos_m
    );
    assert!(p.torso_up_z.abs() < 1e-4, "up z {}", p.torso_up_z);
    assert!(p.joint_rad.iter().all(|q| q.abs() < 1e-6));
    let cmd = limp(&w);
    for _ in 0..50 {
        w.step(&cmd).unwrap();
    }
    let p = w.perception();
    // It falls onto its back and lies there: the real server's torso origin ends at 0.015 m
    // (rcssservermj_ball.json), the torso's front still up.
    assert!(p.torso_pos_m[2] < 0.12, "{:?}", p.torso_pos_m);
    assert!(p.torso_up_z.abs() < 0.3, "up z {}", p.torso_up_z);
    let front_up = {
        let [w_, x, y, z] = p.torso_quat_wxyz;
        // World z of the torso's x axis.
        2.0 * (x * z - w_ * y)
    };
    assert!(front_up > 0.9, "front z {front_up}");
    // A degenerate or non-finite pose changes nothing.
    let before = w.true_torso_pos_m();
    w.place([f64::NAN, 0.0, 0.3], [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(w.true_torso_pos_m(), before);
}
