//! The decision space of a behaviour (thesis 5.6.1): which numbers of the skill the optimizer
//! may change, tied by the config's equalities and symmetries, with their bounds and change
//! ranges; [`DecisionSpace::to_vector`] reads them from a behaviour, [`DecisionSpace::apply`]
//! writes a candidate back.
//!
//! Numbering is the thesis's (appendix A/C): in a slot (step), 0 is the delta (wait) and
//! joint id k is written k + 1; in a CPG, 0 is the common period and joint id k is k + 1, with
//! the params 0 amplitude, 1 phase, 2 period, 3 angle (the offset).
//!
//! * Equalities (`[slot.N] sym`): each pair is one variable. "Equal" means equal as a motion:
//!   a pair whose values are equal in the file stays equal, a pair written with opposite signs
//!   (the roll joints, in the simulator's sign convention: 45 / -45) stays opposite; a pair that
//!   is neither is an error.
//! * CPG symmetry (`sym`): each pair's amplitudes stay opposite; a minus before either joint
//!   number makes them equal (appendix C.2.4). Only amplitudes are tied.
//! * One common period (thesis 6.4.3): the period variable drives `<delta>` and every pattern
//!   whose period equals it; a pattern's param 2 then means that same variable.
//! * Bounds: angles and offsets within the joint's limits, amplitudes within half the joint's
//!   range, phases within +-2 pi, deltas and waits within [0, max(5 s, 2 x original)] (a delta
//!   <= 0 skips the slot, thesis 6.2.5: we stop at 0 rather than let the search wander on the
//!   flat negative side), periods within [0.04 s, max(5 s, 2 x original)]. A tied variable's
//!   bounds keep every member of its group inside its own bounds. The original value is always
//!   inside (the bounds widen to it if the file exceeds them).
//! * Change ranges: `min_change`/`max_change` for angles, offsets and amplitudes (degrees),
//!   the same converted to radians for phases, `min_change_delta`/`max_change_delta` for times.
//!
//! A selected joint the slot (or pattern list) does not move is skipped with a note in
//! [`DecisionSpace::notes`] (the thesis's files select joints the reconstructed behaviours lack;
//! adding moves is the thesis's future work, not this). An index beyond the behaviour is an error.

use std::collections::BTreeMap;
use std::f64::consts::PI;

use serde::{Deserialize, Serialize};
use skillopt_skills::{Behavior, BehaviorKind, JointLimits, WalkParam};

use crate::config::{BehaviorType, ChangeRanges, Config, ConfigError, Located, Selection};
use crate::space::SearchSpace;

/// One number inside a behaviour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Target {
    SlotDelta {
        slot: usize,
    },
    /// `move_index` into the slot's moves.
    SlotAngle {
        slot: usize,
        move_index: usize,
    },
    StepWait {
        step: usize,
    },
    StepAngle {
        step: usize,
        move_index: usize,
    },
    /// The CPG's `<delta>`.
    CpgPeriod,
    Amplitude {
        pattern: usize,
    },
    Phase {
        pattern: usize,
    },
    PatternPeriod {
        pattern: usize,
    },
    Offset {
        pattern: usize,
    },
    /// A walk engine's parameter.
    WalkParam {
        param: WalkParam,
    },
}

/// Most decision variables a space may have: CMA-ES keeps an n x n covariance (2,000
/// variables: 32 MB), and no skill of the thesis has more than about 50.
pub const MAX_VARIABLES: usize = 2_000;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VarKind {
    /// Degrees: slot/step target angles and CPG offsets.
    Angle,
    /// Seconds: slot deltas, step waits.
    Time,
    /// Seconds: the CPG period.
    Period,
    Amplitude,
    /// Radians.
    Phase,
    /// A walk engine's parameter: its own unit, range and change width
    /// (`skillopt_skills::walk::WalkParam::info`).
    Walk {
        param: WalkParam,
    },
}

impl VarKind {
    /// Decimal places a value of this kind is snapped to when [`DecisionSpace::apply`] writes
    /// it into a behaviour (so the XML writer's shortest form is that short): 0.01 deg for
    /// angles, offsets and amplitudes (the servos resolve no finer), 0.0001 s for deltas, waits
    /// and periods (a 50th of the 20 ms cycle), 0.0001 rad for phases.
    pub fn decimals(self) -> i32 {
        match self {
            VarKind::Angle | VarKind::Amplitude => 2,
            VarKind::Time | VarKind::Period | VarKind::Phase => 4,
            VarKind::Walk { param } => param.info().decimals,
        }
    }
}

