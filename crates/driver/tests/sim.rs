//! The driver on the real simulator: a tiny GetUpBack hill climb gives the same result
//! with 1 and 2 local workers, and its trials.mcap holds every trial plus the robot's
//! motion for the original skill (Foxglove's FrameTransforms and SceneUpdate).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use skillopt_driver::{
    BehaviorSource, DriveOptions, EndReason, Run, RunDir, RunSetup, Silent, default_codec,
    motion::default_recorder,
};
use skillopt_net::{Coordinator, CoordinatorOptions, Token, spawn_local_workers};
use skillopt_output::RunResults;
use skillopt_trial::SimExecutor;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

const CONFIG: &str = r#"
behavior = "GetUpBack.xml"
type = "SlotBehavior"
objective = "get_up"
algorithm = "hcr"
num_exp = 2
num_thread = 2
n_max = 1
min_change = -2.0
max_change = 2.0
min_change_delta = -0.15
max_change_delta = 0.15
seed = 3
slots = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
"#;

fn run(workers: usize, tag: &str) -> PathBuf {
    let xml =
        std::fs::read_to_string(repo().join("behaviors/thesis/original/GetUpBack.xml")).unwrap();
    let setup = RunSetup::new(
        CONFIG,
        "sim.toml",
        BehaviorSource::Text {
            name: "GetUpBack.xml".into(),
            xml,
        },
        None,
        None,
        None,
    )
    .unwrap();
    assert_eq!(setup.scenario.name(), "getup-back");
    let dir =
        std::env::temp_dir().join(format!("skillopt-driver-sim-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let coord = Coordinator::bind(
            "127.0.0.1:0",
            Token::generate(),
            CoordinatorOptions::default(),
        )
        .await
        .unwrap();
        let local = spawn_local_workers(&coord, workers, 1, Arc::new(SimExecutor::new()));
        let mut run = Run::create(setup, &dir, default_codec).unwrap();
        let (_tx, rx) = tokio::sync::watch::channel(false);
        let mut opts = DriveOptions::new(rx);
        opts.motion = default_recorder();
        let end = run.drive(&coord, opts, &mut Silent).await.unwrap();
        assert_eq!(end.reason, EndReason::Finished);
        coord.shutdown();
        local.join().await;
    });
    dir
}

#[test]
fn tiny_getup_run_is_worker_count_independent_and_logs_the_motion() {
    let one = run(1, "one");
    let two = run(2, "two");
    let r1 = RunResults::read(&one.join(RunDir::RESULTS)).unwrap();
    let r2 = RunResults::read(&two.join(RunDir::RESULTS)).unwrap();
    assert_eq!(r1.iterations, r2.iterations);
    assert_eq!(r1.trials_run, 2 + 2 * 2);
    let j = |d: &Path| std::fs::read_to_string(d.join(RunDir::JOURNAL)).unwrap();
    assert_eq!(j(&one), j(&two));
    // Real data lines: the original gets up in its slot time, no trial failed.
    assert!(!j(&one).contains("\"failed\":\""), "{}", j(&one));

    let bytes = std::fs::read(one.join(RunDir::MCAP)).unwrap();
    let mut topics: BTreeMap<String, usize> = BTreeMap::new();
    let mut schemas: BTreeMap<String, String> = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        *topics.entry(m.channel.topic.clone()).or_default() += 1;
        if let Some(s) = &m.channel.schema {
            schemas.insert(m.channel.topic.clone(), s.name.clone());
        }
    }
    assert_eq!(topics.get("/trials"), Some(&6), "{topics:?}");
    assert_eq!(topics.get("/iterations"), Some(&2), "{topics:?}");
    // One motion at least (the original), one FrameTransforms per cycle of it.
    assert!(
        topics.get("/motions").copied().unwrap_or(0) >= 1,
        "{topics:?}"
    );
    assert!(
        topics.get("/robot/tf").copied().unwrap_or(0) > 100,
        "{topics:?}"
    );
    assert_eq!(
        schemas.get("/robot/tf").map(String::as_str),
        Some("foxglove.FrameTransforms")
    );
    assert_eq!(
        schemas.get("/robot/scene").map(String::as_str),
        Some("foxglove.SceneUpdate")
    );
    let best = std::fs::read_to_string(one.join("best-GetUpBack.xml")).unwrap();
    skillopt_skills::Behavior::from_str(&best, "best-GetUpBack.xml").unwrap();
    let _ = std::fs::remove_dir_all(one);
    let _ = std::fs::remove_dir_all(two);
}
