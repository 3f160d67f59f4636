//! The objective functions of chapter 6 as costs (lower = better) and the thesis's score of one
//! candidate: the mean over its `numExp` experiments without the worst one (5.5.4).
//!
//! The thesis writes each objective as a utility `f` (higher = better, e.g. eq. 6.3
//! `f = 1000 - t w_t - s w_s`); our cost is exactly `-f`, so a thesis score (tables 6.2-6.9) is
//! `-cost`. A failed experiment ([`ExperimentData::failed`]: time 1000 s, fallen) scores like the
//! thesis's timeout.

use serde::{Deserialize, Serialize};
use skillopt_skills::ExperimentData;

/// Eq. 6.3-6.4 (GetUpBack and GetUpFront): `f = 1000 - t w_t - s w_s`, `s` = 1 if fallen.
///
/// **Our extension (issue 14): the up time**, `- u w_u` with `u` the experiment's
/// [`ExperimentData::up_time_s`] (FC Portugal's measure: from the first skill cycle until the
/// robot is up for good). The thesis's `t` is the skill's length, and a get-up that ends its
/// skill leaning straightens in the wait at its own pace (ours 0.14-0.22 s after the skill;
/// docs/experiments.md), so `t` can shrink while the robot is up no sooner. An experiment
/// without an up time (it fell, or ended leaning by FCP's 30 deg rule) counts as up
/// [`GetUp::NO_UP_TIME_EXTRA_S`] after its skill's end: later than any get-up scenario's wait
/// lets it be up, so an up always beats a lean. `w_u` = 0 (the default) is eq. 6.3 exactly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GetUp {
    pub w_t: f64,
    pub w_s: f64,
    /// Cost per second of up time (ours; 0 = the thesis's eq. 6.3).
    pub w_u: f64,
}

impl GetUp {
    /// The up time charged to an experiment that has none: its skill time plus this (the
    /// get-up scenarios wait 2 s after the skill).
    pub const NO_UP_TIME_EXTRA_S: f64 = 3.0;

    /// `u` of the up-time term (see [`GetUp`]).
    pub fn charged_up_time_s(e: &ExperimentData) -> f64 {
        e.up_time_s.unwrap_or(e.time_s + Self::NO_UP_TIME_EXTRA_S)
    }
}

impl Default for GetUp {
    fn default() -> Self {
        Self {
            w_t: 10.0,
            w_s: 500.0,
            w_u: 0.0,
        }
    }
}

/// Ours (issue 11, session 7): eq. 6.3 with partial credit for falls,
/// `f = 1000 - t w_t - s w_s + m w_m`, `m` = [`ExperimentData::standing`] in [0, 1] (how
/// near to standing the robot came and how long it stayed there; 0 when not measured).
///
/// Eq. 6.3 ranks two falls only by the skill's length `t`, so while every trial of every
/// candidate falls (the T1's throws on the session-6 physics) a search has no signal, or the
/// wrong one (shorter skills). Here a fall that gets higher, or stays near standing for part
/// of the hold, beats one that lies down at once, and an up beats any fall: the up's `m` is >= 0 and a fall's at
/// most 1, so with `w_m < w_s` an up with time `t_up` beats every fall with time `t_fall`
/// whenever `(t_up - t_fall) w_t < w_s - w_m` (defaults: 300, i.e. 30 s of skill-time
/// difference, far beyond any get-up's length). Between ups `m` rewards the ones that end
/// more upright (the marginal, leaning ups of docs/experiments.md). `w_m = 0` is eq. 6.3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GetUpShaped {
    pub w_t: f64,
    pub w_s: f64,
    /// Utility per unit of `standing` (must be >= 0 and below `w_s`).
    pub w_m: f64,
}

impl Default for GetUpShaped {
    fn default() -> Self {
        Self {
            w_t: 10.0,
            w_s: 500.0,
            w_m: 200.0,
        }
    }
}

