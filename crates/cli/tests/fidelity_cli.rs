//! `skillopt fidelity` as a user types it: the table and plots of the golden traces it was
//! asked for, and a clear error for a directory without traces.

use std::process::Command;

use skillopt_testkit::TempDir;

fn skillopt() -> Command {
    Command::new(env!("CARGO_BIN_EXE_skillopt"))
}

/// `skillopt fidelity ARGS --json --out OUT`: the JSON report (the run must succeed).
fn fidelity_json(args: &[&str], out: &std::path::Path) -> serde_json::Value {
    let run = skillopt()
        .arg("fidelity")
        .args(args)
        .arg("--json")
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    serde_json::from_slice(&run.stdout).unwrap()
}

#[test]
fn fidelity_writes_the_table_and_plots_of_the_chosen_traces() {
    let out_dir = TempDir::new("fidelity-cli");
    let report = fidelity_json(
        &["--only", "stand_t0,squat_t0", "--closed-loop", "0"],
        out_dir.path(),
    );
    let rows = report["open_loop"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["squat_t0", "stand_t0"]);
    for r in rows {
        // Standing and the squat are the traces skillopt matches (docs/fidelity.md).
        assert!(r["torso_z_rms_m"].as_f64().unwrap() <= 0.02, "{r}");
        assert!(r["joint_rms_deg"].as_f64().unwrap() <= 2.0, "{r}");
        assert_eq!(r["simspark_up"], r["skillopt_up"], "{r}");
    }
    let table = std::fs::read_to_string(out_dir.path().join("table.md")).unwrap();
    assert!(table.contains("| stand_t0 |"), "{table}");
    for ext in ["png", "svg"] {
        let plot = out_dir.path().join(format!("stand_t0.{ext}"));
        assert!(
            std::fs::metadata(&plot).unwrap().len() > 1000,
            "{}",
            plot.display()
        );
    }
}

#[test]
fn fidelity_names_a_directory_without_traces() {
    let empty = TempDir::new("fidelity-empty");
    let out_dir = TempDir::new("fidelity-out");
    let out = skillopt()
        .arg("fidelity")
        .arg("--dir")
        .arg(empty.path())
        .arg("--out")
        .arg(out_dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(&empty.path().display().to_string()) && stderr.contains("no golden trace"),
        "{stderr}"
    );
}

#[test]
fn fidelity_reports_the_fcp_stand_of_every_robot_type_with_the_closed_loop() {
    // The stand rows (FCP's controller holding 0 deg for 5 s) come with the closed loop; on the
    // condensed solve at 8 passes every type is still (measured: gyro RMS 0.34-0.89 deg/s,
    // joints to 0.046 deg), as on the real SimSpark. The FCP get-up rows are skipped without
    // the FCP files and computed with them; only the stand is checked here.
    // The report goes to a temporary directory: without --out it would be written into the
    // crate's directory (the default `fidelity-report`).
    let out_dir = TempDir::new("fidelity-stand");
    let report = fidelity_json(
        &[
            "--only",
            "stand_t0",
            "--closed-loop",
            "1",
            "--physics",
            "condensed_motor_contacts",
            "--pgs",
            "8",
        ],
        out_dir.path(),
    );
    let stand = report["stand"].as_array().unwrap();
    assert_eq!(stand.len(), 5, "{report}");
    for (t, r) in stand.iter().enumerate() {
        assert_eq!(r["robot_type"].as_u64(), Some(t as u64));
        assert!(r["gyro_rms_deg_s"].as_f64().unwrap() < 1.0, "{r}");
        assert!(r["max_joint_deg"].as_f64().unwrap() < 0.1, "{r}");
    }
}
