//! The thesis's configuration syntax (appendix C.2: `parameter = value;`, `/* */` comments,
//! `"strings"`, numbers, `[a, b]` lists) turned into this project's TOML form.

use std::collections::BTreeMap;
use std::fmt::Write;

/// An error in a thesis-style file: 1-based line and what was wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct ConvertError {
    pub line: usize,
    pub message: String,
}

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

struct Stmt {
    line: usize,
    key: String,
    value: Value,
    /// Comments written before the statement (since the previous one).
    comments: Vec<String>,
    /// A comment on the same line after the `;`.
    trailing: Option<String>,
}

fn parse_value(text: &str, line: usize) -> Result<Value, ConvertError> {
    let t = text.trim();
    let err = |m: String| ConvertError { line, message: m };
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
            out.push(
                item.parse::<i64>()
                    .map_err(|_| err(format!("list item {item:?} is not an integer")))?,
            );
        }
        return Ok(Value::List(out));
    }
    if t.contains(['.', 'e', 'E']) {
        return t
            .parse::<f64>()
            .map(Value::Float)
            .map_err(|_| err(format!("{t:?} is not a number")));
    }
    t.parse::<i64>().map(Value::Int).map_err(|_| {
        err(format!(
            "{t:?} is not a string (\"...\"), a number or a [list]"
        ))
    })
}

fn statements(text: &str) -> Result<Vec<Stmt>, ConvertError> {
    let mut out: Vec<Stmt> = Vec::new();
    let mut pending_comments: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut current_line = 0usize;
    let mut line = 1usize;
    let mut last_stmt_line = 0usize;
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let mut in_string = false;
    while i < chars.len() {
        let c = chars[i];
        if !in_string && c == '/' && chars.get(i + 1) == Some(&'*') {
            let start_line = line;
            let mut j = i + 2;
            let mut body = String::new();
            while j < chars.len() && !(chars[j] == '*' && chars.get(j + 1) == Some(&'/')) {
                if chars[j] == '\n' {
                    line += 1;
                }
                body.push(chars[j]);
                j += 1;
            }
            if j >= chars.len() {
                return Err(ConvertError {
                    line: start_line,
                    message: "comment `/*` is never closed with `*/`".into(),
                });
            }
            i = j + 2;
            let body = body.trim().to_string();
            if current.trim().is_empty() && start_line == last_stmt_line && !out.is_empty() {
                out.last_mut().unwrap().trailing = Some(body);
            } else {
                pending_comments.push(body);
            }
            continue;
        }
        if c == '"' {
            in_string = !in_string;
        }
        if c == '\n' {
            line += 1;
        }
        if c == ';' && !in_string {
            let stmt = current.trim();
            if stmt.is_empty() {
                return Err(ConvertError {
                    line,
                    message: "empty statement (a `;` with nothing before it)".into(),
                });
            }
            let (key, value) = stmt.split_once('=').ok_or_else(|| ConvertError {
                line: current_line,
                message: format!("expected `parameter = value;`, found {stmt:?}"),
            })?;
            let key = key.trim();
            if key.is_empty() || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(ConvertError {
                    line: current_line,
                    message: format!("{key:?} is not a parameter name"),
                });
            }
            out.push(Stmt {
                line: current_line,
                key: key.to_string(),
                value: parse_value(value, current_line)?,
                comments: std::mem::take(&mut pending_comments),
                trailing: None,
            });
            last_stmt_line = line;
            current.clear();
            i += 1;
            continue;
        }
        if current.trim().is_empty() && !c.is_whitespace() {
            current_line = line;
        }
        current.push(c);
        i += 1;
    }
    if !current.trim().is_empty() {
        return Err(ConvertError {
            line: current_line,
            message: format!("missing `;` after {:?}", current.trim()),
        });
    }
    Ok(out)
}

fn push_comments(out: &mut String, comments: &[String]) {
    for c in comments {
        for l in c.lines() {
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
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    for s in &stmts {
        if let Some(first) = seen.insert(s.key.clone(), s.line) {
            return Err(ConvertError {
                line: s.line,
                message: format!("`{}` is set twice (first on line {first})", s.key),
            });
        }
        let numbered = ["slot", "sym", "step", "joint"].iter().find_map(|p| {
            s.key
                .strip_prefix(p)
                .filter(|r| !r.is_empty() && r.chars().all(|c| c.is_ascii_digit()))
                .map(|r| (*p, r.parse::<u64>().unwrap()))
        });
        let mut line = String::new();
        push_comments(&mut line, &s.comments);
        let trailing = s
            .trailing
            .as_ref()
            .map(|t| format!(" # {}", t.replace('\n', " ")))
            .unwrap_or_default();
        if let Some((prefix, n)) = numbered {
            if !matches!(s.value, Value::List(_)) {
                return Err(ConvertError {
                    line: s.line,
                    message: format!("`{}` must be a list like [1, 2]", s.key),
                });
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
            .ok_or_else(|| ConvertError {
                line: s.line,
                message: format!(
                    "unknown parameter `{}` (appendix C names: {})",
                    s.key,
                    KEY_NAMES.map(|k| k.0).join(", ")
                ),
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
    {
        if name.contains("Right") && OBJECTIVE_NAMES.iter().any(|(t, _)| t == name) {
            // The mirrored skills move the other way.
            let weights = if name.starts_with("side") {
                "y_sign = -1.0\n"
            } else {
                "target_x_m = 0.4\ntarget_y_m = 0.4\ntarget_direction_deg = -90.0\n"
            };
            tables.insert(("weights", 0), weights.to_string());
        }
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
