//! Readers for the 2010 (thesis) and 2023 (FCPCodebase) dialects.
//!
//! A root with a `type` attribute is a 2010 file; a root without one is a 2023 file.

use crate::dom::{self, Attr, Elem};
use crate::entities::{Piece, joint_entity, pieces, predefined};
use crate::error::{Location, SkillError, SkillErrorKind};
use crate::limits::{self, Limits};
use crate::model::*;
use std::cell::Cell;
use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Ids the 2023 dialect writes negated relative to the simulator (skill-formats.md 2).
pub const FLIPPED_2023: [usize; 5] = [5, 13, 17, 18, 20];

/// Options for loading a behaviour.
#[derive(Debug, Clone)]
pub struct LoadOptions {
    /// Robot type 0-4: ids 22/23 (toes) are only valid for type 4. None: accept 0-23.
    pub robot_type: Option<u8>,
    /// Entity overrides (thesis 5.1.1): (entity name, replacement text). Each must name an
    /// entity the file's DTD declares.
    pub entities: Vec<(String, String)>,
    /// Caps on sizes, counts and entity expansion (hostile input is refused with a
    /// [`SkillErrorKind::Limit`] error naming the limit).
    pub limits: Limits,
    /// Whether a ParamBehavior's `directory` attribute is followed (default true). Turn it
    /// off for XML from the network: a peer could otherwise make this process read local
    /// `*.xml` files (relative to the working directory for [`Behavior::from_str`]).
    pub param_directories: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            robot_type: None,
            entities: Vec::new(),
            limits: Limits::default(),
            param_directories: true,
        }
    }
}

impl LoadOptions {
    pub fn with_entities(pairs: &[(&str, &str)]) -> Self {
        Self {
            entities: pairs
                .iter()
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .collect(),
            ..Default::default()
        }
    }

    fn joint_count(&self) -> usize {
        match self.robot_type {
            Some(t) if t < 4 => 22,
            _ => 24,
        }
    }
}

impl Behavior {
    /// Reads a skill file; a directory is read as a ParamBehavior (every `*.xml` in it, each
    /// carrying `index_a`/`index_b`).
    pub fn load(path: impl AsRef<Path>) -> Result<Behavior, SkillError> {
        Self::load_with(path, &LoadOptions::default())
    }

    /// [`Behavior::load`] with entity overrides, e.g. `&[("radius", "0.3")]`.
    pub fn load_with_entities(
        path: impl AsRef<Path>,
        overrides: &[(&str, &str)],
    ) -> Result<Behavior, SkillError> {
        Self::load_with(path, &LoadOptions::with_entities(overrides))
    }

    pub fn load_with(path: impl AsRef<Path>, opts: &LoadOptions) -> Result<Behavior, SkillError> {
        let path = path.as_ref();
        if path.is_dir() {
            return load_param_dir(path, opts, &path.display().to_string(), 0);
        }
        let text = read_text(path, &opts.limits)?;
        parse_document(&text, &path.display().to_string(), path.parent(), opts, 0)
    }

    /// Parses skill XML held in memory; `name_for_errors` is used in error messages and, for
    /// the 2023 dialect, as the behaviour's name (its file stem).
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, name_for_errors: &str) -> Result<Behavior, SkillError> {
        Self::from_str_with(text, name_for_errors, &LoadOptions::default())
    }

    pub fn from_str_with(
        text: &str,
        name_for_errors: &str,
        opts: &LoadOptions,
    ) -> Result<Behavior, SkillError> {
        parse_document(text, name_for_errors, None, opts, 0)
    }

    /// Re-parametrizes an already-loaded behaviour: the same as loading its XML with these
    /// entity overrides (thesis 5.1.1).
    pub fn with_entities(&self, overrides: &[(&str, &str)]) -> Result<Behavior, SkillError> {
        let mut b = Self::from_str_with(
            &self.to_xml(),
            &self.name,
            &LoadOptions::with_entities(overrides),
        )?;
        b.name = self.name.clone();
        Ok(b)
    }
}

/// Reads a file as UTF-8, or as ISO-8859-1 (which the thesis's files declare) when it is
/// not valid UTF-8. At most `max_file_bytes` + 1 bytes are read: a larger file is refused
/// at the line and column where it crosses the limit.
fn read_text(path: &Path, limits: &Limits) -> Result<String, SkillError> {
    let io = |e: std::io::Error| SkillError::Io {
        file: path.display().to_string(),
        message: e.to_string(),
    };
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(limits.max_file_bytes as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() > limits.max_file_bytes {
        let head = &bytes[..limits.max_file_bytes];
        let line_start = head.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        return Err(SkillError::At {
            kind: SkillErrorKind::Limit,
            location: Location {
                file: path.display().to_string(),
                line: head.iter().filter(|&&b| b == b'\n').count() + 1,
                column: head.len() - line_start + 1,
            },
            message: format!(
                "the file is larger than {}; expected at most that (the file size limit), exceeded here",
                limits::bytes(limits.max_file_bytes)
            ),
        });
    }
    Ok(match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&b| b as char).collect(),
    })
}

