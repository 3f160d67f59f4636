//! Settings sweep: `probe3 damping pgs gain substeps armature`; prints 10 s standing drift.
use skillopt_sim::*;
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|x| x.parse().unwrap())
        .collect();
    let mut cfg = WorldConfig::default();
    cfg.physics.joint_damping = a[0] as f32;
    cfg.physics.pgs_iterations = a[1] as usize;
    cfg.physics.motor_gain = a[2] as f32;
    cfg.physics.substeps = a[3] as usize;
    cfg.physics.joint_armature = a[4] as f32;
    let mut w = World::new(&cfg).unwrap();
    for s in [StartState::StandingZero, StartState::StandingZeroWalk] {
        w.reset(s, 1);
        let p0 = w.perception().clone();
        let lf0: Vec<_> = w
            .link_poses()
            .filter(|l| l.0.ends_with("foot"))
            .map(|l| l.1)
            .collect();
        let zero = vec![0.0; w.num_joints()];
        let t = std::time::Instant::now();
        for _ in 0..500 {
            w.step(&zero).unwrap();
        }
        let el = t.elapsed().as_secs_f64();
        let p = w.perception();
        let lf1: Vec<_> = w
            .link_poses()
            .filter(|l| l.0.ends_with("foot"))
            .map(|l| l.1)
            .collect();
        let drift = lf0
            .iter()
            .zip(&lf1)
            .map(|(a, b)| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt())
            .fold(0.0, f64::max);
        let jd = p0
            .joint_deg
            .iter()
            .zip(&p.joint_deg)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "{:?}: z0 {:.4} z {:.4} up {:.4} foot drift {:.1} mm, max joint change {:.2} deg, {:.0} cycles/s",
            s,
            p0.torso_pos_m[2],
            p.torso_pos_m[2],
            p.torso_up_z,
            drift * 1e3,
            jd,
            500.0 / el
        );
    }
}
