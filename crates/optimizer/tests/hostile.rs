//! The hostile config corpus (tests/hostile/config/ at the repository root, plus inputs too
//! large to commit, generated here): TOML configs and thesis-style `.conf` files with huge
//! numbers, i64::MIN, deep nesting and 10 MB strings, each refused with an error naming
//! file, line, column and the limit, quickly (< 1 s; each takes milliseconds) and in little
//! memory (the process's peak RSS stays under 100 MB).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use skillopt_optimizer::config::{Config, ConfigError};
use skillopt_optimizer::convert::{ConvertError, convert_config};

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/hostile/config")
        .join(name)
}

fn peak_rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn check_quick_and_small(t: Instant, what: &str) {
    let took = t.elapsed();
    assert!(took < Duration::from_secs(1), "{what} took {took:?}");
    if let Some(rss) = peak_rss_bytes() {
        assert!(rss < 100 << 20, "peak RSS {} MB is over 100 MB", rss >> 20);
    }
}

/// 1-based (line, column) of the first `needle` in the file.
fn pos_of(text: &str, needle: &str) -> (usize, usize) {
    let off = text.find(needle).expect("the fixture has the needle");
    let line = text[..off].matches('\n').count() + 1;
    let col = text[text[..off].rfind('\n').map_or(0, |i| i + 1)..off]
        .chars()
        .count()
        + 1;
    (line, col)
}

/// Loads TOML config `name`, expecting an error at the first `needle` holding `words`.
fn toml_refused(name: &str, needle: &str, words: &[&str]) -> ConfigError {
    let p = corpus(name);
    let text = std::fs::read_to_string(&p).unwrap();
    let t = Instant::now();
    let e = Config::load(&p).expect_err("the hostile config must be refused");
    check_quick_and_small(t, name);
    assert_eq!(e.file, p.display().to_string());
    assert_eq!((e.line, e.column), pos_of(&text, needle), "{e}");
    let msg = e.to_string();
    for w in words {
        assert!(msg.contains(w), "`{w}` missing from: {msg}");
    }
    e
}

#[test]
fn huge_integers_are_refused_with_their_position() {
    toml_refused("huge_integer.toml", "99999999999999999999", &["integer"]);
    toml_refused(
        "n_max_i64_max.toml",
        "9223372036854775807",
        &["`n_max` must be at most 100000000", "sanity limit"],
    );
    toml_refused(
        "n_max_i64_min.toml",
        "-9223372036854775808",
        &["`n_max` must be an integer >= 1"],
    );
    toml_refused(
        "listsize_huge.toml",
        "4000000000",
        &["`listsize` must be at most 100000"],
    );
}

#[test]
fn i64_min_in_a_symmetry_list_is_out_of_range_not_a_panic() {
    toml_refused(
        "sym_i64_min.toml",
        "[-9223372036854775808",
        &["`sym`: joint -9223372036854775808 out of range"],
    );
}

#[test]
fn non_finite_floats_are_refused() {
    // The TOML parser itself refuses 1e400, at its position.
    toml_refused("huge_float.toml", "1e400", &["overflowed"]);
    toml_refused(
        "nan_change.toml",
        "nan",
        &["`min_change` must be in", "NaN"],
    );
}

