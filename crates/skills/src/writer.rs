//! The XML writer: a behaviour written back in its own dialect.
//!
//! Numbers are written with Rust's shortest round-trip form (`{}` of f64), so
//! read -> write -> read gives the same numbers bit for bit.
//!
//! Entities (2010 dialect): every declaration is written back in the DTD. A number that
//! came from `&e;` / `-&e;` is written as that reference again when the entity's declared
//! value still gives that number. When an optimizer has changed the numbers:
//! - if every use of the entity now implies the same new value, the declaration is updated
//!   to it (so a common `&period;` follows the optimized period), and the uses stay
//!   references;
//! - otherwise the declaration keeps its text, and the uses whose number no longer matches
//!   it are written as plain numbers.

use crate::entities::{escape_attr, expand_text, joint_entity};
use crate::model::*;
use crate::reader::FLIPPED_2023;
use std::collections::HashMap;
use std::fmt::Write;

impl Behavior {
    /// The behaviour as XML in its own dialect.
    pub fn to_xml(&self) -> String {
        match self.dialect {
            Dialect::Fcp2010 => write_2010(self),
            Dialect::Fcp2023 => write_2023(self),
            Dialect::T1 => write_t1(self),
        }
    }

    /// Writes a ParamBehavior as the directory the thesis describes (5.1.2): one file per
    /// entry, `<entry name>.xml` (made file-safe; `_2`, `_3`, ... added for repeated names),
    /// each with its own DTD and index values. Other behaviours: `<name>.xml` in `dir`.
    /// Returns the paths written.
    pub fn write_dir(
        &self,
        dir: impl AsRef<std::path::Path>,
    ) -> std::io::Result<Vec<std::path::PathBuf>> {
        let dir = dir.as_ref();
        std::fs::create_dir_all(dir)?;
        let entries: Vec<&Behavior> = match &self.kind {
            BehaviorKind::Param(p) => p.entries.iter().collect(),
            _ => vec![self],
        };
        let mut written = Vec::new();
        let mut used = std::collections::HashSet::new();
        for e in entries {
            let base: String = e
                .name
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            let base = if base.is_empty() {
                "behavior".to_string()
            } else {
                base
            };
            let mut name = base.clone();
            let mut k = 1;
            while !used.insert(name.clone()) {
                k += 1;
                name = format!("{base}_{k}");
            }
            let path = dir.join(format!("{name}.xml"));
            std::fs::write(&path, e.to_xml())?;
            written.push(path);
        }
        Ok(written)
    }

    /// [`Behavior::to_xml`] with an XML comment (e.g. where the numbers come from) after the
    /// XML declaration. `--` in the comment is written as `- -` (XML forbids it there).
    pub fn to_xml_with_comment(&self, comment: &str) -> String {
        let xml = self.to_xml();
        let c = format!("<!--\n{}\n-->\n", comment.replace("--", "- -"));
        match xml.find("?>\n") {
            Some(i) => format!("{}{c}{}", &xml[..i + 3], &xml[i + 3..]),
            None => format!("{c}{xml}"),
        }
    }
}

/// Per entity: the text to declare and which entity value uses must imply to be written
/// as references.
struct EntityPlan {
    text: HashMap<String, String>,
    value: HashMap<String, Option<f64>>,
    /// The joint id each declaration means, if it means one.
    joint: HashMap<String, Option<usize>>,
}

