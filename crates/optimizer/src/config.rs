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
}

impl BehaviorType {
    pub const NAMES: [&'static str; 4] = [
        "StepBehavior",
        "SlotBehavior",
        "ExpediteSlotBehavior",
        "CPGBehavior",
    ];

    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "StepBehavior" => Self::Step,
            "SlotBehavior" => Self::Slot,
            "ExpediteSlotBehavior" => Self::ExpediteSlot,
            "CPGBehavior" => Self::Cpg,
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
    sym: Option<Spanned<Vec<i64>>>,
    step: Option<BTreeMap<String, Spanned<RawUnit>>>,
    slot: Option<BTreeMap<String, Spanned<RawUnit>>>,
    joint: Option<BTreeMap<String, Spanned<RawUnit>>>,
    weights: Option<Spanned<toml::Table>>,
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

    fn count(&self, key: &str, v: &Spanned<i64>, min: i64) -> Result<u64, ConfigError> {
        if *v.get_ref() < min {
            return Err(self.err(
                v.span(),
                format!("`{key}` must be an integer >= {min}, found {}", v.get_ref()),
            ));
        }
        Ok(*v.get_ref() as u64)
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
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
            file: file.clone(),
            line: 0,
            column: 0,
            message: format!("cannot read: {e}"),
        })?;
        Self::parse(&text, &file)
    }

    fn validate(raw: Raw, ctx: &Ctx) -> Result<Config, ConfigError> {
        let behavior_type =
            BehaviorType::from_name(raw.behavior_type.get_ref()).ok_or_else(|| {
                ctx.err(
                    raw.behavior_type.span(),
                    format!(
                        "unknown `type` {:?}, expected one of {:?}",
                        raw.behavior_type.get_ref(),
                        BehaviorType::NAMES
                    ),
                )
            })?;

        let mut objective = Objective::default_for(raw.objective.get_ref()).ok_or_else(|| {
            ctx.err(
                raw.objective.span(),
                format!(
                    "unknown `objective` {:?}, expected one of {:?}",
                    raw.objective.get_ref(),
                    Objective::NAMES
                ),
            )
        })?;
        if let Some(w) = &raw.weights {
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
            objective = match objective {
                Objective::GetUp(_) => Objective::GetUp(table.try_into().map_err(bad)?),
                Objective::SideWalk(_) => Objective::SideWalk(table.try_into().map_err(bad)?),
                Objective::RotateAround(_) => {
                    Objective::RotateAround(table.try_into().map_err(bad)?)
                }
                Objective::KickDistance(_) => {
                    Objective::KickDistance(table.try_into().map_err(bad)?)
                }
                Objective::WalkSpeed(_) => Objective::WalkSpeed(table.try_into().map_err(bad)?),
            };
        }

        let alg = &raw.algorithm;
        let algorithm = match alg.get_ref().as_str() {
            "hc" => AlgorithmSpec::Hc(HcParams {
                acceleration: match &raw.acceleration {
                    Some(a) => {
                        let v = *a.get_ref();
                        if !(v > 1.0) {
                            return Err(
                                ctx.err(a.span(), format!("`acceleration` must be > 1, found {v}"))
                            );
                        }
                        v
                    }
                    None => HcParams::default().acceleration,
                },
            }),
            "hcr" => AlgorithmSpec::Hcr,
            "sa" => {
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
                if !(*t.get_ref() > 0.0) {
                    return Err(ctx.err(
                        t.span(),
                        format!("`temperature` must be > 0, found {}", t.get_ref()),
                    ));
                }
                AlgorithmSpec::Sa(SaParams {
                    temperature: *t.get_ref(),
                    cool: ctx.range("cool", c, 0.0, 1.0)?,
                    restart: ctx.count("restart", r, 1)?,
                })
            }
            "tabu" => {
                let l = ctx.required(
                    alg,
                    "listsize",
                    &raw.listsize,
                    "size of the tabu list, e.g. 1000",
                )?;
                AlgorithmSpec::Tabu(TabuParams {
                    listsize: ctx.count("listsize", l, 0)? as usize,
                    resolution: match &raw.tabu_resolution {
                        Some(r) => ctx.range("tabu_resolution", r, 0.0, 1.0)?,
                        None => TabuParams::default().resolution,
                    },
                    direction_tenure: match &raw.direction_tenure {
                        Some(d) => Some(ctx.count("direction_tenure", d, 0)? as usize),
                        None => None,
                    },
                })
            }
            "ga" => {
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
                let pop = ctx.count("pop_size", p, 2)?;
                let elite = ctx.count("n_elite", e, 0)?;
                if elite >= pop {
                    return Err(ctx.err(
                        e.span(),
                        format!("`n_elite` ({elite}) must be smaller than `pop_size` ({pop})"),
                    ));
                }
                let d = GaParams::default();
                AlgorithmSpec::Ga(GaParams {
                    pop_size: pop as usize,
                    n_elite: elite as usize,
                    p_mutate: ctx.range("p_mutate", m, 0.0, 1.0)?,
                    p_crossover: ctx.range("p_crossover", c, 0.0, 1.0)?,
                    change_multiplier: match &raw.change_multiplier {
                        Some(v) => ctx.range("change_multiplier", v, 0.0, f64::MAX)?,
                        None => d.change_multiplier,
                    },
                    final_hc_iterations: match &raw.final_hc_iterations {
                        Some(v) => ctx.count("final_hc_iterations", v, 0)?,
                        None => d.final_hc_iterations,
                    },
                })
            }
            "pso" => {
                let d = PsoParams::default();
                let f = |v: &Option<Spanned<f64>>, key: &str, dflt: f64| match v {
                    Some(v) => ctx.range(key, v, 0.0, f64::MAX),
                    None => Ok(dflt),
                };
                AlgorithmSpec::Pso(PsoParams {
                    swarm_size: match &raw.swarm_size {
                        Some(s) => Some(ctx.count("swarm_size", s, 1)? as usize),
                        None => None,
                    },
                    inertia: f(&raw.inertia, "inertia", d.inertia)?,
                    c1: f(&raw.c1, "c1", d.c1)?,
                    c2: f(&raw.c2, "c2", d.c2)?,
                    v_max_factor: f(&raw.v_max_factor, "v_max_factor", d.v_max_factor)?,
                })
            }
            "cmaes" => {
                let d = CmaesParams::default();
                AlgorithmSpec::Cmaes(CmaesParams {
                    popsize: match &raw.popsize {
                        Some(s) => Some(ctx.count("popsize", s, 2)? as usize),
                        None => None,
                    },
                    restarts: match &raw.restarts {
                        Some(s) => ctx.count("restarts", s, 0)? as u32,
                        None => d.restarts,
                    },
                    incpopsize: match &raw.incpopsize {
                        Some(v) => ctx.range("incpopsize", v, 1.0, f64::MAX)?,
                        None => d.incpopsize,
                    },
                    active: raw.active.unwrap_or(d.active),
                    ..d
                })
            }
            other => {
                return Err(ctx.err(
                    alg.span(),
                    format!(
                        "unknown `algorithm` {other:?}, expected one of {:?}",
                        AlgorithmSpec::NAMES
                    ),
                ));
            }
        };

        let change = ChangeRanges {
            min_change: ctx.range("min_change", &raw.min_change, f64::MIN, 0.0)?,
            max_change: ctx.range("max_change", &raw.max_change, 0.0, f64::MAX)?,
            min_change_delta: ctx.range(
                "min_change_delta",
                &raw.min_change_delta,
                f64::MIN,
                0.0,
            )?,
            max_change_delta: ctx.range(
                "max_change_delta",
                &raw.max_change_delta,
                0.0,
                f64::MAX,
            )?,
        };
        if change.min_change == change.max_change {
            return Err(ctx.err(
                raw.max_change.span(),
                "`min_change` and `max_change` must not both be 0",
            ));
        }
        if change.min_change_delta == change.max_change_delta {
            return Err(ctx.err(
                raw.max_change_delta.span(),
                "`min_change_delta` and `max_change_delta` must not both be 0",
            ));
        }
        let sigma0 = match &raw.sigma0 {
            Some(s) => {
                if !(*s.get_ref() > 0.0) {
                    return Err(ctx.err(
                        s.span(),
                        format!("`sigma0` must be > 0, found {}", s.get_ref()),
                    ));
                }
                Some(*s.get_ref())
            }
            None => None,
        };
        let run = RunParams {
            seed: match &raw.seed {
                Some(s) => ctx.count("seed", s, 0)?,
                None => 0,
            },
            num_thread: ctx.count("num_thread", &raw.num_thread, 1)? as usize,
            n_max: Some(ctx.count("n_max", &raw.n_max, 1)?),
            sigma0,
        };

        let selection = Self::selection(&raw, behavior_type, ctx)?;
        Ok(Config {
            file: ctx.file.to_string(),
            behavior: ctx.located(&raw.behavior),
            behavior_type,
            objective,
            script: raw.script,
            algorithm,
            run,
            num_exp: ctx.count("num_exp", &raw.num_exp, 1)? as usize,
            change,
            server_restart_time_s: match &raw.server_restart_time {
                Some(s) => Some(ctx.count("server_restart_time", s, 0)?),
                None => None,
            },
            selection,
        })
    }

    fn selection(raw: &Raw, ty: BehaviorType, ctx: &Ctx) -> Result<Selection, ConfigError> {
        let (list_key, table_key, units, tables, item_key, item_max) = match ty {
            BehaviorType::Slot | BehaviorType::ExpediteSlot => {
                ("slots", "slot", &raw.slots, &raw.slot, "joints", 24)
            }
            BehaviorType::Step => ("steps", "step", &raw.steps, &raw.step, "joints", 24),
            BehaviorType::Cpg => ("joints", "joint", &raw.joints, &raw.joint, "params", 3),
        };
        // Keys that belong to another behaviour type are mistakes, not things to ignore.
        let foreign: [(&str, Option<Range<usize>>); 6] = [
            ("slots", raw.slots.as_ref().map(|s| s.span())),
            ("steps", raw.steps.as_ref().map(|s| s.span())),
            ("joints", raw.joints.as_ref().map(|s| s.span())),
            (
                "slot",
                raw.slot
                    .as_ref()
                    .and_then(|m| m.values().next())
                    .map(|s| s.span()),
            ),
            (
                "step",
                raw.step
                    .as_ref()
                    .and_then(|m| m.values().next())
                    .map(|s| s.span()),
            ),
            (
                "joint",
                raw.joint
                    .as_ref()
                    .and_then(|m| m.values().next())
                    .map(|s| s.span()),
            ),
        ];
        for (key, span) in foreign {
            if let Some(span) = span {
                if key != list_key && key != table_key {
                    return Err(ctx.err(
                        span,
                        format!("`{key}` does not apply to type = \"{}\" (use `{list_key}` and [{table_key}.N])", raw.behavior_type.get_ref()),
                    ));
                }
            }
        }
        let max_unit = if ty == BehaviorType::Cpg {
            24
        } else {
            i64::MAX
        };
        if let Some(u) = units {
            for v in u.get_ref() {
                if *v < 0 || *v > max_unit {
                    return Err(ctx.err(
                        u.span(),
                        format!(
                            "`{list_key}`: index {v} out of range (0..={})",
                            max_unit.min(9999)
                        ),
                    ));
                }
            }
        }
        let mut per_unit = BTreeMap::new();
        if let Some(map) = tables {
            for (key, unit) in map {
                let index: usize = key.parse().map_err(|_| {
                    ctx.err(
                        unit.span(),
                        format!("[{table_key}.{key}]: `{key}` is not a {table_key} number"),
                    )
                })?;
                let u = unit.get_ref();
                let (items, wrong) = if ty == BehaviorType::Cpg {
                    (&u.params, &u.joints)
                } else {
                    (&u.joints, &u.params)
                };
                if let Some(w) = wrong {
                    let wrong_key = if ty == BehaviorType::Cpg {
                        "joints"
                    } else {
                        "params"
                    };
                    return Err(ctx.err(w.span(), format!("[{table_key}.{index}]: unknown key `{wrong_key}`, expected `{item_key}`")));
                }
                if ty == BehaviorType::Cpg && u.sym.is_some() {
                    return Err(ctx.err(
                        u.sym.as_ref().unwrap().span(),
                        "[joint.N] has no `sym`: CPG symmetries are the top-level `sym` list",
                    ));
                }
                for list in [items, &u.sym].into_iter().flatten() {
                    for v in list.get_ref() {
                        if *v < 0 || *v > item_max {
                            return Err(ctx.err(
                                list.span(),
                                format!(
                                    "[{table_key}.{index}]: index {v} out of range (0..={item_max})"
                                ),
                            ));
                        }
                    }
                }
                if let Some(s) = &u.sym {
                    if s.get_ref().len() % 2 != 0 {
                        return Err(ctx.err(s.span(), format!("[{table_key}.{index}] sym: needs pairs of joints, found {} entries", s.get_ref().len())));
                    }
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
        }
        if let Some(s) = &raw.sym {
            if ty != BehaviorType::Cpg {
                return Err(ctx.err(s.span(), format!("top-level `sym` is for CPGBehavior; for type = \"{}\" use [{table_key}.N] sym", raw.behavior_type.get_ref())));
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
                if v.abs() > 24 || *v == 0 {
                    return Err(ctx.err(
                        s.span(),
                        format!("`sym`: joint {v} out of range (1..=24, optionally with a minus)"),
                    ));
                }
            }
        }
        Ok(Selection {
            units: units.as_ref().map(|s| ctx.located(s)),
            per_unit,
            sym: raw.sym.as_ref().map(|s| ctx.located(s)),
        })
    }
}
