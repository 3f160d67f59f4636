//! 2023-dialect get-ups played FCP's way on skillopt's simulator (issue 10 item 2): the
//! procedure's phases on the real physics (Zero reached and held until still, the side read
//! from the accelerometer), its bookkeeping (skill cycles, FCP's up rule, `up_time`), and
//! determinism. Whether FC Portugal's files get up here is a physics-fidelity question
//! (issue 10 item 4), measured in docs/skills.md, not asserted here.
//!
//! FC Portugal's own files (GPL-3.0) are not in this repository: the tests that play them
//! read `behaviors/slot/r1..r3/` from `$FCP_SLOT_DIR` (a directory holding r1/, r2/, r3/)
//! or from the FCPCodebase mirror's bare git dir (`$FCP_MIRROR_GIT`, default
//! /work/.mirror/m-abr+FCPCodebase/repo), and skip with a message when neither is there.

use skillopt_skills::fcp::{Pose, Side};
use skillopt_skills::{Behavior, BehaviorKind, GetUpOutcome};
use skillopt_trial::{Phase, Scenario, TrialInput, TrialReport, TrialRunner};

/// A small get-up-shaped 2023 file (not FCP's): from Zero to Zero_Bent_Knees in two slots.
const SYNTHETIC: &str = r#"<behavior description="test: Zero to bent knees" auto_head="0">
    <slot delta="0.1"><move id="6" angle="15"/><move id="7" angle="15"/><move id="8" angle="-30"/><move id="9" angle="-30"/></slot>
    <slot delta="0.05"><move id="6" angle="30"/><move id="7" angle="30"/><move id="8" angle="-60"/><move id="9" angle="-60"/><move id="10" angle="30"/><move id="11" angle="30"/></slot>
</behavior>"#;

fn synthetic() -> Behavior {
    Behavior::from_str(SYNTHETIC, "Synthetic_Get_Up.xml").unwrap()
}

fn outcome(r: &TrialReport) -> GetUpOutcome {
    assert!(r.failed.is_none(), "{:?}", r.failed);
    r.fcp_getup
        .expect("a 2023 get-up trial reports FCP's outcome")
}

/// Plays one trial and returns the report and the largest |sensed - Zero| (deg) over the
/// last 4 cycles of the Zero phase.
fn run_watching_zero(
    runner: &mut TrialRunner,
    b: &Behavior,
    scenario: Scenario,
    seed: u64,
) -> (TrialReport, f64) {
    let mut settle: Vec<f64> = Vec::new();
    let r = runner.run_observed(&TrialInput::new(b, scenario, seed), &mut |v| {
        if v.phase == Phase::Settle {
            let q = &v.world.perception().joint_deg;
            let err = q
                .iter()
                .enumerate()
                .map(|(id, a)| (a - Pose::Zero.sim_deg(id)).abs())
                .fold(0.0, f64::max);
            settle.push(err);
        }
    });
    let tail = settle.iter().rev().take(4).copied().fold(0.0, f64::max);
    (r, tail)
}

#[test]
fn a_2023_getup_back_holds_zero_until_still_reads_the_back_and_plays_the_file() {
    let b = synthetic();
    let mut runner = TrialRunner::new(0, true).unwrap();
    let (r, zero_err_deg) = run_watching_zero(&mut runner, &b, Scenario::GetUpBack, 3);
    let o = outcome(&r);
    assert_eq!(o.side, Side::Back, "{o:?}");
    assert!(o.played);
    assert!((54..=200).contains(&o.zero_cycles), "{o:?}");
    // 5 cycles of 0.1 s + 3 of 0.05 s (ceil(50 / 20)).
    assert_eq!(o.skill_cycles, 8);
    assert!((r.data.time_s - 8.0 * 0.02).abs() < 1e-12);
    // The dead-beat controller has the robot in the Zero pose when the file starts.
    assert!(
        zero_err_deg < 1.0,
        "largest joint error from Zero at its end: {zero_err_deg} deg"
    );
    // upright/fall follow FCP's up rule; up_time only when up.
    assert_eq!(r.upright, o.up);
    assert_eq!(r.data.fall, !o.up);
    assert_eq!(o.up_time_s.is_some(), o.up);
    assert_eq!(
        o.up,
        r.torso_height_m > 0.30 && r.torso_up_z > 0.866,
        "{r:?}"
    );
    // A pure function of the inputs: the same bits again, on the same runner and a new one.
    let again = runner.run(&TrialInput::new(&b, Scenario::GetUpBack, 3));
    assert_eq!(again, r);
    let fresh =
        TrialRunner::new(0, true)
            .unwrap()
            .run(&TrialInput::new(&b, Scenario::GetUpBack, 3));
    assert_eq!(fresh, r);
}