impl GetUpShaped {
    /// Why these weights cannot keep "an up beats any fall", if they cannot.
    pub fn check(&self) -> Result<(), String> {
        if !(self.w_m >= 0.0 && self.w_m < self.w_s && self.w_t.is_finite()) {
            return Err(format!(
                "get_up_shaped needs 0 <= w_m < w_s (and finite weights) so that any get-up \
                 beats any fall; got w_m = {}, w_s = {}, w_t = {}",
                self.w_m, self.w_s, self.w_t
            ));
        }
        Ok(())
    }
}

/// Eq. 6.5-6.6 (SideWalk): `f = 1000 + (-dy / dt) w_y - |dx| w_x - s w_s - k w_k`,
/// `k` = 1 if `-dy < min_step_m` (0.1 m). The thesis's `-dy` is written `y_sign * dy`: skillopt's
/// trials measure in the robot's start frame with y to the robot's **left**, so SideWalkLeft is
/// `y_sign = +1` (the default); -1 optimizes the mirrored skill (SideWalkRight).
///
/// **Our extension (issue 14): a heading term** `- |direction| w_h`, `direction` the heading
/// change over the walk in degrees. The thesis's eq. 6.5 penalises forward drift `|dx|` but not
/// turning, and a side walk that turns is not a side walk: the thesis's SideLeft turns by about
/// -129 deg in 4 s on our simulator and its optimized versions keep turning. `w_h` = 0 (the
/// default) is the thesis's objective exactly, so the thesis's own configs keep it;
/// configs/sideleft.toml sets `w_h = 0.1`: 10 deg of turn cost as much as 0.1 m/s of sideways
/// speed, and the original's 129 deg (12.9) outweigh any speed the walk reaches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SideWalk {
    pub w_y: f64,
    pub w_x: f64,
    pub w_s: f64,
    pub w_k: f64,
    pub min_step_m: f64,
    pub y_sign: f64,
    /// Cost per degree of heading change (ours; 0 = the thesis's eq. 6.5).
    pub w_h: f64,
}

impl Default for SideWalk {
    fn default() -> Self {
        Self {
            w_y: 10.0,
            w_x: 5.0,
            w_s: 500.0,
            w_k: 200.0,
            min_step_m: 0.1,
            y_sign: 1.0,
            w_h: 0.0,
        }
    }
}

/// Eq. 6.7 (RotateAround):
/// `f = 1000 + ((1 - E_y) w_p + (1 - E_x) w_p + (1 - E_d) w_d) w_e - t w_t - s w_s`,
/// with `E_x, E_y` the absolute errors (m) of the displacement against the target and `E_d`
/// the heading error (degrees). Thesis: `w_p` = 200 (its `w_x = w_y`), `w_d` = 1, `w_e` = 20
/// (the "final weight", also called `w_t` there), `w_t` = 10, `w_s` = 5000. The target: a
/// quarter circle of radius 0.4 m turning left (heading +90 degrees) around a point 0.4 m in front
/// of the robot. In skillopt's trial frame (x forward, y left, from where the skill started)
/// that is a displacement of (+0.4, -0.4) m, heading +90 degrees (the thesis writes it in its
/// agent's frame as (0, 0.4) from (0.4, 0)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotateAround {
    pub target_x_m: f64,
    pub target_y_m: f64,
    pub target_direction_deg: f64,
    pub w_p: f64,
    pub w_d: f64,
    pub w_e: f64,
    pub w_t: f64,
    pub w_s: f64,
}

impl Default for RotateAround {
    fn default() -> Self {
        Self {
            target_x_m: 0.4,
            target_y_m: -0.4,
            target_direction_deg: 90.0,
            w_p: 200.0,
            w_d: 1.0,
            w_e: 20.0,
            w_t: 10.0,
            w_s: 5000.0,
        }
    }
}

/// Ours, in the thesis's style (it names a kick as future work): ball distance forward, its
/// sideways deviation and a fall: `f = 1000 + bdistx w_bx - |bdisty| w_by - s w_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KickDistance {
    pub w_bx: f64,
    pub w_by: f64,
    pub w_s: f64,
}

