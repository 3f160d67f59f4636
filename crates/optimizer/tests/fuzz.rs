//! Proptest-driven fuzz targets for the optimizer's parsers: the TOML config and the thesis's
//! `.conf` converter.
//!
//! Properties: no input panics; every error names a line and a column inside the input (the
//! config's also the file); and valid generated inputs read back what was written (a config
//! written with random values parses to those values; a thesis file converts to TOML holding
//! each statement's value, and the conversion of the project's thesis files is stable).
//!
//! `cargo test -p skillopt-optimizer --test fuzz` runs each target for a bounded number of
//! cases (512, in seconds); `-- --ignored` runs the long variants (20,000 cases each). Run time
//! and findings: docs/hardening.md.

use std::path::Path;

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use skillopt_optimizer::AlgorithmSpec;
use skillopt_optimizer::config::Config;
use skillopt_optimizer::convert::convert_config;

const SHORT: u32 = 512;
const LONG: u32 = 20_000;

fn repo_text(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(p)).unwrap()
}

fn toml_seeds() -> Vec<String> {
    [
        "configs/getupback.toml",
        "configs/sideleft.toml",
        "configs/rotate40.toml",
    ]
    .iter()
    .map(|p| repo_text(p))
    .collect()
}

fn conf_seeds() -> Vec<String> {
    [
        "configs/thesis/getupback.conf",
        "configs/thesis/sideleft.conf",
    ]
    .iter()
    .map(|p| repo_text(p))
    .collect()
}

const ALPHABET: &[&str] = &[
    "[",
    "]",
    "{",
    "}",
    "=",
    "\"",
    "'",
    "#",
    ",",
    ".",
    "-",
    "+",
    "0",
    "1",
    "9",
    "e",
    " ",
    "\n",
    "\t",
    "\0",
    "é",
    "nan",
    "inf",
    "1e400",
    "-9223372036854775808",
    "99999999999999999999",
    "[slot.1]\n",
    "[[a]]\n",
    "a.b.c = 1\n",
    "\"\"\"",
    "'''",
    ";",
    "/*",
    "*/",
    "slot9999999 = [1];",
    "sym = [-9223372036854775808, 2];",
    "numExp = ",
    "= [",
    "x = {a = 1}\n",
];

use skillopt_testkit::fuzz::Edit;

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    skillopt_testkit::fuzz::edits(ALPHABET.len(), 20)
}

fn mutate(seed: &str, edits: &[Edit]) -> String {
    skillopt_testkit::fuzz::mutate(seed, ALPHABET, edits)
}

fn position_inside(text: &str, line: usize, column: usize) -> Result<(), TestCaseError> {
    let lines = text.split('\n').count();
    prop_assert!(line >= 1 && line <= lines, "line {line} of {lines}");
    let len = text
        .split('\n')
        .nth(line - 1)
        .map_or(0, |l| l.chars().count());
    prop_assert!(column >= 1 && column <= len + 1, "column {column} of {len}");
    Ok(())
}

fn check_toml(text: &str) -> Result<(), TestCaseError> {
    match Config::parse(text, "fuzz.toml") {
        Ok(_) => {}
        Err(e) => {
            position_inside(text, e.line, e.column)?;
            let msg = e.to_string();
            let prefix = format!("fuzz.toml:{}:{}: ", e.line, e.column);
            prop_assert!(msg.starts_with(&prefix), "{}", msg);
            prop_assert!(!e.message.trim().is_empty());
        }
    }
    Ok(())
}

fn check_conf(text: &str) -> Result<(), TestCaseError> {
    match convert_config(text) {
        Ok(toml) => {
            // The converter's output is TOML (what Config then reads), and its errors, if the
            // values do not make a valid config, are located too.
            toml.parse::<toml::Table>().map_err(|e| {
                TestCaseError::fail(format!("converted text is not TOML: {e}\n{toml}"))
            })?;
            check_toml(&toml)?;
        }
        Err(e) => {
            position_inside(text, e.line, e.column)?;
            prop_assert!(!e.message.trim().is_empty());
        }
    }
    Ok(())
}

/// A valid config with random values in each parameter's range, and those values.
#[derive(Debug, Clone)]
struct Written {
    algorithm: &'static str,
    num_exp: i64,
    n_max: i64,
    num_thread: i64,
    seed: i64,
    min_change: f64,
    max_change: f64,
    cool: f64,
    temperature: f64,
    pop_size: i64,
    listsize: i64,
}

