//! `summary.json` and `report.md` of a plan: per skill a table like the thesis's 6.2 / 6.4 /
//! 6.7 / 6.9 (original, each run, the thesis's figures beside them), then table 6.11
//! extended with our get-up times.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::validate::ValidationReport;
use super::{Plan, RunRecord, Skill};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub plan: Plan,
    pub runs: Vec<RunRecord>,
    /// ("Skill/original" or "Skill/RUN_DIR", report).
    pub validations: Vec<(String, ValidationReport)>,
}

/// The thesis's row for an algorithm (tables 6.2, 6.4, 6.7, 6.9): main measure text.
pub fn thesis_figure(skill: Skill, algorithm: &str) -> &'static str {
    match (skill, algorithm) {
        (Skill::GetUpBack, "original") => "3.00 s (score 816.26)",
        (Skill::GetUpBack, "hc") => "1.95 s (980.72), 500 it.",
        (Skill::GetUpBack, "sa") => "2.09 s (979.85), 500 it.",
        (Skill::GetUpBack, "tabu") => "1.96 s (980.34), 500 it.",
        (Skill::GetUpBack, "ga") => "3.00 s (816.26), 150 gen.",
        (Skill::GetUpFront, "original") => "2.00 s (977.80)",
        (Skill::GetUpFront, "hc") => "1.06 s (989.40), 400 it.",
        (Skill::GetUpFront, "sa") => "1.36 s (988.42), 400 it.",
        (Skill::GetUpFront, "tabu") => "1.19 s (988.07), 400 it.",
        (Skill::GetUpFront, "ga") => "2.00 s (977.80), 150 gen.",
        (Skill::SideLeft, "original") => "0.08 m/s, |dx| 0.44 m, 60 % falls",
        (Skill::SideLeft, "hc") => "0.16 m/s, 0.08 m, 0 %",
        (Skill::SideLeft, "sa") => "0.17 m/s, 0.11 m, 0 %",
        (Skill::SideLeft, "tabu") => "0.24 m/s, 0.12 m, 0 %",
        (Skill::SideLeft, "ga") => "0.18 m/s, 0.17 m, 0 %",
        (Skill::RotAroundLeft40, "original") => "0.72 m (Ex 0.17, Ey 0.55, Ed 2.34 deg)",
        (Skill::RotAroundLeft40, "hc") => "Ex 0.09, Ey 0.15 m, Ed 4.58 deg",
        (Skill::RotAroundLeft40, "sa") => "Ex 0.01, Ey 0.37 m, Ed 4.52 deg",
        (Skill::RotAroundLeft40, "tabu") => "0.078 m (Ex 0.02, Ey 0.06), Ed 4.86 deg",
        (Skill::RotAroundLeft40, "ga") => "Ex 0.09, Ey 0.15 m, Ed 4.12 deg",
        _ => "-",
    }
}

fn spread(s: Option<super::validate::Spread>, digits: usize) -> String {
    match s {
        Some(s) => format!("{:.d$} ± {:.d$}", s.mean, s.std, d = digits),
        None => "-".into(),
    }
}

fn validation_cells(v: Option<&ValidationReport>) -> String {
    match v {
        None => "- | - | -".into(),
        Some(v) => format!(
            "{}/{} | {} | {}",
            v.successes,
            v.seeds,
            spread(v.measure_success, 3),
            spread(v.secondary_all, 3)
        ),
    }
}

fn rel(p: &Path, base: &Path) -> String {
    p.strip_prefix(base).unwrap_or(p).display().to_string()
}

