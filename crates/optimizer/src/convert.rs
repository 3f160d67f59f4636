//! The thesis's configuration syntax (appendix C.2: `parameter = value;`, `/* */` comments,
//! `"strings"`, numbers, `[a, b]` lists) turned into this project's TOML form.

use std::collections::BTreeMap;
use std::fmt::Write;

/// An error in a thesis-style file: 1-based line and column (in characters) and what was
/// wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {message}")]
pub struct ConvertError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

// Sanity caps: the thesis's files are about 1 KiB with 30 statements.
/// Size of a thesis-style file, bytes.
pub const MAX_CONF_BYTES: usize = 1 << 20;
/// Statements in one file.
pub const MAX_STATEMENTS: usize = 10_000;
/// Items of one `[a, b]` list.
pub const MAX_LIST_ITEMS: usize = 10_000;
/// Characters of one number.
pub const MAX_NUMBER_CHARS: usize = 64;
/// The largest N of `slotN`, `symN`, `stepN`, `jointN`.
pub const MAX_UNIT_NUMBER: u64 = 9_999;

/// Thesis objective names -> ours.
pub const OBJECTIVE_NAMES: [(&str, &str); 6] = [
    ("getUpBack", "get_up"),
    ("getUpFront", "get_up"),
    ("sideLeft", "side_walk"),
    ("sideRight", "side_walk"),
    ("objectiveRotateLeft40", "rotate_around"),
    ("objectiveRotateRight40", "rotate_around"),
];

/// Thesis keys -> TOML keys (top level).
pub const KEY_NAMES: [(&str, &str); 34] = [
    ("behavior", "behavior"),
    ("type", "type"),
    ("objective", "objective"),
    ("script", "script"),
    ("algorithm", "algorithm"),
    ("numExp", "num_exp"),
    ("nMax", "n_max"),
    ("numThread", "num_thread"),
    ("minChange", "min_change"),
    ("maxChange", "max_change"),
    ("minChangeDelta", "min_change_delta"),
    ("maxChangeDelta", "max_change_delta"),
    ("serverRestartTime", "server_restart_time"),
    ("acceleration", "acceleration"),
    ("temperature", "temperature"),
    ("cool", "cool"),
    ("restart", "restart"),
    ("saRestart", "restart"),
    ("listsize", "listsize"),
    ("nElite", "n_elite"),
    ("popSize", "pop_size"),
    ("pMutate", "p_mutate"),
    ("pCrossover", "p_crossover"),
    ("ChangeMultiplier", "change_multiplier"),
    ("changeMultiplier", "change_multiplier"),
    ("slots", "slots"),
    ("steps", "steps"),
    ("joints", "joints"),
    ("sym", "sym"),
    ("seed", "seed"),
    ("sigma0", "sigma0"),
    ("popsize", "popsize"),
    ("restarts", "restarts"),
    ("swarmSize", "swarm_size"),
];

enum Value {
    Str(String),
    Int(i64),
    Float(f64),
    List(Vec<i64>),
}

