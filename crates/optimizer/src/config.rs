//! The optimizer configuration (thesis 5.5.1 and appendix C) as TOML.
//!
//! Every parameter of appendix C has a snake_case key (`numExp` -> `num_exp`, see
//! docs/optimizers.md for the whole table). The thesis's numbered keys become tables:
//! `slotN`/`symN` -> `[slot.N] joints = [...]`, `sym = [...]`; `stepN` -> `[step.N] joints`;
//! `jointN` -> `[joint.N] params`. Objective weights go in `[weights]`. The numbering inside the
//! lists is the thesis's (slots: 0 = the delta, joint id k is k + 1; CPG: 0 = the period, joint
//! id k is k + 1; CPG params: 0 amplitude, 1 phase, 2 period, 3 angle).
//!
//! Errors name the file, line and column and what was expected: unknown keys, wrong types,
//! missing values, values out of range.

use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use crate::algorithm::{AlgorithmSpec, RunParams};
use crate::cmaes::CmaesParams;
use crate::ga::GaParams;
use crate::hc::HcParams;
use crate::objective::Objective;
use crate::pso::PsoParams;
use crate::sa::SaParams;
use crate::tabu::TabuParams;

/// An error in a config file, with its position (1-based line and column).
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.file, self.line, self.column, self.message
        )
    }
}

impl std::error::Error for ConfigError {}

/// 1-based line and column of byte `offset` in `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.chars().count(), |p| before[p + 1..].chars().count())
        + 1;
    (line, col)
}

// Sanity caps: far above any real run (the thesis's tables use 500 iterations, populations
// of 24, lists of 1000) and low enough that no config can make the optimizer allocate
// without bound or loop for ever.
/// Size of a config file, bytes.
pub const MAX_CONFIG_BYTES: usize = 1 << 20;
/// Nesting of `[` / `{` in a config file (arrays in arrays, inline tables).
pub const MAX_NESTING: usize = 32;
/// Entries of one list (`slots`, `joints`, `sym`, ...) and `[slot.N]` tables in all.
pub const MAX_LIST: usize = 10_000;
/// `n_max`, `restart`, `final_hc_iterations`, `server_restart_time`.
pub const MAX_ITERATIONS: u64 = 100_000_000;
/// `num_exp`: experiments per candidate.
pub const MAX_NUM_EXP: u64 = 10_000;
/// `num_thread`.
pub const MAX_THREADS: u64 = 4_096;
/// `pop_size`, `n_elite`, `swarm_size`, `popsize` (and CMA-ES's population after restarts).
pub const MAX_POPULATION: usize = 100_000;
/// `listsize`, `direction_tenure`.
pub const MAX_TABU_LIST: u64 = 100_000;
/// `restarts` (CMA-ES).
pub const MAX_RESTARTS: u64 = 1_000;
/// `acceleration`, `change_multiplier`, `incpopsize`, PSO's coefficients.
pub const MAX_FACTOR: f64 = 1e6;
/// Magnitude of a change range or `sigma0`.
pub const MAX_CHANGE: f64 = 1e6;
/// The narrowest change range (max - min).
pub const MIN_CHANGE_SPAN: f64 = 1e-9;

/// Refuses a text over [`MAX_CONFIG_BYTES`] or nested deeper than [`MAX_NESTING`] before the
/// TOML parser sees it (its recursion and the values it builds are bounded by these).
fn check_text(text: &str, file: &str) -> Result<(), ConfigError> {
    let at = |offset: usize, message: String| {
        let (line, column) = line_col(text, offset);
        ConfigError {
            file: file.to_string(),
            line,
            column,
            message,
        }
    };
    if text.len() > MAX_CONFIG_BYTES {
        let mut o = MAX_CONFIG_BYTES;
        while !text.is_char_boundary(o) {
            o -= 1;
        }
        return Err(at(
            o,
            format!(
                "the file is {} bytes; expected at most {MAX_CONFIG_BYTES} (the config size limit), exceeded here",
                text.len()
            ),
        ));
    }
    // Nesting: open `[` / `{` outside strings and comments, plus the dots of the dotted key
    // being read (`a.b.c = 1` nests as deep as `a = {b = {c = 1}}`). Strings: "..." and
    // '...' (their triple forms read as empty strings side by side: the same nesting).
    let b = text.as_bytes();
    let mut open: Vec<u8> = Vec::new();
    let mut in_key = true;
    let mut dots = 0usize;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'\n' if open.is_empty() => {
                in_key = true;
                dots = 0;
            }
            q @ (b'"' | b'\'') => {
                i += 1;
                while i < b.len() && b[i] != q {
                    if q == b'"' && b[i] == b'\\' {
                        i += 1;
                    }
                    i += 1;
                }
            }
            c @ (b'[' | b'{') => {
                open.push(c);
                if c == b'{' {
                    in_key = true;
                    dots = 0;
                }
                if open.len() > MAX_NESTING {
                    return Err(at(
                        i,
                        format!(
                            "arrays or tables nested more than {MAX_NESTING} deep; expected at most {MAX_NESTING} (the nesting limit)"
                        ),
                    ));
                }
            }
            b']' | b'}' => {
                open.pop();
                if open.is_empty() {
                    in_key = false;
                }
            }
            b',' if open.last() == Some(&b'{') => {
                in_key = true;
                dots = 0;
            }
            b'=' => in_key = false,
            b'.' if in_key => {
                dots += 1;
                if open.len() + dots > MAX_NESTING {
                    return Err(at(
                        i,
                        format!(
                            "a dotted key nested more than {MAX_NESTING} deep; expected at most {MAX_NESTING} (the nesting limit)"
                        ),
                    ));
                }
            }
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

/// serde's wording, in the words of a config file.
fn friendly(message: &str) -> String {
    let m = message
        .trim_end()
        .replace("expected i64", "expected an integer")
        .replace("expected f64", "expected a number");
    match m.strip_prefix("missing field ") {
        Some(rest) => format!("missing required key {rest}"),
        None => m,
    }
}

/// A value with where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Located<T> {
    pub value: T,
    pub line: usize,
    pub column: usize,
}

/// The skill's type (appendix C: `type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BehaviorType {
    Step,
    Slot,
    /// A SlotBehavior whose reset slot is expedited at run time (thesis 5.2); optimized as Slot.
    ExpediteSlot,
    Cpg,
    /// The walk engine (ours): its parameters by name (`params`).
    Walk,
}

