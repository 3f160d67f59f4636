//! The wire string (thesis 5.5.2): a behaviour's decision values as space-separated numbers,
//! one line per joint (CPG) or per slot/step. The structure (which joints, which optional
//! attributes) is not sent: both sides hold the base behaviour, and `decode` fills the
//! numbers into a copy of it.
//!
//! Layouts (numbers in Rust's shortest round-trip form, so decode(encode(b)) == b bit for bit):
//! - CPGBehavior: line 1 `period` (the common period, `<delta>`); then per pattern, in file
//!   order, `amplitude period phase angle` (angle = the pattern's offset), as the thesis's
//!   EBNF `skill = period, { LB, joint }`.
//! - Slot behaviours (all dialects): per slot, in order, `delta` then per move, in order,
//!   `angle` followed by those of `kp ki kd phase_i phase_f` the base move has.
//! - StepBehavior: per step `wait`, then `power` and `addPower` if the base step has them,
//!   then per move `angle` and `speed` if the base move has it.
//! - WalkEngineBehavior: one line, its parameters in `WalkParam::ALL` order (decode also
//!   takes the first `walk::FIRST_RELEASE_PARAMS` alone: a parameter added later keeps the
//!   base's value).
//! - ParamBehavior: the entries' strings in order, separated by one empty line.

use crate::model::*;
use std::fmt::Write;

/// A field longer than this is refused without parsing. Above what the writers write:
/// Rust's shortest round-trip form of an f64 has no exponent, so 1e308 takes 309 digits and
/// 5e-324 takes 326 characters.
pub const MAX_NUMBER_CHARS: usize = 400;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WireError {
    #[error("wire string line {line}: expected {expected} numbers ({what}), found {found}")]
    FieldCount {
        line: usize,
        expected: usize,
        found: usize,
        what: String,
    },
    #[error("wire string line {line}, field {field}: expected a finite number, found `{text}`")]
    NotANumber {
        line: usize,
        field: usize,
        /// The field (its first [`MAX_NUMBER_CHARS`] characters).
        text: String,
    },
    #[error("wire string: expected {expected} lines for behaviour `{behavior}`, found {found}")]
    LineCount {
        behavior: String,
        expected: usize,
        found: usize,
    },
}

/// The decision values per wire line (ParamBehavior: its entries' lines in order).
pub fn lines(b: &Behavior) -> Vec<Vec<&Value>> {
    if let BehaviorKind::Param(p) = &b.kind {
        return p.entries.iter().flat_map(lines).collect();
    }
    line_values(b)
}

/// [`lines`], mutable.
pub fn lines_mut(b: &mut Behavior) -> Vec<Vec<&mut Value>> {
    if !matches!(b.kind, BehaviorKind::Param(_)) {
        return line_values_mut(b);
    }
    let BehaviorKind::Param(p) = &mut b.kind else {
        unreachable!()
    };
    p.entries.iter_mut().flat_map(lines_mut).collect()
}

fn line_values(b: &Behavior) -> Vec<Vec<&Value>> {
    let mut lines = Vec::new();
    match &b.kind {
        BehaviorKind::Cpg(c) => {
            lines.push(vec![&c.period_s]);
            for p in &c.patterns {
                lines.push(vec![
                    &p.amplitude_deg,
                    &p.period_s,
                    &p.phase_rad,
                    &p.offset_deg,
                ]);
            }
        }
        BehaviorKind::Slot(s) => {
            for sl in &s.slots {
                let mut l = vec![&sl.delta_s];
                for m in &sl.moves {
                    l.push(&m.angle_deg);
                    for v in [&m.kp, &m.ki, &m.kd, &m.phase_i_rad, &m.phase_f_rad]
                        .into_iter()
                        .flatten()
                    {
                        l.push(v);
                    }
                }
                lines.push(l);
            }
        }
        BehaviorKind::Step(s) => {
            for st in &s.steps {
                let mut l = vec![&st.wait_s];
                l.extend(st.power.iter());
                l.extend(st.add_power.iter());
                for m in &st.moves {
                    l.push(&m.angle_deg);
                    l.extend(m.speed_deg_s.iter());
                }
                lines.push(l);
            }
        }
        BehaviorKind::Walk(w) => lines.push(w.params.iter().collect()),
        BehaviorKind::Param(_) => unreachable!("handled by the callers"),
    }
    lines
}

