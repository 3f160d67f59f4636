//! Left/right mirroring: the thesis's "sign switch" that makes SideWalkRight from
//! SideWalkLeft and RotateAroundRight from RotateAroundLeft (6.4.1, 6.5.1), generalised.
//!
//! The mirror of a motion swaps every left joint with its right twin and negates the
//! roll-type joints (head yaw, hip roll lj2, ankle roll lj6, arm joints aj2-aj4), whose
//! simulator sign is opposite on the two sides for a mirrored pose (nao-model 2.5; the
//! thesis's files show it: ids 4/5 = 45/-45, 12/13 = -45/45). Pitch-type joints keep their
//! sign. For a CPG, amplitudes and offsets follow the angle rule; periods and phases stay.
//! For the thesis's CPGs, whose left and right amplitudes are opposite, this is exactly
//! "switching the sign of certain amplitudes": the pitch-type ones.

use crate::model::*;

/// The skill id of a joint's mirror twin (0, 1 map to themselves).
pub fn mirror_joint(id: usize) -> usize {
    match id {
        0 | 1 => id,
        _ if id.is_multiple_of(2) => id + 1,
        _ => id - 1,
    }
}

/// Whether a mirrored motion has the opposite sign on this joint.
pub fn mirror_negates(id: usize) -> bool {
    matches!(id, 0 | 4 | 5 | 12 | 13 | 16..=21)
}

fn mirror_entity_name(name: &str) -> String {
    for (a, b) in [
        ("lleg", "rleg"),
        ("larm", "rarm"),
        ("llj", "rlj"),
        ("laj", "raj"),
    ] {
        if let Some(rest) = name.strip_prefix(a) {
            return format!("{b}{rest}");
        }
        if let Some(rest) = name.strip_prefix(b) {
            return format!("{a}{rest}");
        }
    }
    name.to_string()
}

fn negate(v: &mut Value) {
    // Keep zeros as +0 so mirrored files do not show "-0".
    v.value = if v.value == 0.0 { 0.0 } else { -v.value };
    if let Some(e) = &mut v.entity {
        e.negated = !e.negated;
    }
}

fn joint(id: &mut usize, entity: &mut Option<String>) -> bool {
    let neg = mirror_negates(*id);
    *id = mirror_joint(*id);
    if let Some(e) = entity {
        *e = mirror_entity_name(e);
    }
    neg
}

fn swap_side_words(name: &str) -> String {
    if name.contains("Left") {
        name.replace("Left", "Right")
    } else if name.contains("Right") {
        name.replace("Right", "Left")
    } else {
        format!("{name}Mirrored")
    }
}

impl Behavior {
    /// The left/right mirror image (see the module doc); "Left" and "Right" swap in the name.
    pub fn mirror(&self) -> Behavior {
        let mut b = self.clone();
        b.name = swap_side_words(&self.name);
        mirror_kind(&mut b.kind);
        b
    }
}

/// Keeps the file's id order: position k gets the mirror of the item whose id is the twin
/// of position k's id (so a "left, right" listing stays "left, right"). Involutive.
fn keep_order<T: Clone>(items: &mut [T], id: impl Fn(&T) -> usize) {
    let old = items.to_vec();
    for (k, slot) in items.iter_mut().enumerate() {
        let twin = mirror_joint(id(&old[k]));
        if let Some(t) = old.iter().find(|o| id(o) == twin) {
            *slot = t.clone();
        }
    }
}

fn mirror_kind(kind: &mut BehaviorKind) {
    match kind {
        BehaviorKind::Slot(s) => {
            for sl in &mut s.slots {
                keep_order(&mut sl.moves, |m| m.joint);
                for m in &mut sl.moves {
                    if joint(&mut m.joint, &mut m.joint_entity) {
                        negate(&mut m.angle_deg);
                    }
                }
            }
        }
        BehaviorKind::Step(s) => {
            for st in &mut s.steps {
                keep_order(&mut st.moves, |m| m.joint);
                for m in &mut st.moves {
                    if joint(&mut m.joint, &mut m.joint_entity) {
                        negate(&mut m.angle_deg);
                    }
                }
            }
        }
        BehaviorKind::Cpg(c) => {
            keep_order(&mut c.patterns, |p| p.joint);
            for p in &mut c.patterns {
                if joint(&mut p.joint, &mut p.joint_entity) {
                    negate(&mut p.amplitude_deg);
                    negate(&mut p.offset_deg);
                }
            }
        }
        BehaviorKind::Param(p) => {
            for e in &mut p.entries {
                e.name = swap_side_words(&e.name);
                mirror_kind(&mut e.kind);
            }
        }
        // Both legs share every parameter of the walk engine: its gait is its own mirror
        // (only which foot steps first would change, and the engine always starts left).
        BehaviorKind::Walk(_) => {}
    }
}
