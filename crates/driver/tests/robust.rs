//! Robust scoring (issue 14) end to end on loopback with deterministic stand-in executors:
//! the thesis's own configs (configs/thesis/*.conf, robust scoring off) give bit for bit the
//! run they gave before robust scoring existed (fingerprints recorded with the code before the
//! change), and a run with confirmation trials is deterministic, stops and resumes to the
//! uninterrupted run, and confirms exactly the candidates that would become the new best.

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use skillopt_driver::{
    BehaviorSource, EndReason, Run, RunDir, RunSetup, default_codec, seeds::mix64,
};
use skillopt_net::{JobSpec, TrialExecutor, TrialOutcome, TrialSpec};
use skillopt_optimizer::convert::convert_config;
use skillopt_skills::ExperimentData;
use skillopt_testkit::MathExecutor;

mod common;
use common::{drive, drive_to_end, getupback_config, getupback_setup, read, tmpdir};

/// A walking stand-in: every experiment walks sideways and turns, by amounts that depend on
/// the skill's values and the seed, so the side-walk objective (and a heading term, if one
/// were on) sees different numbers for every candidate and experiment.
struct WalkExecutor;

impl TrialExecutor for WalkExecutor {
    fn run(&self, _job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let mut sum = 0.0;
        let mut n = 0.0;
        for tok in trial.skill_wire.split_whitespace() {
            let v: f64 = tok.parse().unwrap_or(0.0);
            sum += v;
            n += 1.0;
        }
        let u = (mix64(trial.seed) >> 11) as f64 / (1u64 << 53) as f64;
        let m = sum / f64::max(n, 1.0);
        let d = ExperimentData {
            time_s: 4.0,
            fall: u < 0.1,
            xdist_m: 0.05 * (m * 0.01).sin() + 0.1 * (u - 0.5),
            ydist_m: 0.4 + 0.2 * (m * 0.02).cos() + 0.1 * u,
            direction_deg: -100.0 * (m * 0.03).sin() + 20.0 * (u - 0.5),
            bdistx_m: 0.0,
            bdisty_m: 0.0,
            standing: None,
            up_time_s: None,
        };
        TrialOutcome {
            trial_id: trial.trial_id,
            data_line: d.to_line(),
            failed: None,
        }
    }
}

/// A thesis-form config (`configs/thesis/<name>.conf`) converted, with the skill `skill`.
fn thesis_setup(name: &str, skill: &str, algorithm: Option<&str>, iterations: u64) -> RunSetup {
    let toml = convert_config(&read(&format!("configs/thesis/{name}.conf"))).unwrap();
    RunSetup::new(
        &toml,
        &format!("{name}.conf"),
        BehaviorSource::Text {
            name: format!("{skill}.xml"),
            xml: read(&format!("behaviors/thesis/original/{skill}.xml")),
        },
        None,
        algorithm,
        Some(iterations),
    )
    .unwrap()
}

/// A fresh run of `setup` in `dir`, driven to its end.
fn run_to_end(setup: RunSetup, dir: &Path, exec: Arc<dyn TrialExecutor>, workers: usize) {
    drive_to_end(
        Run::create(setup, dir, default_codec).unwrap(),
        exec,
        workers,
    );
}

fn fingerprint(dir: &Path) -> u64 {
    let cp = skillopt_driver::Checkpoint::read(dir).unwrap();
    let mut text = std::fs::read_to_string(dir.join(RunDir::JOURNAL)).unwrap();
    text.push_str(&cp.algorithm.to_string());
    text.push_str(&serde_json::to_string(&cp.best).unwrap());
    text.push_str(&format!("{} {}", cp.trials_run, cp.candidates_evaluated));
    let mut h = 0x5eed_u64;
    for chunk in text.as_bytes().chunks(8) {
        let mut w = [0u8; 8];
        w[..chunk.len()].copy_from_slice(chunk);
        h = mix64(h ^ u64::from_le_bytes(w));
    }
    h
}