impl Default for KickDistance {
    fn default() -> Self {
        Self {
            w_bx: 100.0,
            w_by: 50.0,
            w_s: 500.0,
        }
    }
}

/// Ours, eq. 6.5 turned forward: `f = 1000 + (dx / dt) w_v - |dy| w_y - s w_s - |direction| w_h`,
/// `direction` the heading change over the walk in degrees (the short way round). `w_h` = 0 (the
/// default) leaves the term out: session 12's walk (configs/walk.toml) drifted 13 deg (sd) in
/// 4 s with it off; a forward walk that turns is not a forward walk (issue 14).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WalkSpeed {
    pub w_v: f64,
    pub w_y: f64,
    pub w_s: f64,
    /// Cost per degree of heading change (0: no heading term).
    pub w_h: f64,
}

impl Default for WalkSpeed {
    fn default() -> Self {
        Self {
            w_v: 100.0,
            w_y: 5.0,
            w_s: 500.0,
            w_h: 0.0,
        }
    }
}

/// An objective with its weights.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "objective", rename_all = "snake_case")]
pub enum Objective {
    GetUp(GetUp),
    GetUpShaped(GetUpShaped),
    SideWalk(SideWalk),
    RotateAround(RotateAround),
    KickDistance(KickDistance),
    WalkSpeed(WalkSpeed),
}

fn fell(e: &ExperimentData) -> f64 {
    if e.fall { 1.0 } else { 0.0 }
}

/// Ours (issue 14): `f - |direction| w_h`, the heading term of the side walk's and the forward
/// walk's objectives (direction the short way round). Skipped at `w_h` = 0, so the thesis's
/// objective and the walks optimized without the term keep their scores bit for bit (no
/// `- 0 * x` question, e.g. with a non-finite heading).
fn minus_heading(f: f64, direction_deg: f64, w_h: f64) -> f64 {
    if w_h == 0.0 {
        f
    } else {
        f - wrap_deg(direction_deg).abs() * w_h
    }
}

/// Wraps an angle difference into [-180, 180).
fn wrap_deg(a: f64) -> f64 {
    (a + 180.0).rem_euclid(360.0) - 180.0
}

impl Objective {
    pub const NAMES: [&'static str; 6] = [
        "get_up",
        "get_up_shaped",
        "side_walk",
        "rotate_around",
        "kick_distance",
        "walk_speed",
    ];

    /// Thesis weights for the objective with this config name.
    pub fn default_for(name: &str) -> Option<Self> {
        Some(match name {
            "get_up" => Self::GetUp(GetUp::default()),
            "get_up_shaped" => Self::GetUpShaped(GetUpShaped::default()),
            "side_walk" => Self::SideWalk(SideWalk::default()),
            "rotate_around" => Self::RotateAround(RotateAround::default()),
            "kick_distance" => Self::KickDistance(KickDistance::default()),
            "walk_speed" => Self::WalkSpeed(WalkSpeed::default()),
            _ => return None,
        })
    }

