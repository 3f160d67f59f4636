//! The Booster T1: the converted model against RCSSServerMJ's own facts
//! (tests/golden/rcssservermj/t1-facts.json, measured with MuJoCo), and the T1 world's
//! behaviour on RCSSServerMJ's rules.

use skillopt_sim::t1::{PREPARE_STAND, T1_BEAM_HEIGHT_M, T1Shape, prepare_stand_commands};
use skillopt_sim::{ModelError, MotorCommand, SimError, T1Config, T1MechState, T1Model, T1World};

const FACTS: &str = include_str!("../../../tests/golden/rcssservermj/t1-facts.json");

fn facts() -> serde_json::Value {
    serde_json::from_str(FACTS).expect("t1-facts.json")
}

fn model() -> T1Model {
    T1Model::builtin().expect("builtin T1")
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("number")
}

#[test]
fn total_mass_and_body_count_match_mujoco() {
    let m = model();
    let fx = facts();
    let mass = f(&fx["robot_xml"]["total_mass_kg"]);
    assert!((mass - 31.614357).abs() < 1e-6);
    assert!(
        (m.total_mass_kg() - mass).abs() < 1e-6,
        "{} kg vs MuJoCo's {mass} kg",
        m.total_mass_kg()
    );
    // nbody counts MuJoCo's world body.
    assert_eq!(
        m.bodies().len() as u64 + 1,
        fx["robot_xml"]["nbody_incl_world"].as_u64().unwrap()
    );
}

#[test]
fn the_23_hinges_match_mujocos_ranges_force_limits_and_dof_parameters() {
    let m = model();
    let fx = facts();
    let hinges: Vec<&serde_json::Value> = fx["joints"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|j| j["type"] == "hinge")
        .collect();
    assert_eq!(hinges.len(), 23);
    assert_eq!(m.joints().len(), 23);
    // Same order: MuJoCo's joint order is the server's effector order.
    for (j, h) in m.joints().iter().zip(&hinges) {
        assert_eq!(j.name, h["name"].as_str().unwrap());
        let r = h["range"].as_array().unwrap();
        assert_eq!(j.range_rad, [f(&r[0]), f(&r[1])], "{}", j.name);
        let fr = h["actfrcrange"].as_array().unwrap();
        assert_eq!(-j.force_limit_nm, f(&fr[0]), "{}", j.name);
        assert_eq!(j.force_limit_nm, f(&fr[1]), "{}", j.name);
        assert_eq!(j.armature_kg_m2, f(&h["armature"]), "{}", j.name);
        assert_eq!(j.damping_nm_s_rad, f(&h["damping"]), "{}", j.name);
        assert_eq!(j.frictionloss_nm, f(&h["frictionloss"]), "{}", j.name);
    }
    // The README's summary: 7 (head) to 60 (knee) N m.
    let lim = |n: &str| m.joints()[m.joint_index(n).unwrap()].force_limit_nm;
    assert_eq!(lim("he1"), 7.0);
    assert_eq!(lim("Left_Knee_Pitch"), 60.0);
    assert_eq!(lim("rlj4"), 60.0);
    // Effector and perceptor names as on the wire.
    let names: Vec<&str> = m.joints().iter().map(|j| j.effector.as_str()).collect();
    assert_eq!(&names[..3], ["he1", "he2", "lae1"]);
    assert_eq!(names[10], "te1");
    assert_eq!(names[22], "rle6");
    let sensors: Vec<String> = fx["sensors"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| {
            s.as_str()
                .and_then(|s| s.strip_prefix("q_"))
                .map(String::from)
        })
        .collect();
    let perceptors: Vec<String> = m.joints().iter().map(|j| j.perceptor.clone()).collect();
    assert_eq!(perceptors, sensors);
}

#[test]
fn the_12_collision_primitives_match_mujocos_geoms() {
    let m = model();
    let fx = facts();
    let geoms = fx["collision_geoms"].as_array().unwrap();
    assert_eq!(geoms.len(), 12);
    assert_eq!(m.colliders().len(), 12);
    for (c, g) in m.colliders().iter().zip(geoms) {
        assert_eq!(c.name, g["name"].as_str().unwrap());
        assert_eq!(
            m.bodies()[c.body].name,
            g["body"].as_str().unwrap(),
            "{}",
            c.name
        );
        let s: Vec<f64> = g["size"].as_array().unwrap().iter().map(f).collect();
        // facts.json rounds sizes to 4 decimals.
        let near = |a: f64, b: f64| (a - b).abs() < 5.1e-5;
        match (c.shape, g["type"].as_str().unwrap()) {
            (T1Shape::Box { half_extents_m: h }, "box") => {
                assert!((0..3).all(|k| near(h[k], s[k])), "{}", c.name)
            }
            (T1Shape::Sphere { radius_m }, "sphere") => assert!(near(radius_m, s[0])),
            (
                T1Shape::Capsule {
                    radius_m,
                    half_length_m,
                },
                "capsule",
            ) => assert!(
                near(radius_m, s[0]) && near(half_length_m, s[1]),
                "{}",
                c.name
            ),
            (shape, kind) => panic!("{}: {shape:?} vs MuJoCo's {kind}", c.name),
        }
        assert_eq!(c.friction[0], f(&g["friction"][0]));
    }
}

