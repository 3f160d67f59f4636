//! The committed golden traces (tests/golden/simspark/, recorded from the real SimSpark by
//! `simspark-record`) read back and are what their README says: no server needed.

use skillopt_simspark::trace::Trace;
use std::path::PathBuf;

fn traces() -> Vec<(String, Trace)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/simspark");
    let mut out = Vec::new();
    for e in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "csv") {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&p).unwrap();
            let t = Trace::parse_csv(&text, &name).unwrap_or_else(|e| panic!("{e}"));
            out.push((name, t));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

#[test]
fn every_trace_reads_back_with_consistent_rows_and_outcome() {
    let all = traces();
    assert!(all.len() >= 21, "{} traces", all.len());
    let mut types = [false; 5];
    for (name, t) in &all {
        types[t.robot_type as usize] = true;
        assert!(t.rows.len() > 100, "{name}: {} rows", t.rows.len());
        for (k, r) in t.rows.iter().enumerate() {
            assert_eq!(r.cycle as usize, k, "{name}");
            assert!(
                (r.time_s - 0.02 * k as f64).abs() < 1e-9,
                "{name} row {k}: {}",
                r.time_s
            );
            assert!(r.torso_exact, "{name} row {k}: monitor pose not exact");
            let qn: f64 = r.torso_quat_wxyz.iter().map(|q| q * q).sum();
            assert!((qn - 1.0).abs() < 1e-3, "{name} row {k}: |q|^2 = {qn}");
            assert!(r.cmd_rad_s.iter().all(|v| v.abs() <= 7.1), "{name} row {k}");
            assert!(r.joint_deg.iter().all(|a| a.is_finite()), "{name} row {k}");
        }
        let last = t.rows.last().unwrap();
        let want = t
            .meta("outcome")
            .unwrap_or_else(|| panic!("{name}: no outcome"));
        assert_eq!(if last.is_up() { "up" } else { "fallen" }, want, "{name}");
        assert_eq!(
            t.meta("trace").map(|n| format!("{n}.csv")).as_deref(),
            Some(name.as_str())
        );
    }
    assert_eq!(types, [true; 5], "robot types 0-4 all appear");
}

#[test]
fn standing_traces_hold_the_measured_height_and_weight() {
    for (name, t) in traces().iter().filter(|(n, _)| n.starts_with("stand_")) {
        for r in &t.rows {
            assert!(
                (r.torso_pos_m[2] - 0.38387).abs() < 5e-4,
                "{name}: {}",
                r.torso_pos_m[2]
            );
            assert!(
                (r.acc_m_s2[2] - 9.81).abs() < 0.05,
                "{name}: {:?}",
                r.acc_m_s2
            );
            let fz: f64 = r.foot_force_n.iter().map(|f| f[2]).sum();
            assert!((fz - 45.2).abs() < 0.5, "{name}: total foot force {fz} N");
        }
    }
}

#[test]
fn fcp_getups_are_up_within_the_reference_time() {
    let fcp: Vec<_> = traces()
        .into_iter()
        .filter(|(n, _)| n.starts_with("fcp_"))
        .collect();
    assert_eq!(fcp.len(), 6, "back and front for types 1-3");
    for (name, t) in &fcp {
        assert_eq!(t.meta("fcp_up"), Some("true"), "{name}");
        let up: f64 = t.meta("fcp_up_time_s").unwrap().parse().unwrap();
        // issue 10: FCP's own get-ups are up about 0.9-1.1 s after the first skill cycle
        assert!((0.7..=1.2).contains(&up), "{name}: up_time {up}");
        let lying = t
            .rows
            .iter()
            .map(|r| r.torso_pos_m[2])
            .fold(f64::INFINITY, f64::min);
        assert!(
            lying < 0.1,
            "{name}: it lay down first (torso min {lying} m)"
        );
        let side = t.meta("fcp_side").unwrap();
        assert!(name.contains(side), "{name}: side {side}");
    }
}
