//! The decision space of the thesis's four behaviours as configs/*.toml select them: its size
//! against the thesis's counts, equalities/symmetries in every candidate, bounds never left,
//! apply(to_vector(b)) == b.

use std::path::{Path, PathBuf};

use rand::{RngExt, SeedableRng};
use skillopt_optimizer::config::Config;
use skillopt_optimizer::decision::{Target, VarKind};
use skillopt_optimizer::{AlgorithmSpec, DecisionSpace, RunParams};
use skillopt_skills::{Behavior, BehaviorKind, JointLimits, wire};

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(p)
}

/// The Nao's ranges by skill id (nao-model.md, SimSpark sign convention).
fn nao_limits() -> Vec<JointLimits> {
    let r: [(f64, f64); 24] = [
        (-120.0, 120.0),
        (-45.0, 45.0),
        (-90.0, 1.0),
        (-90.0, 1.0),
        (-25.0, 45.0),
        (-45.0, 25.0),
        (-25.0, 100.0),
        (-25.0, 100.0),
        (-130.0, 1.0),
        (-130.0, 1.0),
        (-45.0, 75.0),
        (-45.0, 75.0),
        (-45.0, 25.0),
        (-25.0, 45.0),
        (-120.0, 120.0),
        (-120.0, 120.0),
        (-1.0, 95.0),
        (-95.0, 1.0),
        (-120.0, 120.0),
        (-120.0, 120.0),
        (-90.0, 1.0),
        (-1.0, 90.0),
        (-1.0, 70.0),
        (-1.0, 70.0),
    ];
    r.iter()
        .map(|(a, b)| JointLimits {
            min_deg: *a,
            max_deg: *b,
            max_speed_rad_s: 7.0,
        })
        .collect()
}

fn load(config: &str) -> (Config, Behavior, DecisionSpace) {
    let path = repo(&format!("configs/{config}.toml"));
    let c = Config::load(&path).unwrap();
    let b = Behavior::load(c.behavior_path(&path)).unwrap();
    let d = DecisionSpace::new(&b, &c, &nao_limits()).unwrap_or_else(|e| panic!("{e}"));
    (c, b, d)
}

/// Every slot's sym pairs (as joint ids) with their relation in the original file.
fn slot_pairs(c: &Config, b: &Behavior) -> Vec<(usize, usize, usize, f64)> {
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!()
    };
    let mut out = vec![];
    for (slot, us) in &c.selection.per_unit {
        for p in us.sym.as_ref().map_or(&[][..], |s| &s.value[..]).chunks(2) {
            let (ja, jb) = ((p[0] - 1) as usize, (p[1] - 1) as usize);
            let moves = &s.slots[*slot].moves;
            let (Some(a), Some(bb)) = (
                moves.iter().find(|m| m.joint == ja),
                moves.iter().find(|m| m.joint == jb),
            ) else {
                continue;
            };
            let rel = if a.angle_deg.value == bb.angle_deg.value {
                1.0
            } else {
                -1.0
            };
            out.push((*slot, ja, jb, rel));
        }
    }
    out
}

fn angle(b: &Behavior, slot: usize, joint: usize) -> f64 {
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!()
    };
    s.slots[slot]
        .moves
        .iter()
        .find(|m| m.joint == joint)
        .unwrap()
        .angle_deg
        .value
}

/// Random candidates inside the bounds, on the grid `apply` writes (see `DecisionSpace::snap`),
/// so `to_vector(apply(x)) == x` holds for them.
fn random_candidates(d: &DecisionSpace, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let x: Vec<f64> = d
                .variables
                .iter()
                .map(|v| v.lower + (v.upper - v.lower) * rng.random::<f64>())
                .collect();
            d.snap(&x)
        })
        .collect()
}