fn collect_values<'a>(b: &'a Behavior, out: &mut Vec<&'a Value>) {
    let mut push = |v: &'a Value| out.push(v);
    match &b.kind {
        BehaviorKind::Step(s) => {
            for st in &s.steps {
                push(&st.wait_s);
                st.power.iter().for_each(&mut push);
                st.add_power.iter().for_each(&mut push);
                for m in &st.moves {
                    push(&m.angle_deg);
                    m.speed_deg_s.iter().for_each(&mut push);
                }
            }
        }
        BehaviorKind::Slot(s) => {
            for sl in &s.slots {
                push(&sl.delta_s);
                for m in &sl.moves {
                    push(&m.angle_deg);
                    for g in [&m.kp, &m.ki, &m.kd, &m.phase_i_rad, &m.phase_f_rad] {
                        g.iter().for_each(&mut push);
                    }
                }
            }
        }
        BehaviorKind::Cpg(c) => {
            push(&c.period_s);
            for p in &c.patterns {
                push(&p.amplitude_deg);
                push(&p.period_s);
                push(&p.phase_rad);
                push(&p.offset_deg);
            }
        }
        BehaviorKind::Param(p) => {
            for e in &p.entries {
                collect_values(e, out);
            }
        }
        BehaviorKind::Walk(w) => w.params.iter().for_each(&mut push),
    }
}

fn implied(v: &Value) -> f64 {
    match &v.entity {
        Some(e) if e.negated => -v.value,
        _ => v.value,
    }
}

/// The declarations a file gets: the behaviour's own, then (for a ParamBehavior written as
/// one file) those of its entries that do not clash by name with an earlier one.
fn declarations(b: &Behavior) -> Vec<EntityDecl> {
    let mut out: Vec<EntityDecl> = b.entities.clone();
    if let BehaviorKind::Param(p) = &b.kind {
        for e in &p.entries {
            for d in declarations(e) {
                if !out.iter().any(|o| o.name == d.name) {
                    out.push(d);
                }
            }
        }
    }
    out
}

fn plan(b: &Behavior, decls: &[EntityDecl]) -> EntityPlan {
    let mut values = Vec::new();
    collect_values(b, &mut values);
    let declared_texts: HashMap<String, String> = decls
        .iter()
        .map(|d| (d.name.clone(), d.text.clone()))
        .collect();
    // A declaration that refers to others, or that others refer to, keeps its text: changing
    // it would change what the others mean.
    let referenced = |name: &str| {
        let r = format!("&{name};");
        decls.iter().any(|d| d.text.contains(&r))
    };
    let mut text = HashMap::new();
    let mut value = HashMap::new();
    for d in decls {
        let meaning = expand_text(&d.text, &declared_texts);
        let declared: Option<f64> = meaning.as_deref().and_then(|m| m.trim().parse().ok());
        let fixed = d.text.contains('&') || referenced(&d.name);
        let uses: Vec<f64> = values
            .iter()
            .filter(|v| v.entity.as_ref().is_some_and(|e| e.name == d.name))
            .map(|v| implied(v))
            .collect();
        let all_same = uses.windows(2).all(|w| w[0].to_bits() == w[1].to_bits());
        let (t, v) = match (uses.first(), declared) {
            (Some(&u), Some(dv)) if all_same && !fixed && u.to_bits() != dv.to_bits() => {
                (format!("{u}"), Some(u))
            }
            (Some(&u), None) if all_same && !fixed => (format!("{u}"), Some(u)),
            _ => (d.text.clone(), declared),
        };
        text.insert(d.name.clone(), t);
        value.insert(d.name.clone(), v);
    }
    let joint = text
        .iter()
        .map(|(name, t)| {
            let id = expand_text(t, &text).and_then(|m| m.trim().parse::<usize>().ok());
            (name.clone(), id)
        })
        .collect();
    EntityPlan { text, value, joint }
}

impl EntityPlan {
    fn num(&self, v: &Value) -> String {
        if let Some(e) = &v.entity
            && let Some(Some(dv)) = self.value.get(&e.name)
            && dv.to_bits() == implied(v).to_bits()
        {
            return format!("{}&{};", if e.negated { "-" } else { "" }, e.name);
        }
        format!("{}", v.value)
    }

    fn joint(&self, id: usize, entity: &Option<String>) -> String {
        if let Some(name) = entity {
            let resolves = match self.joint.get(name) {
                Some(declared) => *declared == Some(id),
                None => joint_entity(name) == Some(id),
            };
            if resolves {
                return format!("&{name};");
            }
        }
        id.to_string()
    }
}

