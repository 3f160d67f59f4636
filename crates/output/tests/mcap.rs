//! trials.mcap: written with `output::mcap`, read back with the `mcap` crate's reader.

use std::collections::BTreeMap;
use std::path::PathBuf;

use skillopt_output::mcap::{
    ITERATIONS_TOPIC, MOTION_GAP_NS, MOTIONS_TOPIC, RECORD_TICK_NS, SCENE_TOPIC, TF_TOPIC,
    TRIALS_TOPIC,
};
use skillopt_output::{IterationRecord, LinkPose, LinkShape, McapLog, ShapeKind, TrialRecord};

fn tmp_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("output_mcap");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The 23 bodies of the SimSpark Nao (nao-model.md section 1) with their zero-pose
/// centres in the torso frame; colliderless bodies become 1 cm spheres.
fn nao() -> Vec<(LinkShape, [f64; 3])> {
    let b = |x: f64, y: f64, z: f64| ShapeKind::Box { size_m: [x, y, z] };
    let s = |r: f64| ShapeKind::Sphere { radius_m: r };
    let mut links = vec![
        ("torso", b(0.10, 0.10, 0.18), [0.0, 0.0, 0.0]),
        (
            "neck",
            ShapeKind::Capsule {
                radius_m: 0.015,
                length_m: 0.08,
            },
            [0.0, 0.0, 0.09],
        ),
        ("head", s(0.065), [0.0, 0.0, 0.155]),
    ];
    let side: [(&str, ShapeKind, [f64; 3]); 10] = [
        ("shoulder", s(0.01), [0.098, 0.0, 0.075]),
        ("upperarm", b(0.07, 0.08, 0.06), [0.108, 0.02, 0.075]),
        ("elbow", s(0.01), [0.098, 0.09, 0.084]),
        ("lowerarm", b(0.05, 0.11, 0.05), [0.098, 0.14, 0.084]),
        ("hip1", s(0.01), [0.055, -0.01, -0.115]),
        ("hip2", s(0.01), [0.055, -0.01, -0.115]),
        ("thigh", b(0.07, 0.07, 0.14), [0.055, 0.0, -0.155]),
        ("shank", b(0.08, 0.07, 0.11), [0.055, 0.005, -0.28]),
        ("ankle", s(0.01), [0.055, -0.005, -0.335]),
        ("foot", b(0.08, 0.16, 0.02), [0.055, 0.025, -0.375]),
    ];
    let mut named: Vec<(String, ShapeKind, [f64; 3])> = links
        .drain(..)
        .map(|(n, k, p)| (n.to_string(), k, p))
        .collect();
    for (prefix, sign) in [("l", -1.0), ("r", 1.0)] {
        for (name, kind, p) in &side {
            named.push((format!("{prefix}{name}"), *kind, [sign * p[0], p[1], p[2]]));
        }
    }
    named
        .into_iter()
        .map(|(name, kind, p)| (LinkShape { name, kind }, p))
        .collect()
}

/// A made-up but smooth motion: the robot rises/sinks and yaws over time, standing with
/// its torso 0.385 m up.
fn poses_at(links: &[(LinkShape, [f64; 3])], time_s: f64) -> Vec<LinkPose> {
    let yaw = 0.5 * time_s;
    let (s, c) = (yaw.sin(), yaw.cos());
    let q = [0.0, 0.0, (yaw / 2.0).sin(), (yaw / 2.0).cos()];
    links
        .iter()
        .enumerate()
        .map(|(i, (_, p))| {
            let x = c * p[0] - s * p[1];
            let y = s * p[0] + c * p[1];
            (i, [x, y, p[2] + 0.385 - 0.01 * time_s], q)
        })
        .collect()
}

fn trial(iteration: u32, candidate: u32, experiment: u32) -> TrialRecord {
    TrialRecord {
        iteration,
        candidate,
        experiment,
        seed: 1000 + u64::from(experiment),
        wire_skill: "0.5 -12.25 3\n7 8.125".to_string(),
        data_line: "2.96 0 0.013 -0.021 41.5 0 0".to_string(),
        score: Some(1.25 + f64::from(candidate)),
        failed: None,
    }
}

struct Read {
    /// (topic, log_time, json)
    messages: Vec<(String, u64, serde_json::Value)>,
    schemas: BTreeMap<String, (String, String, String)>,
    summary: mcap::Summary,
}