fn load_param_dir(
    dir: &Path,
    opts: &LoadOptions,
    label: &str,
    param_depth: usize,
) -> Result<Behavior, SkillError> {
    let limits = &opts.limits;
    let refuse = |message: String| SkillError::At {
        kind: SkillErrorKind::Limit,
        location: Location {
            file: label.to_string(),
            line: 1,
            column: 1,
        },
        message,
    };
    if param_depth > limits.max_param_depth {
        return Err(refuse(format!(
            "ParamBehaviors nested more than {} deep (a `directory` that leads back to itself?); expected at most {} (the ParamBehavior nesting limit)",
            limits.max_param_depth, limits.max_param_depth
        )));
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| SkillError::Io {
            file: label.to_string(),
            message: e.to_string(),
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml")))
        .take(limits.max_param_entries + 1)
        .collect();
    if files.len() > limits.max_param_entries {
        return Err(refuse(format!(
            "the ParamBehavior directory holds more than {} .xml files; expected at most {} (the ParamBehavior entry limit)",
            limits.max_param_entries, limits.max_param_entries
        )));
    }
    files.sort();
    let mut entries = Vec::new();
    for f in &files {
        let text = read_text(f, limits)?;
        let file = f.display().to_string();
        let b = parse_document(&text, &file, f.parent(), opts, param_depth)?;
        if b.param_index.is_none() {
            return Err(SkillError::At {
                kind: SkillErrorKind::Structure,
                location: Location {
                    file,
                    line: 1,
                    column: 1,
                },
                message: "a ParamBehavior entry: expected root attributes index_a and index_b (its two table index values)".into(),
            });
        }
        entries.push(b);
    }
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| label.to_string());
    Ok(Behavior {
        name,
        dialect: Dialect::Fcp2010,
        kind: BehaviorKind::Param(ParamBehavior { entries }),
        entities: Vec::new(),
        description: None,
        auto_head: None,
        param_index: None,
    })
}

struct Ctx<'a> {
    src: &'a str,
    file: &'a str,
    dir: Option<&'a Path>,
    opts: &'a LoadOptions,
    /// Declared entities: name -> replacement text (overrides applied).
    entities: HashMap<String, String>,
    /// Bytes charged to the entity expansion budget so far (see [`Limits`]).
    expanded: Cell<usize>,
    /// How many ParamBehaviors enclose this document (through `directory`).
    param_depth: usize,
}

type R<T> = Result<T, SkillError>;

