//! The plan runner on the math executor: complete runs are skipped, an interrupted run
//! resumes to the uninterrupted result.

use super::*;
use skillopt_testkit::MathExecutor;

fn root() -> PathBuf {
    // crates/campaign -> the repository root (configs/experiments/ live there).
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn runner(out: &Path, stop: Option<u64>) -> Runner {
    Runner {
        root: root(),
        out: out.to_path_buf(),
        executor: Arc::new(MathExecutor::default()),
        threads: 2,
        motion: None,
        thesis_motion: None,
        stop_after_iterations: stop,
        handle_ctrl_c: false,
    }
}

fn tiny_plan() -> Plan {
    let mut p = Plan::named("quick").unwrap();
    p.budget = Budget::Trials(200);
    p.validation_seeds = 5;
    p.restrict(&["GetUpFront/hc".into(), "GetUpFront/cmaes".into()])
        .unwrap();
    p.extra_seeds = vec![2];
    p.top_algorithms = 1;
    p
}

fn key(algorithm: &str) -> RunKey {
    RunKey {
        skill: Skill::GetUpFront,
        algorithm: algorithm.parse().unwrap(),
        seed: 1,
        budget: Budget::Trials(200),
        tag: String::new(),
        confirm_experiments: None,
    }
}

#[test]
fn budget_gives_whole_iterations_near_the_trial_count() {
    let r = runner(Path::new("/nonexistent"), None);
    let (setup, n) = r.setup_for(&key("hc")).unwrap();
    // GetUpFront: 9 experiments, 6 neighbours; the start point's iteration is 1 x 9.
    let (n2, trials) = iterations_for_budget(&setup, AlgorithmName::Hc, 2_000).unwrap();
    assert_eq!(trials, (1 + n2 * 6) * 9);
    assert!((1_900..=2_100).contains(&trials), "{trials}");
    assert_eq!(
        n,
        iterations_for_budget(&setup, AlgorithmName::Hc, 200)
            .unwrap()
            .0
    );
    // The GA's final hill climbing (20 iterations x 6 elite x 6 x 9 by default) alone is
    // three times the budget: counted now, it makes even one generation overshoot ...
    let (_, ga_default) = iterations_for_budget(&setup, AlgorithmName::Ga, 2_000).unwrap();
    assert!(ga_default > 6_000, "{ga_default}");
    // ... so a budget run sizes it to about a quarter of the budget.
    let mut ga_key = key("ga");
    ga_key.budget = Budget::Trials(2_000);
    let (ga_setup, _) = r.setup_for(&ga_key).unwrap();
    // 2,000 / 4 / (6 elite x 6 x 9) = 1.5 -> 2 iterations.
    assert_eq!(ga_setup.ga_final_hc_iterations, Some(2));
    let (_, ga_trials) = iterations_for_budget(&ga_setup, AlgorithmName::Ga, 2_000).unwrap();
    assert!((1_800..=2_200).contains(&ga_trials), "{ga_trials}");
    for a in ["pso", "cmaes", "sa", "tabu"] {
        let mut k = key(a);
        k.budget = Budget::Trials(2_000);
        let (setup, _) = r.setup_for(&k).unwrap();
        let (_, t) = iterations_for_budget(&setup, a.parse().unwrap(), 2_000).unwrap();
        assert!((1_800..=2_200).contains(&t), "{a}: {t}");
    }
}

/// The trials a budget run really makes (the driver, to the algorithm's end) are the ones
/// the budget computation predicted, also for the GA with its final hill climbing.
#[test]
fn budget_runs_make_the_predicted_number_of_trials() {
    let tmp = std::env::temp_dir().join(format!("skillopt-exp-budget-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let r = runner(&tmp, None);
    for a in ["ga", "hc"] {
        let mut k = key(a);
        k.budget = Budget::Trials(600);
        let (setup, _) = r.setup_for(&k).unwrap();
        let (_, predicted) = iterations_for_budget(&setup, a.parse().unwrap(), 600).unwrap();
        let (_, rec) = r.run_one(&k, &mut driver::Silent).unwrap();
        let rec = rec.unwrap();
        assert_eq!(rec.trials, predicted, "{a}");
        assert!((500..=700).contains(&rec.trials), "{a}: {}", rec.trials);
    }
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn plan_skips_complete_runs_and_resumes_an_interrupted_one() {
    let tmp = std::env::temp_dir().join(format!("skillopt-exp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let plan = tiny_plan();
    let mut log = Vec::<String>::new();

    // The reference: the hc run uninterrupted, in its own directory.
    let reference = tmp.join("reference");
    let (_, rec) = runner(&reference, None)
        .run_one(&key("hc"), &mut driver::Silent)
        .unwrap();
    let reference = rec.unwrap();

    // Interrupted after 2 iterations, then the plan resumes it and runs the rest.
    let out = tmp.join("plan");
    let (action, rec) = runner(&out, Some(2))
        .run_one(&key("hc"), &mut driver::Silent)
        .unwrap();
    assert_eq!(action, RunAction::Created);
    assert!(rec.is_none(), "stopped runs leave no complete.json");
    let dir = out.join("GetUpFront/hc-seed1");
    assert!(dir.join("checkpoint.json").exists());
    assert!(!dir.join(COMPLETE_FILE).exists());

    let end = runner(&out, None)
        .run_plan(&plan, &mut driver::Silent, &mut |m| log.push(m.to_string()))
        .unwrap();
    assert_eq!(end, PlanEnd::Complete);
    let resumed: RunRecord = read_json(&dir.join(COMPLETE_FILE)).unwrap();
    assert_eq!(resumed.best_score, reference.best_score);
    assert_eq!(resumed.trials, reference.trials);
    assert_eq!(resumed.iterations, reference.iterations);
    let summary: report::Summary = read_json(&out.join("summary.json")).unwrap();
    // hc and cmaes at seed 1, then the best of them at seed 2.
    assert_eq!(summary.runs.len(), 3, "{:?}", summary.runs);
    assert_eq!(summary.validations.len(), 4);
    assert!(out.join("report.md").exists());
    let best_xml = std::fs::read_to_string(dir.join("best-GetUpFront.xml")).unwrap();
    let mtime = std::fs::metadata(dir.join(COMPLETE_FILE))
        .unwrap()
        .modified()
        .unwrap();

    // Again: everything is skipped, nothing rewritten.
    log.clear();
    runner(&out, None)
        .run_plan(&plan, &mut driver::Silent, &mut |m| log.push(m.to_string()))
        .unwrap();
    let skipped = log
        .iter()
        .filter(|l| l.contains("already complete"))
        .count();
    assert_eq!(skipped, 3, "{log:?}");
    assert_eq!(
        std::fs::metadata(dir.join(COMPLETE_FILE))
            .unwrap()
            .modified()
            .unwrap(),
        mtime
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("best-GetUpFront.xml")).unwrap(),
        best_xml
    );
    // The same directory with another budget is refused (results would be mixed).
    let mut other = plan.clone();
    other.budget = Budget::Trials(400);
    let e = runner(&out, None)
        .run_plan(&other, &mut driver::Silent, &mut |_| {})
        .unwrap_err();
    assert!(e.to_string().contains("started with budget"), "{e}");
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn only_filters_and_rejects_unknown_names() {
    let mut p = Plan::named("equal").unwrap();
    p.restrict(&["GetUpBack/hc".into(), "*/tabu".into()])
        .unwrap();
    assert_eq!(p.skills, vec![Skill::GetUpBack]);
    assert_eq!(p.algorithms, vec![AlgorithmName::Hc, AlgorithmName::Tabu]);
    assert!(p.thesis_run.is_some());
    let e = Plan::named("equal")
        .unwrap()
        .restrict(&["GetUpSideways/hc".into()])
        .unwrap_err();
    assert!(e.contains("unknown skill"), "{e}");
    let e = Plan::named("equal")
        .unwrap()
        .restrict(&["GetUpBack".into()])
        .unwrap_err();
    assert!(e.contains("SKILL/ALGO"), "{e}");
    assert!(Plan::named("huge").is_none());
}

/// With robust scoring on, a budget run's confirmation trials count against its budget: the
/// driver's trial cap ends it at the budget (plus at most the iteration that crosses it),
/// where `n_max` alone (which cannot know how many confirmations the scores will trigger)
/// would overshoot.
/// Hill climbing on 300 trials with 3 confirmation experiments per would-be best.
fn robust_key() -> RunKey {
    RunKey {
        budget: Budget::Trials(300),
        confirm_experiments: Some(3),
        ..key("hc")
    }
}

#[test]
fn robust_budget_runs_count_their_confirmation_trials() {
    let tmp = std::env::temp_dir().join(format!("skillopt-exp-robust-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let r = runner(&tmp, None);
    let mut k = key("hc");
    k.budget = Budget::Trials(300);
    // Without robust scoring (configs/experiments/ have none) no trial cap: n_max sizes it.
    assert_eq!(r.setup_for(&k).unwrap().0.max_trials, None);
    let k = robust_key();
    assert_eq!(k.dir_name(), "hc-confirm3-seed1");
    let (setup, _) = r.setup_for(&k).unwrap();
    assert_eq!(setup.max_trials, Some(300));
    assert_eq!(setup.config().unwrap().robust.confirm_experiments, 3);
    let (_, rec) = r.run_one(&k, &mut driver::Silent).unwrap();
    let rec = rec.unwrap();
    // One hill-climbing iteration: 6 candidates x 9 experiments + up to 6 x 3 confirmations.
    assert!(
        (300..=300 + 6 * 9 + 6 * 3).contains(&rec.trials),
        "{}",
        rec.trials
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// `pick` re-plays a robust run's best confirmed candidates, ranks them by their fresh mean
/// cost and writes the first; a run without confirmations, or no run, is a clear error.
#[test]
fn pick_ranks_a_runs_confirmed_candidates_on_fresh_seeds() {
    let tmp = std::env::temp_dir().join(format!("skillopt-pick-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let r = runner(&tmp, None);
    let k = robust_key();
    r.run_one(&k, &mut driver::Silent).unwrap();
    let dir = r.run_dir(&k);
    let ex: Arc<dyn skillopt_net::TrialExecutor> = Arc::new(MathExecutor::default());
    let report = pick::pick(&dir, 3, 5, 1 << 41, 2, ex.clone()).unwrap();
    assert!(
        !report.rows.is_empty() && report.rows.len() <= 3,
        "{report:?}"
    );
    assert!(
        report
            .rows
            .windows(2)
            .all(|w| w[0].fresh_cost <= w[1].fresh_cost),
        "{report:?}"
    );
    // Every row is a confirmed candidate of the journal, with the run's score for it.
    let journal = std::fs::read_to_string(dir.join(driver::store::JOURNAL_FILE)).unwrap();
    let entries: Vec<driver::JournalEntry> = journal
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let wire_of = |row: &pick::PickRow| {
        let e = entries
            .iter()
            .find(|e| e.iteration == row.iteration)
            .unwrap();
        let c = &e.candidates[row.candidate as usize];
        assert!(!c.confirm.is_empty() && c.score == row.run_score, "{row:?}");
        c.wire.clone()
    };
    for row in &report.rows {
        wire_of(row);
        assert_eq!(row.seeds, 5);
    }
    // The written file is the first row's candidate.
    let picked = skillopt_skills::Behavior::load(&report.file).unwrap();
    assert_eq!(
        skillopt_skills::wire::encode(&picked),
        wire_of(&report.rows[0])
    );
    // The same seeds give the same ranking (trials are pure functions of their seed).
    let again = pick::pick(&dir, 3, 5, 1 << 41, 2, ex.clone()).unwrap();
    assert_eq!(again.rows, report.rows);

    // A run without robust scoring has nothing to pick from; a directory without a run says so.
    let mut plain = key("hc");
    plain.budget = Budget::Trials(100);
    r.run_one(&plain, &mut driver::Silent).unwrap();
    let e = pick::pick(&r.run_dir(&plain), 3, 5, 1 << 41, 2, ex.clone()).unwrap_err();
    assert!(e.contains("no confirmed candidates"), "{e}");
    let e = pick::pick(&tmp.join("nothing"), 3, 5, 1 << 41, 2, ex).unwrap_err();
    assert!(
        e.contains("checkpoint.json") && e.contains("not found"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}
