//! `results.json`: what a finished (or interrupted) run found, in one file a script can
//! read: the config it ran, its seeds, the per-iteration best and mean scores and
//! measures, and how long it took.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{IterationRecord, OutputError, Result, io_err};

/// Version of the `results.json` layout; bumped on incompatible changes.
pub const RESULTS_FORMAT_VERSION: u32 = 1;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResults {
    pub format_version: u32,
    /// The run's configuration as the optimizer parsed it (TOML turned into JSON).
    pub config: serde_json::Value,
    /// The seeds the run used, the run seed first (experiment seeds derive from it).
    pub seeds: Vec<u64>,
    /// Name of the skill's main measure (e.g. "rotation (deg)"), if the objective has one.
    pub measure_name: Option<String>,
    pub iterations: Vec<IterationRecord>,
    /// Best score over the run (lower is better) and the iteration that reached it.
    pub best_score: Option<f64>,
    pub best_iteration: Option<u32>,
    pub wall_time_s: f64,
    pub trials_run: u64,
    pub trials_per_s: f64,
}

impl RunResults {
    /// Builds the results; best score/iteration and trials/s are derived so they cannot
    /// disagree with the per-iteration data.
    pub fn new(
        config: serde_json::Value,
        seeds: Vec<u64>,
        measure_name: Option<String>,
        iterations: Vec<IterationRecord>,
        wall_time_s: f64,
        trials_run: u64,
    ) -> RunResults {
        let best = iterations
            .iter()
            .filter(|r| r.best_score.is_finite())
            .min_by(|a, b| a.best_score.total_cmp(&b.best_score));
        let trials_per_s = if wall_time_s > 0.0 {
            trials_run as f64 / wall_time_s
        } else {
            0.0
        };
        RunResults {
            format_version: RESULTS_FORMAT_VERSION,
            config,
            seeds,
            measure_name,
            best_score: best.map(|r| r.best_score),
            best_iteration: best.map(|r| r.iteration),
            iterations,
            wall_time_s,
            trials_run,
            trials_per_s,
        }
    }

    /// Writes pretty-printed JSON with [`crate::write_atomic`], so a run killed mid-write
    /// leaves the previous `results.json` intact.
    pub fn write(&self, path: &Path) -> Result<()> {
        self.check_finite(path)?;
        let mut text = serde_json::to_string_pretty(self).map_err(|e| OutputError::Invalid {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        text.push('\n');
        crate::write_atomic(path, text.as_bytes()).map_err(io_err(path))
    }

    /// Reads `results.json`; a malformed file is reported with its line and column.
    pub fn read(path: &Path) -> Result<RunResults> {
        let text = std::fs::read_to_string(path).map_err(io_err(path))?;
        let results: RunResults = serde_json::from_str(&text).map_err(|e| OutputError::Parse {
            path: path.to_path_buf(),
            line: e.line(),
            column: e.column(),
            message: format!("expected results.json ({e})"),
        })?;
        if results.format_version != RESULTS_FORMAT_VERSION {
            return Err(OutputError::Invalid {
                path: path.to_path_buf(),
                message: format!(
                    "format_version {} is not supported (expected {RESULTS_FORMAT_VERSION})",
                    results.format_version
                ),
            });
        }
        Ok(results)
    }

    /// JSON has no NaN or infinity (serde_json would write `null` and fail to read it
    /// back), so refuse them with the field that holds one.
    fn check_finite(&self, path: &Path) -> Result<()> {
        let bad = |what: String| OutputError::Invalid {
            path: path.to_path_buf(),
            message: format!("{what} is not finite; results.json can only hold finite numbers"),
        };
        if !self.wall_time_s.is_finite() {
            return Err(bad("wall_time_s".into()));
        }
        if !self.trials_per_s.is_finite() {
            return Err(bad("trials_per_s".into()));
        }
        for r in &self.iterations {
            if !r.best_score.is_finite() {
                return Err(bad(format!("iteration {} best_score", r.iteration)));
            }
            if !r.mean_score.is_finite() {
                return Err(bad(format!("iteration {} mean_score", r.iteration)));
            }
            if r.measure.is_some_and(|m| !m.is_finite()) {
                return Err(bad(format!("iteration {} measure", r.iteration)));
            }
        }
        Ok(())
    }
}