fn read_back(path: &std::path::Path) -> Read {
    let bytes = std::fs::read(path).unwrap();
    let summary = mcap::Summary::read(&bytes)
        .expect("summary parses")
        .expect("file has a summary section");
    let mut schemas = BTreeMap::new();
    for channel in summary.channels.values() {
        let schema = channel.schema.as_ref().expect("every channel has a schema");
        schemas.insert(
            channel.topic.clone(),
            (
                schema.name.clone(),
                schema.encoding.clone(),
                channel.message_encoding.clone(),
            ),
        );
        // Each schema's text is itself valid JSON (a JSON Schema).
        let _: serde_json::Value = serde_json::from_slice(&schema.data).expect("schema is JSON");
    }
    let mut messages = Vec::new();
    for message in mcap::MessageStream::new(&bytes).unwrap() {
        let message = message.expect("message decodes");
        let value: serde_json::Value = serde_json::from_slice(&message.data).expect("json body");
        messages.push((message.channel.topic.clone(), message.log_time, value));
    }
    Read {
        messages,
        schemas,
        summary,
    }
}

fn on<'a>(read: &'a Read, topic: &str) -> Vec<&'a (String, u64, serde_json::Value)> {
    read.messages.iter().filter(|m| m.0 == topic).collect()
}

#[test]
fn topics_schemas_counts_and_decoded_messages_round_trip() {
    let path = tmp_path("round_trip.mcap");
    let links = nao();
    let shapes: Vec<LinkShape> = links.iter().map(|l| l.0.clone()).collect();
    let mut log = McapLog::create(&path).unwrap();

    // The original skill's motion first, as the coordinator does: 5 cycles of 20 ms.
    log.begin_motion("original", &shapes).unwrap();
    for cycle in 1..=5 {
        let t = 0.02 * f64::from(cycle);
        log.log_motion_frame(t, &poses_at(&links, t)).unwrap();
    }
    for candidate in 0..2 {
        for experiment in 0..3 {
            log.log_trial_record(&trial(0, candidate, experiment))
                .unwrap();
        }
    }
    let mut failed = trial(0, 2, 0);
    failed.score = None;
    failed.data_line = String::new();
    failed.failed = Some("simulation diverged (NaN)".to_string());
    log.log_trial_record(&failed).unwrap();
    log.log_iteration(&IterationRecord {
        iteration: 0,
        best_score: 1.25,
        mean_score: 1.75,
        measure: Some(41.5),
        improved: true,
    })
    .unwrap();
    log.begin_motion("best-iter-0", &shapes).unwrap();
    for cycle in 0..3 {
        let t = 0.02 * f64::from(cycle);
        log.log_motion_frame(t, &poses_at(&links, t)).unwrap();
    }
    let summary = log.finish().unwrap();
    assert_eq!(summary.file_bytes, std::fs::metadata(&path).unwrap().len());
    assert_eq!(summary.trial_records, 7);
    assert_eq!(summary.motions.len(), 2);

    let read = read_back(&path);
    let expect = |topic: &str, schema: &str| {
        assert_eq!(
            read.schemas.get(topic),
            Some(&(
                schema.to_string(),
                "jsonschema".to_string(),
                "json".to_string()
            )),
            "topic {topic}"
        );
    };
    expect(TRIALS_TOPIC, "skillopt.TrialRecord");
    expect(ITERATIONS_TOPIC, "skillopt.Iteration");
    expect(MOTIONS_TOPIC, "skillopt.Motion");
    expect(TF_TOPIC, "foxglove.FrameTransforms");
    expect(SCENE_TOPIC, "foxglove.SceneUpdate");
    assert_eq!(read.schemas.len(), 5);

    assert_eq!(on(&read, TRIALS_TOPIC).len(), 7);
    assert_eq!(on(&read, ITERATIONS_TOPIC).len(), 1);
    assert_eq!(on(&read, MOTIONS_TOPIC).len(), 2);
    assert_eq!(on(&read, TF_TOPIC).len(), 8);
    // Per motion: one entity update at its start and one deletion after its end.
    assert_eq!(on(&read, SCENE_TOPIC).len(), 4);
    let stats = read.summary.stats.as_ref().expect("statistics record");
    assert_eq!(stats.message_count, 7 + 1 + 2 + 8 + 4);
    assert!(
        !read.summary.chunk_indexes.is_empty()
            && read
                .summary
                .chunk_indexes
                .iter()
                .all(|c| c.compression == "zstd"),
        "chunks are zstd-compressed"
    );

    // One decoded FrameTransforms: the first cycle of the original, on simulated time.
    let (_, log_time, tf) = on(&read, TF_TOPIC)[0];
    assert_eq!(
        *log_time, 20_000_000,
        "first motion sits on its simulated time"
    );
    let transforms = tf["transforms"].as_array().unwrap();
    assert_eq!(transforms.len(), 23);
    let foot = transforms
        .iter()
        .find(|t| t["child_frame_id"] == "original/rfoot")
        .expect("right foot frame");
    assert_eq!(foot["parent_frame_id"], "world");
    assert_eq!(
        foot["timestamp"],
        serde_json::json!({"sec": 0, "nsec": 20_000_000})
    );
    let expected = poses_at(&links, 0.02)[22];
    assert_eq!(links[22].0.name, "rfoot");
    for (axis, i) in [("x", 0), ("y", 1), ("z", 2)] {
        assert_eq!(foot["translation"][axis].as_f64().unwrap(), expected.1[i]);
    }
    assert_eq!(foot["rotation"]["w"].as_f64().unwrap(), expected.2[3]);

    // The scene: one frame-locked entity per link; the neck capsule is a cylinder and two spheres.
    let (_, t0, scene) = on(&read, SCENE_TOPIC)[0];
    assert_eq!(*t0, 0);
    let entities = scene["entities"].as_array().unwrap();
    assert_eq!(entities.len(), 23);
    assert!(entities.iter().all(|e| e["frame_locked"] == true));
    let neck = entities
        .iter()
        .find(|e| e["id"] == "original/neck")
        .unwrap();
    assert_eq!(neck["frame_id"], "original/neck");
    assert_eq!(neck["cylinders"].as_array().unwrap().len(), 1);
    assert_eq!(neck["spheres"].as_array().unwrap().len(), 2);
    assert_eq!(neck["cylinders"][0]["size"]["z"].as_f64(), Some(0.08));
    let torso = entities
        .iter()
        .find(|e| e["id"] == "original/torso")
        .unwrap();
    assert_eq!(torso["cubes"][0]["size"]["z"].as_f64(), Some(0.18));
    for key in ["arrows", "lines", "triangles", "texts", "models"] {
        assert_eq!(torso[key], serde_json::json!([]), "{key} present and empty");
    }
    let (_, t_del, deletion) = on(&read, SCENE_TOPIC)[1];
    assert_eq!(
        *t_del,
        100_000_000 + RECORD_TICK_NS,
        "deleted just after the last frame"
    );
    assert_eq!(deletion["deletions"].as_array().unwrap().len(), 23);
    assert_eq!(deletion["entities"], serde_json::json!([]));

    // The second motion starts after the trials that followed the first, plus a gap.
    let motions = on(&read, MOTIONS_TOPIC);
    assert_eq!(motions[0].2["label"], "original");
    assert_eq!(motions[1].2["label"], "best-iter-0");
    assert_eq!(motions[1].2["links"].as_array().unwrap().len(), 23);
    let last_trial_time = on(&read, ITERATIONS_TOPIC)[0].1;
    assert_eq!(
        motions[1].1,
        last_trial_time + RECORD_TICK_NS + MOTION_GAP_NS
    );
    let best_tf = &on(&read, TF_TOPIC)[5].2["transforms"][0];
    assert_eq!(best_tf["child_frame_id"], "best-iter-0/torso");

    // Trial records: fields as given, data line parsed to numbers, failures kept.
    let trials = on(&read, TRIALS_TOPIC);
    let first = &trials[0].2;
    assert_eq!(first["iteration"], 0);
    assert_eq!(first["candidate"], 0);
    assert_eq!(first["experiment"], 0);
    assert_eq!(first["seed"], 1000);
    assert_eq!(first["wire_skill"], "0.5 -12.25 3\n7 8.125");
    assert_eq!(
        first["experiment_data"],
        serde_json::json!([2.96, 0.0, 0.013, -0.021, 41.5, 0.0, 0.0])
    );
    assert_eq!(first["score"].as_f64(), Some(1.25));
    assert_eq!(first["failed"], serde_json::Value::Null);
    let last = &trials[6].2;
    assert_eq!(last["score"], serde_json::Value::Null);
    assert_eq!(last["failed"], "simulation diverged (NaN)");
    assert_eq!(last["experiment_data"], serde_json::json!([]));
    let times: Vec<u64> = trials.iter().map(|m| m.1).collect();
    assert!(times.windows(2).all(|w| w[1] == w[0] + RECORD_TICK_NS));

    // The motions index is in the file's metadata too.
    assert_eq!(read.summary.metadata_indexes.len(), 1);
    let bytes = std::fs::read(&path).unwrap();
    let meta = mcap::read::metadata(&bytes, &read.summary.metadata_indexes[0]).unwrap();
    assert_eq!(meta.name, "skillopt.motions");
    assert_eq!(
        meta.metadata["original"],
        "start_s=0.000 end_s=0.100 frames=5"
    );
}

