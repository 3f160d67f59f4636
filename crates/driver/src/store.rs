//! The run directory's durable state: `checkpoint.json` (rewritten atomically after
//! every iteration) and `journal.jsonl` (one line per iteration, appended and synced
//! before the checkpoint that counts it).
//!
//! Crash safety: the checkpoint is written to `checkpoint.json.tmp`, synced, renamed
//! over `checkpoint.json`, and the directory is synced, so after a kill -9 or a power
//! loss `checkpoint.json` is either the old or the new one, never a torn file. The
//! checkpoint records how many journal bytes it covers; a resume cuts the journal back
//! to that length (dropping a line of an iteration whose checkpoint never landed).

use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::DriverError;
use super::RunSetup;
use skillopt_output::{IterationRecord, TrialRecord};

/// Layout version of `checkpoint.json`.
pub const CHECKPOINT_FORMAT_VERSION: u32 = 1;
pub const CHECKPOINT_FILE: &str = "checkpoint.json";
pub const JOURNAL_FILE: &str = "journal.jsonl";

/// The best candidate found so far (lowest score; ties keep the earlier one).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BestSoFar {
    pub iteration: u64,
    pub candidate: u32,
    pub score: f64,
    pub measure: Option<f64>,
    pub x: Vec<f64>,
    pub wire: String,
}

/// Everything needed to continue a run as if it had never stopped.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    pub format_version: u32,
    pub setup: RunSetup,
    /// The iteration the resumed run starts with (= iterations completed).
    pub next_iteration: u64,
    /// `AlgorithmState::to_json` after the last completed iteration's `tell`.
    pub algorithm: serde_json::Value,
    pub records: Vec<IterationRecord>,
    pub best: Option<BestSoFar>,
    /// Iterations that improved the best (their motions are in trials.mcap).
    pub improvements: Vec<BestSoFar>,
    /// Trials of completed iterations.
    pub trials_run: u64,
    pub candidates_evaluated: u64,
    /// Wall time of all sessions so far, s.
    pub wall_time_s: f64,
    /// Bytes of `journal.jsonl` that belong to completed iterations.
    pub journal_bytes: u64,
}

/// Writes `bytes` to `path` atomically and durably ([`skillopt_output::write_atomic`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), DriverError> {
    skillopt_output::write_atomic(path, bytes).map_err(|err| DriverError::Io {
        path: path.to_path_buf(),
        err,
    })
}

impl Checkpoint {
    pub fn write(&self, dir: &Path) -> Result<(), DriverError> {
        let mut text = serde_json::to_vec_pretty(self).map_err(|e| DriverError::Checkpoint {
            path: dir.join(CHECKPOINT_FILE),
            message: format!("cannot serialize: {e}"),
        })?;
        text.push(b'\n');
        write_atomic(&dir.join(CHECKPOINT_FILE), &text)
    }

    pub fn read(dir: &Path) -> Result<Checkpoint, DriverError> {
        let path = dir.join(CHECKPOINT_FILE);
        let text = std::fs::read_to_string(&path).map_err(|err| {
            if err.kind() == std::io::ErrorKind::NotFound {
                DriverError::Checkpoint {
                    path: path.clone(),
                    message: "not found: is this a run directory of `skillopt optimize` that finished at least one iteration?".into(),
                }
            } else {
                DriverError::Io {
                    path: path.clone(),
                    err,
                }
            }
        })?;
        let cp: Checkpoint = serde_json::from_str(&text).map_err(|e| DriverError::Checkpoint {
            path: path.clone(),
            message: format!(
                "line {} column {}: expected a checkpoint ({e})",
                e.line(),
                e.column()
            ),
        })?;
        if cp.format_version != CHECKPOINT_FORMAT_VERSION {
            return Err(DriverError::Checkpoint {
                path,
                message: format!(
                    "format_version {} is not supported (expected {CHECKPOINT_FORMAT_VERSION})",
                    cp.format_version
                ),
            });
        }
        Ok(cp)
    }
}