/// `x` rounded to `decimals` places: the f64 nearest to k / 10^decimals, whose shortest
/// decimal form is k / 10^decimals itself. Idempotent. Values too large to have that many
/// places in an f64 are returned as they are.
pub fn snap(x: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    let k = x * scale;
    if !k.is_finite() || k.abs() >= 2f64.powi(52) {
        return x;
    }
    k.round() / scale
}

/// [`snap`], kept inside `[lower, upper]`: a value the rounding would push out goes to the
/// nearest grid value inside; when no grid value is inside, `x` stays as it is.
pub fn snap_within(x: f64, decimals: i32, lower: f64, upper: f64) -> f64 {
    let scale = 10f64.powi(decimals);
    let mut y = snap(x, decimals);
    if y > upper {
        y = (upper * scale).floor() / scale;
    }
    if y < lower {
        y = (lower * scale).ceil() / scale;
    }
    if y >= lower && y <= upper { y } else { x }
}

/// Scores for people (logs, summaries, tables): 10 significant digits, so float noise
/// (`-992.3999999999999`) is shown as the number it stands for (`-992.4`). Non-finite scores
/// are returned as they are. For display only: the optimizer compares the exact scores.
pub fn round_score(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{x:.9e}").parse().unwrap_or(x)
}

/// One decision variable: a primary number and the numbers tied to it (`value = factor * x`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Human-readable, e.g. "slot 3 joint 8 angle".
    pub name: String,
    pub kind: VarKind,
    pub target: Target,
    pub followers: Vec<(Target, f64)>,
    pub lower: f64,
    pub upper: f64,
    pub change_min: f64,
    pub change_max: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionSpace {
    pub variables: Vec<Variable>,
    /// Selections that were skipped, and why.
    pub notes: Vec<String>,
}

fn value_mut(b: &mut Behavior, t: Target) -> &mut f64 {
    match (&mut b.kind, t) {
        (BehaviorKind::Slot(s), Target::SlotDelta { slot }) => &mut s.slots[slot].delta_s.value,
        (BehaviorKind::Slot(s), Target::SlotAngle { slot, move_index }) => {
            &mut s.slots[slot].moves[move_index].angle_deg.value
        }
        (BehaviorKind::Step(s), Target::StepWait { step }) => &mut s.steps[step].wait_s.value,
        (BehaviorKind::Step(s), Target::StepAngle { step, move_index }) => {
            &mut s.steps[step].moves[move_index].angle_deg.value
        }
        (BehaviorKind::Cpg(c), Target::CpgPeriod) => &mut c.period_s.value,
        (BehaviorKind::Cpg(c), Target::Amplitude { pattern }) => {
            &mut c.patterns[pattern].amplitude_deg.value
        }
        (BehaviorKind::Cpg(c), Target::Phase { pattern }) => {
            &mut c.patterns[pattern].phase_rad.value
        }
        (BehaviorKind::Cpg(c), Target::PatternPeriod { pattern }) => {
            &mut c.patterns[pattern].period_s.value
        }
        (BehaviorKind::Cpg(c), Target::Offset { pattern }) => {
            &mut c.patterns[pattern].offset_deg.value
        }
        (BehaviorKind::Walk(w), Target::WalkParam { param }) => &mut w.params[param.index()].value,
        (_, t) => panic!(
            "decision space target {t:?} does not fit this behaviour (a space is tied to the behaviour it was built from)"
        ),
    }
}