fn write_2010(b: &Behavior) -> String {
    let decls = declarations(b);
    let p = plan(b, &decls);
    let mut o = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    if !decls.is_empty() {
        o.push_str("<!DOCTYPE behavior [\n");
        for d in &decls {
            let t = &p.text[&d.name];
            let q = if t.contains('"') { '\'' } else { '"' };
            let _ = writeln!(o, "  <!ENTITY {} {q}{t}{q}>", d.name);
        }
        o.push_str("]>\n");
    }
    body_2010(b, &p, 0, &mut o);
    o
}

fn root_attrs(b: &Behavior) -> String {
    let mut a = format!(
        "name=\"{}\" type=\"{}\"",
        escape_attr(&b.name),
        b.type_name()
    );
    if let Some([x, y]) = b.param_index {
        let _ = write!(a, " index_a=\"{x}\" index_b=\"{y}\"");
    }
    a
}

fn body_2010(b: &Behavior, p: &EntityPlan, depth: usize, o: &mut String) {
    let ind = "  ".repeat(depth);
    let _ = writeln!(o, "{ind}<behavior {}>", root_attrs(b));
    match &b.kind {
        BehaviorKind::Slot(s) => {
            for sl in &s.slots {
                let name = sl
                    .name
                    .as_ref()
                    .map(|n| format!("name=\"{}\" ", escape_attr(n)))
                    .unwrap_or_default();
                let _ = writeln!(o, "{ind}  <slot {name}delta=\"{}\">", p.num(&sl.delta_s));
                for m in &sl.moves {
                    let _ = write!(
                        o,
                        "{ind}    <move id=\"{}\" angle=\"{}\"",
                        p.joint(m.joint, &m.joint_entity),
                        p.num(&m.angle_deg)
                    );
                    for (k, v) in [
                        ("kp", &m.kp),
                        ("ki", &m.ki),
                        ("kd", &m.kd),
                        ("phase_i", &m.phase_i_rad),
                        ("phase_f", &m.phase_f_rad),
                    ] {
                        if let Some(v) = v {
                            let _ = write!(o, " {k}=\"{}\"", p.num(v));
                        }
                    }
                    o.push_str(" />\n");
                }
                let _ = writeln!(o, "{ind}  </slot>");
            }
        }
        BehaviorKind::Step(s) => {
            for st in &s.steps {
                let _ = write!(o, "{ind}  <step wait=\"{}\"", p.num(&st.wait_s));
                if st.controller == StepController::Fast {
                    o.push_str(" controller=\"fast\"");
                }
                if let Some(v) = &st.power {
                    let _ = write!(o, " power=\"{}\"", p.num(v));
                }
                if let Some(v) = &st.add_power {
                    let _ = write!(o, " addPower=\"{}\"", p.num(v));
                }
                o.push_str(">\n");
                for m in &st.moves {
                    let _ = write!(
                        o,
                        "{ind}    <move id=\"{}\" angle=\"{}\"",
                        p.joint(m.joint, &m.joint_entity),
                        p.num(&m.angle_deg)
                    );
                    if let Some(v) = &m.speed_deg_s {
                        let _ = write!(o, " speed=\"{}\"", p.num(v));
                    }
                    o.push_str(" />\n");
                }
                let _ = writeln!(o, "{ind}  </step>");
            }
        }
        BehaviorKind::Cpg(c) => {
            let _ = writeln!(o, "{ind}  <patterns>");
            for pt in &c.patterns {
                let _ = writeln!(
                    o,
                    "{ind}    {}: {} {} {} {};",
                    p.joint(pt.joint, &pt.joint_entity),
                    p.num(&pt.amplitude_deg),
                    p.num(&pt.period_s),
                    p.num(&pt.phase_rad),
                    p.num(&pt.offset_deg)
                );
            }
            let _ = writeln!(o, "{ind}  </patterns>");
            let _ = writeln!(o, "{ind}  <delta>{}</delta>", p.num(&c.period_s));
        }
        BehaviorKind::Param(pb) => {
            for e in &pb.entries {
                body_2010(e, p, depth + 1, o);
            }
        }
        BehaviorKind::Walk(w) => {
            for (k, v) in crate::walk::WalkParam::ALL.iter().zip(&w.params) {
                let _ = writeln!(
                    o,
                    "{ind}  <param name=\"{}\" value=\"{}\" />",
                    k.info().name,
                    p.num(v)
                );
            }
        }
    }
    let _ = writeln!(o, "{ind}</behavior>");
}

