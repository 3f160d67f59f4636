//! The config: the thesis's appendix-A files convert and validate, configs/*.toml hold the
//! tables' values, and bad files get errors naming file, line and what was expected.

use std::path::Path;

use skillopt_optimizer::config::{BehaviorType, Config, MAX_LIST};
use skillopt_optimizer::convert::convert_config;
use skillopt_optimizer::{AlgorithmSpec, Objective};

fn repo(p: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(p)
        .display()
        .to_string()
}

fn read(p: &str) -> String {
    std::fs::read_to_string(repo(p)).unwrap()
}

fn thesis(name: &str) -> Config {
    let toml = convert_config(&read(&format!("configs/thesis/{name}.conf"))).unwrap();
    Config::parse(&toml, &format!("{name}.conf (converted)"))
        .unwrap_or_else(|e| panic!("{e}\n{toml}"))
}

#[test]
fn appendix_a1_getupback_converts_and_validates() {
    let c = thesis("getupback");
    assert_eq!(c.behavior_type, BehaviorType::Slot);
    assert_eq!(c.algorithm, AlgorithmSpec::Hcr);
    assert!(matches!(c.objective, Objective::GetUp(w) if w.w_t == 10.0 && w.w_s == 500.0));
    assert_eq!(
        (c.num_exp, c.run.num_thread, c.run.n_max),
        (14, 6, Some(500))
    );
    assert_eq!((c.change.min_change, c.change.max_change), (-5.0, 5.0));
    assert_eq!(
        (c.change.min_change_delta, c.change.max_change_delta),
        (-0.4, 0.4)
    );
    assert_eq!(c.server_restart_time_s, Some(400));
    assert_eq!(
        c.selection.units.as_ref().unwrap().value,
        (1..=10).collect::<Vec<i64>>()
    );
    assert_eq!(c.selection.per_unit.len(), 10);
    assert_eq!(
        c.selection.per_unit[&10].items.as_ref().unwrap().value,
        vec![0]
    );
    assert_eq!(
        c.selection.per_unit[&4].sym.as_ref().unwrap().value,
        vec![3, 4, 5, 6, 9, 10, 13, 14, 15, 16]
    );
    assert!(
        c.selection.per_unit[&1]
            .items
            .as_ref()
            .unwrap()
            .value
            .is_empty(),
        "slot1 = [] (all joints)"
    );
}

