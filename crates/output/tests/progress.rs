//! Progress display: plain lines off a terminal, an indicatif bar on one, and the summary.

use std::io::Write;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use indicatif::{InMemoryTerm, ProgressDrawTarget, TermLike};
use skillopt_output::progress::ProgressUpdate;
use skillopt_output::{Progress, ProgressMode, RunSummary};

#[derive(Clone, Default)]
struct Shared(Arc<Mutex<Vec<u8>>>);
impl Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.lock().unwrap().extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}
impl Shared {
    fn text(&self) -> String {
        String::from_utf8(self.0.lock().unwrap().clone()).unwrap()
    }
}

fn summary() -> RunSummary {
    RunSummary {
        iterations: 5,
        trials_run: 420,
        wall_time_s: 84.0,
        best_score: Some(0.8125),
        best_iteration: Some(3),
        out_dir: Some(PathBuf::from("runs/rotate40-x")),
    }
}

#[test]
fn plain_lines_every_k_iterations_with_rate_and_eta() {
    let out = Shared::default();
    let mut progress = Progress::with_mode(
        5,
        ProgressMode::Lines {
            every_iterations: 2,
            out: Box::new(out.clone()),
        },
    );
    for done in 1..=5u64 {
        progress.update_at(
            &ProgressUpdate {
                iterations_done: done,
                best_score: Some(2.0 / done as f64),
                trials_done: 84 * done,
            },
            Duration::from_secs(2 * done),
        );
    }
    progress.println("new best at iteration 3");
    let text = progress.finish(&summary());
    let log = out.text();
    let lines: Vec<&str> = log.lines().collect();
    // First iteration, every 2nd, and the last.
    assert_eq!(lines.len(), 4 + 1 + 2, "{log}");
    assert_eq!(
        lines[0],
        "iteration 1/5 | best 2.000000 | 42.0 trials/s | elapsed 00:00:02 | ETA 00:00:08"
    );
    assert_eq!(
        lines[1],
        "iteration 2/5 | best 1.000000 | 42.0 trials/s | elapsed 00:00:04 | ETA 00:00:06"
    );
    assert!(lines[2].starts_with("iteration 4/5 |"), "{log}");
    assert!(lines[3].starts_with("iteration 5/5 |") && lines[3].ends_with("ETA 00:00:00"));
    assert_eq!(lines[4], "new best at iteration 3");
    assert_eq!(
        text,
        "done: 5 iterations, 420 trials in 00:01:24 (5.0 trials/s); best score 0.812500 at iteration 3\noutputs in runs/rotate40-x"
    );
    assert!(log.ends_with(&format!("{text}\n")));
}

#[test]
fn terminal_gets_a_bar_with_iteration_best_rate_and_eta() {
    let term = InMemoryTerm::new(4, 160);
    let mut progress = Progress::with_mode(
        10,
        ProgressMode::Bar(ProgressDrawTarget::term_like(Box::new(term.clone()))),
    );
    progress.update_at(
        &ProgressUpdate {
            iterations_done: 3,
            best_score: Some(1.5),
            trials_done: 126,
        },
        Duration::from_secs(6),
    );
    // The draw target rate-limits redraws; a log line forces the bar to be drawn.
    progress.println("new best at iteration 3");
    let screen = term.contents();
    assert!(screen.contains("new best at iteration 3"), "{screen}");
    assert!(screen.contains("iteration 3/10"), "{screen}");
    assert!(screen.contains("best 1.500000 | 21.0 trials/s"), "{screen}");
    assert!(screen.contains("ETA"), "{screen}");
    let text = progress.finish(&summary());
    let screen = term.contents();
    assert!(
        !screen.contains("iteration 3/10"),
        "bar cleared at the end: {screen}"
    );
    assert!(screen.contains(text.lines().next().unwrap()), "{screen}");
    assert_eq!(term.width(), 160);
}

#[test]
fn summary_without_a_scored_trial_says_so() {
    let s = RunSummary {
        best_score: None,
        best_iteration: None,
        out_dir: None,
        trials_run: 0,
        wall_time_s: 0.0,
        ..summary()
    };
    assert_eq!(
        s.render(),
        "done: 5 iterations, 0 trials in 00:00:00 (0.0 trials/s); no trial scored"
    );
}
