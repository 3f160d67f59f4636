//! Proptest-driven fuzz targets for the parsers of what SimSpark sends and what the recorder
//! writes: the bounded S-expression reader (`sexp::parse`), the agent percept
//! (`Percept::parse`), the monitor scene graph (`SceneTracker::handle`) and the golden-trace
//! CSV (`Trace::parse_csv`).
//!
//! Properties: no input panics; errors are well-formed (an S-expression error's byte offset
//! lies inside the message, a trace error names the file and a line of it); accepted input
//! stays inside the limits; and what can be printed round-trips: generated S-expressions
//! (printed by this file: the crate has no public printer), generated percepts and scene
//! graphs, and traces (`to_csv` -> `parse_csv` -> `to_csv` gives the same text).
//!
//! `cargo test -p skillopt-simspark --test fuzz` runs 512 cases per target; `-- --ignored` the
//! long variants (20,000 each). Run time and findings: docs/hardening.md.

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use skillopt_simspark::monitor::{BodyPose, SceneTracker};
use skillopt_simspark::percept::{FootForce, Percept};
use skillopt_simspark::sexp::{self, Limits, Sexp};
use skillopt_simspark::trace::{FootPose, Trace, TraceRow, header};

const SHORT: u32 = 512;
const LONG: u32 = 20_000;

const PERCEPT: &str = include_str!("data/percept_t4.txt");
const FULL: &str = include_str!("data/monitor_full_t4.txt");
const DELTA: &str = include_str!("data/monitor_delta_t4.txt");

/// Tokens that matter to S-expressions, numbers and the messages' names.
const TOKENS: &[&str] = &[
    "(",
    ")",
    "((",
    "))",
    " ",
    "\t",
    "\n",
    "\0",
    "é",
    "\u{ffff}",
    "nan",
    "inf",
    "-0",
    "1e400",
    "1e-05",
    "x",
    "time",
    "now",
    "GS",
    "GYR",
    "rt",
    "HJ",
    "ax",
    "FRP",
    "n",
    "lf",
    "See",
    "mypos",
    "RSG",
    "RDS",
    "nd",
    "SLT",
    "load",
    "models/naobody",
    "models/soccerball",
    "TRF",
];

use skillopt_testkit::fuzz::Edit;

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    skillopt_testkit::fuzz::edits(TOKENS.len(), 12)
}

fn mutate(seed: &str, edits: &[Edit]) -> String {
    skillopt_testkit::fuzz::mutate(seed, TOKENS, edits)
}

fn random_text() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::collection::vec(0..TOKENS.len(), 0..60)
            .prop_map(|v| v.into_iter().map(|k| TOKENS[k]).collect::<String>()),
        "\\PC{0,80}",
        "[() a0.\t\n-]{0,80}",
    ]
}

/// The test's printer: atoms separated by one space, lists in parentheses.
fn print(items: &[Sexp]) -> String {
    fn go(s: &Sexp, out: &mut String) {
        match s {
            Sexp::Atom(a) => out.push_str(a),
            Sexp::List(l) => {
                out.push('(');
                for (i, x) in l.iter().enumerate() {
                    if i > 0 {
                        out.push(' ');
                    }
                    go(x, out);
                }
                out.push(')');
            }
        }
    }
    let mut out = String::new();
    for (i, x) in items.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        go(x, &mut out);
    }
    out
}

fn depth_and_nodes(items: &[Sexp]) -> (usize, usize) {
    fn go(s: &Sexp, d: usize, acc: &mut (usize, usize)) {
        acc.0 = acc.0.max(d);
        match s {
            // An atom is one token, a list its two parentheses.
            Sexp::Atom(_) => acc.1 += 1,
            Sexp::List(l) => {
                acc.1 += 2;
                for x in l {
                    go(x, d + 1, acc);
                }
            }
        }
    }
    let mut acc = (0, 0);
    for x in items {
        go(x, 1, &mut acc);
    }
    acc
}