/// Every number of a slot behaviour within its bounds: angles within the joint's limits
/// (or as far out as the original was), deltas >= 0.
fn check_slot_bounds(orig: &Behavior, b: &Behavior, limits: &[JointLimits]) {
    let (BehaviorKind::Slot(o), BehaviorKind::Slot(s)) = (&orig.kind, &b.kind) else {
        panic!()
    };
    for (so, sl) in o.slots.iter().zip(&s.slots) {
        assert!(
            sl.delta_s.value >= 0.0_f64.min(so.delta_s.value),
            "delta {}",
            sl.delta_s.value
        );
        for (mo, m) in so.moves.iter().zip(&sl.moves) {
            let l = limits[m.joint];
            let (lo, hi) = (
                l.min_deg.min(mo.angle_deg.value),
                l.max_deg.max(mo.angle_deg.value),
            );
            assert!(
                m.angle_deg.value >= lo && m.angle_deg.value <= hi,
                "joint {} at {} outside [{lo}, {hi}]",
                m.joint,
                m.angle_deg.value
            );
        }
    }
}

#[test]
fn getupback_space_matches_the_thesis_and_keeps_its_equalities() {
    let (c, b, d) = load("getupback");
    eprintln!("GetUpBack: {} variables; notes: {:?}", d.len(), d.notes);
    // Thesis 6.2.3 counts 47 decision variables (slots 1-9 with left = right, slot 10's delta);
    // A.1's selection on the reconstructed file gives 48 (slot 5's ankle rolls, -26.47 and 25,
    // are in no pair and count twice).
    assert_eq!(
        d.len(),
        48,
        "{:#?}",
        d.variables.iter().map(|v| &v.name).collect::<Vec<_>>()
    );
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b, "apply(to_vector(b)) == b");
    let pairs = slot_pairs(&c, &b);
    assert!(
        pairs.len() > 30 && pairs.iter().any(|p| p.3 < 0.0),
        "equal and mirrored pairs: {pairs:?}"
    );
    let limits = nao_limits();
    for x in random_candidates(&d, 200, 1) {
        let y = d.apply(&b, &x);
        for (slot, ja, jb, rel) in &pairs {
            assert_eq!(
                angle(&y, *slot, *jb),
                rel * angle(&y, *slot, *ja),
                "slot {slot} joints {ja}/{jb}"
            );
        }
        check_slot_bounds(&b, &y, &limits);
        assert_eq!(d.to_vector(&y), x, "to_vector(apply(x)) == x");
    }
    // Only slot 10's delta there, not its angles; slot 0 untouched.
    assert!(
        d.variables
            .iter()
            .any(|v| v.target == Target::SlotDelta { slot: 10 })
    );
    assert!(!d.variables.iter().any(|v| matches!(
        v.target,
        Target::SlotAngle { slot: 10, .. }
            | Target::SlotAngle { slot: 0, .. }
            | Target::SlotDelta { slot: 0 }
    )));
}

#[test]
fn getupfront_space_matches_the_thesis() {
    let (_, b, d) = load("getupfront");
    eprintln!("GetUpFront: {} variables; notes: {:?}", d.len(), d.notes);
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
    // Thesis 6.3.3 counts 39 variables; A.2's lists (renumbered, see configs/getupfront.toml)
    // give 36 on the reconstructed file: 8 deltas and 28 left/right pairs, nothing skipped.
    assert!(d.notes.is_empty(), "{:?}", d.notes);
    assert_eq!(d.len(), 36);
}

#[test]
fn an_algorithm_run_never_leaves_the_bounds_nor_breaks_an_equality() {
    let (c, b, d) = load("getupback");
    let pairs = slot_pairs(&c, &b);
    let space = d.search_space();
    let limits = nao_limits();
    for name in ["hcr", "cmaes", "ga"] {
        let spec = AlgorithmSpec::default_for(name).unwrap();
        let mut alg = spec.build(
            space.clone(),
            d.to_vector(&b),
            RunParams {
                seed: 3,
                num_thread: 6,
                n_max: None,
                sigma0: Some(20.0),
            },
        );
        for _ in 0..30 {
            let batch = alg.ask(0);
            let mut scores = vec![];
            for x in &batch {
                assert!(space.contains(x));
                let y = d.apply(&b, x);
                check_slot_bounds(&b, &y, &limits);
                for (slot, ja, jb, rel) in &pairs {
                    assert_eq!(angle(&y, *slot, *jb), rel * angle(&y, *slot, *ja));
                }
                // push towards the walls: maximize every angle
                scores.push(-x.iter().sum::<f64>());
            }
            alg.tell(&scores);
        }
    }
}