#[test]
fn at_the_zero_pose_the_soles_are_0_6734_m_below_the_torso_origin() {
    // robot.xml's body offsets down the left leg, typed from the file: waist 0.1155, hip roll
    // 0.02, hip yaw 0.081854, knee 0.134, ankle 0.28, foot 0.012, foot box centre 0.015 and
    // half height 0.015.
    let depth = 0.1155 + 0.02 + 0.081854 + 0.134 + 0.28 + 0.012 + 0.015 + 0.015;
    let h = model().standing_torso_height_m();
    assert!((h - depth).abs() < 1e-9, "{h} vs {depth}");
    // So the server's beam height 0.6735 leaves the soles 0.15 mm above the ground.
    assert!(T1_BEAM_HEIGHT_M - h > 0.0 && T1_BEAM_HEIGHT_M - h < 0.0002);
}

#[test]
fn inertias_are_positive_definite_and_consistent_with_their_principal_form() {
    for b in model().bodies() {
        let i = b.inertia_kg_m2;
        // Symmetric, trace = sum of the principal moments.
        assert!((i[1] - i[3]).abs() < 1e-12 && (i[2] - i[6]).abs() < 1e-12);
        let tr: f64 = b.inertia_principal_kg_m2.iter().sum();
        assert!((i[0] + i[4] + i[8] - tr).abs() < 1e-12, "{}", b.name);
        let p = b.inertia_principal_kg_m2;
        // Triangle inequality of a rigid body's principal moments.
        assert!(
            p[0] + p[1] >= p[2] - 1e-12 && p[1] + p[2] >= p[0] - 1e-12,
            "{}",
            b.name
        );
    }
}

#[test]
fn a_malformed_model_file_is_reported_with_its_line_and_column() {
    let err = T1Model::from_json_str("{\n \"bodies\": [\n  {\"name\": 3}\n ]\n}", "bad.json")
        .unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, ModelError::Parse { .. }), "{msg}");
    assert!(msg.starts_with("bad.json:3:"), "{msg}");
    // Well-formed, but a hinge on the root body.
    let text =
        include_str!("../../../robots/t1/t1.json").replacen("\"body\": 1,", "\"body\": 0,", 1);
    let msg = T1Model::from_json_str(&text, "t1.json")
        .unwrap_err()
        .to_string();
    assert!(msg.contains("joint `AAHead_yaw`"), "{msg}");
}

// ----- the world -----

fn world() -> T1World {
    T1World::new(&T1Config::default()).expect("T1 world")
}

fn hold(w: &mut T1World, cmds: &[MotorCommand], cycles: usize) -> Vec<f64> {
    (0..cycles)
        .map(|_| w.step(cmds).expect("step").torso_pos_m[2])
        .collect()
}

#[test]
fn reset_is_the_servers_beam_zero_joints_at_0_6735_m() {
    let w = world();
    let p = w.perception();
    assert!((p.torso_pos_m[2] - T1_BEAM_HEIGHT_M).abs() < 1e-6);
    assert!(p.joint_rad.iter().all(|q| q.abs() < 1e-6));
    assert!((p.torso_up_z - 1.0).abs() < 1e-6);
    // Every body frame where the model's forward kinematics puts it.
    let frames = w.model().body_frames(&[]);
    for ((name, pos, _), (fp, _)) in w.body_poses().zip(frames) {
        let d = (0..3)
            .map(|k| pos[k] - fp[k] - if k == 2 { T1_BEAM_HEIGHT_M } else { 0.0 })
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        assert!(d < 1e-5, "{name}: {d} m off");
    }
}

