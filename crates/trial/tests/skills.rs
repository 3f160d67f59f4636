//! The thesis's skills on the simulator, 20 seeds each with noise on (issue 3's on-sim
//! criteria). Physics tests: each runs 20 trials of a few simulated seconds.
//!
//! The figures behind the thresholds are in docs/skills.md ("On the simulator"), reproduced
//! with `skillopt run FILE --scenario S --seed 0 --repeat 20`.

use skillopt_skills::Behavior;
use skillopt_trial::{Phase, Scenario, TrialInput, TrialReport, TrialRunner};

const SEEDS: u64 = 20;

fn behavior_path(rel: &str) -> String {
    format!("{}/../../behaviors/{rel}", env!("CARGO_MANIFEST_DIR"))
}

fn load(rel: &str) -> Behavior {
    Behavior::load(behavior_path(rel)).unwrap_or_else(|e| panic!("{e}"))
}

fn run_seeds(b: &Behavior, scenario: Scenario) -> Vec<TrialReport> {
    let mut runner = TrialRunner::new(0, true).unwrap();
    (0..SEEDS)
        .map(|seed| {
            let r = runner.run(&TrialInput::new(b, scenario, seed));
            assert!(r.failed.is_none(), "seed {seed}: {:?}", r.failed);
            r
        })
        .collect()
}

fn up_count(rs: &[TrialReport]) -> usize {
    rs.iter().filter(|r| r.upright && !r.data.fall).count()
}