#[test]
fn sideleft_keeps_amplitudes_opposite_and_one_common_period() {
    let (_, b, d) = load("sideleft");
    eprintln!(
        "SideLeft: {} variables: {:?}",
        d.len(),
        d.variables.iter().map(|v| &v.name).collect::<Vec<_>>()
    );
    // The period, 5 amplitude pairs, 10 phases (the thesis counts 11: see docs/optimizers.md).
    assert_eq!(d.len(), 16);
    assert_eq!(
        d.variables
            .iter()
            .filter(|v| v.kind == VarKind::Amplitude)
            .count(),
        5
    );
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
    for x in random_candidates(&d, 200, 2) {
        let y = d.apply(&b, &x);
        let BehaviorKind::Cpg(cpg) = &y.kind else {
            panic!()
        };
        let amp = |j: usize| {
            cpg.patterns
                .iter()
                .find(|p| p.joint == j)
                .unwrap()
                .amplitude_deg
                .value
        };
        for j in [4, 6, 8, 10, 12] {
            assert_eq!(amp(j + 1), -amp(j), "joints {j}/{}", j + 1);
        }
        assert!(cpg.period_s.value >= 0.04);
        assert!(
            cpg.patterns
                .iter()
                .all(|p| p.period_s.value == cpg.period_s.value),
            "one common period"
        );
        // untouched: hip yaw-pitch and arms
        let BehaviorKind::Cpg(orig) = &b.kind else {
            panic!()
        };
        for j in [2, 3, 14, 15] {
            let (p, o) = (
                cpg.patterns.iter().find(|p| p.joint == j).unwrap(),
                orig.patterns.iter().find(|p| p.joint == j).unwrap(),
            );
            assert_eq!(
                (p.amplitude_deg.value, p.phase_rad.value, p.offset_deg.value),
                (o.amplitude_deg.value, o.phase_rad.value, o.offset_deg.value)
            );
        }
    }
}

#[test]
fn rotate40_has_the_thesis_21_variables() {
    let (_, b, d) = load("rotate40");
    assert_eq!(d.len(), 21, "thesis 6.5.3: 21 decision variables");
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
}

#[test]
fn a_leading_minus_makes_cpg_amplitudes_equal() {
    let path = repo("configs/sideleft.toml");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "sym = [5, 6, 7, 8, 9, 10, 11, 12, 13, 14]",
        "sym = [3, -4]\njoints = [3, 4]",
    );
    let text = text.replacen("joints = [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]\n", "", 1);
    let c = Config::parse(&text, "x.toml").unwrap();
    let b = Behavior::load(c.behavior_path(&path)).unwrap();
    let d = DecisionSpace::new(&b, &c, &nao_limits()).unwrap();
    // ids 2/3 (hip yaw-pitch) have equal amplitudes (-15, -15) in SideLeft
    let amps: Vec<_> = d
        .variables
        .iter()
        .filter(|v| v.kind == VarKind::Amplitude)
        .collect();
    assert_eq!(amps.len(), 1);
    assert_eq!(amps[0].followers.len(), 1);
    assert_eq!(amps[0].followers[0].1, 1.0);
}

#[test]
fn out_of_range_and_broken_equalities_are_errors_with_the_line() {
    let path = repo("configs/getupback.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let bad = text.replace(
        "slots = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]",
        "slots = [1, 2, 3, 4, 5, 6, 7, 8, 9, 11]",
    );
    let c = Config::parse(&bad, "bad.toml").unwrap();
    let b = Behavior::load(c.behavior_path(&path)).unwrap();
    let e = DecisionSpace::new(&b, &c, &nao_limits())
        .unwrap_err()
        .to_string();
    let line = bad.lines().position(|l| l.starts_with("slots =")).unwrap() + 1;
    assert!(
        e.starts_with(&format!("bad.toml:{line}:"))
            && e.contains("slot 11 out of range")
            && e.contains("11 slots"),
        "{e}"
    );
    // slot 1 moves ids 6/7 to 100/100 and ids 8/9 to 0/0: pairing 6 with 8 is neither equal nor opposite
    let bad = text.replace(
        "[slot.1]\njoints = []\nsym = [7, 8, 9, 10, 11, 12, 15, 16]",
        "[slot.1]\njoints = []\nsym = [7, 9]",
    );
    let c = Config::parse(&bad, "bad.toml").unwrap();
    let e = DecisionSpace::new(&b, &c, &nao_limits())
        .unwrap_err()
        .to_string();
    assert!(e.contains("neither equal nor opposite"), "{e}");
    let e = DecisionSpace::new(&b, &Config::parse(&text, "x").unwrap(), &nao_limits()[..10])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no joint limits for joint id"), "{e}");
}

