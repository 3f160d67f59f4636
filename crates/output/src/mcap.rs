//! `trials.mcap`: every trial of a run, and the robot's motion for the original skill and
//! each new best, in one zstd-compressed MCAP file that Foxglove opens directly.
//!
//! Topics (all `json` messages with `jsonschema` schemas):
//!
//! | topic | schema | one message per |
//! |---|---|---|
//! | `/trials` | `skillopt.TrialRecord` | trial (candidate x experiment) |
//! | `/iterations` | `skillopt.Iteration` | optimizer iteration |
//! | `/motions` | `skillopt.Motion` | recorded motion (where it sits on the timeline) |
//! | `/robot/tf` | `foxglove.FrameTransforms` | simulation cycle of a recorded motion: `world` -> each link |
//! | `/robot/scene` | `foxglove.SceneUpdate` | start of a motion (one frame-locked entity per link) and its end (deletions) |
//!
//! **Timeline.** MCAP log times are nanoseconds on one timeline that replays the run: each
//! trial and iteration record advances it by [`RECORD_TICK_NS`], and each motion occupies
//! its own stretch, `start + time_s` for its cycles, so motions never overlap and Foxglove
//! plays them one after the other in the order they were found. A file that starts with a
//! motion (the usual case: the original skill first, or `skillopt run --mcap`) has that
//! motion on exactly its simulated time. Each motion's frames are prefixed with its label
//! (`original/torso`, `best-iter-12/rthigh`), all children of `world`.
//!
//! Why hand-written JSON rather than the `foxglove` SDK crate or protobuf: the `mcap` crate
//! is already ours; JSON needs no generated code or descriptor sets, stays readable by any
//! MCAP reader without protobuf support (the Python reader decodes it with `json.loads`),
//! and the SDK's global-context channel model and extra dependency tree buy nothing for a
//! file written by one owner. The size budget (thesis-scale run < 200 MB) holds with JSON
//! under zstd; see `tests/output_mcap.rs`.

use std::collections::{BTreeMap, HashSet};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use serde_json::json;

use super::foxglove_json as fg;
use super::{IterationRecord, OutputError, Result, io_err};

/// Timeline step of each `/trials` or `/iterations` record: 1 ms, so a thesis-scale run
/// (42,000 trials) spans 42 s of timeline plus its motions.
pub const RECORD_TICK_NS: u64 = 1_000_000;
/// Pause on the timeline between the end of one motion and the start of the next.
pub const MOTION_GAP_NS: u64 = 500_000_000;
/// Parent frame of every link frame; the 3D panel's display frame.
pub const WORLD_FRAME: &str = "world";

pub const TRIALS_TOPIC: &str = "/trials";
pub const ITERATIONS_TOPIC: &str = "/iterations";
pub const MOTIONS_TOPIC: &str = "/motions";
pub const TF_TOPIC: &str = "/robot/tf";
pub const SCENE_TOPIC: &str = "/robot/scene";

pub const TRIAL_SCHEMA: &str = "skillopt.TrialRecord";
pub const ITERATION_SCHEMA: &str = "skillopt.Iteration";
pub const MOTION_SCHEMA: &str = "skillopt.Motion";

/// Geometry of one robot body, in its own link frame (centred on the body).
#[derive(Debug, Clone, PartialEq)]
pub struct LinkShape {
    pub name: String,
    pub kind: ShapeKind,
}

/// A link's primitive: the simulator's own geometry type (full sizes in metres; a capsule's
/// `length_m` is its cylinder part along the link's z, capped by two half-spheres, as
/// SimSpark's and rapier's capsules).
pub use skillopt_sim::Geometry as ShapeKind;

/// One link's pose in the world at one cycle: (index into the motion's shapes, position
/// in metres, orientation quaternion in x, y, z, w order).
pub type LinkPose = (usize, [f64; 3], [f64; 4]);

/// One trial: one candidate of one iteration run on one experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    pub iteration: u32,
    /// Index of the candidate within its iteration.
    pub candidate: u32,
    /// Index of the experiment (scenario) within the objective.
    pub experiment: u32,
    pub seed: u64,
    /// The candidate's decision values as the thesis's space-delimited wire string.
    pub wire_skill: String,
    /// The experiment-data line the trial returned (`time fall xdist ydist direction bdistx bdisty`).
    pub data_line: String,
    /// The candidate's score (lower is better) once known.
    pub score: Option<f64>,
    /// Why the trial failed (divergence, timeout, lost worker), if it did.
    pub failed: Option<String>,
}