/// The number `t` names in `b`; None when the target does not fit the behaviour.
fn try_value(b: &Behavior, t: Target) -> Option<f64> {
    Some(match (&b.kind, t) {
        (BehaviorKind::Slot(s), Target::SlotDelta { slot }) => s.slots.get(slot)?.delta_s.value,
        (BehaviorKind::Slot(s), Target::SlotAngle { slot, move_index }) => {
            s.slots.get(slot)?.moves.get(move_index)?.angle_deg.value
        }
        (BehaviorKind::Step(s), Target::StepWait { step }) => s.steps.get(step)?.wait_s.value,
        (BehaviorKind::Step(s), Target::StepAngle { step, move_index }) => {
            s.steps.get(step)?.moves.get(move_index)?.angle_deg.value
        }
        (BehaviorKind::Cpg(c), Target::CpgPeriod) => c.period_s.value,
        (BehaviorKind::Cpg(c), Target::Amplitude { pattern }) => {
            c.patterns.get(pattern)?.amplitude_deg.value
        }
        (BehaviorKind::Cpg(c), Target::Phase { pattern }) => {
            c.patterns.get(pattern)?.phase_rad.value
        }
        (BehaviorKind::Cpg(c), Target::PatternPeriod { pattern }) => {
            c.patterns.get(pattern)?.period_s.value
        }
        (BehaviorKind::Cpg(c), Target::Offset { pattern }) => {
            c.patterns.get(pattern)?.offset_deg.value
        }
        (BehaviorKind::Walk(w), Target::WalkParam { param }) => w.params.get(param.index())?.value,
        _ => return None,
    })
}

fn value(b: &Behavior, t: Target) -> f64 {
    try_value(b, t).unwrap_or_else(|| {
        panic!(
            "decision space target {t:?} does not fit this behaviour (a space is tied to the behaviour it was built from)"
        )
    })
}

/// Where errors point and which joint limits apply.
struct Builder<'a> {
    file: &'a str,
    limits: &'a [JointLimits],
    change: ChangeRanges,
    variables: Vec<Variable>,
    notes: Vec<String>,
}

fn err_at<T>(file: &str, at: &Located<T>, message: String) -> ConfigError {
    ConfigError {
        file: file.to_string(),
        line: at.line,
        column: at.column,
        message,
    }
}

impl Builder<'_> {
    fn limits(&self, joint: usize, at: (usize, usize)) -> Result<JointLimits, ConfigError> {
        self.limits.get(joint).copied().ok_or_else(|| ConfigError {
            file: self.file.to_string(),
            line: at.0,
            column: at.1,
            message: format!(
                "no joint limits for joint id {joint} (the robot model has {} joints)",
                self.limits.len()
            ),
        })
    }

    /// Own bounds of a number of kind `kind` (joint for angles/amplitudes).
    fn own_bounds(
        &self,
        kind: VarKind,
        joint: Option<usize>,
        original: f64,
        at: (usize, usize),
    ) -> Result<(f64, f64), ConfigError> {
        Ok(match kind {
            VarKind::Angle => {
                let l = self.limits(joint.expect("angles belong to joints"), at)?;
                (l.min_deg, l.max_deg)
            }
            VarKind::Amplitude => {
                let l = self.limits(joint.expect("amplitudes belong to joints"), at)?;
                let h = (l.max_deg - l.min_deg) / 2.0;
                (-h, h)
            }
            VarKind::Phase => (-2.0 * PI, 2.0 * PI),
            VarKind::Time => (0.0, (2.0 * original).max(5.0)),
            VarKind::Period => (0.04, (2.0 * original).max(5.0)),
            VarKind::Walk { param } => (param.info().lower, param.info().upper),
        })
    }

    fn change(&self, kind: VarKind) -> (f64, f64) {
        let c = self.change;
        match kind {
            VarKind::Angle | VarKind::Amplitude => (c.min_change, c.max_change),
            VarKind::Phase => (c.min_change.to_radians(), c.max_change.to_radians()),
            VarKind::Time | VarKind::Period => (c.min_change_delta, c.max_change_delta),
            VarKind::Walk { param } => (-param.info().change, param.info().change),
        }
    }

    /// Adds a variable whose group is `members` = (target, joint, factor); the first is primary.
    fn add(
        &mut self,
        b: &Behavior,
        name: String,
        kind: VarKind,
        members: &[(Target, Option<usize>, f64)],
        at: (usize, usize),
    ) -> Result<(), ConfigError> {
        let (primary, _, _) = members[0];
        let original = value(b, primary);
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for (t, joint, factor) in members {
            let (l, h) = self.own_bounds(kind, *joint, value(b, *t), at)?;
            let (l, h) = if *factor > 0.0 {
                (l / factor, h / factor)
            } else {
                (h / factor, l / factor)
            };
            lo = lo.max(l);
            hi = hi.min(h);
        }
        lo = lo.min(original);
        hi = hi.max(original);
        let (change_min, change_max) = self.change(kind);
        self.variables.push(Variable {
            name,
            kind,
            target: primary,
            followers: members[1..].iter().map(|(t, _, f)| (*t, *f)).collect(),
            lower: lo,
            upper: hi,
            change_min,
            change_max,
        });
        Ok(())
    }
}

