//! The parsers on messages captured from the real SimSpark 0.3.2 / rcssserver3d 0.7.3
//! (robot type 4, standing after a beam to (-5, 0); tests/data/README.md says how).

use skillopt_simspark::monitor::SceneTracker;
use skillopt_simspark::percept::Percept;

const PERCEPT: &str = include_str!("data/percept_t4.txt");
const FULL: &str = include_str!("data/monitor_full_t4.txt");
const DELTA: &str = include_str!("data/monitor_delta_t4.txt");

#[test]
fn type4_percept_has_24_joints_toes_vision_and_ground_truth() {
    let p = Percept::parse(PERCEPT).unwrap();
    assert_eq!(p.time_s, 5.46);
    assert_eq!(p.game_time_s, Some(0.0));
    assert_eq!(p.play_mode.as_deref(), Some("BeforeKickOff"));
    assert_eq!(p.accel_m_s2, Some([-0.0, 0.0, 9.81]));
    assert_eq!(p.gyro_deg_s, Some([0.0; 3]));
    assert_eq!(p.joint_deg.iter().filter(|a| a.is_some()).count(), 24);
    assert_eq!(p.joint_deg[0], Some(3.27), "hj1");
    assert_eq!(p.joint_deg[22], Some(0.0), "llj7 (toe)");
    // feet 16.52 N + toes 6.08 N each (../shared/simspark/README.md: 16.51 + 6.09)
    let f: Vec<f64> = p.foot.iter().map(|f| f.unwrap().force_n[2]).collect();
    assert_eq!(f, [16.52, 16.52, 6.08, 6.08]);
    assert_eq!(p.foot[0].unwrap().centre_m, [0.0, -0.02, -0.01]);
    assert_eq!(p.mypos_m, Some([-5.0, 0.0, 0.54]));
    assert_eq!(p.myorien_deg, Some(3.26));
}

#[test]
fn full_state_then_delta_give_the_torso_transform() {
    let mut tr = SceneTracker::new();
    let u = tr.handle(FULL).unwrap();
    assert!(u.full);
    let t = u
        .torso
        .expect("torso found by its mesh models/naobody4.obj");
    assert_eq!(t.pos_m, [-5.0, 3.47293e-11, 0.396076]);
    assert!(t.exact && (t.up_z - 1.0).abs() < 1e-6);
    // Facing +x: the torso's forward axis (y) is world +x, a -90 deg yaw.
    let q = t.quat_wxyz;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((q[0] - h).abs() < 1e-6 && (q[3] + h).abs() < 1e-6, "{q:?}");
    let ball = u.ball.expect("ball found by models/soccerball.obj");
    assert_eq!(
        ball.pos_m,
        [0.0, 0.0, 0.0417605],
        "the ball rests at the centre"
    );
    let head = u.head.expect("head found by models/naohead.obj");
    assert!((head.pos_m[2] - 0.551076).abs() < 1e-9, "{:?}", head.pos_m);
    // Two messages later (the robot lands after the beam): a delta carrying the torso.
    let d = tr.handle(DELTA).unwrap();
    assert!(!d.full);
    let t = d.torso.unwrap();
    assert_eq!(t.pos_m[2], 0.376473);
    assert!(t.exact);
}