impl BehaviorType {
    pub const NAMES: [&'static str; 5] = [
        "StepBehavior",
        "SlotBehavior",
        "ExpediteSlotBehavior",
        "CPGBehavior",
        "WalkEngineBehavior",
    ];

    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "StepBehavior" => Self::Step,
            "SlotBehavior" => Self::Slot,
            "ExpediteSlotBehavior" => Self::ExpediteSlot,
            "CPGBehavior" => Self::Cpg,
            "WalkEngineBehavior" => Self::Walk,
            _ => return None,
        })
    }
}

/// The change ranges of the neighbour move (5.5.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChangeRanges {
    /// For angles (and amplitudes, phases), `minChange` / `maxChange`.
    pub min_change: f64,
    pub max_change: f64,
    /// For time intervals (deltas, periods), `minChangeDelta` / `maxChangeDelta`.
    pub min_change_delta: f64,
    pub max_change_delta: f64,
}

/// The selection of one slot / step / CPG joint: `[slot.N]`, `[step.N]`, `[joint.N]`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitSelection {
    /// Slots/steps: the joints (thesis numbering, 0 = delta); CPG: the params. None or empty = all.
    pub items: Option<Located<Vec<i64>>>,
    /// Slots: pairs of joints kept equal (`symN`).
    pub sym: Option<Located<Vec<i64>>>,
    pub line: usize,
}

/// Which parts of the skill are decision variables (appendix C.2.3-C.2.4).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Selection {
    /// `slots` / `steps` / `joints` (CPG); None or empty = all.
    pub units: Option<Located<Vec<i64>>>,
    pub per_unit: BTreeMap<usize, UnitSelection>,
    /// CPG: pairs of joints with opposite amplitudes (a leading minus: equal).
    pub sym: Option<Located<Vec<i64>>>,
}

/// Robust scoring (ours, issue 14; `[robust]` in a config): a candidate whose score would make
/// it the run's new best is first re-evaluated on `confirm_experiments` fresh experiments (seeds
/// no training experiment uses), and its score becomes the mean cost over all its experiments,
/// training and confirmation, none dropped (the thesis's "without the worst" would let a skill
/// that falls once in 10 through). The optimizer crate only holds
/// the setting; the driver schedules the confirmation trials (it knows seeds and trials, the
/// algorithms only scores). `confirm_experiments = 0` (and a config without `[robust]`, such as
/// the thesis's own) is the thesis's scoring exactly.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Robust {
    /// Fresh experiments per confirmed candidate; 0 = off.
    pub confirm_experiments: usize,
    /// Candidates confirmed together in one round (one batch of trials); the rounds go on
    /// while an unconfirmed candidate still scores better than the best confirmed one.
    pub per_round: usize,
    /// Physics-robust scoring (session 5; domain randomization): experiment `e` of every
    /// candidate (training and confirmation alike) plays physics variant `e mod n` of these
    /// `n`, so a candidate's score is its mean over perturbed physics and a skill that only
    /// works on skillopt's exact physics is not kept. Each is a variant text ([`PHYSICS_PRESETS`]
    /// and [`PHYSICS_KNOBS`] joined with `+`, e.g. `"simspark_slip+armature_0.003"`); the
    /// trial crate applies them (`skillopt_trial::physics`). Empty (the default, and the
    /// thesis's configs): every trial on the default physics, as before.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub physics: Vec<String>,
}

impl Default for Robust {
    fn default() -> Self {
        Self {
            confirm_experiments: 0,
            per_round: 1,
            physics: Vec::new(),
        }
    }
}

/// Whole-settings terms of a physics variant (see [`Robust::physics`]).
pub const PHYSICS_PRESETS: [&str; 11] = [
    "default",
    "rapier",
    "simspark",
    "simspark_slip",
    "simspark_drag",
    "ode_joint_give",
    "exact_motors",
    "no_contact_recycling",
    "no_speculative_contacts",
    "condensed_motor_contacts",
    "ode_contacts",
];

/// The T1 world's named terms of a physics variant (session 12; `skillopt_trial::physics::
/// parse_t1_variant` applies them): `T1Physics::contact_diag_approx` on / off.
pub const T1_PHYSICS_TERMS: [&str; 2] = ["diag_approx", "exact_diag"];

/// The numeric terms `KNOB_VALUE` of a physics variant: name and allowed range (the same
/// table as `skillopt_trial::physics::KNOBS`, which applies them; the driver's tests check
/// that the two agree, since this crate may not depend on the trial crate).
pub const PHYSICS_KNOBS: [(&str, f64, f64); 10] = [
    ("friction", 0.05, 100.0),
    ("slip", 0.0, 0.1),
    ("armature", 0.0, 0.1),
    ("contact_hz", 5.0, 1000.0),
    ("damping_ratio", 0.1, 100.0),
    ("joint_damping", 0.0, 10.0),
    ("motor_gain", 1e2, 1e9),
    ("prediction", 0.0, 0.05),
    ("surface_layer", 0.0, 0.01),
    ("pgs", 1.0, 1024.0),
];

/// The knobs of [`PHYSICS_KNOBS`] that count something (whole numbers only; the same list as
/// `skillopt_trial::physics::INTEGER_KNOBS`, checked by the driver's tests).
pub const PHYSICS_INTEGER_KNOBS: [&str; 1] = ["pgs"];

/// The whole variant whose experiments play on the robot's official server (session 14;
/// `skillopt_trial::physics::SERVER_VARIANT`, the driver's tests check they agree): not a
/// term, it combines with nothing.
pub const SERVER_PHYSICS: &str = "server";

/// Most physics variants in `[robust] physics`.
pub const MAX_PHYSICS_VARIANTS: usize = 64;