#[test]
fn appendix_a2_getupfront_converts_and_validates() {
    let c = thesis("getupfront");
    assert_eq!(c.num_exp, 9);
    assert_eq!(
        c.selection.per_unit[&7].items.as_ref().unwrap().value,
        vec![0, 3, 4, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
    );
    assert_eq!(
        c.selection.per_unit[&9].sym.as_ref().unwrap().value,
        Vec::<i64>::new()
    );
}

#[test]
fn appendix_a3_sideleft_converts_and_validates() {
    let c = thesis("sideleft");
    assert_eq!(c.behavior_type, BehaviorType::Cpg);
    assert!(matches!(c.algorithm, AlgorithmSpec::Tabu(ref t) if t.listsize == 500));
    assert!(matches!(c.objective, Objective::SideWalk(_)));
    assert_eq!(
        (c.change.min_change, c.change.max_change_delta, c.num_exp),
        (-8.0, 1.0, 3)
    );
    assert_eq!(
        c.selection.sym.as_ref().unwrap().value,
        (5..=14).collect::<Vec<i64>>()
    );
    assert_eq!(
        c.selection.per_unit[&0].items.as_ref().unwrap().value,
        vec![0]
    );
    assert_eq!(
        c.selection.per_unit[&14].items.as_ref().unwrap().value,
        vec![0, 1, 2]
    );
}

#[test]
fn appendix_a4_rotate_converts_and_validates() {
    let c = thesis("rotate40");
    assert!(
        matches!(c.objective, Objective::RotateAround(r) if r.target_y_m == -0.4 && r.target_x_m == 0.4 && r.w_s == 5000.0)
    );
    assert!(matches!(c.algorithm, AlgorithmSpec::Tabu(ref t) if t.listsize == 1000));
    assert_eq!(c.selection.sym.as_ref().unwrap().value, Vec::<i64>::new());
}

#[test]
fn conversion_keeps_comments_and_writes_tables() {
    let toml = convert_config(&read("configs/thesis/getupback.conf")).unwrap();
    assert!(
        toml.contains("# In a slot behavior, 0 is the delta. joints start at 1"),
        "{toml}"
    );
    assert!(
        toml.contains("[slot.10]\njoints = [0] # delta in the \"zeroWalk\" slot\nsym = []"),
        "{toml}"
    );
    assert!(toml.contains("num_exp = 14\n"));
    assert!(toml.contains("objective = \"get_up\"\n"));
}

#[test]
fn the_project_configs_hold_the_thesis_tables() {
    // RotAroundLeft40 starts from the adjusted file (leg amplitudes x 0.9, docs/skills.md).
    for (name, behavior) in [
        ("getupback", "original/GetUpBack"),
        ("getupfront", "original/GetUpFront"),
        ("sideleft", "original/SideLeft"),
        ("rotate40", "adjusted/RotAroundLeft40"),
    ] {
        let path = repo(&format!("configs/{name}.toml"));
        let c = Config::load(Path::new(&path)).unwrap_or_else(|e| panic!("{e}"));
        let b = c.behavior_path(Path::new(&path));
        assert!(
            b.ends_with(format!("behaviors/thesis/{behavior}.xml")),
            "{}",
            b.display()
        );
        assert!(b.exists(), "{} is missing", b.display());
        // Every algorithm of the tables can be chosen with the same file.
        for alg in ["hc", "hcr", "sa", "tabu", "ga"] {
            Config::parse_with_algorithm(&read(&format!("configs/{name}.toml")), name, Some(alg))
                .unwrap();
        }
    }
    let back = read("configs/getupback.toml");
    let sa = Config::parse_with_algorithm(&back, "getupback", Some("sa")).unwrap();
    assert!(
        matches!(sa.algorithm, AlgorithmSpec::Sa(p) if p.temperature == 450.0 && p.cool == 0.95 && p.restart == 30)
    );
    let ga = Config::parse_with_algorithm(&back, "getupback", Some("ga")).unwrap();
    assert!(
        matches!(ga.algorithm, AlgorithmSpec::Ga(ref p) if p.pop_size == 24 && p.n_elite == 6 && p.p_mutate == 0.5 && p.p_crossover == 0.2)
    );
    let side = Config::parse_with_algorithm(&read("configs/sideleft.toml"), "sideleft", Some("sa"))
        .unwrap();
    assert!(
        matches!(side.algorithm, AlgorithmSpec::Sa(p) if p.temperature == 150.0 && p.restart == 20)
    );
    let c = Config::parse(&read("configs/sideleft.toml"), "sideleft").unwrap();
    assert_eq!((c.num_exp, c.run.num_thread), (6, 4));
}

fn base() -> String {
    read("configs/getupback.toml")
}

fn error(text: &str) -> String {
    Config::parse(text, "bad.toml").unwrap_err().to_string()
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn an_unknown_key_is_named_with_its_line() {
    let text = base().replace("num_exp = 14", "num_exp = 14\nnum_exps = 3");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "num_exps"))),
        "{e}"
    );
    assert!(e.contains("num_exps"), "{e}");
}

#[test]
fn a_wrong_type_is_named_with_its_line() {
    let text = base().replace("num_exp = 14", "num_exp = \"14\"");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "num_exp"))),
        "{e}"
    );
    assert!(e.contains("integer") || e.contains("i64"), "{e}");
}

#[test]
fn a_missing_required_value_is_named() {
    let text = base().replace("num_thread = 6\n", "");
    let e = error(&text);
    assert!(e.contains("num_thread"), "{e}");
    let text = base()
        .replace("algorithm = \"hcr\"", "algorithm = \"sa\"")
        .replace("temperature = 450.0 ", "");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "algorithm ="))),
        "{e}"
    );
    assert!(e.contains("`temperature`"), "{e}");
}

#[test]
fn an_index_out_of_range_is_named_with_its_line() {
    let text = base().replace(
        "[slot.6]\njoints = []\nsym = [15, 16]",
        "[slot.6]\njoints = []\nsym = [15, 26]",
    );
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "[15, 26]"))),
        "{e}"
    );
    assert!(e.contains("26") && e.contains("out of range"), "{e}");
    let text = base()
        .replace("p_mutate = 0.5", "p_mutate = 1.5")
        .replace("algorithm = \"hcr\"", "algorithm = \"ga\"");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "p_mutate"))) && e.contains("[0, 1]"),
        "{e}"
    );
    let text = base()
        .replace("n_elite = 6", "n_elite = 24")
        .replace("algorithm = \"hcr\"", "algorithm = \"ga\"");
    assert!(error(&text).contains("smaller than `pop_size`"));
}