fn check_sexp(text: &str, limits: Limits) -> Result<(), TestCaseError> {
    match sexp::parse(text, limits) {
        Ok(items) => {
            let (depth, nodes) = depth_and_nodes(&items);
            prop_assert!(depth <= limits.max_depth + 1, "depth {} accepted", depth);
            prop_assert!(nodes <= limits.max_nodes, "{} nodes accepted", nodes);
            // Whatever is accepted prints to an equal expression.
            let printed = print(&items);
            let again = sexp::parse(&printed, limits)
                .map_err(|e| TestCaseError::fail(format!("{e} in {printed:?}")))?;
            prop_assert_eq!(again, items);
        }
        Err(e) => {
            prop_assert!(
                e.at <= text.len(),
                "offset {} of {} bytes",
                e.at,
                text.len()
            );
            prop_assert!(!e.what.is_empty());
            prop_assert!(e.to_string().starts_with("S-expression at byte "));
        }
    }
    Ok(())
}

/// Generated expressions: atoms of characters other than whitespace, parentheses and NUL.
fn sexp_tree() -> impl Strategy<Value = Vec<Sexp<'static>>> {
    const ATOMS: &[&str] = &[
        "a", "nd", "SLT", "1e-05", "-0", "nan", "é", "x.y/z", "\u{ffff}", "#", "\"q\"",
    ];
    let leaf = (0..ATOMS.len()).prop_map(|k| Sexp::Atom(ATOMS[k]));
    let tree = leaf.prop_recursive(8, 64, 6, |inner| {
        prop::collection::vec(inner, 0..6).prop_map(Sexp::List)
    });
    prop::collection::vec(tree, 0..5)
}

fn finite() -> impl Strategy<Value = f64> {
    any::<f64>().prop_filter("finite", |v| v.is_finite())
}

/// A percept and its text, printed with Rust's shortest round-trip form.
fn percept() -> impl Strategy<Value = (Percept, String)> {
    (
        finite(),
        prop::option::of(finite()),
        prop::option::of("[A-Za-z_]{1,12}"),
        prop::option::of(prop::array::uniform3(finite())),
        prop::option::of(prop::array::uniform3(finite())),
        prop::collection::vec(prop::option::of(finite()), 24),
        prop::collection::vec(
            prop::option::of((
                prop::array::uniform3(finite()),
                prop::array::uniform3(finite()),
            )),
            4,
        ),
        prop::option::of(prop::array::uniform3(finite())),
        prop::option::of(finite()),
    )
        .prop_map(|(t, gt, pm, gyr, acc, joints, feet, mypos, myorien)| {
            let mut p = Percept {
                time_s: t,
                game_time_s: gt,
                play_mode: pm.clone(),
                gyro_deg_s: gyr,
                accel_m_s2: acc,
                mypos_m: mypos,
                myorien_deg: myorien,
                ..Percept::default()
            };
            let mut s = format!("(time (now {t}))");
            if gt.is_some() || pm.is_some() {
                s.push_str("(GS");
                if let Some(g) = gt {
                    s += &format!(" (t {g})");
                }
                if let Some(m) = &pm {
                    s += &format!(" (pm {m})");
                }
                s.push(')');
            }
            if let Some([x, y, z]) = gyr {
                s += &format!("(GYR (n torso) (rt {x} {y} {z}))");
            }
            if let Some([x, y, z]) = acc {
                s += &format!("(ACC (n torso) (a {x} {y} {z}))");
            }
            let names = skillopt_sim::JOINT_NAMES_BY_ID;
            for (id, v) in joints.iter().enumerate() {
                if let Some(a) = v {
                    s += &format!("(HJ (n {}) (ax {a}))", names[id]);
                    p.joint_deg[id] = Some(*a);
                }
            }
            for (k, f) in feet.iter().enumerate() {
                if let Some((c, f)) = f {
                    s += &format!(
                        "(FRP (n {}) (c {} {} {}) (f {} {} {}))",
                        ["lf", "rf", "lf1", "rf1"][k],
                        c[0],
                        c[1],
                        c[2],
                        f[0],
                        f[1],
                        f[2]
                    );
                    p.foot[k] = Some(FootForce {
                        centre_m: *c,
                        force_n: *f,
                    });
                }
            }
            if mypos.is_some() || myorien.is_some() {
                s.push_str("(See");
                if let Some([x, y, z]) = mypos {
                    s += &format!(" (mypos {x} {y} {z})");
                }
                if let Some(o) = myorien {
                    s += &format!(" (myorien {o})");
                }
                s.push(')');
            }
            (p, s)
        })
}