/// Checks a physics variant text (`term(+term)*`); the error says what was expected.
pub fn check_physics_variant(text: &str) -> Result<(), String> {
    if text.trim().is_empty() {
        return Err("empty physics variant".into());
    }
    if text == SERVER_PHYSICS {
        return Ok(());
    }
    let knobs: Vec<&str> = PHYSICS_KNOBS.iter().map(|k| k.0).collect();
    let bad = |term: &str| {
        format!(
            "physics variant term `{term}`: expected one of {PHYSICS_PRESETS:?} or KNOB_VALUE with KNOB one of {knobs:?} (e.g. `armature_0.003`)"
        )
    };
    for term in text.split('+') {
        let term = term.trim();
        if PHYSICS_PRESETS.contains(&term) {
            continue;
        }
        if term == SERVER_PHYSICS {
            return Err(format!(
                "physics variant `{text}`: `{SERVER_PHYSICS}` (the official server's own physics) is a whole variant and combines with nothing; write it alone"
            ));
        }
        // The T1's world only (session 12): the pyramid's regularisation from MuJoCo's
        // `body_invweight0` or from the points' exact `A_n` (a Nao job's trial fails on them).
        if T1_PHYSICS_TERMS.contains(&term) {
            continue;
        }
        // The T1's world only (session 11): rapier steps per 20 ms cycle, an integer 1..=16
        // (skillopt_trial::physics::parse_t1_variant; a Nao job's trial fails on it).
        if let Some(n) = term.strip_prefix("substeps_") {
            match n.parse::<usize>() {
                Ok(n) if (1..=16).contains(&n) => continue,
                _ => {
                    return Err(format!(
                        "physics variant term `{term}`: substeps (the T1's) must be an integer in 1..=16"
                    ));
                }
            }
        }
        let (knob, value) = term.rsplit_once('_').ok_or_else(|| bad(term))?;
        let &(_, lo, hi) = PHYSICS_KNOBS
            .iter()
            .find(|k| k.0 == knob)
            .ok_or_else(|| bad(term))?;
        let v: f64 = value.parse().map_err(|_| bad(term))?;
        if !(lo..=hi).contains(&v) {
            return Err(format!(
                "physics variant term `{term}`: {knob} must be in {lo}..={hi}, found {v}"
            ));
        }
        if PHYSICS_INTEGER_KNOBS.contains(&knob) && v.fract() != 0.0 {
            return Err(format!(
                "physics variant term `{term}`: {knob} must be a whole number, found {v}"
            ));
        }
    }
    Ok(())
}

impl Robust {
    pub fn enabled(&self) -> bool {
        self.confirm_experiments > 0
    }

    /// Whether candidates are scored over physics variants.
    pub fn physics_enabled(&self) -> bool {
        !self.physics.is_empty()
    }
}

/// A validated config.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// The file name errors are reported against.
    pub file: String,
    /// The skill file to optimize, as written (relative paths are relative to the config file).
    pub behavior: Located<String>,
    pub behavior_type: BehaviorType,
    pub objective: Objective,
    /// The thesis's agent start script; kept for reference, unused (trials run in-process).
    pub script: Option<String>,
    pub algorithm: AlgorithmSpec,
    /// seed, numThread, nMax, sigma0.
    pub run: RunParams,
    pub num_exp: usize,
    pub change: ChangeRanges,
    /// `serverRestartTime`, s (SimSpark needed restarts; kept for reference).
    pub server_restart_time_s: Option<u64>,
    pub selection: Selection,
    /// `[robust]`: confirmation of new bests on fresh experiments (off when absent).
    pub robust: Robust,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUnit {
    joints: Option<Spanned<Vec<i64>>>,
    params: Option<Spanned<Vec<i64>>>,
    sym: Option<Spanned<Vec<i64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    behavior: Spanned<String>,
    #[serde(rename = "type")]
    behavior_type: Spanned<String>,
    objective: Spanned<String>,
    script: Option<String>,
    algorithm: Spanned<String>,
    num_exp: Spanned<i64>,
    n_max: Spanned<i64>,
    num_thread: Spanned<i64>,
    min_change: Spanned<f64>,
    max_change: Spanned<f64>,
    min_change_delta: Spanned<f64>,
    max_change_delta: Spanned<f64>,
    server_restart_time: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
    // hc
    acceleration: Option<Spanned<f64>>,
    // sa
    temperature: Option<Spanned<f64>>,
    cool: Option<Spanned<f64>>,
    #[serde(alias = "sa_restart")]
    restart: Option<Spanned<i64>>,
    // tabu
    listsize: Option<Spanned<i64>>,
    tabu_resolution: Option<Spanned<f64>>,
    direction_tenure: Option<Spanned<i64>>,
    // ga
    n_elite: Option<Spanned<i64>>,
    pop_size: Option<Spanned<i64>>,
    p_mutate: Option<Spanned<f64>>,
    p_crossover: Option<Spanned<f64>>,
    change_multiplier: Option<Spanned<f64>>,
    final_hc_iterations: Option<Spanned<i64>>,
    // pso
    swarm_size: Option<Spanned<i64>>,
    inertia: Option<Spanned<f64>>,
    c1: Option<Spanned<f64>>,
    c2: Option<Spanned<f64>>,
    v_max_factor: Option<Spanned<f64>>,
    // cmaes (and pso's spread)
    sigma0: Option<Spanned<f64>>,
    popsize: Option<Spanned<i64>>,
    restarts: Option<Spanned<i64>>,
    incpopsize: Option<Spanned<f64>>,
    active: Option<bool>,
    // the skill's parts
    steps: Option<Spanned<Vec<i64>>>,
    slots: Option<Spanned<Vec<i64>>>,
    joints: Option<Spanned<Vec<i64>>>,
    /// WalkEngineBehavior: the parameters to optimize, by name.
    params: Option<Spanned<Vec<String>>>,
    sym: Option<Spanned<Vec<i64>>>,
    step: Option<BTreeMap<String, Spanned<RawUnit>>>,
    slot: Option<BTreeMap<String, Spanned<RawUnit>>>,
    joint: Option<BTreeMap<String, Spanned<RawUnit>>>,
    weights: Option<Spanned<toml::Table>>,
    robust: Option<Spanned<toml::Table>>,
}

struct Ctx<'a> {
    file: &'a str,
    text: &'a str,
}