#[test]
fn deep_nesting_is_refused_before_the_toml_parser() {
    // At the 33rd `[` / `{`.
    let p = corpus("deep_arrays.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    let (l, c) = pos_of(&text, "[[[[");
    let t = Instant::now();
    let e = Config::load(&p).unwrap_err();
    check_quick_and_small(t, "deep_arrays.toml");
    assert_eq!((e.line, e.column), (l, c + 32), "{e}");
    assert!(e.message.contains("nested more than 32 deep"), "{e}");
    let p = corpus("deep_inline_tables.toml");
    let t = Instant::now();
    let e = Config::load(&p).unwrap_err();
    check_quick_and_small(t, "deep_inline_tables.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    let (l, c0) = pos_of(&text, "{a = ");
    assert_eq!((e.line, e.column), (l, c0 + 32 * 5), "{e}");
    assert!(e.message.contains("nesting limit"), "{e}");
}

#[test]
fn deep_dotted_keys_are_refused() {
    let p = corpus("deep_dotted_keys.toml");
    let t = Instant::now();
    let e = Config::load(&p).expect_err("deep dotted keys must be refused");
    check_quick_and_small(t, "deep_dotted_keys.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    assert_eq!(e.line, pos_of(&text, "a.a.a").0, "{e}");
    assert!(e.message.contains("nested more than 32 deep"), "{e}");
}

#[test]
fn a_10_mb_string_is_refused_by_the_size_limit() {
    let text = format!(
        "behavior = \"{}\"\ntype = \"SlotBehavior\"\n",
        "x".repeat(10 << 20)
    );
    let t = Instant::now();
    let e = Config::parse(&text, "big.toml").unwrap_err();
    check_quick_and_small(t, "10 MB string");
    assert_eq!((e.line, e.column), (1, (1 << 20) + 1), "{e}");
    assert!(
        e.to_string().starts_with(&format!(
            "big.toml:1:1048577: the file is {} bytes",
            text.len()
        )) && e.message.contains("config size limit"),
        "{e}"
    );
    // The thesis form too.
    let conf = format!("behavior = \"{}\";\n", "x".repeat(10 << 20));
    let t = Instant::now();
    let e = convert_config(&conf).unwrap_err();
    check_quick_and_small(t, "10 MB .conf string");
    assert_eq!((e.line, e.column), (1, (1 << 20) + 1), "{e}");
    assert!(e.message.contains("size limit"), "{e}");
}

/// Converts thesis file `name`, expecting an error at the first `needle` holding `words`.
fn conf_refused(name: &str, needle: &str, words: &[&str]) -> ConvertError {
    let text = std::fs::read_to_string(corpus(name)).unwrap();
    let t = Instant::now();
    let e = convert_config(&text).expect_err("the hostile .conf must be refused");
    check_quick_and_small(t, name);
    assert_eq!((e.line, e.column), pos_of(&text, needle), "{e}");
    let msg = e.to_string();
    for w in words {
        assert!(msg.contains(w), "`{w}` missing from: {msg}");
    }
    e
}

#[test]
fn thesis_conf_hostile_files_are_refused_with_line_and_column() {
    // Was a panic: `parse::<u64>().unwrap()` of a slot number over 20 digits.
    conf_refused(
        "slot_number_25_digits.conf",
        "joint1234567890123456789012345",
        &["too large", "at most 9999"],
    );
    conf_refused(
        "integer_overflow.conf",
        "9223372036854775808",
        &["out of range"],
    );
    conf_refused("number_1e400.conf", "1e400", &["not a finite number"]);
    conf_refused("unterminated_comment.conf", "/* never", &["never closed"]);
    // i64::MIN is a valid integer for the converter; the config then refuses it, at its line.
    let text = std::fs::read_to_string(corpus("sym_i64_min.conf")).unwrap();
    let toml = convert_config(&text).unwrap();
    let e = Config::parse(&toml, "sym_i64_min.toml").unwrap_err();
    assert_eq!(e.line, pos_of(&toml, "-9223372036854775808").0, "{e}");
    assert!(e.message.contains("out of range"), "{e}");
}

#[test]
fn a_selection_of_more_than_2000_variables_is_refused() {
    use skillopt_optimizer::DecisionSpace;
    use skillopt_skills::{Behavior, JointLimits};
    // 100 slots of 22 moves: 2,300 variables (CMA-ES would keep a 2,300^2 covariance).
    let mut xml = String::from("<behavior name=\"big\" type=\"SlotBehavior\">\n");
    for _ in 0..100 {
        xml.push_str("<slot delta=\"0.1\">");
        for j in 0..22 {
            xml.push_str(&format!("<move id=\"{j}\" angle=\"0\"/>"));
        }
        xml.push_str("</slot>\n");
    }
    xml.push_str("</behavior>\n");
    let b = Behavior::from_str(&xml, "big.xml").unwrap();
    let text = "behavior = \"big.xml\"\ntype = \"SlotBehavior\"\nobjective = \"get_up\"\nalgorithm = \"cmaes\"\n\
                num_exp = 1\nn_max = 10\nnum_thread = 1\nmin_change = -5.0\nmax_change = 5.0\n\
                min_change_delta = -0.1\nmax_change_delta = 0.1\n";
    let c = Config::parse(text, "big.toml").unwrap();
    let limits = vec![
        JointLimits {
            min_deg: -90.0,
            max_deg: 90.0,
            max_speed_rad_s: 7.0,
        };
        24
    ];
    let t = Instant::now();
    let e = DecisionSpace::new(&b, &c, &limits).unwrap_err();
    check_quick_and_small(t, "2,300 variables");
    assert_eq!(
        (e.file.as_str(), e.line, e.column),
        ("big.toml", 1, 1),
        "{e}"
    );
    assert!(
        e.message
            .contains("makes 2300 decision variables; expected at most 2000"),
        "{e}"
    );
}