/// The report's markdown (links relative to `out`).
pub fn markdown(s: &Summary, out: &Path) -> String {
    let mut o = String::new();
    let find = |label: &str| {
        s.validations
            .iter()
            .find(|(l, _)| l == label)
            .map(|(_, v)| v)
    };
    let _ = writeln!(
        o,
        "# Plan `{}`: {} trials per run, validation on {} seeds from {}\n",
        s.plan.name,
        match s.plan.budget {
            super::Budget::Trials(t) => format!("about {t}"),
            super::Budget::Thesis => "the thesis's".into(),
        },
        s.plan.validation_seeds,
        s.plan.validation_seed_base
    );
    for &skill in &s.plan.skills {
        let first = s
            .validations
            .iter()
            .find(|(l, _)| l.starts_with(skill.name()));
        let (m, sec) = first
            .map(|(_, v)| (v.measure.clone(), v.secondary_measure.clone()))
            .unwrap_or_default();
        let _ = writeln!(o, "## {}\n", skill.name());
        let _ = writeln!(
            o,
            "| run | iterations | trials | wall time (s) | trials/s | best score (training) | training measure | validation: no fall | {m} (successes, mean ± sd) | {} (all) | thesis |",
            sec.unwrap_or_else(|| "-".into())
        );
        let _ = writeln!(o, "|---|---|---|---|---|---|---|---|---|---|---|");
        let _ = writeln!(
            o,
            "| original | - | - | - | - | - | - | {} | {} |",
            validation_cells(find(&format!("{}/original", skill.name()))),
            thesis_figure(skill, "original")
        );
        for r in s.runs.iter().filter(|r| r.key.skill == skill) {
            let label = format!("{}/{}", skill.name(), r.key.dir_name());
            let _ = writeln!(
                o,
                "| [{}]({}) | {} | {} | {:.0} | {:.2} | {} | {} | {} | {} |",
                r.key.dir_name(),
                rel(&r.dir, out),
                r.iterations,
                r.trials,
                r.wall_time_s,
                r.trials_per_s,
                r.best_score.map_or("-".into(), |v| format!("{v:.3}")),
                r.best_measure.map_or("-".into(), |v| format!("{v:.3}")),
                validation_cells(find(&label)),
                thesis_figure(skill, r.key.algorithm.as_str())
            );
        }
        let _ = writeln!(o);
        for r in s.runs.iter().filter(|r| r.key.skill == skill) {
            let _ = writeln!(
                o,
                "![{} score]({}/score.svg) ![{} measure]({}/measure.svg)",
                r.key.dir_name(),
                rel(&r.dir, out),
                r.key.dir_name(),
                rel(&r.dir, out)
            );
        }
        let _ = writeln!(o);
    }
    // Table 6.11 extended: the best validated get-up of each kind.
    let best_getup = |skill: Skill| -> Option<(String, f64)> {
        s.validations
            .iter()
            .filter(|(l, v)| {
                l.starts_with(&format!("{}/", skill.name()))
                    && !l.ends_with("/original")
                    && v.success_rate >= 0.95
            })
            .filter_map(|(l, v)| v.measure_success.map(|m| (l.clone(), m.mean)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let orig = |skill: Skill| {
        find(&format!("{}/original", skill.name()))
            .and_then(|v| v.measure_success)
            .map_or("-".into(), |m| format!("{:.2} s", m.mean))
    };
    let ours = |skill: Skill| {
        best_getup(skill).map_or("- (none with >= 95 % success)".into(), |(l, t)| {
            format!("{t:.2} s ({l})")
        })
    };
    let _ = writeln!(o, "## Table 6.11 extended (get-up time, s)\n");
    let _ = writeln!(o, "| team | GetUpBack | GetUpFront |\n|---|---|---|");
    let _ = writeln!(
        o,
        "| skillopt (optimized, validated, >= 95 % no fall) | {} | {} |",
        ours(Skill::GetUpBack),
        ours(Skill::GetUpFront)
    );
    let _ = writeln!(
        o,
        "| skillopt (original skill on our sim) | {} | {} |",
        orig(Skill::GetUpBack),
        orig(Skill::GetUpFront)
    );
    for (t, b, f) in [
        ("FC Portugal 2010 (optimized, thesis)", "1.95 s", "1.06 s"),
        ("FC Portugal 2010 (original, thesis)", "3.00 s", "2.00 s"),
        ("Apollo3D", "2.70 s", "2.00 s"),
        ("NaoTeamHumboldt", "3.00 s", "3.00 s"),
        ("BoldHearts", "2.50 s", "2.80 s"),
    ] {
        let _ = writeln!(o, "| {t} | {b} | {f} |");
    }
    o
}
