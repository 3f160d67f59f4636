//! One-step comparisons (docs/fidelity.md "One-step errors"): skillopt's world put into a
//! SimSpark row's state and stepped once must land where SimSpark did wherever the two
//! simulators agree (a still stand, a squat: no contact event, no stop), and its perceptors
//! must report the state after the step (they reported the one before it until session 6).

use skillopt_fidelity::one_step::{OneStep, one_step};
use skillopt_fidelity::{golden_dir, load_trace};
use skillopt_sim::PhysicsSettings;

fn run(name: &str) -> OneStep {
    let nt = skillopt_fidelity::golden_trace(name).expect("golden trace");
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

/// Gyro x after one step, skillopt minus SimSpark, in rows `from..to` of `name`.
fn gyro_x_errors(name: &str, physics: PhysicsSettings, from: usize, to: usize) -> Vec<f64> {
    let nt = skillopt_fidelity::golden_trace(name).expect("golden trace");
    let os = one_step(&nt, physics, from - 1..to).expect("one step");
    os.steps
        .iter()
        .filter(|s| (from..to).contains(&s.row))
        .map(|s| s.gyro_deg_s[0][0] - s.gyro_deg_s[1][0])
        .collect()
}

#[test]
fn the_sitting_up_torso_is_braked_by_simspark_s_drag_not_by_root_damping() {
    // Rows 119-126 of FCP's type-1 back get-up: lying on its back with the feet in the air,
    // the robot swings its torso up at 100-370 deg/s while its legs and arms, driven at full
    // speed the other way, barely turn in the world. SimSpark's DragController brakes every
    // body by its own velocity (0.01 N m per rad/s), so here mostly the torso's and head's;
    // the root damping of 0.23 that stood in for 23 such bodies brakes the root's rate, i.e.
    // the whole robot as if it all turned with the torso (1.5 N m at 6 rad/s). Measured (slip,
    // ODE stops, 1 mm prediction): root damping 11-16 deg/s slow in every row 121-126, drag
    // within 2-6 deg/s in rows 119-126.
    let base = PhysicsSettings {
        prediction_distance_m: 0.001,
        ..PhysicsSettings::rapier()
            .with_simspark_slip()
            .with_ode_stops()
    };
    let damped = gyro_x_errors("fcp_getup_back_t1", base, 121, 127);
    assert_eq!(damped.len(), 6);
    // The torso turns up at negative gyro x: skillopt's is slower, i.e. larger.
    assert!(
        damped.iter().all(|e| *e > 9.0),
        "root damping: gyro x errors {damped:?} deg/s"
    );
    let drag = gyro_x_errors("fcp_getup_back_t1", base.with_simspark_drag(), 119, 127);
    assert_eq!(drag.len(), 8);
    assert!(
        drag.iter().all(|e| e.abs() < 7.0),
        "SimSpark's drag: gyro x errors {drag:?} deg/s"
    );
}
