//! results.json: round trip, derived fields, and clear errors for bad files.

use std::path::PathBuf;

use skillopt_output::{IterationRecord, RunResults};

fn tmp_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("output_results");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn sample() -> RunResults {
    let iterations = vec![
        IterationRecord {
            iteration: 0,
            best_score: 3.5,
            mean_score: 4.0,
            measure: Some(12.0),
            improved: true,
        },
        IterationRecord {
            iteration: 1,
            best_score: 2.25,
            mean_score: 3.0,
            measure: Some(18.5),
            improved: true,
        },
        IterationRecord {
            iteration: 2,
            best_score: 2.25,
            mean_score: 3.75,
            measure: None,
            improved: false,
        },
    ];
    RunResults::new(
        serde_json::json!({"algorithm": "hc", "skill": "rotate40", "population": 6}),
        vec![42, 7, 9],
        Some("rotation (deg)".to_string()),
        iterations,
        12.5,
        250,
    )
}

#[test]
fn round_trips_and_derives_best_and_rate() {
    let results = sample();
    assert_eq!(results.best_score, Some(2.25));
    assert_eq!(
        results.best_iteration,
        Some(1),
        "first iteration reaching the best"
    );
    assert_eq!(results.trials_per_s, 20.0);
    let path = tmp_path("results.json");
    results.write(&path).unwrap();
    assert_eq!(RunResults::read(&path).unwrap(), results);
    let text = std::fs::read_to_string(&path).unwrap();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(value["config"]["algorithm"], "hc");
    assert_eq!(value["seeds"], serde_json::json!([42, 7, 9]));
    assert_eq!(value["iterations"][2]["measure"], serde_json::Value::Null);
    assert!(
        !tmp_path("results.json.tmp").exists(),
        "temporary file renamed away"
    );
}

#[test]
fn malformed_file_names_path_line_and_column() {
    let path = tmp_path("broken.json");
    std::fs::write(&path, "{\n  \"format_version\": 1,\n  \"config\": {,\n}\n").unwrap();
    let e = RunResults::read(&path).unwrap_err().to_string();
    assert!(e.contains("broken.json:3:"), "{e}");
    assert!(e.contains("expected results.json"), "{e}");

    let e = RunResults::read(&tmp_path("absent.json"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("absent.json"), "{e}");

    let path = tmp_path("future.json");
    let mut future = serde_json::to_value(sample()).unwrap();
    future["format_version"] = serde_json::json!(99);
    std::fs::write(&path, future.to_string()).unwrap();
    let e = RunResults::read(&path).unwrap_err().to_string();
    assert!(e.contains("format_version 99"), "{e}");
}

#[test]
fn non_finite_numbers_are_refused_not_written_as_null() {
    let mut results = sample();
    results.iterations[1].mean_score = f64::INFINITY;
    let path = tmp_path("nan.json");
    let e = results.write(&path).unwrap_err().to_string();
    assert!(e.contains("iteration 1 mean_score"), "{e}");
    assert!(!path.exists());
}
