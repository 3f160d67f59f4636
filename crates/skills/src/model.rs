//! The in-memory behaviour model: what a skill file says, as plain public data.
//!
//! Every number a skill file holds is a [`Value`]: the number itself plus, when it was
//! written as an entity reference (`&amp4;` or `-&amp4;`), the entity it came from, so the
//! writer can write the reference back and entity overrides can re-parametrize the skill
//! (thesis 5.1.1). Joint ids that were written as joint-name entities (`&lleg1;`) keep the
//! entity name too.
//!
//! Conventions (see ARCHITECTURE.md): joint ids are the skill ids 0-21 (22/23 toes), angles
//! are degrees in the simulator's sign convention (the 2023 dialect's flipped ids are
//! converted on load and back on write), times are seconds, phases radians.
//!
//! The optimizer's `DecisionSpace` reads and writes these fields directly: change
//! `Value::value` and leave `Value::entity` alone; the writer decides per entity whether the
//! declaration can be updated or the changed uses must become literals.

use serde::{Deserialize, Serialize};

/// Which XML dialect a behaviour was read from (and is written back in).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Dialect {
    /// The thesis's dialect (2010): `<behavior name= type=>`, DTD entities allowed.
    Fcp2010,
    /// FCPCodebase's dialect (2023): `<behavior description= auto_head=>` with linear slots.
    Fcp2023,
    /// The Booster T1's keyframes (`<behavior robot="T1">`, docs/skills.md): linear slots
    /// naming the T1's joints, with PD gains per slot or move; joint ids are the T1's
    /// effector order (`t1::T1_JOINTS`), not the Nao's skill ids.
    T1,
}

/// An entity reference a value was written as: `&name;` or, with `negated`, `-&name;`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct EntityRef {
    pub name: String,
    /// The reference was preceded by a minus sign (`-&amp4;`): value = -(entity value).
    pub negated: bool,
}

/// One number of a skill file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Value {
    pub value: f64,
    /// Set when the file wrote this number as a (possibly negated) entity reference.
    pub entity: Option<EntityRef>,
}

impl Value {
    /// A number written literally.
    pub fn lit(value: f64) -> Self {
        Self {
            value,
            entity: None,
        }
    }

    /// A number written as `&name;` (or `-&name;` when `negated`).
    pub fn from_entity(value: f64, name: &str, negated: bool) -> Self {
        Self {
            value,
            entity: Some(EntityRef {
                name: name.to_string(),
                negated,
            }),
        }
    }
}

impl From<f64> for Value {
    fn from(value: f64) -> Self {
        Value::lit(value)
    }
}

/// An `<!ENTITY name "text">` declaration of the file's internal DTD, in file order.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct EntityDecl {
    pub name: String,
    /// The replacement text as declared (after any override given at load time).
    pub text: String,
}

/// A behaviour (skill): one skill file, or for [`BehaviorKind::Param`] a table of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Behavior {
    /// 2010: the root's `name` attribute. 2023: the file name without `.xml`.
    pub name: String,
    pub dialect: Dialect,
    pub kind: BehaviorKind,
    /// The internal DTD's entity declarations (2010 only; empty for 2023).
    pub entities: Vec<EntityDecl>,
    /// 2023: the root's `description` attribute (None when absent).
    pub description: Option<String>,
    /// 2023: `auto_head="1"`: the head joints are left to head tracking (the player does not
    /// drive ids 0 and 1). None when the attribute is absent.
    pub auto_head: Option<bool>,
    /// For a sub-behaviour of a ParamBehavior: its two table index values (root attributes
    /// `index_a`, `index_b`; e.g. the ball's x/y offset in m for a kick table).
    pub param_index: Option<[f64; 2]>,
}

/// The skill specification model (thesis chapter 3) and its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum BehaviorKind {
    /// Step functions (thesis 3.2.1), type `StepBehavior`.
    Step(StepBehavior),
    /// Slots: `SlotBehavior`, `ExpediteSlotBehavior` (`expedite`), and every 2023 file
    /// (`interpolation: Linear`).
    Slot(SlotBehavior),
    /// Sinusoidal oscillators (thesis 3.2.3), type `CPGBehavior`.
    Cpg(CpgBehavior),
    /// A table of sub-behaviours indexed by two numbers (thesis 5.1.2), type `ParamBehavior`.
    Param(ParamBehavior),
    /// The walk engine (ours), type `WalkEngineBehavior`: a gait from physical parameters
    /// through the legs' inverse kinematics (`crate::walk`).
    Walk(crate::walk::WalkBehavior),
}

/// Thesis 3.2.1: a sequence of steps, each holding constant targets for `wait_s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepBehavior {
    pub steps: Vec<Step>,
}

/// The controller a step uses to reach its targets (thesis table 3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum StepController {
    /// P-control with the default gain scaled by `power` plus `add_power`.
    Normal,
    /// Dead-beat: as fast as the joint allows (error / cycle, capped at the joint's speed).
    Fast,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// Attribute `wait`: how long the step holds its targets, s. <= 0: the step is skipped.
    pub wait_s: Value,
    /// Attribute `controller` (`normal` | `fast`), default normal.
    pub controller: StepController,
    /// Attribute `power`: multiplies the normal controller's gain (default 1 when None).
    pub power: Option<Value>,
    /// Attribute `addPower`: added to the normal controller's per-cycle gain (default 0).
    pub add_power: Option<Value>,
    pub moves: Vec<StepMove>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepMove {
    /// Skill id (0-21, 22/23 toes).
    pub joint: usize,
    /// The joint-name entity the id was written as (`lleg1`), if any.
    pub joint_entity: Option<String>,
    pub angle_deg: Value,
    /// Attribute `speed`: this move's maximum speed, deg/s (never above the joint's own).
    pub speed_deg_s: Option<Value>,
}

