//! Test-only helpers shared by the crates' tests: the deterministic stand-in executor
//! ([`MathExecutor`]) and the set-up every test file used to copy (the repository root,
//! fresh temporary directories, a job for executors that ignore it) and the fuzz targets' short and
//! long variants ([`fuzz_targets!`]).
//!
//! A dev-dependency only: no production crate or binary depends on it, so a test executor
//! cannot be reached from the `skillopt` or `skillopt-worker` binaries.

pub mod alloc;
pub mod fuzz;
pub mod math;
pub mod stall;

use std::path::{Path, PathBuf};

pub use math::MathExecutor;
use skillopt_net::JobSpec;
pub use stall::StallingExecutor;

/// The repository root (the workspace's top directory).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("the repository root exists")
}

/// A file under `behaviors/` (e.g. `thesis/original/GetUpBack.xml`).
pub fn behavior_path(rel: &str) -> PathBuf {
    repo_root().join("behaviors").join(rel)
}

/// A fresh, empty directory under the system's temporary directory, unique per call
/// (tag, process id, a counter and the time), removed when dropped.
#[derive(Debug)]
pub struct TempDir(PathBuf);

impl TempDir {
    pub fn new(tag: &str) -> TempDir {
        static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        let dir =
            std::env::temp_dir().join(format!("skillopt-{tag}-{}-{n}-{nanos}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("create a temporary directory");
        TempDir(dir)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }

    pub fn join(&self, rel: impl AsRef<Path>) -> PathBuf {
        self.0.join(rel)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A job for executors that ignore the skill (stand-ins, network tests).
pub fn stand_in_job(job_id: &str) -> JobSpec {
    JobSpec {
        job_id: job_id.into(),
        behavior_xml: String::new(),
        robot_type: 0,
        scenario: "none".into(),
        options: Default::default(),
        extension: serde_json::Value::Null,
    }
}