#[test]
fn unknown_names_and_misplaced_keys_are_errors() {
    let e = error(&base().replace("\"get_up\"", "\"getUp\""));
    assert!(
        e.contains("unknown `objective`") && e.contains("get_up"),
        "{e}"
    );
    let e = error(&base().replace("algorithm = \"hcr\"", "algorithm = \"de\""));
    assert!(
        e.contains("unknown `algorithm`") && e.contains("cmaes"),
        "{e}"
    );
    let text = base().replace("slots = [", "joints = [1]\nslots = [");
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{}:", line_of(&text, "joints = [1]")))
            && e.contains("does not apply"),
        "{e}"
    );
    let e = error(&(base() + "\n[weights]\nw_q = 3.0\n"));
    assert!(e.contains("[weights]") && e.contains("w_q"), "{e}");
    let ok = Config::parse(&(base() + "\n[weights]\nw_t = 20.0\n"), "x").unwrap();
    assert!(matches!(ok.objective, Objective::GetUp(w) if w.w_t == 20.0 && w.w_s == 500.0));
}

#[test]
fn the_shaped_get_up_is_chosen_by_name_and_its_weights_are_checked() {
    let shaped = base().replace("\"get_up\"", "\"get_up_shaped\"");
    let c = Config::parse(&shaped, "x").unwrap();
    assert!(
        matches!(c.objective, Objective::GetUpShaped(w)
            if w.w_t == 10.0 && w.w_s == 500.0 && w.w_m == 200.0),
        "{:?}",
        c.objective
    );
    let c = Config::parse(&(shaped.clone() + "\n[weights]\nw_m = 350.0\n"), "x").unwrap();
    assert!(matches!(c.objective, Objective::GetUpShaped(w) if w.w_m == 350.0));
    // the thesis's objective stays the default meaning of "get_up"
    let c = Config::parse(&base(), "x").unwrap();
    assert!(matches!(c.objective, Objective::GetUp(_)));
    // a misspelt name lists the right one
    let e = error(&base().replace("\"get_up\"", "\"get_up_shapd\""));
    assert!(
        e.contains("unknown `objective` \"get_up_shapd\"") && e.contains("get_up_shaped"),
        "{e}"
    );
    // a hold weight that could rank a fall above a get-up
    let e = error(&(shaped.clone() + "\n[weights]\nw_m = 600.0\n"));
    assert!(e.contains("[weights]") && e.contains("w_m < w_s"), "{e}");
    // the thesis's get_up has no w_m
    let e = error(&(base() + "\n[weights]\nw_m = 100.0\n"));
    assert!(e.contains("w_m"), "{e}");
}

#[test]
fn thesis_syntax_errors_name_the_line() {
    let e = convert_config("numExp = 3;\nnMax = 5\nnumThread = 2;").unwrap_err();
    assert_eq!(e.line, 2, "{e}");
    let e = convert_config("numExp = 3;\n\nfoo = 1;").unwrap_err();
    assert_eq!(e.line, 3);
    assert!(e.message.contains("unknown parameter `foo`"), "{e}");
    let e = convert_config("/* never closed\nnumExp = 3;").unwrap_err();
    assert_eq!(e.line, 1);
    assert!(e.message.contains("*/"));
    let e = convert_config("slots = [1, x];").unwrap_err();
    assert!(e.message.contains("\"x\""), "{e}");
    let e = convert_config("nMax = 1;\nnMax = 2;").unwrap_err();
    assert!(e.message.contains("twice"), "{e}");
    // The same table spelled twice (found by the fuzz target: the TOML had `params` twice).
    let e = convert_config("joint9 = [0, 1];\njoint09 = [0];").unwrap_err();
    assert_eq!(e.line, 2, "{e}");
    assert!(
        e.message
            .contains("`joint09` is set twice (first on line 1 as `joint9`)"),
        "{e}"
    );
    // Other numbered keys of the same number are different things.
    assert!(convert_config("slot3 = [1];\nsym3 = [2, 3];").is_ok());
}

