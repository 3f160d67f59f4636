use skillopt_sim::*;
fn main() {
    let mut cfg = WorldConfig::default();
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    if a.len() > 0 {
        cfg.physics.joint_damping = a[0] as f32;
    }
    if a.len() > 1 {
        cfg.physics.pgs_iterations = a[1] as usize;
    }
    if a.len() > 2 {
        cfg.physics.motor_gain = a[2] as f32;
    }
    if a.len() > 3 {
        cfg.physics.substeps = a[3] as usize;
    }
    if a.len() > 4 {
        cfg.physics.joint_armature = a[4] as f32;
    }
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 1);
    if std::env::var("FIX").is_ok() {
        w.float_weightless(1.0);
    }
    let n = w.num_joints();
    let zero = vec![0.0; n];
    for i in 0..500 {
        let p = w.step(&zero).unwrap().clone();
        if i % 20 == 0 {
            let v = w.joint_velocities_rad_s();
            let vmax = v.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            println!(
                "{i} z {:.4} up {:.4} x {:.4} j10 {:.2} j8 {:.2} j6 {:.2} vmax {:.3}",
                p.torso_pos_m[2],
                p.torso_up_z,
                p.torso_pos_m[0],
                p.joint_deg[10],
                p.joint_deg[8],
                p.joint_deg[6],
                vmax
            );
        }
    }
}