#[test]
fn step_behaviours_select_waits_and_joints() {
    use skillopt_skills::{Dialect, Step, StepBehavior, StepController, StepMove, Value};
    let mv = |joint: usize, a: f64| StepMove {
        joint,
        joint_entity: None,
        angle_deg: Value::lit(a),
        speed_deg_s: None,
    };
    let step = |wait: f64, moves: Vec<StepMove>| Step {
        wait_s: Value::lit(wait),
        controller: StepController::Normal,
        power: None,
        add_power: None,
        moves,
    };
    let b = Behavior {
        name: "Kick".into(),
        dialect: Dialect::Fcp2010,
        kind: BehaviorKind::Step(StepBehavior {
            steps: vec![
                step(0.3, vec![mv(6, 20.0), mv(7, 20.0)]),
                step(0.2, vec![mv(4, 10.0), mv(5, -10.0), mv(8, -40.0)]),
            ],
        }),
        entities: vec![],
        description: None,
        auto_head: None,
        param_index: None,
    };
    let text = r#"
behavior = "kick.xml"
type = "StepBehavior"
objective = "kick_distance"
algorithm = "hcr"
num_exp = 3
n_max = 10
num_thread = 2
min_change = -5.0
max_change = 5.0
min_change_delta = -0.1
max_change_delta = 0.1
steps = [1]
[step.1]
joints = [0, 5, 6, 9]
sym = [5, 6]
"#;
    let c = Config::parse(text, "kick.toml").unwrap();
    let d = DecisionSpace::new(&b, &c, &nao_limits()).unwrap();
    // step 1's wait, the hip-roll pair (mirrored: 10 / -10) and the knee
    assert_eq!(d.len(), 3, "{:?}", d.variables);
    assert_eq!(d.variables[0].target, Target::StepWait { step: 1 });
    assert_eq!(d.variables[0].kind, VarKind::Time);
    assert_eq!(
        (d.variables[0].change_min, d.variables[0].change_max),
        (-0.1, 0.1)
    );
    assert_eq!(
        d.variables[1].followers,
        vec![(
            Target::StepAngle {
                step: 1,
                move_index: 1
            },
            -1.0
        )]
    );
    // hip roll pair bounds: left [-25, 45], right [-45, 25] mirrored -> [-25, 45]
    assert_eq!((d.variables[1].lower, d.variables[1].upper), (-25.0, 45.0));
    let y = d.apply(&b, &[0.0, 30.0, -100.0]);
    let BehaviorKind::Step(s) = &y.kind else {
        panic!()
    };
    assert_eq!(s.steps[1].wait_s.value, 0.0);
    assert_eq!(
        (
            s.steps[1].moves[0].angle_deg.value,
            s.steps[1].moves[1].angle_deg.value
        ),
        (30.0, -30.0)
    );
    assert_eq!(
        s.steps[0],
        match &b.kind {
            BehaviorKind::Step(s) => s.steps[0].clone(),
            _ => unreachable!(),
        }
    );
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
}