#[test]
fn mirrored_thesis_objectives_get_mirrored_targets() {
    let text = read("configs/thesis/sideleft.conf").replace("\"sideLeft\"", "\"sideRight\"");
    let c = Config::parse(&convert_config(&text).unwrap(), "sideright").unwrap();
    assert!(
        matches!(c.objective, Objective::SideWalk(w) if w.y_sign == -1.0),
        "{:?}",
        c.objective
    );
    let text = read("configs/thesis/rotate40.conf")
        .replace("objectiveRotateLeft40", "objectiveRotateRight40");
    let c = Config::parse(&convert_config(&text).unwrap(), "rotright").unwrap();
    assert!(
        matches!(c.objective, Objective::RotateAround(r) if r.target_y_m == 0.4 && r.target_direction_deg == -90.0)
    );
}

#[test]
fn robust_scoring_is_on_in_the_project_configs_and_off_in_the_thesis_ones() {
    use skillopt_optimizer::config::Robust;
    for (name, k) in [
        ("getupback", 14),
        ("getupfront", 9),
        ("sideleft", 6),
        ("rotate40", 6),
    ] {
        let c = Config::parse(&read(&format!("configs/{name}.toml")), name).unwrap();
        assert_eq!(
            c.robust,
            Robust {
                confirm_experiments: k,
                per_round: 1,
                physics: Vec::new(),
            },
            "{name}"
        );
        assert_eq!(c.robust.confirm_experiments, c.num_exp, "{name}");
        assert!(thesis(name).robust == Robust::default() && !thesis(name).robust.enabled());
    }
    // The heading term: ours in configs/sideleft.toml, the thesis's eq. 6.5 (w_h = 0) in A.3.
    let side = Config::parse(&read("configs/sideleft.toml"), "sideleft").unwrap();
    assert!(matches!(side.objective, Objective::SideWalk(w) if w.w_h == 0.1 && w.w_y == 10.0));
    assert!(matches!(thesis("sideleft").objective, Objective::SideWalk(w) if w.w_h == 0.0));
}

#[test]
fn bad_robust_tables_are_reported_with_their_place() {
    let plain = base().replace("[robust]\nconfirm_experiments = 14", "");
    assert!(!plain.contains("[robust]"));
    let with = |t: &str| format!("{plain}\n[robust]\n{t}\n");
    let e = error(&with("confirm_experiments = -2"));
    assert!(e.starts_with("bad.toml:") && e.contains("[robust]"), "{e}");
    let e = error(&with("confirm = 3"));
    assert!(e.contains("[robust]") && e.contains("confirm"), "{e}");
    let e = error(&with("confirm_experiments = 3\nper_round = 0"));
    assert!(e.contains("per_round must be in 1..="), "{e}");
    let e = error(&with("confirm_experiments = 99999999"));
    assert!(e.contains("at most 10000"), "{e}");
    let c = Config::parse(&with("confirm_experiments = 5\nper_round = 2"), "ok.toml").unwrap();
    assert_eq!((c.robust.confirm_experiments, c.robust.per_round), (5, 2));
    // The line of the table is named.
    let text = with("confirm_experiments = \"x\"");
    let line = text.lines().position(|l| l == "[robust]").unwrap() + 1;
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{line}:")),
        "{e} (line {line})"
    );
}