#[test]
fn bad_motion_input_is_refused_with_a_reason() {
    let path = tmp_path("bad_input.mcap");
    let links = nao();
    let shapes: Vec<LinkShape> = links.iter().map(|l| l.0.clone()).collect();
    let mut log = McapLog::create(&path).unwrap();
    let err = |r: Result<(), skillopt_output::OutputError>| r.unwrap_err().to_string();

    let e = err(log.log_motion_frame(0.0, &poses_at(&links, 0.0)));
    assert!(e.contains("before begin_motion"), "{e}");
    assert!(e.contains("bad_input.mcap"), "error names the file: {e}");

    let e = err(log.begin_motion("a/b", &shapes));
    assert!(e.contains("\"a/b\""), "{e}");
    let mut broken = shapes.clone();
    broken[1].kind = ShapeKind::Sphere { radius_m: -1.0 };
    let e = err(log.begin_motion("original", &broken));
    assert!(e.contains("\"neck\""), "{e}");

    log.begin_motion("original", &shapes).unwrap();
    let e = err(log.begin_motion("original", &shapes));
    assert!(e.contains("already used"), "{e}");

    log.log_motion_frame(0.04, &poses_at(&links, 0.04)).unwrap();
    let e = err(log.log_motion_frame(0.02, &poses_at(&links, 0.02)));
    assert!(e.contains("backwards"), "{e}");
    let e = err(log.log_motion_frame(0.06, &[(23, [0.0; 3], [0.0, 0.0, 0.0, 1.0])]));
    assert!(e.contains("link index 23 out of range"), "{e}");
    let e = err(log.log_motion_frame(0.06, &[(0, [f64::NAN, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])]));
    assert!(e.contains("non-finite"), "{e}");

    // After refused input the file is still whole and readable.
    log.log_motion_frame(0.06, &poses_at(&links, 0.06)).unwrap();
    log.finish().unwrap();
    let read = read_back(&path);
    assert_eq!(on(&read, TF_TOPIC).len(), 2);
}