/// Unit indices selected by `units` (None/empty = all `count`), checked against `count`.
fn selected_units(
    file: &str,
    units: &Option<Located<Vec<i64>>>,
    count: usize,
    what: &str,
) -> Result<Vec<usize>, ConfigError> {
    match units {
        Some(u) if !u.value.is_empty() => dedup(u.value.clone())
            .iter()
            .map(|v| {
                let i = usize::try_from(*v).unwrap_or(usize::MAX);
                if i >= count {
                    Err(err_at(
                        file,
                        u,
                        format!(
                            "{what} {v} out of range: the behaviour has {count} {what}s (0..={})",
                            count.saturating_sub(1)
                        ),
                    ))
                } else {
                    Ok(i)
                }
            })
            .collect(),
        _ => Ok((0..count).collect()),
    }
}

/// `v` without repeats, first occurrences kept in order (a number listed twice is one variable).
fn dedup(v: Vec<i64>) -> Vec<i64> {
    let mut out: Vec<i64> = Vec::with_capacity(v.len());
    for x in v {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// (joint ids, timed units) view of a slot or step list.
struct Sequence {
    /// Per unit: the joint id of each move.
    joints: Vec<Vec<usize>>,
    unit: &'static str,
    time_name: &'static str,
}

impl DecisionSpace {
    /// The decision space of `behavior` as `config` selects it; `limits` are the robot's joint
    /// limits indexed by joint id.
    pub fn new(
        behavior: &Behavior,
        config: &Config,
        limits: &[JointLimits],
    ) -> Result<Self, ConfigError> {
        Self::from_selection(
            behavior,
            config.behavior_type,
            &config.selection,
            config.change,
            limits,
            &config.file,
        )
    }

    pub fn from_selection(
        behavior: &Behavior,
        behavior_type: BehaviorType,
        selection: &Selection,
        change: ChangeRanges,
        limits: &[JointLimits],
        file: &str,
    ) -> Result<Self, ConfigError> {
        let mut bld = Builder {
            file,
            limits,
            change,
            variables: Vec::new(),
            notes: Vec::new(),
        };
        let kind_ok = matches!(
            (behavior_type, &behavior.kind),
            (
                BehaviorType::Slot | BehaviorType::ExpediteSlot,
                BehaviorKind::Slot(_)
            ) | (BehaviorType::Step, BehaviorKind::Step(_))
                | (BehaviorType::Cpg, BehaviorKind::Cpg(_))
                | (BehaviorType::Walk, BehaviorKind::Walk(_))
        );
        if !kind_ok {
            return Err(ConfigError {
                file: file.to_string(),
                line: 1,
                column: 1,
                message: format!(
                    "the config's type does not match the behaviour `{}`, a {}",
                    behavior.name,
                    behavior.type_name()
                ),
            });
        }
        match &behavior.kind {
            BehaviorKind::Slot(s) => {
                let seq = Sequence {
                    joints: s
                        .slots
                        .iter()
                        .map(|sl| sl.moves.iter().map(|m| m.joint).collect())
                        .collect(),
                    unit: "slot",
                    time_name: "delta",
                };
                Self::sequence(&mut bld, behavior, selection, &seq)?;
            }
            BehaviorKind::Step(s) => {
                let seq = Sequence {
                    joints: s
                        .steps
                        .iter()
                        .map(|st| st.moves.iter().map(|m| m.joint).collect())
                        .collect(),
                    unit: "step",
                    time_name: "wait",
                };
                Self::sequence(&mut bld, behavior, selection, &seq)?;
            }
            BehaviorKind::Cpg(_) => Self::cpg(&mut bld, behavior, selection)?,
            BehaviorKind::Walk(_) => {
                let at = selection
                    .units
                    .as_ref()
                    .map_or((1, 1), |u| (u.line, u.column));
                for k in selected_units(file, &selection.units, WalkParam::ALL.len(), "param")? {
                    let param = WalkParam::ALL[k];
                    bld.add(
                        behavior,
                        param.info().name.to_string(),
                        VarKind::Walk { param },
                        &[(Target::WalkParam { param }, None, 1.0)],
                        at,
                    )?;
                }
            }
            BehaviorKind::Param(_) => {
                return Err(ConfigError {
                    file: file.to_string(),
                    line: 1,
                    column: 1,
                    message:
                        "a ParamBehavior is optimized one entry at a time: load the entry's file"
                            .into(),
                });
            }
        }
        let at_file = |message: String| ConfigError {
            file: file.to_string(),
            line: selection.units.as_ref().map_or(1, |u| u.line),
            column: selection.units.as_ref().map_or(1, |u| u.column),
            message,
        };
        if bld.variables.len() > MAX_VARIABLES {
            return Err(at_file(format!(
                "the selection makes {} decision variables; expected at most {MAX_VARIABLES} (the variable limit)",
                bld.variables.len()
            )));
        }
        let space = DecisionSpace {
            variables: bld.variables,
            notes: bld.notes,
        };
        // So that search_space() cannot fail later.
        space
            .try_search_space()
            .map_err(|e| at_file(e.to_string()))?;
        Ok(space)
    }

    fn sequence(
        bld: &mut Builder,
        b: &Behavior,
        sel: &Selection,
        seq: &Sequence,
    ) -> Result<(), ConfigError> {
        let file = bld.file;
        let units = selected_units(file, &sel.units, seq.joints.len(), seq.unit)?;
        for (u, us) in &sel.per_unit {
            if *u >= seq.joints.len() {
                return Err(ConfigError {
                    file: file.to_string(),
                    line: us.line,
                    column: 1,
                    message: format!(
                        "[{}.{u}]: the behaviour has {} {}s (0..={})",
                        seq.unit,
                        seq.joints.len(),
                        seq.unit,
                        seq.joints.len().saturating_sub(1)
                    ),
                });
            }
        }
        type TimeTarget = fn(usize) -> Target;
        type AngleTarget = fn(usize, usize) -> Target;
        let (time_t, angle_t): (TimeTarget, AngleTarget) = if seq.unit == "slot" {
            (
                |u| Target::SlotDelta { slot: u },
                |u, m| Target::SlotAngle {
                    slot: u,
                    move_index: m,
                },
            )
        } else {
            (
                |u| Target::StepWait { step: u },
                |u, m| Target::StepAngle {
                    step: u,
                    move_index: m,
                },
            )
        };
        for u in units {
            let joints = &seq.joints[u];
            let us = sel.per_unit.get(&u);
            let items = us.and_then(|s| s.items.as_ref());
            let at = items.map_or((us.map_or(1, |s| s.line), 1), |i| (i.line, i.column));
            let chosen: Vec<i64> = match items {
                Some(i) if !i.value.is_empty() => i.value.clone(),
                _ => std::iter::once(0)
                    .chain(joints.iter().map(|j| *j as i64 + 1))
                    .collect(),
            };
            let chosen = dedup(chosen);
            // Equality groups from `sym`: joint id -> (leader id, factor).
            let mut leader: BTreeMap<usize, (usize, f64)> = BTreeMap::new();
            if let Some(sym) = us.and_then(|s| s.sym.as_ref()) {
                for pair in sym.value.chunks(2) {
                    let (a, b2) = (pair[0], *pair.get(1).unwrap_or(&0));
                    if a < 1 || b2 < 1 {
                        return Err(err_at(
                            file,
                            sym,
                            format!(
                                "{} {u} sym: pairs are of joints (1..=24), found {a}, {b2}",
                                seq.unit
                            ),
                        ));
                    }
                    let (ja, jb) = ((a - 1) as usize, (b2 - 1) as usize);
                    let (Some(ma), Some(mb)) = (
                        joints.iter().position(|j| *j == ja),
                        joints.iter().position(|j| *j == jb),
                    ) else {
                        bld.notes.push(format!("{} {u}: sym pair ({a}, {b2}) skipped: joint id {} is not moved in this {}", seq.unit, if joints.contains(&ja) { jb } else { ja }, seq.unit));
                        continue;
                    };
                    let (va, vb) = (value(b, angle_t(u, ma)), value(b, angle_t(u, mb)));
                    let rel = if vb == va {
                        1.0
                    } else if vb == -va {
                        -1.0
                    } else {
                        return Err(err_at(
                            file,
                            sym,
                            format!(
                                "{} {u} sym ({a}, {b2}): joint ids {ja} and {jb} are neither equal nor opposite in the behaviour ({va} vs {vb})",
                                seq.unit
                            ),
                        ));
                    };
                    let (root, f) = leader.get(&ja).copied().unwrap_or((ja, 1.0));
                    leader.insert(ja, (root, f));
                    leader.insert(jb, (root, f * rel));
                }
            }
            let mut done_groups: Vec<usize> = Vec::new();
            for c in chosen {
                if c == 0 {
                    bld.add(
                        b,
                        format!("{} {u} {}", seq.unit, seq.time_name),
                        VarKind::Time,
                        &[(time_t(u), None, 1.0)],
                        at,
                    )?;
                    continue;
                }
                let j = (c - 1) as usize;
                let Some(_) = joints.iter().position(|x| *x == j) else {
                    bld.notes.push(format!(
                        "{} {u}: joint id {j} (written {c}) skipped: not moved in this {}",
                        seq.unit, seq.unit
                    ));
                    continue;
                };
                let (root, _) = leader.get(&j).copied().unwrap_or((j, 1.0));
                if done_groups.contains(&root) {
                    continue;
                }
                done_groups.push(root);
                let root_factor = leader.get(&root).map_or(1.0, |(_, f)| *f);
                // members: the root first, then everyone led by it (factors relative to the root)
                let mut members = vec![];
                for (jj, mi) in joints.iter().enumerate().map(|(mi, jj)| (*jj, mi)) {
                    let (r, f) = leader.get(&jj).copied().unwrap_or((jj, 1.0));
                    if r == root {
                        members.push((angle_t(u, mi), Some(jj), f / root_factor, jj == root));
                    }
                }
                members.sort_by_key(|m| !m.3);
                let members: Vec<_> = members
                    .into_iter()
                    .map(|(t, jj, f, _)| (t, jj, f))
                    .collect();
                let name = if members.len() > 1 {
                    format!(
                        "{} {u} joints {:?} angle",
                        seq.unit,
                        members.iter().map(|m| m.1.unwrap()).collect::<Vec<_>>()
                    )
                } else {
                    format!("{} {u} joint {root} angle", seq.unit)
                };
                bld.add(b, name, VarKind::Angle, &members, at)?;
            }
        }
        Ok(())
    }

    fn cpg(bld: &mut Builder, b: &Behavior, sel: &Selection) -> Result<(), ConfigError> {
        let BehaviorKind::Cpg(cpg) = &b.kind else {
            unreachable!()
        };
        let file = bld.file;
        let pattern_of = |joint: usize| cpg.patterns.iter().position(|p| p.joint == joint);
        let units: Vec<i64> = match &sel.units {
            Some(u) if !u.value.is_empty() => u.value.clone(),
            _ => std::iter::once(0)
                .chain(cpg.patterns.iter().map(|p| p.joint as i64 + 1))
                .collect(),
        };
        let units_at = sel.units.as_ref().map_or((1, 1), |u| (u.line, u.column));
        // Amplitude symmetry: joint id -> (leader id, factor).
        let mut leader: BTreeMap<usize, (usize, f64)> = BTreeMap::new();
        if let Some(sym) = &sel.sym {
            for pair in sym.value.chunks(2) {
                let [a, b2] = [pair[0], *pair.get(1).unwrap_or(&0)];
                let equal = a < 0 || b2 < 0;
                let (ua, ub) = (a.unsigned_abs(), b2.unsigned_abs());
                if !(1..=24).contains(&ua) || !(1..=24).contains(&ub) {
                    return Err(err_at(
                        file,
                        sym,
                        format!("sym ({a}, {b2}): joints are 1..=24, optionally with a minus"),
                    ));
                }
                let (ja, jb) = ((ua - 1) as usize, (ub - 1) as usize);
                let (Some(pa), Some(pb)) = (pattern_of(ja), pattern_of(jb)) else {
                    bld.notes.push(format!(
                        "sym pair ({}, {}) skipped: joint id {} has no pattern",
                        a,
                        b2,
                        if pattern_of(ja).is_some() { jb } else { ja }
                    ));
                    continue;
                };
                let (aa, ab) = (
                    cpg.patterns[pa].amplitude_deg.value,
                    cpg.patterns[pb].amplitude_deg.value,
                );
                let rel = if equal { 1.0 } else { -1.0 };
                if ab != rel * aa {
                    return Err(err_at(
                        file,
                        sym,
                        format!(
                            "sym ({}, {}): the amplitudes of joint ids {ja} and {jb} must be {} in the behaviour, found {aa} and {ab}",
                            a,
                            b2,
                            if equal { "equal" } else { "opposite" }
                        ),
                    ));
                }
                let (root, f) = leader.get(&ja).copied().unwrap_or((ja, 1.0));
                leader.insert(ja, (root, f));
                leader.insert(jb, (root, f * rel));
            }
        }
        let common: Vec<usize> = (0..cpg.patterns.len())
            .filter(|i| cpg.patterns[*i].period_s.value == cpg.period_s.value)
            .collect();
        let mut period_added = false;
        let mut add_period = |bld: &mut Builder, at: (usize, usize)| -> Result<(), ConfigError> {
            if !period_added {
                period_added = true;
                let mut members = vec![(Target::CpgPeriod, None, 1.0)];
                members.extend(
                    common
                        .iter()
                        .map(|p| (Target::PatternPeriod { pattern: *p }, None, 1.0)),
                );
                bld.add(b, "period".into(), VarKind::Period, &members, at)?;
            }
            Ok(())
        };
        let mut amp_groups: Vec<usize> = Vec::new();
        for k in units {
            if !(0..=24).contains(&k) {
                return Err(ConfigError {
                    file: file.to_string(),
                    line: units_at.0,
                    column: units_at.1,
                    message: format!("joints: {k} out of range (0..=24)"),
                });
            }
            let us = sel.per_unit.get(&(k as usize));
            let items = us.and_then(|s| s.items.as_ref());
            let at = items.map_or(units_at, |i| (i.line, i.column));
            let params: Vec<i64> = match items {
                Some(i) if !i.value.is_empty() => i.value.clone(),
                _ if k == 0 => vec![0],
                _ => vec![0, 1, 2, 3],
            };
            let params = dedup(params);
            if k == 0 {
                if params != [0] {
                    return Err(ConfigError {
                        file: file.to_string(),
                        line: at.0,
                        column: at.1,
                        message: "[joint.0] is the common period: its params can only be [0]"
                            .into(),
                    });
                }
                add_period(bld, at)?;
                continue;
            }
            let j = (k - 1) as usize;
            let Some(p) = pattern_of(j) else {
                bld.notes.push(format!(
                    "joint id {j} (written {k}) skipped: the behaviour has no pattern for it"
                ));
                continue;
            };
            for param in params {
                match param {
                    0 => {
                        let (root, _) = leader.get(&j).copied().unwrap_or((j, 1.0));
                        if amp_groups.contains(&root) {
                            continue;
                        }
                        amp_groups.push(root);
                        let root_factor = leader.get(&root).map_or(1.0, |(_, f)| *f);
                        let mut members = vec![];
                        for (pi, pat) in cpg.patterns.iter().enumerate() {
                            let (r, f) =
                                leader.get(&pat.joint).copied().unwrap_or((pat.joint, 1.0));
                            if r == root {
                                members.push((
                                    Target::Amplitude { pattern: pi },
                                    Some(pat.joint),
                                    f / root_factor,
                                    pat.joint == root,
                                ));
                            }
                        }
                        members.sort_by_key(|m| !m.3);
                        let members: Vec<_> = members
                            .into_iter()
                            .map(|(t, jj, f, _)| (t, jj, f))
                            .collect();
                        let name = format!(
                            "joints {:?} amplitude",
                            members.iter().map(|m| m.1.unwrap()).collect::<Vec<_>>()
                        );
                        bld.add(b, name, VarKind::Amplitude, &members, at)?;
                    }
                    1 => bld.add(
                        b,
                        format!("joint {j} phase"),
                        VarKind::Phase,
                        &[(Target::Phase { pattern: p }, Some(j), 1.0)],
                        at,
                    )?,
                    2 => {
                        if common.contains(&p) {
                            add_period(bld, at)?;
                        } else {
                            bld.add(
                                b,
                                format!("joint {j} period"),
                                VarKind::Period,
                                &[(Target::PatternPeriod { pattern: p }, Some(j), 1.0)],
                                at,
                            )?;
                        }
                    }
                    3 => bld.add(
                        b,
                        format!("joint {j} angle"),
                        VarKind::Angle,
                        &[(Target::Offset { pattern: p }, Some(j), 1.0)],
                        at,
                    )?,
                    other => {
                        return Err(ConfigError {
                            file: file.to_string(),
                            line: at.0,
                            column: at.1,
                            message: format!(
                                "[joint.{k}] param {other} out of range (0 amplitude, 1 phase, 2 period, 3 angle)"
                            ),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.variables.len()
    }

    /// The config's algorithm, started from `b`'s values in this space.
    pub fn start(&self, config: &Config, b: &Behavior) -> Box<dyn crate::Algorithm> {
        config
            .algorithm
            .build(self.search_space(), self.to_vector(b), config.run)
    }

    pub fn is_empty(&self) -> bool {
        self.variables.is_empty()
    }

    /// Bounds and change ranges for the algorithms.
    pub fn search_space(&self) -> SearchSpace {
        self.try_search_space().expect(
            "a decision space's bounds contain the original and its change ranges straddle 0 (checked when it was built)",
        )
    }

    fn try_search_space(&self) -> Result<SearchSpace, crate::SpaceError> {
        let v = &self.variables;
        SearchSpace::new(
            v.iter().map(|x| x.lower).collect(),
            v.iter().map(|x| x.upper).collect(),
            v.iter().map(|x| x.change_min).collect(),
            v.iter().map(|x| x.change_max).collect(),
        )
    }

    /// `x` as [`DecisionSpace::apply`] writes it: each value rounded to its kind's
    /// [`VarKind::decimals`] inside its bounds ([`snap_within`]).
    pub fn snap(&self, x: &[f64]) -> Vec<f64> {
        self.variables
            .iter()
            .zip(x)
            .map(|(v, xi)| snap_within(*xi, v.kind.decimals(), v.lower, v.upper))
            .collect()
    }

    /// The variables' values in `b` (the primary number of each group).
    pub fn to_vector(&self, b: &Behavior) -> Vec<f64> {
        self.variables.iter().map(|v| value(b, v.target)).collect()
    }

    /// `b` with the variables set to `x` (followers set to `factor * x`); everything else kept.
    ///
    /// The value written is the value evaluated: each `x[i]` that differs from `b`'s value is
    /// snapped to its kind's precision ([`VarKind::decimals`], inside the bounds) before it is
    /// written, so a written skill holds `-130.01`, not `-130.00000002334068`, and the
    /// behaviour a trial runs is exactly the one written. A value equal to `b`'s stays as the
    /// file wrote it (the thesis writes pi/2 as 1.570796327): `apply(b, to_vector(b)) == b`,
    /// and `to_vector(apply(b, x)) == snap(x)` wherever `x` differs from `b`.
    ///
    /// Panics when `x` does not have one value per variable or `b` is not the behaviour the
    /// space was built from; [`DecisionSpace::try_apply`] reports that instead.
    pub fn apply(&self, b: &Behavior, x: &[f64]) -> Behavior {
        self.try_apply(b, x).unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`DecisionSpace::apply`] for candidates that come from outside (a network peer, a
    /// file): a wrong length or a behaviour of another shape is an error, not a panic.
    pub fn try_apply(&self, b: &Behavior, x: &[f64]) -> Result<Behavior, String> {
        if x.len() != self.len() {
            return Err(format!(
                "candidate has {} values, the decision space {} variables",
                x.len(),
                self.len()
            ));
        }
        let fits = |t: Target| {
            try_value(b, t).ok_or_else(|| {
                format!(
                    "decision space target {t:?} does not fit behaviour `{}`",
                    b.name
                )
            })
        };
        let mut out = b.clone();
        for (v, xi) in self.variables.iter().zip(x) {
            let base = fits(v.target)?;
            let xi = if xi.to_bits() == base.to_bits() {
                *xi
            } else {
                snap_within(*xi, v.kind.decimals(), v.lower, v.upper)
            };
            *value_mut(&mut out, v.target) = xi;
            for (t, f) in &v.followers {
                fits(*t)?;
                *value_mut(&mut out, *t) = f * xi;
            }
        }
        Ok(out)
    }
}