fn check_percept(text: &str) -> Result<(), TestCaseError> {
    if let Err(e) = Percept::parse(text) {
        let msg = e.to_string();
        prop_assert!(msg.starts_with("percept"), "{}", msg);
        // The quoted piece of input is bounded, whatever the input's size.
        prop_assert!(msg.len() < 400, "{} bytes of error", msg.len());
    }
    Ok(())
}

fn check_monitor(texts: &[&str]) -> Result<(), TestCaseError> {
    let mut tr = SceneTracker::new();
    for t in texts {
        if let Err(e) = tr.handle(t) {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("monitor"), "{}", msg);
            prop_assert!(msg.len() < 400, "{} bytes of error", msg.len());
        }
    }
    Ok(())
}

/// A full state with `before` plain nodes, then a Nao torso (body Transform -> rotation
/// Transform -> mesh) whose body Transform carries `m`.
fn scene(before: usize, m: &[f64; 16], delta_m: &[f64; 16]) -> (String, String) {
    let slt = |m: &[f64; 16]| {
        let v: Vec<String> = m.iter().map(|x| x.to_string()).collect();
        format!("(SLT {})", v.join(" "))
    };
    let plain = "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1))".repeat(before);
    let full = format!(
        "((time 0))(RSG 0 1)({plain}(nd TRF {}(nd TRF (nd StaticMesh (load models/naobody4.obj)))))",
        slt(m)
    );
    let delta = format!(
        "((time 0))(RDS 0 1)({}(nd {}(nd)))",
        "(nd)".repeat(before),
        slt(delta_m)
    );
    (full, delta)
}

