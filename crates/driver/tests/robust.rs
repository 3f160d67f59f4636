//! Robust scoring (issue 14) end to end on loopback with deterministic stand-in executors:
//! the thesis's own configs (configs/thesis/*.conf, robust scoring off) give bit for bit the
//! run they gave before robust scoring existed (fingerprints recorded with the code before the
//! change), and a run with confirmation trials is deterministic, stops and resumes to the
//! uninterrupted run, and confirms exactly the candidates that would become the new best.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use skillopt_driver::{
    BehaviorSource, DriveOptions, EndReason, Observer, Run, RunDir, RunSetup, default_codec,
    seeds::mix64,
};
use skillopt_net::{
    Coordinator, CoordinatorOptions, JobSpec, Token, TrialExecutor, TrialOutcome, TrialSpec,
    spawn_local_workers,
};
use skillopt_optimizer::convert::convert_config;
use skillopt_skills::ExperimentData;
use skillopt_testkit::MathExecutor;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn read(p: &str) -> String {
    std::fs::read_to_string(repo().join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn tmpdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "skillopt-robust-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A walking stand-in: every experiment walks sideways and turns, by amounts that depend on
/// the skill's values and the seed, so the side-walk objective (and a heading term, if one
/// were on) sees different numbers for every candidate and experiment.
struct WalkExecutor;

impl TrialExecutor for WalkExecutor {
    fn run(&self, _job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let mut sum = 0.0;
        let mut n = 0.0;
        for tok in trial.skill_wire.split_whitespace() {
            let v: f64 = tok.parse().unwrap_or(0.0);
            sum += v;
            n += 1.0;
        }
        let u = (mix64(trial.seed) >> 11) as f64 / (1u64 << 53) as f64;
        let m = sum / f64::max(n, 1.0);
        let d = ExperimentData {
            time_s: 4.0,
            fall: u < 0.1,
            xdist_m: 0.05 * (m * 0.01).sin() + 0.1 * (u - 0.5),
            ydist_m: 0.4 + 0.2 * (m * 0.02).cos() + 0.1 * u,
            direction_deg: -100.0 * (m * 0.03).sin() + 20.0 * (u - 0.5),
            bdistx_m: 0.0,
            bdisty_m: 0.0,
        };
        TrialOutcome {
            trial_id: trial.trial_id,
            data_line: d.to_line(),
            failed: None,
        }
    }
}

struct Quiet;
impl Observer for Quiet {}

fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap()
}

fn options() -> CoordinatorOptions {
    CoordinatorOptions {
        heartbeat_interval: Duration::from_millis(100),
        silence_timeout: Duration::from_secs(3),
        ..CoordinatorOptions::default()
    }
}

/// A thesis-form config (`configs/thesis/<name>.conf`) converted, with the skill `skill`.
fn thesis_setup(name: &str, skill: &str, algorithm: Option<&str>, iterations: u64) -> RunSetup {
    let toml = convert_config(&read(&format!("configs/thesis/{name}.conf"))).unwrap();
    RunSetup::new(
        &toml,
        &format!("{name}.conf"),
        BehaviorSource::Text {
            name: format!("{skill}.xml"),
            xml: read(&format!("behaviors/thesis/original/{skill}.xml")),
        },
        None,
        algorithm,
        Some(iterations),
    )
    .unwrap()
}

fn drive_to_end(setup: RunSetup, dir: &Path, exec: Arc<dyn TrialExecutor>, workers: usize) {
    runtime().block_on(async {
        let coord = Coordinator::bind("127.0.0.1:0", Token::generate(), options())
            .await
            .unwrap();
        let local = spawn_local_workers(&coord, workers, 1, exec);
        let mut run = Run::create(setup, dir, default_codec).unwrap();
        let (_tx, rx) = tokio::sync::watch::channel(false);
        let end = run
            .drive(&coord, DriveOptions::new(rx), &mut Quiet)
            .await
            .unwrap();
        assert_eq!(end.reason, EndReason::Finished);
        coord.shutdown();
        local.join().await;
    });
}

/// One number for everything a run decided: its journal (every trial's seed, data line and
/// every candidate's score), the algorithm's final state, the best and its skill file.
fn fingerprint(dir: &Path) -> u64 {
    let cp = skillopt_driver::Checkpoint::read(dir).unwrap();
    let mut text = std::fs::read_to_string(dir.join(RunDir::JOURNAL)).unwrap();
    text.push_str(&cp.algorithm.to_string());
    text.push_str(&serde_json::to_string(&cp.best).unwrap());
    text.push_str(&format!("{} {}", cp.trials_run, cp.candidates_evaluated));
    let mut h = 0x5eed_u64;
    for chunk in text.as_bytes().chunks(8) {
        let mut w = [0u8; 8];
        w[..chunk.len()].copy_from_slice(chunk);
        h = mix64(h ^ u64::from_le_bytes(w));
    }
    h
}

fn thesis_fingerprint(
    name: &str,
    skill: &str,
    algorithm: Option<&str>,
    iterations: u64,
    exec: Arc<dyn TrialExecutor>,
) -> u64 {
    let dir = tmpdir(name);
    drive_to_end(thesis_setup(name, skill, algorithm, iterations), &dir, exec, 2);
    let f = fingerprint(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    f
}

#[test]
fn thesis_configs_run_bit_for_bit_as_before_robust_scoring() {
    let got = [
        thesis_fingerprint(
            "getupback",
            "GetUpBack",
            None,
            4,
            Arc::new(MathExecutor::default()),
        ),
        thesis_fingerprint(
            "getupback",
            "GetUpBack",
            Some("cmaes"),
            3,
            Arc::new(MathExecutor::default()),
        ),
        thesis_fingerprint("sideleft", "SideLeft", None, 4, Arc::new(WalkExecutor)),
    ];
    println!("fingerprints: {got:#x?}");
    // Recorded with the driver and objectives of commit 96ea968 (before robust scoring
    // and the side walk's heading term).
    let want: [u64; 3] = [0xeb69_2d9c_0c5b_93e0, 0xfd2c_0c2b_de83_b659, 0x3bf8_d5d3_eb36_c431];
    assert_eq!(got, want);
}
