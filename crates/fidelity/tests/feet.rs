//! The feet's geometry (docs/fidelity.md "The feet: SimSpark's joints give"): skillopt's foot
//! boxes, placed by its kinematics in a SimSpark row's state, against the foot Transforms
//! SimSpark's monitor reported for that row.

use skillopt_fidelity::feet::foot_geometry;

fn rows(name: &str) -> Vec<skillopt_fidelity::feet::FootRow> {
    let nt = skillopt_fidelity::golden_trace(name).expect("golden trace");
    assert!(
        nt.trace.has_foot_poses(),
        "{name}: recorded without the feet's poses (re-record: tests/golden/simspark/README.md)"
    );
    let r = foot_geometry(&nt).expect("feet");
    assert_eq!(
        r.len(),
        2 * (nt.trace.rows.len() - 1),
        "{name}: every row, both feet"
    );
    r
}

fn centre_err_mm(r: &skillopt_fidelity::feet::FootRow) -> f64 {
    r.center_err_m.iter().map(|e| e * e).sum::<f64>().sqrt() * 1e3
}

/// Where nothing moves fast or hits anything, ODE's joints hold and the two robots' feet are
/// the same boxes at the same places: every robot type's leg and foot dimensions, anchors
/// and axes agree with SimSpark's to the recording's precision. Measured: 0.06-0.11 mm,
/// 0.01 deg at most. A foot offset or anchor off by a millimetre fails this.
#[test]
fn still_and_slow_rows_put_the_feet_where_simspark_has_them() {
    for name in [
        "stand_t0",
        "stand_t4",
        "squat_t0",
        "squat_t3",
        "arm_swing_t1",
    ] {
        let r = rows(name);
        let worst = r.iter().map(centre_err_mm).fold(0.0, f64::max);
        let worst_rot = r.iter().map(|r| r.rot_err_deg).fold(0.0, f64::max);
        assert!(worst < 0.3, "{name}: a foot {worst:.2} mm off");
        assert!(worst_rot < 0.05, "{name}: a foot {worst_rot:.3} deg off");
        // Standing, SimSpark's foot sinks about 1 mm into the ground (ODE's soft contact);
        // skillopt's, placed the same way, is within 0.3 mm of it.
        let last = &r[r.len() - 1];
        assert!(
            (-1.5e-3..-0.5e-3).contains(&last.lowest_z_m[1]),
            "{name}: SimSpark's foot bottom at {:.2} mm",
            last.lowest_z_m[1] * 1e3
        );
    }
}

/// In fast motion and impacts SimSpark's feet are not where its joint angles put them: ODE's
/// joints (maximal coordinates, one 20 ms step, the world's ERP 0.2) separate by millimetres
/// and close again by about a fifth per step, where skillopt's multibody joints are exact.
/// The back get-up's hold after the push (rows 156-175): the difference shrinks every step,
/// by 0.79-0.94 (0.85 on average; ODE's ERP alone would give 0.80, the motion still going on
/// feeds it). This test holds that measurement (and fails once skillopt's joints give as
/// ODE's do, which is then the point to update it).
#[test]
fn after_the_back_get_ups_push_the_feet_difference_decays_at_odes_joint_erp() {
    let r = rows("fcp_getup_back_t1");
    let left: Vec<f64> = r
        .iter()
        .filter(|r| r.foot == 0 && (156..=175).contains(&r.row))
        .map(centre_err_mm)
        .collect();
    assert_eq!(left.len(), 20);
    assert!(left[0] > 4.0, "row 156: {:.2} mm", left[0]);
    for (k, w) in left.windows(2).enumerate() {
        let ratio = w[1] / w[0];
        assert!(
            (0.75..0.96).contains(&ratio),
            "row {}: {:.2} -> {:.2} mm (ratio {ratio:.2})",
            157 + k,
            w[0],
            w[1]
        );
    }
    let mean = (left[19] / left[0]).powf(1.0 / 19.0);
    assert!((0.8..0.9).contains(&mean), "mean ratio per step {mean:.3}");
}
