//! The ground-contact diagnostics (`World::ground_contact_forces_of`,
//! `ground_contact_points_of`) and the FRP against them: a robot standing still carries its
//! weight on its feet alone, mirror-symmetrically, and each foot's FRP is the force the
//! diagnostics see on that foot.

use skillopt_sim::{StartState, World, WorldConfig};

#[test]
fn a_standing_robot_carries_its_weight_on_its_feet_alone() {
    let mut w = World::new(&WorldConfig::default()).expect("world");
    w.reset(StartState::StandingZero, 0);
    let n = w.num_joints();
    for _ in 0..50 {
        w.step(&vec![0.0; n]).expect("step");
    }
    let mass_kg = w.model().total_mass_kg();
    let forces = w.ground_contact_forces_of(0);
    let names: Vec<&str> = forces.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["lfoot", "rfoot"], "{forces:?}");
    let fz: f64 = forces.iter().map(|(_, f)| f[2]).sum();
    // Still: the ground holds the weight (9.81 m/s^2) within 1 %.
    assert!(
        (fz - mass_kg * 9.81).abs() < 0.01 * mass_kg * 9.81,
        "ground force {fz:.2} N for {mass_kg:.3} kg"
    );
    // Mirror-symmetric: the same load on both feet, within 2 %.
    let (l, r) = (forces[0].1[2], forces[1].1[2]);
    assert!((l - r).abs() < 0.02 * fz, "left {l:.2} N, right {r:.2} N");
    // The points: every one on a foot, at the ground, with the forces summing to the same.
    let points = w.ground_contact_points_of(0);
    assert!(points.len() >= 8, "{points:?}");
    let fp: f64 = points.iter().map(|p| p.3).sum();
    assert!((fp - fz).abs() < 1e-3 * fz, "points {fp:.3} N, bodies {fz:.3} N");
    for (name, at, dist_m, _) in &points {
        assert!(name.ends_with("foot"), "{name} touches the ground");
        assert!(at[2].abs() < 0.003 && *dist_m < 0.003, "{name} at {at:?} ({dist_m} m)");
    }
    // The FRP is that force in the foot's frame: standing flat, its z is the foot's load.
    let p = w.perception();
    for (side, (_, f)) in forces.iter().enumerate() {
        let frp = p.foot_force[side].expect("touching").force_n;
        assert!((frp[2] - f[2]).abs() < 0.02 * f[2], "FRP {frp:?}, ground {f:?}");
    }
}