    pub fn name(&self) -> &'static str {
        match self {
            Self::GetUp(_) => "get_up",
            Self::GetUpShaped(_) => "get_up_shaped",
            Self::SideWalk(_) => "side_walk",
            Self::RotateAround(_) => "rotate_around",
            Self::KickDistance(_) => "kick_distance",
            Self::WalkSpeed(_) => "walk_speed",
        }
    }

    /// The utility `f` of one experiment (higher = better): the thesis's, or for our
    /// objectives (`get_up_shaped`, the side walk's heading term) our extension of it.
    pub fn thesis_utility(&self, e: &ExperimentData) -> f64 {
        let s = fell(e);
        let t = e.time_s;
        match self {
            Self::GetUp(w) => {
                let f = 1000.0 - t * w.w_t - s * w.w_s;
                // Skipped at 0, so eq. 6.3's scores stay bit for bit.
                if w.w_u == 0.0 {
                    f
                } else {
                    f - GetUp::charged_up_time_s(e) * w.w_u
                }
            }
            Self::GetUpShaped(w) => {
                let m = e.standing.unwrap_or(0.0).clamp(0.0, 1.0);
                1000.0 - t * w.w_t - s * w.w_s + m * w.w_m
            }
            Self::SideWalk(w) => {
                let lateral = w.y_sign * e.ydist_m;
                let speed = if t > 0.0 { lateral / t } else { 0.0 };
                let k = if lateral < w.min_step_m { 1.0 } else { 0.0 };
                let f = 1000.0 + speed * w.w_y - e.xdist_m.abs() * w.w_x - s * w.w_s - k * w.w_k;
                minus_heading(f, e.direction_deg, w.w_h)
            }
            Self::RotateAround(w) => {
                let ex = (e.xdist_m - w.target_x_m).abs();
                let ey = (e.ydist_m - w.target_y_m).abs();
                let ed = wrap_deg(e.direction_deg - w.target_direction_deg).abs();
                1000.0 + ((1.0 - ey) * w.w_p + (1.0 - ex) * w.w_p + (1.0 - ed) * w.w_d) * w.w_e
                    - t * w.w_t
                    - s * w.w_s
            }
            Self::KickDistance(w) => {
                1000.0 + e.bdistx_m * w.w_bx - e.bdisty_m.abs() * w.w_by - s * w.w_s
            }
            Self::WalkSpeed(w) => {
                let speed = if t > 0.0 { e.xdist_m / t } else { 0.0 };
                let f = 1000.0 + speed * w.w_v - e.ydist_m.abs() * w.w_y - s * w.w_s;
                minus_heading(f, e.direction_deg, w.w_h)
            }
        }
    }

    /// Cost of one experiment: `-thesis_utility`.
    pub fn cost(&self, e: &ExperimentData) -> f64 {
        -self.thesis_utility(e)
    }

    /// The plain mean cost of the experiments, none dropped (robust scoring's score of a
    /// confirmed candidate; `f64::MAX` for none).
    pub fn mean_cost(&self, experiments: &[ExperimentData]) -> f64 {
        if experiments.is_empty() {
            return f64::MAX;
        }
        experiments.iter().map(|e| self.cost(e)).sum::<f64>() / experiments.len() as f64
    }

    /// Score of one candidate from its experiments (5.5.4): the mean cost without the worst.
    pub fn score(&self, experiments: &[ExperimentData]) -> f64 {
        let costs: Vec<f64> = experiments.iter().map(|e| self.cost(e)).collect();
        mean_without_worst(&costs)
    }
}

/// Score of one candidate under `objective` (see [`Objective::score`]).
pub fn score(objective: &Objective, experiments: &[ExperimentData]) -> f64 {
    objective.score(experiments)
}

