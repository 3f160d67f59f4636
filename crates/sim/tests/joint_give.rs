//! ODE's joint give (`PhysicsSettings::ode_joint_erp`): a leg swung fast parts from its joint
//! angles outwards (the centripetal term ODE's maximal coordinates leave and its ERP corrects
//! a fraction of per step), by millimetres; nothing with the give off, nothing after a
//! placement.

use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};

/// A weightless robot whose left hip pitch swings at full speed for `steps`; returns the
/// world.
fn swing(physics: PhysicsSettings, steps: usize) -> World {
    let cfg = WorldConfig {
        physics,
        action_delay: false,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).expect("world");
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let n = w.num_joints();
    let hip = skillopt_sim::JOINT_NAMES_BY_ID
        .iter()
        .position(|j| *j == "llj3")
        .expect("llj3");
    let mut cmd = vec![0.0; n];
    cmd[hip] = -6.0;
    for _ in 0..steps {
        w.step(&cmd).expect("step");
    }
    w
}

#[test]
fn a_fast_swung_leg_parts_outwards_by_millimetres() {
    let foot = |w: &World| {
        let i = w.model().body_index("lfoot").expect("lfoot");
        let thigh = w.model().body_index("lthigh").expect("lthigh");
        let poses: Vec<[f64; 3]> = w.link_poses().map(|(_, p, _)| p).collect();
        (w.joint_give_of(0)[i], poses[i], poses[thigh])
    };
    let off = swing(PhysicsSettings::rapier(), 8);
    assert!(off.joint_give_of(0).iter().all(|g| *g == [0.0; 3]));
    let on = swing(
        PhysicsSettings {
            ode_joint_erp: 0.2,
            ..PhysicsSettings::rapier()
        },
        8,
    );
    let (give, foot_at, thigh_at) = foot(&on);
    let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let out = [
        foot_at[0] - thigh_at[0],
        foot_at[1] - thigh_at[1],
        foot_at[2] - thigh_at[2],
    ];
    let along = (give[0] * out[0] + give[1] * out[1] + give[2] * out[2]) / len(out);
    // The leg turns at ~6 rad/s; the foot's centripetal parting summed down the leg is about a
    // mm, pointing away from the hip (measured 1.2 mm after 8 steps, all but 0.1 mm of it
    // outwards).
    eprintln!("foot give {give:?}, {:.2} mm outwards", along * 1000.0);
    assert!(len(give) > 5e-4 && len(give) < 0.02, "give {give:?}");
    assert!(
        along > 0.5 * len(give),
        "give {give:?} not outwards along {out:?}"
    );
}

#[test]
fn a_placement_carries_no_give() {
    let mut w = swing(
        PhysicsSettings {
            ode_joint_erp: 0.2,
            ..PhysicsSettings::rapier()
        },
        8,
    );
    assert!(w.joint_give_of(0).iter().any(|g| *g != [0.0; 3]));
    let p = w.perception().clone();
    let q = p.torso_quat;
    let n = w.num_joints();
    w.set_state(&skillopt_sim::KinematicState {
        torso_pos_m: p.torso_pos_m,
        torso_quat_wxyz: [q[3], q[0], q[1], q[2]],
        torso_linvel_m_s: [0.0; 3],
        torso_angvel_rad_s: [0.0; 3],
        joint_rad: w.true_joint_deg().iter().map(|d| d.to_radians()).collect(),
        joint_rad_s: vec![0.0; n],
        motor_rad_s: vec![0.0; n],
    });
    assert!(w.joint_give_of(0).iter().all(|g| *g == [0.0; 3]));
}