#[test]
fn a_2023_getup_front_reads_the_front() {
    let b = synthetic();
    let mut runner = TrialRunner::new(0, true).unwrap();
    let (r, zero_err_deg) = run_watching_zero(&mut runner, &b, Scenario::GetUpFront, 1);
    let o = outcome(&r);
    assert_eq!((o.side, o.played), (Side::Front, true), "{o:?}");
    assert!(zero_err_deg < 1.0, "{zero_err_deg} deg");
}

#[test]
fn a_2010_getup_keeps_the_thesis_trial() {
    let b = Behavior::load(format!(
        "{}/../../behaviors/thesis/original/GetUpBack.xml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let r = TrialRunner::new(0, true)
        .unwrap()
        .run(&TrialInput::new(&b, Scenario::GetUpBack, 0));
    assert!(r.failed.is_none());
    assert_eq!(r.fcp_getup, None);
}

/// A thesis-dialect get-up gets FCP's `up_time` too (session 15), so its speed compares with
/// FC Portugal's on one measure: from the first skill cycle to the first cycle from which the
/// torso stayed above 0.30 m with its up axis' world z above 0.866 to the trial's end, here
/// recomputed from the cycles the runner shows; none for a side walk, none when fallen.
#[test]
fn a_2010_getup_reports_fcps_up_time() {
    let load = |rel: &str| {
        Behavior::load(format!(
            "{}/../../behaviors/{rel}",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    };
    let mut runner = TrialRunner::new(0, true).unwrap();
    let mut seen_up = 0;
    for (rel, scenario) in [
        ("optimized/GetUpBack.xml", Scenario::GetUpBack),
        ("optimized/GetUpFront.xml", Scenario::GetUpFront),
    ] {
        let b = load(rel);
        for seed in 0..3 {
            // Rows from the first skill cycle: (up by FCP's test) after each cycle.
            let mut rows: Vec<bool> = Vec::new();
            let r = runner.run_observed(&TrialInput::new(&b, scenario, seed), &mut |v| {
                if matches!(v.phase, Phase::Skill | Phase::WaitAfter) {
                    let p = v.world.perception();
                    rows.push(p.torso_pos_m[2] > 0.30 && p.torso_up_z > 0.866);
                }
            });
            assert!(r.failed.is_none(), "{rel} seed {seed}: {:?}", r.failed);
            let first_of_last_streak = rows.iter().rposition(|up| !up).map_or(0, |k| k + 1);
            let expected = (r.upright && rows.last() == Some(&true))
                .then(|| (first_of_last_streak + 1) as f64 * 0.02);
            assert_eq!(
                r.data.up_time_s.map(|t| (t * 1000.0).round()),
                expected.map(|t| (t * 1000.0).round()),
                "{rel} seed {seed}: {}",
                r.data.to_line()
            );
            if let Some(t) = r.data.up_time_s {
                seen_up += 1;
                // Up before the skill's end plus its 2 s wait, and not at once.
                assert!(t > 0.3 && t < r.data.time_s + 2.0, "{rel} seed {seed}: {t}");
                // and the experiment-data line carries it to the optimizer (its ninth field)
                let line = r.data.to_line();
                assert_eq!(
                    skillopt_skills::ExperimentData::from_line(&line).map(|d| d.up_time_s),
                    Ok(Some(t)),
                    "{line}"
                );
            }
        }
    }
    assert!(
        seen_up >= 4,
        "the optimized get-ups got up in only {seen_up} of 6"
    );
    let r = runner.run(&TrialInput::new(
        &load("walk/SideStepLeft.xml"),
        Scenario::SideLeft,
        0,
    ));
    assert!(
        r.upright && r.data.up_time_s.is_none(),
        "{:?}",
        r.data.up_time_s
    );
    // A get-up that does not get up has none: the thesis's SideLeft played as one.
    let r = runner.run(&TrialInput::new(
        &load("thesis/original/SideLeft.xml"),
        Scenario::GetUpBack,
        0,
    ));
    assert!(
        !r.upright && r.data.up_time_s.is_none(),
        "{}",
        r.data.to_line()
    );
}

/// FCPCodebase's `behaviors/slot/r<t>/<file>`, or None (with a message) when not available.
fn fcp_file(robot_type: u8, file: &str) -> Option<Behavior> {
    let rel = format!("r{robot_type}/{file}");
    if let Ok(dir) = std::env::var("FCP_SLOT_DIR") {
        let p = std::path::Path::new(&dir).join(&rel);
        return match Behavior::load(&p) {
            Ok(b) => Some(b),
            Err(e) => panic!("FCP_SLOT_DIR is set but {}: {e}", p.display()),
        };
    }
    let git = std::env::var("FCP_MIRROR_GIT")
        .unwrap_or_else(|_| "/work/.mirror/m-abr+FCPCodebase/repo".to_string());
    let out = std::process::Command::new("git")
        .arg(format!("--git-dir={git}"))
        .args(["show", &format!("HEAD:behaviors/slot/{rel}")])
        .output();
    match out {
        Ok(o) if o.status.success() => {
            let text = String::from_utf8(o.stdout).expect("FCP files are UTF-8");
            Some(Behavior::from_str(&text, file).unwrap_or_else(|e| panic!("{rel}: {e}")))
        }
        _ => {
            eprintln!(
                "skipping: FCPCodebase's behaviors/slot/{rel} is not available (set FCP_SLOT_DIR \
                 to a directory with r1/ r2/ r3/, or FCP_MIRROR_GIT to the mirror's git dir)"
            );
            None
        }
    }
}

/// Cycles FCP's slot engine takes for a file: each slot ceil(delta / 20 ms).
fn fcp_cycles(b: &Behavior) -> usize {
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!("a slot file")
    };
    s.slots
        .iter()
        .map(|sl| (sl.delta_s.value * 1000.0 / 20.0).ceil() as usize)
        .sum()
}

#[test]
fn fc_portugals_getups_of_types_1_to_3_play_from_the_side_they_were_made_for() {
    for t in 1..=3u8 {
        let mut runner = TrialRunner::new(t, true).unwrap();
        for (file, scenario, side) in [
            ("Get_Up_Back.xml", Scenario::GetUpBack, Side::Back),
            ("Get_Up_Front.xml", Scenario::GetUpFront, Side::Front),
        ] {
            let Some(b) = fcp_file(t, file) else { return };
            let (r, zero_err_deg) = run_watching_zero(&mut runner, &b, scenario, 0);
            let o = outcome(&r);
            let what = format!("type {t} {file}: {o:?}, torso {:.3} m", r.torso_height_m);
            assert_eq!((o.side, o.played), (side, true), "{what}");
            assert_eq!(o.skill_cycles, fcp_cycles(&b), "{what}");
            assert!(zero_err_deg < 1.0, "{what}: Zero error {zero_err_deg} deg");
            eprintln!("{what}");
        }
    }
}
