//! Validation (issue 6): a skill run on N fresh seeds with noise on, in parallel, and the
//! success rate and the spread of its measure.
//!
//! # Seeds
//! Validation seed `i` is `VALIDATION_SEED_BASE + i` (or `--seed-base B` + i): small,
//! consecutive numbers. The optimizer's training seeds are
//! `driver::seeds::experiment_seed(run_seed, iteration, experiment)`, i.e. outputs of
//! splitmix64's finalizer, spread over all of u64; [`training_seeds_overlap`] checks a
//! run's actual training seeds against the validation range, and `skillopt experiments`
//! refuses to validate on a range that meets them.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use serde::{Deserialize, Serialize};
use skillopt_skills::{Behavior, ExperimentData, wire};

use skillopt_net::{JobSpec, TrialExecutor, TrialSpec, run_trial_caught};
use skillopt_trial::{ROTATE_RADIUS_M, Scenario};

/// First validation seed unless told otherwise (2^40: far from the small run seeds, and
/// the derived training seeds are pseudo-random 64-bit values; checked per run).
pub const VALIDATION_SEED_BASE: u64 = 1 << 40;

/// The skill's measure, by scenario, in the trial's frame (x forward, y left, end - start).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeasureKind {
    /// Get-ups: the skill's time, s.
    Time,
    /// Side walks: speed in the walked direction (m/s) and |dx| (m).
    SideSpeed { left: bool },
    /// Rotate-around: final position error (m) and heading error (deg) against the
    /// quarter circle's end.
    RotateError { left: bool },
    /// The forward walk: forward speed (m/s) and |dy|, the lateral drift (m).
    WalkSpeed,
    /// The kick: how far the ball went (m) and its direction from the robot's heading
    /// (deg, left positive).
    BallTravel,
    /// Anything else: the skill's time.
    Other,
}

impl MeasureKind {
    pub fn for_scenario(s: Scenario) -> MeasureKind {
        match s {
            Scenario::GetUpBack | Scenario::GetUpFront => MeasureKind::Time,
            Scenario::SideLeft => MeasureKind::SideSpeed { left: true },
            Scenario::SideRight => MeasureKind::SideSpeed { left: false },
            Scenario::RotateLeft40 => MeasureKind::RotateError { left: true },
            Scenario::RotateRight40 => MeasureKind::RotateError { left: false },
            Scenario::Walk => MeasureKind::WalkSpeed,
            Scenario::Kick => MeasureKind::BallTravel,
            Scenario::Stand => MeasureKind::Other,
        }
    }

    /// (main measure, secondary measure) of one experiment. A get-up's secondary is its up
    /// time, which only the experiments that got up have.
    pub fn of(self, e: &ExperimentData) -> (f64, Option<f64>) {
        match self {
            MeasureKind::Time => (e.time_s, e.up_time_s),
            MeasureKind::Other => (e.time_s, None),
            MeasureKind::SideSpeed { left } => {
                let y = if left { e.ydist_m } else { -e.ydist_m };
                let v = if e.time_s > 0.0 { y / e.time_s } else { 0.0 };
                (v, Some(e.xdist_m.abs()))
            }
            MeasureKind::RotateError { left } => {
                // Rotating left around a point R ahead ends R forward and R to the right,
                // heading +90 deg (see trial::Scenario::RotateLeft40); mirrored for right.
                let (tx, ty, td) = if left {
                    (ROTATE_RADIUS_M, -ROTATE_RADIUS_M, 90.0)
                } else {
                    (ROTATE_RADIUS_M, ROTATE_RADIUS_M, -90.0)
                };
                let pos = (e.xdist_m - tx).hypot(e.ydist_m - ty);
                let dir = skillopt_trial::wrap_deg(e.direction_deg - td).abs();
                (pos, Some(dir))
            }
            MeasureKind::WalkSpeed => (e.forward_speed_m_s(), Some(e.ydist_m.abs())),
            MeasureKind::BallTravel => (e.ball_travel_m(), Some(e.ball_direction_deg())),
        }
    }