/// Deterministic pseudo-random digits, so that the synthetic wire strings compress like
/// real decision values (not like repeated text).
struct Lcg(u64);
impl Lcg {
    fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Issue 5's size budget: a thesis-scale run (500 iterations x 6 candidates x 14
/// experiments = 42,000 trial records; motion for the original and 30 new bests of 150
/// cycles each) must give a trials.mcap under 200 MB. Prints the measured size.
#[test]
fn thesis_scale_run_fits_the_size_budget() {
    let path = tmp_path("thesis_scale.mcap");
    let links = nao();
    let shapes: Vec<LinkShape> = links.iter().map(|l| l.0.clone()).collect();
    let mut rng = Lcg(7);
    let started = std::time::Instant::now();
    let mut log = McapLog::create(&path).unwrap();
    let record_motion = |log: &mut McapLog, label: &str| {
        log.begin_motion(label, &shapes).unwrap();
        for cycle in 0..150 {
            let t = 0.02 * f64::from(cycle);
            log.log_motion_frame(t, &poses_at(&links, t)).unwrap();
        }
    };
    record_motion(&mut log, "original");
    let mut bests = 0;
    for iteration in 0..500u32 {
        for candidate in 0..6 {
            // A slot-behaviour skill: 5 slots x 22 joints of decision values.
            let wire_skill: String = (0..5)
                .map(|_| {
                    (0..22)
                        .map(|_| format!("{:.4}", 240.0 * rng.next_f64() - 120.0))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect::<Vec<_>>()
                .join("\n");
            for experiment in 0..14 {
                let data_line = format!(
                    "{:.2} {} {:.4} {:.4} {:.3} {:.4} {:.4}",
                    3.0 * rng.next_f64(),
                    u8::from(rng.next_f64() < 0.1),
                    rng.next_f64() - 0.5,
                    rng.next_f64() - 0.5,
                    360.0 * rng.next_f64() - 180.0,
                    rng.next_f64(),
                    rng.next_f64()
                );
                log.log_trial_record(&TrialRecord {
                    iteration,
                    candidate,
                    experiment,
                    seed: rng.0,
                    wire_skill: wire_skill.clone(),
                    data_line,
                    score: Some(10.0 * rng.next_f64()),
                    failed: None,
                })
                .unwrap();
            }
        }
        log.log_iteration(&IterationRecord {
            iteration,
            best_score: 1.0,
            mean_score: 2.0,
            measure: Some(40.0),
            improved: iteration % 17 == 0,
        })
        .unwrap();
        if iteration % 17 == 0 && bests < 30 {
            bests += 1;
            record_motion(&mut log, &format!("best-iter-{iteration}"));
        }
    }
    let summary = log.finish().unwrap();
    let mb = summary.file_bytes as f64 / 1e6;
    println!(
        "thesis-scale trials.mcap: {mb:.1} MB ({} trial records, {} motions x 150 cycles), written in {:.1} s",
        summary.trial_records,
        summary.motions.len(),
        started.elapsed().as_secs_f64()
    );
    assert_eq!(summary.trial_records, 42_000);
    assert_eq!(summary.motions.len(), 31);
    assert!(mb < 200.0, "{mb:.1} MB exceeds the 200 MB budget");
    let bytes = std::fs::read(&path).unwrap();
    let stats = mcap::Summary::read(&bytes).unwrap().unwrap().stats.unwrap();
    assert_eq!(stats.message_count, 42_000 + 500 + 31 + 31 * 150 + 31 * 2);
    // SKILLOPT_KEEP_MCAP=1 keeps the file for a look with other readers (docs/viewing.md).
    if std::env::var_os("SKILLOPT_KEEP_MCAP").is_none() {
        std::fs::remove_file(&path).unwrap();
    }
}

/// The official Python reader (`pip install mcap`) reads the file and sees the same
/// topics and counts. Needs python3 with the `mcap` package:
/// `cargo test -p skillopt-output --test mcap -- --ignored python`.
#[test]
#[ignore = "needs python3 with `pip install mcap`"]
fn python_mcap_reader_reads_the_file() {
    let path = tmp_path("python.mcap");
    let links = nao();
    let shapes: Vec<LinkShape> = links.iter().map(|l| l.0.clone()).collect();
    let mut log = McapLog::create(&path).unwrap();
    log.begin_motion("original", &shapes).unwrap();
    for cycle in 0..10 {
        let t = 0.02 * f64::from(cycle);
        log.log_motion_frame(t, &poses_at(&links, t)).unwrap();
    }
    for experiment in 0..4 {
        log.log_trial_record(&trial(0, 0, experiment)).unwrap();
    }
    log.finish().unwrap();
    let script = r#"
import json, sys
from collections import Counter
from mcap.reader import make_reader
with open(sys.argv[1], "rb") as f:
    reader = make_reader(f)
    counts = Counter()
    first_tf = None
    for schema, channel, message in reader.iter_messages():
        counts[(channel.topic, schema.name)] += 1
        if channel.topic == "/robot/tf" and first_tf is None:
            first_tf = json.loads(message.data)
    for (topic, schema), n in sorted(counts.items()):
        print(topic, schema, n)
    print("tf_links", len(first_tf["transforms"]), first_tf["transforms"][0]["child_frame_id"])
"#;
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(&path)
        .output()
        .expect("python3 runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "python reader failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for line in [
        "/motions skillopt.Motion 1",
        "/robot/scene foxglove.SceneUpdate 2",
        "/robot/tf foxglove.FrameTransforms 10",
        "/trials skillopt.TrialRecord 4",
        "tf_links 23 original/torso",
    ] {
        assert!(
            stdout.lines().any(|l| l == line),
            "missing {line:?} in:\n{stdout}"
        );
    }
}

/// `skillopt run --mcap`: one motion on exactly its simulated time, nothing else.
#[test]
fn single_motion_file_is_on_simulated_time() {
    let path = tmp_path("single.mcap");
    let links = nao();
    let shapes: Vec<LinkShape> = links.iter().map(|l| l.0.clone()).collect();
    let frames: Vec<(f64, Vec<LinkPose>)> = (0..50)
        .map(|c| {
            let t = 0.02 * f64::from(c);
            (t, poses_at(&links, t))
        })
        .collect();
    let summary = McapLog::write_motion_file(
        &path,
        "trial",
        &shapes,
        frames.iter().map(|(t, p)| (*t, p.as_slice())),
    )
    .unwrap();
    assert_eq!(summary.motions[0].frames, 50);
    let read = read_back(&path);
    let tf = on(&read, TF_TOPIC);
    assert_eq!(tf.len(), 50);
    assert_eq!(
        tf[49].1, 980_000_000,
        "cycle 49 at 0.98 s of simulated time"
    );
    assert!(on(&read, TRIALS_TOPIC).is_empty());
}