/// How a slot interpolates from the slot's start angle to its target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Interpolation {
    /// Thesis eq. 3.3-3.5 (2010 dialect).
    Sine,
    /// FCPCodebase's linear interpolation with one-cycle look-ahead (2023 dialect).
    Linear,
}

/// Thesis 3.2.2 / 5.2, and the 2023 dialect: slots executed in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlotBehavior {
    pub slots: Vec<Slot>,
    /// `ExpediteSlotBehavior`: the first slot's delta is recomputed at run time from the
    /// current joint angles (thesis eq. 5.1-5.2).
    pub expedite: bool,
    /// Sine for the 2010 dialect, Linear for the 2023 dialect.
    pub interpolation: Interpolation,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Slot {
    /// Attribute `name` (the thesis's optimizer writes "0", "1", ...).
    pub name: Option<String>,
    /// Attribute `delta`: the slot's duration, s. <= 0: the slot is skipped (thesis 6.2.5).
    pub delta_s: Value,
    pub moves: Vec<SlotMove>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlotMove {
    /// Skill id (0-21, 22/23 toes).
    pub joint: usize,
    /// The joint-name entity the id was written as (`lleg1`), if any.
    pub joint_entity: Option<String>,
    /// Target angle, degrees, simulator sign convention.
    pub angle_deg: Value,
    /// Attributes `kp`, `ki`, `kd` (thesis table 3.2): this move's PID gains, velocity in rad/s
    /// per rad of error (kp, 1/s), per rad*s of integrated error (ki, 1/s^2), per rad/s of
    /// error rate (kd, dimensionless). None: the player's default (P only).
    pub kp: Option<Value>,
    pub ki: Option<Value>,
    pub kd: Option<Value>,
    /// Attributes `phase_i`, `phase_f` (rad): the sine's initial and final phase, eq. 3.3.
    /// None: -pi/2 and pi/2 (rest to rest). Ignored by linear interpolation.
    pub phase_i_rad: Option<Value>,
    pub phase_f_rad: Option<Value>,
}

/// Thesis 3.2.3: one oscillator per joint, `offset + amplitude sin(2 pi t / period + phase)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CpgBehavior {
    /// The `<patterns>` lines in file order.
    pub patterns: Vec<Pattern>,
    /// `<delta>`: the common period, s (the thesis's optimizer varies it as "joint 0").
    pub period_s: Value,
}

/// One `<patterns>` line: `id: amplitude period phase offset;`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pattern {
    pub joint: usize,
    pub joint_entity: Option<String>,
    pub amplitude_deg: Value,
    pub period_s: Value,
    pub phase_rad: Value,
    /// The oscillation's centre ("angle" in the thesis's wire string), degrees.
    pub offset_deg: Value,
}

/// Thesis 5.1.2: sub-behaviours, each with its `param_index`; `get(a, b)` returns the nearest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamBehavior {
    /// Every entry has `param_index: Some(..)` (the reader enforces it).
    pub entries: Vec<Behavior>,
}

impl ParamBehavior {
    /// The sub-behaviour whose index is nearest to (a, b) (Euclidean distance in index
    /// units; ties go to the earlier entry). None only for an empty table.
    pub fn get(&self, a: f64, b: f64) -> Option<&Behavior> {
        let mut best: Option<(f64, &Behavior)> = None;
        for e in &self.entries {
            let [ia, ib] = e.param_index.unwrap_or([f64::INFINITY, f64::INFINITY]);
            let d2 = (ia - a).powi(2) + (ib - b).powi(2);
            if best.is_none_or(|(bd, _)| d2 < bd) {
                best = Some((d2, e));
            }
        }
        best.map(|(_, e)| e)
    }
}

impl Behavior {
    /// The thesis's type name for the root's `type` attribute (2010 dialect).
    pub fn type_name(&self) -> &'static str {
        match &self.kind {
            BehaviorKind::Step(_) => "StepBehavior",
            BehaviorKind::Slot(s) if s.expedite => "ExpediteSlotBehavior",
            BehaviorKind::Slot(_) => "SlotBehavior",
            BehaviorKind::Cpg(_) => "CPGBehavior",
            BehaviorKind::Param(_) => "ParamBehavior",
            BehaviorKind::Walk(_) => "WalkEngineBehavior",
        }
    }

    /// The period a periodic behaviour (a CPG, the walk engine) repeats with, s; None for the
    /// others. A scenario that runs a periodic skill for a fixed time plays
    /// `duration / period` periods (`PlayerOptions::cpg_periods`).
    pub fn period_s(&self) -> Option<f64> {
        match &self.kind {
            BehaviorKind::Cpg(c) => Some(c.period_s.value),
            BehaviorKind::Walk(w) => Some(w.period_s()),
            _ => None,
        }
    }

    /// ParamBehavior::get on this behaviour; for any other kind, the behaviour itself.
    pub fn get(&self, a: f64, b: f64) -> Option<&Behavior> {
        match &self.kind {
            BehaviorKind::Param(p) => p.get(a, b),
            _ => Some(self),
        }
    }
}