    pub fn names(self) -> (&'static str, Option<&'static str>) {
        match self {
            MeasureKind::Time => ("time_s", Some("up_time_s")),
            MeasureKind::Other => ("time_s", None),
            MeasureKind::SideSpeed { .. } => ("side_speed_m_s", Some("abs_dx_m")),
            MeasureKind::RotateError { .. } => ("position_error_m", Some("heading_error_deg")),
            MeasureKind::WalkSpeed => ("forward_speed_m_s", Some("abs_dy_m")),
            MeasureKind::BallTravel => ("ball_travel_m", Some("ball_direction_deg")),
        }
    }
}

/// Mean and (sample) standard deviation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub mean: f64,
    pub std: f64,
    pub n: usize,
}

impl Spread {
    pub fn of(xs: &[f64]) -> Option<Spread> {
        if xs.is_empty() {
            return None;
        }
        let n = xs.len();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = if n > 1 {
            xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        Some(Spread {
            mean,
            std: var.sqrt(),
            n,
        })
    }
}

/// What `skillopt validate` reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ValidationReport {
    pub behavior: String,
    pub scenario: String,
    pub noise: bool,
    pub seeds: u32,
    pub seed_base: u64,
    /// Experiments that neither fell nor failed nor timed out.
    pub successes: u32,
    pub success_rate: f64,
    pub falls: u32,
    /// Diverged or broken trials (scored as the thesis's timeout).
    pub failed: u32,
    pub timeouts: u32,
    pub measure: String,
    /// Over every experiment.
    pub measure_all: Option<Spread>,
    /// Over the successful experiments only.
    pub measure_success: Option<Spread>,
    pub secondary_measure: Option<String>,
    pub secondary_all: Option<Spread>,
    pub wall_s: f64,
    pub trials_per_s: f64,
    /// Every experiment's data line, in seed order.
    pub data: Vec<String>,
    /// The physics variants the seeds played (empty: the default physics).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub physics: Vec<String>,
}

/// Validation seed `i` of a range.
pub fn validation_seed(seed_base: u64, i: u32) -> u64 {
    seed_base.wrapping_add(u64::from(i))
}

/// Whether any training seed of a run (run seed, iterations, experiments per candidate)
/// falls inside the validation range.
pub fn training_seeds_overlap(
    run_seed: u64,
    iterations: u64,
    num_exp: usize,
    seed_base: u64,
    seeds: u32,
) -> bool {
    let end = seed_base.saturating_add(u64::from(seeds));
    (0..iterations).any(|it| {
        (0..num_exp as u32).any(|e| {
            let s = skillopt_driver::seeds::experiment_seed(run_seed, it, e);
            s >= seed_base && s < end
        })
    })
}