fn written() -> impl Strategy<Value = Written> {
    (
        prop::sample::select(vec!["hc", "hcr", "sa", "tabu", "ga", "pso", "cmaes"]),
        1i64..10_000,
        1i64..100_000_000,
        1i64..4096,
        0i64..i64::MAX,
        -1e6f64..-1e-3,
        1e-3f64..1e6,
        0.0f64..=1.0,
        1e-6f64..1e9,
        (2i64..100_000, 0i64..100_000),
    )
        .prop_map(
            |(
                algorithm,
                num_exp,
                n_max,
                num_thread,
                seed,
                min_change,
                max_change,
                cool,
                temperature,
                (pop_size, listsize),
            )| Written {
                algorithm,
                num_exp,
                n_max,
                num_thread,
                seed,
                min_change,
                max_change,
                cool,
                temperature,
                pop_size,
                listsize,
            },
        )
}

impl Written {
    fn toml(&self) -> String {
        // `{:?}` keeps a decimal point, as TOML floats need; it is Rust's shortest round trip.
        format!(
            "behavior = \"b.xml\"\ntype = \"SlotBehavior\"\nobjective = \"get_up\"\nalgorithm = \"{}\"\n\
             num_exp = {}\nn_max = {}\nnum_thread = {}\nseed = {}\nmin_change = {:?}\nmax_change = {:?}\n\
             min_change_delta = -0.4\nmax_change_delta = 0.4\ntemperature = {:?}\ncool = {:?}\nrestart = 30\n\
             listsize = {}\npop_size = {}\nn_elite = 1\np_mutate = 0.5\np_crossover = 0.2\n",
            self.algorithm,
            self.num_exp,
            self.n_max,
            self.num_thread,
            self.seed,
            self.min_change,
            self.max_change,
            self.temperature,
            self.cool,
            self.listsize,
            self.pop_size,
        )
    }
}

fn check_written(w: &Written) -> Result<(), TestCaseError> {
    let text = w.toml();
    let c =
        Config::parse(&text, "w.toml").map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
    prop_assert_eq!(c.num_exp as i64, w.num_exp);
    prop_assert_eq!(c.run.n_max, Some(w.n_max as u64));
    prop_assert_eq!(c.run.num_thread as i64, w.num_thread);
    prop_assert_eq!(c.run.seed, w.seed as u64);
    prop_assert_eq!(c.change.min_change.to_bits(), w.min_change.to_bits());
    prop_assert_eq!(c.change.max_change.to_bits(), w.max_change.to_bits());
    match &c.algorithm {
        AlgorithmSpec::Sa(p) => {
            prop_assert_eq!(p.cool.to_bits(), w.cool.to_bits());
            prop_assert_eq!(p.temperature.to_bits(), w.temperature.to_bits());
        }
        AlgorithmSpec::Tabu(p) => prop_assert_eq!(p.listsize as i64, w.listsize),
        AlgorithmSpec::Ga(p) => prop_assert_eq!(p.pop_size as i64, w.pop_size),
        _ => {}
    }
    Ok(())
}

/// A valid thesis-style file of random statements, converted: each value is in the TOML.
fn check_conf_values(w: &Written) -> Result<(), TestCaseError> {
    let conf = format!(
        "behavior = \"b.xml\";\ntype = \"SlotBehavior\";\nobjective = \"getUpBack\";\nalgorithm = \"{}\";\n\
         numExp = {}; /* trailing */\nnMax = {};\nnumThread = {};\nseed = {};\n/* a comment\n over lines */\n\
         minChange = {:?};\nmaxChange = {:?};\nminChangeDelta = -0.4;\nmaxChangeDelta = 0.4;\n\
         temperature = {:?};\ncool = {:?};\nrestart = 30;\nlistsize = {};\npopSize = {};\nnElite = 1;\n\
         pMutate = 0.5;\npCrossover = 0.2;\nslots = [1, 2];\nslot1 = [0, 3, 4];\nsym1 = [3, 4];\n",
        w.algorithm,
        w.num_exp,
        w.n_max,
        w.num_thread,
        w.seed,
        w.min_change,
        w.max_change,
        w.temperature,
        w.cool,
        w.listsize,
        w.pop_size
    );
    let toml = convert_config(&conf).map_err(|e| TestCaseError::fail(format!("{e}\n{conf}")))?;
    let t: toml::Table = toml
        .parse()
        .map_err(|e| TestCaseError::fail(format!("{e}\n{toml}")))?;
    prop_assert_eq!(t["num_exp"].as_integer(), Some(w.num_exp));
    prop_assert_eq!(t["seed"].as_integer(), Some(w.seed));
    prop_assert_eq!(
        t["min_change"].as_float().map(f64::to_bits),
        Some(w.min_change.to_bits())
    );
    prop_assert_eq!(
        t["temperature"].as_float().map(f64::to_bits),
        Some(w.temperature.to_bits())
    );
    // And the whole converted file is a valid config.
    let c = Config::parse(&toml, "converted.toml")
        .map_err(|e| TestCaseError::fail(format!("{e}\n{toml}")))?;
    prop_assert_eq!(c.num_exp as i64, w.num_exp);
    Ok(())
}

