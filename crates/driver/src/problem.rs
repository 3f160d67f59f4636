//! What the config leaves implicit: the scenario an objective is measured in, and the
//! objective's main measure (the y axis of the thesis's figures 6.2-6.12).

use skillopt_optimizer::Objective;
use skillopt_optimizer::objective::GetUp;
use skillopt_skills::ExperimentData;
use skillopt_trial::Scenario;

/// The trial scenario for an objective and its skill file.
///
/// The thesis's configs do not name the experiment; it follows from the objective and,
/// where an objective has two mirror-image set-ups, from the skill: a get-up skill whose
/// file name says "Front" gets up from the front, otherwise from the back; a side walk
/// whose file says "Right" walks right, otherwise left; a rotation whose
/// target heading is negative (or whose file says "Right") turns right.
pub fn scenario_for(objective: &Objective, behavior_file: &str) -> Scenario {
    let stem = std::path::Path::new(behavior_file)
        .file_stem()
        .map(|s| s.to_string_lossy().to_lowercase())
        .unwrap_or_default();
    let right = stem.contains("right");
    match objective {
        Objective::GetUp(_) | Objective::GetUpShaped(_) => {
            if stem.contains("front") {
                Scenario::GetUpFront
            } else {
                Scenario::GetUpBack
            }
        }
        Objective::SideWalk(_) => {
            // Not from `y_sign`: the objective's sign follows the thesis's SimSpark
            // frame, the file name says which skill this is.
            if right {
                Scenario::SideRight
            } else {
                Scenario::SideLeft
            }
        }
        Objective::RotateAround(w) => {
            if w.target_direction_deg < 0.0 || right {
                Scenario::RotateRight40
            } else {
                Scenario::RotateLeft40
            }
        }
        Objective::KickDistance(_) => Scenario::Kick,
        Objective::WalkSpeed(_) => Scenario::Walk,
    }
}

/// Name (with unit) of the objective's main measure.
pub fn measure_name(objective: &Objective) -> &'static str {
    match objective {
        // The up time when the objective scores it (`w_u`, ours), else the thesis's skill time.
        Objective::GetUp(w) if w.w_u != 0.0 => "up time (s)",
        Objective::GetUp(_) | Objective::GetUpShaped(_) => "time to get up (s)",
        Objective::SideWalk(_) => "side speed (m/s)",
        Objective::RotateAround(_) => "rotation (deg)",
        Objective::KickDistance(_) => "kick distance (m)",
        Objective::WalkSpeed(_) => "walk speed (m/s)",
    }
}

/// The main measure of one candidate: the mean, over the experiments its score counts
/// (all but the costliest one, thesis 5.5.4), of the quantity the objective rewards:
/// get-up time (the up time, [`GetUp::charged_up_time_s`], when `w_u` scores it); lateral
/// speed in the rewarded direction; heading change; ball distance forward; forward speed.
/// None without experiments.
pub fn measure(objective: &Objective, experiments: &[ExperimentData]) -> Option<f64> {
    if experiments.is_empty() {
        return None;
    }
    let per = |e: &ExperimentData| -> f64 {
        let speed = |d: f64| if e.time_s > 0.0 { d / e.time_s } else { 0.0 };
        match objective {
            Objective::GetUp(w) if w.w_u != 0.0 => GetUp::charged_up_time_s(e),
            Objective::GetUp(_) | Objective::GetUpShaped(_) => e.time_s,
            Objective::SideWalk(w) => speed(w.y_sign * e.ydist_m),
            Objective::RotateAround(_) => e.direction_deg,
            Objective::KickDistance(_) => e.bdistx_m,
            Objective::WalkSpeed(_) => speed(e.xdist_m),
        }
    };
    // The first of the costliest experiments is the one the score leaves out.
    let worst = (experiments.len() > 1).then(|| {
        let costs: Vec<f64> = experiments.iter().map(|e| objective.cost(e)).collect();
        let mut w = 0;
        for (i, c) in costs.iter().enumerate() {
            if *c > costs[w] {
                w = i;
            }
        }
        w
    });
    let kept: Vec<f64> = experiments
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != worst)
        .map(|(_, e)| per(e))
        .collect();
    let m = kept.iter().sum::<f64>() / kept.len() as f64;
    m.is_finite().then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenarios_follow_objective_and_file() {
        let g = Objective::default_for("get_up").unwrap();
        assert_eq!(
            scenario_for(&g, "behaviors/GetUpFront.xml"),
            Scenario::GetUpFront
        );
        assert_eq!(scenario_for(&g, "x/GetUpBack.xml"), Scenario::GetUpBack);
        let s = Objective::default_for("side_walk").unwrap();
        assert_eq!(scenario_for(&s, "SideLeft.xml"), Scenario::SideLeft);
        assert_eq!(scenario_for(&s, "SideRight.xml"), Scenario::SideRight);
        let r = Objective::default_for("rotate_around").unwrap();
        assert_eq!(
            scenario_for(&r, "RotAroundRight40.xml"),
            Scenario::RotateRight40
        );
    }

    #[test]
    fn get_up_measure_is_the_mean_time_without_the_worst_experiment() {
        let g = Objective::default_for("get_up").unwrap();
        let mut a = ExperimentData::failed();
        a.fall = false;
        a.time_s = 2.0;
        let mut b = a;
        b.time_s = 4.0;
        let mut c = a;
        c.time_s = 3.0;
        // b costs most (slowest): left out, as the score leaves it out.
        assert_eq!(measure(&g, &[a, b, c]), Some(2.5));
        // A fall costs more than any time: the fallen one is left out.
        let mut f = a;
        f.time_s = 1.0;
        f.fall = true;
        assert_eq!(measure(&g, &[f, b]), Some(4.0));
        assert_eq!(measure(&g, &[a]), Some(2.0));
        assert_eq!(measure(&g, &[]), None);
    }

    #[test]
    fn an_up_time_objective_measures_the_up_time() {
        let u = Objective::GetUp(GetUp {
            w_t: 0.0,
            w_s: 500.0,
            w_u: 50.0,
        });
        assert_eq!(measure_name(&u), "up time (s)");
        let mut a = ExperimentData::failed();
        (a.fall, a.time_s, a.up_time_s) = (false, 1.3, Some(1.5));
        let mut b = a;
        b.up_time_s = Some(1.75);
        let mut lean = a;
        lean.up_time_s = None;
        // the lean is charged 1.3 + 3 s and left out as the costliest
        assert_eq!(measure(&u, &[a, b, lean]), Some(1.625));
        assert_eq!(measure(&u, &[a, lean]), Some(1.5));
        // the thesis's objective keeps measuring the skill's length
        let g = Objective::default_for("get_up").unwrap();
        assert_eq!(measure(&g, &[a, b]), Some(1.3));
    }
}