/// The mean without the single highest (worst) cost; with one value, that value; with none,
/// the cost of a failed experiment is unknown, so `f64::MAX`.
pub fn mean_without_worst(costs: &[f64]) -> f64 {
    match costs.len() {
        0 => f64::MAX,
        1 => costs[0],
        n => {
            let worst = costs.iter().cloned().fold(f64::MIN, f64::max);
            (costs.iter().sum::<f64>() - worst) / (n - 1) as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exp(time_s: f64, fall: bool) -> ExperimentData {
        ExperimentData {
            time_s,
            fall,
            ..ExperimentData::failed()
        }
    }

    #[test]
    fn get_up_with_w_u_scores_the_up_time_and_charges_a_lean_more_than_any_up() {
        let thesis = Objective::default_for("get_up").unwrap();
        let o = Objective::GetUp(GetUp {
            w_t: 0.0,
            w_s: 500.0,
            w_u: 50.0,
        });
        let up = |t: f64, u: f64| ExperimentData {
            up_time_s: Some(u),
            ..exp(t, false)
        };
        // the thesis's objective does not see the up time
        assert_eq!(thesis.cost(&up(1.3, 1.5)), thesis.cost(&up(1.3, 1.0)));
        assert_eq!(thesis.cost(&up(1.3, 1.5)), thesis.cost(&exp(1.3, false)));
        // with w_u the sooner up wins, whatever the skill's length
        assert!(o.cost(&up(1.3, 1.0)) < o.cost(&up(1.0, 1.2)));
        assert_eq!(o.cost(&up(1.3, 1.0)), -(1000.0 - 50.0));
        // a lean (not fallen, no up time) costs more than an up at the end of the wait
        let lean = exp(1.3, false);
        assert!(o.cost(&lean) > o.cost(&up(1.3, 1.3 + 2.0)));
        assert_eq!(o.cost(&lean), -(1000.0 - (1.3 + 3.0) * 50.0));
        // and a fall more than a lean
        assert!(o.cost(&exp(1.3, true)) > o.cost(&lean));
    }

    #[test]
    fn get_up_is_eq_6_3_and_the_thesis_score_is_minus_the_cost() {
        let o = Objective::default_for("get_up").unwrap();
        // 1.95 s, no fall -> 1000 - 19.5 = 980.5 (table 6.2's best is 980.72, a mean)
        assert!((o.cost(&exp(1.95, false)) + 980.5).abs() < 1e-9);
        assert!((o.cost(&exp(1.95, true)) + 480.5).abs() < 1e-9);
        // a timeout is 1000 s and a fall: far worse than any real get-up
        assert!((o.cost(&ExperimentData::failed()) - 9500.0).abs() < 1e-9);
    }

    fn held(time_s: f64, fall: bool, hold: f64) -> ExperimentData {
        ExperimentData {
            standing: Some(hold),
            up_time_s: None,
            ..exp(time_s, fall)
        }
    }

    #[test]
    fn get_up_shaped_ranks_a_near_stand_above_a_fall_and_any_up_above_both() {
        let o = Objective::default_for("get_up_shaped").unwrap();
        let lying = held(1.7, true, 0.0);
        let near = held(1.7, true, 0.6);
        let nearer = held(1.7, true, 0.95);
        let up = held(1.7, false, 0.9);
        let slow_leaning_up = held(3.1, false, 0.0);
        // lower cost = better
        assert!(o.cost(&near) < o.cost(&lying));
        assert!(o.cost(&nearer) < o.cost(&near));
        assert!(o.cost(&up) < o.cost(&nearer));
        // an up that holds nothing and takes 1.4 s longer still beats the best fall
        assert!(o.cost(&slow_leaning_up) < o.cost(&held(1.7, true, 1.0)));
        // and a faster up beats a slower one that holds as well
        assert!(o.cost(&held(1.5, false, 0.9)) < o.cost(&up));
        // exact values: 1000 - 17 - 500 + 0.6 * 200 = 603
        assert!((o.cost(&near) + 603.0).abs() < 1e-9);
        // unmeasured (the Nao, old lines) = no credit: eq. 6.3 exactly
        let thesis = Objective::default_for("get_up").unwrap();
        assert_eq!(o.cost(&exp(1.7, true)), thesis.cost(&exp(1.7, true)));
        assert_eq!(o.cost(&exp(1.7, false)), thesis.cost(&exp(1.7, false)));
        // the thesis's get_up ignores the hold: no signal between falls
        assert_eq!(thesis.cost(&near), thesis.cost(&lying));
        // a failed trial stays the worst
        assert!(o.cost(&ExperimentData::failed()) > o.cost(&lying));
    }

    #[test]
    fn get_up_shaped_weights_that_could_rank_a_fall_above_an_up_are_refused() {
        assert!(GetUpShaped::default().check().is_ok());
        let bad = GetUpShaped {
            w_m: 500.0,
            ..GetUpShaped::default()
        };
        let e = bad.check().unwrap_err();
        assert!(e.contains("w_m < w_s"), "{e}");
        assert!(
            GetUpShaped {
                w_m: -1.0,
                ..GetUpShaped::default()
            }
            .check()
            .is_err()
        );
    }

    #[test]
    fn score_drops_only_the_worst_experiment() {
        let o = Objective::GetUp(GetUp::default());
        let runs = [exp(2.0, false), exp(2.0, false), ExperimentData::failed()];
        assert!((o.score(&runs) + 980.0).abs() < 1e-9);
        let two_failed = [
            exp(2.0, false),
            ExperimentData::failed(),
            ExperimentData::failed(),
        ];
        assert!(
            o.score(&two_failed) > 4000.0,
            "a second failure still counts"
        );
        assert_eq!(mean_without_worst(&[3.0]), 3.0);
        // Robust scoring's mean keeps the failure.
        assert!((o.mean_cost(&runs) - (-980.0 * 2.0 + 9500.0) / 3.0).abs() < 1e-9);
        assert_eq!(o.mean_cost(&[]), f64::MAX);
        assert_eq!(mean_without_worst(&[]), f64::MAX);
    }

    #[test]
    fn side_walk_is_eq_6_5_with_the_step_condition_6_6() {
        let o = Objective::default_for("side_walk").unwrap();
        let e = ExperimentData {
            time_s: 5.0,
            fall: false,
            xdist_m: 0.12,
            ydist_m: 1.2,
            ..ExperimentData::failed()
        };
        // 1000 + 0.24 * 10 - 0.12 * 5 = 1001.8 (table 6.7's TS: 1001.81)
        assert!((-o.cost(&e) - 1001.8).abs() < 1e-9);
        let short = ExperimentData { ydist_m: 0.05, ..e };
        assert!((-o.cost(&short) - (1000.0 + 0.01 * 10.0 - 0.6 - 200.0)).abs() < 1e-9);
        let right = Objective::SideWalk(SideWalk {
            y_sign: -1.0,
            ..SideWalk::default()
        });
        assert!(
            right.cost(&ExperimentData { ydist_m: -1.2, ..e }) == o.cost(&e),
            "mirror"
        );
    }

    #[test]
    fn side_walk_heading_term_is_ours_and_off_at_the_thesis_weights() {
        let thesis = Objective::default_for("side_walk").unwrap();
        let e = ExperimentData {
            time_s: 4.0,
            fall: false,
            xdist_m: 0.1,
            ydist_m: 0.8,
            direction_deg: -129.0,
            ..ExperimentData::failed()
        };
        let straight = ExperimentData {
            direction_deg: 0.0,
            ..e
        };
        // The thesis's eq. 6.5 does not see the turn: the same utility, bit for bit.
        assert_eq!(thesis.cost(&e).to_bits(), thesis.cost(&straight).to_bits());
        assert!((-thesis.cost(&e) - (1000.0 + 0.2 * 10.0 - 0.1 * 5.0)).abs() < 1e-12);
        let ours = Objective::SideWalk(SideWalk {
            w_h: 0.1,
            ..SideWalk::default()
        });
        // -|direction| w_h: 129 deg cost 12.9, more than the whole speed term.
        assert!((ours.cost(&e) - thesis.cost(&e) - 12.9).abs() < 1e-9);
        assert_eq!(ours.cost(&straight), thesis.cost(&straight));
        // Left and right turns cost the same; a wrapped heading counts as its short way round.
        let left = ExperimentData {
            direction_deg: 129.0,
            ..e
        };
        assert_eq!(ours.cost(&left), ours.cost(&e));
        let wrapped = ExperimentData {
            direction_deg: 350.0,
            ..e
        };
        assert!((ours.cost(&wrapped) - ours.cost(&straight) - 1.0).abs() < 1e-9);
        // A straighter, slower walk beats a fast one that turns.
        let fast_turning = ExperimentData {
            ydist_m: 1.2,
            direction_deg: -60.0,
            ..e
        };
        let slow_straight = ExperimentData {
            ydist_m: 0.8,
            direction_deg: -5.0,
            ..e
        };
        assert!(ours.cost(&slow_straight) < ours.cost(&fast_turning));
        assert!(thesis.cost(&slow_straight) > thesis.cost(&fast_turning));
    }

    /// A rotate-around experiment that ends exactly on RotateAround's default target (2 s, no
    /// fall, (0.4, -0.4) m, 90 deg).
    fn rotated_onto_the_default_target() -> ExperimentData {
        ExperimentData {
            time_s: 2.0,
            fall: false,
            xdist_m: 0.4,
            ydist_m: -0.4,
            direction_deg: 90.0,
            bdistx_m: 0.0,
            bdisty_m: 0.0,
            standing: None,
            up_time_s: None,
        }
    }

    #[test]
    fn rotate_around_already_weighs_its_heading_error() {
        // Eq. 6.7's (1 - E_d) w_d w_e: 20 per degree off the target heading, as much as
        // 5 mm of position error; no term of ours is needed (docs/experiments.md).
        let o = Objective::default_for("rotate_around").unwrap();
        let on = rotated_onto_the_default_target();
        let turned_less = ExperimentData {
            direction_deg: 80.0,
            ..on
        };
        assert!((o.cost(&turned_less) - o.cost(&on) - 200.0).abs() < 1e-9);
        let off_5mm = ExperimentData {
            xdist_m: 0.405,
            ..on
        };
        assert!((o.cost(&off_5mm) - o.cost(&on) - 20.0).abs() < 1e-9);
    }

    #[test]
    fn rotate_around_is_eq_6_7_and_its_target_is_a_parameter() {
        let o = Objective::default_for("rotate_around").unwrap();
        let perfect = rotated_onto_the_default_target();
        // 1000 + (200 + 200 + 1) * 20 - 20
        assert!((-o.cost(&perfect) - (1000.0 + 401.0 * 20.0 - 20.0)).abs() < 1e-9);
        let off = ExperimentData {
            xdist_m: 0.3,
            direction_deg: -268.0,
            ..perfect
        }; // 92 deg, wrapped
        assert!(
            (-o.cost(&off) - (1000.0 + (200.0 + 0.9 * 200.0 + (1.0 - 2.0)) * 20.0 - 20.0)).abs()
                < 1e-9
        );
        let elsewhere = Objective::RotateAround(RotateAround {
            target_x_m: 0.3,
            target_direction_deg: 92.0,
            ..RotateAround::default()
        });
        assert!((elsewhere.cost(&off) - o.cost(&perfect)).abs() < 1e-9);
    }

    #[test]
    fn kick_and_walk_reward_distance_and_speed() {
        let k = Objective::default_for("kick_distance").unwrap();
        let e = ExperimentData {
            bdistx_m: 5.0,
            bdisty_m: 0.5,
            fall: false,
            time_s: 1.0,
            xdist_m: 0.0,
            ydist_m: 0.0,
            direction_deg: 0.0,
            standing: None,
            up_time_s: None,
        };
        let e2 = ExperimentData { bdistx_m: 6.0, ..e };
        assert!(k.cost(&e2) < k.cost(&e));
        let w = Objective::default_for("walk_speed").unwrap();
        let slow = ExperimentData {
            xdist_m: 3.0,
            time_s: 10.0,
            ..e
        };
        let fast = ExperimentData {
            xdist_m: 6.0,
            ..slow
        };
        assert!(w.cost(&fast) < w.cost(&slow));
        assert!(w.cost(&ExperimentData { fall: true, ..fast }) > w.cost(&slow));
        // The heading term: off by default (a turn costs nothing), on with w_h; left and right
        // turns cost the same, a wrapped heading counts the short way round.
        let turned = ExperimentData {
            direction_deg: 30.0,
            ..fast
        };
        assert_eq!(w.cost(&turned), w.cost(&fast));
        let Objective::WalkSpeed(ws) = w else {
            unreachable!()
        };
        let h = Objective::WalkSpeed(WalkSpeed { w_h: 2.0, ..ws });
        assert!((h.cost(&turned) - h.cost(&fast) - 60.0).abs() < 1e-9);
        let left = ExperimentData {
            direction_deg: -30.0,
            ..fast
        };
        let wrapped = ExperimentData {
            direction_deg: 330.0,
            ..fast
        };
        assert!((h.cost(&left) - h.cost(&turned)).abs() < 1e-9);
        assert!((h.cost(&wrapped) - h.cost(&left)).abs() < 1e-9);
    }
}
