//! SimSpark's per-body drag (`PhysicsSettings::body_drag`, rcssserver3d's DragController):
//! every body is braked by its own velocity, so a weightless robot gliding as one loses
//! `h c N / M` of its speed per step (N bodies of total mass M), and nothing without it.

use skillopt_sim::{KinematicState, PhysicsSettings, StartState, World, WorldConfig};

/// Torso speed along x after one step of a weightless robot gliding at `v` m/s, joints still.
fn glide(physics: PhysicsSettings, v: f64) -> (f64, usize, f64) {
    let cfg = WorldConfig {
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).expect("world");
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.5);
    let n = w.num_joints();
    let p = w.perception().clone();
    let q = p.torso_quat; // x, y, z, w
    w.set_state(&KinematicState {
        torso_pos_m: p.torso_pos_m,
        torso_quat_wxyz: [q[3], q[0], q[1], q[2]],
        torso_linvel_m_s: [v, 0.0, 0.0],
        torso_angvel_rad_s: [0.0; 3],
        joint_rad: w.true_joint_deg().iter().map(|d| d.to_radians()).collect(),
        joint_rad_s: vec![0.0; n],
        motor_rad_s: vec![0.0; n],
    });
    let x0 = w.perception().torso_pos_m[0];
    w.step(&vec![0.0; n]).expect("step");
    let x1 = w.perception().torso_pos_m[0];
    let bodies = w.model().bodies().len();
    let mass: f64 = w.model().bodies().iter().map(|b| b.mass_kg).sum();
    ((x1 - x0) / skillopt_sim::CYCLE_S, bodies, mass)
}

#[test]
fn drag_brakes_every_body_by_its_own_velocity() {
    let v = 0.5;
    let undamped = PhysicsSettings {
        root_damping: 0.0,
        joint_damping: 0.0,
        ..PhysicsSettings::rapier()
    };
    let (free, _, _) = glide(undamped, v);
    assert!((free - v).abs() < 2e-5, "no drag: {free} m/s");
    let (dragged, bodies, mass) = glide(undamped.with_simspark_drag(), v);
    // Semi-implicit Euler: the step's velocity already carries the step's drag.
    let expected = v * (1.0 - skillopt_sim::CYCLE_S * 0.01 * bodies as f64 / mass);
    let lost = v - dragged;
    let want = v - expected;
    assert!(
        (lost - want).abs() < 0.1 * want,
        "{bodies} bodies, {mass:.3} kg: lost {lost:.6} m/s, SimSpark's drag loses {want:.6}"
    );
}