/// What `finish` wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct McapSummary {
    pub path: PathBuf,
    pub file_bytes: u64,
    pub trial_records: u64,
    pub iteration_records: u64,
    pub motions: Vec<MotionInfo>,
}

/// Where one recorded motion sits on the file's timeline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotionInfo {
    pub label: String,
    pub start_ns: u64,
    /// Log time of its last frame (equal to `start_ns` if it has none).
    pub end_ns: u64,
    pub frames: u64,
}

#[derive(Serialize)]
struct TrialMessage<'a> {
    iteration: u32,
    candidate: u32,
    experiment: u32,
    seed: u64,
    wire_skill: &'a str,
    data_line: &'a str,
    /// `data_line` as numbers (empty when it does not parse), so that Foxglove's Plot
    /// panel can address `/trials.experiment_data[2]`.
    experiment_data: Vec<f64>,
    score: Option<f64>,
    failed: Option<&'a str>,
}

#[derive(Serialize)]
struct MotionMessage<'a> {
    label: &'a str,
    frame_prefix: String,
    start_time: fg::Time,
    links: Vec<&'a str>,
}

struct OpenMotion {
    label: String,
    start_ns: u64,
    /// `label/link` for each shape, made once so frames do not format strings.
    frame_ids: Vec<String>,
    last_time_s: Option<f64>,
    last_ns: u64,
    frames: u64,
}

/// Per-channel ids and sequence numbers.
struct ChannelIds {
    trials: u16,
    iterations: u16,
    motions: u16,
    tf: u16,
    scene: u16,
}

/// Writer of `trials.mcap`. Call [`McapLog::finish`] at the end: it closes the open
/// motion and writes the summary and indexes that readers seek with.
pub struct McapLog {
    path: PathBuf,
    writer: ::mcap::Writer<BufWriter<File>>,
    channels: ChannelIds,
    sequences: BTreeMap<u16, u32>,
    /// Next free log time on the timeline.
    cursor_ns: u64,
    motion: Option<OpenMotion>,
    labels_used: HashSet<String>,
    motions: Vec<MotionInfo>,
    trial_records: u64,
    iteration_records: u64,
    scratch: Vec<u8>,
}

fn mcap_err(path: &Path) -> impl FnOnce(::mcap::McapError) -> OutputError + '_ {
    move |err| OutputError::Mcap {
        path: path.to_path_buf(),
        err,
    }
}

fn own_schema(title: &str, properties: serde_json::Value) -> Vec<u8> {
    serde_json::to_vec(&json!({"title": title, "type": "object", "properties": properties}))
        .expect("a json! value always serialises")
}

fn secs_to_ns(time_s: f64) -> u64 {
    (time_s * 1e9).round() as u64
}

fn parse_numbers(line: &str) -> Vec<f64> {
    let parsed: std::result::Result<Vec<f64>, _> =
        line.split_whitespace().map(str::parse::<f64>).collect();
    match parsed {
        Ok(values) if values.iter().all(|v| v.is_finite()) => values,
        _ => Vec::new(),
    }
}

/// Link colours: the original skill in blue-grey, new bests in orange, so a viewer tells
/// them apart at a glance.
fn link_color(label: &str) -> fg::Color {
    if label == "original" {
        fg::Color {
            r: 0.45,
            g: 0.6,
            b: 0.85,
            a: 1.0,
        }
    } else {
        fg::Color {
            r: 0.95,
            g: 0.55,
            b: 0.2,
            a: 1.0,
        }
    }
}

fn at_origin() -> fg::Pose {
    fg::Pose {
        position: fg::Vector3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
        orientation: fg::Quaternion::IDENTITY,
    }
}

