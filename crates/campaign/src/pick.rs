//! `skillopt pick RUN_DIR`: a finished (or interrupted) run's best-scoring confirmed
//! candidates re-played on fresh seeds, ranked by their mean cost there.
//!
//! Why: robust scoring confirms every would-be new best on fresh experiments, but a run
//! confirms hundreds of candidates, and among them one that falls in 1 trial of 10 passes 32
//! experiments with 3 % luck and becomes the run's best (the winner's curse; session 17's
//! walk-engine runs, docs/experiments.md). Re-playing the run's K best confirmed candidates on
//! seeds none of them was chosen on, and keeping the one with the lowest mean cost there,
//! undoes most of that selection. The figure of the pick on those seeds is itself chosen:
//! validate the kept file on another range before quoting it.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use skillopt_driver::store::{self, Checkpoint, JournalEntry};
use skillopt_net::TrialExecutor;
use skillopt_skills::{Behavior, ExperimentData, wire};

use crate::validate::validate;

/// One re-played candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PickRow {
    pub iteration: u64,
    pub candidate: u32,
    /// The score the run gave it (training and confirmation experiments).
    pub run_score: f64,
    /// Its mean cost under the run's objective over the fresh seeds (lower is better).
    pub fresh_cost: f64,
    /// Fresh experiments neither fallen nor failed.
    pub successes: u32,
    pub seeds: u32,
    /// The run's measure (e.g. forward speed) over the successes, when any.
    pub measure: Option<f64>,
}

/// What `pick` found: the rows best first, and the kept file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PickReport {
    pub run_dir: PathBuf,
    pub seed_base: u64,
    pub rows: Vec<PickRow>,
    /// `RUN_DIR/picked-<skill file>`: the first row's behaviour.
    pub file: PathBuf,
}

/// The confirmed candidates of the journal's completed iterations, best run score first,
/// each wire once (its first, i.e. earliest, appearance at its score).
fn confirmed_candidates(
    run_dir: &Path,
    cp: &Checkpoint,
) -> Result<Vec<(f64, u64, u32, String)>, String> {
    let path = run_dir.join(store::JOURNAL_FILE);
    let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    // Only what the checkpoint covers: a run cut mid-iteration leaves a partial last line.
    let end = (cp.journal_bytes as usize).min(bytes.len());
    let text = std::str::from_utf8(&bytes[..end])
        .map_err(|e| format!("{}: not UTF-8 ({e})", path.display()))?;
    let mut out = Vec::new();
    for (n, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let entry: JournalEntry = serde_json::from_str(line)
            .map_err(|e| format!("{}:{}: not a journal entry: {e}", path.display(), n + 1))?;
        for (c, cand) in entry.candidates.iter().enumerate() {
            if !cand.confirm.is_empty() && cand.score.is_finite() {
                out.push((cand.score, entry.iteration, c as u32, cand.wire.clone()));
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut seen = std::collections::HashSet::new();
    out.retain(|(_, _, _, w)| seen.insert(w.clone()));
    Ok(out)
}

/// Re-plays the run's `top` best confirmed candidates on `seeds` seeds from `seed_base` (the
/// run's scenario and noise, the default physics) with `executor`, ranks them by mean cost
/// and writes the best as `RUN_DIR/picked-<skill file>`.
pub fn pick(
    run_dir: &Path,
    top: usize,
    seeds: u32,
    seed_base: u64,
    threads: usize,
    executor: Arc<dyn TrialExecutor>,
) -> Result<PickReport, String> {
    let cp = Checkpoint::read(run_dir).map_err(|e| e.to_string())?;
    let setup = &cp.setup;
    let config = setup.config().map_err(|e| e.to_string())?;
    let base = Behavior::from_str(&setup.behavior_xml, &setup.behavior_file)
        .map_err(|e| format!("{}: the run's base behaviour: {e}", setup.behavior_file))?;
    let candidates = confirmed_candidates(run_dir, &cp)?;
    if candidates.is_empty() {
        return Err(format!(
            "{}: no confirmed candidates in the journal (a run with [robust] confirm_experiments > 0 has them)",
            run_dir.display()
        ));
    }
    let mut rows = Vec::new();
    let mut behaviors = Vec::new();
    for (run_score, iteration, candidate, w) in candidates.into_iter().take(top.max(1)) {
        let b = wire::decode(&base, &w).map_err(|e| {
            format!(
                "{}: iteration {iteration} candidate {candidate}: {e}",
                run_dir.display()
            )
        })?;
        let name = format!("iteration {iteration} candidate {candidate}");
        let report = validate(
            executor.clone(),
            &b,
            &name,
            setup.scenario,
            seeds,
            seed_base,
            setup.noise,
            threads,
            &[],
        );
        let data: Vec<ExperimentData> = report
            .data
            .iter()
            .map(|l| ExperimentData::from_line(l).map_err(|e| format!("{name}: {l:?}: {e}")))
            .collect::<Result<_, _>>()?;
        rows.push(PickRow {
            iteration,
            candidate,
            run_score,
            fresh_cost: config.objective.mean_cost(&data),
            successes: report.successes,
            seeds,
            measure: report.measure_success.map(|s| s.mean),
        });
        behaviors.push(b);
    }
    let mut order: Vec<usize> = (0..rows.len()).collect();
    order.sort_by(|&a, &b| rows[a].fresh_cost.total_cmp(&rows[b].fresh_cost));
    let best = order[0];
    let r = &rows[best];
    let comment = format!(
        "Picked by skillopt pick from {}: iteration {} candidate {} (run score {}), mean cost {} on {} seeds from {} ({} up), best of the run's {} best confirmed candidates",
        run_dir.display(),
        r.iteration,
        r.candidate,
        r.run_score,
        r.fresh_cost,
        seeds,
        seed_base,
        r.successes,
        rows.len()
    );
    let stem = Path::new(&setup.behavior_file)
        .file_name()
        .map_or_else(|| "skill.xml".into(), |n| n.to_string_lossy().into_owned());
    let file = run_dir.join(format!("picked-{stem}"));
    store::write_atomic(
        &file,
        behaviors[best].to_xml_with_comment(&comment).as_bytes(),
    )
    .map_err(|e| e.to_string())?;
    let rows = order.into_iter().map(|i| rows[i].clone()).collect();
    Ok(PickReport {
        run_dir: run_dir.to_path_buf(),
        seed_base,
        rows,
        file,
    })
}
