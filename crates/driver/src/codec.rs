//! Between the optimizer's vectors and skills: which numbers of the base behaviour a
//! candidate vector holds, and the behaviour a vector stands for.
//!
//! The real mapping (the config's selection of slots/joints/params, equalities and
//! symmetries, bounds) is the optimizer's `DecisionSpace`; [`SkillCodec`] is the small
//! interface the driver needs from it, so the driver also runs on the stand-in
//! [`AllValues`] (every decision value of the behaviour free) in tests.

use skillopt_optimizer::SearchSpace;
use skillopt_optimizer::config::ChangeRanges;
use skillopt_skills::numbering::{self, ValueKind};
use skillopt_skills::{Behavior, wire};

/// A behaviour's decision vector and back.
pub trait SkillCodec: Send + Sync {
    /// What is optimized, for logs (e.g. "22 of 253 values").
    fn describe(&self) -> String;
    /// Bounds and change ranges of the vector's variables.
    fn search_space(&self) -> SearchSpace;
    /// The base behaviour's vector (the start point).
    fn x0(&self) -> Vec<f64>;
    /// The behaviour vector `x` stands for (the base with `x` applied).
    fn behavior(&self, x: &[f64]) -> Result<Behavior, String>;
    /// The candidate as the thesis's wire string (what workers receive).
    fn wire(&self, x: &[f64]) -> Result<String, String> {
        Ok(wire::encode(&self.behavior(x)?))
    }
}

/// Every decision value of the behaviour (thesis numbering order) is a variable; time
/// intervals change by `[min_change_delta, max_change_delta]` and must stay >= 0, all
/// others change by `[min_change, max_change]` and are unbounded.
pub struct AllValues {
    base: Behavior,
    kinds: Vec<ValueKind>,
    change: ChangeRanges,
}

impl AllValues {
    pub fn new(base: Behavior, change: ChangeRanges) -> Self {
        let kinds = numbering::value_info(&base)
            .into_iter()
            .map(|i| i.kind)
            .collect();
        Self {
            base,
            kinds,
            change,
        }
    }
}

impl SkillCodec for AllValues {
    fn describe(&self) -> String {
        format!("all {} decision values of the skill", self.kinds.len())
    }

    fn search_space(&self) -> SearchSpace {
        let c = &self.change;
        let mut lower = Vec::new();
        let mut upper = Vec::new();
        let mut cmin = Vec::new();
        let mut cmax = Vec::new();
        for k in &self.kinds {
            upper.push(f64::INFINITY);
            if *k == ValueKind::Time {
                lower.push(0.0);
                cmin.push(c.min_change_delta);
                cmax.push(c.max_change_delta);
            } else {
                lower.push(f64::NEG_INFINITY);
                cmin.push(c.min_change);
                cmax.push(c.max_change);
            }
        }
        SearchSpace::new(lower, upper, cmin, cmax).expect("the config validated the change ranges")
    }

    fn x0(&self) -> Vec<f64> {
        numbering::values(&self.base)
            .into_iter()
            .map(|v| v.value)
            .collect()
    }

    fn behavior(&self, x: &[f64]) -> Result<Behavior, String> {
        let mut b = self.base.clone();
        let mut values = numbering::values_mut(&mut b);
        if values.len() != x.len() {
            return Err(format!(
                "candidate has {} values, the skill {}",
                x.len(),
                values.len()
            ));
        }
        for (v, &xi) in values.iter_mut().zip(x) {
            v.value = xi;
        }
        drop(values);
        Ok(b)
    }
}

/// The optimizer's [`DecisionSpace`](skillopt_optimizer::DecisionSpace): the config's
/// selection, equalities and symmetries, bounds from the robot's joint limits.
pub struct Decision {
    base: Behavior,
    space: skillopt_optimizer::DecisionSpace,
}

impl Decision {
    pub fn new(base: Behavior, space: skillopt_optimizer::DecisionSpace) -> Self {
        Self { base, space }
    }

    pub fn space(&self) -> &skillopt_optimizer::DecisionSpace {
        &self.space
    }
}

impl SkillCodec for Decision {
    fn describe(&self) -> String {
        let total = numbering::values(&self.base).len();
        let mut s = format!(
            "{} decision variables over {total} skill values",
            self.space.len()
        );
        if !self.space.notes.is_empty() {
            s.push_str(&format!(" ({} selection notes)", self.space.notes.len()));
        }
        s
    }

    fn search_space(&self) -> SearchSpace {
        self.space.search_space()
    }

    fn x0(&self) -> Vec<f64> {
        self.space.to_vector(&self.base)
    }

    fn behavior(&self, x: &[f64]) -> Result<Behavior, String> {
        self.space.try_apply(&self.base, x)
    }
}

/// Joint limits of Nao type `robot_type` indexed by skill id (what `DecisionSpace` and
/// the player take): [`skillopt_trial::joint_limits`], the rule trials play skills with.
pub fn joint_limits(robot_type: u8) -> Result<Vec<skillopt_skills::JointLimits>, String> {
    let model = skillopt_sim::model::RobotModel::nao(robot_type).map_err(|e| e.to_string())?;
    Ok(skillopt_trial::joint_limits(&model))
}