#[test]
fn physics_variants_parse_and_bad_ones_are_reported_at_their_line() {
    let plain = base().replace("[robust]\nconfirm_experiments = 14", "");
    let with = |t: &str| format!("{plain}\n[robust]\n{t}\n");
    let c = Config::parse(
        &with("physics = [\"default\", \"simspark_slip\", \"simspark_slip+armature_0.003\"]"),
        "ok.toml",
    )
    .unwrap();
    assert_eq!(
        c.robust.physics,
        ["default", "simspark_slip", "simspark_slip+armature_0.003"]
    );
    assert!(c.robust.physics_enabled() && !c.robust.enabled());
    // Absent: off, and the thesis's configs have none.
    assert!(
        !Config::parse(&plain, "ok.toml")
            .unwrap()
            .robust
            .physics_enabled()
    );
    for name in ["getupback", "getupfront", "sideleft", "rotate40"] {
        assert!(thesis(name).robust.physics.is_empty(), "{name}");
    }
    // A bad variant on its own line is reported at that line, saying what was expected.
    let text = with("confirm_experiments = 2\nphysics = [\n  \"default\",\n  \"armature_7\",\n]");
    let line = text.lines().position(|l| l.contains("armature_7")).unwrap() + 1;
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{line}:")) && e.contains("armature must be in 0..=0.1"),
        "{e} (line {line})"
    );
    let text = with("physics = [\"default\", \"gravity_2\"]");
    let line = text.lines().position(|l| l.contains("gravity_2")).unwrap() + 1;
    let e = error(&text);
    assert!(
        e.starts_with(&format!("bad.toml:{line}:"))
            && e.contains(
                "expected one of [\"default\", \"rapier\", \"simspark\", \"simspark_slip\", \"simspark_drag\", \"ode_joint_give\", \"exact_motors\", \"no_contact_recycling\", \"no_speculative_contacts\", \"condensed_motor_contacts\", \"ode_contacts\"] or KNOB_VALUE"
            ),
        "{e}"
    );
    // The T1's step count (session 11): an integer 1..=16.
    let c = Config::parse(&with("physics = [\"default\", \"substeps_8\"]"), "ok.toml").unwrap();
    assert_eq!(c.robust.physics, ["default", "substeps_8"]);
    for bad in ["substeps_0", "substeps_17", "substeps_2.5"] {
        let e = error(&with(&format!("physics = [\"{bad}\"]")));
        assert!(e.contains(bad) && e.contains("1..=16"), "{e}");
    }
    // The T1's contact diagApprox (session 12).
    let c = Config::parse(
        &with("physics = [\"diag_approx\", \"exact_diag+substeps_8\"]"),
        "ok.toml",
    )
    .unwrap();
    assert_eq!(c.robust.physics, ["diag_approx", "exact_diag+substeps_8"]);
    let e = error(&with("physics = [\"diag_approximate\"]"));
    assert!(e.contains("diag_approximate"), "{e}");
    // The official server's physics (session 14): a whole variant, combined with nothing.
    let c = Config::parse(&with("physics = [\"default\", \"server\"]"), "ok.toml").unwrap();
    assert_eq!(c.robust.physics, ["default", "server"]);
    let e = error(&with("physics = [\"server+substeps_8\"]"));
    assert!(
        e.contains("`server`") && e.contains("combines with nothing"),
        "{e}"
    );
    let e = error(&with("physics = [\"\"]"));
    assert!(e.contains("empty physics variant"), "{e}");
    let e = error(&with("physics = \"default\""));
    assert!(
        e.contains("[robust]") && e.contains("physics = array"),
        "{e}"
    );
    let e = error(&with("physics = [1, 2]"));
    assert!(e.contains("[robust]"), "{e}");
    // More variants than experiments: some variant would never be met.
    let many: Vec<String> = (0..15)
        .map(|i| format!("\"armature_0.00{}\"", i % 10))
        .collect();
    let e = error(&with(&format!("physics = [{}]", many.join(", "))));
    assert!(e.contains("15 variants but num_exp = 14"), "{e}");
}

/// The walk engine's `params` are its parameter names: an unknown one, or a key of another
/// behaviour type, is named with its line; `params` on another type is refused too.
#[test]
fn walk_engine_params_are_checked_by_name() {
    let text = read("configs/walk_engine.toml");
    let c = Config::parse(&text, "w.toml").unwrap();
    assert_eq!(c.behavior_type, BehaviorType::Walk);
    // The error names the line of `needle` and says each of `says`.
    let refused = |bad: &str, needle: &str, says: &[&str]| {
        let e = error(bad);
        assert!(
            e.starts_with(&format!("bad.toml:{}:", line_of(bad, needle))),
            "{e}"
        );
        assert!(says.iter().all(|s| e.contains(s)), "{e}");
    };
    refused(
        &text.replace("\"lean_deg\"", "\"lean\""),
        "params = [",
        &["unknown walk-engine parameter `lean`", "lean_deg"],
    );
    // A list past the limit is refused before any name is looked up.
    let named = c.selection.units.as_ref().unwrap().value.len();
    refused(
        &text.replace(
            "params = [",
            &format!("params = [{}", "\"stride_m\", ".repeat(MAX_LIST + 1)),
        ),
        "params = [",
        &[
            &format!("`params` has {} entries", MAX_LIST + 1 + named),
            "the list limit",
        ],
    );
    let objective = "objective = \"walk_speed\"";
    refused(
        &text.replace(objective, &format!("{objective}\njoints = [0, 5]")),
        "joints = [0, 5]",
        &["`joints` does not apply", "params"],
    );
    refused(
        &read("configs/walk.toml").replace("seed = 1", "seed = 1\nparams = [\"stride_m\"]"),
        "params = [\"stride_m\"]",
        &["WalkEngineBehavior"],
    );
}