impl Value {
    fn toml(&self) -> String {
        match self {
            Value::Str(s) => toml::Value::String(s.clone()).to_string(),
            Value::Int(i) => i.to_string(),
            // `{:?}` keeps a decimal point ("5.0"), as TOML floats need.
            Value::Float(f) => format!("{f:?}"),
            Value::List(l) => format!(
                "[{}]",
                l.iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

/// Where a value starts: (line, column) of its first non-blank character.
type Pos = (usize, usize);

fn parse_value(text: &str, at: Pos) -> Result<Value, ConvertError> {
    let t = text.trim();
    let lead = &text[..text.len() - text.trim_start().len()];
    let at = advance(at, lead);
    let err = |m: String| error(at, m);
    if let Some(rest) = t.strip_prefix('"') {
        let inner = rest
            .strip_suffix('"')
            .ok_or_else(|| err(format!("unterminated string {t}")))?;
        return Ok(Value::Str(inner.to_string()));
    }
    if let Some(rest) = t.strip_prefix('[') {
        let inner = rest
            .strip_suffix(']')
            .ok_or_else(|| err(format!("list without `]`: {t}")))?;
        let mut out = Vec::new();
        for item in inner.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            if out.len() == MAX_LIST_ITEMS {
                return Err(err(format!(
                    "a list of more than {MAX_LIST_ITEMS} items; expected at most {MAX_LIST_ITEMS} (the list limit)"
                )));
            }
            out.push(integer(item).map_err(|why| err(format!("list item {why}")))?);
        }
        return Ok(Value::List(out));
    }
    if t.chars().count() > MAX_NUMBER_CHARS {
        return Err(err(format!(
            "a value of {} characters that is not a string; expected a number of at most {MAX_NUMBER_CHARS} characters (the number length limit)",
            t.chars().count()
        )));
    }
    if t.contains(['.', 'e', 'E']) {
        return match t.parse::<f64>() {
            Ok(f) if f.is_finite() => Ok(Value::Float(f)),
            Ok(_) => Err(err(format!(
                "{t:?} is not a finite number (NaN, infinity or beyond 1.8e308)"
            ))),
            Err(_) => Err(err(format!("{t:?} is not a number"))),
        };
    }
    if is_integer_text(t) {
        return integer(t).map(Value::Int).map_err(err);
    }
    Err(err(format!(
        "{t:?} is not a string (\"...\"), a number or a [list]"
    )))
}

/// Digits with an optional sign.
fn is_integer_text(t: &str) -> bool {
    let digits = t.strip_prefix(['-', '+']).unwrap_or(t);
    !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit())
}

/// An i64, with the reason when it is not one.
fn integer(t: &str) -> Result<i64, String> {
    if t.chars().count() > MAX_NUMBER_CHARS {
        return Err(format!(
            "of {} characters: expected an integer of at most {MAX_NUMBER_CHARS} characters (the number length limit)",
            t.chars().count()
        ));
    }
    t.parse::<i64>().map_err(|_| {
        if is_integer_text(t) {
            format!(
                "{t:?} is out of range: expected an integer in {}..={}",
                i64::MIN,
                i64::MAX
            )
        } else {
            format!("{t:?} is not an integer")
        }
    })
}

/// The position after `text`, starting at `at`.
fn advance(mut at: Pos, text: &str) -> Pos {
    for c in text.chars() {
        if c == '\n' {
            at = (at.0 + 1, 1);
        } else {
            at.1 += 1;
        }
    }
    at
}

struct Stmt {
    line: usize,
    column: usize,
    key: String,
    value: Value,
    /// Comments written before the statement (since the previous one).
    comments: Vec<String>,
    /// A comment on the same line after the `;`.
    trailing: Option<String>,
}

fn error(at: Pos, message: impl Into<String>) -> ConvertError {
    ConvertError {
        line: at.0,
        column: at.1,
        message: message.into(),
    }
}

fn statements(text: &str) -> Result<Vec<Stmt>, ConvertError> {
    if text.len() > MAX_CONF_BYTES {
        let mut o = MAX_CONF_BYTES;
        while !text.is_char_boundary(o) {
            o -= 1;
        }
        return Err(error(
            advance((1, 1), &text[..o]),
            format!(
                "the file is {} bytes; expected at most {MAX_CONF_BYTES} (the size limit), exceeded here",
                text.len()
            ),
        ));
    }
    // Control characters (but tab and line ends) belong in no config, and TOML refuses them
    // even in comments, which the conversion keeps.
    if let Some(i) = text.find(|c: char| c.is_control() && !matches!(c, '\t' | '\n' | '\r')) {
        let c = text[i..].chars().next().unwrap_or('\0');
        return Err(error(
            advance((1, 1), &text[..i]),
            format!(
                "control character U+{:04X}: expected text without control characters (tab and line ends aside)",
                c as u32
            ),
        ));
    }
    let mut out: Vec<Stmt> = Vec::new();
    let mut pending_comments: Vec<String> = Vec::new();
    let mut current = String::new();
    // Where the current statement's first non-blank character is.
    let mut current_at: Pos = (1, 1);
    let mut at: Pos = (1, 1);
    let mut last_stmt_line = 0usize;
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let mut in_string = false;
    let step = |at: &mut Pos, c: char| {
        if c == '\n' {
            *at = (at.0 + 1, 1);
        } else {
            at.1 += 1;
        }
    };
    while i < chars.len() {
        let c = chars[i];
        if !in_string && c == '/' && chars.get(i + 1) == Some(&'*') {
            let start = at;
            let mut j = i + 2;
            at.1 += 2;
            let mut body = String::new();
            while j < chars.len() && !(chars[j] == '*' && chars.get(j + 1) == Some(&'/')) {
                step(&mut at, chars[j]);
                body.push(chars[j]);
                j += 1;
            }
            if j >= chars.len() {
                return Err(error(start, "comment `/*` is never closed with `*/`"));
            }
            at.1 += 2;
            // A comment inside a statement stands for blanks of its own shape in the
            // statement's text, so positions found in that text (`advance` over it) stay the
            // file's: with the comment dropped, an error after it pointed past its line's end.
            if !current.trim().is_empty() {
                current.push_str("  ");
                current.extend(body.chars().map(|b| if b == '\n' { '\n' } else { ' ' }));
                current.push_str("  ");
            }
            i = j + 2;
            let body = body.trim().to_string();
            match out.last_mut() {
                Some(last) if current.trim().is_empty() && start.0 == last_stmt_line => {
                    last.trailing = Some(body)
                }
                _ => pending_comments.push(body),
            }
            continue;
        }
        if c == '"' {
            in_string = !in_string;
        }
        if c == ';' && !in_string {
            let stmt = current.trim();
            if stmt.is_empty() {
                return Err(error(at, "empty statement (a `;` with nothing before it)"));
            }
            if out.len() == MAX_STATEMENTS {
                return Err(error(
                    current_at,
                    format!(
                        "more than {MAX_STATEMENTS} statements; expected at most {MAX_STATEMENTS} (the statement limit)"
                    ),
                ));
            }
            let (key, value) = stmt.split_once('=').ok_or_else(|| {
                error(
                    current_at,
                    format!("expected `parameter = value;`, found {stmt:?}"),
                )
            })?;
            let value_at = advance(current_at, &stmt[..key.len() + 1]);
            let key = key.trim();
            if key.is_empty() || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(error(
                    current_at,
                    format!("{key:?} is not a parameter name"),
                ));
            }
            out.push(Stmt {
                line: current_at.0,
                column: current_at.1,
                key: key.to_string(),
                value: parse_value(value, value_at)?,
                comments: std::mem::take(&mut pending_comments),
                trailing: None,
            });
            last_stmt_line = at.0;
            current.clear();
            step(&mut at, c);
            i += 1;
            continue;
        }
        if current.trim().is_empty() && !c.is_whitespace() {
            current_at = at;
            current.clear();
        }
        step(&mut at, c);
        current.push(c);
        i += 1;
    }
    if !current.trim().is_empty() {
        return Err(error(
            current_at,
            format!("missing `;` after {:?}", current.trim()),
        ));
    }
    Ok(out)
}

fn push_comments(out: &mut String, comments: &[String]) {
    for c in comments {
        for l in c.lines() {
            // A lone carriage return is no line end to TOML.
            let l = l.replace('\r', " ");
            let l = l.trim();
            if l.is_empty() {
                out.push_str("#\n");
            } else {
                let _ = writeln!(out, "# {l}");
            }
        }
    }
}

/// Converts a thesis-style config into TOML (see [`crate::config`] for the layout).
pub fn convert_config(text: &str) -> Result<String, ConvertError> {
    let stmts = statements(text)?;
    let mut top = String::new();
    // (table, number) -> lines
    let mut tables: BTreeMap<(&'static str, u64), String> = BTreeMap::new();
    let mut seen: BTreeMap<String, (usize, String)> = BTreeMap::new();
    for s in &stmts {
        let at = (s.line, s.column);
        let numbered = ["slot", "sym", "step", "joint"].iter().find_map(|p| {
            s.key
                .strip_prefix(p)
                .filter(|r| !r.is_empty() && r.chars().all(|c| c.is_ascii_digit()))
                .map(|r| (*p, r))
        });
        let numbered = match numbered {
            Some((p, r)) => match r.parse::<u64>() {
                Ok(n) if n <= MAX_UNIT_NUMBER => Some((p, n)),
                _ => {
                    return Err(error(
                        at,
                        format!(
                            "`{}`: {p} number {r} is too large; expected at most {MAX_UNIT_NUMBER}",
                            s.key
                        ),
                    ));
                }
            },
            None => None,
        };
        // Set twice, also when spelled twice: `joint09` is `joint9` (leading zeros name the
        // same table; found by the fuzz target, the TOML then had `params` twice).
        let canonical = numbered.map_or_else(|| s.key.clone(), |(p, n)| format!("{p}{n}"));
        if let Some((first_line, first_key)) = seen.insert(canonical, (s.line, s.key.clone())) {
            let spelled = if first_key == s.key {
                String::new()
            } else {
                format!(" as `{first_key}`")
            };
            return Err(error(
                at,
                format!(
                    "`{}` is set twice (first on line {first_line}{spelled})",
                    s.key
                ),
            ));
        }
        let mut line = String::new();
        push_comments(&mut line, &s.comments);
        let trailing = s
            .trailing
            .as_ref()
            .map(|t| format!(" # {}", t.replace(['\n', '\r'], " ")))
            .unwrap_or_default();
        if let Some((prefix, n)) = numbered {
            if !matches!(s.value, Value::List(_)) {
                return Err(error(at, format!("`{}` must be a list like [1, 2]", s.key)));
            }
            let (table, key) = match prefix {
                "slot" => ("slot", "joints"),
                "sym" => ("slot", "sym"),
                "step" => ("step", "joints"),
                _ => ("joint", "params"),
            };
            let _ = writeln!(line, "{key} = {}{trailing}", s.value.toml());
            tables.entry((table, n)).or_default().push_str(&line);
            continue;
        }
        let key = KEY_NAMES
            .iter()
            .find(|(t, _)| *t == s.key)
            .map(|(_, k)| *k)
            .ok_or_else(|| {
                error(
                    at,
                    format!(
                        "unknown parameter `{}` (appendix C names: {})",
                        s.key,
                        KEY_NAMES.map(|k| k.0).join(", ")
                    ),
                )
            })?;
        let converted = match (&s.value, key) {
            (Value::Str(name), "objective") => {
                let ours = OBJECTIVE_NAMES
                    .iter()
                    .find(|(t, _)| t == name)
                    .map(|(_, o)| *o)
                    .unwrap_or(name.as_str());
                Some(Value::Str(ours.to_string()))
            }
            // Where we take floats, a thesis integer must become a TOML float.
            (
                Value::Int(i),
                "min_change" | "max_change" | "min_change_delta" | "max_change_delta"
                | "temperature" | "cool" | "p_mutate" | "p_crossover" | "change_multiplier"
                | "sigma0",
            ) => Some(Value::Float(*i as f64)),
            _ => None,
        };
        let value = converted.as_ref().unwrap_or(&s.value);
        let _ = writeln!(line, "{key} = {}{trailing}", value.toml());
        top.push_str(&line);
    }
    let objective = stmts.iter().find(|s| s.key == "objective");
    if let Some(Stmt {
        value: Value::Str(name),
        ..
    }) = objective
        && name.contains("Right")
        && OBJECTIVE_NAMES.iter().any(|(t, _)| t == name)
    {
        // The mirrored skills move the other way.
        let weights = if name.starts_with("side") {
            "y_sign = -1.0\n"
        } else {
            "target_x_m = 0.4\ntarget_y_m = 0.4\ntarget_direction_deg = -90.0\n"
        };
        tables.insert(("weights", 0), weights.to_string());
    }
    let mut out = top;
    for ((table, n), body) in tables {
        if table == "weights" {
            let _ = write!(out, "\n[weights]\n{body}");
        } else {
            let _ = write!(out, "\n[{table}.{n}]\n{body}");
        }
    }
    Ok(out)
}