skillopt_testkit::fuzz_targets! {
    short = SHORT, long = LONG;

    fn toml_config_mutations(seed in 0..3usize, e in edits()) {
        check_toml(&mutate(&toml_seeds()[seed], &e))?;
    }

    fn thesis_conf_mutations(seed in 0..2usize, e in edits()) {
        check_conf(&mutate(&conf_seeds()[seed], &e))?;
    }

    fn written_configs_read_back(w in written()) {
        check_written(&w)?;
        check_conf_values(&w)?;
    }
}

/// Every bug found (by the targets, or named in issue 15), as a regression test
/// (docs/hardening.md lists them).
mod findings {
    use super::*;

    #[test]
    fn f1_a_control_character_in_a_comment_is_refused_not_written_into_the_toml() {
        // Was: converted to `#  x\0p = 14;`, which the TOML parser refuses.
        let e = convert_config("numExp = 3;\n/* x\0p */\nnMax = 5;").unwrap_err();
        assert_eq!((e.line, e.column), (2, 5), "{e}");
        assert!(e.message.contains("U+0000"), "{e}");
        // A lone carriage return in a comment is kept as a space.
        let toml = convert_config("numExp = 3; /* a\rb */\n/* c\rd */\nnMax = 5;").unwrap();
        toml.parse::<toml::Table>()
            .unwrap_or_else(|e| panic!("{e}\n{toml}"));
    }

    #[test]
    fn f2_a_slot_number_over_20_digits_is_an_error_not_a_panic() {
        // Was: `r.parse::<u64>().unwrap()` in convert_config.
        let e = convert_config("numExp = 3;\n  slot123456789012345678901 = [1];").unwrap_err();
        assert_eq!((e.line, e.column), (2, 3), "{e}");
        assert!(e.message.contains("too large"), "{e}");
    }

    #[test]
    fn f3_i64_min_in_a_cpg_sym_list_is_an_error_not_a_panic() {
        // Was: `v.abs()` of i64::MIN (overflow: a panic in debug builds, and in release a
        // negative value that passed the check and reached `(abs - 1) as usize`).
        let text = repo_text("configs/sideleft.toml");
        let start = text.find("\nsym = [").expect("sideleft has a sym list") + 1;
        let end = start + text[start..].find('\n').unwrap();
        let bad = format!(
            "{}sym = [-9223372036854775808, 6]{}",
            &text[..start],
            &text[end..]
        );
        let e = Config::parse(&bad, "s.toml").unwrap_err();
        assert_eq!(e.line, bad[..start].matches('\n').count() + 1, "{e}");
        assert!(e.message.contains("out of range"), "{e}");
    }
}

/// Found by `thesis_conf_mutations` (session 6, proptest's random seed): five insertions into
/// sideleft.conf made the converter report a column past the end of its line.
#[test]
fn conf_mutation_regression_column_inside_the_line() {
    use skillopt_testkit::fuzz::Edit::Insert;
    let e = [
        Insert(3296225216252650891, 32),
        Insert(6896236426176507613, 33),
        Insert(121051515273499605, 0),
        Insert(12, 0),
        Insert(8107606711255723224, 0),
    ];
    let text = mutate(&conf_seeds()[1], &e);
    check_conf(&text).unwrap();
    // The comment splits the name: the error is about the name, where it starts.
    let err = convert_config(&text).unwrap_err();
    assert!(err.message.contains("not a parameter name"), "{err}");
}
