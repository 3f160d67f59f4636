//! The thesis optimizer's numbering of a behaviour's decision values (appendix A, C.2.3),
//! for configurations such as `slot4 = [0, 3, 4]` or `joint5 = [0, 1, 2]`:
//!
//! - slots / steps: number 0 is the slot's `delta` (the step's `wait`), number j + 1 is the
//!   angle of the move of skill id j ("Joint 5 in this file equals Joint 4");
//! - CPGs: joint number 0 is the common period (`<delta>`), joint number j + 1 is the
//!   pattern of skill id j, whose parameters are 0 amplitude, 1 phase, 2 period, 3 angle
//!   (the offset) (C.2.3.3).
//!
//! Also the flat list of every decision value, in wire-string order.

use crate::model::*;

/// C.2.3.3's parameter numbers of a CPG pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum CpgParam {
    Amplitude = 0,
    Phase = 1,
    Period = 2,
    Angle = 3,
}

impl CpgParam {
    pub fn from_number(n: usize) -> Option<Self> {
        [Self::Amplitude, Self::Phase, Self::Period, Self::Angle]
            .get(n)
            .copied()
    }
}

/// Slot `slot`'s value number `k` (0 = delta, j + 1 = angle of id j); None if the slot or
/// the move does not exist (or the behaviour has no slots).
pub fn slot_value_mut(b: &mut Behavior, slot: usize, k: usize) -> Option<&mut Value> {
    let BehaviorKind::Slot(s) = &mut b.kind else {
        return None;
    };
    let sl = s.slots.get_mut(slot)?;
    if k == 0 {
        return Some(&mut sl.delta_s);
    }
    sl.moves
        .iter_mut()
        .find(|m| m.joint == k - 1)
        .map(|m| &mut m.angle_deg)
}

pub fn slot_value(b: &Behavior, slot: usize, k: usize) -> Option<&Value> {
    let BehaviorKind::Slot(s) = &b.kind else {
        return None;
    };
    let sl = s.slots.get(slot)?;
    if k == 0 {
        return Some(&sl.delta_s);
    }
    sl.moves
        .iter()
        .find(|m| m.joint == k - 1)
        .map(|m| &m.angle_deg)
}

/// Step `step`'s value number `k` (0 = wait, j + 1 = angle of id j).
pub fn step_value_mut(b: &mut Behavior, step: usize, k: usize) -> Option<&mut Value> {
    let BehaviorKind::Step(s) = &mut b.kind else {
        return None;
    };
    let st = s.steps.get_mut(step)?;
    if k == 0 {
        return Some(&mut st.wait_s);
    }
    st.moves
        .iter_mut()
        .find(|m| m.joint == k - 1)
        .map(|m| &mut m.angle_deg)
}

pub fn step_value(b: &Behavior, step: usize, k: usize) -> Option<&Value> {
    let BehaviorKind::Step(s) = &b.kind else {
        return None;
    };
    let st = s.steps.get(step)?;
    if k == 0 {
        return Some(&st.wait_s);
    }
    st.moves
        .iter()
        .find(|m| m.joint == k - 1)
        .map(|m| &m.angle_deg)
}

/// CPG joint number `k` (0 = the common period, whatever `param`; j + 1 = id j's pattern)
/// and its parameter.
pub fn cpg_value_mut(b: &mut Behavior, k: usize, param: CpgParam) -> Option<&mut Value> {
    let BehaviorKind::Cpg(c) = &mut b.kind else {
        return None;
    };
    if k == 0 {
        return Some(&mut c.period_s);
    }
    let p = c.patterns.iter_mut().find(|p| p.joint == k - 1)?;
    Some(match param {
        CpgParam::Amplitude => &mut p.amplitude_deg,
        CpgParam::Phase => &mut p.phase_rad,
        CpgParam::Period => &mut p.period_s,
        CpgParam::Angle => &mut p.offset_deg,
    })
}

pub fn cpg_value(b: &Behavior, k: usize, param: CpgParam) -> Option<&Value> {
    let BehaviorKind::Cpg(c) = &b.kind else {
        return None;
    };
    if k == 0 {
        return Some(&c.period_s);
    }
    let p = c.patterns.iter().find(|p| p.joint == k - 1)?;
    Some(match param {
        CpgParam::Amplitude => &p.amplitude_deg,
        CpgParam::Phase => &p.phase_rad,
        CpgParam::Period => &p.period_s,
        CpgParam::Angle => &p.offset_deg,
    })
}