impl Ctx<'_> {
    fn err(&self, span: Range<usize>, message: impl Into<String>) -> ConfigError {
        let (line, column) = line_col(self.text, span.start);
        ConfigError {
            file: self.file.to_string(),
            line,
            column,
            message: message.into(),
        }
    }

    fn located<T: Clone>(&self, s: &Spanned<T>) -> Located<T> {
        let (line, column) = line_col(self.text, s.span().start);
        Located {
            value: s.get_ref().clone(),
            line,
            column,
        }
    }

    /// An integer in `min..=max` (the max is a sanity cap: see the `MAX_` constants).
    fn count(&self, key: &str, v: &Spanned<i64>, min: i64, max: u64) -> Result<u64, ConfigError> {
        let x = *v.get_ref();
        if x < min {
            return Err(self.err(
                v.span(),
                format!("`{key}` must be an integer >= {min}, found {x}"),
            ));
        }
        if x as u64 > max {
            return Err(self.err(
                v.span(),
                format!("`{key}` must be at most {max} (a sanity limit), found {x}"),
            ));
        }
        Ok(x as u64)
    }

    fn range(&self, key: &str, v: &Spanned<f64>, lo: f64, hi: f64) -> Result<f64, ConfigError> {
        let x = *v.get_ref();
        if !(x >= lo && x <= hi) {
            return Err(self.err(
                v.span(),
                format!("`{key}` must be in [{lo}, {hi}], found {x}"),
            ));
        }
        Ok(x)
    }

    fn required<'b, T>(
        &self,
        alg: &Spanned<String>,
        key: &str,
        v: &'b Option<Spanned<T>>,
        what: &str,
    ) -> Result<&'b Spanned<T>, ConfigError> {
        v.as_ref().ok_or_else(|| {
            self.err(
                alg.span(),
                format!(
                    "algorithm = \"{}\" needs `{key}` ({what}), which is missing",
                    alg.get_ref()
                ),
            )
        })
    }
}