fn row(
    nj: usize,
    feet: usize,
    v: &[f64],
    (cycle, phase, exact, poses): (u32, &str, bool, bool),
) -> TraceRow {
    let mut it = v.iter().copied().cycle();
    let mut take = |n: usize| -> Vec<f64> { (0..n).map(|_| it.next().unwrap()).collect() };
    let t = take(8);
    let ga = take(6);
    TraceRow {
        cycle,
        time_s: take(1)[0],
        phase: phase.into(),
        cmd_rad_s: take(nj),
        joint_deg: take(nj),
        torso_pos_m: [t[0], t[1], t[2]],
        torso_quat_wxyz: [t[3], t[4], t[5], t[6]],
        torso_up_z: t[7],
        torso_exact: exact,
        gyro_deg_s: [ga[0], ga[1], ga[2]],
        acc_m_s2: [ga[3], ga[4], ga[5]],
        foot_force_n: take(3 * feet)
            .chunks(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect(),
        foot_pose: poses.then(|| {
            let v = take(14);
            let p = |k: usize| FootPose {
                pos_m: [v[k], v[k + 1], v[k + 2]],
                quat_wxyz: [v[k + 3], v[k + 4], v[k + 5], v[k + 6]],
            };
            [p(0), p(7)]
        }),
    }
}

fn trace() -> impl Strategy<Value = Trace> {
    (
        0u8..5,
        prop::collection::vec(("[a-z_]{1,10}", "[ -~]{0,20}"), 0..3),
        prop::collection::vec(
            (
                prop::collection::vec(-1e6f64..1e6, 1..20),
                any::<u32>(),
                "[a-z]{1,8}",
                any::<bool>(),
            ),
            0..4,
        ),
        any::<bool>(),
    )
        .prop_map(|(robot_type, extra, rows, poses)| {
            let nj = if robot_type == 4 { 24 } else { 22 };
            let feet = if nj > 22 { 4 } else { 2 };
            let mut meta = vec![("robot_type".to_string(), robot_type.to_string())];
            meta.extend(extra.into_iter().map(|(k, v)| (k, v.trim().to_string())));
            Trace {
                meta,
                robot_type,
                num_joints: nj,
                rows: rows
                    .iter()
                    .map(|(v, c, p, e)| row(nj, feet, v, (*c, p, *e, poses)))
                    .collect(),
            }
        })
}

fn check_trace(text: &str) -> Result<(), TestCaseError> {
    match Trace::parse_csv(text, "t.csv") {
        Ok(t) => {
            // Accepted: the written form reads back to the same trace.
            let again = Trace::parse_csv(&t.to_csv(), "t.csv")
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            prop_assert_eq!(again.to_csv(), t.to_csv());
        }
        Err(e) => {
            prop_assert_eq!(&e.file, "t.csv");
            prop_assert!(
                e.line <= text.lines().count(),
                "line {} of {}",
                e.line,
                text.lines().count()
            );
            prop_assert!(e.to_string().starts_with("t.csv:"));
        }
    }
    Ok(())
}

skillopt_testkit::fuzz_targets! {
    short = SHORT, long = LONG;

    fn sexp_inputs(
        text in prop_oneof![random_text(), edits().prop_map(|e| mutate(PERCEPT, &e))],
        small in any::<bool>(),
    ) {
        let limits = if small { Limits { max_depth: 3, max_nodes: 40 } } else { Limits::AGENT };
        check_sexp(&text, limits)?;
    }

    fn sexp_round_trip(items in sexp_tree()) {
        let text = print(&items);
        let back = sexp::parse(&text, Limits::MONITOR).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back, items);
    }

    fn percept_inputs(text in prop_oneof![random_text(), edits().prop_map(|e| mutate(PERCEPT, &e))]) {
        check_percept(&text)?;
    }

    fn percept_round_trip(p in percept()) {
        let (want, text) = p;
        let got = Percept::parse(&text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(format!("{got:?}"), format!("{want:?}"));
    }

    fn monitor_inputs(e1 in edits(), e2 in edits(), text in random_text()) {
        let (f, d) = (mutate(FULL, &e1), mutate(DELTA, &e2));
        check_monitor(&[&f, &d, &text])?;
        check_monitor(&[FULL, &d, &f])?;
    }

    fn monitor_round_trip(
        before in 0usize..6,
        m in prop::array::uniform16(-10.0f64..10.0),
        dm in prop::array::uniform16(-10.0f64..10.0),
    ) {
        let (full, delta) = scene(before, &m, &dm);
        let mut tr = SceneTracker::new();
        let u = tr.handle(&full).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(format!("{:?}", u.torso), format!("{:?}", Some(BodyPose::from_column_major(&m, true))));
        let u = tr.handle(&delta).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(format!("{:?}", u.torso), format!("{:?}", Some(BodyPose::from_column_major(&dm, true))));
    }

    fn trace_inputs(t in trace(), e in edits(), text in random_text()) {
        check_trace(&mutate(&t.to_csv(), &e))?;
        check_trace(&text)?;
        check_trace(&format!("# robot_type: 1\n{}\n{text}", header(22).join(",")))?;
    }

    fn trace_round_trip(t in trace()) {
        let text = t.to_csv();
        let back = Trace::parse_csv(&text, "t.csv").map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back.to_csv(), text);
        prop_assert_eq!(back.rows.len(), t.rows.len());
        prop_assert_eq!(&back.meta, &t.meta);
        for (a, b) in back.rows.iter().zip(&t.rows) {
            prop_assert_eq!((a.cycle, &a.phase, a.torso_exact), (b.cycle, &b.phase, b.torso_exact));
            // Values to their written precision (4 decimals for commands, 2 or 5 else).
            for (x, y) in a.cmd_rad_s.iter().zip(&b.cmd_rad_s) {
                prop_assert!((x - y).abs() <= 0.5e-4 * (1.0 + 1e-9) + y.abs() * 1e-15, "{} vs {}", x, y);
            }
        }
    }
}