fn line_values_mut(b: &mut Behavior) -> Vec<Vec<&mut Value>> {
    let mut lines = Vec::new();
    match &mut b.kind {
        BehaviorKind::Cpg(c) => {
            lines.push(vec![&mut c.period_s]);
            for p in &mut c.patterns {
                lines.push(vec![
                    &mut p.amplitude_deg,
                    &mut p.period_s,
                    &mut p.phase_rad,
                    &mut p.offset_deg,
                ]);
            }
        }
        BehaviorKind::Slot(s) => {
            for sl in &mut s.slots {
                let mut l = vec![&mut sl.delta_s];
                for m in &mut sl.moves {
                    l.push(&mut m.angle_deg);
                    for v in [
                        &mut m.kp,
                        &mut m.ki,
                        &mut m.kd,
                        &mut m.phase_i_rad,
                        &mut m.phase_f_rad,
                    ]
                    .into_iter()
                    .flatten()
                    {
                        l.push(v);
                    }
                }
                lines.push(l);
            }
        }
        BehaviorKind::Step(s) => {
            for st in &mut s.steps {
                let mut l = vec![&mut st.wait_s];
                l.extend(st.power.iter_mut());
                l.extend(st.add_power.iter_mut());
                for m in &mut st.moves {
                    l.push(&mut m.angle_deg);
                    l.extend(m.speed_deg_s.iter_mut());
                }
                lines.push(l);
            }
        }
        BehaviorKind::Walk(w) => lines.push(w.params.iter_mut().collect()),
        BehaviorKind::Param(_) => unreachable!("handled by the callers"),
    }
    lines
}

/// The behaviour's decision values as the wire string.
pub fn encode(b: &Behavior) -> String {
    if let BehaviorKind::Param(p) = &b.kind {
        return p
            .entries
            .iter()
            .map(encode)
            .collect::<Vec<_>>()
            .join("\n\n");
    }
    let mut o = String::new();
    for (i, l) in line_values(b).iter().enumerate() {
        if i > 0 {
            o.push('\n');
        }
        for (k, v) in l.iter().enumerate() {
            if k > 0 {
                o.push(' ');
            }
            let _ = write!(o, "{}", v.value);
        }
    }
    o
}

#[derive(Clone, Copy)]
enum Kind {
    Walk,
    Other,
}

/// A copy of `base` with the numbers of `wire` (as written by [`encode`] for a behaviour of
/// the same structure).
pub fn decode(base: &Behavior, wire: &str) -> Result<Behavior, WireError> {
    let mut out = base.clone();
    decode_into(&mut out, wire, 1)?;
    Ok(out)
}

fn decode_into(b: &mut Behavior, wire: &str, first_line: usize) -> Result<(), WireError> {
    // Counted before anything is collected: a hostile string costs no memory beyond itself.
    if let BehaviorKind::Param(p) = &mut b.kind {
        let found = if wire.is_empty() && p.entries.is_empty() {
            0
        } else {
            wire.split("\n\n").count()
        };
        if found != p.entries.len() {
            return Err(WireError::LineCount {
                behavior: b.name.clone(),
                expected: p.entries.len(),
                found,
            });
        }
        let mut line = first_line;
        for (e, part) in p.entries.iter_mut().zip(wire.split("\n\n")) {
            decode_into(e, part, line)?;
            line += part.lines().count() + 1;
        }
        return Ok(());
    }
    let name = b.name.clone();
    let kind = if matches!(b.kind, BehaviorKind::Walk(_)) {
        Kind::Walk
    } else {
        Kind::Other
    };
    let mut targets = line_values_mut(b);
    let found = if wire.is_empty() {
        0
    } else {
        wire.split('\n').count()
    };
    if found != targets.len() {
        return Err(WireError::LineCount {
            behavior: name,
            expected: targets.len(),
            found,
        });
    }
    let lines = wire.split('\n').filter(|_| !wire.is_empty());
    for (i, (text, vals)) in lines.zip(targets.iter_mut()).enumerate() {
        let line = first_line + i;
        let found = text.split_whitespace().count();
        // A walk engine's wire may stop after the parameters of its first release: those
        // added since keep the base's values (an older run's journal still decodes).
        let walk_short = matches!(kind, Kind::Walk)
            && (crate::walk::FIRST_RELEASE_PARAMS..vals.len()).contains(&found);
        if found != vals.len() && !walk_short {
            return Err(WireError::FieldCount {
                line,
                expected: vals.len(),
                found,
                what: describe(&name, i, vals.len()),
            });
        }
        for (k, (f, v)) in text.split_whitespace().zip(vals.iter_mut()).enumerate() {
            v.value = parse_field(f).ok_or_else(|| WireError::NotANumber {
                line,
                field: k + 1,
                text: f.chars().take(MAX_NUMBER_CHARS).collect(),
            })?;
        }
    }
    Ok(())
}

/// A finite number of at most [`MAX_NUMBER_CHARS`] characters. NaN and infinities are
/// refused: no joint, time or gain takes them, and a skill file could not hold them.
fn parse_field(f: &str) -> Option<f64> {
    if f.len() > MAX_NUMBER_CHARS {
        return None;
    }
    f.parse::<f64>().ok().filter(|v| v.is_finite())
}

fn describe(name: &str, line_index: usize, n: usize) -> String {
    format!(
        "line {} of behaviour `{name}`'s layout, {n} values",
        line_index + 1
    )
}