impl Config {
    /// Parses and validates TOML `text`; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Config, ConfigError> {
        Self::parse_with_algorithm(text, file, None)
    }

    /// As [`Config::parse`], with `algorithm` replacing the file's `algorithm` (the file may hold
    /// every algorithm's parameters, as the thesis's tables do; those of the others are unused).
    pub fn parse_with_algorithm(
        text: &str,
        file: &str,
        algorithm: Option<&str>,
    ) -> Result<Config, ConfigError> {
        check_text(text, file)?;
        let ctx = Ctx { file, text };
        let mut raw: Raw = toml::from_str(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            ctx.err(span, friendly(e.message()))
        })?;
        if let Some(a) = algorithm {
            let span = raw.algorithm.span();
            raw.algorithm = Spanned::new(span, a.to_string());
        }
        Self::validate(raw, &ctx)
    }

    /// The behaviour file: relative paths are relative to the config file's directory.
    pub fn behavior_path(&self, config_path: &std::path::Path) -> std::path::PathBuf {
        let p = std::path::Path::new(&self.behavior.value);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            config_path
                .parent()
                .unwrap_or(std::path::Path::new("."))
                .join(p)
        }
    }

    /// Reads and parses a TOML config file.
    pub fn load(path: &std::path::Path) -> Result<Config, ConfigError> {
        let file = path.display().to_string();
        let cannot = |e: std::io::Error| ConfigError {
            file: file.clone(),
            line: 0,
            column: 0,
            message: format!("cannot read: {e}"),
        };
        // Read at most one byte over the limit: check_text then names where it is crossed.
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(
            &mut std::io::Read::take(
                std::fs::File::open(path).map_err(cannot)?,
                MAX_CONFIG_BYTES as u64 + 1,
            ),
            &mut bytes,
        )
        .map_err(cannot)?;
        if bytes.len() > MAX_CONFIG_BYTES {
            let head = String::from_utf8_lossy(&bytes[..MAX_CONFIG_BYTES]);
            let (line, column) = line_col(&head, head.len());
            return Err(ConfigError {
                file,
                line,
                column,
                message: format!(
                    "the file is larger than {MAX_CONFIG_BYTES} bytes; expected at most that (the config size limit), exceeded here"
                ),
            });
        }
        let text = match String::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let ok = &e.as_bytes()[..e.utf8_error().valid_up_to()];
                let ok = std::str::from_utf8(ok).unwrap_or_default();
                let (line, column) = line_col(ok, ok.len());
                return Err(ConfigError {
                    file,
                    line,
                    column,
                    message: "expected UTF-8 text (TOML is UTF-8)".into(),
                });
            }
        };
        Self::parse(&text, &file)
    }

    fn validate(raw: Raw, ctx: &Ctx) -> Result<Config, ConfigError> {
        let behavior_type = Self::behavior_type(&raw, ctx)?;
        let objective = Self::objective(&raw, ctx)?;
        let algorithm = Self::algorithm(&raw, ctx)?;
        let change = Self::change_ranges(&raw, ctx)?;
        let run = Self::run_params(&raw, ctx)?;
        let selection = Self::selection(&raw, behavior_type, ctx)?;
        let num_exp = ctx.count("num_exp", &raw.num_exp, 1, MAX_NUM_EXP)? as usize;
        let robust = Self::robust(&raw, num_exp, ctx)?;
        Ok(Config {
            file: ctx.file.to_string(),
            behavior: ctx.located(&raw.behavior),
            behavior_type,
            objective,
            script: raw.script,
            algorithm,
            run,
            num_exp,
            change,
            server_restart_time_s: match &raw.server_restart_time {
                Some(s) => Some(ctx.count("server_restart_time", s, 0, MAX_ITERATIONS)?),
                None => None,
            },
            selection,
            robust,
        })
    }

    /// `[robust]` (absent: off).
    fn robust(raw: &Raw, num_exp: usize, ctx: &Ctx) -> Result<Robust, ConfigError> {
        let Some(t) = &raw.robust else {
            return Ok(Robust::default());
        };
        let r: Robust = t.get_ref().clone().try_into().map_err(|e: toml::de::Error| {
            ctx.err(
                t.span(),
                format!(
                    "[robust]: {} (keys: confirm_experiments = integer >= 0, per_round = integer >= 1, physics = array of physics variant strings)",
                    friendly(e.message())
                ),
            )
        })?;
        if r.confirm_experiments as u64 > MAX_NUM_EXP {
            return Err(ctx.err(
                t.span(),
                format!(
                    "[robust] confirm_experiments must be at most {MAX_NUM_EXP} (a sanity limit), found {}",
                    r.confirm_experiments
                ),
            ));
        }
        if r.per_round == 0 || r.per_round > MAX_POPULATION {
            return Err(ctx.err(
                t.span(),
                format!(
                    "[robust] per_round must be in 1..={MAX_POPULATION}, found {}",
                    r.per_round
                ),
            ));
        }
        Self::physics_variants(&r, t, num_exp, ctx)?;
        Ok(r)
    }

    /// `[robust] physics`: every variant well-formed (the error at its own line), at most
    /// [`MAX_PHYSICS_VARIANTS`], and no more than `num_exp` of them (else some variant would
    /// never be met in training).
    fn physics_variants(
        r: &Robust,
        t: &Spanned<toml::Table>,
        num_exp: usize,
        ctx: &Ctx,
    ) -> Result<(), ConfigError> {
        // The table's values carry no spans of their own: find each string in the
        // section's text to point at its line (the first occurrence; the section's start
        // when not found, e.g. written with escapes).
        // The table's span is its header: search from there to the next table header.
        let start = t.span().start.min(ctx.text.len());
        let rest = &ctx.text[start..];
        let body = match rest.get(1..).and_then(|r| r.find("\n[")) {
            Some(end) => &rest[..end + 1],
            None => rest,
        };
        let at = |needle: &str| -> Range<usize> {
            let key = body.find("physics").unwrap_or(0);
            match body[key..].find(needle) {
                Some(i) => start + key + i..start + key + i + needle.len(),
                None => start + key..start + key,
            }
        };
        if r.physics.len() > MAX_PHYSICS_VARIANTS {
            return Err(ctx.err(
                at("physics"),
                format!(
                    "[robust] physics: at most {MAX_PHYSICS_VARIANTS} variants, found {}",
                    r.physics.len()
                ),
            ));
        }
        for v in &r.physics {
            check_physics_variant(v)
                .map_err(|e| ctx.err(at(&format!("\"{v}\"")), format!("[robust] physics: {e}")))?;
        }
        if r.physics.len() > num_exp {
            return Err(ctx.err(
                at("physics"),
                format!(
                    "[robust] physics: {} variants but num_exp = {num_exp}; expected at most num_exp variants (experiment e plays variant e mod n, so each one is met in training)",
                    r.physics.len()
                ),
            ));
        }
        Ok(())
    }

    /// `type`: one of [`BehaviorType::NAMES`].
    fn behavior_type(raw: &Raw, ctx: &Ctx) -> Result<BehaviorType, ConfigError> {
        BehaviorType::from_name(raw.behavior_type.get_ref()).ok_or_else(|| {
            ctx.err(
                raw.behavior_type.span(),
                format!(
                    "unknown `type` {:?}, expected one of {:?}",
                    raw.behavior_type.get_ref(),
                    BehaviorType::NAMES
                ),
            )
        })
    }

    /// `objective` with its `[weights]` (the objective's defaults for the keys not given).
    fn objective(raw: &Raw, ctx: &Ctx) -> Result<Objective, ConfigError> {
        let objective = Objective::default_for(raw.objective.get_ref()).ok_or_else(|| {
            ctx.err(
                raw.objective.span(),
                format!(
                    "unknown `objective` {:?}, expected one of {:?}",
                    raw.objective.get_ref(),
                    Objective::NAMES
                ),
            )
        })?;
        let Some(w) = &raw.weights else {
            return Ok(objective);
        };
        let table = w.get_ref().clone();
        let bad = |e: toml::de::Error| {
            ctx.err(
                w.span(),
                format!(
                    "[weights] for objective \"{}\": {}",
                    objective.name(),
                    e.message().trim_end()
                ),
            )
        };
        Ok(match objective {
            Objective::GetUp(_) => Objective::GetUp(table.try_into().map_err(bad)?),
            Objective::GetUpShaped(_) => {
                let w: crate::objective::GetUpShaped = table.try_into().map_err(bad)?;
                w.check().map_err(|m| {
                    ctx.err(
                        raw.weights.as_ref().expect("weights given").span(),
                        format!("[weights]: {m}"),
                    )
                })?;
                Objective::GetUpShaped(w)
            }
            Objective::SideWalk(_) => Objective::SideWalk(table.try_into().map_err(bad)?),
            Objective::RotateAround(_) => Objective::RotateAround(table.try_into().map_err(bad)?),
            Objective::KickDistance(_) => Objective::KickDistance(table.try_into().map_err(bad)?),
            Objective::WalkSpeed(_) => Objective::WalkSpeed(table.try_into().map_err(bad)?),
        })
    }

    /// `algorithm` and the parameters of the one it names.
    fn algorithm(raw: &Raw, ctx: &Ctx) -> Result<AlgorithmSpec, ConfigError> {
        let alg = &raw.algorithm;
        Ok(match alg.get_ref().as_str() {
            "hc" => AlgorithmSpec::Hc(Self::hc(raw, ctx)?),
            "hcr" => AlgorithmSpec::Hcr,
            "sa" => AlgorithmSpec::Sa(Self::sa(raw, ctx)?),
            "tabu" => AlgorithmSpec::Tabu(Self::tabu(raw, ctx)?),
            "ga" => AlgorithmSpec::Ga(Self::ga(raw, ctx)?),
            "pso" => AlgorithmSpec::Pso(Self::pso(raw, ctx)?),
            "cmaes" => AlgorithmSpec::Cmaes(Self::cmaes(raw, ctx)?),
            other => {
                return Err(ctx.err(
                    alg.span(),
                    format!(
                        "unknown `algorithm` {other:?}, expected one of {:?}",
                        AlgorithmSpec::NAMES
                    ),
                ));
            }
        })
    }

    fn hc(raw: &Raw, ctx: &Ctx) -> Result<HcParams, ConfigError> {
        Ok(HcParams {
            acceleration: match &raw.acceleration {
                Some(a) => {
                    let v = *a.get_ref();
                    if !(v > 1.0 && v <= MAX_FACTOR) {
                        return Err(ctx.err(
                            a.span(),
                            format!("`acceleration` must be > 1 and <= {MAX_FACTOR}, found {v}"),
                        ));
                    }
                    v
                }
                None => HcParams::default().acceleration,
            },
        })
    }

    fn sa(raw: &Raw, ctx: &Ctx) -> Result<SaParams, ConfigError> {
        let alg = &raw.algorithm;
        let t = ctx.required(
            alg,
            "temperature",
            &raw.temperature,
            "initial temperature, e.g. 450.0",
        )?;
        let c = ctx.required(alg, "cool", &raw.cool, "cooling factor, e.g. 0.95")?;
        let r = ctx.required(
            alg,
            "restart",
            &raw.restart,
            "iterations without a new best, e.g. 30",
        )?;
        if !(*t.get_ref() > 0.0 && t.get_ref().is_finite()) {
            return Err(ctx.err(
                t.span(),
                format!(
                    "`temperature` must be finite and > 0, found {}",
                    t.get_ref()
                ),
            ));
        }
        Ok(SaParams {
            temperature: *t.get_ref(),
            cool: ctx.range("cool", c, 0.0, 1.0)?,
            restart: ctx.count("restart", r, 1, MAX_ITERATIONS)?,
        })
    }

    fn tabu(raw: &Raw, ctx: &Ctx) -> Result<TabuParams, ConfigError> {
        let l = ctx.required(
            &raw.algorithm,
            "listsize",
            &raw.listsize,
            "size of the tabu list, e.g. 1000",
        )?;
        Ok(TabuParams {
            listsize: ctx.count("listsize", l, 0, MAX_TABU_LIST)? as usize,
            resolution: match &raw.tabu_resolution {
                Some(r) => ctx.range("tabu_resolution", r, 0.0, 1.0)?,
                None => TabuParams::default().resolution,
            },
            direction_tenure: match &raw.direction_tenure {
                Some(d) => Some(ctx.count("direction_tenure", d, 0, MAX_TABU_LIST)? as usize),
                None => None,
            },
        })
    }

    fn ga(raw: &Raw, ctx: &Ctx) -> Result<GaParams, ConfigError> {
        let alg = &raw.algorithm;
        let e = ctx.required(alg, "n_elite", &raw.n_elite, "elite size, e.g. 6")?;
        let p = ctx.required(alg, "pop_size", &raw.pop_size, "population size, e.g. 24")?;
        let m = ctx.required(
            alg,
            "p_mutate",
            &raw.p_mutate,
            "mutation probability, e.g. 0.5",
        )?;
        let c = ctx.required(
            alg,
            "p_crossover",
            &raw.p_crossover,
            "crossover probability, e.g. 0.2",
        )?;
        let pop = ctx.count("pop_size", p, 2, MAX_POPULATION as u64)?;
        let elite = ctx.count("n_elite", e, 0, MAX_POPULATION as u64)?;
        if elite >= pop {
            return Err(ctx.err(
                e.span(),
                format!("`n_elite` ({elite}) must be smaller than `pop_size` ({pop})"),
            ));
        }
        let d = GaParams::default();
        Ok(GaParams {
            pop_size: pop as usize,
            n_elite: elite as usize,
            p_mutate: ctx.range("p_mutate", m, 0.0, 1.0)?,
            p_crossover: ctx.range("p_crossover", c, 0.0, 1.0)?,
            change_multiplier: match &raw.change_multiplier {
                Some(v) => ctx.range("change_multiplier", v, 0.0, MAX_FACTOR)?,
                None => d.change_multiplier,
            },
            final_hc_iterations: match &raw.final_hc_iterations {
                Some(v) => ctx.count("final_hc_iterations", v, 0, MAX_ITERATIONS)?,
                None => d.final_hc_iterations,
            },
        })
    }

    fn pso(raw: &Raw, ctx: &Ctx) -> Result<PsoParams, ConfigError> {
        let d = PsoParams::default();
        let f = |v: &Option<Spanned<f64>>, key: &str, dflt: f64| match v {
            Some(v) => ctx.range(key, v, 0.0, MAX_FACTOR),
            None => Ok(dflt),
        };
        Ok(PsoParams {
            swarm_size: match &raw.swarm_size {
                Some(s) => Some(ctx.count("swarm_size", s, 1, MAX_POPULATION as u64)? as usize),
                None => None,
            },
            inertia: f(&raw.inertia, "inertia", d.inertia)?,
            c1: f(&raw.c1, "c1", d.c1)?,
            c2: f(&raw.c2, "c2", d.c2)?,
            v_max_factor: f(&raw.v_max_factor, "v_max_factor", d.v_max_factor)?,
        })
    }

    fn cmaes(raw: &Raw, ctx: &Ctx) -> Result<CmaesParams, ConfigError> {
        let d = CmaesParams::default();
        Ok(CmaesParams {
            popsize: match &raw.popsize {
                Some(s) => Some(ctx.count("popsize", s, 2, MAX_POPULATION as u64)? as usize),
                None => None,
            },
            restarts: match &raw.restarts {
                Some(s) => ctx.count("restarts", s, 0, MAX_RESTARTS)? as u32,
                None => d.restarts,
            },
            incpopsize: match &raw.incpopsize {
                Some(v) => ctx.range("incpopsize", v, 1.0, MAX_FACTOR)?,
                None => d.incpopsize,
            },
            active: raw.active.unwrap_or(d.active),
            ..d
        })
    }

    /// `min_change` ... `max_change_delta`: each range straddles 0 and is not empty.
    fn change_ranges(raw: &Raw, ctx: &Ctx) -> Result<ChangeRanges, ConfigError> {
        let change = ChangeRanges {
            min_change: ctx.range("min_change", &raw.min_change, -MAX_CHANGE, 0.0)?,
            max_change: ctx.range("max_change", &raw.max_change, 0.0, MAX_CHANGE)?,
            min_change_delta: ctx.range(
                "min_change_delta",
                &raw.min_change_delta,
                -MAX_CHANGE,
                0.0,
            )?,
            max_change_delta: ctx.range(
                "max_change_delta",
                &raw.max_change_delta,
                0.0,
                MAX_CHANGE,
            )?,
        };
        // A range narrower than this is no search (and would vanish converted to radians).
        if change.max_change - change.min_change < MIN_CHANGE_SPAN {
            return Err(ctx.err(
                raw.max_change.span(),
                format!(
                    "`min_change` and `max_change` must not both be 0 (they must span at least {MIN_CHANGE_SPAN})"
                ),
            ));
        }
        if change.max_change_delta - change.min_change_delta < MIN_CHANGE_SPAN {
            return Err(ctx.err(
                raw.max_change_delta.span(),
                format!(
                    "`min_change_delta` and `max_change_delta` must not both be 0 (they must span at least {MIN_CHANGE_SPAN})"
                ),
            ));
        }
        Ok(change)
    }

    /// seed, num_thread, n_max, sigma0.
    fn run_params(raw: &Raw, ctx: &Ctx) -> Result<RunParams, ConfigError> {
        let sigma0 = match &raw.sigma0 {
            Some(s) => {
                if !(*s.get_ref() > 0.0 && *s.get_ref() <= MAX_CHANGE) {
                    return Err(ctx.err(
                        s.span(),
                        format!(
                            "`sigma0` must be > 0 and <= {MAX_CHANGE}, found {}",
                            s.get_ref()
                        ),
                    ));
                }
                Some(*s.get_ref())
            }
            None => None,
        };
        Ok(RunParams {
            seed: match &raw.seed {
                Some(s) => ctx.count("seed", s, 0, i64::MAX as u64)?,
                None => 0,
            },
            num_thread: ctx.count("num_thread", &raw.num_thread, 1, MAX_THREADS)? as usize,
            n_max: Some(ctx.count("n_max", &raw.n_max, 1, MAX_ITERATIONS)?),
            sigma0,
        })
    }

    /// Refuses lists longer than [`MAX_LIST`] and more than [`MAX_LIST`] unit tables.
    fn list_lengths(raw: &Raw, ctx: &Ctx) -> Result<(), ConfigError> {
        if let Some(p) = &raw.params {
            list_limit("params", p, ctx)?;
        }
        let units = [&raw.step, &raw.slot, &raw.joint];
        let mut lists: Vec<(&str, &Spanned<Vec<i64>>)> = [
            ("slots", &raw.slots),
            ("steps", &raw.steps),
            ("joints", &raw.joints),
            ("sym", &raw.sym),
        ]
        .into_iter()
        .filter_map(|(k, l)| l.as_ref().map(|l| (k, l)))
        .collect();
        let mut tables = 0usize;
        for map in units.into_iter().flatten() {
            for u in map.values() {
                tables += 1;
                if tables > MAX_LIST {
                    return Err(ctx.err(
                        u.span(),
                        format!("more than {MAX_LIST} [slot.N] / [step.N] / [joint.N] tables; expected at most {MAX_LIST} (the list limit)"),
                    ));
                }
                let r = u.get_ref();
                for (k, l) in [
                    ("joints", &r.joints),
                    ("params", &r.params),
                    ("sym", &r.sym),
                ] {
                    if let Some(l) = l {
                        lists.push((k, l));
                    }
                }
            }
        }
        for (key, l) in lists {
            list_limit(key, l, ctx)?;
        }
        Ok(())
    }

    fn selection(raw: &Raw, ty: BehaviorType, ctx: &Ctx) -> Result<Selection, ConfigError> {
        Self::list_lengths(raw, ctx)?;
        if ty == BehaviorType::Walk {
            return Self::walk_selection(raw, ctx);
        }
        if let Some(p) = &raw.params {
            return Err(ctx.err(
                p.span(),
                format!(
                    "top-level `params` is for type = \"WalkEngineBehavior\" (the walk engine's parameter names), not \"{}\"",
                    raw.behavior_type.get_ref()
                ),
            ));
        }
        let keys = SelectionKeys::of(raw, ty);
        Self::foreign_keys(raw, &keys, ctx)?;
        Self::unit_list(ty, &keys, ctx)?;
        let per_unit = Self::unit_tables(ty, &keys, ctx)?;
        Self::cpg_sym(raw, ty, &keys, ctx)?;
        Ok(Selection {
            units: keys.units.as_ref().map(|s| ctx.located(s)),
            per_unit,
            sym: raw.sym.as_ref().map(|s| ctx.located(s)),
        })
    }

    /// The walk engine's selection: `params`, parameter names (none or empty: all), as their
    /// indices in `WalkParam::ALL`; every other selection key is refused.
    fn walk_selection(raw: &Raw, ctx: &Ctx) -> Result<Selection, ConfigError> {
        use skillopt_skills::WalkParam;
        if let Some((key, Some(span))) = selection_key_spans(raw)
            .into_iter()
            .find(|(_, s)| s.is_some())
        {
            return Err(ctx.err(
                span,
                format!(
                    "`{key}` does not apply to type = \"WalkEngineBehavior\": select its parameters by name with `params` (one of {})",
                    WalkParam::list()
                ),
            ));
        }
        let Some(p) = &raw.params else {
            return Ok(Selection {
                units: None,
                per_unit: BTreeMap::new(),
                sym: None,
            });
        };
        let mut indices = Vec::new();
        for name in p.get_ref() {
            let k = WalkParam::from_name(name).ok_or_else(|| {
                ctx.err(
                    p.span(),
                    format!(
                        "`params`: unknown walk-engine parameter `{name}`; expected one of {}",
                        WalkParam::list()
                    ),
                )
            })?;
            indices.push(k.index() as i64);
        }
        let (line, column) = line_col(ctx.text, p.span().start);
        Ok(Selection {
            units: Some(Located {
                value: indices,
                line,
                column,
            }),
            per_unit: BTreeMap::new(),
            sym: None,
        })
    }

    /// Keys that belong to another behaviour type are mistakes, not things to ignore.
    fn foreign_keys(raw: &Raw, keys: &SelectionKeys, ctx: &Ctx) -> Result<(), ConfigError> {
        for (key, span) in selection_key_spans(raw) {
            // `sym` serves both the slot and the CPG types (each reads it its own way).
            if let Some(span) = span
                && key != "sym"
                && key != keys.list
                && key != keys.table
            {
                return Err(ctx.err(
                    span,
                    format!(
                        "`{key}` does not apply to type = \"{}\" (use `{}` and [{}.N])",
                        raw.behavior_type.get_ref(),
                        keys.list,
                        keys.table
                    ),
                ));
            }
        }
        Ok(())
    }

    /// `slots` / `steps` / `joints`: unit numbers (CPG: 0..=24).
    fn unit_list(ty: BehaviorType, keys: &SelectionKeys, ctx: &Ctx) -> Result<(), ConfigError> {
        let max_unit = if ty == BehaviorType::Cpg {
            24
        } else {
            i64::MAX
        };
        if let Some(u) = keys.units {
            for v in u.get_ref() {
                if *v < 0 || *v > max_unit {
                    return Err(ctx.err(
                        u.span(),
                        format!(
                            "`{}`: index {v} out of range (0..={})",
                            keys.list,
                            max_unit.min(9999)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// `[slot.N]` / `[step.N]` / `[joint.N]`: each unit's items and (slots, steps) `sym` pairs.
    fn unit_tables(
        ty: BehaviorType,
        keys: &SelectionKeys,
        ctx: &Ctx,
    ) -> Result<BTreeMap<usize, UnitSelection>, ConfigError> {
        let table_key = keys.table;
        let mut per_unit = BTreeMap::new();
        let Some(map) = keys.tables else {
            return Ok(per_unit);
        };
        for (key, unit) in map {
            let index: usize = key.parse().map_err(|_| {
                ctx.err(
                    unit.span(),
                    format!("[{table_key}.{key}]: `{key}` is not a {table_key} number"),
                )
            })?;
            let u = unit.get_ref();
            let cpg = ty == BehaviorType::Cpg;
            let (items, wrong) = if cpg {
                (&u.params, &u.joints)
            } else {
                (&u.joints, &u.params)
            };
            if let Some(w) = wrong {
                let wrong_key = if cpg { "joints" } else { "params" };
                return Err(ctx.err(
                    w.span(),
                    format!(
                        "[{table_key}.{index}]: unknown key `{wrong_key}`, expected `{}`",
                        keys.item
                    ),
                ));
            }
            if let (true, Some(sym)) = (cpg, &u.sym) {
                return Err(ctx.err(
                    sym.span(),
                    "[joint.N] has no `sym`: CPG symmetries are the top-level `sym` list",
                ));
            }
            for list in [items, &u.sym].into_iter().flatten() {
                for v in list.get_ref() {
                    if *v < 0 || *v > keys.item_max {
                        return Err(ctx.err(
                            list.span(),
                            format!(
                                "[{table_key}.{index}]: index {v} out of range (0..={})",
                                keys.item_max
                            ),
                        ));
                    }
                }
            }
            if let Some(s) = &u.sym
                && s.get_ref().len() % 2 != 0
            {
                return Err(ctx.err(
                    s.span(),
                    format!(
                        "[{table_key}.{index}] sym: needs pairs of joints, found {} entries",
                        s.get_ref().len()
                    ),
                ));
            }
            let (line, _) = line_col(ctx.text, unit.span().start);
            per_unit.insert(
                index,
                UnitSelection {
                    items: items.as_ref().map(|s| ctx.located(s)),
                    sym: u.sym.as_ref().map(|s| ctx.located(s)),
                    line,
                },
            );
        }
        Ok(per_unit)
    }

    /// The top-level `sym` (CPG only): pairs of joints 1..=24, a minus for equal amplitudes.
    fn cpg_sym(
        raw: &Raw,
        ty: BehaviorType,
        keys: &SelectionKeys,
        ctx: &Ctx,
    ) -> Result<(), ConfigError> {
        let Some(s) = &raw.sym else {
            return Ok(());
        };
        if ty != BehaviorType::Cpg {
            return Err(ctx.err(
                s.span(),
                format!(
                    "top-level `sym` is for CPGBehavior; for type = \"{}\" use [{}.N] sym",
                    raw.behavior_type.get_ref(),
                    keys.table
                ),
            ));
        }
        if s.get_ref().len() % 2 != 0 {
            return Err(ctx.err(
                s.span(),
                format!(
                    "`sym`: needs pairs of joints, found {} entries",
                    s.get_ref().len()
                ),
            ));
        }
        for v in s.get_ref() {
            // unsigned_abs: `abs()` of i64::MIN overflows.
            if v.unsigned_abs() > 24 || *v == 0 {
                return Err(ctx.err(
                    s.span(),
                    format!("`sym`: joint {v} out of range (1..=24, optionally with a minus)"),
                ));
            }
        }
        Ok(())
    }
}

/// A list key of at most [`MAX_LIST`] entries, else an error at the list.
fn list_limit<T>(key: &str, l: &Spanned<Vec<T>>, ctx: &Ctx) -> Result<(), ConfigError> {
    if l.get_ref().len() > MAX_LIST {
        return Err(ctx.err(
            l.span(),
            format!(
                "`{key}` has {} entries; expected at most {MAX_LIST} (the list limit)",
                l.get_ref().len()
            ),
        ));
    }
    Ok(())
}

/// Where each selection key of the slot, step and CPG types is in the file (None: absent; a
/// table: its first entry), for refusing the keys of another behaviour type.
fn selection_key_spans(raw: &Raw) -> [(&'static str, Option<Range<usize>>); 7] {
    let first = |m: &Option<BTreeMap<String, Spanned<RawUnit>>>| {
        m.as_ref().and_then(|m| m.values().next()).map(|s| s.span())
    };
    [
        ("slots", raw.slots.as_ref().map(|s| s.span())),
        ("steps", raw.steps.as_ref().map(|s| s.span())),
        ("joints", raw.joints.as_ref().map(|s| s.span())),
        ("sym", raw.sym.as_ref().map(|s| s.span())),
        ("slot", first(&raw.slot)),
        ("step", first(&raw.step)),
        ("joint", first(&raw.joint)),
    ]
}

/// Which keys select the units of a behaviour type, and what their lists hold.
struct SelectionKeys<'a> {
    /// `slots` / `steps` / `joints`.
    list: &'static str,
    /// `slot` / `step` / `joint` (the `[table.N]` name).
    table: &'static str,
    units: &'a Option<Spanned<Vec<i64>>>,
    tables: &'a Option<BTreeMap<String, Spanned<RawUnit>>>,
    /// `joints` (slots, steps) or `params` (CPG).
    item: &'static str,
    item_max: i64,
}

impl<'a> SelectionKeys<'a> {
    fn of(raw: &'a Raw, ty: BehaviorType) -> Self {
        let (list, table, units, tables, item, item_max) = match ty {
            BehaviorType::Slot | BehaviorType::ExpediteSlot => {
                ("slots", "slot", &raw.slots, &raw.slot, "joints", 24)
            }
            BehaviorType::Step => ("steps", "step", &raw.steps, &raw.step, "joints", 24),
            BehaviorType::Cpg => ("joints", "joint", &raw.joints, &raw.joint, "params", 3),
            BehaviorType::Walk => unreachable!("the walk engine's selection is `walk_selection`"),
        };
        Self {
            list,
            table,
            units,
            tables,
            item,
            item_max,
        }
    }
}
