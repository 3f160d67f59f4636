//! Quick look at the start states: `cargo run -p skillopt-sim --example probe`.
use skillopt_sim::*;
fn main() {
    let mut w = World::new(&WorldConfig::default()).unwrap();
    for s in StartState::ALL {
        let t0 = std::time::Instant::now();
        w.reset(s, 1);
        let t1 = t0.elapsed();
        let p = w.perception().clone();
        println!(
            "{s:?} (build {t1:?}): torso {:?} up_z {:.3} yaw {:.1} ff {:?}",
            p.torso_pos_m, p.torso_up_z, p.torso_yaw_deg, p.foot_force
        );
        let n = w.num_joints();
        let zero = vec![0.0; n];
        let t0 = std::time::Instant::now();
        for _ in 0..500 {
            w.step(&zero).unwrap();
        }
        let el = t0.elapsed();
        let p = w.perception();
        println!(
            "  after 10 s: torso {:?} up_z {:.3} acc {:?} gyro {:?} ff {:?}  {:.0} cycles/s",
            p.torso_pos_m,
            p.torso_up_z,
            p.accel_m_s2,
            p.gyro_deg_s,
            p.foot_force,
            500.0 / el.as_secs_f64()
        );
        println!(
            "  joints {:?}",
            p.joint_deg
                .iter()
                .map(|x| (x * 100.0).round() / 100.0)
                .collect::<Vec<_>>()
        );
        let t0 = std::time::Instant::now();
        w.reset(s, 2);
        println!("  reset {:?}", t0.elapsed());
    }
}