fn shape_entity<'a>(
    shape: &'a LinkShape,
    frame_id: &'a str,
    label: &'a str,
    time: fg::Time,
) -> fg::SceneEntity<'a> {
    let color = link_color(label);
    let mut cubes = Vec::new();
    let mut spheres = Vec::new();
    let mut cylinders = Vec::new();
    match shape.kind {
        ShapeKind::Box { size_m } => cubes.push(fg::CubePrimitive {
            pose: at_origin(),
            size: fg::Vector3 {
                x: size_m[0],
                y: size_m[1],
                z: size_m[2],
            },
            color,
        }),
        ShapeKind::Sphere { radius_m } => {
            let d = 2.0 * radius_m;
            spheres.push(fg::SpherePrimitive {
                pose: at_origin(),
                size: fg::Vector3 { x: d, y: d, z: d },
                color,
            })
        }
        ShapeKind::Capsule { radius_m, length_m } => {
            // Foxglove has no capsule primitive: a z-axis cylinder plus two end spheres.
            let d = 2.0 * radius_m;
            cylinders.push(fg::CylinderPrimitive {
                pose: at_origin(),
                size: fg::Vector3 {
                    x: d,
                    y: d,
                    z: length_m,
                },
                bottom_scale: 1.0,
                top_scale: 1.0,
                color,
            });
            for z in [-0.5 * length_m, 0.5 * length_m] {
                let mut pose = at_origin();
                pose.position.z = z;
                spheres.push(fg::SpherePrimitive {
                    pose,
                    size: fg::Vector3 { x: d, y: d, z: d },
                    color,
                });
            }
        }
    }
    fg::SceneEntity {
        timestamp: time,
        frame_id,
        id: frame_id,
        lifetime: fg::Duration { sec: 0, nsec: 0 },
        frame_locked: true,
        metadata: vec![
            fg::KeyValuePair {
                key: "motion",
                value: label,
            },
            fg::KeyValuePair {
                key: "link",
                value: &shape.name,
            },
        ],
        arrows: [],
        cubes,
        spheres,
        cylinders,
        lines: [],
        triangles: [],
        texts: [],
        models: [],
    }
}

fn check_shape(shape: &LinkShape) -> std::result::Result<(), String> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let ok = match shape.kind {
        ShapeKind::Box { size_m } => size_m.iter().all(|&s| positive(s)),
        ShapeKind::Sphere { radius_m } => positive(radius_m),
        ShapeKind::Capsule { radius_m, length_m } => {
            positive(radius_m) && length_m.is_finite() && length_m >= 0.0
        }
    };
    if shape.name.is_empty() || shape.name.contains('/') {
        return Err(format!(
            "link name {:?} must be non-empty and contain no '/'",
            shape.name
        ));
    }
    if !ok {
        return Err(format!(
            "link {:?}: shape {:?} needs finite positive sizes",
            shape.name, shape.kind
        ));
    }
    Ok(())
}