/// Every decision value, in wire-string order (see `wire`), ParamBehavior entries in order.
pub fn values(b: &Behavior) -> Vec<&Value> {
    crate::wire::lines(b).into_iter().flatten().collect()
}

/// [`values`], mutable.
pub fn values_mut(b: &mut Behavior) -> Vec<&mut Value> {
    crate::wire::lines_mut(b).into_iter().flatten().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_numbers_reach_the_right_values() {
        let mut b = Behavior::from_str(
            "<behavior name=\"S\" type=\"SlotBehavior\"><slot delta=\"0.5\"/><slot delta=\"0.1\"><move id=\"4\" angle=\"45\"/><move id=\"8\" angle=\"-120\"/></slot></behavior>",
            "S.xml",
        )
        .unwrap();
        assert_eq!(slot_value(&b, 1, 0).unwrap().value, 0.1);
        // "Joint 5 in this file equals Joint 4".
        assert_eq!(slot_value(&b, 1, 5).unwrap().value, 45.0);
        assert_eq!(slot_value(&b, 1, 9).unwrap().value, -120.0);
        assert!(slot_value(&b, 1, 4).is_none());
        assert!(slot_value(&b, 2, 0).is_none());
        slot_value_mut(&mut b, 1, 9).unwrap().value = -123.681;
        assert_eq!(crate::wire::encode(&b), "0.5\n0.1 45 -123.681");
        assert_eq!(values(&b).len(), 4);

        let mut c = Behavior::from_str(
            "<behavior name=\"C\" type=\"CPGBehavior\"><patterns>4: 10 0.25 1.5 0; 6: 12 0.25 0 28.44;</patterns><delta>0.25</delta></behavior>",
            "C.xml",
        )
        .unwrap();
        assert_eq!(cpg_value(&c, 0, CpgParam::Phase).unwrap().value, 0.25);
        assert_eq!(cpg_value(&c, 5, CpgParam::Amplitude).unwrap().value, 10.0);
        assert_eq!(
            cpg_value(&c, 5, CpgParam::from_number(1).unwrap())
                .unwrap()
                .value,
            1.5
        );
        assert_eq!(cpg_value(&c, 7, CpgParam::Angle).unwrap().value, 28.44);
        for v in values_mut(&mut c) {
            v.value += 1.0;
        }
        assert_eq!(
            crate::wire::encode(&c),
            "1.25\n11 1.25 2.5 1\n13 1.25 1 29.44"
        );
        assert!(step_value(&c, 0, 0).is_none());
    }
}

/// What a decision value is, for change ranges and bounds (thesis 5.5.1 changes angles by
/// `minChange..maxChange` and time intervals by `minChangeDelta..maxChangeDelta`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ValueKind {
    /// A time interval, s: slot delta, step wait, CPG period.
    Time,
    /// An angle, deg: move angle, CPG amplitude, CPG offset.
    Angle,
    /// A phase, rad: CPG phase, slot phase_i/phase_f.
    Phase,
    /// A controller gain: kp, ki, kd, power, addPower; the walk engine's gyro gains.
    Gain,
    /// A step move's speed cap, deg/s.
    Speed,
    /// A length, m: the walk engine's stride, lift, foot offsets, sway.
    Length,
    /// A ratio: the walk engine's hip height (of the leg), double-support share and swing
    /// shape.
    Ratio,
}

/// One decision value's description, in [`values`] order.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ValueInfo {
    pub kind: ValueKind,
    /// The skill id the value belongs to (None for deltas, waits, the common period, step power).
    pub joint: Option<usize>,
    /// e.g. "slot 4 delta", "slot 4 id 8 angle", "pattern id 4 amplitude", "period".
    pub label: String,
}

/// Descriptions of [`values`], same order and length.
pub fn value_info(b: &Behavior) -> Vec<ValueInfo> {
    let mut out = Vec::new();
    info_into(b, "", &mut out);
    out
}

