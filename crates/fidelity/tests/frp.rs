//! The foot's force perceptor (FRP) against SimSpark's: SimSpark's
//! `ForceResistancePerceptor` sums its contact joints' whole feedback, normal and friction.
//! In FCP's back get-up of type 1 the robot holds a wide squat on the feet's inner edges
//! while the hip rolls close the legs against friction: SimSpark's left foot reads about
//! (-40, -1, 8) N in its own frame, almost all of it friction (rows 164-185).

use skillopt_fidelity::one_step::state_of_rows;
use skillopt_fidelity::{golden_dir, load_trace, trace_world};
use skillopt_sim::PhysicsSettings;

#[test]
fn the_frp_carries_the_friction_of_a_foot_held_on_its_edge() {
    let nt = load_trace(&golden_dir().join("fcp_getup_back_t1.csv")).expect("golden trace");
    let rows = &nt.trace.rows;
    // Rows 168-185: the hold, the legs closing slowly, SimSpark's FRP x within 0.1 N of -40.
    let mut checked = 0;
    for k in 168..186 {
        let mut w = trace_world(&nt, PhysicsSettings::default()).expect("world");
        w.set_state(&state_of_rows(&rows[k - 1], &rows[k]));
        let p = w.step(&rows[k + 1].cmd_rad_s).expect("step");
        let ours = p.foot_force[0].expect("the left foot touches").force_n;
        let theirs = rows[k + 1].foot_force_n[0];
        eprintln!("row {}: FRP {ours:.1?}, SimSpark's {theirs:.1?}", k + 1);
        // Measured on the default physics: x -44 .. -31 N (SimSpark's -40.0), y within 2 N;
        // z 27-46 N against SimSpark's 8-13 (the first step after a placement pushes out
        // the millimetre SimSpark's soft contact lets a foot sink). The normal alone read x
        // -3 .. -1 N (before session 10).
        assert!(
            (ours[0] - theirs[0]).abs() < 10.0,
            "row {}: FRP x {:.1} N, SimSpark's {:.1}",
            k + 1,
            ours[0],
            theirs[0]
        );
        assert!(
            ours[0] < -25.0,
            "row {}: FRP {ours:?}: the friction is missing",
            k + 1
        );
        checked += 1;
    }
    assert_eq!(checked, 18);
}