#[test]
fn the_prepare_stand_holds_the_trunk_at_0_664_m_for_10_s() {
    let mut w = world();
    let cmds = prepare_stand_commands();
    let z = hold(&mut w, &cmds, 500);
    // The server (t1-facts.json, torso_z_prepare_gains_stand_pose): 0.6638 m after 50, 250
    // and 1000 cycles, never below 0.6627.
    for (i, z) in z.iter().enumerate().skip(50) {
        assert!((z - 0.664).abs() <= 0.01, "cycle {i}: trunk at {z:.4} m");
    }
    let p = w.perception().clone();
    assert!(p.torso_up_z > 0.99, "up z {}", p.torso_up_z);
    // The server's trunk moves 10.5 mm back in the first second, then stays; here it moves
    // about 3 cm forward (the start transient lifts the feet briefly), then stays.
    let (x, y) = (p.torso_pos_m[0], p.torso_pos_m[1]);
    assert!(x.hypot(y) < 0.05, "drifted to ({x:.3}, {y:.3})");
    let before = p.torso_pos_m;
    hold(&mut w, &cmds, 100);
    let after = w.perception().torso_pos_m;
    let moved = (0..3)
        .map(|k| (after[k] - before[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(moved < 0.001, "still moving: {moved} m in 2 s");
    for (j, (q, _, _)) in PREPARE_STAND.iter().enumerate() {
        let err = (p.joint_rad[j] - q).abs().to_degrees();
        assert!(
            err < 3.0,
            "{}: {err:.2} deg off",
            w.model().joints()[j].effector
        );
    }
}

#[test]
fn with_kp_25_kd_0_6_everywhere_it_falls_within_250_cycles() {
    // The upstream example client's gains with its nominal pose, and with the zero pose: the
    // server drops the trunk to 0.015 m and 0.135 m by cycle 250 (t1-facts.json).
    let example = [
        0.0, 0.0, 0.0, -1.4, 0.0, -0.4, 0.0, 1.4, 0.0, 0.4, 0.0, -0.4, 0.0, 0.0, 0.8, -0.4, 0.0,
        -0.4, 0.0, 0.0, 0.8, -0.4, 0.0,
    ];
    for pose in [example.to_vec(), vec![0.0; 23]] {
        let mut w = world();
        let cmds: Vec<MotorCommand> = pose
            .iter()
            .map(|q| MotorCommand::pd(*q, 25.0, 0.6))
            .collect();
        let z = hold(&mut w, &cmds, 250);
        let last = *z.last().unwrap();
        assert!(last < 0.3, "trunk still at {last:.3} m after 250 cycles");
        assert!(w.perception().torso_up_z < 0.5);
    }
}

#[test]
fn limp_it_collapses() {
    let mut w = world();
    let z = hold(&mut w, &[MotorCommand::default(); 23], 150);
    assert!(*z.last().unwrap() < 0.3, "{:?}", z.last());
}

#[test]
fn pd_torques_are_clamped_to_the_force_limits() {
    let mut w = world();
    let mut cmds = prepare_stand_commands();
    for (j, c) in cmds.iter_mut().enumerate() {
        // Far targets and huge gains: every joint saturates.
        let r = w.model().joints()[j].range_rad;
        c.q_rad = if j % 2 == 0 { r[1] } else { r[0] };
        c.kp = 1e4;
    }
    let n = w.num_joints();
    for _ in 0..10 {
        w.step(&cmds).unwrap();
        for j in 0..n {
            let lim = w.model().joints()[j].force_limit_nm;
            let t = w.joint_torques_nm()[j];
            assert!(t.abs() <= lim + 1e-9, "joint {j}: {t} N m > {lim}");
        }
    }
    let saturated = (0..n)
        .filter(|&j| {
            (w.joint_torques_nm()[j].abs() - w.model().joints()[j].force_limit_nm).abs() < 1e-9
        })
        .count();
    assert!(saturated >= n / 2, "only {saturated} joints at their limit");
}

/// Index of the effector `name`.
fn idx(w: &T1World, name: &str) -> usize {
    w.model().joint_index(name).unwrap()
}

#[test]
fn a_positive_head_yaw_turns_the_head_left() {
    let mut w = world();
    let mut cmds = prepare_stand_commands();
    let he1 = idx(&w, "he1");
    cmds[he1] = MotorCommand::pd(0.5, 20.0, 0.5);
    hold(&mut w, &cmds, 50);
    let q = w.perception().joint_rad[he1];
    assert!((q - 0.5).abs() < 0.03, "head yaw {q}");
    // H1's x axis (forward) now points to the robot's left (+y).
    let (_, _, hq) = w.body_poses().find(|(n, _, _)| *n == "H1").unwrap();
    let [qw, qx, qy, qz] = hq;
    let fwd_y = 2.0 * (qx * qy + qw * qz);
    assert!(fwd_y > 0.4, "head forward axis y {fwd_y}");
}

#[test]
fn a_command_acts_one_cycle_late_by_default_and_at_once_without_the_delay() {
    for delay in [true, false] {
        let mut w = T1World::new(&T1Config {
            action_delay: delay,
            ..T1Config::default()
        })
        .unwrap();
        let mut cmds = prepare_stand_commands();
        hold(&mut w, &cmds, 30);
        let he1 = idx(&w, "he1");
        let before = w.perception().joint_rad[he1];
        cmds[he1] = MotorCommand::pd(0.7, 5.0, 0.1);
        let first = w.step(&cmds).unwrap().joint_rad[he1];
        let second = w.step(&cmds).unwrap().joint_rad[he1];
        let moved = |q: f64| (q - before).abs() > 1e-3;
        if delay {
            assert!(
                !moved(first),
                "delayed command acted at once: {before} -> {first}"
            );
            assert!(moved(second), "delayed command never acted: {second}");
        } else {
            assert!(
                moved(first),
                "undelayed command did not act: {before} -> {first}"
            );
        }
    }
}

#[test]
fn the_same_commands_give_the_same_bits_and_a_restored_state_continues_bit_for_bit() {
    let cmds = prepare_stand_commands();
    let mut a = world();
    let mut b = world();
    hold(&mut a, &cmds, 40);
    hold(&mut b, &cmds, 40);
    assert_eq!(a.state_hash(), b.state_hash());
    let saved = a.save_state();
    hold(&mut a, &cmds, 20);
    let h = a.state_hash();
    b.reset();
    b.restore_state(&saved);
    hold(&mut b, &cmds, 20);
    assert_eq!(b.state_hash(), h);
    a.reset();
    let fresh = world();
    assert_eq!(a.state_hash(), fresh.state_hash());
}

#[test]
fn a_wrong_command_count_is_an_error() {
    let mut w = world();
    match w.step(&[MotorCommand::default(); 22]) {
        Err(SimError::CommandCount { expected, got }) => assert_eq!((expected, got), (23, 22)),
        other => panic!("{:?}", other.map(|p| p.time_s)),
    }
}

#[test]
fn standing_the_perceptors_read_gravity_and_no_rotation() {
    let mut w = world();
    hold(&mut w, &prepare_stand_commands(), 150);
    let p = w.perception();
    assert!(
        (p.accel_m_s2[2] - 9.81).abs() < 0.3,
        "acc {:?}",
        p.accel_m_s2
    );
    assert!(
        p.gyro_rad_s.iter().all(|g| g.abs() < 0.05),
        "gyro {:?}",
        p.gyro_rad_s
    );
    assert!(p.joint_vel_rad_s.iter().all(|v| v.abs() < 0.05));
    // Perceived 5 ms before the cycle's end, like the server.
    assert!((p.time_s - 150.0 * 0.02).abs() < 1e-9);
}

/// agent.py's squat (knee 0.6 + 0.4 sin(pi t), hip and ankle pitch -knee/2, prepare gains).
fn squat(cycle: usize, w: &T1World) -> Vec<MotorCommand> {
    let k = 0.6 + 0.4 * (std::f64::consts::PI * cycle as f64 * 0.02).sin();
    let mut c = prepare_stand_commands();
    for side in ["l", "r"] {
        let j = |n: &str| w.model().joint_index(&format!("{side}le{n}")).unwrap();
        c[j("1")].q_rad = -k / 2.0;
        c[j("4")].q_rad = k;
        c[j("5")].q_rad = -k / 2.0;
    }
    c
}

#[test]
fn the_squat_follows_rcssservermjs_in_process_trace() {
    // tests/golden/rcssservermj/squat_inproc.csv (README there): rcsssmj stepped in-process,
    // a command acts in the next cycle's steps, so no action delay here.
    let csv = include_str!("../../../tests/golden/rcssservermj/squat_inproc.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let q0 = header.iter().position(|h| *h == "q_hj1").unwrap();
    assert_eq!(header.len(), q0 + 23);
    let mut w = T1World::new(&T1Config {
        action_delay: false,
        ..T1Config::default()
    })
    .unwrap();
    let (mut se_z, mut se_q, mut n) = (0.0, 0.0, 0usize);
    let mut cmds = squat(0, &w);
    for (i, line) in lines.enumerate() {
        let v: Vec<f64> = line
            .split(',')
            .map(|s| s.parse().unwrap_or(f64::NAN))
            .collect();
        let p = w.step(&cmds).unwrap();
        se_z += (p.torso_pos_m[2] - v[4]).powi(2);
        se_q += (0..23)
            .map(|j| (p.joint_rad[j] - v[q0 + j]).to_degrees().powi(2))
            .sum::<f64>()
            / 23.0;
        n += 1;
        cmds = squat(i + 1, &w);
    }
    assert_eq!(n, 500);
    let rms_z = (se_z / n as f64).sqrt();
    let rms_q = (se_q / n as f64).sqrt();
    // Same outcome: upright at the end, as the reference.
    assert!(w.perception().torso_up_z > 0.95);
    assert!(rms_z <= 0.02, "trunk height RMS {rms_z:.4} m");
    assert!(rms_q <= 2.0, "joint RMS {rms_q:.3} deg");
}

#[test]
fn beam_zeroes_the_joints_and_stands_the_torso_at_0_6735_m_with_the_heading() {
    let mut w = world();
    let z = hold(&mut w, &prepare_stand_commands(), 60);
    assert!(z.last().unwrap() < &0.67);
    w.beam(1.0, -2.0, 90.0);
    let p = w.perception();
    assert!((p.torso_pos_m[0] - 1.0).abs() < 1e-6 && (p.torso_pos_m[1] + 2.0).abs() < 1e-6);
    assert!((p.torso_pos_m[2] - T1_BEAM_HEIGHT_M).abs() < 1e-6);
    assert!(
        p.joint_rad.iter().all(|q| q.abs() < 1e-6),
        "{:?}",
        p.joint_rad
    );
    assert!(p.joint_vel_rad_s.iter().all(|v| v.abs() < 1e-9));
    // Facing +y: the torso's x axis is the world's y (q = rotation of 90 deg about z).
    let [qw, _, _, qz] = p.torso_quat_wxyz;
    assert!((qw - 0.5f64.sqrt()).abs() < 1e-5 && (qz - 0.5f64.sqrt()).abs() < 1e-5);
    // And it stands up again from there.
    hold(&mut w, &prepare_stand_commands(), 100);
    let p = w.perception();
    assert!((p.torso_pos_m[2] - 0.664).abs() < 0.01 && p.torso_up_z > 0.99);
}

#[test]
fn head_yaw_step_response_matches_the_servers() {
    // `agent.py delay` on rcssservermj (default loop): prepare stand for 50 cycles, then he1's
    // target 40 deg (kp 5, kd 0.1) in the reply to perception 50; perceptions 51-55 read
    // 0.0, 2.33, 9.89, 20.59, 32.27 deg (the wire carries 2 decimals). This checks the action
    // delay, the PD law with armature, damping and friction loss, and the 5 ms old perception.
    let mut w = world();
    let mut cmds = prepare_stand_commands();
    for _ in 0..50 {
        w.step(&cmds).unwrap();
    }
    let he1 = idx(&w, "he1");
    cmds[he1].q_rad = 40f64.to_radians();
    let server = [0.0, 2.33, 9.89, 20.59, 32.27];
    let mut got = Vec::new();
    for _ in 0..5 {
        got.push(w.step(&cmds).unwrap().joint_rad[he1].to_degrees());
    }
    for (g, s) in got.iter().zip(server) {
        assert!((g - s).abs() < 0.05, "{got:?} vs the server's {server:?}");
    }
}

/// Centre of mass of the whole robot (world) and its total mass.
fn system_com(w: &T1World) -> [f64; 3] {
    let m = w.model();
    let mut c = [0.0; 3];
    for ((_, p, q), b) in w.body_poses().zip(m.bodies()) {
        // q rotates the body frame into the world.
        let [qw, qx, qy, qz] = q;
        let v = b.com_m;
        let t = [
            2.0 * (qy * v[2] - qz * v[1]),
            2.0 * (qz * v[0] - qx * v[2]),
            2.0 * (qx * v[1] - qy * v[0]),
        ];
        let r = [
            v[0] + qw * t[0] + (qy * t[2] - qz * t[1]),
            v[1] + qw * t[1] + (qz * t[0] - qx * t[2]),
            v[2] + qw * t[2] + (qx * t[1] - qy * t[0]),
        ];
        for k in 0..3 {
            c[k] += b.mass_kg * (p[k] + r[k]);
        }
    }
    c.map(|x| x / m.total_mass_kg())
}

fn mech_state_at(w: &T1World, z: f64, angvel: [f64; 3], linvel: [f64; 3]) -> T1MechState {
    let n = w.num_joints();
    T1MechState {
        torso_pos_m: [0.0, 0.0, z],
        torso_quat_wxyz: [1.0, 0.0, 0.0, 0.0],
        torso_linvel_m_s: linvel,
        torso_angvel_rad_s: angvel,
        joint_rad: vec![0.0; n],
        joint_vel_rad_s: vec![0.0; n],
    }
}

#[test]
fn set_mech_state_puts_the_robot_in_the_given_state_and_reads_it_back() {
    let mut w = world();
    let n = w.num_joints();
    let knee = idx(&w, "lle4");
    let mut s = mech_state_at(&w, 1.5, [0.3, -1.2, 0.4], [0.5, -0.2, 1.0]);
    s.torso_quat_wxyz = [0.9, 0.1, -0.3, 0.2];
    s.joint_rad[knee] = 1.1;
    s.joint_vel_rad_s[knee] = -2.0;
    // 0.19 rad beyond the range: kept with MuJoCo's soft limits (the default; MuJoCo has
    // such states), clamped to -3.31 with rapier's hard ones (below).
    s.joint_rad[idx(&w, "lae1")] = -3.5;
    w.set_mech_state(&s).unwrap();
    let r = w.mech_state();
    let qn = (0.81f64 + 0.01 + 0.09 + 0.04).sqrt();
    for k in 0..4 {
        assert!((r.torso_quat_wxyz[k] - s.torso_quat_wxyz[k] / qn).abs() < 1e-6);
    }
    for k in 0..3 {
        assert!((r.torso_pos_m[k] - s.torso_pos_m[k]).abs() < 1e-6);
        assert!(
            (r.torso_linvel_m_s[k] - s.torso_linvel_m_s[k]).abs() < 1e-5,
            "{r:?}"
        );
        assert!((r.torso_angvel_rad_s[k] - s.torso_angvel_rad_s[k]).abs() < 1e-6);
    }
    assert!((r.joint_rad[knee] - 1.1).abs() < 1e-6);
    assert!((r.joint_vel_rad_s[knee] + 2.0).abs() < 1e-6);
    assert!((r.joint_rad[idx(&w, "lae1")] + 3.5).abs() < 1e-6);
    assert_eq!(r.joint_rad.len(), n);
    let mut hard = T1Config::default();
    hard.physics.soft_limits = false;
    let mut wh = T1World::new(&hard).unwrap();
    wh.set_mech_state(&s).unwrap();
    assert!((wh.mech_state().joint_rad[idx(&w, "lae1")] + 3.31).abs() < 1e-6);
    // Wrong lengths and non-finite values are refused.
    let mut bad = s.clone();
    bad.joint_rad.pop();
    assert!(w.set_mech_state(&bad).is_err());
    let mut bad = s.clone();
    bad.torso_linvel_m_s[1] = f64::NAN;
    assert!(w.set_mech_state(&bad).is_err());
}

/// In free flight the centre of mass of the whole robot moves on a parabola whatever the
/// robot spins: its horizontal velocity stays what it was (no contact, no external force but
/// gravity). A tumbling torso whose centre of mass is off its frame origin (the T1's is 12 cm
/// off) shows whether the free root is integrated consistently with its dynamics.
#[test]
fn in_free_flight_a_tumbling_robots_centre_of_mass_keeps_its_horizontal_velocity() {
    let mut w = world();
    let limp = vec![MotorCommand::default(); w.num_joints()];
    let s = mech_state_at(&w, 5.0, [0.0, 4.0, 0.0], [0.0; 3]);
    w.set_mech_state(&s).unwrap();
    let mut prev = system_com(&w);
    let mut worst: f64 = 0.0;
    let mut v0 = None;
    for _ in 0..25 {
        w.step(&limp).unwrap();
        let c = system_com(&w);
        let vx = (c[0] - prev[0]) / 0.02;
        let v0 = *v0.get_or_insert(vx);
        worst = worst.max((vx - v0).abs());
        prev = c;
    }
    assert!(
        worst < 0.02,
        "the centre of mass's horizontal velocity changed by {worst:.3} m/s in free flight"
    );
}

#[test]
fn the_soft_normal_contact_has_mujocos_impedance_and_reference_gains() {
    use rapier3d::prelude::SoftNormalContact;
    // MuJoCo's default solimp 0.9 0.95 0.001 0.5 2: d_min at contact, d_max from the width on,
    // the mean at the midpoint (power sigmoid), symmetric in the sign of the separation.
    let s = SoftNormalContact::default();
    assert!((s.impedance(0.0) - 0.9).abs() < 1e-6);
    assert!((s.impedance(-0.002) - 0.95).abs() < 1e-6);
    assert!((s.impedance(-0.0005) - 0.925).abs() < 1e-6);
    assert!((s.impedance(-0.00025) - (0.9 + 0.05 * 0.125)).abs() < 1e-6);
    assert!((s.impedance(0.0005) - s.impedance(-0.0005)).abs() < 1e-7);
    // The T1's feet (0.015 1 0.015): d_max clamped to MuJoCo's 0.9999.
    let feet = SoftNormalContact {
        solimp: [0.015, 1.0, 0.015, 0.5, 2.0],
        ..s
    };
    assert!((feet.impedance(-0.1) - 0.9999).abs() < 1e-6);
    assert!((feet.impedance(-0.0075) - 0.5 * (0.015 + 0.9999)).abs() < 1e-5);
    // solref 0.02 1 at 5 ms steps: k = 1 / (d_max² τ² ζ²), b = 2 / (d_max τ); refsafe makes
    // τ at least two steps.
    let (k, b) = s.stiffness_damping(0.005);
    assert!(
        (k - 1.0 / (0.95f32 * 0.95 * 0.0004)).abs() / k < 1e-5,
        "k {k}"
    );
    assert!((b - 2.0 / (0.95f32 * 0.02)).abs() / b < 1e-5, "b {b}");
    let (k2, _) = s.stiffness_damping(0.02);
    assert!((k2 - 1.0 / (0.95f32 * 0.95 * 0.04 * 0.04)).abs() / k2 < 1e-5);
    // Two colliders: the mean; one alone: its own.
    let m = SoftNormalContact::combine(Some(s), Some(feet)).unwrap();
    assert!((m.solimp[0] - 0.4575).abs() < 1e-6 && (m.solimp[2] - 0.008).abs() < 1e-6);
    assert_eq!(SoftNormalContact::combine(None, Some(feet)), Some(feet));
    assert_eq!(SoftNormalContact::combine(None, None), None);
    // Patch 25's pyramidal friction: a soft collider against the floor (no soft parameters)
    // keeps its own; two soft colliders (robot against robot) never have it (the pyramid
    // jammed two overlapping T1s, `t1_team.rs`), even when both ask for it.
    let pyr = SoftNormalContact {
        pyramidal_friction: true,
        ..s
    };
    assert!(
        SoftNormalContact::combine(Some(pyr), None)
            .unwrap()
            .pyramidal_friction
    );
    assert!(
        !SoftNormalContact::combine(Some(pyr), Some(pyr))
            .unwrap()
            .pyramidal_friction
    );
    assert!(
        !SoftNormalContact::combine(Some(pyr), Some(feet))
            .unwrap()
            .pyramidal_friction
    );
    assert!(
        SoftNormalContact::combine(None, Some(pyr))
            .unwrap()
            .pyramidal_friction
    );
}

/// Standing in the prepare stand for 5 s with `contact_diag_approx` as given: every sole
/// point's (depth m, normal force N, the law's force N) and the robot's weight, N.
fn sole_points_at_rest(diag_approx: bool) -> (Vec<(f64, f64, f64)>, f64) {
    let mut cfg = T1Config::default();
    cfg.physics.contact_diag_approx = diag_approx;
    let mut w = T1World::new(&cfg).expect("T1 world");
    hold(&mut w, &prepare_stand_commands(), 250);
    let s = w.mech_state();
    let v = s.torso_linvel_m_s.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!(v < 1e-3, "not at rest: {v} m/s");
    let m = w.model().clone();
    let dt = skillopt_sim::t1::T1_CYCLE_S / w.config().physics.substeps as f64;
    let mut points = Vec::new();
    for (a, b, r, n) in w.contact_points() {
        // Points not penetrating carry nothing here (e.g. the right hand 12 mm from the hip
        // roll link, inside the prediction distance); every penetrating one is a sole's.
        if r >= 0.0 {
            assert!(n.abs() < 1e-9, "{a} against {b} at {r} m: {n} N");
            continue;
        }
        let (foot, other) = if b == "ground" { (a, b) } else { (b, a) };
        assert_eq!(other, "ground", "{foot} against {other}");
        let body = m.body_index(&foot).expect("a body");
        let c = m
            .colliders()
            .iter()
            .find(|c| c.body == body)
            .expect("its collider");
        let soft = rapier3d::prelude::SoftNormalContact {
            timeconst: c.solref[0] as f32,
            dampratio: c.solref[1] as f32,
            solimp: c.solimp.map(|x| x as f32),
            ..Default::default()
        };
        let d = soft.impedance(r as f32) as f64;
        let k = soft.stiffness_damping(dt as f32).0 as f64;
        let mu = c.friction[0];
        // MuJoCo's pyramid at rest: each of the 4 edges has `0 = a_ref - R f_e`, `a_ref = -k d
        // r`, so the point's normal force `Σ f_e = -4 k d r / R` with mj_diagApprox's `R = 2 μ²
        // (1 - d) / d · (1 + μ²) tran`, `tran` = the foot's `body_invweight0` (the floor's 0).
        let tran = m.bodies()[body].body_invweight0[0];
        let r_reg = 2.0 * mu * mu * (1.0 - d) / d * (1.0 + mu * mu) * tran;
        points.push((r, n, -4.0 * k * d * r / r_reg));
    }
    (
        points,
        m.total_mass_kg() * skillopt_sim::t1::T1_GRAVITY_M_S2,
    )
}

#[test]
fn at_rest_each_sole_point_carries_the_force_of_mujocos_diag_approx_regularisation() {
    // With `T1Physics::contact_diag_approx` (rapier patch 30) every penetrating sole point's
    // normal force is the closed form of MuJoCo's soft pyramid with `R` from the foot's
    // `body_invweight0`; the points carry the robot's weight.
    let (points, weight) = sole_points_at_rest(true);
    assert!(points.len() >= 4, "{points:?}");
    for &(r, n, law) in &points {
        assert!(
            (n - law).abs() <= 0.03 * law,
            "depth {r} m: {n} N, law {law} N"
        );
    }
    let total: f64 = points.iter().map(|p| p.1).sum();
    assert!(
        (total - weight).abs() < 0.03 * weight,
        "{total} N of {weight} N"
    );
    // Off (the points' exact `A_n` in place of `tran`, patch 25) the same law does not hold:
    // the law's force is several times the point's.
    let (points, _) = sole_points_at_rest(false);
    let worst = points
        .iter()
        .map(|&(_, n, law)| (n - law).abs() / law)
        .fold(0.0, f64::max);
    assert!(worst > 0.3, "{points:?}");
}

fn soft_or_rigid(soft: bool) -> T1World {
    let mut cfg = T1Config::default();
    cfg.physics.soft_normal = soft;
    T1World::new(&cfg).expect("T1 world")
}

#[test]
fn with_the_soft_normal_contact_the_soles_sink_to_the_servers_stand_height() {
    // The server holds the prepare stand's trunk at 0.6638 m (t1-facts.json); MuJoCo's soft
    // feet (solimp 0.015 1 0.015) sink several mm, rapier's rigid rows barely.
    let cmds = prepare_stand_commands();
    let z_soft = *hold(&mut soft_or_rigid(true), &cmds, 250).last().unwrap();
    let z_rigid = *hold(&mut soft_or_rigid(false), &cmds, 250).last().unwrap();
    assert!(
        (z_soft - 0.6638).abs() < 0.003,
        "soft: trunk at {z_soft:.4} m"
    );
    assert!(
        z_rigid - z_soft > 0.003,
        "rigid {z_rigid:.4} m, soft {z_soft:.4} m"
    );
}

#[test]
fn dropped_on_its_back_the_soft_contact_takes_the_landing_over_cycles_and_rigid_in_one_step() {
    // Lying on the back (torso turned -90 deg about y: its front up), 0.3 m above the ground,
    // at rest, limp joints; it lands at about 2.4 m/s. MuJoCo (scripts/t1_drop.py, the same
    // drop from fall_back's lying pose): the torso rebounds at 0.18 and 0.12 m/s in the two
    // cycles after the landing's (soft here: 0.19, 0.13); rapier's rigid rows stop it dead.
    let run = |soft: bool| {
        let mut w = soft_or_rigid(soft);
        let c = std::f64::consts::FRAC_1_SQRT_2;
        let mut s = mech_state_at(&w, 0.315, [0.0; 3], [0.0; 3]);
        s.torso_quat_wxyz = [c, 0.0, -c, 0.0];
        w.set_mech_state(&s).expect("set state");
        let limp = vec![MotorCommand::pd(0.0, 0.0, 0.5); w.num_joints()];
        let mut vz = vec![0.0];
        for _ in 0..40 {
            w.step(&limp).expect("step");
            vz.push(w.mech_state().torso_linvel_m_s[2]);
        }
        let landing = (1..vz.len())
            .max_by(|&a, &b| {
                let da = (vz[a] - vz[a - 1]).abs();
                da.partial_cmp(&(vz[b] - vz[b - 1]).abs()).unwrap()
            })
            .unwrap();
        (
            vz[landing - 1],
            vz[landing + 1].abs().max(vz[landing + 2].abs()),
        )
    };
    let (before_soft, after_soft) = run(true);
    let (before_rigid, after_rigid) = run(false);
    assert!(
        before_soft < -2.0 && before_rigid < -2.0,
        "{before_soft} {before_rigid}"
    );
    assert!(
        after_rigid < 0.05,
        "rigid: {after_rigid} m/s after the landing"
    );
    assert!(
        after_soft > 0.08,
        "soft: {after_soft} m/s after the landing"
    );
}

/// The T1 lying on its back on the ground, settled (limp, 1.5 s), then pushed to slide at
/// `v0` m/s along x; the torso's x velocity after `cycles` more cycles and the centre of
/// mass's height drop over them.
fn slide_on_the_back(soft_friction: bool, v0: f64, cycles: usize) -> f64 {
    let mut cfg = T1Config::default();
    cfg.physics.soft_friction = soft_friction;
    let mut w = T1World::new(&cfg).expect("T1 world");
    let c = std::f64::consts::FRAC_1_SQRT_2;
    let mut s = mech_state_at(&w, 0.12, [0.0; 3], [0.0; 3]);
    s.torso_quat_wxyz = [c, 0.0, -c, 0.0];
    w.set_mech_state(&s).expect("set state");
    let limp = vec![MotorCommand::pd(0.0, 0.0, 0.5); w.num_joints()];
    for _ in 0..75 {
        w.step(&limp).expect("step");
    }
    let mut s = w.mech_state();
    assert!(s.torso_linvel_m_s[0].abs() < 0.05, "not settled: {s:?}");
    s.torso_linvel_m_s[0] += v0;
    w.set_mech_state(&s).expect("set state");
    for _ in 0..cycles {
        w.step(&limp).expect("step");
    }
    w.mech_state().torso_linvel_m_s[0]
}

#[test]
fn sliding_on_its_back_the_soft_pyramidal_friction_brakes_within_the_coulomb_cap() {
    // Friction coefficient 1 (the robot's geoms and the ground): sliding, the friction force is
    // at most mu N = m g, so in 0.1 s (5 cycles) the robot loses at most g t = 0.98 m/s; the
    // pyramid's cap (normal force the sum of its edges, friction mu (f+ - f-)) keeps it there,
    // and the soft rows still brake it (MuJoCo's soft friction is not frictionless).
    let v0 = 3.0;
    for soft in [true, false] {
        let v = slide_on_the_back(soft, v0, 5);
        let lost = v0 - v;
        assert!(
            lost > 0.3 && lost < 0.98 * 1.15,
            "soft friction {soft}: {v0} m/s -> {v:.3} m/s in 0.1 s"
        );
    }
}

/// The left ankle pitch of a freely falling T1 (free fall: no internal forces but the
/// joints', as MuJoCo's run without a floor) driven with -20 N m into its low stop for 30 cycles,
/// then released for 5; the ankle's angle past the stop (rad) at the end of each cycle.
fn ankle_into_its_stop(soft_limits: bool) -> Vec<f64> {
    let mut cfg = T1Config {
        action_delay: false,
        ..T1Config::default()
    };
    cfg.physics.soft_limits = soft_limits;
    let mut w = T1World::new(&cfg).expect("T1 world");
    let s = mech_state_at(&w, 20.0, [0.0; 3], [0.0; 3]);
    w.set_mech_state(&s).unwrap();
    let ankle = idx(&w, "lle5");
    let lo = w.model().joints()[ankle].range_rad[0];
    let mut cmds = vec![MotorCommand::default(); w.num_joints()];
    (0..35)
        .map(|cycle| {
            cmds[ankle].tau_nm = if cycle < 30 { -20.0 } else { 0.0 };
            w.step(&cmds).unwrap();
            w.mech_state().joint_rad[ankle] - lo
        })
        .collect()
}

/// MuJoCo's soft joint limit (`T1Physics::soft_limits`, rapier patch 28): a joint held against
/// its stop rests past it by `R f / (k d)` and the limit pushes it back at its reference
/// acceleration once released. The figures are MuJoCo's (rcsssmj 0.2.1's robot.xml, mujoco
/// 3.5.0 in-process, the server's options, the same run: `python3 scripts/t1_limit_probe.py`):
/// the ankle hits the stop at about 32 rad/s and overshoots to -0.364106 rad past it in the
/// next cycle; at rest after 30 cycles -0.032315 rad (the closed form with `dof_invweight0`
/// 80.785, `d` 0.95, `k` 2770: -0.032314); released -0.021214 after one cycle, -0.011011 after
/// two, -0.004110 after three. rapier's hard limit stops it at the stop (within 5 mrad).
#[test]
fn driven_past_its_stop_the_ankle_gives_mujocos_soft_limit_and_comes_back_at_its_rate() {
    let soft = ankle_into_its_stop(true);
    let hard = ankle_into_its_stop(false);
    assert!(
        (soft[1] - -0.364106).abs() < 0.01,
        "the overshoot: {:.6} rad past the stop (MuJoCo -0.364106)",
        soft[1]
    );
    let rest = soft[29];
    assert!(
        (rest - -0.032315).abs() < 0.05 * 0.032315,
        "at rest {rest:.6} rad past the stop (MuJoCo -0.032315)"
    );
    for (k, mj) in [(30, -0.021214), (31, -0.011011), (32, -0.004110)] {
        assert!(
            (soft[k] - mj).abs() < 0.002,
            "released, cycle {}: {:.6} rad past the stop (MuJoCo {mj})",
            k - 29,
            soft[k]
        );
    }
    assert!(
        hard[1].abs() < 0.005 && hard[29].abs() < 0.005,
        "rapier's hard limit: {:.6} rad past the stop after the impact, {:.6} at rest",
        hard[1],
        hard[29]
    );
}