fn thesis_fingerprint(
    name: &str,
    skill: &str,
    algorithm: Option<&str>,
    iterations: u64,
    exec: Arc<dyn TrialExecutor>,
) -> u64 {
    let dir = tmpdir(name);
    run_to_end(
        thesis_setup(name, skill, algorithm, iterations),
        &dir,
        exec,
        2,
    );
    let f = fingerprint(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    f
}

#[test]
fn thesis_configs_run_bit_for_bit_as_before_robust_scoring() {
    let got = [
        thesis_fingerprint(
            "getupback",
            "GetUpBack",
            None,
            4,
            Arc::new(MathExecutor::default()),
        ),
        thesis_fingerprint(
            "getupback",
            "GetUpBack",
            Some("cmaes"),
            3,
            Arc::new(MathExecutor::default()),
        ),
        thesis_fingerprint("sideleft", "SideLeft", None, 4, Arc::new(WalkExecutor)),
    ];
    println!("fingerprints: {got:#x?}");
    // Recorded with the driver and objectives of commit 96ea968 (before robust scoring
    // and the side walk's heading term).
    let want: [u64; 3] = [
        0xeb69_2d9c_0c5b_93e0,
        0xfd2c_0c2b_de83_b659,
        0x3bf8_d5d3_eb36_c431,
    ];
    assert_eq!(got, want);
}

/// A small hill climb on GetUpBack with robust scoring: 1 + 6 iterations x 3 candidates x 3
/// experiments, and 3 confirmation experiments for each would-be new best.
fn robust_config(algorithm: &str, confirm: usize, per_round: usize) -> String {
    getupback_config(
        algorithm,
        &format!("\n[robust]\nconfirm_experiments = {confirm}\nper_round = {per_round}\n"),
    )
}

fn robust_setup(algorithm: &str, confirm: usize, per_round: usize) -> RunSetup {
    getupback_setup(&robust_config(algorithm, confirm, per_round), "robust.toml")
}

/// The math stand-in with noise as large as the skills' differences: most "improvements"
/// on 3 experiments are luck, which is what confirmation is for.
fn noisy() -> MathExecutor {
    MathExecutor {
        noise: 0.5,
        ..MathExecutor::default()
    }
}

fn journal(dir: &Path) -> Vec<skillopt_driver::JournalEntry> {
    std::fs::read_to_string(dir.join(RunDir::JOURNAL))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn exactly_the_would_be_new_bests_are_confirmed_on_fresh_seeds() {
    for (algorithm, per_round) in [("hcr", 1), ("hcr", 3), ("cmaes", 1), ("cmaes", 4)] {
        let dir = tmpdir(&format!("confirm-{algorithm}-{per_round}"));
        run_to_end(
            robust_setup(algorithm, 3, per_round),
            &dir,
            Arc::new(noisy()),
            2,
        );
        let o = skillopt_optimizer::Objective::default_for("get_up").unwrap();
        let mut best: Option<f64> = None;
        let (mut confirmed, mut trials, mut corrected) = (0, 0u64, 0);
        for entry in journal(&dir) {
            let it = entry.iteration;
            let training: Vec<u64> = (0..3)
                .map(|e| skillopt_driver::seeds::experiment_seed(11, it, e))
                .collect();
            // Every candidate the algorithm was told a better score than the best of the
            // iterations before was confirmed; the others were not.
            let mut best_now = best;
            let mut order: Vec<usize> = (0..entry.candidates.len()).collect();
            order.sort_by(|&a, &b| {
                let ta = entry.candidates[a]
                    .training_score
                    .unwrap_or(entry.candidates[a].score);
                let tb = entry.candidates[b]
                    .training_score
                    .unwrap_or(entry.candidates[b].score);
                ta.total_cmp(&tb).then(a.cmp(&b))
            });
            for &c in &order {
                let cand = &entry.candidates[c];
                trials += (cand.trials.len() + cand.confirm.len()) as u64;
                let training_score = cand.training_score.unwrap_or(cand.score);
                let data = |ts: &[skillopt_driver::store::JournalTrial]| -> Vec<ExperimentData> {
                    ts.iter()
                        .map(|t| ExperimentData::from_line(&t.data_line).unwrap())
                        .collect()
                };
                let train_data = data(&cand.trials);
                assert_eq!(o.score(&train_data), training_score);
                let would_win = best_now.is_none_or(|b| training_score < b);
                if cand.confirm.is_empty() {
                    assert!(
                        !would_win || per_round > 1,
                        "{algorithm} iteration {it} candidate {c}: beat the best ({training_score} < {best_now:?}) unconfirmed"
                    );
                    assert!(best_now.is_some_and(|b| cand.score >= b) || per_round > 1);
                    continue;
                }
                assert!(
                    would_win || per_round > 1,
                    "{algorithm} {it}/{c}: confirmed a loser"
                );
                confirmed += 1;
                // Fresh seeds: experiments 3, 4, 5 of the iteration, none a training seed.
                for (k, t) in cand.confirm.iter().enumerate() {
                    assert_eq!(
                        t.seed,
                        skillopt_driver::seeds::experiment_seed(11, it, 3 + k as u32)
                    );
                    assert!(!training.contains(&t.seed));
                }
                // The told score is the plain mean cost over all six experiments.
                let mut all = train_data.clone();
                all.extend(data(&cand.confirm));
                assert_eq!(cand.score, o.mean_cost(&all));
                if cand.score > training_score {
                    corrected += 1;
                }
                best_now = Some(best_now.map_or(cand.score, |b| b.min(cand.score)));
            }
            // The run's best after this iteration: the lowest told score, a confirmed one.
            let winner = entry
                .candidates
                .iter()
                .reduce(|a, b| if b.score < a.score { b } else { a })
                .unwrap();
            if best.is_none_or(|b| winner.score < b) {
                best = Some(winner.score);
                assert!(
                    !winner.confirm.is_empty(),
                    "{algorithm} {it}: unconfirmed best"
                );
            }
        }
        let cp = skillopt_driver::Checkpoint::read(&dir).unwrap();
        assert_eq!(cp.best.as_ref().map(|b| b.score), best);
        assert_eq!(cp.trials_run, trials, "confirmation trials are counted");
        // CMA-ES on this stand-in rarely beats its confirmed first best; the hill climb often.
        let hc = algorithm == "hcr";
        assert!(
            confirmed >= if hc { 3 } else { 1 },
            "{algorithm}: {confirmed} confirmations"
        );
        assert!(
            !hc || corrected >= 1,
            "{algorithm}: with noise this large some lucky candidate must score worse on fresh seeds"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// Stops the run (as Ctrl-C does) once `after` trials are done, then resumes it to the end.
fn stop_and_resume(setup: RunSetup, dir: &Path, after: u64) {
    stop_and_resume_with(setup, dir, after, |delay| {
        Arc::new(MathExecutor { delay, ..noisy() })
    })
}

/// [`stop_and_resume`] with the executor `make(delay)` (the delay slows the stopped run so
/// that the stop lands where asked).
fn stop_and_resume_with(
    setup: RunSetup,
    dir: &Path,
    after: u64,
    make: impl Fn(Duration) -> Arc<dyn TrialExecutor>,
) {
    let run = Run::create(setup, dir, default_codec).unwrap();
    let (reason, _) = drive(run, make(Duration::from_millis(3)), 2, Some(after));
    assert_eq!(reason, EndReason::Stopped, "stopped after {after} trials");
    let run = Run::resume(dir, default_codec).unwrap();
    drive_to_end(run, make(Duration::ZERO), 1);
}

#[test]
fn a_robust_run_stopped_anywhere_and_resumed_equals_the_uninterrupted_one() {
    let d0 = tmpdir("robust-ref");
    run_to_end(robust_setup("hcr", 3, 1), &d0, Arc::new(noisy()), 2);
    let reference = fingerprint(&d0);
    let total = skillopt_driver::Checkpoint::read(&d0).unwrap().trials_run;
    // One worker gives the same run as two.
    let d1 = tmpdir("robust-one");
    run_to_end(robust_setup("hcr", 3, 1), &d1, Arc::new(noisy()), 1);
    assert_eq!(fingerprint(&d1), reference);
    // Iteration 0: 3 trials + 3 confirming the original (a run stopped in it has no
    // checkpoint yet); later iterations 9 + 3 per confirmation: stopping after 8, 16, 21 and
    // 27 trials lands inside confirmation rounds and training batches alike.
    for after in [8, 16, 21, 27] {
        assert!(after < total);
        let dir = tmpdir(&format!("robust-stop-{after}"));
        stop_and_resume(robust_setup("hcr", 3, 1), &dir, after);
        assert_eq!(fingerprint(&dir), reference, "stopped after {after} trials");
        let _ = std::fs::remove_dir_all(&dir);
    }
    // Robust scoring off by the override: the run without confirmations.
    let mut off = robust_setup("hcr", 3, 1);
    off.confirm_experiments = Some(0);
    let d2 = tmpdir("robust-off");
    run_to_end(off, &d2, Arc::new(noisy()), 2);
    let j = journal(&d2);
    assert!(
        j.iter()
            .all(|e| e.candidates.iter().all(|c| c.confirm.is_empty()))
    );
    assert_eq!(
        skillopt_driver::Checkpoint::read(&d2).unwrap().trials_run,
        3 + 6 * 9
    );
    for d in [d0, d1, d2] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn max_trials_ends_the_run_at_its_budget() {
    let mut setup = robust_setup("hcr", 3, 1);
    setup.max_trials = Some(30);
    let dir = tmpdir("max-trials");
    run_to_end(setup, &dir, Arc::new(noisy()), 2);
    let cp = skillopt_driver::Checkpoint::read(&dir).unwrap();
    let j = journal(&dir);
    let last: u64 = j
        .last()
        .unwrap()
        .candidates
        .iter()
        .map(|c| (c.trials.len() + c.confirm.len()) as u64)
        .sum();
    // The iteration that reached the budget was the last one.
    assert!(
        cp.trials_run >= 30 && cp.trials_run - last < 30,
        "{}",
        cp.trials_run
    );
    assert!(cp.next_iteration < 7, "ended before n_max");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The noisy math stand-in on physics variants: each trial's time grows by an amount that
/// depends on the physics variant it plays (`experiment mod n` of the job's `physics`, read
/// as the real executor reads it), so a run's result depends on which trial met which
/// variant.
struct PhysicsExecutor(MathExecutor);

impl TrialExecutor for PhysicsExecutor {
    fn run(&self, job: &JobSpec, trial: &TrialSpec) -> TrialOutcome {
        let variants = skillopt_trial::physics::job_physics(job).unwrap();
        let mut o = self.0.run(job, trial);
        if let Some(v) = skillopt_trial::physics::variant_of_experiment(&variants, trial.experiment)
        {
            let mut d = ExperimentData::from_line(&o.data_line).unwrap();
            let h = v.bytes().fold(0u64, |h, b| mix64(h ^ u64::from(b)));
            d.time_s += (h >> 11) as f64 / (1u64 << 53) as f64;
            o.data_line = d.to_line();
        }
        o
    }
}

fn physics_setup(physics: &str) -> RunSetup {
    let config = format!("{}physics = [{physics}]\n", robust_config("hcr", 3, 1));
    getupback_setup(&config, "robust.toml")
}

#[test]
fn a_run_on_physics_variants_resumes_bit_for_bit_and_differs_from_one_without() {
    let make = |delay| -> Arc<dyn TrialExecutor> {
        Arc::new(PhysicsExecutor(MathExecutor { delay, ..noisy() }))
    };
    let variants = r#""default", "simspark_slip", "armature_0.003""#;
    let setup = physics_setup(variants);
    let job = setup.job();
    assert_eq!(
        job.extension["physics"],
        serde_json::json!(["default", "simspark_slip", "armature_0.003"])
    );
    let d0 = tmpdir("physics-ref");
    run_to_end(physics_setup(variants), &d0, make(Duration::ZERO), 2);
    let reference = fingerprint(&d0);
    for after in [8, 21] {
        let dir = tmpdir(&format!("physics-stop-{after}"));
        stop_and_resume_with(physics_setup(variants), &dir, after, make);
        assert_eq!(fingerprint(&dir), reference, "stopped after {after} trials");
        let _ = std::fs::remove_dir_all(&dir);
    }
    // The variants matter: only default physics, or another order, is another run.
    let d1 = tmpdir("physics-default");
    run_to_end(physics_setup(r#""default""#), &d1, make(Duration::ZERO), 2);
    assert_ne!(fingerprint(&d1), reference);
    let d2 = tmpdir("physics-order");
    run_to_end(
        physics_setup(r#""armature_0.003", "default", "simspark_slip""#),
        &d2,
        make(Duration::ZERO),
        2,
    );
    assert_ne!(fingerprint(&d2), reference);
    // The results name the variants.
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d0.join("results.json")).unwrap()).unwrap();
    assert_eq!(
        results["config"]["robust"]["physics"],
        serde_json::json!(["default", "simspark_slip", "armature_0.003"]),
        "{results}"
    );
    for d in [d0, d1, d2] {
        let _ = std::fs::remove_dir_all(&d);
    }
}

#[test]
fn the_config_and_the_trial_crate_agree_on_the_physics_variant_grammar() {
    use skillopt_optimizer::config::{PHYSICS_KNOBS, PHYSICS_PRESETS, check_physics_variant};
    use skillopt_trial::physics::{KNOBS, PRESETS, parse_variant};
    assert_eq!(PHYSICS_PRESETS, PRESETS);
    assert_eq!(
        skillopt_optimizer::config::T1_PHYSICS_TERMS,
        skillopt_trial::physics::T1_TERMS
    );
    // The official server's variant: one name on both sides, whole (no `+`).
    assert_eq!(
        skillopt_optimizer::config::SERVER_PHYSICS,
        skillopt_trial::physics::SERVER_VARIANT
    );
    assert!(check_physics_variant("server").is_ok());
    assert!(check_physics_variant("server+slip_0.003").is_err());
    for term in skillopt_trial::physics::T1_TERMS {
        assert!(check_physics_variant(term).is_ok(), "{term}");
        assert!(
            skillopt_trial::physics::parse_t1_variant(term).is_ok(),
            "{term}"
        );
    }
    let config: Vec<_> = PHYSICS_KNOBS.iter().map(|k| (k.0, k.1, k.2)).collect();
    let trial: Vec<_> = KNOBS.iter().map(|k| (k.0, k.1, k.2)).collect();
    assert_eq!(config, trial);
    // What the config accepts the trial crate applies, and what it rejects is rejected there.
    for (name, lo, hi) in config {
        for (v, ok) in [(lo, true), (hi, true), (hi * 2.0 + 1.0, false)] {
            let text = format!("simspark_slip+{name}_{v}");
            assert_eq!(check_physics_variant(&text).is_ok(), ok, "{text}");
            assert_eq!(parse_variant(&text).is_ok(), ok, "{text}");
        }
    }
    // The solver passes are whole numbers on both sides.
    assert_eq!(
        skillopt_optimizer::config::PHYSICS_INTEGER_KNOBS,
        skillopt_trial::physics::INTEGER_KNOBS
    );
    for (text, ok) in [("pgs_128", true), ("pgs_32.5", false)] {
        assert_eq!(check_physics_variant(text).is_ok(), ok, "{text}");
        assert_eq!(parse_variant(text).is_ok(), ok, "{text}");
    }
}