#[test]
fn applied_values_are_snapped_to_the_written_precision_and_round_trip_exactly() {
    use skillopt_optimizer::decision::{round_score, snap, snap_within};
    for config in ["getupback", "sideleft", "rotate40"] {
        let (_, b, d) = load(config);
        let space = d.search_space();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..50 {
            // Raw candidates (what an algorithm asks for), not on the grid.
            let x: Vec<f64> = d
                .variables
                .iter()
                .map(|v| v.lower + (v.upper - v.lower) * rng.random::<f64>())
                .collect();
            let y = d.apply(&b, &x);
            let written = d.to_vector(&y);
            for (v, (w, xi)) in d.variables.iter().zip(written.iter().zip(&x)) {
                // On the grid of its kind, within half a step of the candidate, inside the bounds.
                let scale = 10f64.powi(v.kind.decimals());
                assert_eq!(snap(*w, v.kind.decimals()), *w, "{}: {w}", v.name);
                assert!(
                    (w - xi).abs() <= 0.5 / scale + 1e-12,
                    "{}: {xi} -> {w}",
                    v.name
                );
                assert!(*w >= v.lower && *w <= v.upper, "{}: {w}", v.name);
                // Its shortest form is short: at most the kind's decimals after the point.
                let text = format!("{w}");
                let decimals = text.split('.').nth(1).map_or(0, str::len);
                assert!(decimals <= v.kind.decimals() as usize, "{}: {text}", v.name);
            }
            assert!(space.contains(&written));
            // The value written is the value evaluated: write -> read gives the same numbers
            // bit for bit (the wire string is their shortest round-trip form) and the same
            // text written again (the declarations the writer updated are in `back`'s model,
            // not in `y`'s), and applying the written values again changes nothing.
            let xml = y.to_xml();
            let back = Behavior::from_str(&xml, &y.name).unwrap();
            assert_eq!(wire::encode(&back), wire::encode(&y));
            assert_eq!(back.to_xml(), xml);
            let again = Behavior::from_str(&back.to_xml(), &y.name).unwrap();
            assert_eq!(format!("{again:?}"), format!("{back:?}"));
            assert_eq!(d.apply(&b, &written), y);
        }
    }
    // Snapping: nearest grid value, kept inside the bounds; non-finite and huge values kept.
    assert_eq!(format!("{}", snap(-130.00000002334068, 2)), "-130");
    assert_eq!(format!("{}", snap(0.123456789, 4)), "0.1235");
    assert_eq!(snap_within(0.24695, 4, 0.04, 0.246912), 0.2469);
    assert_eq!(snap_within(0.04001, 4, 0.040005, 1.0), 0.0401);
    assert_eq!(
        snap_within(0.123, 2, 0.1231, 0.1239),
        0.123,
        "no grid value inside: kept"
    );
    assert_eq!(snap(1e300, 4), 1e300);
    assert!(snap(f64::NAN, 2).is_nan());
    // Scores for people.
    assert_eq!(format!("{}", round_score(-992.3999999999999)), "-992.4");
    assert_eq!(round_score(1000.0), 1000.0);
    assert_eq!(round_score(f64::INFINITY), f64::INFINITY);
}

#[test]
fn try_apply_reports_a_candidate_that_does_not_fit() {
    let (_, b, d) = load("getupback");
    let e = d.try_apply(&b, &[1.0, 2.0]).unwrap_err();
    assert!(e.contains("candidate has 2 values"), "{e}");
    let (_, other, _) = load("sideleft");
    let e = d.try_apply(&other, &d.to_vector(&b)).unwrap_err();
    assert!(e.contains("does not fit behaviour"), "{e}");
}

/// configs/walk.toml and configs/kick.toml (issue 14): the walk's 17 variables keep the rolls
/// of both legs equal and the pitches opposite in every candidate; the kick's 18 keep the
/// paired rolls equal; both round-trip their original.
#[test]
fn walk_and_kick_configs_keep_their_pairs() {
    let (_, b, d) = load("walk");
    // The period, 6 amplitude groups (hip roll, hip pitch, knee, ankle pitch, ankle roll,
    // arms), 10 leg offsets; phases are not varied.
    assert_eq!(
        d.len(),
        17,
        "{:?}",
        d.variables.iter().map(|v| &v.name).collect::<Vec<_>>()
    );
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
    for x in random_candidates(&d, 100, 3) {
        let y = d.apply(&b, &x);
        let BehaviorKind::Cpg(cpg) = &y.kind else {
            panic!()
        };
        let pat = |j: usize| cpg.patterns.iter().find(|p| p.joint == j).unwrap();
        for (l, r, same) in [
            (4, 5, true),
            (12, 13, true),
            (6, 7, false),
            (8, 9, false),
            (10, 11, false),
        ] {
            let (a, c) = (pat(l).amplitude_deg.value, pat(r).amplitude_deg.value);
            assert_eq!(a, if same { c } else { -c }, "ids {l}/{r}");
            assert_eq!(pat(l).phase_rad, pat(r).phase_rad, "phases are fixed");
        }
    }
    let (_, b, d) = load("kick");
    assert_eq!(d.len(), 18);
    assert_eq!(d.apply(&b, &d.to_vector(&b)), b);
    for x in random_candidates(&d, 100, 4) {
        let y = d.apply(&b, &x);
        let BehaviorKind::Slot(s) = &y.kind else {
            panic!()
        };
        for slot in [0, 3] {
            let angle = |j: usize| {
                s.slots[slot]
                    .moves
                    .iter()
                    .find(|m| m.joint == j)
                    .unwrap()
                    .angle_deg
                    .value
            };
            assert_eq!(angle(4), angle(5), "slot {slot} hip rolls");
            assert_eq!(angle(12), angle(13), "slot {slot} ankle rolls");
        }
    }
}