impl McapLog {
    /// Creates (or truncates) `path` and writes the header, schemas and channels.
    pub fn create(path: impl AsRef<Path>) -> Result<McapLog> {
        let path = path.as_ref().to_path_buf();
        let file = File::create(&path).map_err(io_err(&path))?;
        let options = ::mcap::WriteOptions::new()
            .compression(Some(::mcap::Compression::Zstd))
            .profile("")
            // No extra compression threads: on a shared machine the cores belong to the
            // workers running trials, and 1 MiB chunks compress fast enough on one.
            .compression_threads(0);
        let mut writer = options
            .create(BufWriter::new(file))
            .map_err(mcap_err(&path))?;

        let trials_schema = own_schema(
            TRIAL_SCHEMA,
            json!({
                "iteration": {"type": "integer"},
                "candidate": {"type": "integer", "description": "candidate index within the iteration"},
                "experiment": {"type": "integer", "description": "experiment index within the objective"},
                "seed": {"type": "integer"},
                "wire_skill": {"type": "string", "description": "decision values, thesis wire format"},
                "data_line": {"type": "string", "description": "time fall xdist ydist direction bdistx bdisty"},
                "experiment_data": {"type": "array", "items": {"type": "number"}},
                "score": {"type": ["number", "null"], "description": "lower is better"},
                "failed": {"type": ["string", "null"]}
            }),
        );
        let iteration_schema = own_schema(
            ITERATION_SCHEMA,
            json!({
                "iteration": {"type": "integer"},
                "best_score": {"type": "number"},
                "mean_score": {"type": "number"},
                "measure": {"type": ["number", "null"]},
                "improved": {"type": "boolean"}
            }),
        );
        let motion_schema = own_schema(
            MOTION_SCHEMA,
            json!({
                "label": {"type": "string"},
                "frame_prefix": {"type": "string"},
                "start_time": {"type": "object", "title": "time",
                    "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
                "links": {"type": "array", "items": {"type": "string"}}
            }),
        );

        let mut channel = |schema_name: &str, schema: &[u8], topic: &str| -> Result<u16> {
            let schema_id = writer
                .add_schema(schema_name, "jsonschema", schema)
                .map_err(mcap_err(&path))?;
            writer
                .add_channel(schema_id, topic, "json", &BTreeMap::new())
                .map_err(mcap_err(&path))
        };
        let channels = ChannelIds {
            trials: channel(TRIAL_SCHEMA, &trials_schema, TRIALS_TOPIC)?,
            iterations: channel(ITERATION_SCHEMA, &iteration_schema, ITERATIONS_TOPIC)?,
            motions: channel(MOTION_SCHEMA, &motion_schema, MOTIONS_TOPIC)?,
            tf: channel(
                fg::FRAME_TRANSFORMS,
                &fg::frame_transforms_schema(),
                TF_TOPIC,
            )?,
            scene: channel(fg::SCENE_UPDATE, &fg::scene_update_schema(), SCENE_TOPIC)?,
        };
        Ok(McapLog {
            path,
            writer,
            channels,
            sequences: BTreeMap::new(),
            cursor_ns: 0,
            motion: None,
            labels_used: HashSet::new(),
            motions: Vec::new(),
            trial_records: 0,
            iteration_records: 0,
            scratch: Vec::with_capacity(16 * 1024),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    fn invalid(&self, message: String) -> OutputError {
        OutputError::Invalid {
            path: self.path.clone(),
            message,
        }
    }

    /// Writes `self.scratch` as one message.
    fn write_scratch(&mut self, channel_id: u16, log_time_ns: u64) -> Result<()> {
        let sequence = self.sequences.entry(channel_id).or_insert(0);
        *sequence = sequence.wrapping_add(1);
        let header = ::mcap::records::MessageHeader {
            channel_id,
            sequence: *sequence,
            log_time: log_time_ns,
            publish_time: log_time_ns,
        };
        self.writer
            .write_to_known_channel(&header, &self.scratch)
            .map_err(mcap_err(&self.path))
    }

    fn write_json<T: Serialize>(
        &mut self,
        channel_id: u16,
        log_time_ns: u64,
        value: &T,
    ) -> Result<()> {
        self.scratch.clear();
        serde_json::to_writer(&mut self.scratch, value).map_err(|e| self.invalid(e.to_string()))?;
        self.write_scratch(channel_id, log_time_ns)
    }

    /// Logs one trial on `/trials` at the next timeline tick. A non-finite score is
    /// written as `null`.
    pub fn log_trial_record(&mut self, record: &TrialRecord) -> Result<()> {
        let message = TrialMessage {
            iteration: record.iteration,
            candidate: record.candidate,
            experiment: record.experiment,
            seed: record.seed,
            wire_skill: &record.wire_skill,
            data_line: &record.data_line,
            experiment_data: parse_numbers(&record.data_line),
            score: record.score.filter(|s| s.is_finite()),
            failed: record.failed.as_deref(),
        };
        let t = self.cursor_ns;
        self.write_json(self.channels.trials, t, &message)?;
        self.cursor_ns += RECORD_TICK_NS;
        self.trial_records += 1;
        Ok(())
    }

    /// Logs one iteration's summary on `/iterations` at the next timeline tick.
    pub fn log_iteration(&mut self, record: &IterationRecord) -> Result<()> {
        if !record.best_score.is_finite() || !record.mean_score.is_finite() {
            return Err(self.invalid(format!(
                "iteration {}: scores must be finite (best {}, mean {})",
                record.iteration, record.best_score, record.mean_score
            )));
        }
        let t = self.cursor_ns;
        let record = IterationRecord {
            measure: record.measure.filter(|m| m.is_finite()),
            ..record.clone()
        };
        self.write_json(self.channels.iterations, t, &record)?;
        self.cursor_ns += RECORD_TICK_NS;
        self.iteration_records += 1;
        Ok(())
    }

    /// Starts a recorded motion: ends the previous one, places this one on the
    /// timeline, and logs one frame-locked `SceneUpdate` entity per link (`label/link`).
    /// `label` (e.g. `original`, `best-iter-12`) must be new to this file, non-empty and
    /// free of `/` and whitespace.
    pub fn begin_motion(&mut self, label: &str, shapes: &[LinkShape]) -> Result<()> {
        if label.is_empty() || label.contains('/') || label.chars().any(char::is_whitespace) {
            return Err(self.invalid(format!(
                "motion label {label:?} must be non-empty without '/' or spaces"
            )));
        }
        if self.labels_used.contains(label) {
            return Err(self.invalid(format!(
                "motion label {label:?} was already used in this file"
            )));
        }
        if shapes.is_empty() {
            return Err(self.invalid(format!("motion {label:?} has no link shapes")));
        }
        let mut names = HashSet::new();
        for shape in shapes {
            check_shape(shape).map_err(|m| self.invalid(format!("motion {label:?}: {m}")))?;
            if !names.insert(shape.name.as_str()) {
                return Err(self.invalid(format!(
                    "motion {label:?}: link name {:?} appears twice",
                    shape.name
                )));
            }
        }
        self.end_motion()?;

        // A file's first motion keeps its simulated time exactly; later ones follow a gap.
        let start_ns = if self.cursor_ns == 0 {
            0
        } else {
            self.cursor_ns + MOTION_GAP_NS
        };
        let frame_ids: Vec<String> = shapes
            .iter()
            .map(|s| format!("{label}/{}", s.name))
            .collect();
        let time = fg::Time::from_ns(start_ns);

        let info = MotionMessage {
            label,
            frame_prefix: format!("{label}/"),
            start_time: time,
            links: shapes.iter().map(|s| s.name.as_str()).collect(),
        };
        self.write_json(self.channels.motions, start_ns, &info)?;

        let update = fg::SceneUpdate {
            deletions: Vec::new(),
            entities: shapes
                .iter()
                .zip(&frame_ids)
                .map(|(shape, frame_id)| shape_entity(shape, frame_id, label, time))
                .collect(),
        };
        self.scratch.clear();
        serde_json::to_writer(&mut self.scratch, &update)
            .map_err(|e| self.invalid(e.to_string()))?;
        self.write_scratch(self.channels.scene, start_ns)?;

        self.labels_used.insert(label.to_string());
        self.motion = Some(OpenMotion {
            label: label.to_string(),
            start_ns,
            frame_ids,
            last_time_s: None,
            last_ns: start_ns,
            frames: 0,
        });
        self.cursor_ns = start_ns + RECORD_TICK_NS;
        Ok(())
    }

    /// Logs one cycle of the open motion as a `FrameTransforms` message (`world` -> each
    /// posed link). `time_s` is the simulated time since the motion's start and must not
    /// go backwards; each pose names a link by its index in `begin_motion`'s shapes.
    pub fn log_motion_frame(&mut self, time_s: f64, poses: &[LinkPose]) -> Result<()> {
        let Some(motion) = self.motion.as_ref() else {
            return Err(self.invalid("log_motion_frame before begin_motion".to_string()));
        };
        if !time_s.is_finite() || time_s < 0.0 {
            return Err(self.invalid(format!(
                "motion {:?}: time {time_s} s must be finite and >= 0",
                motion.label
            )));
        }
        if let Some(last) = motion.last_time_s
            && time_s < last
        {
            return Err(self.invalid(format!(
                "motion {:?}: time went backwards ({time_s} s after {last} s)",
                motion.label
            )));
        }
        let log_ns = motion.start_ns + secs_to_ns(time_s);
        let time = fg::Time::from_ns(log_ns);
        let mut transforms = Vec::with_capacity(poses.len());
        for &(link, position, q) in poses {
            let Some(frame_id) = motion.frame_ids.get(link) else {
                return Err(self.invalid(format!(
                    "motion {:?}: link index {link} out of range (it has {} links)",
                    motion.label,
                    motion.frame_ids.len()
                )));
            };
            if position.iter().chain(q.iter()).any(|v| !v.is_finite()) {
                return Err(self.invalid(format!(
                    "motion {:?} at {time_s} s: link {frame_id} has a non-finite pose",
                    motion.label
                )));
            }
            transforms.push(fg::FrameTransform {
                timestamp: time,
                parent_frame_id: WORLD_FRAME,
                child_frame_id: frame_id,
                translation: fg::Vector3 {
                    x: position[0],
                    y: position[1],
                    z: position[2],
                },
                rotation: fg::Quaternion {
                    x: q[0],
                    y: q[1],
                    z: q[2],
                    w: q[3],
                },
            });
        }
        self.scratch.clear();
        serde_json::to_writer(&mut self.scratch, &fg::FrameTransforms { transforms }).map_err(
            |e| OutputError::Invalid {
                path: self.path.clone(),
                message: e.to_string(),
            },
        )?;
        self.write_scratch(self.channels.tf, log_ns)?;

        let motion = self.motion.as_mut().expect("checked above");
        motion.last_time_s = Some(time_s);
        motion.last_ns = log_ns;
        motion.frames += 1;
        self.cursor_ns = self.cursor_ns.max(log_ns + RECORD_TICK_NS);
        Ok(())
    }

    /// Ends the open motion, if any: its entities are deleted just after its last frame,
    /// so the next motion's robot is not drawn on top of it. `begin_motion` and `finish`
    /// call this themselves.
    pub fn end_motion(&mut self) -> Result<()> {
        let Some(motion) = self.motion.take() else {
            return Ok(());
        };
        let delete_ns = motion.last_ns + RECORD_TICK_NS;
        let time = fg::Time::from_ns(delete_ns);
        let update = fg::SceneUpdate {
            deletions: motion
                .frame_ids
                .iter()
                .map(|id| fg::SceneEntityDeletion {
                    timestamp: time,
                    kind: fg::DELETE_MATCHING_ID,
                    id,
                })
                .collect(),
            entities: Vec::new(),
        };
        self.scratch.clear();
        serde_json::to_writer(&mut self.scratch, &update)
            .map_err(|e| self.invalid(e.to_string()))?;
        // The cursor already stands at or after `delete_ns` (each frame moves it one tick
        // past itself), so the deletion needs no room of its own on the timeline.
        self.write_scratch(self.channels.scene, delete_ns)?;
        self.motions.push(MotionInfo {
            label: motion.label,
            start_ns: motion.start_ns,
            end_ns: motion.last_ns,
            frames: motion.frames,
        });
        Ok(())
    }

    /// Writes a file holding one motion and nothing else (`skillopt run ... --mcap FILE`):
    /// `frames` are (simulated time in s, poses) per cycle.
    pub fn write_motion_file<'p>(
        path: impl AsRef<Path>,
        label: &str,
        shapes: &[LinkShape],
        frames: impl IntoIterator<Item = (f64, &'p [LinkPose])>,
    ) -> Result<McapSummary> {
        let mut log = McapLog::create(path)?;
        log.begin_motion(label, shapes)?;
        for (time_s, poses) in frames {
            log.log_motion_frame(time_s, poses)?;
        }
        log.finish()
    }

    /// Closes the current chunk and hands it to the OS, so everything logged so far
    /// survives a crash of this process (not of the machine: no fsync). A file cut off
    /// later has no summary: streaming readers read its complete chunks, indexed readers
    /// refuse it. The driver does not resume a file: a resumed run writes a fresh
    /// trials.mcap from its journal.
    pub fn flush(&mut self) -> Result<()> {
        self.writer.flush().map_err(mcap_err(&self.path))
    }

    /// Labels of the motions logged so far (ended or open), in order.
    pub fn motion_labels(&self) -> Vec<String> {
        let mut labels: Vec<String> = self.motions.iter().map(|m| m.label.clone()).collect();
        labels.extend(self.motion.as_ref().map(|m| m.label.clone()));
        labels
    }

    /// Ends the open motion, writes a `skillopt.motions` metadata record (label ->
    /// timeline start/end and frame count), the summary and the footer.
    pub fn finish(mut self) -> Result<McapSummary> {
        self.end_motion()?;
        let metadata = ::mcap::records::Metadata {
            name: "skillopt.motions".to_string(),
            metadata: self
                .motions
                .iter()
                .map(|m| {
                    (
                        m.label.clone(),
                        format!(
                            "start_s={:.3} end_s={:.3} frames={}",
                            m.start_ns as f64 * 1e-9,
                            m.end_ns as f64 * 1e-9,
                            m.frames
                        ),
                    )
                })
                .collect(),
        };
        self.writer
            .write_metadata(&metadata)
            .map_err(mcap_err(&self.path))?;
        self.writer.finish().map_err(mcap_err(&self.path))?;
        // Dropping the writer flushes the BufWriter; size is read from the file itself.
        let McapLog {
            path,
            writer,
            motions,
            trial_records,
            iteration_records,
            ..
        } = self;
        let mut inner = writer.into_inner();
        std::io::Write::flush(&mut inner).map_err(io_err(&path))?;
        drop(inner);
        let file_bytes = std::fs::metadata(&path).map_err(io_err(&path))?.len();
        Ok(McapSummary {
            path,
            file_bytes,
            trial_records,
            iteration_records,
            motions,
        })
    }
}