impl Ctx<'_> {
    fn err(&self, kind: SkillErrorKind, offset: usize, message: impl Into<String>) -> SkillError {
        let (line, column) = dom::line_col(self.src, offset);
        SkillError::At {
            kind,
            location: Location {
                file: self.file.to_string(),
                line,
                column,
            },
            message: message.into(),
        }
    }

    /// Charges `n` bytes of entity expansion to the document's budget, before they are
    /// allocated; `offset` is where the outermost reference is.
    fn charge(&self, n: usize, offset: usize) -> R<()> {
        let l = &self.opts.limits;
        let spent = self.expanded.get().saturating_add(n);
        self.expanded.set(spent);
        let amplified = spent > l.expansion_allowance_bytes
            && spent > l.max_amplification.saturating_mul(self.src.len().max(1));
        if spent > l.max_expanded_bytes || amplified {
            return Err(self.err(
                SkillErrorKind::Limit,
                offset,
                format!(
                    "entity expansion exceeds its budget (over {} expanded from a {}-byte document); \
                     expected at most {} in all and, beyond {}, at most {} times the document's size \
                     (the entity expansion limits)",
                    limits::bytes(spent),
                    self.src.len(),
                    limits::bytes(l.max_expanded_bytes),
                    limits::bytes(l.expansion_allowance_bytes),
                    l.max_amplification
                ),
            ));
        }
        Ok(())
    }

    /// Expands every reference in raw text (recursively through entity texts). Text that
    /// comes out of an entity (`depth` > 0) is charged to the expansion budget.
    fn expand(&self, raw: &str, offset: usize, depth: usize) -> R<String> {
        let ps = pieces(raw, offset).map_err(|(o, m)| self.err(SkillErrorKind::Malformed, o, m))?;
        let mut out = String::new();
        for p in ps {
            match p {
                Piece::Text(t, _) => {
                    if depth > 0 {
                        self.charge(t.len(), offset)?;
                    }
                    out.push_str(t)
                }
                Piece::Ref(name, o) => {
                    // Inner references are reported at the outer reference's position.
                    let at = if depth > 0 { offset } else { o };
                    out.push_str(&self.resolve(name, at, depth)?)
                }
            }
        }
        Ok(out)
    }

    fn resolve(&self, name: &str, offset: usize, depth: usize) -> R<String> {
        if let Some(t) = self.entities.get(name) {
            if depth >= self.opts.limits.max_entity_depth {
                return Err(self.err(
                    SkillErrorKind::Malformed,
                    offset,
                    format!(
                        "entity `&{name};` expands recursively or nests more than {} deep; expected a finite expansion (the entity nesting limit)",
                        self.opts.limits.max_entity_depth
                    ),
                ));
            }
            self.charge(self.opts.limits.reference_cost_bytes, offset)?;
            return self.expand(t, offset, depth + 1).map_err(|e| match e {
                SkillError::At {
                    kind,
                    location,
                    message,
                    // Named once, for the reference the location points at (the outermost).
                } if kind != SkillErrorKind::Limit && depth == 0 => SkillError::At {
                    kind,
                    location,
                    message: format!("in the expansion of `&{name};`: {message}"),
                },
                e => e,
            });
        }
        if let Some(t) = predefined(name) {
            return Ok(t);
        }
        if let Some(id) = joint_entity(name) {
            return Ok(id.to_string());
        }
        if name.starts_with('#') {
            return Err(self.err(
                SkillErrorKind::Malformed,
                offset,
                format!(
                    "character reference `&{name};`: expected `&#N;` or `&#xH;` naming a character XML allows (not NUL or another control character)"
                ),
            ));
        }
        Err(self.err(
            SkillErrorKind::UndeclaredEntity,
            offset,
            format!(
                "undeclared entity `&{name};`: expected an entity declared in the file's DTD \
                 (<!ENTITY {name} \"...\">) or a joint-name entity (head1-2, lleg1-7, rleg1-7, larm1-4, rarm1-4)"
            ),
        ))
    }

    /// A number written as literal text, `&e;` or `-&e;` (surrounding whitespace allowed).
    fn number(&self, raw: &str, offset: usize, what: &str) -> R<Value> {
        let lead = raw.len() - raw.trim_start().len();
        let t = raw.trim();
        let o = offset + lead;
        let ps = pieces(t, o).map_err(|(oo, m)| self.err(SkillErrorKind::Malformed, oo, m))?;
        let whole_ref = match ps.as_slice() {
            [Piece::Ref(n, ro)] => Some((*n, *ro, false)),
            [Piece::Text("-", _), Piece::Ref(n, ro)] => Some((*n, *ro, true)),
            _ => None,
        };
        if let Some((name, ro, negated)) = whole_ref
            && self.entities.contains_key(name)
        {
            let text = self.resolve(name, ro, 0)?;
            self.number_length(&text, o, what)?;
            let v: f64 = parse_f64(&text).ok_or_else(|| {
                self.err(
                    SkillErrorKind::NotANumber,
                    o,
                    format!(
                        "{what}: expected a number, found `{t}` (entity `{name}` expands to `{text}`){}",
                        not_finite(&text)
                    ),
                )
            })?;
            return Ok(Value::from_entity(
                if negated { -v } else { v },
                name,
                negated,
            ));
        }
        let text = self.expand(t, o, 0)?;
        self.number_length(&text, o, what)?;
        parse_f64(&text).map(Value::lit).ok_or_else(|| {
            self.err(
                SkillErrorKind::NotANumber,
                o,
                if text == t {
                    format!(
                        "{what}: expected a number, found `{t}`{}",
                        not_finite(&text)
                    )
                } else {
                    format!(
                        "{what}: expected a number, found `{t}` (expands to `{text}`){}",
                        not_finite(&text)
                    )
                },
            )
        })
    }

    /// Refuses a number (or joint id) longer than `max_number_chars` before parsing it.
    fn number_length(&self, text: &str, offset: usize, what: &str) -> R<()> {
        let max = self.opts.limits.max_number_chars;
        let n = text.trim().chars().count();
        if n > max {
            return Err(self.err(
                SkillErrorKind::Limit,
                offset,
                format!(
                    "{what}: a number of {n} characters; expected at most {max} (the number length limit)"
                ),
            ));
        }
        Ok(())
    }

    /// Refuses more than `max` children (slots, steps, ParamBehavior entries).
    fn count(&self, el: &Elem, what: &str, max: usize) -> R<()> {
        if let Some(c) = el.children.get(max) {
            return Err(self.err(
                SkillErrorKind::Limit,
                c.offset,
                format!(
                    "<{}> has more than {max} {what}; expected at most {max} (the {what} limit)",
                    el.name
                ),
            ));
        }
        Ok(())
    }

    /// A joint id: an integer or a joint-name entity; checked against the robot type.
    fn joint(&self, raw: &str, offset: usize) -> R<(usize, Option<String>)> {
        let lead = raw.len() - raw.trim_start().len();
        let t = raw.trim();
        let o = offset + lead;
        let ps = pieces(t, o).map_err(|(oo, m)| self.err(SkillErrorKind::Malformed, oo, m))?;
        // Remembered only for names the writer can write back as references (a character
        // reference `&#50;` is just the number).
        let entity = match ps.as_slice() {
            [Piece::Ref(n, _)] if self.entities.contains_key(*n) || joint_entity(n).is_some() => {
                Some(n.to_string())
            }
            _ => None,
        };
        let text = self.expand(t, o, 0)?;
        self.number_length(&text, o, "joint id")?;
        let id: usize = text.trim().parse().map_err(|_| {
            self.err(
                SkillErrorKind::NotANumber,
                o,
                format!(
                    "joint id: expected a non-negative integer or a joint-name entity, found `{t}`"
                ),
            )
        })?;
        let n = self.opts.joint_count();
        if id >= n {
            let robot = match self.opts.robot_type {
                Some(r) => format!("robot type {r}"),
                None => "any robot type".to_string(),
            };
            return Err(self.err(
                SkillErrorKind::BadJoint,
                o,
                format!(
                    "joint id {id}: {robot} has joints 0-{}; expected an id in that range",
                    n - 1
                ),
            ));
        }
        Ok((id, entity))
    }

    fn req<'e>(&self, el: &'e Elem, key: &str) -> R<&'e Attr> {
        el.attr(key).ok_or_else(|| {
            self.err(
                SkillErrorKind::Structure,
                el.offset,
                format!("<{}>: expected attribute `{key}`", el.name),
            )
        })
    }

    fn opt_number(&self, el: &Elem, key: &str) -> R<Option<Value>> {
        el.attr(key)
            .map(|a| {
                self.number(
                    &a.raw,
                    a.offset,
                    &format!("<{}> attribute `{key}`", el.name),
                )
            })
            .transpose()
    }

    fn text_attr(&self, a: &Attr) -> R<String> {
        self.expand(&a.raw, a.offset, 0)
    }

    fn expect_children(&self, el: &Elem, allowed: &[&str]) -> R<()> {
        for c in &el.children {
            if !allowed.contains(&c.name.as_str()) {
                let list: Vec<String> = allowed.iter().map(|a| format!("<{a}>")).collect();
                return Err(self.err(
                    SkillErrorKind::Structure,
                    c.offset,
                    format!(
                        "unexpected element <{}> in <{}>: expected {}",
                        c.name,
                        el.name,
                        list.join(" or ")
                    ),
                ));
            }
        }
        Ok(())
    }

    fn no_duplicate_joint(
        &self,
        seen: &mut Vec<usize>,
        id: usize,
        offset: usize,
        scope: &str,
    ) -> R<()> {
        if seen.contains(&id) {
            return Err(self.err(
                SkillErrorKind::Structure,
                offset,
                format!(
                    "joint {id} appears twice in this {scope}; expected each joint at most once"
                ),
            ));
        }
        seen.push(id);
        Ok(())
    }
}