/// One trial in the journal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JournalTrial {
    pub seed: u64,
    pub data_line: String,
    pub failed: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JournalCandidate {
    pub wire: String,
    /// The score the algorithm was told: with robust scoring, of a confirmed candidate, over
    /// its training and confirmation experiments.
    pub score: f64,
    pub trials: Vec<JournalTrial>,
    /// Robust scoring: the score over the training experiments alone, for a confirmed
    /// candidate (absent otherwise, and in journals written before robust scoring).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub training_score: Option<f64>,
    /// Robust scoring: the confirmation experiments (numbered after the training ones).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub confirm: Vec<JournalTrial>,
}

/// One iteration in the journal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JournalEntry {
    pub iteration: u64,
    pub candidates: Vec<JournalCandidate>,
    pub record: IterationRecord,
}

impl JournalEntry {
    /// The iteration's trials as MCAP records, in candidate then experiment order.
    pub fn trial_records(&self) -> impl Iterator<Item = TrialRecord> + '_ {
        self.candidates
            .iter()
            .enumerate()
            .flat_map(move |(c, cand)| {
                cand.trials
                    .iter()
                    .chain(cand.confirm.iter())
                    .enumerate()
                    .map(move |(e, t)| TrialRecord {
                        iteration: self.iteration as u32,
                        candidate: c as u32,
                        experiment: e as u32,
                        seed: t.seed,
                        wire_skill: cand.wire.clone(),
                        data_line: t.data_line.clone(),
                        score: Some(cand.score),
                        failed: t.failed.clone(),
                    })
            })
    }
}

/// Append-only journal of iterations.
pub struct Journal {
    path: PathBuf,
    file: File,
    bytes: u64,
}

impl Journal {
    /// A new, empty journal.
    pub fn create(dir: &Path) -> Result<Journal, DriverError> {
        let path = dir.join(JOURNAL_FILE);
        let file = File::create(&path).map_err(|err| DriverError::Io {
            path: path.clone(),
            err,
        })?;
        Ok(Journal {
            path,
            file,
            bytes: 0,
        })
    }

    /// Opens the journal of a resumed run, cut back to the `bytes` its checkpoint
    /// covers, and returns its entries.
    pub fn reopen(dir: &Path, bytes: u64) -> Result<(Journal, Vec<JournalEntry>), DriverError> {
        let path = dir.join(JOURNAL_FILE);
        let io = |err| DriverError::Io {
            path: path.clone(),
            err,
        };
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .open(&path)
            .map_err(io)?;
        let len = file.metadata().map_err(io)?.len();
        if len < bytes {
            return Err(DriverError::Checkpoint {
                path: path.clone(),
                message: format!(
                    "has {len} bytes but the checkpoint counts {bytes}: the run directory is damaged"
                ),
            });
        }
        file.set_len(bytes).map_err(io)?;
        file.seek(SeekFrom::Start(0)).map_err(io)?;
        let mut entries = Vec::new();
        let reader = BufReader::new((&mut file).take(bytes));
        for (i, line) in reader.lines().enumerate() {
            let line = line.map_err(io)?;
            let entry: JournalEntry =
                serde_json::from_str(&line).map_err(|e| DriverError::Checkpoint {
                    path: path.clone(),
                    message: format!(
                        "line {}: column {}: expected a journal entry ({e})",
                        i + 1,
                        e.column()
                    ),
                })?;
            entries.push(entry);
        }
        file.seek(SeekFrom::End(0)).map_err(io)?;
        Ok((Journal { path, file, bytes }, entries))
    }

    /// Appends one iteration and syncs it to disk; returns the journal's new length.
    pub fn append(&mut self, entry: &JournalEntry) -> Result<u64, DriverError> {
        let mut line = serde_json::to_vec(entry).map_err(|e| DriverError::Checkpoint {
            path: self.path.clone(),
            message: format!("cannot serialize iteration {}: {e}", entry.iteration),
        })?;
        line.push(b'\n');
        let io = |err| DriverError::Io {
            path: self.path.clone(),
            err,
        };
        self.file.write_all(&line).map_err(io)?;
        self.file.sync_data().map_err(io)?;
        self.bytes += line.len() as u64;
        Ok(self.bytes)
    }

    pub fn bytes(&self) -> u64 {
        self.bytes
    }
}