/// Every Nao config in configs/ (the top level and configs/robust/) parses, its behaviour
/// loads, its decision space builds on the Nao's limits and round-trips the file's own values:
/// a config added for a run (session 15 added four) cannot rot unnoticed.
#[test]
fn every_nao_config_builds_its_decision_space() {
    let mut names = Vec::new();
    for dir in ["configs", "configs/robust"] {
        for e in std::fs::read_dir(repo(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                names.push(p);
            }
        }
    }
    names.sort();
    assert!(names.len() >= 15, "{names:?}");
    for path in &names {
        let c = Config::load(path).unwrap_or_else(|e| panic!("{e}"));
        let Ok(b) = Behavior::load(c.behavior_path(path)) else {
            // The demo config names no file (it builds its behaviour in the CLI).
            assert!(path.ends_with("demo.toml"), "{}: behaviour", path.display());
            continue;
        };
        let d = DecisionSpace::new(&b, &c, &nao_limits())
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(!d.variables.is_empty(), "{}", path.display());
        assert_eq!(d.apply(&b, &d.to_vector(&b)), b, "{}", path.display());
    }
}

/// The walk engine's space (configs/walk_engine.toml): one variable per selected parameter,
/// in the config's order, each with the parameter's own range and change width; candidates
/// inside the bounds come back bit for bit through apply and to_vector.
#[test]
fn the_walk_engine_selects_its_parameters_by_name() {
    use skillopt_skills::WalkParam;
    let (c, b, d) = load("walk_engine");
    assert!(matches!(b.kind, BehaviorKind::Walk(_)));
    let names: Vec<&str> = d.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names.len(), 12, "{names:?}");
    assert!(!names.contains(&"sway_phase_rad"), "{names:?}");
    for v in &d.variables {
        let VarKind::Walk { param } = v.kind else {
            panic!("{v:?}")
        };
        let i = param.info();
        assert_eq!(v.name, i.name);
        assert_eq!((v.lower, v.upper), (i.lower, i.upper), "{}", v.name);
        assert_eq!((v.change_min, v.change_max), (-i.change, i.change));
        assert_eq!(v.target, Target::WalkParam { param });
    }
    for x in random_candidates(&d, 50, 7) {
        let applied = d.apply(&b, &x);
        assert_eq!(d.to_vector(&applied), x);
        let BehaviorKind::Walk(w) = &applied.kind else {
            panic!()
        };
        // The unselected parameter stays as the file has it.
        assert_eq!(
            w.get(WalkParam::SwayPhaseRad),
            match &b.kind {
                BehaviorKind::Walk(w0) => w0.get(WalkParam::SwayPhaseRad),
                _ => unreachable!(),
            }
        );
    }
    // With no `params` every parameter is a variable.
    let text = std::fs::read_to_string(repo("configs/walk_engine.toml")).unwrap();
    let start = text.find("params = [").unwrap();
    let end = start + text[start..].find(']').unwrap() + 1;
    let all = format!("{}{}", &text[..start], &text[end..]);
    let c2 = Config::parse(&all, "all.toml").unwrap();
    let d2 = DecisionSpace::new(&b, &c2, &nao_limits()).unwrap();
    assert_eq!(d2.variables.len(), WalkParam::ALL.len());
    assert_eq!(c.behavior_type, c2.behavior_type);
}