fn write_2023(b: &Behavior) -> String {
    let mut o = String::from("<behavior");
    if let Some(d) = &b.description {
        let _ = write!(o, " description=\"{}\"", escape_attr(d));
    }
    if let Some(h) = b.auto_head {
        let _ = write!(o, " auto_head=\"{}\"", u8::from(h));
    }
    o.push_str(">\n");
    if let BehaviorKind::Slot(s) = &b.kind {
        for sl in &s.slots {
            let _ = writeln!(o, "    <slot delta=\"{}\">", sl.delta_s.value);
            for m in &sl.moves {
                let a = if FLIPPED_2023.contains(&m.joint) {
                    -m.angle_deg.value
                } else {
                    m.angle_deg.value
                };
                let _ = writeln!(o, "        <move id=\"{}\" angle=\"{a}\"/>", m.joint);
            }
            o.push_str("    </slot>\n");
        }
    }
    o.push_str("</behavior>\n");
    o
}

/// The T1 dialect: gains shared by every move of a slot are written once, on the slot.
fn write_t1(b: &Behavior) -> String {
    use crate::t1::T1_JOINTS;
    let mut o = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = write!(
        o,
        "<behavior robot=\"T1\" name=\"{}\"",
        escape_attr(&b.name)
    );
    if let Some(d) = &b.description {
        let _ = write!(o, " description=\"{}\"", escape_attr(d));
    }
    o.push_str(">\n");
    let bits = |v: &Option<Value>| v.as_ref().map(|v| v.value.to_bits());
    if let BehaviorKind::Slot(s) = &b.kind {
        for sl in &s.slots {
            o.push_str("  <slot");
            if let Some(n) = &sl.name {
                let _ = write!(o, " name=\"{}\"", escape_attr(n));
            }
            let _ = write!(o, " delta=\"{}\"", sl.delta_s.value);
            let first = sl.moves.first();
            let shared = first.filter(|f| {
                f.kp.is_some()
                    && f.kd.is_some()
                    && sl
                        .moves
                        .iter()
                        .all(|m| bits(&m.kp) == bits(&f.kp) && bits(&m.kd) == bits(&f.kd))
            });
            if let Some(f) = shared {
                let (kp, kd) = (f.kp.as_ref().expect("some"), f.kd.as_ref().expect("some"));
                let _ = write!(o, " kp=\"{}\" kd=\"{}\"", kp.value, kd.value);
            }
            if sl.moves.is_empty() {
                o.push_str("/>\n");
                continue;
            }
            o.push_str(">\n");
            for m in &sl.moves {
                let name = T1_JOINTS.get(m.joint).map_or("?", |j| j.name);
                let _ = write!(
                    o,
                    "    <move joint=\"{name}\" angle=\"{}\"",
                    m.angle_deg.value
                );
                if shared.is_none() {
                    if let Some(kp) = &m.kp {
                        let _ = write!(o, " kp=\"{}\"", kp.value);
                    }
                    if let Some(kd) = &m.kd {
                        let _ = write!(o, " kd=\"{}\"", kd.value);
                    }
                }
                o.push_str("/>\n");
            }
            o.push_str("  </slot>\n");
        }
    }
    o.push_str("</behavior>\n");
    o
}
