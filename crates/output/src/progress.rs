//! The run's progress display: an indicatif bar (iteration, trials/s, best score, ETA)
//! when stderr is a terminal, plain log lines every few iterations otherwise (CI, Slurm
//! logs, pipes), and a one-paragraph summary at the end.

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::RunResults;

/// How progress is shown.
pub enum ProgressMode {
    /// An indicatif bar on this draw target (normally stderr).
    Bar(ProgressDrawTarget),
    /// One line every `every_iterations` iterations (and on the first and last) to `out`.
    Lines {
        every_iterations: u64,
        out: Box<dyn Write + Send>,
    },
    /// Nothing until the summary, which still goes to `out`.
    Quiet { out: Box<dyn Write + Send> },
}

/// The state after an iteration, as the coordinator knows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProgressUpdate {
    /// Iterations finished so far (1 after the first).
    pub iterations_done: u64,
    /// Best score so far (lower is better), if any trial has scored.
    pub best_score: Option<f64>,
    /// Trials finished so far in this process (for trials/s).
    pub trials_done: u64,
}

/// What the summary reports.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    pub iterations: u64,
    pub trials_run: u64,
    pub wall_time_s: f64,
    pub best_score: Option<f64>,
    pub best_iteration: Option<u32>,
    /// Where the outputs are (the run directory), if any.
    pub out_dir: Option<PathBuf>,
}

impl RunSummary {
    pub fn from_results(results: &RunResults, out_dir: Option<PathBuf>) -> RunSummary {
        RunSummary {
            iterations: results.iterations.len() as u64,
            trials_run: results.trials_run,
            wall_time_s: results.wall_time_s,
            best_score: results.best_score,
            best_iteration: results.best_iteration,
            out_dir,
        }
    }

    pub fn render(&self) -> String {
        let rate = if self.wall_time_s > 0.0 {
            self.trials_run as f64 / self.wall_time_s
        } else {
            0.0
        };
        let mut text = format!(
            "done: {} iterations, {} trials in {} ({rate:.1} trials/s)",
            self.iterations,
            self.trials_run,
            format_hms(Duration::from_secs_f64(self.wall_time_s.max(0.0)))
        );
        match (self.best_score, self.best_iteration) {
            (Some(score), Some(iteration)) => {
                text.push_str(&format!("; best score {score:.6} at iteration {iteration}"))
            }
            (Some(score), None) => text.push_str(&format!("; best score {score:.6}")),
            _ => text.push_str("; no trial scored"),
        }
        if let Some(dir) = &self.out_dir {
            text.push_str(&format!("\noutputs in {}", dir.display()));
        }
        text
    }
}

fn format_hms(d: Duration) -> String {
    let s = d.as_secs();
    format!("{:02}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60)
}

fn format_score(score: Option<f64>) -> String {
    score.map_or_else(|| "-".to_string(), |s| format!("{s:.6}"))
}

pub struct Progress {
    total_iterations: u64,
    started: Instant,
    bar: Option<ProgressBar>,
    lines: Option<(u64, Box<dyn Write + Send>)>,
    quiet_out: Option<Box<dyn Write + Send>>,
}

impl Progress {
    /// Bar on stderr if it is a terminal (and `TERM` is not `dumb`), else a log line about
    /// every 5 % of the run (at least every iteration, at most every 50).
    pub fn new(total_iterations: u64) -> Progress {
        let term_dumb = std::env::var("TERM").is_ok_and(|t| t == "dumb");
        let mode = if std::io::stderr().is_terminal() && !term_dumb {
            ProgressMode::Bar(ProgressDrawTarget::stderr())
        } else {
            ProgressMode::Lines {
                every_iterations: (total_iterations / 20).clamp(1, 50),
                out: Box::new(std::io::stderr()),
            }
        };
        Progress::with_mode(total_iterations, mode)
    }

    pub fn with_mode(total_iterations: u64, mode: ProgressMode) -> Progress {
        let mut progress = Progress {
            total_iterations,
            started: Instant::now(),
            bar: None,
            lines: None,
            quiet_out: None,
        };
        match mode {
            ProgressMode::Bar(target) => {
                let bar = ProgressBar::with_draw_target(Some(total_iterations), target);
                bar.set_style(
                    ProgressStyle::with_template(
                        "{spinner} [{elapsed_precise}] {bar:30} iteration {pos}/{len} | {msg} | ETA {eta}",
                    )
                    .expect("the template is fixed and valid")
                    .progress_chars("=> "),
                );
                bar.set_message("best - | 0.0 trials/s");
                progress.bar = Some(bar);
            }
            ProgressMode::Lines {
                every_iterations,
                out,
            } => progress.lines = Some((every_iterations.max(1), out)),
            ProgressMode::Quiet { out } => progress.quiet_out = Some(out),
        }
        progress
    }

    /// Reports an iteration, timed from when this `Progress` was made.
    pub fn update(&mut self, update: &ProgressUpdate) {
        let elapsed = self.started.elapsed();
        self.update_at(update, elapsed);
    }

    /// Reports an iteration as of `elapsed` since the start (deterministic for tests and
    /// for resumed runs that carry their earlier wall time).
    pub fn update_at(&mut self, update: &ProgressUpdate, elapsed: Duration) {
        let secs = elapsed.as_secs_f64();
        let rate = if secs > 0.0 {
            update.trials_done as f64 / secs
        } else {
            0.0
        };
        let best = format_score(update.best_score);
        if let Some(bar) = &self.bar {
            bar.set_position(update.iterations_done);
            bar.set_message(format!("best {best} | {rate:.1} trials/s"));
        }
        if let Some((every, out)) = &mut self.lines {
            let done = update.iterations_done;
            let due = done == 1 || done.is_multiple_of(*every) || done >= self.total_iterations;
            if due {
                let eta = if done > 0 && done < self.total_iterations {
                    let per_iteration = secs / done as f64;
                    format_hms(Duration::from_secs_f64(
                        per_iteration * (self.total_iterations - done) as f64,
                    ))
                } else {
                    format_hms(Duration::ZERO)
                };
                // A failed write to the log must not stop the run.
                let _ = writeln!(
                    out,
                    "iteration {done}/{total} | best {best} | {rate:.1} trials/s | elapsed {elapsed} | ETA {eta}",
                    total = self.total_iterations,
                    elapsed = format_hms(elapsed),
                );
                let _ = out.flush();
            }
        }
    }

    /// A log line that does not break the bar (e.g. "new best at iteration 12").
    pub fn println(&mut self, message: &str) {
        if let Some(bar) = &self.bar {
            bar.println(message);
        } else if let Some((_, out)) = &mut self.lines {
            let _ = writeln!(out, "{message}");
        } else if let Some(out) = &mut self.quiet_out {
            let _ = writeln!(out, "{message}");
        }
    }

    /// Clears the bar and prints the summary; returns the summary text.
    pub fn finish(mut self, summary: &RunSummary) -> String {
        let text = summary.render();
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
            bar.println(&text);
            // The bar's target may be hidden (stderr is not a terminal after all).
            if bar.is_hidden() {
                eprintln!("{text}");
            }
        } else if let Some((_, out)) = &mut self.lines {
            let _ = writeln!(out, "{text}");
            let _ = out.flush();
        } else if let Some(out) = &mut self.quiet_out {
            let _ = writeln!(out, "{text}");
            let _ = out.flush();
        }
        text
    }
}