/// Runs `behavior` on `seeds` seeds in `threads` std threads with `executor`, on physics
/// variants (`skillopt_trial::physics`: seed `i` plays variant `i mod n`; empty = the default
/// physics), e.g. `["simspark_slip+simspark_drag"]`.
#[allow(clippy::too_many_arguments)]
pub fn validate(
    executor: Arc<dyn TrialExecutor>,
    behavior: &Behavior,
    behavior_name: &str,
    scenario: Scenario,
    seeds: u32,
    seed_base: u64,
    noise: bool,
    threads: usize,
    physics: &[String],
) -> ValidationReport {
    let mut extension = serde_json::json!({
        skillopt_trial::executor::EXT_NOISE: noise,
        // The robot the behaviour is written for (a T1-dialect file: the T1).
        skillopt_trial::executor::EXT_ROBOT: skillopt_trial::Robot::of(behavior).name(),
    });
    if !physics.is_empty() {
        extension[skillopt_trial::physics::EXT_PHYSICS] = serde_json::json!(physics);
    }
    let job = JobSpec {
        job_id: format!("validate {behavior_name}"),
        behavior_xml: behavior.to_xml(),
        robot_type: 0,
        scenario: scenario.name().to_string(),
        options: Default::default(),
        extension,
    };
    let skill_wire = wire::encode(behavior);
    let started = std::time::Instant::now();
    let next = AtomicUsize::new(0);
    let mut lines: Vec<(u32, String, bool)> = Vec::with_capacity(seeds as usize);
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads.max(1))
            .map(|_| {
                let (job, wire, next, ex) = (&job, &skill_wire, &next, &executor);
                scope.spawn(move || {
                    let mut out = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed) as u32;
                        if i >= seeds {
                            break;
                        }
                        let spec = TrialSpec {
                            trial_id: u64::from(i),
                            candidate: 0,
                            experiment: i,
                            seed: validation_seed(seed_base, i),
                            skill_wire: wire.clone(),
                        };
                        let o = run_trial_caught(ex.as_ref(), job, &spec);
                        out.push((i, o.data_line, o.failed.is_some()));
                    }
                    out
                })
            })
            .collect();
        for h in handles {
            lines.extend(
                h.join()
                    .expect("validation thread panicked outside a trial"),
            );
        }
    });
    lines.sort_by_key(|(i, _, _)| *i);
    let wall_s = started.elapsed().as_secs_f64();

    let kind = MeasureKind::for_scenario(scenario);
    let (name, secondary) = kind.names();
    let (mut successes, mut falls, mut failed, mut timeouts) = (0u32, 0u32, 0u32, 0u32);
    let (mut all, mut ok, mut sec) = (Vec::new(), Vec::new(), Vec::new());
    let mut data = Vec::with_capacity(lines.len());
    for (_, line, was_failed) in &lines {
        let d = if *was_failed {
            None
        } else {
            ExperimentData::from_line(line).ok()
        };
        let Some(d) = d else {
            failed += 1;
            data.push(if line.is_empty() {
                ExperimentData::failed().to_line()
            } else {
                line.clone()
            });
            continue;
        };
        data.push(line.clone());
        let timed_out = d.time_s >= ExperimentData::TIMEOUT_S;
        if timed_out {
            timeouts += 1;
        }
        if d.fall {
            falls += 1;
        }
        let (m, s) = kind.of(&d);
        if !timed_out {
            all.push(m);
            sec.extend(s);
        }
        if !d.fall && !timed_out {
            successes += 1;
            ok.push(m);
        }
    }
    ValidationReport {
        behavior: behavior_name.to_string(),
        scenario: scenario.name().to_string(),
        noise,
        seeds,
        seed_base,
        successes,
        success_rate: if seeds > 0 {
            f64::from(successes) / f64::from(seeds)
        } else {
            0.0
        },
        falls,
        failed,
        timeouts,
        measure: name.to_string(),
        measure_all: Spread::of(&all),
        measure_success: Spread::of(&ok),
        secondary_measure: secondary.map(str::to_string),
        secondary_all: Spread::of(&sec),
        wall_s,
        trials_per_s: f64::from(seeds) / wall_s.max(1e-9),
        data,
        physics: physics.to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skillopt_testkit::MathExecutor;

    fn behavior() -> Behavior {
        Behavior::from_str(
            include_str!("../../../behaviors/thesis/original/GetUpBack.xml"),
            "GetUpBack.xml",
        )
        .unwrap()
    }

    #[test]
    fn a_get_ups_secondary_measure_is_its_up_time_when_it_got_up() {
        let k = MeasureKind::for_scenario(Scenario::GetUpFront);
        assert_eq!(k.names(), ("time_s", Some("up_time_s")));
        let mut e = ExperimentData::failed();
        (e.time_s, e.fall, e.up_time_s) = (0.86, false, Some(1.04));
        assert_eq!(k.of(&e), (0.86, Some(1.04)));
        e.up_time_s = None;
        assert_eq!(k.of(&e), (0.86, None));
        let stand = MeasureKind::for_scenario(Scenario::Stand);
        assert_eq!((stand.names().1, stand.of(&e).1), (None, None));
    }

    #[test]
    fn spread_is_mean_and_sample_std() {
        let s = Spread::of(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(s.mean, 2.5);
        assert!((s.std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert!(Spread::of(&[]).is_none());
    }

    #[test]
    fn validation_is_independent_of_thread_count_and_counts_failures() {
        let b = behavior();
        let mut ex = MathExecutor::default();
        // 40 seeds of GetUpBack from seed 5, noisy, on `threads` threads.
        let run = |ex: &MathExecutor, threads| {
            validate(
                Arc::new(ex.clone()),
                &b,
                "b",
                Scenario::GetUpBack,
                40,
                5,
                true,
                threads,
                &[],
            )
        };
        let one = run(&ex, 1);
        let three = run(&ex, 3);
        assert_eq!(one.data, three.data);
        assert_eq!(one.successes, 40);
        assert_eq!(one.success_rate, 1.0);
        assert!(
            one.measure_all.unwrap().std > 0.0,
            "seeded noise must differ per seed"
        );
        ex.fail_one_in = 4;
        let bad = run(&ex, 2);
        assert!(bad.failed > 0 && bad.failed < 40, "{}", bad.failed);
        assert_eq!(bad.successes + bad.failed, 40);
    }

    #[test]
    fn seeds_play_the_physics_variant_asked_for() {
        // The real sim: the same seeds on SimSpark's drag and slip end elsewhere than on the
        // default physics, the same again when repeated, and the report says which physics.
        let b = behavior();
        let ex: Arc<dyn TrialExecutor> = Arc::new(skillopt_trial::SimExecutor::new());
        let run = |physics: &[String]| {
            validate(
                ex.clone(),
                &b,
                "b",
                Scenario::GetUpBack,
                2,
                5,
                true,
                2,
                physics,
            )
        };
        let default = run(&[]);
        let variant = vec!["rapier".to_string()];
        let simspark = run(&variant);
        assert!(default.physics.is_empty());
        assert_eq!(simspark.physics, variant);
        assert_ne!(default.data, simspark.data);
        assert_eq!(simspark.data, run(&variant).data);
    }

    #[test]
    fn rotate_error_is_zero_at_the_quarter_circle_end() {
        let mut d = ExperimentData::failed();
        d.time_s = 5.0;
        d.xdist_m = 0.4;
        d.ydist_m = -0.4;
        d.direction_deg = 90.0;
        let (p, h) = MeasureKind::RotateError { left: true }.of(&d);
        assert!(p.abs() < 1e-12 && h.unwrap().abs() < 1e-12);
        d.ydist_m = -0.1;
        assert!((MeasureKind::RotateError { left: true }.of(&d).0 - 0.3).abs() < 1e-12);
        d.ydist_m = 0.8;
        let (v, dx) = MeasureKind::SideSpeed { left: true }.of(&d);
        assert!((v - 0.16).abs() < 1e-12 && (dx.unwrap() - 0.4).abs() < 1e-12);
    }

    #[test]
    fn walk_and_kick_measure_speed_drift_and_the_ball() {
        assert_eq!(
            MeasureKind::for_scenario(Scenario::Walk),
            MeasureKind::WalkSpeed
        );
        assert_eq!(
            MeasureKind::for_scenario(Scenario::Kick),
            MeasureKind::BallTravel
        );
        let mut d = ExperimentData::failed();
        d.time_s = 4.0;
        d.xdist_m = 2.8;
        d.ydist_m = -0.3;
        let (v, dy) = MeasureKind::WalkSpeed.of(&d);
        assert!((v - 0.7).abs() < 1e-12 && (dy.unwrap() - 0.3).abs() < 1e-12);
        d.bdistx_m = 2.0;
        d.bdisty_m = 2.0;
        let (travel, dir) = MeasureKind::BallTravel.of(&d);
        assert!((travel - 8f64.sqrt()).abs() < 1e-12 && (dir.unwrap() - 45.0).abs() < 1e-12);
        assert_eq!(
            MeasureKind::WalkSpeed.names(),
            ("forward_speed_m_s", Some("abs_dy_m"))
        );
    }

    #[test]
    fn derived_training_seeds_miss_the_validation_range() {
        // A thesis-scale run's seeds (500 iterations x 14 experiments) against the default range.
        assert!(!training_seeds_overlap(
            1,
            501,
            14,
            VALIDATION_SEED_BASE,
            100
        ));
        // ... and the check does find a seed that is in range.
        let s = skillopt_driver::seeds::experiment_seed(1, 3, 2);
        assert!(training_seeds_overlap(1, 4, 3, s - 1, 2));
    }
}
