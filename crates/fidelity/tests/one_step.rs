//! One-step comparisons (docs/fidelity.md "One-step errors"): skillopt's world put into a
//! SimSpark row's state and stepped once must land where SimSpark did wherever the two
//! simulators agree (a still stand, a squat: no contact event, no stop), and its perceptors
//! must report the state after the step (they reported the one before it until session 6).

use skillopt_fidelity::one_step::{OneStep, one_step};
use skillopt_fidelity::{golden_dir, load_trace};
use skillopt_sim::PhysicsSettings;

fn run(name: &str) -> OneStep {
    let nt = load_trace(&golden_dir().join(format!("{name}.csv"))).expect("golden trace");
    one_step(&nt, PhysicsSettings::default(), 0..usize::MAX).expect("one step")
}

#[test]
fn a_stand_and_a_squat_step_exactly_like_simspark() {
    for name in ["stand_t0", "squat_t0"] {
        let os = run(name);
        let s = os.summary(0..usize::MAX);
        assert!(s.rows > 190, "{name}: {} rows compared", s.rows);
        // Measured: 0.005 / 0.004 deg, 0.25 / 0.23 mm. A one-row misalignment of state and
        // command, or a wrong root velocity in `set_state`, gives degrees and centimetres.
        assert!(
            s.joint_rms_deg < 0.05,
            "{name}: joints {:.3} deg",
            s.joint_rms_deg
        );
        assert!(
            s.torso_rms_mm < 1.0,
            "{name}: torso {:.2} mm",
            s.torso_rms_mm
        );
        assert!(
            s.torso_rot_rms_deg < 0.1,
            "{name}: orientation {:.3} deg",
            s.torso_rot_rms_deg
        );
    }
}

#[test]
fn the_gyro_reports_the_step_it_follows() {
    // Falling backwards, the torso's pitch rate changes by tens of deg/s per cycle: a gyro
    // that still reports the velocity the step started from is off by that much.
    let os = run("fall_back_t0");
    let s = os.summary(0..usize::MAX);
    let stale: f64 = {
        // What the stale reading would have scored: SimSpark's gyro of the row before.
        let nt = load_trace(&golden_dir().join("fall_back_t0.csv")).unwrap();
        let r = &nt.trace.rows;
        let n = (r.len() - 2) as f64;
        let sum: f64 = (2..r.len())
            .map(|k| {
                (0..3)
                    .map(|i| (r[k].gyro_deg_s[i] - r[k - 1].gyro_deg_s[i]).powi(2))
                    .sum::<f64>()
            })
            .sum();
        (sum / n).sqrt()
    };
    assert!(
        s.gyro_rms_deg_s < 0.5 * stale,
        "gyro RMS {:.1} deg/s, a one-cycle-stale gyro would be {stale:.1}",
        s.gyro_rms_deg_s
    );
}
