//! Prints a T1 trial cycle by cycle for designing get-ups by hand: torso height, torso pitch
//! (the forward axis' world z: < 0 leaning forward), the centre of mass's height and its
//! offset from the feet's midpoint along the feet's heading (> 0: in front of the feet), the
//! feet's and hands' heights and the left leg's joint angles.
//!
//! cargo run --release -p skillopt-trial --example t1_probe -- FILE SCENARIO SEED [EVERY]
use skillopt_skills::Behavior;
use skillopt_trial::{Scenario, T1TrialRunner, TrialInput};

fn rot(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("file");
    let b = Behavior::from_str(&text, &a[1]).expect("behaviour");
    let sc: Scenario = a[2].parse().expect("scenario");
    let seed: u64 = a[3].parse().expect("seed");
    let every: usize = a.get(4).map(|s| s.parse().unwrap()).unwrap_or(2);
    let mut runner = T1TrialRunner::new(true).expect("runner");
    let mut n = 0usize;
    let r = runner.run_observed(&TrialInput::new(&b, sc, seed), &mut |v| {
        n += 1;
        let ph = format!("{:?}", v.phase);
        if ph == "Prepare" || !n.is_multiple_of(every) {
            return;
        }
        let w = v.world;
        let p = w.perception();
        let masses: Vec<f64> = w.model().bodies().iter().map(|b| b.mass_kg).collect();
        let coms: Vec<[f64; 3]> = w.model().bodies().iter().map(|b| b.com_m).collect();
        let (mut m, mut c) = (0.0, [0.0; 3]);
        let (mut lf, mut rf, mut lh, mut rh, mut fq) = ([0.0; 3], [0.0; 3], 0.0, 0.0, [1.0, 0.0, 0.0, 0.0]);
        for (i, (name, pos, q)) in w.body_poses().enumerate() {
            let cw = rot(q, coms[i]);
            for k in 0..3 {
                c[k] += masses[i] * (pos[k] + cw[k]);
            }
            m += masses[i];
            match name {
                "left_foot_link" => {
                    lf = pos;
                    fq = q;
                }
                "right_foot_link" => rf = pos,
                "left_hand_link" => lh = pos[2],
                "right_hand_link" => rh = pos[2],
                _ => {}
            }
        }
        let c = c.map(|x| x / m);
        let fx = rot(fq, [1.0, 0.0, 0.0]);
        let hn = (fx[0] * fx[0] + fx[1] * fx[1]).sqrt().max(1e-9);
        let mid = [(lf[0] + rf[0]) / 2.0, (lf[1] + rf[1]) / 2.0];
        let ahead = ((c[0] - mid[0]) * fx[0] + (c[1] - mid[1]) * fx[1]) / hn;
        let [qw, qx, qy, qz] = p.torso_quat_wxyz;
        let fwd_z = 2.0 * (qx * qz - qw * qy);
        let j = |i: usize| p.joint_rad[i].to_degrees();
        println!(
            "{ph:9} t={:.2} tz={:.3} up={:+.2} fwd={:+.2} comz={:.3} com_ahead={:+.3} feet_z={:.2}/{:.2} hands_z={:.2}/{:.2} hip={:+.0} knee={:+.0} ank={:+.0} sh={:+.0} gyro={:.0}",
            p.time_s, p.torso_pos_m[2], p.torso_up_z, fwd_z, c[2], ahead, lf[2], rf[2], lh, rh,
            j(11), j(14), j(15), j(2), skillopt_trial::t1::t1_gyro_norm_deg_s(p)
        );
        if std::env::var_os("PROBE_JOINTS").is_some() {
            let all: Vec<String> = (0..p.joint_rad.len()).map(|i| format!("{:.0}", j(i))).collect();
            println!("  joints {} torso ({:.2}, {:.2}) feet ({:.2},{:.2}) ({:.2},{:.2})", all.join(" "), p.torso_pos_m[0], p.torso_pos_m[1], lf[0], lf[1], rf[0], rf[1]);
        }
    });
    println!(
        "result: upright={} torso={:.3} up_z={:.2} failed={:?}",
        r.upright, r.torso_height_m, r.torso_up_z, r.failed
    );
}