/// Why a text Rust reads as a float is still refused.
fn not_finite(t: &str) -> &'static str {
    match t.trim().parse::<f64>() {
        Ok(v) if !v.is_finite() => ", which is not finite (NaN, infinity or beyond 1.8e308)",
        _ => "",
    }
}

fn parse_f64(t: &str) -> Option<f64> {
    let t = t.trim();
    // Rust accepts "inf"/"nan" spellings; a skill file's numbers must be finite.
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

fn stem(name: &str) -> String {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    base.strip_suffix(".xml")
        .or_else(|| base.strip_suffix(".XML"))
        .unwrap_or(base)
        .to_string()
}

pub(crate) fn parse_document(
    src: &str,
    file: &str,
    dir: Option<&Path>,
    opts: &LoadOptions,
    param_depth: usize,
) -> R<Behavior> {
    let doc = dom::parse(src, &opts.limits).map_err(|e| {
        let (line, column) = dom::line_col(src, e.offset);
        SkillError::At {
            kind: e.kind,
            location: Location {
                file: file.to_string(),
                line,
                column,
            },
            message: e.message,
        }
    })?;
    let mut entities = HashMap::new();
    let mut decls = Vec::new();
    for d in &doc.entities {
        // XML 1.0 4.2: when an entity is declared more than once, the first declaration binds.
        if entities.contains_key(&d.name) {
            continue;
        }
        entities.insert(d.name.clone(), d.text.clone());
        decls.push(EntityDecl {
            name: d.name.clone(),
            text: d.text.clone(),
        });
    }
    for (name, text) in &opts.entities {
        match decls.iter_mut().find(|d| &d.name == name) {
            Some(d) => {
                d.text = text.clone();
                entities.insert(name.clone(), text.clone());
            }
            None => {
                let declared: Vec<&str> = decls.iter().map(|d| d.name.as_str()).collect();
                return Err(SkillError::UnknownOverride {
                    file: file.to_string(),
                    name: name.clone(),
                    declared: if declared.is_empty() {
                        "none".into()
                    } else {
                        declared.join(", ")
                    },
                });
            }
        }
    }
    let cx = Ctx {
        src,
        file,
        dir,
        opts,
        entities,
        expanded: Cell::new(0),
        param_depth,
    };
    let mut b = behavior(&cx, &doc.root)?;
    if b.dialect == Dialect::Fcp2010 {
        b.entities = decls;
    }
    Ok(b)
}

fn behavior(cx: &Ctx<'_>, root: &Elem) -> R<Behavior> {
    if root.name != "behavior" {
        return Err(cx.err(
            SkillErrorKind::Structure,
            root.offset,
            format!("expected root element <behavior>, found <{}>", root.name),
        ));
    }
    if root.attr("robot").is_some() {
        return behavior_t1(cx, root);
    }
    let Some(ty) = root.attr("type") else {
        return behavior_2023(cx, root);
    };
    let ty_text = cx.text_attr(ty)?;
    let name = match root.attr("name") {
        Some(a) => cx.text_attr(a)?,
        None => stem(cx.file),
    };
    let param_index = match (root.attr("index_a"), root.attr("index_b")) {
        (None, None) => None,
        (Some(a), Some(b)) => Some([
            cx.number(&a.raw, a.offset, "<behavior> attribute `index_a`")?
                .value,
            cx.number(&b.raw, b.offset, "<behavior> attribute `index_b`")?
                .value,
        ]),
        _ => {
            return Err(cx.err(
                SkillErrorKind::Structure,
                root.offset,
                "<behavior>: expected both index_a and index_b (a ParamBehavior entry's two index values) or neither",
            ));
        }
    };
    let kind = match ty_text.trim() {
        "SlotBehavior" => BehaviorKind::Slot(slots(cx, root, false, Interpolation::Sine)?),
        "ExpediteSlotBehavior" => BehaviorKind::Slot(slots(cx, root, true, Interpolation::Sine)?),
        "StepBehavior" => BehaviorKind::Step(steps(cx, root)?),
        "CPGBehavior" => BehaviorKind::Cpg(cpg(cx, root)?),
        "ParamBehavior" => BehaviorKind::Param(param(cx, root)?),
        "WalkEngineBehavior" => BehaviorKind::Walk(walk(cx, root)?),
        other => {
            return Err(cx.err(
                SkillErrorKind::UnknownType,
                ty.offset,
                format!(
                    "unknown behaviour type `{other}`: expected StepBehavior, SlotBehavior, \
                     ExpediteSlotBehavior, CPGBehavior, ParamBehavior or WalkEngineBehavior"
                ),
            ));
        }
    };
    Ok(Behavior {
        name,
        dialect: Dialect::Fcp2010,
        kind,
        entities: Vec::new(),
        description: None,
        auto_head: None,
        param_index,
    })
}

fn slot_moves(cx: &Ctx<'_>, s: &Elem, with_gains: bool) -> R<Vec<SlotMove>> {
    cx.expect_children(s, &["move"])?;
    let mut seen = Vec::new();
    let mut moves = Vec::new();
    for m in &s.children {
        let id = cx.req(m, "id")?;
        let (joint, joint_entity) = cx.joint(&id.raw, id.offset)?;
        cx.no_duplicate_joint(&mut seen, joint, id.offset, "slot")?;
        let a = cx.req(m, "angle")?;
        let angle_deg = cx.number(&a.raw, a.offset, "<move> attribute `angle`")?;
        let g = |k: &str| {
            if with_gains {
                cx.opt_number(m, k)
            } else {
                Ok(None)
            }
        };
        moves.push(SlotMove {
            joint,
            joint_entity,
            angle_deg,
            kp: g("kp")?,
            ki: g("ki")?,
            kd: g("kd")?,
            phase_i_rad: g("phase_i")?,
            phase_f_rad: g("phase_f")?,
        });
    }
    Ok(moves)
}

fn slots(
    cx: &Ctx<'_>,
    root: &Elem,
    expedite: bool,
    interpolation: Interpolation,
) -> R<SlotBehavior> {
    cx.expect_children(root, &["slot"])?;
    cx.count(root, "slots", cx.opts.limits.max_slots)?;
    let mut out = Vec::new();
    for s in &root.children {
        let d = cx.req(s, "delta")?;
        let delta_s = cx.number(&d.raw, d.offset, "<slot> attribute `delta`")?;
        let name = s.attr("name").map(|a| cx.text_attr(a)).transpose()?;
        out.push(Slot {
            name,
            delta_s,
            moves: slot_moves(cx, s, true)?,
        });
    }
    Ok(SlotBehavior {
        slots: out,
        expedite,
        interpolation,
    })
}

fn steps(cx: &Ctx<'_>, root: &Elem) -> R<StepBehavior> {
    cx.expect_children(root, &["step"])?;
    cx.count(root, "steps", cx.opts.limits.max_steps)?;
    let mut out = Vec::new();
    for s in &root.children {
        let w = cx.req(s, "wait")?;
        let wait_s = cx.number(&w.raw, w.offset, "<step> attribute `wait`")?;
        let controller = match s.attr("controller") {
            None => StepController::Normal,
            Some(a) => match cx.text_attr(a)?.trim() {
                "normal" => StepController::Normal,
                "fast" => StepController::Fast,
                other => {
                    return Err(cx.err(
                        SkillErrorKind::Structure,
                        a.offset,
                        format!("<step> attribute `controller`: expected `normal` or `fast`, found `{other}`"),
                    ));
                }
            },
        };
        cx.expect_children(s, &["move"])?;
        let mut seen = Vec::new();
        let mut moves = Vec::new();
        for m in &s.children {
            let id = cx.req(m, "id")?;
            let (joint, joint_entity) = cx.joint(&id.raw, id.offset)?;
            cx.no_duplicate_joint(&mut seen, joint, id.offset, "step")?;
            let a = cx.req(m, "angle")?;
            moves.push(StepMove {
                joint,
                joint_entity,
                angle_deg: cx.number(&a.raw, a.offset, "<move> attribute `angle`")?,
                speed_deg_s: cx.opt_number(m, "speed")?,
            });
        }
        out.push(Step {
            wait_s,
            controller,
            power: cx.opt_number(s, "power")?,
            add_power: cx.opt_number(s, "addPower")?,
            moves,
        });
    }
    Ok(StepBehavior { steps: out })
}

fn single<'e>(cx: &Ctx<'_>, root: &'e Elem, name: &str) -> R<&'e Elem> {
    let mut found = root.children.iter().filter(|c| c.name == name);
    let first = found.next().ok_or_else(|| {
        cx.err(
            SkillErrorKind::Structure,
            root.offset,
            format!("CPGBehavior: expected a <{name}> element"),
        )
    })?;
    if let Some(second) = found.next() {
        return Err(cx.err(
            SkillErrorKind::Structure,
            second.offset,
            format!("CPGBehavior: expected one <{name}> element, found another"),
        ));
    }
    Ok(first)
}

/// The element's text (it must have no child elements) with comments and CDATA markers
/// blanked to spaces, so byte offsets into it stay offsets into the source.
fn text_only(cx: &Ctx<'_>, el: &Elem) -> R<(String, usize)> {
    if let Some(c) = el.children.first() {
        return Err(cx.err(
            SkillErrorKind::Structure,
            c.offset,
            format!(
                "unexpected element <{}> in <{}>: expected text only",
                c.name, el.name
            ),
        ));
    }
    let (start, end) = el.content;
    let mut bytes = cx.src.as_bytes()[start..end].to_vec();
    let mut i = 0;
    while let Some(k) = find(&bytes[i..], b"<!--") {
        let open = i + k;
        let close = find(&bytes[open + 4..], b"-->").map_or(bytes.len(), |c| open + 4 + c + 3);
        bytes[open..close].fill(b' ');
        i = close;
    }
    // CDATA: keep the content, blank the markers.
    let mut i = 0;
    while let Some(k) = find(&bytes[i..], b"<![CDATA[") {
        let open = i + k;
        bytes[open..open + 9].fill(b' ');
        if let Some(c) = find(&bytes[open + 9..], b"]]>") {
            bytes[open + 9 + c..open + 12 + c].fill(b' ');
            i = open + 12 + c;
        } else {
            break;
        }
    }
    // Only whole runs of characters were replaced, with ASCII: still UTF-8.
    let text = String::from_utf8(bytes).map_err(|_| {
        cx.err(
            SkillErrorKind::Malformed,
            start,
            format!("<{}>: expected UTF-8 text", el.name),
        )
    })?;
    Ok((text, start))
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn cpg(cx: &Ctx<'_>, root: &Elem) -> R<CpgBehavior> {
    cx.expect_children(root, &["patterns", "delta"])?;
    let pe = single(cx, root, "patterns")?;
    let de = single(cx, root, "delta")?;
    let (dtext, ds) = text_only(cx, de)?;
    let period_s = cx.number(&dtext, ds, "<delta> (the common period, s)")?;
    let (ptext, ps) = text_only(cx, pe)?;
    let patterns = pattern_lines(cx, &ptext, ps)?;
    Ok(CpgBehavior { patterns, period_s })
}

/// A token of pattern text: a field (adjacent literal text and references), `:` or `;`.
#[derive(Debug)]
enum Tok {
    Field(usize, usize),
    Colon(usize),
    Semi(usize),
}

fn pattern_tokens(cx: &Ctx<'_>, text: &str, base: usize) -> R<Vec<Tok>> {
    let mut toks = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    let mut field_start: Option<usize> = None;
    let close = |toks: &mut Vec<Tok>, fs: &mut Option<usize>, end: usize| {
        if let Some(s) = fs.take() {
            toks.push(Tok::Field(s, end));
        }
    };
    while i < b.len() {
        let c = b[i] as char;
        if c == '&' {
            let end = text[i..].find(';').map(|e| i + e).ok_or_else(|| {
                cx.err(
                    SkillErrorKind::Malformed,
                    base + i,
                    "expected an entity reference `&name;` after `&`",
                )
            })?;
            field_start.get_or_insert(i);
            i = end + 1;
        } else if c == ':' || c == ';' {
            close(&mut toks, &mut field_start, i);
            toks.push(if c == ':' {
                Tok::Colon(i)
            } else {
                Tok::Semi(i)
            });
            i += 1;
        } else if c.is_ascii_whitespace() {
            close(&mut toks, &mut field_start, i);
            i += 1;
        } else {
            field_start.get_or_insert(i);
            i += c.len_utf8().max(1);
            while i < b.len() && !text.is_char_boundary(i) {
                i += 1;
            }
        }
    }
    close(&mut toks, &mut field_start, b.len());
    Ok(toks)
}

fn pattern_lines(cx: &Ctx<'_>, text: &str, base: usize) -> R<Vec<Pattern>> {
    let toks = pattern_tokens(cx, text, base)?;
    let mut out = Vec::new();
    let mut seen = Vec::new();
    let mut line: Vec<&Tok> = Vec::new();
    let expected = "expected a pattern line `id: amplitude period phase offset;`";
    for t in &toks {
        if let Tok::Semi(semi) = t {
            let start = match line.first() {
                Some(Tok::Field(s, _)) | Some(Tok::Colon(s)) => *s,
                _ => *semi,
            };
            let (id_tok, rest) = match line.as_slice() {
                [Tok::Field(s, e), Tok::Colon(_), rest @ ..] => ((*s, *e), rest),
                _ => {
                    return Err(cx.err(
                        SkillErrorKind::PatternFields,
                        base + start,
                        format!("{expected}: found no `id:` at the start"),
                    ));
                }
            };
            let fields: Vec<(usize, usize)> = rest
                .iter()
                .map(|t| match t {
                    Tok::Field(s, e) => Ok((*s, *e)),
                    Tok::Colon(c) => Err(cx.err(
                        SkillErrorKind::PatternFields,
                        base + c,
                        format!("{expected}: found a second `:`"),
                    )),
                    Tok::Semi(_) => unreachable!(),
                })
                .collect::<R<_>>()?;
            if fields.len() != 4 {
                return Err(cx.err(
                    SkillErrorKind::PatternFields,
                    base + start,
                    format!(
                        "{expected}: found {} fields after the id instead of 4",
                        fields.len()
                    ),
                ));
            }
            let (joint, joint_entity) = cx.joint(&text[id_tok.0..id_tok.1], base + id_tok.0)?;
            cx.no_duplicate_joint(&mut seen, joint, base + id_tok.0, "<patterns>")?;
            let f = |k: usize, what: &str| {
                let (s, e) = fields[k];
                cx.number(
                    &text[s..e],
                    base + s,
                    &format!("pattern of joint {joint}: {what}"),
                )
            };
            out.push(Pattern {
                joint,
                joint_entity,
                amplitude_deg: f(0, "amplitude")?,
                period_s: f(1, "period")?,
                phase_rad: f(2, "phase")?,
                offset_deg: f(3, "offset")?,
            });
            line.clear();
        } else {
            line.push(t);
        }
    }
    if let Some(first) = line.first() {
        let s = match first {
            Tok::Field(s, _) | Tok::Colon(s) | Tok::Semi(s) => *s,
        };
        return Err(cx.err(
            SkillErrorKind::PatternFields,
            base + s,
            format!("{expected}: the last line has no closing `;`"),
        ));
    }
    Ok(out)
}

/// `<param name="stride_m" value="0.1" />` per walk-engine parameter, each at most once, in
/// any order; a parameter left out takes its default (`WalkParam::info`).
fn walk(cx: &Ctx<'_>, root: &Elem) -> R<crate::walk::WalkBehavior> {
    use crate::walk::{WalkBehavior, WalkParam};
    cx.expect_children(root, &["param"])?;
    let mut w = WalkBehavior::defaults();
    let mut seen: Vec<WalkParam> = Vec::new();
    for c in &root.children {
        let n = cx.req(c, "name")?;
        let name = cx.text_attr(n)?;
        let Some(k) = WalkParam::from_name(name.trim()) else {
            return Err(cx.err(
                SkillErrorKind::Structure,
                n.offset,
                format!(
                    "unknown walk-engine parameter `{}`: expected one of {}",
                    name.trim(),
                    WalkParam::list()
                ),
            ));
        };
        if seen.contains(&k) {
            return Err(cx.err(
                SkillErrorKind::Structure,
                n.offset,
                format!(
                    "walk-engine parameter `{}` appears twice; expected each at most once",
                    k.info().name
                ),
            ));
        }
        seen.push(k);
        let v = cx.req(c, "value")?;
        w.params[k.index()] = cx.number(
            &v.raw,
            v.offset,
            &format!("<param name=\"{}\"> attribute `value`", k.info().name),
        )?;
    }
    Ok(w)
}

fn param(cx: &Ctx<'_>, root: &Elem) -> R<ParamBehavior> {
    cx.expect_children(root, &["behavior"])?;
    if let Some(d) = root.attr("directory") {
        if !cx.opts.param_directories {
            return Err(cx.err(
                SkillErrorKind::Structure,
                d.offset,
                "ParamBehavior `directory`: not followed here (LoadOptions::param_directories is off, as for XML from the network); expected inline <behavior> entries",
            ));
        }
        if !root.children.is_empty() {
            return Err(cx.err(
                SkillErrorKind::Structure,
                root.children[0].offset,
                "ParamBehavior: expected either a `directory` attribute or inline <behavior> entries, not both",
            ));
        }
        let rel = cx.text_attr(d)?;
        let dir = match cx.dir {
            Some(base) => base.join(&rel),
            None => PathBuf::from(&rel),
        };
        let b = load_param_dir(
            &dir,
            cx.opts,
            &dir.display().to_string(),
            cx.param_depth + 1,
        )?;
        return match b.kind {
            BehaviorKind::Param(p) => Ok(p),
            _ => unreachable!(),
        };
    }
    cx.count(root, "entries", cx.opts.limits.max_param_entries)?;
    let mut entries = Vec::new();
    for c in &root.children {
        let b = behavior(cx, c)?;
        if b.param_index.is_none() {
            return Err(cx.err(
                SkillErrorKind::Structure,
                c.offset,
                "a ParamBehavior entry: expected attributes index_a and index_b (its two table index values)",
            ));
        }
        entries.push(b);
    }
    Ok(ParamBehavior { entries })
}

fn behavior_2023(cx: &Ctx<'_>, root: &Elem) -> R<Behavior> {
    let description = root
        .attr("description")
        .map(|a| cx.text_attr(a))
        .transpose()?;
    let auto_head = match root.attr("auto_head") {
        None => None,
        Some(a) => match cx.text_attr(a)?.trim() {
            "1" => Some(true),
            "0" => Some(false),
            other => {
                return Err(cx.err(
                    SkillErrorKind::Structure,
                    a.offset,
                    format!("<behavior> attribute `auto_head`: expected 0 or 1, found `{other}`"),
                ));
            }
        },
    };
    if root.children.is_empty() {
        return Err(cx.err(
            SkillErrorKind::Structure,
            root.offset,
            "<behavior> without `type` (2023 dialect): expected at least one <slot>; \
             a 2010 file needs type=\"SlotBehavior\" (or another behaviour type)",
        ));
    }
    cx.expect_children(root, &["slot"])?;
    cx.count(root, "slots", cx.opts.limits.max_slots)?;
    let mut out = Vec::new();
    for s in &root.children {
        let d = cx.req(s, "delta")?;
        let delta_s = Value::lit(
            cx.number(&d.raw, d.offset, "<slot> attribute `delta`")?
                .value,
        );
        let mut moves = slot_moves(cx, s, false)?;
        for m in &mut moves {
            // The 2023 dialect has no DTD; a stray declared entity is expanded and forgotten
            // (the 2023 writer writes plain numbers).
            m.angle_deg.entity = None;
            m.joint_entity = None;
            if FLIPPED_2023.contains(&m.joint) {
                m.angle_deg.value = -m.angle_deg.value;
            }
        }
        out.push(Slot {
            name: None,
            delta_s,
            moves,
        });
    }
    Ok(Behavior {
        name: stem(cx.file),
        dialect: Dialect::Fcp2023,
        kind: BehaviorKind::Slot(SlotBehavior {
            slots: out,
            expedite: false,
            interpolation: Interpolation::Linear,
        }),
        entities: Vec::new(),
        description,
        auto_head,
        param_index: None,
    })
}

/// Refuses attributes outside `allowed` (a typo such as `kP` must not be ignored silently).
fn only_attrs(cx: &Ctx<'_>, el: &Elem, allowed: &[&str]) -> R<()> {
    if let Some(a) = el.attrs.iter().find(|a| !allowed.contains(&a.key.as_str())) {
        return Err(cx.err(
            SkillErrorKind::Structure,
            a.offset,
            format!(
                "unexpected attribute `{}` on <{}> (T1 dialect): expected {}",
                a.key,
                el.name,
                allowed.join(", ")
            ),
        ));
    }
    Ok(())
}

/// A PD gain attribute: a number >= 0, or None when absent.
fn gain(cx: &Ctx<'_>, el: &Elem, key: &str) -> R<Option<Value>> {
    let v = cx.opt_number(el, key)?;
    if let (Some(v), Some(a)) = (&v, el.attr(key))
        && v.value < 0.0
    {
        return Err(cx.err(
            SkillErrorKind::NotANumber,
            a.offset,
            format!(
                "<{}> attribute `{key}`: expected a gain >= 0, found {}",
                el.name, v.value
            ),
        ));
    }
    Ok(v.map(|v| Value::lit(v.value)))
}

/// The T1 dialect (docs/skills.md): `<behavior robot="T1" name=..>` with linear slots whose
/// moves name the T1's joints; `kp`/`kd` on a slot are the default of its moves.
fn behavior_t1(cx: &Ctx<'_>, root: &Elem) -> R<Behavior> {
    use crate::t1::{t1_joint_index, t1_joint_list};
    only_attrs(cx, root, &["robot", "name", "type", "description"])?;
    let robot = root.attr("robot").expect("dispatched on it");
    if cx.text_attr(robot)?.trim() != "T1" {
        return Err(cx.err(
            SkillErrorKind::Structure,
            robot.offset,
            format!(
                "<behavior> attribute `robot`: expected robot=\"T1\" (the only robot with its own dialect), found `{}`",
                robot.raw
            ),
        ));
    }
    if let Some(ty) = root.attr("type")
        && cx.text_attr(ty)?.trim() != "SlotBehavior"
    {
        return Err(cx.err(
            SkillErrorKind::UnknownType,
            ty.offset,
            format!(
                "T1 behaviour type `{}`: expected SlotBehavior (or no `type`): T1 behaviours are slots",
                ty.raw
            ),
        ));
    }
    let name = match root.attr("name") {
        Some(a) => cx.text_attr(a)?,
        None => stem(cx.file),
    };
    let description = root
        .attr("description")
        .map(|a| cx.text_attr(a))
        .transpose()?;
    cx.expect_children(root, &["slot"])?;
    cx.count(root, "slots", cx.opts.limits.max_slots)?;
    let mut slots = Vec::new();
    for s in &root.children {
        only_attrs(cx, s, &["name", "delta", "kp", "kd"])?;
        let d = cx.req(s, "delta")?;
        let delta_s = Value::lit(
            cx.number(&d.raw, d.offset, "<slot> attribute `delta`")?
                .value,
        );
        let name = s.attr("name").map(|a| cx.text_attr(a)).transpose()?;
        let (slot_kp, slot_kd) = (gain(cx, s, "kp")?, gain(cx, s, "kd")?);
        cx.expect_children(s, &["move"])?;
        let mut seen = Vec::new();
        let mut moves = Vec::new();
        for m in &s.children {
            only_attrs(cx, m, &["joint", "angle", "kp", "kd"])?;
            let ja = cx.req(m, "joint")?;
            let jname = cx.text_attr(ja)?;
            let joint = t1_joint_index(jname.trim()).ok_or_else(|| {
                cx.err(
                    SkillErrorKind::BadJoint,
                    ja.offset,
                    format!(
                        "unknown T1 joint `{}`: expected one of {}",
                        jname.trim(),
                        t1_joint_list()
                    ),
                )
            })?;
            if seen.contains(&joint) {
                return Err(cx.err(
                    SkillErrorKind::Structure,
                    ja.offset,
                    format!(
                        "joint `{}` appears twice in this slot; expected each joint at most once",
                        jname.trim()
                    ),
                ));
            }
            seen.push(joint);
            let a = cx.req(m, "angle")?;
            let angle_deg = Value::lit(
                cx.number(&a.raw, a.offset, "<move> attribute `angle`")?
                    .value,
            );
            moves.push(SlotMove {
                joint,
                joint_entity: None,
                angle_deg,
                kp: gain(cx, m, "kp")?.or_else(|| slot_kp.clone()),
                ki: None,
                kd: gain(cx, m, "kd")?.or_else(|| slot_kd.clone()),
                phase_i_rad: None,
                phase_f_rad: None,
            });
        }
        slots.push(Slot {
            name,
            delta_s,
            moves,
        });
    }
    Ok(Behavior {
        name,
        dialect: Dialect::T1,
        kind: BehaviorKind::Slot(SlotBehavior {
            slots,
            expedite: false,
            interpolation: Interpolation::Linear,
        }),
        entities: Vec::new(),
        description,
        auto_head: None,
        param_index: None,
    })
}
