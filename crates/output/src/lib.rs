//! What a run leaves behind for a person: `trials.mcap` (every trial plus the robot's
//! motion for Foxglove), the score/measure plots (thesis figures 6.2-6.12), `results.json`,
//! and the progress display while it runs.
//!
//! Everything here takes plain data (no simulator or optimizer types), so the
//! coordinator, `skillopt run` and tests can feed it without building a world.

mod foxglove_json;
pub mod mcap;
pub mod plots;
pub mod progress;
pub mod results;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

pub use self::mcap::{
    LinkPose, LinkShape, McapLog, McapSummary, MotionInfo, ShapeKind, TrialRecord,
};
pub use self::plots::write_progress_plots;
pub use self::progress::{Progress, ProgressMode, RunSummary};
pub use self::results::RunResults;

/// One optimizer iteration as the plots, `results.json` and `/iterations` see it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IterationRecord {
    pub iteration: u32,
    /// Best score found so far (lower is better).
    pub best_score: f64,
    /// Mean score of this iteration's candidates.
    pub mean_score: f64,
    /// The skill's main measure (e.g. the rotation in degrees for a turn) of the best
    /// candidate so far, when the objective has one.
    pub measure: Option<f64>,
    /// Whether this iteration improved on the best score (a red mark in the plots).
    pub improved: bool,
}

/// Errors from writing or reading run outputs. Each names the file involved.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{}: {err}", path.display())]
    Io { path: PathBuf, err: std::io::Error },
    #[error("{}: MCAP: {err}", path.display())]
    Mcap {
        path: PathBuf,
        err: ::mcap::McapError,
    },
    #[error("{}:{line}:{column}: {message}", path.display())]
    Parse {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{}: cannot draw plot: {message}", path.display())]
    Plot { path: PathBuf, message: String },
    #[error("{}: {message}", path.display())]
    Invalid { path: PathBuf, message: String },
}

pub type Result<T, E = OutputError> = std::result::Result<T, E>;

/// Writes `bytes` to `path` atomically and durably: a temporary file next to it
/// (`<name>.tmp`), fsync, rename over `path`, fsync of the directory (so the rename itself
/// survives a power cut). A run killed mid-write leaves the previous file intact. The
/// workspace's one such helper (checkpoints, results.json, the campaign's records).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let mut tmp_name = path.as_os_str().to_owned();
    tmp_name.push(".tmp");
    let tmp = PathBuf::from(tmp_name);
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)?;
    if let Some(dir) = path.parent() {
        // Not every platform can open a directory; the rename is done either way.
        let dir = if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        };
        if let Ok(d) = std::fs::File::open(dir) {
            let _ = d.sync_all();
        }
    }
    Ok(())
}

pub(crate) fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |err| OutputError::Io {
        path: path.to_path_buf(),
        err,
    }
}