fn summary(rs: &[TrialReport]) -> String {
    rs.iter()
        .map(|r| format!("{} h={:.3}", r.data.to_line(), r.torso_height_m))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn fall_back_puts_the_robot_on_its_back_and_getup_back_gets_it_up() {
    let b = load("thesis/original/GetUpBack.xml");
    let mut runner = TrialRunner::new(0, true).unwrap();
    let mut reports = Vec::new();
    for seed in 0..SEEDS {
        // Where the robot lies when the skill starts: on its back means the torso's forward
        // axis points up, i.e. the torso is low and its up axis horizontal.
        let mut at_skill_start = None;
        let r = runner.run_observed(&TrialInput::new(&b, Scenario::GetUpBack, seed), &mut |v| {
            if v.phase == Phase::Skill && at_skill_start.is_none() {
                at_skill_start = Some(v.world.perception().clone());
            }
        });
        assert!(r.failed.is_none(), "seed {seed}: {:?}", r.failed);
        let p = at_skill_start.unwrap();
        assert!(
            p.torso_pos_m[2] < 0.15,
            "seed {seed}: not lying, torso at {:?}",
            p.torso_pos_m
        );
        assert!(
            p.torso_up_z.abs() < 0.5,
            "seed {seed}: torso up-z {}",
            p.torso_up_z
        );
        // Face up: the torso's forward axis (torso frame +y) points up in the world.
        let [x, y, z, w] = p.torso_quat;
        let fwd_z = 2.0 * (y * z + w * x);
        assert!(
            fwd_z > 0.5,
            "seed {seed}: not on its back (forward z {fwd_z})"
        );
        reports.push(r);
    }
    let up = up_count(&reports);
    assert!(
        up * 10 >= 6 * reports.len(),
        "GetUpBack up in {up}/20:\n{}",
        summary(&reports)
    );
}

#[test]
fn getup_front_gets_the_robot_up_in_most_experiments() {
    let b = load("thesis/original/GetUpFront.xml");
    let rs = run_seeds(&b, Scenario::GetUpFront);
    let up = up_count(&rs);
    assert!(
        up * 10 >= 6 * rs.len(),
        "GetUpFront up in {up}/20:\n{}",
        summary(&rs)
    );
}

#[test]
fn side_left_moves_the_robot_to_its_left() {
    let b = load("thesis/original/SideLeft.xml");
    let rs = run_seeds(&b, Scenario::SideLeft);
    // To its left (start frame +y) by more than the thesis's minimum step (eq. 6.6, 0.1 m),
    // still standing. (It also turns right and drifts forward: docs/skills.md.)
    let left = rs
        .iter()
        .filter(|r| !r.data.fall && r.data.ydist_m > 0.1)
        .count();
    assert!(
        left >= 15,
        "SideLeft moved left in {left}/20:\n{}",
        summary(&rs)
    );
}

/// The thesis's RotAroundLeft40 as reconstructed falls backwards in 16 of 20 noisy seeds on
/// this sim (its CPG asks 603 deg/s of joints capped at 352 deg/s); the adjusted file
/// (`behaviors/thesis/adjusted/`, leg amplitudes x 0.9, docs/skills.md) must turn the robot
/// around the point 0.4 m ahead: left by at least 60 deg while stepping right, ending near
/// the quarter circle's end (0.4 m forward, 0.4 m right), without falling. (Measured: 20/20
/// up, 90-114 deg, end-point error 0.1-0.3 m, mean about 0.15 m.)
#[test]
fn rot_around_left_40_turns_the_robot_around_the_point() {
    let b = load("thesis/adjusted/RotAroundLeft40.xml");
    let rs = run_seeds(&b, Scenario::RotateLeft40);
    let err_m = |d: &skillopt_skills::ExperimentData| (d.xdist_m - 0.4).hypot(d.ydist_m + 0.4);
    let around: Vec<_> = rs
        .iter()
        .map(|r| &r.data)
        .filter(|d| !d.fall && d.time_s < 1000.0 && d.direction_deg > 60.0 && err_m(d) < 0.3)
        .collect();
    assert!(
        around.len() >= 18,
        "RotAroundLeft40 (adjusted) went around the point in {}/20:\n{}",
        around.len(),
        summary(&rs)
    );
    let mean_err_m = around.iter().map(|d| err_m(d)).sum::<f64>() / around.len() as f64;
    assert!(
        mean_err_m < 0.2,
        "mean end-point error {mean_err_m:.3} m:\n{}",
        summary(&rs)
    );
}

/// The table of docs/skills.md ("On the simulator"): every thesis skill, original and
/// optimized, over 20 noisy seeds. Run with
/// `cargo test -p skillopt-trial --test skills -- --ignored --nocapture table`.
#[test]
#[ignore]
fn table_of_the_thesis_skills_over_20_seeds() {
    let cases = [
        ("GetUpBack", Scenario::GetUpBack),
        ("GetUpFront", Scenario::GetUpFront),
        ("SideLeft", Scenario::SideLeft),
        ("RotAroundLeft40", Scenario::RotateLeft40),
    ];
    for (name, scenario) in cases {
        for version in ["original", "adjusted", "optimized"] {
            let path = format!("thesis/{version}/{name}.xml");
            if !std::path::Path::new(&behavior_path(&path)).exists() {
                continue; // only RotAroundLeft40 has an adjusted version
            }
            let b = load(&path);
            let rs = run_seeds(&b, scenario);
            let up = up_count(&rs);
            let done: Vec<_> = rs.iter().filter(|r| r.data.time_s < 1000.0).collect();
            let mean = |f: &dyn Fn(&TrialReport) -> f64| {
                done.iter().map(|r| f(r)).sum::<f64>() / done.len().max(1) as f64
            };
            let ups: Vec<_> = rs.iter().filter(|r| !r.data.fall).collect();
            let mean_up = |f: &dyn Fn(&TrialReport) -> f64| {
                ups.iter().map(|r| f(r)).sum::<f64>() / ups.len().max(1) as f64
            };
            // RotateAround target in the start frame: a quarter circle left around the point
            // 0.4 m ahead ends 0.4 m forward, 0.4 m right, heading +90.
            let pos_err = |r: &TrialReport| (r.data.xdist_m - 0.4).hypot(r.data.ydist_m + 0.4);
            println!(
                "| {name} | {version} | {up}/20 | {} | {:.2} | {:.3} | {:.3} | {:.1} | {:.3} | {:.3} |",
                rs.len() - done.len(),
                mean(&|r| r.data.time_s),
                mean_up(&|r| r.data.xdist_m),
                mean_up(&|r| r.data.ydist_m),
                mean_up(&|r| r.data.direction_deg),
                mean_up(&|r| r.data.ydist_m / r.data.time_s),
                mean_up(&pos_err),
            );
        }
    }
}