fn info_into(b: &Behavior, prefix: &str, out: &mut Vec<ValueInfo>) {
    let mut push = |kind, joint, label: String| {
        out.push(ValueInfo {
            kind,
            joint,
            label: format!("{prefix}{label}"),
        })
    };
    match &b.kind {
        BehaviorKind::Cpg(c) => {
            push(ValueKind::Time, None, "period".into());
            for p in &c.patterns {
                let j = Some(p.joint);
                push(
                    ValueKind::Angle,
                    j,
                    format!("pattern id {} amplitude", p.joint),
                );
                push(ValueKind::Time, j, format!("pattern id {} period", p.joint));
                push(ValueKind::Phase, j, format!("pattern id {} phase", p.joint));
                push(ValueKind::Angle, j, format!("pattern id {} angle", p.joint));
            }
        }
        BehaviorKind::Slot(s) => {
            for (k, sl) in s.slots.iter().enumerate() {
                push(ValueKind::Time, None, format!("slot {k} delta"));
                for m in &sl.moves {
                    let j = Some(m.joint);
                    push(
                        ValueKind::Angle,
                        j,
                        format!("slot {k} id {} angle", m.joint),
                    );
                    for (v, kind, name) in [
                        (&m.kp, ValueKind::Gain, "kp"),
                        (&m.ki, ValueKind::Gain, "ki"),
                        (&m.kd, ValueKind::Gain, "kd"),
                        (&m.phase_i_rad, ValueKind::Phase, "phase_i"),
                        (&m.phase_f_rad, ValueKind::Phase, "phase_f"),
                    ] {
                        if v.is_some() {
                            push(kind, j, format!("slot {k} id {} {name}", m.joint));
                        }
                    }
                }
            }
        }
        BehaviorKind::Step(s) => {
            for (k, st) in s.steps.iter().enumerate() {
                push(ValueKind::Time, None, format!("step {k} wait"));
                if st.power.is_some() {
                    push(ValueKind::Gain, None, format!("step {k} power"));
                }
                if st.add_power.is_some() {
                    push(ValueKind::Gain, None, format!("step {k} addPower"));
                }
                for m in &st.moves {
                    push(
                        ValueKind::Angle,
                        Some(m.joint),
                        format!("step {k} id {} angle", m.joint),
                    );
                    if m.speed_deg_s.is_some() {
                        push(
                            ValueKind::Speed,
                            Some(m.joint),
                            format!("step {k} id {} speed", m.joint),
                        );
                    }
                }
            }
        }
        BehaviorKind::Param(p) => {
            for (i, e) in p.entries.iter().enumerate() {
                info_into(e, &format!("{prefix}entry {i} "), out);
            }
        }
        BehaviorKind::Walk(_) => {
            for k in crate::walk::WalkParam::ALL {
                push(k.value_kind(), None, k.info().name.to_string());
            }
        }
    }
}

#[cfg(test)]
mod info_tests {
    use super::*;

    #[test]
    #[allow(clippy::approx_constant)] // B.3 prints pi/2 as 1.5708
    fn value_info_follows_the_value_order() {
        let b = Behavior::from_str(
            "<behavior name=\"S\" type=\"SlotBehavior\"><slot delta=\"0.5\"><move id=\"4\" angle=\"45\" kd=\"2\"/></slot></behavior>",
            "S.xml",
        )
        .unwrap();
        let info = value_info(&b);
        let vals = values(&b);
        assert_eq!(info.len(), vals.len());
        let got: Vec<(ValueKind, Option<usize>, &str, f64)> = info
            .iter()
            .zip(&vals)
            .map(|(i, v)| (i.kind, i.joint, i.label.as_str(), v.value))
            .collect();
        assert_eq!(
            got,
            vec![
                (ValueKind::Time, None, "slot 0 delta", 0.5),
                (ValueKind::Angle, Some(4), "slot 0 id 4 angle", 45.0),
                (ValueKind::Gain, Some(4), "slot 0 id 4 kd", 2.0),
            ]
        );
        let dir = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../behaviors/thesis/optimized"
        );
        for f in ["GetUpBack", "SideLeft"] {
            let b = Behavior::load(format!("{dir}/{f}.xml")).unwrap();
            assert_eq!(value_info(&b).len(), values(&b).len());
        }
        let c = Behavior::load(format!("{dir}/SideLeft.xml")).unwrap();
        let i = value_info(&c);
        assert_eq!(
            (i[1].kind, i[1].label.as_str(), values(&c)[1].value),
            (ValueKind::Angle, "pattern id 2 amplitude", -15.0)
        );
        assert_eq!((i[3].kind, values(&c)[3].value), (ValueKind::Phase, 1.5708));
    }
}
